"""`dock-tools regions`: the region studies of docs/regions.md, read from their sweep directory.

Part 1 (kind entrance-region, method hold): per (level, current) the map of outcomes over the
start's (offset, heading) with the zero contour of g (eq. 46 at the nose's crossing, survey
reading, as printed: no min(g, 0)) over it, and the agreement of g's sign with the contacts'
verdict: the share of the runs with g > 0 that dock and of those with g <= 0 that dock.

Part 2 (kind region-of-attraction): per law (and level, current) the start states that dock, the
mean g (docs/scoring.md: min(g, 0) for a run that does not dock, -1 without a crossing), and the
area of the docking region.

Area of the docking region (the definition the tables print): over the (offset, heading) plane
at each start distance, A(d) = sum over the grid's start states of docked(d, y, psi) * w_y * w_psi,
with w the 1-D trapezoid weights of each axis (analysis.trapezoid_weights: half the spacing at the
ends, the full spacing inside) and docked the share of the state's trials that dock; in m x deg.
Its share is A(d) divided by the grid's own area (the same sum with docked = 1). The volume over
the three axes is the same sum with the distance's weights too, in m x m x deg (a single distance
weighs 1 m... not defined: the volume is then left out).

The functions are pure numpy over the results array; the figures (regions_figures.py) use
matplotlib through the write rule (safe_write), the tables are Markdown and CSV.
"""

from __future__ import annotations

import csv
import io
import math
import os
from dataclasses import dataclass, field

import numpy as np

from . import analysis, safe_write
from .constants import OUTCOME_CODES, RUN_METHOD_NAMES, method_label
from .logio import region_start_axes
from .sweep import SweepError, load_sweep

ENTRANCE = "entrance-region"
ATTRACTION = "region-of-attraction"
KINDS = (ENTRANCE, ATTRACTION)
# the outcome classes of the maps: docked, stuck, missed, and the rest (timeout, diverged, faults)
CLASSES = ("docked", "stuck", "missed", "other")
CLASS_COLOURS = ("#2e9e44", "#f0a020", "#b8b8b8", "#c0392b")
AREA_DEFINITION = (
    "Area of the docking region: over the (offset, heading) plane at each start distance d, A(d) = sum over the "
    "grid's start states of docked(d, y, psi) * w_y * w_psi, with w the 1-D trapezoid weights of each axis (half "
    "the spacing at the ends, the full spacing inside) and docked the share of the state's trials that dock; in "
    "m x deg. share = A(d) / the grid's own area (the same sum with docked = 1). Volume: the same sum over the three "
    "axes, in m x m x deg (with one distance: not defined).")
AGREEMENT_DEFINITION = (
    "Agreement of g with the contacts: g of eq. (46) from the pose at the nose's crossing of the mouth plane "
    "(in the reading named with the table, docs/scoring.md), as printed: no min(g, 0); a run whose nose never crossed has g = -1. "
    "'g > 0 docked' is the share of the runs with g > 0 that dock, 'g <= 0 docked' the share of those with "
    "g <= 0 that dock. The survey designed g so that g > 0 exactly when the vehicle enters (IV-D): the first "
    "share 1 and the second 0 would be full agreement. The shares depend on the start grid's extent.")


class RegionError(SweepError):
    """A directory that is not a region study, or one the tools cannot read."""


def outcome_class(outcome):
    """Index into CLASSES of each outcome code."""
    o = np.asarray(outcome)
    return np.select([o == OUTCOME_CODES["docked"], o == OUTCOME_CODES["stuck"], o == OUTCOME_CODES["missed"]],
                     [0, 1, 2], 3)


@dataclass
class RegionStudy:
    path: str
    manifest: dict
    kind: str
    rows: np.ndarray            # the results, one per run (duplicates dropped: the last written wins)
    start_index: np.ndarray     # per row
    distance_m: np.ndarray      # per row: the start state's axes
    offset_m: np.ndarray
    heading_deg: np.ndarray
    g_literal: np.ndarray       # eq. (46) at the crossing, no min(g, 0); -1 without a crossing
    g_scored: np.ndarray        # docs/scoring.md: min(g, 0) when not docked
    docked: np.ndarray
    cls: np.ndarray             # outcome class (CLASSES)
    duplicates: int = 0
    notes: list = field(default_factory=list)
    inputs: tuple = ()
    reading: str = analysis.DEFAULT_READING

    @property
    def axes(self):
        g = self.manifest["start_grid"]
        return (np.asarray(g["distances_m"], float), np.asarray(g["offsets_m"], float),
                np.asarray(g["headings_deg"], float))


