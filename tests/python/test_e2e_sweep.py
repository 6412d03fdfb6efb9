"""End to end: a tiny dock-sweep killed (SIGKILL) part-way, its log torn, resumed to the end; then
`dock-tools report` checked against the results read and scored independently here, and
`dock-tools export` (the partial sweep, then the whole) against the results field by field.

The binary comes from DOCK_SWEEP_BIN (tests/python/CMakeLists.txt passes $<TARGET_FILE:dock-sweep>,
and $<TARGET_FILE:dock-sweep-fake> for a second registration with the engine's fake run function).
Skipped only when DOCK_SWEEP_BIN is not set; a set but unusable path is a failure.
"""

import csv
import json
import math
import os
import signal
import struct
import subprocess
import sys
import time

import pyarrow.parquet as pq
import pytest

from libdock_tools._lcm import dock

BIN = os.environ.get("DOCK_SWEEP_BIN", "")
THROTTLE_MS = os.environ.get("DOCK_SWEEP_THROTTLE_MS", "150")
pytestmark = pytest.mark.skipif(not BIN, reason="DOCK_SWEEP_BIN is not set: CMake sets it when the dock-sweep "
                                                "target exists (it needs sil::run_one)")

GRID = [0.0, 0.1]
METHODS = ["pure-pursuit", "pgcc"]
TRIALS = 2
TOTAL = len(GRID) ** 2 * len(METHODS) * TRIALS   # 2 x 2 currents x 2 methods x 2 trials = 16 runs


def own_read(path):
    """Complete RUN_RESULT events of a results log, parsed here (28-byte header, big-endian)."""
    data = open(path, "rb").read() if os.path.exists(path) else b""
    out, o = [], 0
    while o + 28 <= len(data):
        sync, _, _, cl, dl = struct.unpack_from(">IqqII", data, o)
        assert sync == 0xEDA1DA01, f"bad sync at {o}"
        if o + 28 + cl + dl > len(data):
            break
        assert data[o + 28:o + 28 + cl] == b"RUN_RESULT"
        out.append((o, dock.run_result_t.decode(data[o + 28 + cl:o + 28 + cl + dl])))
        o += 28 + cl + dl
    return out, data


def sweep_cmd(out):
    return [BIN, "--out", str(out), "--trials", str(TRIALS), "--levels", "1", "--methods", ",".join(METHODS),
            "--grid", ",".join(str(g) for g in GRID), "--jobs", "1", "--quiet", "--throttle-ms", THROTTLE_MS]


def tools(*args):
    return subprocess.run([sys.executable, "-m", "libdock_tools.cli", *args], capture_output=True, text=True,
                          env={**os.environ, "MPLBACKEND": "Agg"}, timeout=600)


def expected_scores(results):
    """Score per method from the runs, computed here with plain loops (docs/scoring.md):
    survey reading: g = 1 - w |e| (1 + |a_o|), a_o = atan2(-y_B, -x_B) with {B} (the CG) at the nose's
    mouth crossing, e = heading - a_o wrapped, w = 1 if sgn(y_nose) = sgn(e) else 3.05, -1 if not
    crossed, min(g, 0) if the run did not dock (outcome != 0); mean per current; trapezoid weights
    (1/2 at the ends of each axis); sum w max(g, 0) / sum w."""
    sgn = lambda v: (v > 0) - (v < 0)  # noqa: E731
    w1d = [0.5, 0.5]                    # two points per axis: each is an end point
    scores = {}
    for m in METHODS:
        num = den = 0.0
        for iu, u in enumerate(GRID):
            for iv, v in enumerate(GRID):
                gs = []
                for r in results:
                    if r.method == m and abs(r.current_x_mps - u) < 1e-9 and abs(r.current_y_mps - v) < 1e-9:
                        if not r.mouth_crossed:
                            gs.append(-1.0)
                            continue
                        ao = math.atan2(-r.mouth_cg_y_m, -r.mouth_cg_x_m)
                        e = (r.mouth_heading_rad - ao + math.pi) % (2 * math.pi) - math.pi
                        w = 1.0 if sgn(r.mouth_nose_y_m) == sgn(e) else 3.05
                        g = 1.0 - w * abs(e) * (1.0 + abs(ao))
                        gs.append(g if r.outcome == 0 else min(g, 0.0))
                assert len(gs) == TRIALS
                wt = w1d[iu] * w1d[iv]
                num += wt * max(sum(gs) / len(gs), 0.0)
                den += wt
        scores[m] = num / den
    return scores


