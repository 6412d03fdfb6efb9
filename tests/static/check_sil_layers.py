#!/usr/bin/env python3
"""The SIL bench's include rule (sil/README.md): a layer's files include only their own layer's
headers and those of the layers its README lets them include, and no two units (a .cpp with its
.hpp) include each other, directly or around a circle.

    check_sil_layers.py SOURCE_ROOT             check; exit 1 naming every include that breaks the rule
    check_sil_layers.py SOURCE_ROOT --summary   also print the include graph as numbers
    check_sil_layers.py --selftest SOURCE_ROOT  the check must fail on copies of sil/ with an include
                                                that runs up a layer, and on a folder with no rule

Each folder sil/<layer>/ opens its README.md with what it owns and one line
``May include: `a`, `b`.`` (or ``May include: nothing.``). An include is an arrow from the file
to the header it names: "sil/<layer>/<file>.hpp", or a bare "<file>.hpp" found in the including
file's own folder or in one sil folder. Includes of other headers (libdock, LCM types, the tests'
own headers) are not arrows of the bench.
"""
import re
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"', re.M)
RULE = re.compile(r"^May include:\s*(.*)$", re.M)
SOURCE_SUFFIXES = (".cpp", ".hpp")


class RuleError(Exception):
    pass


def read_rules(sil):
    """{layer: set of layers it may include}, from each folder's README.md."""
    rules = {}
    for folder in sorted(p for p in sil.iterdir() if p.is_dir()):
        readme = folder / "README.md"
        if not readme.is_file():
            raise RuleError(f"{readme}: missing (each sil folder states what it owns and may include)")
        m = RULE.search(readme.read_text())
        if m is None:
            raise RuleError(f"{readme}: no 'May include:' line")
        allowed = set(re.findall(r"`([a-z_]+)`", m.group(1)))
        if not allowed and not m.group(1).strip().startswith("nothing"):
            raise RuleError(f"{readme}: 'May include:' names no layer in backquotes and does not say 'nothing'")
        rules[folder.name] = allowed
    for layer, allowed in rules.items():
        unknown = allowed - set(rules)
        if unknown:
            raise RuleError(f"sil/{layer}/README.md: may include unknown layer(s) {', '.join(sorted(unknown))}")
    return rules


def arrows(sil):
    """[(file, included file)] between files of sil/, both as paths relative to sil/."""
    files = {p.relative_to(sil): p for p in sil.rglob("*") if p.suffix in SOURCE_SUFFIXES}
    by_name = {}
    for rel in files:
        by_name.setdefault(rel.name, []).append(rel)
    out = []
    for rel, path in sorted(files.items()):
        for target in INCLUDE.findall(path.read_text(errors="replace")):
            if target.startswith("sil/"):
                dest = Path(target[len("sil/"):])
                if dest not in files:
                    raise RuleError(f"sil/{rel}: includes {target}, which is not a file of sil/")
            elif "/" not in target and (rel.parent / target) in files:
                dest = rel.parent / target
            elif "/" not in target and len(by_name.get(target, [])) == 1:
                dest = by_name[target][0]
            else:
                continue
            if dest != rel:
                out.append((rel, dest))
    return out


def check(root):
    sil = Path(root) / "sil"
    rules = read_rules(sil)
    layer_ranks(rules)
    graph = arrows(sil)
    floors(sorted({(a.with_suffix(""), b.with_suffix("")) for a, b in graph if a.with_suffix("") != b.with_suffix("")}))
    broken = []
    for src, dest in graph:
        a, b = src.parts[0], dest.parts[0]
        if len(src.parts) < 2 or len(dest.parts) < 2:
            broken.append(f"sil/{src} -> sil/{dest}: a file outside the layer folders")
        elif a != b and b not in rules[a]:
            broken.append(f"sil/{src} includes sil/{dest}: layer '{a}' may include only "
                          f"{', '.join(sorted(rules[a])) or 'nothing'} (sil/{a}/README.md)")
    return rules, graph, broken


def floors(graph):
    """The floor of every unit: 1 + the highest floor it includes (1 for one that includes none).
    Refuses a cycle of includes, naming it."""
    deps = {}
    for src, dest in graph:
        deps.setdefault(src, set()).add(dest)
        deps.setdefault(dest, set())
    floor = {}

    def visit(f, path):
        if f in floor:
            return floor[f]
        if f in path:
            cycle = path[path.index(f):] + [f]
            raise RuleError("include cycle: " + " -> ".join(f"sil/{x}" for x in cycle))
        floor[f] = 1 + max((visit(d, path + [f]) for d in sorted(deps[f])), default=0)
        return floor[f]

    for f in sorted(deps):
        visit(f, [])
    return floor


