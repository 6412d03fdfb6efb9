"""The libdock_sweep binding (sil/python/sweep_module.cpp) against dock-sweep itself: the same
command-line code, the same manifest bytes, the same work list, the same runs, the same checked
writer; the GIL released while runs execute; the test-only abort hook."""

import os
import subprocess
import sys
import threading
import time

import pytest

import libdock_sweep as nat
from conftest import BIN, REQUEST, TOTAL, dock_sweep_cmd, load_results, needs_dock_sweep, run
from libdock_tools.constants import METHOD_NAMES


def line(*args):
    return nat.parse_sweep_line(["--out", "/nonexistent/never-created", *args])


# dock-sweep command lines it refuses with exit 2 (each message comes from its C++ code).
BAD_LINES = [
    ["--levels", "4", "--trials", "1"],
    ["--bogus", "--trials", "1"],
    ["--trials", "0"],
    ["--full", "--trials", "2"],
    ["--levels", "1"],
    ["--trials", "1", "--start", "-1,0,0"],
    ["--trials", "1", "--start", "-60,0"],
    ["--trials", "1", "--grid", "0.2:0.1:0.1"],
    ["--trials", "1", "--methods", "pure-pursuit", "--set", "pure-pursuit.no_such_param=1"],
    ["--trials", "1", "--log-run", "9:pgcc:1:1"],
    ["--trials", "1", "--station-estimate", "truth"],
]


@needs_dock_sweep
@pytest.mark.parametrize("args", BAD_LINES, ids=[" ".join(a) for a in BAD_LINES])
def test_refused_lines_get_dock_sweeps_message(tmp_path, args):
    out = tmp_path / "never"
    r = run(dock_sweep_cmd(out, *args))
    assert r.returncode == 2, r.stderr
    first = r.stderr.splitlines()[0]
    assert first.startswith("dock-sweep: ")
    with pytest.raises(nat.UsageError) as e:
        nat.parse_sweep_line(["--out", str(out), *args])
    assert str(e.value) == first[len("dock-sweep: "):]
    assert not out.exists()


def test_line_fields():
    ln = nat.parse_sweep_line(["--out", "d", *REQUEST, "--jobs", "3", "--force-new", "--quiet", "--throttle-ms", "7"])
    assert (ln.out_dir, ln.jobs, ln.force_new, ln.quiet, ln.throttle_ms) == ("d", 3, True, True, 7)
    assert not ln.log_failures and ln.log_runs == []
    r = ln.request
    assert r.run_count == TOTAL                   # 3 levels x every method x (3 x 3) currents x 1 trial
    assert r.levels == [1, 2, 3] and r.method_ids == sorted(METHOD_NAMES) and r.trials == 1
    assert r.currents_u_mps == [-0.4, 0.0, 0.4] == r.currents_v_mps
    full = line("--full").request
    assert full.run_count == 12150 * len(METHOD_NAMES)   # 3 x methods x 81 x 50
    assert line("--trials", "1", "--log-run", "2:sideslip:55:7").log_runs == ["2:sideslip:55:7"]


@needs_dock_sweep
def test_manifest_is_dock_sweeps_byte_for_byte(reference, tmp_path):
    ref_dir, _ = reference
    text = (ref_dir / "manifest.json").read_text()
    req = line(*REQUEST).request
    assert req.manifest_json() == text
    # written through the binding's directory: the same bytes on disk
    w = nat.WorkList(req)
    with nat.Directory(str(tmp_path / "new"), w) as d:
        assert d.resumed == 0 and len(d.missing()) == TOTAL
    assert (tmp_path / "new" / "manifest.json").read_bytes() == text.encode()
    # and read back into the same request
    back = nat.Request.from_manifest(text)
    assert back.differences(req) == [] and back.manifest_json() == text


def expected_order():
    """The work-list order docs/sweep.md states: trial-major, levels descending, methods as
    requested, currents by index (written out here, not taken from the code)."""
    return [(lvl, m, ci, 0) for lvl in (3, 2, 1) for m in sorted(METHOD_NAMES) for ci in range(9)]


@needs_dock_sweep
def test_work_list_is_dock_sweeps_order(tmp_path):
    w = nat.WorkList(line(*REQUEST).request)
    keys = [w.key(n) for n in range(len(w))]
    assert keys == expected_order()
    # one dock-sweep thread writes its results in work-list order
    out = tmp_path / "one"
    r = run(dock_sweep_cmd(out, *REQUEST, "--jobs", "1", "--quiet"))
    assert r.returncode == 0, r.stderr
    assert list(load_results(out / "results.lcmlog")) == keys
    assert w.key_text(0) == "3:pure-pursuit:0:0" and w.position_of("1:pgcc:4:0") == 2 * 9 * len(METHOD_NAMES) + 9 + 4
    assert w.position_of("1:pgcc:9:0") is None     # index 9 is off the 3 x 3 grid
    with pytest.raises(IndexError):
        w.key(len(w))