def test_killed_and_resumed_sweep_then_report(tmp_path):
    assert os.access(BIN, os.X_OK), f"DOCK_SWEEP_BIN={BIN} is not an executable file"
    out = tmp_path / "sweep"
    log = out / "results.lcmlog"
    proc = subprocess.Popen(sweep_cmd(out), stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    deadline = time.time() + 300
    n_before = 0
    while time.time() < deadline and proc.poll() is None:
        n_before = len(own_read(log)[0])
        if n_before >= 3:
            break
        time.sleep(0.05)
    assert proc.poll() is None, f"the sweep ended before it could be killed (raise DOCK_SWEEP_THROTTLE_MS): " \
                                f"{proc.communicate()[1].decode()[-500:]}"
    proc.send_signal(signal.SIGKILL)
    proc.communicate(timeout=60)
    events, data = own_read(log)
    assert 1 <= len(events) < TOTAL

    # Tear the log as a kill in mid-write would: half of a copy of the last event appended.
    last_off = events[-1][0]
    torn = data[last_off:last_off + (len(data) - last_off) // 2]
    with open(log, "ab") as fh:
        fh.write(torn)
    cp = tools("score", "--json", str(out))
    assert cp.returncode == 0, cp.stderr
    assert f"incomplete last event at byte {len(data)}" in cp.stderr
    assert json.loads(cp.stdout)["runs"] == len(events)
    # the partial sweep exports the runs it holds and says so
    cp = tools("export", str(out), "--out", str(tmp_path / "partial.csv"))
    assert cp.returncode == 0, cp.stderr
    assert f"partial sweep: {len(events)} of the manifest's {TOTAL} runs" in cp.stderr
    with open(tmp_path / "partial.csv") as fh:
        assert len(list(csv.DictReader(fh))) == len(events)

    # Resume to the end.
    done = subprocess.run(sweep_cmd(out), capture_output=True, text=True, timeout=900)
    assert done.returncode == 0, done.stderr[-2000:]
    events, data = own_read(log)
    results = [r for _, r in events]
    keys = [(r.level, r.method_id, r.current_index, r.trial) for r in results]
    assert len(set(keys)) == TOTAL, f"{len(keys)} events, {len(set(keys))} distinct runs"
    assert len(data) == events[-1][0] + 28 + len("RUN_RESULT") + len(events[-1][1].encode())

    cp = tools("report", str(out), "--out", str(tmp_path / "rep"))
    assert cp.returncode == 0, cp.stderr
    assert cp.stdout.strip() == f"report: {tmp_path / 'rep' / 'index.html'}"
    html = open(tmp_path / "rep" / "index.html", encoding="utf-8").read()
    assert f"{TOTAL} runs used of {TOTAL}" in html
    # duplicates (if the resumed sweep wrote any run twice) are reported, never double counted
    n_dup = len(keys) - len(set(keys))
    assert f"Duplicates dropped: {n_dup};" in html

    # the export: every run of the log, field by field, through Parquet (read back with pyarrow)
    cp = tools("export", str(out), "--out", str(tmp_path / "runs.parquet"))
    assert cp.returncode == 0 and cp.stderr == "", cp.stderr
    rows = pq.read_table(tmp_path / "runs.parquet").to_pylist()
    assert len(rows) == TOTAL
    by_key = {(r["level"], r["method_id"], r["current_index"], r["trial"]): r for r in rows}
    last = {(r.level, r.method_id, r.current_index, r.trial): r for r in results}   # the last copy of a run
    assert sorted(by_key) == sorted(last)
    for key, r in last.items():
        for f in r.__slots__:
            assert by_key[key][f] == getattr(r, f), (key, f)

    with open(tmp_path / "rep" / "scores_level1.csv") as fh:
        rows = {r["method"]: r for r in csv.DictReader(fh)}
    assert sorted(rows) == sorted(METHODS)
    exp = expected_scores(results)
    names = ["docked", "missed", "timeout", "stuck", "diverged"]
    for m in METHODS:
        mine = [r for r in results if r.method == m]
        assert int(rows[m]["runs"]) == len(mine) == TOTAL // len(METHODS)
        for code, name in enumerate(names):
            assert int(rows[m][name]) == sum(1 for r in mine if r.outcome == code), (m, name)
        assert float(rows[m]["score"]) == pytest.approx(exp[m], abs=2e-6), m
