"""dock-tools sweep: dock-sweep's Monte Carlo sweep on a Dask distributed cluster (docs/distributed.md).

The command takes dock-sweep's command line and hands it to dock-sweep's own C++ code through the
libdock_sweep binding (sil/python/sweep_module.cpp): the request, the work list and the results
directory (lock, manifest written or verified, results log read back and repaired, the checked
writer) are dock-sweep's, so a directory started by either program is resumed by the other. This
module starts or reaches the cluster, prints the progress and the summary and handles signals; the
batches and their failures are the driver's (dask_driver.py).
"""

from __future__ import annotations

import logging
import math
import os
import signal
import sys
import threading
import time

from .dask_driver import (DEFAULT_WORKER_WAIT_S, MAX_BATCH, PROGRAM, Driver, Outcome, SweepSetupError,  # noqa: F401
                          _one_line, native, say)

# Exit codes: dock-sweep's (sil/apps/sweep_cli.hpp), and one for the cluster.
EXIT_OK = 0          # every run of the request is in the results log
EXIT_RUNS = 1        # a run failed, a run killed its worker twice, or the sweep was interrupted
EXIT_USAGE = 2       # unknown option, malformed value, a request the checks refuse
EXIT_DIRECTORY = 3   # results directory refused (nothing changed) or an I/O error
EXIT_CLUSTER = 4     # the scheduler did not answer, or the local cluster could not start

DEFAULT_CONNECT_TIMEOUT_S = 10.0
HANDSHAKE_GRACE_S = 2.0   # after the connect timeout, for the scheduler's handshake


class UsageError(Exception):
    """A command-line error of the driver's own options (exit 2)."""


# --- progress -------------------------------------------------------------------------------

def format_duration(s):
    """As dock-sweep prints an ETA: 42s, 6m05s, 6h48m; "?" when unknown."""
    if s is None or not math.isfinite(s) or s < 0:
        return "?"
    t = int(round(s))
    if t >= 3600:
        return f"{t // 3600}h{(t % 3600) // 60:02d}m"
    if t >= 60:
        return f"{t // 60}m{t % 60:02d}s"
    return f"{t}s"


class Progress:
    """The progress line on stderr: up to 4 times a second in place on a terminal, else every 10 s."""

    def __init__(self, total, resumed, enabled, stream=None):
        self.total, self.resumed, self.enabled = total, resumed, enabled
        self.stream = stream or sys.stderr
        self.tty = self.stream.isatty()
        self.t0 = time.monotonic()
        self.last = -math.inf
        self.executed = 0

    def line(self):
        el = time.monotonic() - self.t0
        finished = self.resumed + self.executed
        rate = self.executed / el if el > 0 else 0.0
        eta = "0s" if finished == self.total else format_duration((self.total - finished) / rate if rate > 0 else None)
        pct = 100.0 * finished / self.total if self.total else 100.0
        return f"{PROGRAM}: {finished}/{self.total} runs ({pct:.1f}%), {rate:.2f} runs/s, ETA {eta}"

    def tick(self, final=False):
        if not self.enabled:
            return
        now = time.monotonic()
        if not final and now - self.last < (0.25 if self.tty else 10.0):
            return
        self.last = now
        if self.tty:
            self.stream.write("\r" + self.line() + "\033[K" + ("\n" if final else ""))
        else:
            self.stream.write(self.line() + "\n")
        self.stream.flush()


# --- the cluster ----------------------------------------------------------------------------

def local_worker_count():
    try:
        return len(os.sched_getaffinity(0))
    except (AttributeError, OSError):
        return os.cpu_count() or 1


def quiet_dask_logs(quiet):
    """Dask's own log lines in the driver process: only CRITICAL ones when quiet (the driver
    reports every worker loss and retry itself), else WARNING and above."""
    level = logging.CRITICAL if quiet else logging.WARNING
    for name in ("distributed", "asyncio"):
        logging.getLogger(name).setLevel(level)
    return level


def _ignore_interrupt_plugin():
    from distributed.diagnostics.plugin import WorkerPlugin

    class IgnoreInterrupt(WorkerPlugin):
        """Local workers ignore SIGINT (a Ctrl-C at the terminal is for the driver), also when a
        nanny starts one anew after the first were spawned."""
        name = "dock-ignore-sigint"

        def setup(self, worker):
            if threading.current_thread() is threading.main_thread():
                signal.signal(signal.SIGINT, signal.SIG_IGN)

    return IgnoreInterrupt()