@needs_dock_sweep
def test_run_batch_gives_dock_sweeps_results(reference):
    _, ref = reference
    w = nat.WorkList(line(*REQUEST).request)
    positions = [0, 1, 70, 100, 188]               # Level 3, 2 and 1 runs
    got = nat.run_batch(w, positions)
    assert len(got) == len(positions)
    for n, b in zip(positions, got):
        r = load_one(b)
        assert (r.level, r.method_id, r.current_index, r.trial) == w.key(n)
        r.wall_time_s = 0.0
        assert r.encode() == ref[w.key(n)]
    with pytest.raises(IndexError):
        nat.run_batch(w, [TOTAL])


def load_one(b):
    from libdock_tools._lcm.dock import run_result_t
    return run_result_t.decode(b)


def test_append_checks_before_writing(tmp_path):
    w = nat.WorkList(line(*REQUEST).request)
    good = nat.run_batch(w, [5, 6])
    d = nat.Directory(str(tmp_path / "s"), w)
    log = tmp_path / "s" / "results.lcmlog"
    assert log.stat().st_size == 0
    bad_cases = [
        ([good[0], good[1]], [6, 5], "where run"),          # results of other positions
        ([good[0]], [5, 6], "1 results for 2 positions"),
        ([b"\x00" * 40], [5], "not one encoded"),
        ([good[0] + b"x"], [5], "not one encoded"),
    ]
    for results, positions, msg in bad_cases:
        with pytest.raises(ValueError, match=msg):
            d.append(results, positions)
        assert log.stat().st_size == 0                        # nothing written
    assert d.append(good, [5, 6]) == [load_one(good[0]).outcome, load_one(good[1]).outcome]
    size = log.stat().st_size
    assert size > 0 and d.done(5) and d.done(6) and not d.done(7)
    with pytest.raises(ValueError, match="already in the results log"):
        d.append([good[0]], [5])
    assert log.stat().st_size == size
    with pytest.raises(RuntimeError):                          # the lock: a second opener is refused
        nat.Directory(str(tmp_path / "s"), w)
    d.close()
    with nat.Directory(str(tmp_path / "s"), w) as again:      # read back by dock-sweep's reader
        assert again.resumed == 2 and again.missing(3) == [0, 1, 2]
    other = nat.WorkList(line(*REQUEST[:-2], "--start", "-80,0,0").request)
    with pytest.raises(nat.DirectoryRefused, match="holds a different sweep"):
        nat.Directory(str(tmp_path / "s"), other)


def test_runs_release_the_gil():
    """A batch of throttled runs in a thread: the main thread keeps running Python meanwhile."""
    w = nat.WorkList(line(*REQUEST).request)
    span = {}

    def work():
        span["t0"] = time.monotonic()
        nat.run_batch(w, list(range(10)), 30)   # 10 x 30 ms of sleep in C++, plus the runs
        span["t1"] = time.monotonic()

    ticks = []
    th = threading.Thread(target=work)
    th.start()
    while th.is_alive():
        ticks.append(time.monotonic())
        time.sleep(0.001)
    th.join()
    inside = [t for t in ticks if span["t0"] + 0.05 < t < span["t1"] - 0.05]
    assert span["t1"] - span["t0"] >= 0.3
    # with the GIL held for the whole call the main thread could not run at all inside it
    assert len(inside) >= 10, f"the main thread ran {len(inside)} times in {span['t1'] - span['t0']:.2f} s"


ABORT_SCRIPT = """
import sys, libdock_sweep as nat
ln = nat.parse_sweep_line(["--out", "x"] + sys.argv[1:])
w = nat.WorkList(ln.request)
nat.run_batch(w, [0])                     # another run: runs
print("first done", flush=True)
nat.run_batch(w, [0, 1, 2])               # holds the hook's run
print("not reached", flush=True)
"""


def test_abort_hook_is_test_only_and_exact(tmp_path):
    key = nat.WorkList(line(*REQUEST).request).key_text(1)
    env = {**os.environ, nat.ABORT_RUN_VARIABLE: key}
    r = subprocess.run([sys.executable, "-c", ABORT_SCRIPT, *REQUEST], capture_output=True, text=True, env=env,
                       cwd=tmp_path, timeout=120)
    assert r.returncode == -6, r.stderr          # SIGABRT
    assert r.stdout == "first done\n"
    assert not list(tmp_path.glob("core*"))
    env[nat.ABORT_RUN_VARIABLE] = "not-a-key"
    r = subprocess.run([sys.executable, "-c", ABORT_SCRIPT, *REQUEST], capture_output=True, text=True, env=env,
                       timeout=120)
    assert r.returncode == 1 and f"ValueError: {nat.ABORT_RUN_VARIABLE}: " in r.stderr


def test_pil_line_is_refused_by_the_distributed_driver():
    # --pil runs one QEMU per run on the machine of dock-sweep: the binding's line refuses it
    # instead of running the host library under a manifest that would say "pil"
    with pytest.raises(nat.UsageError, match="--pil: .*use dock-sweep --pil"):
        nat.parse_sweep_line(["--out", "d", *REQUEST, "--pil"])
