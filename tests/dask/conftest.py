"""Helpers of the distributed-sweep tests (docs/distributed.md, "Tests").

ctest (tests/dask/CMakeLists.txt) sets DOCK_SWEEP_BIN to the build's dock-sweep and PYTHONPATH to
the build's libdock_sweep module. Without DOCK_SWEEP_BIN (a plain `pytest tests/dask`) the tests
that compare with dock-sweep are skipped; a missing module is an error, never a skip.
"""

import os
import signal
import socket
import struct
import subprocess
import sys
import time

import pytest

from libdock_tools._lcm.dock import run_result_t
from libdock_tools.constants import METHOD_NAMES

BIN = os.environ.get("DOCK_SWEEP_BIN", "")
needs_dock_sweep = pytest.mark.skipif(not BIN, reason="DOCK_SWEEP_BIN is not set (ctest sets it)")

# The small request of the tests: 3 levels x every method (8: 216 runs) x 3 x 3 currents x 1 trial,
# from a start 60 m before the station (short runs: about 10 ms each here).
REQUEST = ["--levels", "1,2,3", "--methods", "all", "--grid", "-0.4:0.4:0.4", "--trials", "1", "--start", "-60,0,0"]
TOTAL = 3 * len(METHOD_NAMES) * 9 * 1
# A smaller one for the crash tests: Level 1, two methods, 3 x 3 currents, 1 trial = 18 runs.
SMALL = ["--levels", "1", "--methods", "pure-pursuit,pgcc", "--grid", "-0.4:0.4:0.4", "--trials", "1",
         "--start", "-60,0,0"]
SMALL_TOTAL = 2 * 9


def load_results(path):
    """{identity: encoded result with wall_time_s = 0} of a results log, parsed here (28-byte
    big-endian header: sync, event number, timestamp, channel length, data length). Fails on a
    torn or foreign event and on a run that appears twice."""
    data = open(path, "rb").read() if os.path.exists(path) else b""
    out, pos = {}, 0
    while pos < len(data):
        assert len(data) - pos >= 28, f"{path}: torn header at byte {pos}"
        sync, _, _, chlen, dlen = struct.unpack_from(">IqqII", data, pos)
        assert sync == 0xEDA1DA01, f"{path}: bad sync word at byte {pos}"
        end = pos + 28 + chlen + dlen
        assert end <= len(data), f"{path}: torn event at byte {pos}"
        assert data[pos + 28:pos + 28 + chlen] == b"RUN_RESULT", f"{path}: foreign event at byte {pos}"
        r = run_result_t.decode(data[pos + 28 + chlen:end])
        key = (r.level, r.method_id, r.current_index, r.trial)
        assert key not in out, f"{path}: run {key} appears twice"
        r.wall_time_s = 0.0
        out[key] = r.encode()
        pos = end
    return out


def event_count(path):
    """Complete events at the start of a results log (a torn last event is not counted)."""
    data = open(path, "rb").read() if os.path.exists(path) else b""
    n = pos = 0
    while len(data) - pos >= 28:
        _, _, _, chlen, dlen = struct.unpack_from(">IqqII", data, pos)
        if pos + 28 + chlen + dlen > len(data):
            break
        pos += 28 + chlen + dlen
        n += 1
    return n


def driver_cmd(out, *args):
    return [sys.executable, "-m", "libdock_tools.cli", "sweep", "--out", str(out), *args]


def dock_sweep_cmd(out, *args):
    return [BIN, "--out", str(out), *args]


def run(cmd, timeout=300, env=None):
    return subprocess.run(cmd, capture_output=True, text=True, timeout=timeout, env={**os.environ, **(env or {})})


def start(cmd, env=None):
    """Starts a program in its own session (so that it and every process it starts can be killed at
    once), stderr to a pipe."""
    return subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True,
                            start_new_session=True, env={**os.environ, **(env or {})})


def wait_for_events(path, proc, at_least=1, timeout=120):
    """Waits until the results log holds at_least complete events (or the process ended)."""
    t0 = time.monotonic()
    while time.monotonic() - t0 < timeout:
        if event_count(path) >= at_least:
            return True
        if proc.poll() is not None:
            return False
        time.sleep(0.02)
    return False


def kill_session(proc):
    """SIGKILL to the process group of a program started by start(), then reap it."""
    try:
        os.killpg(proc.pid, signal.SIGKILL)
    except ProcessLookupError:
        pass
    proc.wait(timeout=30)
    err = proc.stderr.read()
    proc.stderr.close()
    return err


def children(pid):
    """Process ids of the direct children of pid (from /proc)."""
    out = []
    for d in os.listdir("/proc"):
        if d.isdigit():
            try:
                with open(f"/proc/{d}/stat") as fh:
                    fields = fh.read().rsplit(")", 1)[1].split()
                if int(fields[1]) == pid:
                    out.append(int(d))
            except (OSError, IndexError, ValueError):
                pass
    return out


def cmdline(pid):
    try:
        with open(f"/proc/{pid}/cmdline", "rb") as fh:
            return fh.read().replace(b"\0", b" ").decode()
    except OSError:
        return ""


def worker_pids(driver_pid):
    """The local cluster's worker processes: children of the driver started by multiprocessing's
    spawn (the resource tracker is left out)."""
    return [p for p in children(driver_pid) if "spawn_main" in cmdline(p)]


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _reference(tmp_path_factory, name, request, total):
    """dock-sweep's result set of a request (2 threads): (directory, {identity: result})."""
    if not BIN:
        pytest.skip("DOCK_SWEEP_BIN is not set (ctest sets it)")
    out = tmp_path_factory.mktemp(name) / "sweep"
    r = run(dock_sweep_cmd(out, *request, "--jobs", "2", "--quiet"))
    assert r.returncode == 0, r.stderr
    res = load_results(out / "results.lcmlog")
    assert len(res) == total
    return out, res


@pytest.fixture(scope="session")
def reference(tmp_path_factory):
    """dock-sweep's result set of REQUEST, computed once."""
    return _reference(tmp_path_factory, "reference", REQUEST, TOTAL)


@pytest.fixture(scope="session")
def small_reference(tmp_path_factory):
    """dock-sweep's result set of SMALL, computed once."""
    return _reference(tmp_path_factory, "small_reference", SMALL, SMALL_TOTAL)