def layer_ranks(rules):
    """The rank of every layer: 1 + the highest rank it may include; refuses rules with a cycle."""
    rank = {}

    def visit(layer, stack):
        if layer in rank:
            return rank[layer]
        if layer in stack:
            raise RuleError(f"the May include: lines form a cycle through '{layer}'")
        stack.add(layer)
        rank[layer] = 1 + max((visit(d, stack) for d in rules[layer]), default=0)
        stack.discard(layer)
        return rank[layer]

    for layer in rules:
        visit(layer, set())
    return rank


def summary(root, rules, graph):
    sil = Path(root) / "sil"
    rank = layer_ranks(rules)
    lines = []
    for layer in sorted(rules, key=lambda k: (rank[k], k)):
        n = sum(1 for p in (sil / layer).iterdir() if p.suffix in SOURCE_SUFFIXES)
        lines.append(f"  {rank[layer]:2d} sil/{layer}/: {n} files, may include: {', '.join(sorted(rules[layer])) or 'nothing'}")
    # A unit is a source with its header (x.cpp + x.hpp), as a reader counts files.
    unit = lambda p: p.with_suffix("")
    unit_graph = sorted({(unit(a), unit(b)) for a, b in graph if unit(a) != unit(b)})
    fl = floors(unit_graph)
    units = {unit(a) for a, _ in graph} | {unit(b) for _, b in graph}
    up = sum(1 for a, b in unit_graph if rank[b.parts[0]] > rank[a.parts[0]])
    lines.append(f"  units (a .cpp with its .hpp) with includes: {len(units)}, floors: {max(fl.values(), default=0)}, "
                 f"include arrows: {len(unit_graph)}, of them between layers: "
                 f"{sum(1 for a, b in unit_graph if a.parts[0] != b.parts[0])}, running up the layers: {up}")
    return "\n".join(lines)


def main(argv):
    if argv[:1] == ["--selftest"]:
        return selftest(argv[1])
    root = argv[0]
    try:
        rules, graph, broken = check(root)
    except RuleError as e:
        print(f"static.sil_layers: {e}", file=sys.stderr)
        return 1
    if "--summary" in argv[1:]:
        try:
            print(summary(root, rules, graph))
        except RuleError as e:
            print(f"static.sil_layers: {e}", file=sys.stderr)
            return 1
    for b in broken:
        print(f"static.sil_layers: {b}", file=sys.stderr)
    if broken:
        return 1
    print(f"static.sil_layers: {len(graph)} includes between sil files, every one down the layers or within one")
    return 0


def selftest(root):
    """The check must pass on the tree and fail on each of three damaged copies of sil/."""
    if main([root]) != 0:
        print("selftest: the check fails on the tree itself", file=sys.stderr)
        return 1
    cases = {
        "an include up a layer": lambda sil: (sil / "plant" / "plant.cpp").write_text(
            (sil / "plant" / "plant.cpp").read_text() + '\n#include "sil/sweep/sweep_engine.hpp"\n'),
        "a bare include up a layer": lambda sil: (sil / "base" / "text.cpp").write_text(
            (sil / "base" / "text.cpp").read_text() + '\n#include "run.hpp"\n'),
        "a folder without its rule": lambda sil: (sil / "messaging" / "README.md").write_text("# no rule\n"),
        "a circle inside a layer": lambda sil: (sil / "run" / "run_spec.hpp").write_text(
            (sil / "run" / "run_spec.hpp").read_text() + '\n#include "sil/run/run_spec_check.hpp"\n'),
    }
    failures = 0
    for name, damage in cases.items():
        with tempfile.TemporaryDirectory() as tmp:
            shutil.copytree(Path(root) / "sil", Path(tmp) / "sil")
            damage(Path(tmp) / "sil")
            rc = subprocess.run([sys.executable, __file__, tmp], capture_output=True, text=True).returncode
            if rc == 0:
                print(f"selftest: the check passed {name}", file=sys.stderr)
                failures += 1
            else:
                print(f"selftest: refused {name}")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