def start_local_cluster(n_workers, dashboard, log_level=logging.CRITICAL):
    """A LocalCluster on 127.0.0.1: n_workers single-threaded worker processes (each restarted by
    its nanny if it dies), no dashboard unless asked for. SIGINT is ignored while the workers are
    spawned, and by each worker (a plugin, so also by one its nanny starts later), so that a Ctrl-C
    at the terminal reaches the driver only (which then lets the runs in progress finish)."""
    import dask
    from distributed import Client, LocalCluster
    scheduler_kwargs = {}
    if dashboard is None:
        # Without the dashboard Dask still serves HTTP pages (metrics, JSON, health) on port 8787 of
        # the scheduler and on each worker: none of them, and no fixed port.
        dask.config.set({"distributed.scheduler.http.routes": [], "distributed.worker.http.routes": []})
        scheduler_kwargs["dashboard_address"] = "127.0.0.1:0"
    previous = signal.signal(signal.SIGINT, signal.SIG_IGN)
    try:
        cluster = LocalCluster(n_workers=n_workers, threads_per_worker=1, processes=True, host="127.0.0.1",
                               dashboard_address=dashboard, silence_logs=log_level,
                               scheduler_kwargs=scheduler_kwargs)
        client = Client(cluster)
        client.register_plugin(_ignore_interrupt_plugin())
    except Exception as exc:  # noqa: BLE001 - any failure to start is one message
        raise SweepSetupError(f"the local Dask cluster did not start ({type(exc).__name__}: {exc})") from None
    finally:
        signal.signal(signal.SIGINT, previous)
    return client, cluster


def connect(address, scheduler_file, timeout_s):
    """A client of a running scheduler (tcp://HOST:PORT, or a scheduler file); SweepSetupError when it
    does not answer within timeout_s."""
    from distributed import Client
    where = address or f"the scheduler of {scheduler_file}"
    box = {}

    def attempt():
        try:
            if scheduler_file:
                box["client"] = Client(scheduler_file=scheduler_file, timeout=timeout_s)
            else:
                box["client"] = Client(address, timeout=timeout_s)
        except Exception as exc:  # noqa: BLE001 - reported below
            box["error"] = exc

    # Dask bounds the TCP connection by the timeout but not its handshake: a port that accepts and
    # stays silent would hold Client() for ever, so the attempt runs in a thread with a deadline.
    th = threading.Thread(target=attempt, name="dock-connect", daemon=True)
    th.start()
    th.join(timeout_s + HANDSHAKE_GRACE_S)
    hint = "start one (dask scheduler; docs/distributed.md) or use --scheduler local"
    if th.is_alive():
        raise SweepSetupError(f"no Dask scheduler answers at {where} within {timeout_s:g} s (the connection opened "
                              f"but no Dask handshake came back); {hint}")
    exc = box.get("error")
    if isinstance(exc, (OSError, TimeoutError)):
        raise SweepSetupError(f"no Dask scheduler answers at {where} within {timeout_s:g} s ({_one_line(exc)}); "
                              f"{hint}")
    if exc is not None:
        raise SweepSetupError(f"{where}: {_one_line(exc)}")
    return box["client"]


def check_scheduler_address(text):
    """'local' or PROTOCOL://HOST:PORT; UsageError otherwise."""
    if text == "local":
        return text
    proto, sep, rest = text.partition("://")
    host, colon, port = rest.rpartition(":")
    if not sep or not proto or not colon or not host or not port.isdigit() or not 0 < int(port) < 65536:
        raise UsageError(f"--scheduler: '{text}' is not 'local' or PROTOCOL://HOST:PORT (e.g. tcp://10.0.0.5:8786)")
    return text


# --- signals --------------------------------------------------------------------------------

class Stop:
    """SIGINT / SIGTERM: the first one stops new batches (the runs in progress finish and are
    written), a second one ends the driver at once (what is on disk stays valid)."""

    def __init__(self):
        self.requested = False
        self.previous = {}

    def __enter__(self):
        for s in (signal.SIGINT, signal.SIGTERM):
            self.previous[s] = signal.signal(s, self._handle)
        return self

    def __exit__(self, *exc):
        for s, h in self.previous.items():
            signal.signal(s, h)

    def _handle(self, signum, frame):
        if self.requested:
            say("second signal: stopped at once; the results written so far are kept, run the same command "
                "again to resume")
            os._exit(EXIT_RUNS)  # the local cluster's worker processes end with the driver
        self.requested = True


# --- the command ----------------------------------------------------------------------------

