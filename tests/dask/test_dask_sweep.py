"""dock-tools sweep on a local Dask cluster (127.0.0.1) against dock-sweep: the same result set,
a worker killed mid-sweep, a run that kills its worker twice, a scheduler that does not answer,
dock-sweep's refusals and messages, the network rule, SIGINT."""

import http.client
import json
import os
import re
import signal
import socket
import subprocess
import sys
import time
import urllib.error
import urllib.request

import psutil
import pytest

import libdock_sweep as nat
from conftest import (REQUEST, SMALL, SMALL_TOTAL, TOTAL, dock_sweep_cmd, driver_cmd, event_count, free_port,
                      kill_session, load_results, needs_dock_sweep, run, start, wait_for_events, worker_pids)


@needs_dock_sweep
def test_local_cluster_gives_dock_sweeps_result_set(reference, tmp_path):
    ref_dir, ref = reference
    out = tmp_path / "dask"
    r = run(driver_cmd(out, *REQUEST))
    assert r.returncode == 0, r.stderr
    assert load_results(out / "results.lcmlog") == ref                  # order and wall time ignored
    assert (out / "manifest.json").read_bytes() == (ref_dir / "manifest.json").read_bytes()
    last = r.stderr.strip().splitlines()[-1]
    assert re.match(rf"dock-tools sweep: {TOTAL}/{TOTAL} runs finished \(0 resumed, {TOTAL} run now\) in [0-9.]+ s "
                    r"wall, [0-9.]+ runs/s, 2 Dask workers", last), last
    assert re.search(rf"^dock-tools sweep: {TOTAL}/{TOTAL} runs \(100\.0%\), [0-9.]+ runs/s, ETA 0s$", r.stderr, re.M)
    # a finished sweep: nothing runs, no cluster is started, the log stays as it is
    before = (out / "results.lcmlog").read_bytes()
    r = run(driver_cmd(out, *REQUEST, "--quiet"))
    assert r.returncode == 0 and f"({TOTAL} resumed, 0 run now)" in r.stderr and "no workers needed" in r.stderr, r.stderr
    assert (out / "results.lcmlog").read_bytes() == before


def listening(pids):
    """(address, port) of every listening TCP socket of the given processes."""
    out = []
    for pid in pids:
        try:
            conns = psutil.Process(pid).net_connections(kind="inet")
        except psutil.Error:
            continue
        out += [c.laddr for c in conns if c.status == psutil.CONN_LISTEN]
    return out


def http_status(port, path):
    """The HTTP status of GET path on 127.0.0.1:port, None when the port does not speak HTTP."""
    try:
        with urllib.request.urlopen(f"http://127.0.0.1:{port}{path}", timeout=5) as r:
            return r.status
    except urllib.error.HTTPError as e:
        return e.code
    except (OSError, http.client.HTTPException):
        return None