def from_results(results, manifest, path="", notes=(), inputs=(), reading=analysis.DEFAULT_READING):
    """A RegionStudy of a results array and its (checked) manifest; g in `reading` (docs/scoring.md)."""
    kind = manifest.get("kind") if manifest else None
    if kind not in KINDS:
        raise RegionError(f"{path or 'the sweep'}: not a region study (its manifest has no 'kind' "
                          f"entrance-region or region-of-attraction; docs/regions.md)")
    keys = np.stack([results[k].astype(np.int64) for k in ("level", "method_id", "current_index", "trial")], 1) \
        if len(results) else np.zeros((0, 4), np.int64)
    # the last written of each identity (a resume may repeat a run: the results log's order)
    _, last_rev = np.unique(keys[::-1], axis=0, return_index=True)
    keep = np.sort(len(results) - 1 - last_rev)
    dup = len(results) - len(keep)
    rows = results[keep]
    g = manifest["start_grid"]
    s = int(g["start_states"])
    si = rows["trial"].astype(np.int64) % s
    ax = [region_start_axes(manifest, int(i)) for i in si]
    d = np.array([a[0] for a in ax], float)
    y = np.array([a[1] for a in ax], float)
    h = np.array([a[2] for a in ax], float)
    docked = rows["outcome"] == OUTCOME_CODES["docked"]
    return RegionStudy(path, manifest, kind, rows, si, d, y, h,
                       analysis.entrance_g(rows, reading, literal=True), analysis.entrance_g(rows, reading),
                       docked, outcome_class(rows["outcome"]), dup, list(notes), tuple(inputs), reading)


def load_study(path, reading=analysis.DEFAULT_READING) -> RegionStudy:
    """Loads a region study's sweep directory (sweep.load_sweep's checks, then the kind)."""
    sw = load_sweep(path)
    return from_results(sw.results, sw.manifest, sw.path, sw.warnings, sw.inputs, reading)


def is_region_study(path) -> bool:
    """True when path is a directory whose manifest names a region kind (nothing is checked else)."""
    import json
    p = os.path.join(path, "manifest.json")
    if not os.path.isdir(path) or os.path.islink(p) or not os.path.isfile(p):
        return False
    try:
        with open(p, "rb") as fh:
            m = json.loads(fh.read(1 << 20))
    except (OSError, ValueError):
        return False
    return isinstance(m, dict) and m.get("kind") in KINDS


