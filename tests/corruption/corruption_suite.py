"""The corruption suite: damage a finished small sweep in every way on a list, then resume it with
dock-sweep and read it with the tools, and check the rule of docs/sweep.md ("What the sweep never
does", "Reading back"):

- the sweep and the tools accept the same events (the same runs, in the same file order) and refuse
  the same directories (dock-sweep exit 3 <=> the tools' LogError / SweepError);
- a refused directory is left byte for byte as it was (links and their targets included);
- no finished valid result is lost: every byte the sweep removes from results.lcmlog is first in a
  results.lcmlog.damaged-<n> file, and the events both readers accepted are still in the log;
- after the resume the result set equals the uninterrupted sweep's (wall time ignored), except for
  runs whose damage left a valid-looking event (a flipped bit inside a number: no checksum), which
  both readers keep; those are counted and reported, and may only come from payload bit flips;
- every payload bit flip gives what the contract says it must: the suite decodes the flipped event
  itself (the layout of lcmtypes/run_result_t.lcm, read here with struct) and applies the rules of
  docs/sweep.md ("Reading back") written out below, so that it knows before the run whether the
  event must be dropped (and its run redone), kept unchanged (a bit of the strings' terminating
  NUL, or of the wall time), kept with exactly the flipped value, or kept as another run of the
  request; the readers must do exactly that.

    corruption_suite.py DOCK_SWEEP WORKDIR [--quick]

DOCK_SWEEP: dock-sweep-fake (the engine with its deterministic fake run function) or dock-sweep.
Run with the venv's Python (libdock_tools and the generated dock types importable).
"""

from __future__ import annotations

import json
import math
import os
import random
import re
import shutil
import struct
import subprocess
import sys
import time
import warnings

from libdock_tools import logio
from libdock_tools._lcm import dock
from libdock_tools.logio import EmptyLogError, LogError, LogWarning
from libdock_tools.sweep import SweepError, load_manifest, load_sweep

SYNC = struct.pack(">I", 0xEDA1DA01)
REQUEST = ["--levels", "1,3", "--methods", "pgcc,touchdown", "--grid-u", "-0.1,0.1", "--grid-v", "-0.2,0,0.2",
           "--trials", "2", "--start", "-40,0,0", "--jobs", "2", "--quiet"]
TOTAL = 2 * 2 * 2 * 3 * 2  # levels x methods x grid x trials = 48


# --- the suite's own reading of a run_result_t (independent of the readers under test) --------------
_LCM = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "lcmtypes", "run_result_t.lcm")
_FORMATS = {"int8_t": ">b", "int16_t": ">h", "int32_t": ">i", "int64_t": ">q", "double": ">d"}


def result_layout():
    """[(field, type)] of dock.run_result_t in wire order, from the .lcm file."""
    text = re.sub(r"//[^\n]*", "", open(_LCM).read())
    body = text[text.index("{") + 1:text.rindex("}")]
    return [(name, typ) for typ, name in re.findall(r"(\w+)\s+(\w+)\s*;", body)]


LAYOUT = result_layout()


def parse_payload(p):
    """{field: value} and {field: (first byte, end)} of an encoded run_result_t (after its 8-byte
    fingerprint); strings as raw bytes (their terminating NUL not part of the value). None when the
    bytes do not hold exactly one."""
    vals, spans, pos = {}, {}, 8
    try:
        for name, typ in LAYOUT:
            if typ == "string":
                (n,) = struct.unpack_from(">i", p, pos)
                if n < 1 or pos + 4 + n > len(p):
                    return None, None
                vals[name], spans[name] = p[pos + 4:pos + 4 + n - 1], (pos, pos + 4 + n)
                pos += 4 + n
            else:
                fmt = _FORMATS[typ]
                (vals[name],) = struct.unpack_from(fmt, p, pos)
                spans[name] = (pos, pos + struct.calcsize(fmt))
                pos += struct.calcsize(fmt)
    except struct.error:
        return None, None
    return (vals, spans) if pos == len(p) else (None, None)