@needs_dock_sweep
def test_worker_killed_mid_sweep_loses_only_its_batch(reference, tmp_path):
    _, ref = reference
    out = tmp_path / "dask"
    proc = start(driver_cmd(out, *REQUEST, "--throttle-ms", "20"))
    try:
        assert wait_for_events(out / "results.lcmlog", proc), "the sweep ended before its first results"
        workers = worker_pids(proc.pid)
        assert len(workers) == 2, workers                # one single-threaded worker process per core
        # the network rule: the scheduler, nannies and workers listen on loopback only, no dashboard
        socks = listening([proc.pid, *workers])
        assert socks and all(a.ip == "127.0.0.1" for a in socks), socks
        assert all(a.port != 8787 for a in socks), socks
        for a in socks:                                  # no HTTP pages either (Dask's routes emptied)
            assert http_status(a.port, "/metrics") in (None, 404) and http_status(a.port, "/json/identity.json") \
                in (None, 404)
        os.kill(workers[0], signal.SIGKILL)
        t0 = time.monotonic()                            # its nanny starts a new worker process
        while not set(worker_pids(proc.pid)) - set(workers) and time.monotonic() - t0 < 30 and proc.poll() is None:
            time.sleep(0.05)
        restarted = bool(set(worker_pids(proc.pid)) - set(workers))
        err = proc.stderr.read()
        rc = proc.wait(timeout=300)
    finally:
        if proc.poll() is None:
            kill_session(proc)
    assert rc == 0, err
    assert restarted, err
    lost = re.findall(r"worker tcp://127\.0\.0\.1:\d+ [a-z ]+ while it held (\d+) runs? from \S+: retrying them one "
                      r"at a time", err)
    # A worker holds one batch, except in the few milliseconds between two (then it loses none):
    # one batch is ceil(TOTAL / (4 x 2)) runs at most (27 for the 216 runs).
    assert len(lost) <= 1 and all(1 <= int(n) <= -(-TOTAL // 8) for n in lost), err
    assert load_results(out / "results.lcmlog") == ref   # no run lost, none twice


@needs_dock_sweep
def test_run_that_kills_its_worker_once_is_retried_alone(reference, tmp_path):
    """The retry path forced (the SIGKILL test above may land between two batches and lose none):
    a run that kills its worker once (the abort hook, once) loses exactly its batch; the batch's
    runs are retried one per task and the result set is dock-sweep's."""
    _, ref = reference
    out = tmp_path / "dask"
    key = nat.WorkList(nat.parse_sweep_line(["--out", "x", *REQUEST]).request).key_text(30)
    r = run(driver_cmd(out, *REQUEST), env={nat.ABORT_RUN_VARIABLE: key,
                                            nat.ABORT_ONCE_VARIABLE: str(tmp_path / "aborted-once")})
    assert r.returncode == 0, r.stderr
    assert (tmp_path / "aborted-once").exists()         # the hook did fire
    lost = re.findall(r"worker tcp://127\.0\.0\.1:\d+ [a-z ]+ while it held (\d+) runs? from \S+: retrying them one "
                      r"at a time", r.stderr)
    # one batch lost: at most ceil(189 / (4 x 2)) = 24 runs, and at least the run at position 30
    assert len(lost) == 1 and 1 <= int(lost[0]) <= 24, r.stderr
    assert "killed its worker twice" not in r.stderr
    assert load_results(out / "results.lcmlog") == ref   # no run lost, none twice


@needs_dock_sweep
def test_run_that_kills_its_worker_twice_stops_the_sweep(small_reference, tmp_path):
    _, ref = small_reference
    out = tmp_path / "dask"
    key = nat.WorkList(nat.parse_sweep_line(["--out", "x", *SMALL]).request).key_text(7)
    r = run(driver_cmd(out, *SMALL), env={nat.ABORT_RUN_VARIABLE: key})
    assert r.returncode == 1, r.stderr
    assert f"stopped on an error: run {key} killed its worker twice" in r.stderr, r.stderr
    assert "retrying them one at a time" in r.stderr
    got = load_results(out / "results.lcmlog")          # what is written is whole and valid
    level, method, ci, trial = key.split(":")
    assert all(k[2:] != (int(ci), int(trial)) or k[1] != 1 for k in got)   # 7 is pure-pursuit, current 7
    assert len(got) < SMALL_TOTAL
    assert all(ref[k] == v for k, v in got.items())
    # dock-sweep resumes the stopped sweep to the reference's result set
    r = run(dock_sweep_cmd(out, *SMALL, "--quiet"))
    assert r.returncode == 0, r.stderr
    assert f"resuming {out}: {len(got)} of {SMALL_TOTAL} runs already finished" in r.stderr
    assert load_results(out / "results.lcmlog") == ref


@pytest.fixture
def cluster_factory(tmp_path):
    """Starts a scheduler and a worker host with two single-threaded worker processes with Dask's
    own command line, as docs/distributed.md says, on 127.0.0.1 only; returns (scheduler file,
    processes). pythonpath: the workers' PYTHONPATH (default: the tests' own)."""
    dask = os.path.join(os.path.dirname(sys.executable), "dask")
    loopback = ["--host", "127.0.0.1", "--no-dashboard", "--dashboard-address", "127.0.0.1:0"]
    procs = []

    def make(pythonpath=None):
        sfile = tmp_path / f"scheduler-{len(procs)}.json"
        procs.append(start([dask, "scheduler", "--port", "0", "--scheduler-file", str(sfile), *loopback]))
        t0 = time.monotonic()
        while not (sfile.exists() and sfile.stat().st_size > 0) and time.monotonic() - t0 < 60:
            time.sleep(0.1)
        assert sfile.exists(), "the scheduler did not start"
        env = {"PYTHONPATH": pythonpath} if pythonpath else None
        procs.append(start([dask, "worker", "--scheduler-file", str(sfile), "--nworkers", "2", "--nthreads", "1",
                            *loopback], env=env))
        return sfile, procs[-2:]

    try:
        yield make
    finally:
        for p in procs:
            kill_session(p)


@pytest.fixture
def running_cluster(cluster_factory):
    return cluster_factory()


@needs_dock_sweep
def test_running_cluster_by_address_and_by_scheduler_file(reference, running_cluster, tmp_path):
    _, ref = reference
    sfile, procs = running_cluster
    address = json.loads(sfile.read_text())["address"]
    out = tmp_path / "dask"
    r = run(driver_cmd(out, *REQUEST, "--scheduler", address))
    assert r.returncode == 0, r.stderr
    assert load_results(out / "results.lcmlog") == ref
    assert "2 Dask workers, 2 threads" in r.stderr, r.stderr
    r = run(driver_cmd(out, *REQUEST, "--scheduler-file", str(sfile), "--force-new", "--quiet"))
    assert r.returncode == 0, r.stderr
    assert (out / "results.lcmlog.old-1").exists() and (out / "manifest.json.old-1").exists()
    assert load_results(out / "results.lcmlog") == ref
    pids = []
    for p in procs:                                      # scheduler, worker host, nannies, workers
        pids += [p.pid] + [c.pid for c in psutil.Process(p.pid).children(recursive=True)]
    socks = listening(pids)
    assert socks and all(a.ip == "127.0.0.1" for a in socks), socks


@needs_dock_sweep
def test_host_with_another_build_is_refused_at_its_first_batch(cluster_factory, tmp_path):
    """Workers that import another build of libdock_sweep (its runs are the sweep tests' fake
    ones): the driver recomputes the host's first result, finds it different, writes nothing."""
    fake = os.environ.get("LIBDOCK_SWEEP_FAKE_MODULE_DIR")
    if not fake:
        pytest.skip("LIBDOCK_SWEEP_FAKE_MODULE_DIR is not set (ctest sets it)")
    sfile, _ = cluster_factory(pythonpath=fake)
    out = tmp_path / "dask"
    r = run(driver_cmd(out, *SMALL, "--scheduler-file", str(sfile)))
    assert r.returncode == 1, r.stderr
    assert re.search(r"stopped on an error: worker tcp://127\.0\.0\.1:\d+ computed run \S+ differently from this "
                     r"machine \(its build or its libraries differ\); nothing from host 127\.0\.0\.1 was written",
                     r.stderr), r.stderr
    assert event_count(out / "results.lcmlog") == 0 and (out / "results.lcmlog").stat().st_size == 0


def test_scheduler_that_does_not_answer_is_an_error_in_bounded_time(tmp_path):
    closed = free_port()
    silent = socket.socket()
    silent.bind(("127.0.0.1", 0))
    silent.listen(8)                                     # accepts connections, never says a word
    try:
        for port in (closed, silent.getsockname()[1]):
            out = tmp_path / f"never-{port}"
            address = f"tcp://127.0.0.1:{port}"
            t0 = time.monotonic()
            r = run(driver_cmd(out, *SMALL, "--scheduler", address, "--connect-timeout", "3"), timeout=120)
            took = time.monotonic() - t0
            assert r.returncode == 4, r.stderr
            assert f"no Dask scheduler answers at {address} within 3 s" in r.stderr, r.stderr
            assert len(r.stderr.strip().splitlines()) == 1 and "Traceback" not in r.stderr
            assert took < 30, took
            assert not out.exists()                      # nothing written
    finally:
        silent.close()


@needs_dock_sweep
@pytest.mark.parametrize("args, message", [
    (["--levels", "4", "--trials", "1"], "--levels: '4' is not 1, 2 or 3"),
    (["--trials", "1", "--scheduler", "10.0.0.1"], "--scheduler: '10.0.0.1' is not 'local' or PROTOCOL://HOST:PORT"),
    (["--trials", "1", "--scheduler", "tcp://127.0.0.1:1", "--jobs", "2"], "--jobs: sets the worker processes"),
    (["--trials", "1", "--log-run", "1:pgcc:0:0"], "--log-failures / --log-run: per-run event logs"),
    (["--trials", "1", "--batch-size", "0"], "--batch-size: '0' is not an integer in 1..1000000"),
    (["--trials", "1", "--levels", ""], "--levels: an empty value (leave the option out for its default)"),
    (["--trials", "1", "--grid-u", " "], "--grid-u: an empty value (leave the option out for its default)"),
])
def test_usage_errors(tmp_path, args, message):
    out = tmp_path / "never"
    r = run(driver_cmd(out, *args))
    assert r.returncode == 2, r.stderr
    assert r.stderr.splitlines()[0] == f"dock-tools sweep: {message}" or \
        r.stderr.splitlines()[0].startswith(f"dock-tools sweep: {message}"), r.stderr
    assert not out.exists()
    if args[0] == "--levels":                            # dock-sweep's own message, word for word
        d = run(dock_sweep_cmd(out, *args))
        assert d.returncode == 2 and d.stderr.splitlines()[0] == f"dock-sweep: {message}"


@needs_dock_sweep
def test_directory_of_another_sweep_is_refused_like_dock_sweep(reference, tmp_path):
    ref_dir, _ = reference
    other = [a if a != "-60,0,0" else "-80,0,0" for a in REQUEST]
    before = (ref_dir / "results.lcmlog").read_bytes()
    d = run(dock_sweep_cmd(ref_dir, *other))
    r = run(driver_cmd(ref_dir, *other))
    assert d.returncode == 3 and r.returncode == 3, r.stderr
    assert "start: manifest -60,0,0deg, request -80,0,0deg" in d.stderr
    assert r.stderr.replace("dock-tools sweep: ", "") == d.stderr.replace("dock-sweep: ", ""), (r.stderr, d.stderr)
    assert (ref_dir / "results.lcmlog").read_bytes() == before


@needs_dock_sweep
def test_sigint_lets_the_runs_in_progress_finish(reference, tmp_path):
    """SIGINT to the whole process group, as a Ctrl-C at a terminal: the workers ignore it (also
    one its nanny started anew after a kill), the driver hands out nothing new, writes what is
    running, exits 1; the same command resumes."""
    _, ref = reference
    out = tmp_path / "dask"
    proc = start(driver_cmd(out, *REQUEST, "--throttle-ms", "50"))   # about 6 s of sweep: SIGINT lands before its end
    try:
        assert wait_for_events(out / "results.lcmlog", proc)
        first = worker_pids(proc.pid)
        os.kill(first[0], signal.SIGKILL)
        t0 = time.monotonic()
        while not set(worker_pids(proc.pid)) - set(first) and time.monotonic() - t0 < 30:
            time.sleep(0.05)
        new = set(worker_pids(proc.pid)) - set(first)
        assert new, "no new worker"
        time.sleep(1.0)                                  # the new worker has joined and set itself up
        os.killpg(proc.pid, signal.SIGINT)
        err = proc.stderr.read()
        rc = proc.wait(timeout=120)
    finally:
        if proc.poll() is None:
            kill_session(proc)
    assert rc == 1, err
    assert "runs not done (interrupted); run the same command again to resume" in err, err
    assert len(re.findall("retrying them one at a time", err)) <= 1, err    # the kill's batch, no more
    assert "killed its worker twice" not in err, err
    n = event_count(out / "results.lcmlog")
    got = load_results(out / "results.lcmlog")           # whole events only
    assert 0 < n == len(got) < TOTAL
    r = run(driver_cmd(out, *REQUEST, "--quiet"))
    assert r.returncode == 0, r.stderr
    assert load_results(out / "results.lcmlog") == ref


@pytest.mark.parametrize("args, message", [
    (["--worker-wait", "nan"], "--worker-wait: 'nan' is not a number of seconds in (0, 604800]"),
    (["--worker-wait", "-1"], "--worker-wait: '-1' is not a number of seconds in (0, 604800]"),
    (["--worker-wait", "inf"], "--worker-wait: 'inf' is not a number of seconds in (0, 604800]"),
    (["--connect-timeout", "inf"], "--connect-timeout: 'inf' is not a number of seconds in (0, 3600]"),
    (["--connect-timeout", "-5"], "--connect-timeout: '-5' is not a number of seconds in (0, 3600]"),
    (["--connect-timeout", "nan"], "--connect-timeout: 'nan' is not a number of seconds in (0, 3600]"),
    (["--connect-timeout", "0"], "--connect-timeout: '0' is not a number of seconds in (0, 3600]"),
    (["--connect-timeout", "x" * 100000], "--connect-timeout: '" + "x" * 64 + "... (100000 characters)' is not a"),
    (["--batch-size", "1e9"], "--batch-size: '1e9' is not an integer in 1..1000000"),
    (["--scheduler", "inproc://127.0.0.1/1/2:8786"], "--scheduler: 'inproc://127.0.0.1/1/2:8786': protocol 'inproc' is not"),
    (["--scheduler", "tcp://h:1", "--dashboard"], "--dashboard: serves the local cluster's dashboard"),
    (["--dashboard", "nonsense"], "--dashboard: 'nonsense' is not HOST:PORT"),
])
def test_driver_option_values_are_refused_by_name(tmp_path, args, message):
    """Each used to hang (nan), be accepted (-1), or fail later without naming the option (inf:
    OverflowError; -5: "could not convert string to float: '1-5.0'", exit 4; inproc: "not enough
    values to unpack")."""
    out = tmp_path / "never"
    t0 = time.monotonic()
    r = run(driver_cmd(out, "--trials", "1", *args), timeout=60)
    assert r.returncode == 2, r.stderr
    first = r.stderr.splitlines()[0]
    assert first.startswith(f"dock-tools sweep: {message}"), r.stderr
    assert len(first) < 300 and "Traceback" not in r.stderr
    assert not out.exists() and time.monotonic() - t0 < 30


def test_dashboard_without_bokeh_is_refused(tmp_path):
    """It ran the sweep without the dashboard it was asked for, saying nothing."""
    import importlib.util
    if importlib.util.find_spec("bokeh") is not None:
        pytest.skip("bokeh is installed here: the dashboard can be served")
    out = tmp_path / "never"
    r = run(driver_cmd(out, "--trials", "1", "--dashboard"), timeout=60)
    assert r.returncode == 2 and "--dashboard: Dask's dashboard needs the bokeh package" in r.stderr, r.stderr
    assert not out.exists()


def test_scheduler_file_missing_garbage_or_not_a_schedulers(tmp_path):
    """A missing file: waited for --connect-timeout, then named (it blamed the handshake); garbage or
    {} named as not a scheduler file (it said "AssertionError: ")."""
    out = tmp_path / "never"
    t0 = time.monotonic()
    r = run(driver_cmd(out, *SMALL, "--scheduler-file", str(tmp_path / "absent.json"), "--connect-timeout", "2"),
            timeout=60)
    took = time.monotonic() - t0
    assert r.returncode == 4 and f"--scheduler-file {tmp_path / 'absent.json'}: no such file after 2 s" in r.stderr, \
        r.stderr
    assert "handshake" not in r.stderr and 2 <= took < 30
    for name, text, why in (("garbage.json", "garbage\n", "not JSON"), ("empty.json", "{}", 'no "address"'),
                            ("list.json", "[1]", 'no "address"'),
                            ("inproc.json", '{"address": "inproc://10.0.0.1/7/1"}', "its address")):
        (tmp_path / name).write_text(text)
        r = run(driver_cmd(out, *SMALL, "--scheduler-file", str(tmp_path / name)), timeout=60)
        assert r.returncode == 2, r.stderr
        assert f"--scheduler-file {tmp_path / name}: " in r.stderr and why in r.stderr, r.stderr
        assert "AssertionError" not in r.stderr and "Traceback" not in r.stderr
    assert not out.exists()


@needs_dock_sweep
@pytest.mark.parametrize("signum", [signal.SIGINT, signal.SIGTERM])
def test_signal_during_start_up_stops_the_sweep(reference, tmp_path, signum):
    """A signal while the driver starts (its imports, the directory read back, the local cluster
    spawning its workers) stops the sweep before or soon after its first runs, exit 1, with the
    message; before, a SIGINT 0.7-1.0 s in was lost (the sweep ran to its end, exit 0) and a SIGTERM
    killed the driver silently (exit 143)."""
    _, ref = reference
    for extra in (0.1, 0.5, 0.9):
        # Python's own start-up (the interpreter, the driver's modules imported) comes first and is
        # not the driver's to handle: the delays count from its length, measured just before (on
        # this loaded machine it took from 0.15 to more than 0.3 s)
        t0 = time.monotonic()
        subprocess.run([sys.executable, "-c", "import libdock_tools.cli, libdock_tools.dask_sweep"], check=True)
        delay = time.monotonic() - t0 + extra
        out = tmp_path / f"sig-{extra}"
        # 189 runs at 50 ms each on 2 workers: about 5 s after the cluster started
        proc = start(driver_cmd(out, *REQUEST, "--throttle-ms", "50"))
        time.sleep(delay)
        assert proc.poll() is None, "the sweep ended before the signal"
        proc.send_signal(signum)
        try:
            err = proc.communicate(timeout=120)[1]
        finally:
            if proc.poll() is None:
                kill_session(proc)
        assert proc.returncode == 1, (delay, proc.returncode, err)
        assert "(interrupted)" in err or "dock-tools sweep: interrupted" in err, (delay, err)
        assert "Traceback" not in err
        got = load_results(out / "results.lcmlog") if (out / "results.lcmlog").exists() else {}
        assert len(got) < TOTAL and all(ref[k] == v for k, v in got.items()), delay
    r = run(driver_cmd(out, *REQUEST, "--quiet"))       # the same command resumes it
    assert r.returncode == 0, r.stderr
    assert load_results(out / "results.lcmlog") == ref


@needs_dock_sweep
def test_scheduler_killed_mid_sweep_is_one_line_and_its_own_code(reference, cluster_factory, tmp_path):
    """The scheduler of a running cluster killed while the sweep runs: it printed a 30-line Dask
    traceback and "unexpected FuturesCancelledError", exit 2. Now: no Dask log line, the loss named
    with the scheduler's address, exit 5; what was written is whole and dock-sweep resumes it."""
    _, ref = reference
    sfile, procs = cluster_factory()
    address = json.loads(sfile.read_text())["address"]
    out = tmp_path / "dask"
    proc = start(driver_cmd(out, *REQUEST, "--scheduler-file", str(sfile), "--throttle-ms", "20",
                            "--connect-timeout", "3"))
    try:
        assert wait_for_events(out / "results.lcmlog", proc), "the sweep ended before its first results"
        os.killpg(procs[0].pid, signal.SIGKILL)          # the scheduler
        err = proc.communicate(timeout=120)[1]
    finally:
        if proc.poll() is None:
            kill_session(proc)
    assert proc.returncode == 5, err
    lines = err.strip().splitlines()
    assert all(x.startswith("dock-tools sweep: ") for x in lines), err    # no Dask log lines, no traceback
    assert re.search(rf"^dock-tools sweep: error: lost the Dask scheduler at {re.escape(address)} \(no answer for "
                     rf"\d+ s\); the \d+ runs written are kept, \d+ not done: run the same command again to resume$",
                     err, re.M), err
    got = load_results(out / "results.lcmlog")
    assert 0 < len(got) < TOTAL and all(ref[k] == v for k, v in got.items())
    r = run(dock_sweep_cmd(out, *REQUEST, "--quiet"))
    assert r.returncode == 0, r.stderr
    assert load_results(out / "results.lcmlog") == ref


# A region study (docs/regions.md) is a request kind of the same engine: the Dask driver runs it
# unchanged. Level 1 and 3, hold, currents (0, 0) and (0, 0.3), 3 offsets x 2 headings: 24 runs.
REGION = ["--kind", "entrance-region", "--levels", "1,3", "--grid-u", "0", "--grid-v", "0,0.3",
          "--start-offsets", "-0.5:0.5:0.5", "--start-headings", "-10,10"]


@needs_dock_sweep
def test_region_study_gives_dock_sweeps_result_set(tmp_path):
    ref_dir = tmp_path / "ref"
    r = run(dock_sweep_cmd(ref_dir, *REGION, "--jobs", "2", "--quiet"))
    assert r.returncode == 0, r.stderr
    out = tmp_path / "dask"
    r = run(driver_cmd(out, *REGION))
    assert r.returncode == 0, r.stderr
    ref = load_results(ref_dir / "results.lcmlog")
    assert len(ref) == 24 and load_results(out / "results.lcmlog") == ref
    assert (out / "manifest.json").read_bytes() == (ref_dir / "manifest.json").read_bytes()
    assert sorted({k[3] for k in ref}) == list(range(6))  # trial = start index (6 states, one trial each)
