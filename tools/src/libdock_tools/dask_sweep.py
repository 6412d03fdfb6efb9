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
EXIT_SCHEDULER_LOST = 5  # the scheduler went away during the sweep and did not come back

DEFAULT_CONNECT_TIMEOUT_S = 10.0
MAX_CONNECT_TIMEOUT_S = 3600.0        # an hour: a scheduler that answers later is not answering
MAX_WORKER_WAIT_S = 7 * 86400.0       # a week
MAX_BATCH_SIZE = 1_000_000
SHOWN_CHARS = 64                      # most characters of a value an error message echoes
PATH_SHOWN_CHARS = 4096                # a file name is shown whole (PATH_MAX)
SCHEDULER_PROTOCOLS = ("tcp", "tls")  # what a driver outside the scheduler's process can reach
MAX_SCHEDULER_FILE_BYTES = 1 << 20
HANDSHAKE_GRACE_S = 2.0   # after the connect timeout, for the scheduler's handshake


class UsageError(Exception):
    """A command-line error of the driver's own options (exit 2)."""


def shown(text, limit=SHOWN_CHARS):
    """A value for an error message: at most `limit` characters (the rest counted), bytes outside
    printable ASCII as \\xNN."""
    from .safe_write import quote_path
    text = str(text)
    cut = text[:limit]
    out = quote_path(cut)
    return out + (f"... ({len(text)} characters)" if len(text) > limit else "")


def seconds_option(name, text, hi):
    """A finite number of seconds in (0, hi] from an option's text; UsageError naming the option."""
    try:
        v = float(text)
    except (TypeError, ValueError):
        v = math.nan
    if not (math.isfinite(v) and 0.0 < v <= hi):
        raise UsageError(f"{name}: '{shown(text)}' is not a number of seconds in (0, {hi:g}]")
    return v


def count_option(name, text, lo, hi):
    """An integer in lo..hi from an option's text; UsageError naming the option."""
    try:
        v = int(str(text).strip(), 10)
    except (TypeError, ValueError):
        v = None
    if v is None or not lo <= v <= hi:
        raise UsageError(f"{name}: '{shown(text)}' is not an integer in {lo}..{hi}")
    return v


def check_dashboard(text, scheduler):
    """--dashboard HOST:PORT: only for the local cluster, and only with bokeh installed."""
    import importlib.util
    if text is None:
        return None
    if scheduler != "local":
        raise UsageError("--dashboard: serves the local cluster's dashboard; a running cluster has its own")
    host, colon, port = text.rpartition(":")
    if not colon or not host or not port.isdigit() or not 0 <= int(port) < 65536:
        raise UsageError(f"--dashboard: '{shown(text)}' is not HOST:PORT (e.g. 127.0.0.1:8787)")
    if importlib.util.find_spec("bokeh") is None:
        raise UsageError("--dashboard: Dask's dashboard needs the bokeh package, which is not installed "
                         "(.venv/bin/pip install bokeh); without --dashboard the sweep runs with none")
    return text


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


DASK_LOGGERS = ("distributed", "tornado", "asyncio", "bokeh")