# The suite's own copy of libdock's method table (ids and names, libdock/include/libdock/dock_law.h), kept
# apart from the readers' so that a reader that takes a wrong table fails here.
METHODS = {1: b"pure-pursuit", 2: b"pgcc", 3: b"cross-track", 4: b"fuzzy", 5: b"touchdown", 6: b"sideslip",
           7: b"sliding-path", 8: b"alos-entry"}
OUTCOMES = {0: b"docked", 1: b"missed", 2: b"timeout", 3: b"stuck", 4: b"diverged", 5: b"guidance_fault",
            6: b"vehicle_lost", 7: b"link_fault"}


def contract_valid(v, m):
    """docs/sweep.md, "Reading back", rule 1, on parsed values v with the manifest m: '' or the rule broken."""
    mouth = [f for f, _ in LAYOUT if f.startswith("mouth_") and f != "mouth_crossed"]
    throat = [f for f, _ in LAYOUT if f.startswith("throat_") and f != "throat_crossed"]
    doubles = [f for f, t in LAYOUT if t == "double"]
    if v["schema_version"] != 3 or v["level"] not in (1, 2, 3) or METHODS.get(v["method_id"]) != v["method"]:
        return "identity"
    if OUTCOMES.get(v["outcome"]) != v["outcome_name"]:
        return "outcome"
    if v["mouth_crossed"] not in (0, 1) or v["throat_crossed"] not in (0, 1):
        return "flags"
    if (v["outcome"] == 0 and not (v["mouth_crossed"] and v["throat_crossed"])) or \
            (v["throat_crossed"] and not v["mouth_crossed"]):
        return "crossings"
    if not all(math.isfinite(v[f]) for f in doubles):
        return "not finite"
    if (not v["mouth_crossed"] and any(v[f] != 0 for f in mouth)) or \
            (not v["throat_crossed"] and any(v[f] != 0 for f in throat)):
        return "section not crossed with values"
    if v["trial"] < 0 or v["current_index"] < -1 or v["contact_steps"] < 0:
        return "counts"
    if v["thruster_effort_ns"] < 0 or not 1 <= v["attempts"] <= 9:
        return "effort or attempts"
    if abs(v["current_x_mps"]) > 5 or abs(v["current_y_mps"]) > 5 or abs(v["start_x_m"]) > 5000.5 or \
            abs(v["start_y_m"]) > 5000.5 or not 0 < v["dock_speed_mps"] <= 1.5 or \
            not 0 < v["time_limit_s"] <= 36000 or v["sim_time_s"] < 0 or not v["vehicle_mass_kg"] > 0 or \
            v["wall_time_s"] < 0:
        return "range"
    estimate = b"truth" if v["level"] == 1 else m["station_estimate"].encode()
    if v["station_estimate"] != estimate:
        return "station estimate"
    u, w = m["currents_u_mps"], m["currents_v_mps"]
    if v["level"] not in m["levels"] or v["method_id"] not in m["method_ids"] or \
            not 0 <= v["current_index"] < len(u) * len(w) or not 0 <= v["trial"] < m["trials"]:
        return "not a run of the request"
    cu, cv = u[v["current_index"] // len(w)], w[v["current_index"] % len(w)]
    if abs(cu - v["current_x_mps"]) > 1e-9 or abs(cv - v["current_y_mps"]) > 1e-9:
        return "current"
    st = m["start"]
    dp, dh = (0.5 + 1e-9, math.pi / 180 + 1e-12) if v["level"] == 1 else (1e-9, 1e-12)
    dpsi = math.atan2(math.sin(v["start_heading_rad"] - st["heading_rad"]), math.cos(v["start_heading_rad"] -
                                                                                       st["heading_rad"]))
    if abs(v["start_x_m"] - st["x_m"]) > dp or abs(v["start_y_m"] - st["y_m"]) > dp or abs(dpsi) > dh:
        return "start"
    most = 1  # without the supervisor; with it its max_attempts (default 3, docs/parameters.md)
    if "supervisor" in m:
        most = next((int(float(x.split("=", 1)[1])) for x in m.get("supervisor_settings", [])
                     if x.startswith("go-around.max_attempts=")), 3)
    if v["attempts"] > most:
        return "attempts beyond the manifest's"
    prefix = METHODS[v["method_id"]].decode() + "."
    if v["law_settings"] != ";".join(x for x in m["law_settings"] if x.startswith(prefix)).encode():
        return "law settings"
    return ""


def expected_flip(payload, at, bit, manifest):
    """What a bit flip at byte `at` of an event's payload must give: ('dropped', why),
    ('same', field), ('changed', field) or ('other-run', identity)."""
    if at < 8:
        return "dropped", "fingerprint"
    ref, spans = parse_payload(payload)
    field = next(f for f, (a, b) in spans.items() if a <= at < b)
    typ = dict(LAYOUT)[field]
    flipped = bytearray(payload)
    flipped[at] ^= 1 << bit
    if typ == "string":
        a, b = spans[field]
        if at < a + 4:
            return "dropped", f"{field}: length"        # the rest no longer decodes to the event's length
        if at == b - 1:
            return "same", f"{field}: terminating NUL"   # the decoders take the bytes before it
    v, _ = parse_payload(bytes(flipped))
    if v is None:
        return "dropped", f"{field}: does not decode"
    why = contract_valid(v, manifest)
    if why:
        return "dropped", f"{field}: {why}"
    ident = lambda x: (x["level"], x["method_id"], x["current_index"], x["trial"])  # noqa: E731
    if ident(v) != ident(ref):
        return "other-run", ident(v)
    if field == "wall_time_s":
        return "same", field                             # the only field results are compared without
    return "changed", field


def frames(data):
    """(offset, length) of each event of a clean log (the suite's own parser)."""
    out, pos = [], 0
    while pos < len(data):
        _, _, _, cl, dl = struct.unpack_from(">IqqII", data, pos)
        out.append((pos, 28 + cl + dl))
        pos += 28 + cl + dl
    return out


def event(channel, payload, number=0):
    ch = channel.encode()
    return struct.pack(">Iqqii", 0xEDA1DA01, number, number, len(ch), len(payload)) + ch + payload


def canonical(payload):
    r = dock.run_result_t.decode(payload)
    r.wall_time_s = 0.0
    return (r.level, r.method_id, r.current_index, r.trial), r.encode()


def result_set(data):
    out = {}
    for off, n in frames(data):
        key, enc = canonical(data[off + 28 + 10:off + n])
        out[key] = enc
    return out


def keys_in_order(data, count):
    return [canonical(data[off + 38:off + n])[0] for off, n in frames(data)[:count]]


def snapshot(d):
    """Every entry of a directory: name -> ('link', target, target bytes) or ('file', bytes)."""
    snap = {}
    for name in sorted(os.listdir(d)):
        p = os.path.join(d, name)
        if os.path.islink(p):
            t = os.readlink(p)
            snap[name] = ("link", t, open(p, "rb").read() if os.path.exists(p) else None)
        elif os.path.isfile(p) and name != ".dock-sweep.lock":
            snap[name] = ("file", open(p, "rb").read())
    return snap


class Suite:
    def __init__(self, sweep_bin, work):
        self.bin, self.work = sweep_bin, work
        self.cases = []
        self.results = {"agree": 0, "refused": 0, "resumed": 0, "undetected_flips": 0}
        self.flip_kinds = {}
        shutil.rmtree(work, ignore_errors=True)
        os.makedirs(work)
        self.ref = os.path.join(work, "ref")
        cp = self.sweep(self.ref)
        assert cp.returncode == 0, cp.stderr
        self.ref_bytes = open(os.path.join(self.ref, "results.lcmlog"), "rb").read()
        self.ref_manifest = open(os.path.join(self.ref, "manifest.json"), "rb").read()
        self.ref_set = result_set(self.ref_bytes)
        assert len(self.ref_set) == TOTAL
        self.ev = frames(self.ref_bytes)
        # another sweep's log (another start), and a run's log (first event not on RUN_RESULT)
        other = os.path.join(work, "other")
        assert self.sweep(other, start="-50,0,0").returncode == 0
        self.other_bytes = open(os.path.join(other, "results.lcmlog"), "rb").read()
        self.run_log = event("PLANT_TRUTH", dock.plant_truth_t().encode()) + event("RUN_RESULT", self.payload(0), 1)
        self.run_log_path = os.path.join(work, "run.lcmlog")
        open(self.run_log_path, "wb").write(self.run_log)

    def sweep(self, d, start="-40,0,0"):
        req = list(REQUEST)
        req[req.index("--start") + 1] = start
        cp = subprocess.run([self.bin, "--out", d, *req], capture_output=True, timeout=120)
        try:  # the sweep's messages are ASCII (input bytes quoted as \xNN)
            cp.stderr = cp.stderr.decode("ascii")
        except UnicodeDecodeError as exc:
            print(f"FAIL: dock-sweep printed a byte that is not ASCII: {cp.stderr!r} ({exc})", file=sys.stderr)
            sys.exit(1)
        return cp

    def payload(self, i):
        off, n = self.ev[i]
        return self.ref_bytes[off + 38:off + n]

    def result(self, i):
        return dock.run_result_t.decode(self.payload(i))

    def replaced(self, i, r):
        """The reference log with event i's payload replaced by r's encoding."""
        off, n = self.ev[i]
        return self.ref_bytes[:off] + event("RUN_RESULT", r.encode(), i) + self.ref_bytes[off + n:]

    # -- one case -------------------------------------------------------------------------------
    def run_case(self, name, kind, log=None, manifest=None, setup=None, flip=None):
        d = os.path.join(self.work, "case")
        shutil.rmtree(d, ignore_errors=True)
        os.makedirs(d)
        open(os.path.join(d, "manifest.json"), "wb").write(self.ref_manifest if manifest is None else manifest)
        if log is not None:
            open(os.path.join(d, "results.lcmlog"), "wb").write(log)
        if setup:
            setup(d)
        before = snapshot(d)
        rpath = os.path.join(d, "results.lcmlog")
        corrupted = open(rpath, "rb").read() if os.path.isfile(rpath) and not os.path.islink(rpath) else None

        # the tools
        tools_refused, accepted, why = False, None, ""
        try:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore", LogWarning)
                arr = load_sweep(d).results  # what dock-tools score reads
            accepted = [(int(a["level"]), int(a["method_id"]), int(a["current_index"]), int(a["trial"])) for a in arr]
        except EmptyLogError as exc:  # nothing to read: zero events accepted, nothing refused
            accepted, why = [], str(exc)
        except (LogError, SweepError) as exc:
            tools_refused, why = True, str(exc)

        # what a payload bit flip must give, known before the readers' verdict is looked at
        want = None
        if flip is not None:
            i, at, bit = flip
            want = expected_flip(self.payload(i), at, bit, json.loads(self.ref_manifest))
            self.flip_kinds[want[0]] = self.flip_kinds.get(want[0], 0) + 1
            ref_keys = [k for k in keys_in_order(self.ref_bytes, len(self.ev))]
            if want[0] == "dropped":
                must = ref_keys[:i] + ref_keys[i + 1:]
            elif want[0] == "other-run":
                must = ref_keys[:i] + [want[1]] + ref_keys[i + 1:]
            else:
                must = ref_keys
            if want[0] == "dropped" and i == 0:   # rule 3: a log whose first event is not valid is refused
                if not tools_refused:
                    self.fail(name, f"the flip must give {want} and the log be refused; the tools accept it", None, why)
            elif accepted != must:
                self.fail(name, f"the flip must give {want}, the tools accept {accepted}", None, why)

        # the sweep
        cp = self.sweep(d)
        fail = lambda msg: self.fail(name, msg, cp, why)
        if tools_refused != (cp.returncode == 3):
            fail(f"disagree: tools {'refused' if tools_refused else 'accepted'} ({why}), sweep exit {cp.returncode}")
        if cp.returncode == 3:
            if snapshot(d) != before:
                fail("a refused directory was changed")
            self.results["refused"] += 1
            self.results["agree"] += 1
            return
        if cp.returncode != 0:
            fail(f"sweep exit {cp.returncode}")
        m = re.search(r"\((\d+) resumed, (\d+) run now\)", cp.stderr)
        executed = int(m.group(2))
        final = open(rpath, "rb").read()
        kept = len(frames(final)) - executed
        if keys_in_order(final, kept) != accepted:
            fail(f"the sweep kept {keys_in_order(final, kept)} but the tools accept {accepted}")
        # nothing lost: every removed byte is in a damaged-<n> file
        if corrupted is not None and final[:len(corrupted)] != corrupted:
            asides = [open(os.path.join(d, f), "rb").read() for f in os.listdir(d) if ".damaged-" in f]
            whole = corrupted in asides
            cut = any(corrupted == final[:len(corrupted) - len(a)] + a for a in asides if len(a) <= len(corrupted))
            if not (whole or cut):
                fail("bytes were removed from results.lcmlog without a copy aside")
        # the final set: the reference's, except runs whose altered event still looks valid
        got = result_set(final)
        if set(got) != set(self.ref_set):
            fail(f"runs missing after the resume: {sorted(set(self.ref_set) - set(got))}")
        differ = [k for k in got if got[k] != self.ref_set[k]]
        if differ:
            if kind != "payload-flip":
                fail(f"results differ from the uninterrupted sweep for {differ}")
            self.results["undetected_flips"] += 1
        if want is not None:
            flipped_key = keys_in_order(self.ref_bytes, len(self.ev))[flip[0]]
            if want[0] in ("dropped", "same", "other-run") and differ:
                fail(f"the flip must give {want}, but the resumed results differ for {differ}")
            if want[0] == "changed":   # kept, with exactly the flipped value (a number: strings are names)
                flipped = bytearray(self.payload(flip[0]))
                flipped[flip[1]] ^= 1 << flip[2]
                value = parse_payload(bytes(flipped))[0][want[1]]
                kept = getattr(dock.run_result_t.decode(got[flipped_key]), want[1])
                if differ != [flipped_key] or kept != value:
                    fail(f"the flip must give {want[1]} = {value!r} in run {flipped_key}: the resumed sweep has "
                         f"{kept!r}, results differ for {differ}")
        # the tools read the resumed sweep whole
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", LogWarning)
            arr, _ = logio.read_results(rpath, load_manifest(d)[0])
        if len(set(map(tuple, arr[["level", "method_id", "current_index", "trial"]].tolist()))) != TOTAL:
            fail("the tools do not read all runs of the resumed sweep")
        self.results["resumed"] += 1
        self.results["agree"] += 1

    def fail(self, name, msg, cp, why):
        sweep = cp.stderr.strip() if cp is not None else "(not run yet)"
        print(f"FAIL {name}: {msg}\n  sweep stderr: {sweep}\n  tools: {why}", file=sys.stderr)
        sys.exit(1)

    def case(self, name, kind, **kw):
        self.cases.append((name, kind, kw))

    # -- the list -------------------------------------------------------------------------------
    def build(self, quick):
        ref, ev = self.ref_bytes, self.ev
        last_off, last_n = ev[-1]
        # truncations at every byte of the last event (and of the first)
        step = 7 if quick else 1
        for cut in range(last_off + 1, last_off + last_n, step):
            self.case(f"truncate-last@{cut}", "truncation", log=ref[:cut])
        for cut in range(1, ev[0][1], 37 if quick else 5):
            self.case(f"truncate-first@{cut}", "truncation", log=ref[:cut])
        self.case("truncate-between-events", "truncation", log=ref[:ev[20][0]])
        self.case("empty-log", "truncation", log=b"")
        # bit flips in headers (first, a middle and the last event) and payloads
        rnd = random.Random(20261216)
        for i in (0, 17, len(ev) - 1):
            off, _ = ev[i]
            for b in range(28 + 10):
                for bit in ((0, 7) if not quick else (3,)):
                    data = bytearray(ref)
                    data[off + b] ^= 1 << bit
                    self.case(f"flip-header-ev{i}-byte{b}-bit{bit}", "header-flip", log=bytes(data))
        for k in range(40 if quick else 150):
            i = rnd.randrange(len(ev))
            off, n = ev[i]
            pos = off + 38 + rnd.randrange(n - 38)
            data = bytearray(ref)
            bit = rnd.randrange(8)
            data[pos] ^= 1 << bit
            self.case(f"flip-payload-ev{i}-at{pos}-bit{bit}", "payload-flip", log=bytes(data),
                      flip=(i, pos - off - 38, bit))
        # foreign logs
        self.case("foreign-sweep-log", "foreign", log=self.other_bytes)
        self.case("run-log", "foreign", log=self.run_log)
        self.case("garbage", "foreign", log=b"not an LCM log at all\n" * 30)
        schema1 = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "data", "results-schema1.events")
        self.case("schema1-log", "foreign", log=open(schema1, "rb").read())
        self.case("schema1-event-in-the-middle", "foreign",
                  log=ref[:ev[10][0]] + open(schema1, "rb").read() + ref[ev[10][0]:])
        schema2 = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "data", "results-schema2.events")
        self.case("schema2-log", "foreign", log=open(schema2, "rb").read())
        self.case("schema2-event-in-the-middle", "foreign",
                  log=ref[:ev[10][0]] + open(schema2, "rb").read() + ref[ev[10][0]:])
        # symlinks
        run_log_path = self.run_log_path
        self.case("results-link-to-run-log", "link", log=None,
                  setup=lambda d: os.symlink(run_log_path, os.path.join(d, "results.lcmlog")))
        ref_log = os.path.join(self.ref, "results.lcmlog")
        self.case("results-link-to-a-valid-log", "link", log=None,
                  setup=lambda d: os.symlink(ref_log, os.path.join(d, "results.lcmlog")))

        def manifest_link(d):
            os.replace(os.path.join(d, "manifest.json"), os.path.join(d, "..", "m.json"))
            os.symlink(os.path.join(d, "..", "m.json"), os.path.join(d, "manifest.json"))
        self.case("manifest-link", "link", log=ref, setup=manifest_link)
        # foreign events in the middle
        mid = ev[24][0]
        self.case("run-event-in-the-middle", "foreign-event",
                  log=ref[:mid] + event("PLANT_TRUTH", dock.plant_truth_t().encode()) + ref[mid:])
        oe = frames(self.other_bytes)[3]
        self.case("other-sweep-event-in-the-middle", "foreign-event",
                  log=ref[:mid] + self.other_bytes[oe[0]:oe[0] + oe[1]] + ref[mid:])
        self.case("duplicate-event", "foreign-event", log=ref[:mid] + ref[ev[5][0]:ev[5][0] + ev[5][1]] + ref[mid:])
        self.case("garbage-in-the-middle", "foreign-event", log=ref[:mid] + b"\x00" * 100 + ref[mid:])
        self.case("sync-word-garbage-in-the-middle", "foreign-event", log=ref[:mid] + SYNC + b"\xff" * 40 + ref[mid:])
        # out-of-range fields (in the middle, and as the first event)
        def changed(i, **kw):
            r = self.result(i)
            for k, v in kw.items():
                setattr(r, k, v)
            return self.replaced(i, r)
        docked = next(i for i in range(1, len(ev)) if self.result(i).outcome == 0)
        fields = {
            "outcome-99": dict(outcome=99), "outcome-minus-1": dict(outcome=-1), "nan-mouth-y": dict(mouth_nose_y_m=float("nan")),
            "inf-sim-time": dict(sim_time_s=float("inf")), "docked-throat-not-crossed": dict(throat_crossed=0, throat_time_s=0.0, throat_speed_mps=0.0),
            "throat-without-mouth": dict(outcome=1, outcome_name="missed", mouth_crossed=0),
            "flag-2": dict(mouth_crossed=2), "level-4": dict(level=4), "method-9": dict(method_id=9),
            "method-name": dict(method="PGCC"), "outcome-name": dict(outcome_name="stuck"), "schema-4": dict(schema_version=4),
            "start-moved": dict(start_x_m=-45.0), "trial-beyond": dict(trial=2), "current-off-grid": dict(current_x_mps=0.3),
            "law-settings": dict(law_settings="pgcc.lookahead_m=3"), "station-estimate": dict(station_estimate="gps"),
            "negative-wall-time": dict(wall_time_s=-1.0), "mass-zero": dict(vehicle_mass_kg=0.0),
            "attempts-0": dict(attempts=0), "attempts-2-without-supervisor": dict(attempts=2),
            "negative-effort": dict(thruster_effort_ns=-1.0),
        }
        d_off, d_n = ev[docked]
        for fname, kw in fields.items():
            self.case(f"field-{fname}-middle", "field", log=changed(docked, **kw))
            bad = changed(docked, **kw)[d_off:d_off + d_n]  # the changed docked event, moved to the front
            self.case(f"field-{fname}-first", "field", log=bad + ref[:d_off] + ref[d_off + d_n:])
        # manifests of wrong types
        m = json.loads(self.ref_manifest)

        def mf(**kw):
            x = dict(m)
            x.update(kw)
            return json.dumps(x, indent=2).encode()
        bad_manifests = {
            "version-1": mf(manifest_version=1), "version-3": mf(manifest_version=3), "version-string": mf(manifest_version="2"),
            "format": mf(format="something-else"), "trials-string": mf(trials="2"), "trials-float": mf(trials=2.5),
            "levels-4": mf(levels=[1, 4]), "methods-disagree": mf(methods=["pgcc", "fuzzy"]),
            "currents-not-numbers": mf(currents_u_mps=["a", "b"]), "start-not-object": mf(start=[-40, 0, 0]),
            "law-settings-numbers": mf(law_settings=[1, 2]), "station-estimate": mf(station_estimate="gps"),
            "run-count": mf(run_count=47), "schema-1": mf(result_schema_version=1), "schema-2": mf(result_schema_version=2),
            "top-level-array": b"[1, 2, 3]",
            "not-json": b"{ this is not json", "empty": b"", "deep-nesting": b"[" * 30000,
            "deep-object-nesting": b'{"a":' * 5000, "huge-number": mf(trials=10 ** 400),
            "nul-bytes": b"\x00" * 64, "not-utf8": b'{"format": "\xff\xfe"}',
        }
        # issue 18, item 12: edits dock-sweep and the tools read differently before (formats/README.md)
        bad_manifests.update({
            "law-setting-spelt-otherwise": mf(law_settings=["pgcc.lookahead_m=4.0"]),
            "law-setting-of-another-method": mf(law_settings=["fuzzy.max_rate_rad_s=0.2"]),
            "misspelt-key": mf(guidnce="pil"), "start-at-the-station": mf(start={"x_m": 0.0, "y_m": 0.0, "heading_rad": 0.0}),
        })
        for mname, text in bad_manifests.items():
            self.case(f"manifest-{mname}", "manifest", log=ref, manifest=text)

    def run(self, quick):
        self.build(quick)
        t0 = time.monotonic()
        kinds = {}
        for name, kind, kw in self.cases:
            self.run_case(name, kind, **kw)
            kinds[kind] = kinds.get(kind, 0) + 1
        dt = time.monotonic() - t0
        print(f"corruption suite: {len(self.cases)} cases in {dt:.1f} s ({', '.join(f'{k} {v}' for k, v in kinds.items())})")
        print(f"  sweep and tools agree on all {self.results['agree']}: {self.results['refused']} refused with nothing "
              f"changed, {self.results['resumed']} resumed to the uninterrupted result set")
        print(f"  payload bit flips left undetected (a valid-looking value, no checksum; kept by both readers): "
              f"{self.results['undetected_flips']}")
        print(f"  payload bit flips, each as the contract says: "
              f"{', '.join(f'{k} {v}' for k, v in sorted(self.flip_kinds.items()))}")
        print(f"{len(self.cases)} passed, 0 failed")


def main(argv):
    if len(argv) < 3:
        print(__doc__, file=sys.stderr)
        return 2
    Suite(argv[1], argv[2]).run("--quick" in argv[3:])
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