def panels(study):
    """The (level, method id, current index) of the study's panels, in order, with the current."""
    u, v = study.manifest["currents_u_mps"], study.manifest["currents_v_mps"]
    out = []
    for level in sorted(study.manifest["levels"]):
        for mid in study.manifest["method_ids"]:
            for ci in range(len(u) * len(v)):
                out.append((int(level), int(mid), ci, (u[ci // len(v)], v[ci % len(v)])))
    return out


def _select(study, level, mid, ci):
    r = study.rows
    return (r["level"] == level) & (r["method_id"] == mid) & (r["current_index"] == ci)


# --- part 1 --------------------------------------------------------------------------------------

def agreement(g_literal, docked):
    """The agreement numbers of a set of runs: counts and shares (NaN for an empty class)."""
    g = np.asarray(g_literal, float)
    dk = np.asarray(docked, bool)
    pos = g > 0.0
    n_pos, n_neg = int(pos.sum()), int((~pos).sum())
    d_pos, d_neg = int((pos & dk).sum()), int((~pos & dk).sum())
    return {"runs": int(g.size), "g_pos": n_pos, "g_pos_docked": d_pos,
            "share_g_pos_docked": d_pos / n_pos if n_pos else math.nan,
            "g_nonpos": n_neg, "g_nonpos_docked": d_neg,
            "share_g_nonpos_docked": d_neg / n_neg if n_neg else math.nan,
            "docked": int(dk.sum()),
            "agree": int((pos == dk).sum()), "share_agree": float((pos == dk).mean()) if g.size else math.nan}


def entrance_rows(study):
    """One dict per (level, current) panel of an entrance-region study: agreement and outcomes."""
    out = []
    for level, mid, ci, cur in panels(study):
        sel = _select(study, level, mid, ci)
        a = agreement(study.g_literal[sel], study.docked[sel])
        cls = study.cls[sel]
        a.update({"level": level, "current_index": ci, "current_u_mps": cur[0], "current_v_mps": cur[1],
                  "stuck": int((cls == 1).sum()), "missed": int((cls == 2).sum()), "other": int((cls == 3).sum()),
                  "expected": int(study.manifest["start_grid"]["start_states"]) * int(study.manifest["trials"])})
        out.append(a)
    return out


def grid_maps(study, sel):
    """(class map, literal-g map, docked-share map, scored-g map) over (heading, offset) of the rows
    `sel`, one start distance's plane per leading index: arrays [n_d, n_h, n_y]; a state without
    runs is NaN (class -1). With several trials: the modal class, the mean g, the share docked."""
    d_ax, y_ax, h_ax = study.axes
    nd, ny, nh = len(d_ax), len(y_ax), len(h_ax)
    idx = study.start_index[sel]
    shape = (nd, ny, nh)
    n = np.bincount(idx, minlength=nd * ny * nh).astype(float)
    g = np.bincount(idx, weights=study.g_literal[sel], minlength=n.size)
    gs = np.bincount(idx, weights=study.g_scored[sel], minlength=n.size)
    dk = np.bincount(idx, weights=study.docked[sel].astype(float), minlength=n.size)
    counts = np.stack([np.bincount(idx[study.cls[sel] == c], minlength=n.size) for c in range(len(CLASSES))])
    with np.errstate(invalid="ignore", divide="ignore"):
        gmap, gsmap, dmap = g / n, gs / n, dk / n
    cmap = np.where(n > 0, counts.argmax(0), -1)

    def plane(a):  # start index = (i_d * ny + i_y) * nh + i_h -> [i_d, i_h, i_y]
        return np.transpose(a.reshape(shape), (0, 2, 1))
    return plane(cmap), plane(gmap), plane(dmap), plane(gsmap)


# --- part 2 --------------------------------------------------------------------------------------

def region_area(docked_share, offsets_m, headings_deg):
    """A(d) of AREA_DEFINITION for docked_share[..., n_h, n_y] (NaN counts as 0): (area [m deg],
    share of the grid's area)."""
    W = np.outer(analysis.trapezoid_weights(headings_deg), analysis.trapezoid_weights(offsets_m))
    if len(offsets_m) == 1 or len(headings_deg) == 1:
        raise ValueError("the area needs at least two offsets and two headings")
    d = np.where(np.isfinite(docked_share), docked_share, 0.0)
    a = np.tensordot(d, W, axes=([-2, -1], [0, 1]))
    return a, a / W.sum()


def region_volume(docked_share, distances_m, offsets_m, headings_deg):
    """The volume over the three axes [m m deg] and its share, or (NaN, NaN) with one distance."""
    if len(distances_m) < 2:
        return math.nan, math.nan
    a, _ = region_area(docked_share, offsets_m, headings_deg)
    wd = analysis.trapezoid_weights(distances_m)
    full = wd.sum() * (np.ptp(offsets_m) * np.ptp(headings_deg))
    v = float(np.dot(wd, a))
    return v, v / full


def attraction_rows(study):
    """One dict per (level, law, current) of a region-of-attraction study."""
    d_ax, y_ax, h_ax = study.axes
    out = []
    for level, mid, ci, cur in panels(study):
        sel = _select(study, level, mid, ci)
        _, _, dmap, gsmap = grid_maps(study, sel)
        area, share = region_area(dmap, y_ax, h_ax)
        vol, vshare = region_volume(dmap, d_ax, y_ax, h_ax)
        out.append({"level": level, "method_id": mid, "method": RUN_METHOD_NAMES[mid], "label": method_label(mid),
                    "current_index": ci, "current_u_mps": cur[0], "current_v_mps": cur[1],
                    "runs": int(sel.sum()), "docked": int(study.docked[sel].sum()),
                    "mean_g": float(np.mean(study.g_scored[sel])) if sel.any() else math.nan,
                    "area_m_deg": [float(x) for x in area], "area_share": [float(x) for x in share],
                    "volume_m2_deg": vol, "volume_share": vshare,
                    "expected": int(study.manifest["start_grid"]["start_states"]) * int(study.manifest["trials"])})
    return out


# --- tables --------------------------------------------------------------------------------------

def _f(v, nd=3):
    return "n/a" if v is None or not math.isfinite(v) else f"{v:.{nd}f}"


def _cur(r):
    return f"({r['current_u_mps']:g}, {r['current_v_mps']:g})"


def entrance_markdown(rows):
    out = ["| level | current (u_c, v_c) [m/s] | runs | g > 0 | of them docked | share | g <= 0 | of them docked "
           "| share | docked | stuck | missed | other | g and contacts agree |",
           "|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|"]
    for r in rows:
        out.append(f"| {r['level']} | {_cur(r)} | {r['runs']} / {r['expected']} | {r['g_pos']} | {r['g_pos_docked']} | "
                   f"{_f(r['share_g_pos_docked'])} | {r['g_nonpos']} | {r['g_nonpos_docked']} | "
                   f"{_f(r['share_g_nonpos_docked'])} | {r['docked']} | {r['stuck']} | {r['missed']} | {r['other']} | "
                   f"{_f(r['share_agree'])} |")
    return "\n".join(out) + "\n\n" + AGREEMENT_DEFINITION + "\n"


ENTRANCE_CSV = ["level", "current_u_mps", "current_v_mps", "runs", "expected", "g_pos", "g_pos_docked",
                "share_g_pos_docked", "g_nonpos", "g_nonpos_docked", "share_g_nonpos_docked", "docked", "stuck",
                "missed", "other", "agree", "share_agree"]


def _csv(rows, cols):
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(cols)
    for r in rows:
        w.writerow([(f"{r[c]:.6g}" if isinstance(r[c], float) else r[c]) for c in cols])
    return buf.getvalue()


def attraction_markdown(rows, distances_m):
    dist = " | ".join(f"A({d:g} m) [m deg] (share)" for d in distances_m)
    out = [f"| level | current (u_c, v_c) [m/s] | method | runs | docked | mean g | {dist} | volume [m m deg] (share) |",
           "|---:|---|---|---:|---:|---:|" + "---:|" * len(distances_m) + "---:|"]
    for r in rows:
        areas = " | ".join(f"{a:.1f} ({s:.3f})" for a, s in zip(r["area_m_deg"], r["area_share"]))
        vol = "n/a" if not math.isfinite(r["volume_m2_deg"]) else f"{r['volume_m2_deg']:.0f} ({r['volume_share']:.3f})"
        out.append(f"| {r['level']} | {_cur(r)} | {r['label']} | {r['runs']} / {r['expected']} | {r['docked']} | "
                   f"{_f(r['mean_g'])} | {areas} | {vol} |")
    return "\n".join(out) + "\n\n" + AREA_DEFINITION + "\n"


def attraction_csv(rows, distances_m):
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(["level", "current_u_mps", "current_v_mps", "method", "runs", "expected", "docked", "mean_g"]
               + [f"area_m_deg_d{d:g}" for d in distances_m] + [f"area_share_d{d:g}" for d in distances_m]
               + ["volume_m2_deg", "volume_share"])
    for r in rows:
        w.writerow([r["level"], f"{r['current_u_mps']:g}", f"{r['current_v_mps']:g}", r["method"], r["runs"],
                    r["expected"], r["docked"], f"{r['mean_g']:.6g}"] + [f"{a:.6g}" for a in r["area_m_deg"]]
                   + [f"{s:.6g}" for s in r["area_share"]] + [f"{r['volume_m2_deg']:.6g}", f"{r['volume_share']:.6g}"])
    return buf.getvalue()


# --- outputs -------------------------------------------------------------------------------------

@dataclass
class RegionOutputs:
    study: RegionStudy
    markdown: str
    rows: list
    tables: list          # paths
    figures: dict         # name -> path


def output_names(study):
    base = "entrance" if study.kind == ENTRANCE else "attraction"
    tables = [f"regions_{base}.md", f"regions_{base}.csv"]
    figs = []
    if study.kind == ENTRANCE:
        figs += ["regions_entrance.png", "regions_entrance_crossing.png"]
    else:
        nc = len(study.manifest["currents_u_mps"]) * len(study.manifest["currents_v_mps"])
        for level in sorted(study.manifest["levels"]):
            for ci in range(nc):
                figs += [f"regions_attraction_L{level}_c{ci}.png", f"regions_attraction_g_L{level}_c{ci}.png"]
    return tables, figs


def write_outputs(study, out_dir):
    """Writes the tables (Markdown, CSV) and figures of a region study into out_dir under the write
    rule (every name checked before the first is written; the study's files are inputs)."""
    from . import regions_figures
    tnames, fnames = output_names(study)
    with safe_write.output_dir(out_dir, study.inputs) as od:
        od.check_all(tnames + fnames)
        figs = {}
        if study.kind == ENTRANCE:
            rows = entrance_rows(study)
            md, text = entrance_markdown(rows), _csv(rows, ENTRANCE_CSV)
            figs["entrance"] = regions_figures.entrance_figure(study, od, fnames[0])
            figs["entrance_crossing"] = regions_figures.crossing_figure(study, od, fnames[1])
        else:
            rows = attraction_rows(study)
            d_ax = study.axes[0]
            md, text = attraction_markdown(rows, d_ax), attraction_csv(rows, d_ax)
            nc = len(study.manifest["currents_u_mps"]) * len(study.manifest["currents_v_mps"])
            for level in sorted(study.manifest["levels"]):
                for ci in range(nc):
                    n = f"L{level}_c{ci}"
                    figs[f"attraction_{n}"] = regions_figures.attraction_figure(
                        study, od, f"regions_attraction_{n}.png", level, ci)
                    figs[f"attraction_g_{n}"] = regions_figures.attraction_figure(
                        study, od, f"regions_attraction_g_{n}.png", level, ci, "g")
        tables = [od.write_text(tnames[0], md), od.write_text(tnames[1], text)]
    return RegionOutputs(study, md, rows, tables, figs)


def describe(study):
    """One paragraph: what the study is (kind, axes, runs)."""
    d, y, h = study.axes
    m = study.manifest
    rng = lambda a, u: f"{a[0]:g}..{a[-1]:g} {u} ({len(a)})" if len(a) > 1 else f"{a[0]:g} {u}"  # noqa: E731
    what = ("method hold (no law: the start heading and the level's speed held), the nose "
            f"{d[0]:g} m before the mouth plane" if study.kind == ENTRANCE else
            f"the laws from {{B}} at x = -d, d = {rng(d, 'm')}")
    return (f"{study.kind}: {what}; offsets {rng(y, 'm')}, headings {rng(h, 'deg')}; levels "
            f"{', '.join(str(x) for x in m['levels'])}; {len(m['currents_u_mps']) * len(m['currents_v_mps'])} "
            f"current(s); {m['trials']} trial(s) per start state; {len(study.rows)} of {m['run_count']} runs; g in "
            f"the {study.reading} reading"
            + (f"; {study.duplicates} repeated runs dropped (the last written kept)" if study.duplicates else ""))


def section(outputs, rel):
    """The context of the report's region section (rel: a path relative to the report's folder)."""
    s = outputs.study
    head, rows = [], []
    if s.kind == ENTRANCE:
        head = ["level", "current", "runs", "g > 0", "docked", "share", "g <= 0", "docked", "share", "stuck",
                "missed", "other", "agree"]
        for r in outputs.rows:
            rows.append([r["level"], _cur(r), f"{r['runs']} / {r['expected']}", r["g_pos"], r["g_pos_docked"],
                         _f(r["share_g_pos_docked"]), r["g_nonpos"], r["g_nonpos_docked"],
                         _f(r["share_g_nonpos_docked"]), r["stuck"], r["missed"], r["other"], _f(r["share_agree"])])
        definition = AGREEMENT_DEFINITION
    else:
        d_ax = s.axes[0]
        head = ["level", "current", "method", "runs", "docked", "mean g"] + [f"A({d:g} m) [m deg]" for d in d_ax] \
            + ["volume [m m deg]"]
        for r in outputs.rows:
            rows.append([r["level"], _cur(r), r["label"], f"{r['runs']} / {r['expected']}", r["docked"],
                         _f(r["mean_g"])] + [f"{a:.1f} ({sh:.3f})" for a, sh in zip(r["area_m_deg"], r["area_share"])]
                        + ["n/a" if not math.isfinite(r["volume_m2_deg"])
                           else f"{r['volume_m2_deg']:.0f} ({r['volume_share']:.3f})"])
        definition = AREA_DEFINITION
    return {"title": ("Entrance region from the physics (issue 17, part 1)" if s.kind == ENTRANCE
                      else "Each law's region of attraction (issue 17, part 2)"),
            "path": os.path.abspath(s.path), "describe": describe(s), "head": head, "rows": rows,
            "definition": definition, "notes": list(s.notes),
            "figures": [rel(p) for p in outputs.figures.values()], "tables": [rel(p) for p in outputs.tables]}


def write_report(study_dirs, out_dir, go_around=None, reading=analysis.DEFAULT_READING):
    """An offline HTML page (index.html in out_dir) with a section per region study and, with
    go_around = (single_dir, go_around_dir), the go-around comparison (docs/go-around.md)."""
    import datetime as _dt

    from .report import _environment
    studies = [load_study(d, reading) for d in study_dirs]
    inputs = tuple(p for s in studies for p in s.inputs)
    sections = []
    for k, s in enumerate(studies):
        sub = os.path.join(out_dir, f"region{k + 1}") if len(studies) > 1 else out_dir
        o = write_outputs(s, sub)
        sections.append(section(o, lambda p: os.path.relpath(p, out_dir)))
    ga = go_around_section(*go_around) if go_around else None
    html = _environment().get_template("regions.html.j2").render(
        written=_dt.datetime.now(_dt.timezone.utc).strftime("%Y-%m-%d %H:%M UTC"), sections=sections, go_around=ga)
    with safe_write.output_dir(out_dir, inputs) as od:
        return od.write_text("index.html", html)


def go_around_section(single_dir, ga_dir):
    """The report's go-around section: dock-tools go-around's comparison as a table."""
    from . import supervisor
    c = supervisor.compare(single_dir, ga_dir)
    head = ["level", "method", "runs", "score single", "score go-around", "docked single", "docked go-around",
            "went around (docked)", "mean attempts", "time single [s]", "time go-around [s]", "effort single [kN s]",
            "effort go-around [kN s]"]
    rows = [[r["level"], r["method"], r["runs"], _f(r["score_single"], 4), _f(r["score_go_around"], 4),
             r["docked_single"], r["docked_go_around"], f"{r['went_around']} ({r['docked_after_going_around']})",
             f"{r['mean_attempts']:.2f}", f"{r['time_single_s']:.1f}", f"{r['time_go_around_s']:.1f}",
             f"{r['effort_single_ns'] / 1e3:.2f}", f"{r['effort_go_around_ns'] / 1e3:.2f}"] for r in c.rows]
    return {"single": os.path.abspath(single_dir), "go_around": os.path.abspath(ga_dir), "head": head, "rows": rows,
            "paired": c.runs, "unpaired": c.unpaired, "notes": list(c.notes)}


def main_regions(args):
    """dock-tools regions DIR [--out OUT] [--reading R]: prints the tables, writes tables and figures."""
    study = load_study(args.sweep_dir, args.reading)
    out = args.out or os.path.join(args.sweep_dir, "regions")
    o = write_outputs(study, out)
    print(describe(study))
    print()
    print(o.markdown, end="")
    for p in o.tables + list(o.figures.values()):
        print(p)
    return 0


__all__ = ["agreement", "region_area", "region_volume", "load_study", "from_results", "entrance_rows",
           "attraction_rows", "write_outputs", "write_report", "is_region_study"]