def _summary(resumed, total, result, wall_s, resumed_outcomes, where):
    counts = dict(resumed_outcomes)
    for c, n in result.outcomes.items():
        counts[c] = counts.get(c, 0) + n
    nat = native()
    outcomes = ", ".join(f"{nat.outcome_name(c)} {n}" for c, n in sorted(counts.items()))
    rate = result.executed / wall_s if wall_s > 0 else 0.0
    line = (f"{resumed + result.executed}/{total} runs finished ({resumed} resumed, {result.executed} run now) in "
            f"{wall_s:.1f} s wall, {rate:.2f} runs/s, {where}")
    say(line + (f"; {outcomes}" if outcomes else ""))


def _dock_sweep_message(line):
    return line[len("dock-sweep: "):] if line.startswith("dock-sweep: ") else line


def main(opts, sweep_args, client=None):
    """Runs `dock-tools sweep`; opts: the driver's own options (argparse namespace), sweep_args:
    dock-sweep's command line. client: a Dask client to use (and leave open) instead of the one
    opts name (dock-tools sensitivity runs its rows on one cluster). Returns the exit code."""
    own_client = client is None
    t0 = time.monotonic()
    log_level = quiet_dask_logs(not opts.dask_logs)
    try:
        nat = native()
    except SweepSetupError as exc:
        say(f"error: {exc}")
        return EXIT_CLUSTER
    try:
        scheduler = check_scheduler_address(opts.scheduler) if not opts.scheduler_file else None
        if opts.batch_size is not None and opts.batch_size < 1:
            raise UsageError("--batch-size: must be at least 1")
        line = nat.parse_sweep_line(list(sweep_args))
        if line.log_failures or line.log_runs:
            raise UsageError("--log-failures / --log-run: per-run event logs are written by dock-sweep (same "
                             "directory, same options) or dock-sim; this driver does not write them")
        if line.jobs and scheduler != "local":
            raise UsageError("--jobs: sets the worker processes of --scheduler local; a running cluster has its "
                             "own workers")
        work = nat.WorkList(line.request)
    except (UsageError, nat.UsageError, ValueError) as exc:
        say(str(exc))
        print(f"({PROGRAM} --help lists the options)", file=sys.stderr)
        return EXIT_USAGE

    cluster = None
    try:
        if own_client and scheduler != "local":  # a running cluster: it must answer before anything is written
            client = connect(scheduler, opts.scheduler_file, opts.connect_timeout)
        try:
            directory = nat.Directory(line.out_dir, work, line.force_new)
        except (nat.DirectoryRefused, RuntimeError, OSError, ValueError) as exc:
            say(str(exc))
            return EXIT_DIRECTORY
        with directory:
            for m in directory.messages:
                say(_dock_sweep_message(m))
            total, resumed = len(work), directory.resumed
            pending = total - resumed
            if resumed > 0:
                say(f"resuming {line.out_dir}: {resumed} of {total} runs already finished, {pending} to run")
            result = Outcome()
            where = "no workers needed"
            if pending > 0:
                if client is None:
                    n = line.jobs or local_worker_count()
                    dashboard = opts.dashboard if opts.dashboard else None
                    client, cluster = start_local_cluster(min(n, pending), dashboard, log_level)
                progress = Progress(total, resumed, not line.quiet)
                with Stop() as stop:
                    driver = Driver(client, directory, work, throttle_ms=line.throttle_ms,
                                    batch_cap=opts.batch_size or MAX_BATCH, progress=progress,
                                    worker_wait_s=opts.worker_wait, stop=stop)
                    result = driver.run()
                progress.tick(final=True)
                where = f"{result.workers_seen} Dask workers, {result.threads} threads (at most at once)"
            _summary(resumed, total, result, time.monotonic() - t0, directory.outcomes, where)
            if result.io_error:
                say(f"error: {result.io_error}")
                return EXIT_DIRECTORY
            if result.error:
                say(f"stopped on an error: {result.error}")
                return EXIT_RUNS
            remaining = total - resumed - result.executed
            if remaining > 0:
                say(f"{remaining} runs not done{' (interrupted)' if result.stopped else ''}; run the same command "
                    f"again to resume")
                return EXIT_RUNS
            return EXIT_OK
    except SweepSetupError as exc:
        say(f"error: {exc}")
        return EXIT_CLUSTER
    finally:
        if own_client:
            _close(client, cluster)


def _close(client, cluster):
    for thing in (client, cluster):
        if thing is not None:
            try:
                thing.close()
            except Exception:  # noqa: BLE001 - closing is best effort at the end
                pass

