"""The two readers of each format, fed the same corrupt inputs, must refuse alike.

dock-sweep's readers (through tests/sil/format_probe.cpp: sil::parse_manifest, sil::scan_results)
and the tools' (libdock_tools.sweep.parse_manifest_text, libdock_tools.logio.scan_results_bytes)
read, from the same files:
- manifests: the contract fixture's manifest (tests/data/contract/manifest.json) edited in every way
  on the list below (JSON that is no JSON, too deep, too long; the format and version; each
  required key removed; unknown keys; each property of formats/sweep_manifest.schema.json given
  wrong types and values beyond each bound; each of its x-libdock-rules broken; the manifest edits
  of issue 18, item 12). Both must accept, or both refuse with the same reason (the message up to
  its first " (", where the parsers word their own details). One class may differ, and only by
  dock-sweep refusing: a law setting that the schema's pattern admits but libdock's parameter table
  refuses (an unknown parameter, a value out of range or at its default, a spelling law_settings_text
  would not write). The tools do not carry that table; the case list names each such case, and the
  test fails if any other case differs or a listed one does not.
- results logs: the contract fixtures (tests/data/contract/*.events) and, for every row of
  formats/run_result_limits.json, an event of the clean log with a field just beyond each bound and
  at each bound, in the middle and as the first event; the station estimate names; every double
  not finite; a section not crossed with a value. Both must keep the same events, report the same
  damaged ranges (offset, length, reason) and the same first-event verdict.

    format_agreement.py FORMAT_PROBE WORKDIR

Run with the venv's Python (libdock_tools importable). Prints the case counts and
'N passed, 0 failed'; exit 1 with the first disagreement.
"""

from __future__ import annotations

import json
import math
import os
import shutil
import struct
import subprocess
import sys
import warnings

from libdock_tools import formats, logio
from libdock_tools._lcm import dock
from libdock_tools.sweep import parse_manifest_text

HERE = os.path.dirname(os.path.abspath(__file__))
CONTRACT = os.path.join(HERE, "..", "data", "contract")


def key(reason):
    """The reason both readers must share: the message up to its first ' ('."""
    return None if reason is None else reason.split(" (")[0]