def quiet_dask_logs(quiet):
    """Dask's own log lines in the driver process: only CRITICAL ones when quiet (the driver
    reports every worker loss, retry and a lost scheduler itself), else WARNING and above.
    distributed sets its loggers' levels when it is imported (distributed.client to WARNING among
    them), so it is imported first and every logger of those families is set after."""
    import distributed  # noqa: F401 - its import configures its loggers; they are set below
    level = logging.CRITICAL if quiet else logging.WARNING
    names = set(DASK_LOGGERS) | {n for n in logging.root.manager.loggerDict
                                 if n.split(".", 1)[0] in DASK_LOGGERS}
    for name in names:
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
    its nanny if it dies), no dashboard unless asked for.

    SIGINT is blocked in this thread while the cluster starts: the threads the cluster starts (its
    event loop, which spawns the worker processes, also those a nanny starts anew later) inherit
    the blocked signal, and so do the workers, so that a Ctrl-C at the terminal reaches the driver
    only; and a SIGINT sent meanwhile stays pending and is delivered to the driver's handler when
    the signal is unblocked at the end, never lost. Each worker also ignores SIGINT (a plugin)."""
    import dask
    from distributed import Client, LocalCluster
    scheduler_kwargs = {}
    if dashboard is None:
        # Without the dashboard Dask still serves HTTP pages (metrics, JSON, health) on port 8787 of
        # the scheduler and on each worker: none of them, and no fixed port.
        dask.config.set({"distributed.scheduler.http.routes": [], "distributed.worker.http.routes": []})
        scheduler_kwargs["dashboard_address"] = "127.0.0.1:0"
    previous = signal.pthread_sigmask(signal.SIG_BLOCK, {signal.SIGINT})
    try:
        cluster = LocalCluster(n_workers=n_workers, threads_per_worker=1, processes=True, host="127.0.0.1",
                               dashboard_address=dashboard, silence_logs=log_level,
                               scheduler_kwargs=scheduler_kwargs)
        client = Client(cluster)
        client.register_plugin(_ignore_interrupt_plugin())
    except Exception as exc:  # noqa: BLE001 - any failure to start is one message
        raise SweepSetupError(f"the local Dask cluster did not start ({type(exc).__name__}: {_one_line(exc)})") \
            from None
    finally:
        signal.pthread_sigmask(signal.SIG_SETMASK, previous)
    return client, cluster


def read_scheduler_file(path, timeout_s, stop=None):
    """The address in a scheduler file (`dask scheduler --scheduler-file FILE` writes it when it
    starts): waited for up to timeout_s while it does not exist (SweepSetupError), then read and
    checked (UsageError: not a file, too long, not JSON, no usable "address")."""
    import json
    name = f"--scheduler-file {shown(path, PATH_SHOWN_CHARS)}"
    deadline = time.monotonic() + timeout_s
    while not os.path.lexists(path):
        if time.monotonic() >= deadline or (stop is not None and stop.requested):
            raise SweepSetupError(f"{name}: no such file after {timeout_s:g} s (dask scheduler --scheduler-file FILE "
                                  f"writes it when it starts; docs/distributed.md)")
        time.sleep(0.1)
    try:
        with open(path, "rb") as fh:
            raw = fh.read(MAX_SCHEDULER_FILE_BYTES + 1)
    except OSError as exc:
        raise UsageError(f"{name}: cannot read it ({exc.strerror})") from None
    if len(raw) > MAX_SCHEDULER_FILE_BYTES:
        raise UsageError(f"{name}: longer than {MAX_SCHEDULER_FILE_BYTES} bytes, not a Dask scheduler file")
    try:
        info = json.loads(raw.decode("utf-8"))
    except (UnicodeDecodeError, ValueError, RecursionError):
        raise UsageError(f"{name}: not a Dask scheduler file (not JSON)") from None
    address = info.get("address") if isinstance(info, dict) else None
    if not isinstance(address, str):
        raise UsageError(f"{name}: not a Dask scheduler file (no \"address\")")
    try:
        return check_scheduler_address(address)
    except UsageError as exc:
        raise UsageError(f"{name}: its address: {exc}") from None


def connect(address, scheduler_file, timeout_s, stop=None):
    """A client of a running scheduler (tcp://HOST:PORT, or a scheduler file); SweepSetupError when it
    does not answer within timeout_s."""
    from distributed import Client
    if scheduler_file:
        address = read_scheduler_file(scheduler_file, timeout_s, stop)
        where = f"{address} (from {shown(scheduler_file, PATH_SHOWN_CHARS)})"
    else:
        where = address
    box = {}

    def attempt():
        try:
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
    """'local' or PROTOCOL://HOST:PORT with PROTOCOL tcp or tls; UsageError otherwise."""
    if text == "local":
        return text
    proto, sep, rest = text.partition("://")
    host, colon, port = rest.rpartition(":")
    if not sep or not proto or not colon or not host or not port.isdigit() or not 0 < int(port) < 65536:
        raise UsageError(f"--scheduler: '{shown(text)}' is not 'local' or PROTOCOL://HOST:PORT (e.g. "
                         f"tcp://10.0.0.5:8786)")
    if proto not in SCHEDULER_PROTOCOLS:
        raise UsageError(f"--scheduler: '{shown(text)}': protocol '{shown(proto)}' is not tcp or tls (a running "
                         f"scheduler is reached over the network)")
    return text


# --- signals --------------------------------------------------------------------------------

class Stop:
    """SIGINT / SIGTERM: the first one stops new batches (the runs in progress finish and are
    written), a second one ends the driver at once (what is on disk stays valid). Installed when
    the command starts, so that a signal during the start-up (the cluster starting, the results
    read back) stops the sweep before its first run instead of being lost or killing the driver."""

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
    with Stop() as stop:
        return _main(opts, sweep_args, stop, client)


def _driver_options(opts, nat, sweep_args):
    """The driver's own options and dock-sweep's command line, checked (UsageError / nat.UsageError)."""
    scheduler = check_scheduler_address(opts.scheduler) if not opts.scheduler_file else None
    if opts.scheduler_file is not None and not opts.scheduler_file:
        raise UsageError("--scheduler-file: an empty file name")
    if opts.scheduler_file and opts.scheduler != "local":
        raise UsageError("--scheduler-file: give it or --scheduler tcp://HOST:PORT, not both")
    opts.batch_size = None if opts.batch_size is None else count_option("--batch-size", opts.batch_size, 1,
                                                                        MAX_BATCH_SIZE)
    opts.connect_timeout = seconds_option("--connect-timeout", opts.connect_timeout, MAX_CONNECT_TIMEOUT_S)
    opts.worker_wait = seconds_option("--worker-wait", opts.worker_wait, MAX_WORKER_WAIT_S)
    check_dashboard(opts.dashboard, scheduler)
    line = nat.parse_sweep_line(list(sweep_args))
    if line.log_failures or line.log_runs:
        raise UsageError("--log-failures / --log-run: per-run event logs are written by dock-sweep (same "
                         "directory, same options) or dock-sim; this driver does not write them")
    if line.jobs and scheduler != "local":
        raise UsageError("--jobs: sets the worker processes of --scheduler local; a running cluster has its "
                         "own workers")
    return scheduler, line


def _main(opts, sweep_args, stop, client=None):
    own_client = client is None
    t0 = time.monotonic()
    try:
        nat = native()
    except SweepSetupError as exc:
        say(f"error: {exc}")
        return EXIT_CLUSTER
    try:
        scheduler, line = _driver_options(opts, nat, sweep_args)
        work = nat.WorkList(line.request)
    except (UsageError, nat.UsageError, ValueError) as exc:
        say(str(exc))
        print(f"({PROGRAM} --help lists the options)", file=sys.stderr)
        return EXIT_USAGE
    log_level = quiet_dask_logs(not opts.dask_logs)

    cluster = None
    try:
        if own_client and scheduler != "local":  # a running cluster: it must answer before anything is written
            client = connect(scheduler, opts.scheduler_file, opts.connect_timeout, stop)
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
            if pending > 0 and not stop.requested:
                if client is None:
                    n = line.jobs or local_worker_count()
                    client, cluster = start_local_cluster(min(n, pending), opts.dashboard, log_level)
                progress = Progress(total, resumed, not line.quiet)
                driver = Driver(client, directory, work, throttle_ms=line.throttle_ms,
                                batch_cap=opts.batch_size or MAX_BATCH, progress=progress,
                                worker_wait_s=opts.worker_wait, stop=stop, reconnect_s=opts.connect_timeout)
                result = driver.run()
                progress.tick(final=True)
                where = f"{result.workers_seen} Dask workers, {result.threads} threads (at most at once)"
            elif pending > 0:
                result.stopped = True
            _summary(resumed, total, result, time.monotonic() - t0, directory.outcomes, where)
            return _verdict(result, total - resumed - result.executed)
    except SweepSetupError as exc:
        if stop.requested:
            say("interrupted while the cluster started; nothing was run: run the same command again to resume")
            return EXIT_RUNS
        say(f"error: {exc}")
        return EXIT_CLUSTER
    except UsageError as exc:  # a scheduler file that is not one
        say(str(exc))
        return EXIT_USAGE
    finally:
        if own_client:
            _close(client, cluster)


def _verdict(result, remaining):
    """The last line and the exit code of a sweep that ran."""
    if result.io_error:
        say(f"error: {result.io_error}")
        return EXIT_DIRECTORY
    if result.scheduler_lost:
        say(f"error: {result.scheduler_lost}; the {result.executed} runs written are kept, {remaining} not done: run "
            f"the same command again to resume")
        return EXIT_SCHEDULER_LOST
    if result.error:
        say(f"stopped on an error: {result.error}")
        return EXIT_RUNS
    if remaining > 0:
        say(f"{remaining} runs not done{' (interrupted)' if result.stopped else ''}; run the same command "
            f"again to resume")
        return EXIT_RUNS
    return EXIT_OK


CLOSE_TIMEOUT_S = 10.0


def _close(client, cluster):
    for thing in (client, cluster):
        if thing is not None:
            try:
                thing.close(timeout=CLOSE_TIMEOUT_S)
            except Exception:  # noqa: BLE001 - closing is best effort at the end
                pass