class Agreement:
    def __init__(self, probe, work):
        self.probe, self.work = probe, work
        shutil.rmtree(work, ignore_errors=True)
        os.makedirs(work)
        self.base_text = open(os.path.join(CONTRACT, "manifest.json"), "rb").read()
        self.base = json.loads(self.base_text)
        self.counts = {}
        self.table_only = 0

    def fail(self, name, msg):
        print(f"FAIL {name}: {msg}", file=sys.stderr)
        sys.exit(1)

    def run_probe(self, *args):
        cp = subprocess.run([self.probe, *args], capture_output=True, text=True, timeout=60)
        if cp.returncode != 0:
            raise RuntimeError(f"format-probe {' '.join(args)}: exit {cp.returncode}: {cp.stderr.strip()}")
        return json.loads(cp.stdout)

    # -- manifests ----------------------------------------------------------------------------
    def manifest(self, name, raw, table_only=False, want=None):
        """raw: the manifest's bytes. table_only: dock-sweep refuses through libdock's parameter
        table, the tools accept. want: 'accept' or 'refuse' (None: either, alike)."""
        path = os.path.join(self.work, "manifest.json")
        open(path, "wb").write(raw)
        cpp = self.run_probe("manifest", path)["refused"]
        _, py = parse_manifest_text(raw)
        py = py or None
        if table_only:
            if cpp is None or not cpp.startswith(('"law_settings": ', '"supervisor_settings": ')) or py is not None:
                self.fail(name, f"want dock-sweep alone to refuse it through libdock's table: dock-sweep {cpp!r}, "
                                f"tools {py!r}")
            self.table_only += 1
        elif key(cpp) != key(py):
            self.fail(name, f"dock-sweep {cpp!r}, tools {py!r}")
        if want == "accept" and cpp is not None:
            self.fail(name, f"refused: {cpp}")
        if want == "refuse" and cpp is None:
            self.fail(name, "accepted")
        self.counts["manifest"] = self.counts.get("manifest", 0) + 1

    def edit(self, **kw):
        m = json.loads(self.base_text)
        for k, v in kw.items():
            if v is DROP:
                m.pop(k, None)
            else:
                m[k] = v
        return json.dumps(m, indent=2).encode()

    def manifests(self):
        base = self.base_text
        M = self.manifest
        M("base", base, want="accept")
        # text that is no manifest: before and while parsing
        for name, raw in {"empty": b"", "open-brace": b"{", "array": b"[1, 2]", "string": b'"text"',
                          "not-json": b"{ this is not json", "nul-bytes": b"\x00" * 64,
                          "not-utf8": b'{"format": "\xff\xfe"}', "deep-array": b"[" * 30000,
                          "deep-object": b'{"a":' * 5000, "nan": base.replace(b'"trials": 2', b'"trials": NaN'),
                          "infinity": base.replace(b'"x_m": -40.0', b'"x_m": -Infinity'),
                          "overflow": base.replace(b'"x_m": -40.0', b'"x_m": -1e400'),
                          "huge-integer": base.replace(b'"trials": 2', b'"trials": ' + b"9" * 400),
                          "too-long": base[:-2] + b' ' * (1 << 20) + b'}\n',
                          "key-twice": base.replace(b'"trials": 2', b'"trials": 2, "trials": "x"'),
                          "key-twice-nested": base.replace(b'"y_m": 0.0', b'"y_m": 0.0, "y_m": 1e9')}.items():
            M(f"text-{name}", raw, want="refuse")
        nest = lambda n: base.replace(b'"trials": 2', b'"trials": 2, "extra": ' + b"[" * n + b"]" * n)
        M("depth-16", nest(15), want="refuse")  # read (16 levels): then refused as an unknown key
        M("depth-17", nest(16), want="refuse")  # refused for its depth, unread
        # the format and its version
        for name, v in {"format-other": "other", "format-number": 7}.items():
            M(name, self.edit(format=v), want="refuse")
        M("format-missing", self.edit(format=DROP), want="refuse")
        for v in (1, 3, "2", 2.0, True, None):
            M(f"version-{v!r}", self.edit(manifest_version=v), want="refuse")
        M("version-missing", self.edit(manifest_version=DROP), want="refuse")
        schema = formats.manifest_schema()
        # every required key removed; unknown keys
        for k in schema["required"]:
            M(f"missing-{k}", self.edit(**{k: DROP}), want="refuse")
        M("unknown-key", self.edit(extra=1), want="refuse")
        M("misspelt-guidance", self.edit(guidnce="pil"), want="refuse")
        # each property: wrong types, values beyond each bound
        bad = {
            "result_schema_version": [1, 2, 4, 3.0, "3", None],
            "software_version": [7, "x" * 257, None], "synthetic": ["yes", 1],
            "levels": [[], [1, 4], [0], [1, 1], [1.0], "1", [True], None, [[1]]],
            "methods": [[], ["pgcc", "pgcc"], ["PGCC", "touchdown"], [2, 5], "pgcc"],
            "method_ids": [[], [0, 5], [2, 8], [2, 2], [2.0, 5], [True, 5], "2"],
            "currents_u_mps": [[], [6.0, 0.1], [-5.0000001, 0.1], ["a", "b"], [True, 0.1], 0.1, [None]],
            "currents_v_mps": [[], [-0.1, 5.5], [[0.1]], "x"],
            "current_index_rule": ["current_index = i_v", 1],
            "grid_size": [0, 4.0, "4", -4, 32768],
            "trials": [0, -3, 2.5, "2", True, None, 2147483648],
            "start": [[-40, 0, 0], {}, {"x_m": -40.0, "y_m": 0.0}, {"x_m": 0.0, "y_m": 0.0, "heading_rad": 0.0},
                      {"x_m": -2.49, "y_m": 0.0, "heading_rad": 0.0}, {"x_m": -5001.0, "y_m": 0.0, "heading_rad": 0.0},
                      {"x_m": -40.0, "y_m": 5000.5, "heading_rad": 0.0}, {"x_m": -40.0, "y_m": 0.0, "heading_rad": 3.2},
                      {"x_m": -40.0, "y_m": 0.0, "heading_rad": "0"}, {"x_m": "-40", "y_m": 0.0, "heading_rad": 0.0},
                      {"x_m": -40.0, "y_m": 0.0, "heading_rad": 0.0, "heading_deg": "0"},
                      {"x_m": -40.0, "y_m": 0.0, "heading_rad": 0.0, "z_m": 0.0}],
            "law_settings": [{}, [7], "pgcc.lookahead_m=4", ["pgcc"], ["pgcc.lookahead_m"], ["pgcc.lookahead_m=4.0"],
                             ["pgcc.lookahead_m=+4"], ["pgcc.lookahead_m=04"], ["pgcc.lookahead_m=4."],
                             ["pgcc.lookahead_m=4E0"], ["pgcc.lookahead_m=4\n"], ["PGCC.lookahead_m=4"],
                             ["nope.x=1"], ["pgcc.lookahead_m=4", "pgcc.lookahead_m=4"],
                             ["fuzzy.max_rate_rad_s=0.2"], ["pgcc.lookahead_m=4", "sliding-path.sigma=0.25"]],
            "station_estimate": ["gps", "truth", 1, None, "Fixes"],
            "guidance": ["gpu", True, "", None],
            "pil_firmware_sha256": ["a" * 63, "a" * 65, "A" * 64, "g" * 64, "a" * 64 + "\n", " " + "a" * 64, 7, None,
                                    ["a" * 64]],
            "supervisor": ["other", "Go-around", "", 1, None, ["go-around"]],
            "supervisor_settings": [{}, "go-around.max_attempts=2", [7], ["go-around.max_attempts"],
                                    ["go-around.max_attempts=2.0"], ["pgcc.lookahead_m=4"], ["go-around.max_attempts=2\n"],
                                    ["go-around.max_attempts=2", "go-around.max_attempts=2"], None],
            "run_count": [17, 15, 0, -1, 16.0, "16", 2000001, None],
            "results_log": ["other.lcmlog", 1], "results_channel": ["RUN_RESULTS"],
            "event_timestamp": ["a time"],
            # a protocol manifest given a region study's keys (docs/regions.md): refused, each alone
            "kind": ["entrance-region", "region-of-attraction", "protocol", "Entrance-region", 1, None],
            "start_grid": [{}, {"distances_m": [3.0], "offsets_m": [0.0], "headings_deg": [0.0], "start_states": 1,
                                "start_index_rule": "start_index = (i_d * len(offsets_m) + i_o) * len(headings_deg) + i_h",
                                "trial_rule": "trial = k * start_states + start_index (k: the trial of the start state)",
                                "pose_rule": "{B} at (-distance, offset), heading = headings_deg * pi / 180"}, 3],
        }
        for k, values in bad.items():
            if k not in schema["properties"]:
                self.fail(k, "not a property of the schema")
            for v in values:
                M(f"{k}={v!r:.40}", self.edit(**{k: v}), want="refuse")
        missing = set(schema["properties"]) - set(bad) - {"format", "manifest_version"}
        if missing:
            self.fail("bad-values", f"properties without a bad value on the list: {sorted(missing)}")
        # the rules a schema cannot state
        M("methods-ids-order", self.edit(methods=["touchdown", "pgcc"]), want="refuse")
        M("axis-descends", self.edit(currents_u_mps=[0.1, -0.1]), want="refuse")
        M("axis-too-close", self.edit(currents_u_mps=[-0.1, -0.1 + 1e-10]), want="refuse")
        M("grid-size", self.edit(grid_size=5), want="refuse")
        M("run-count-grid", self.edit(currents_v_mps=[0.1], grid_size=2), want="refuse")
        M("firmware-hash-host-absent", self.edit(pil_firmware_sha256="a" * 64), want="refuse")
        M("firmware-hash-host", self.edit(guidance="host", pil_firmware_sha256="a" * 64), want="refuse")
        # the go-around supervisor: both keys or neither (on the host or the PIL firmware)
        M("supervisor-without-settings", self.edit(supervisor="go-around"), want="refuse")
        M("settings-without-supervisor", self.edit(supervisor_settings=[]), want="refuse")
        M("supervisor-pil", self.edit(supervisor="go-around", supervisor_settings=[], guidance="pil",
                                      pil_firmware_sha256="a" * 64), want="accept")
        # the region studies (docs/regions.md): a protocol manifest made a region study's, then broken
        b = json.loads(self.base_text)
        per = len(b["levels"]) * b["grid_size"] * b["trials"]
        grid = {"distances_m": [3.0], "offsets_m": [-0.5, 0.5], "headings_deg": [0.0], "start_states": 2,
                "start_index_rule": "start_index = (i_d * len(offsets_m) + i_o) * len(headings_deg) + i_h",
                "trial_rule": "trial = k * start_states + start_index (k: the trial of the start state)",
                "pose_rule": "nose at (-0.7 - distance, offset), heading = headings_deg * pi / 180, {B} 0.8 m behind "
                             "the nose"}
        roa = dict(grid, distances_m=[20.0, 40.0], start_states=4,
                   pose_rule="{B} at (-distance, offset), heading = headings_deg * pi / 180")
        ent = dict(start=DROP, kind="entrance-region", methods=["hold"], method_ids=[0], start_grid=grid,
                   law_settings=[], run_count=per * 2)
        att = dict(start=DROP, kind="region-of-attraction", methods=["pgcc"], method_ids=[2], start_grid=roa,
                   law_settings=[], run_count=per * 4)
        M("accept-entrance-region", self.edit(**ent), want="accept")
        M("accept-region-of-attraction", self.edit(**att), want="accept")
        for name, kw in {"region-start-states": dict(ent, start_grid=dict(grid, start_states=3)),
                         "region-axis-descends": dict(ent, start_grid=dict(grid, offsets_m=[0.5, -0.5])),
                         "region-run-count": dict(ent, run_count=per),
                         "region-with-start": dict(ent, start={"x_m": -40.0, "y_m": 0.0, "heading_rad": 0.0}),
                         "region-without-grid": dict(ent, start_grid=DROP),
                         "region-trial-rule": dict(ent, start_grid=dict(grid, trial_rule="trial = start_index")),
                         "region-heading-181": dict(ent, start_grid=dict(grid, headings_deg=[181.0])),
                         "entrance-with-a-law": dict(ent, methods=["pgcc"], method_ids=[2]),
                         "entrance-two-distances": dict(ent, start_grid=dict(grid, distances_m=[3.0, 4.0],
                                                                             start_states=4), run_count=per * 4),
                         "entrance-distance-0.4": dict(ent, start_grid=dict(grid, distances_m=[0.4])),
                         "entrance-supervisor": dict(ent, supervisor="go-around", supervisor_settings=[]),
                         "attraction-with-hold": dict(att, methods=["hold"], method_ids=[0]),
                         "attraction-distance-2": dict(att, start_grid=dict(roa, distances_m=[2.0, 40.0])),
                         "protocol-with-hold": dict(methods=["hold"], method_ids=[0], law_settings=[]),
                         "protocol-with-grid": dict(start_grid=grid)}.items():
            M(name, self.edit(**kw), want="refuse")
        # accepted edits: the manifest alone cannot tell them from the original (issue 18, item 12:
        # dock-sweep refuses a resume of them by its command line; the tools note what the results
        # cannot confirm: libdock_tools.sweep.unconfirmed_claims)
        for name, kw in {"guidance-pil": dict(guidance="pil"), "guidance-absent": dict(guidance=DROP),
                         "guidance-pil-firmware-hash": dict(guidance="pil", pil_firmware_sha256="0123456789abcdef" * 4),
                         "fixes-gated": dict(station_estimate="fixes-gated"),
                         "supervisor": dict(supervisor="go-around", supervisor_settings=[]),
                         "supervisor-setting": dict(supervisor="go-around",
                                                    supervisor_settings=["go-around.max_attempts=2"]),
                         "grid-size-absent": dict(grid_size=DROP), "synthetic": dict(synthetic=True),
                         "setting": dict(law_settings=["pgcc.lookahead_m=4"]),
                         "settings-two-methods": dict(law_settings=["pgcc.lookahead_m=4", "touchdown.kp_rad_per_m=0.25"]),
                         "heading-pi": dict(start={"x_m": -40.0, "y_m": 0.0, "heading_rad": math.pi}),
                         "start-at-the-bound": dict(start={"x_m": -2.5, "y_m": -5000.0, "heading_rad": 0.0})}.items():
            M(f"accept-{name}", self.edit(**kw), want="accept")
        # libdock's parameter table: dock-sweep alone refuses
        for s in (["pgcc.nope=1"], ["pgcc.lookahead_m=4.00000001"], ["pgcc.lookahead_m=0.100000001"],
                  ["pgcc.lookahead_m=1e+09"], ["touchdown.kp_rad_per_m=0.25", "pgcc.lookahead_m=4"]):
            M(f"table-{s}", self.edit(law_settings=s), table_only=True)
        for s in (["go-around.nope=1"], ["go-around.max_attempts=10"], ["go-around.max_attempts=3"]):
            M(f"table-{s}", self.edit(supervisor="go-around", supervisor_settings=s), table_only=True)

    # -- results logs -------------------------------------------------------------------------
    def results(self, name, data):
        path = os.path.join(self.work, "results.lcmlog")
        open(path, "wb").write(data)
        cpp = self.run_probe("results", path, os.path.join(CONTRACT, "manifest.json"))
        manifest = json.loads(self.base_text)
        try:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore", logio.LogWarning)
                scan = logio.scan_results_bytes(data, path, manifest)
            py = {"refused": None, "first_event_valid": scan.first_event_valid, "torn_only": scan.torn_only,
                  "first_event_problem": scan.first_event_problem,
                  "accepted": [[m.level, m.method_id, m.current_index, m.trial] for m in scan.messages],
                  "damaged": [[d.offset, d.length, d.reason] for d in scan.damaged]}
        except logio.LogError as exc:
            py = {"refused": exc.message}
        if (cpp["refused"] is None) != (py["refused"] is None):
            self.fail(name, f"dock-sweep refused {cpp['refused']!r}, tools {py['refused']!r}")
        if cpp["refused"] is None:
            for k in ("first_event_valid", "torn_only", "first_event_problem", "accepted", "damaged"):
                if cpp[k] != py[k]:
                    self.fail(name, f"{k}: dock-sweep {cpp[k]!r}, tools {py[k]!r}")
        self.counts["results"] = self.counts.get("results", 0) + 1
        return cpp

    def result_logs(self):
        for f in sorted(os.listdir(CONTRACT)):
            if f.endswith(".events"):
                self.results(f"fixture-{f}", open(os.path.join(CONTRACT, f), "rb").read())
        self.results("schema-1", open(os.path.join(CONTRACT, "..", "results-schema1.events"), "rb").read())
        clean = open(os.path.join(CONTRACT, "clean.events"), "rb").read()
        frames, pos = [], 0
        while pos < len(clean):
            _, _, _, cl, dl = struct.unpack_from(">IqqII", clean, pos)
            frames.append((pos, 28 + cl + dl))
            pos += 28 + cl + dl
        msgs = [dock.run_result_t.decode(clean[o + 38:o + n]) for o, n in frames]
        docked = next(i for i, m in enumerate(msgs) if m.outcome == 0 and i > 0)

        def with_msg(i, first=False, **kw):
            m = dock.run_result_t.decode(clean[frames[i][0] + 38:frames[i][0] + frames[i][1]])
            for k, v in kw.items():
                setattr(m, k, v)
            payload = m.encode()
            ev = struct.pack(">Iqqii", 0xEDA1DA01, i, i, 10, len(payload)) + b"RUN_RESULT" + payload
            rest = clean[:frames[i][0]] + clean[frames[i][0] + frames[i][1]:]
            return ev + rest if first else clean[:frames[i][0]] + ev + clean[frames[i][0] + frames[i][1]:]

        def both(name, want_reason=None, **kw):
            for first in (False, True):
                got = self.results(f"{name}{'-first' if first else ''}", with_msg(docked, first, **kw))
                reasons = [d[2] for d in got["damaged"]] + [got["first_event_problem"]]
                if want_reason is not None and want_reason not in reasons:
                    self.fail(name, f"want the reason {want_reason!r}, got {reasons}")

        limits = formats.result_limits()
        types = dict(zip(dock.run_result_t.__slots__, dock.run_result_t.__typenames__))
        for row in limits["identity"] + limits["values"]:
            for f in row["fields"]:
                integer = types[f] != "double"
                out = lambda v, d: v + d if integer else math.nextafter(v, v + d)
                message = row["message"]
                for bound, d, excl in (("min", -1, "min_exclusive"), ("max", 1, "max_exclusive")):
                    if bound not in row:
                        continue
                    b = row[bound]
                    beyond = b if row.get(excl) else out(b, d)
                    signs = (1, -1) if row.get("abs") else (1,)
                    for s in signs:
                        v = s * beyond
                        want = message.replace("{value}", str(int(v))) if integer else message
                        both(f"{f}={v!r}", want, **{f: int(v) if integer else v})
                        if not row.get(excl):
                            both(f"{f}={s * b!r}", **{f: int(s * b) if integer else s * b})
        for name in limits["station_estimate"]["names"] + ["gps", ""]:
            both(f"station_estimate={name!r}", station_estimate=name)
        for f in [n for n, t in types.items() if t == "double"]:
            both(f"{f}=nan", "a value that is not finite", **{f: float("nan")})
        for s in limits["sections"]:
            i = next(j for j, m in enumerate(msgs) if not getattr(m, s["flag"]) and j > 0)
            field = next(n for n in dock.run_result_t.__slots__ if n.startswith(s["prefix"]) and n != s["flag"])
            for first in (False, True):
                self.results(f"section-{field}{'-first' if first else ''}", with_msg(i, first, **{field: 0.25}))

    def run(self):
        self.manifests()
        self.result_logs()
        total = sum(self.counts.values())
        print(f"format agreement: {total} cases ({', '.join(f'{k} {v}' for k, v in self.counts.items())}): both "
              f"readers refuse alike; {self.table_only} manifests refused by dock-sweep alone through libdock's "
              f"parameter table, as listed")
        print(f"{total} passed, 0 failed")


DROP = object()


def main(argv):
    if len(argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    Agreement(argv[1], argv[2]).run()
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
