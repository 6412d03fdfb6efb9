"""The driver of dock-tools sweep (libdock_tools.dask_sweep): hands out batches of runs to the
worker threads of a Dask cluster and appends their results (docs/distributed.md).

The runs are sil::run_one in the worker processes (libdock_sweep.run_batch, one task per batch of
work-list positions); the driver alone appends the results, a batch at a time, through dock-sweep's
SweepDirectory (checked, written, fsynced) as they complete. Batches are placed by the driver on
one worker thread each (Dask's worker restrictions), so it knows which batch a worker held when it
died: that batch alone is lost. Its runs are retried once, one run per task, each alone on its
worker; a run whose worker dies again is reported by its identity and the sweep stops cleanly (the
finished runs stay written; the same command resumes).
"""

from __future__ import annotations

import math
import sys
import time
import uuid
from collections import deque
from dataclasses import dataclass, field

PROGRAM = "dock-tools sweep"

# Batch size (docs/distributed.md, "Batches"). A run costs 6 ms (start -60 m) to 18 ms (the
# protocol's -300 m) of CPU here; a task costs about 7 ms of CPU beyond its runs (driver, scheduler,
# worker) and leaves its worker waiting about 12 ms for the next one (127.0.0.1). At 64 protocol
# runs (about 1.2 s) that is 0.6 % and 1 %; a dead worker loses at most 64 runs; the driver sees
# about one batch per worker-second. Near the end the batches shrink so that the workers finish
# together: at most 1 / BATCHES_PER_THREAD of the runs not yet handed out per worker thread
# (guided self-scheduling).
MAX_BATCH = 64
BATCHES_PER_THREAD = 4

POLL_S = 0.25              # how often the driver looks at the cluster's workers and the signals
DEFAULT_RECONNECT_S = 10.0  # how long a lost scheduler has to come back (dock-tools sweep: --connect-timeout)
RECONNECT_GRACE_S = 2.0    # beyond it, for Dask's own reconnection attempt to end
RESULT_TIMEOUT_S = 30.0    # fetching a finished batch's results from its worker
DEFAULT_WORKER_WAIT_S = 300.0


class SweepSetupError(Exception):
    """The binding is missing or the cluster cannot be used (message is one line)."""


def native():
    """The libdock_sweep extension module, or SweepSetupError saying how to get it."""
    try:
        import libdock_sweep
    except ImportError as exc:
        raise SweepSetupError(
            f"the libdock_sweep module cannot be imported ({exc}); build it (cmake --build build) and run "
            f"scripts/setup.sh, which puts <build>/python on the venv's path (docs/distributed.md)") from None
    return libdock_sweep


# --- on the workers -------------------------------------------------------------------------

_WORK_LISTS = {}   # manifest text -> WorkList, per worker process


def _work_list(manifest_text):
    w = _WORK_LISTS.get(manifest_text)
    if w is None:
        nat = native()
        w = nat.WorkList(nat.Request.from_manifest(manifest_text))
        _WORK_LISTS.clear()   # one sweep at a time per process
        _WORK_LISTS[manifest_text] = w
    return w


def run_batch_task(manifest_text, positions, throttle_ms=0):
    """A Dask task: runs work-list positions of the sweep described by a manifest.json text in this
    worker process (sil::run_one, one after the other) and returns their encoded results."""
    return native().run_batch(_work_list(manifest_text), list(positions), throttle_ms)


# --- batches --------------------------------------------------------------------------------

def batch_size(unassigned, threads, cap=MAX_BATCH):
    """Runs in the next batch: ceil(unassigned / (BATCHES_PER_THREAD x threads)), within 1..cap."""
    if unassigned <= 0:
        return 0
    share = math.ceil(unassigned / (BATCHES_PER_THREAD * max(threads, 1)))
    return max(1, min(cap, share))


@dataclass
class Batch:
    positions: list
    retry: bool = False         # a run being retried after its batch's worker died: runs alone
    origin: int = 0             # a retried run: the size of the batch it was lost in


@dataclass
class Task:
    future: object
    batch: Batch
    worker: str
    slots: int


def say(msg):
    print(f"{PROGRAM}: {msg}", file=sys.stderr, flush=True)


# --- the driver -----------------------------------------------------------------------------

def same_result(a, b):
    """True when two encoded dock.run_result_t are equal apart from wall_time_s."""
    from ._lcm.dock import run_result_t
    x, y = run_result_t.decode(a), run_result_t.decode(b)
    x.wall_time_s = y.wall_time_s = 0.0
    return x.encode() == y.encode()


@dataclass
class Outcome:
    executed: int = 0
    outcomes: dict = field(default_factory=dict)
    error: str = ""            # the first run error (the sweep stops on it)
    io_error: str = ""         # a write error (exit 3)
    stopped: bool = False      # interrupted by a signal
    scheduler_lost: str = ""   # the scheduler went away and did not come back (exit 5)
    workers_seen: int = 0      # most workers at once
    threads: int = 0           # most worker threads at once


class Driver:
    """Hands out batches to the cluster's worker threads, appends their results, retries the runs
    of a batch whose worker died, and stops on a run error or a run that kills its worker twice.

    A batch is lost when the worker running it dies (or leaves): that is its one strike, and its
    runs go back one per task, each alone on its worker. A retried run that is lost again killed
    its worker twice. A batch that had finished but whose results went with its worker before the
    driver fetched them is simply handed out again (no strike: it ran to its end)."""

    def __init__(self, client, directory, work, throttle_ms=0, batch_cap=MAX_BATCH, progress=None,
                 worker_wait_s=DEFAULT_WORKER_WAIT_S, stop=None, canary=True, reconnect_s=DEFAULT_RECONNECT_S):
        self.client, self.dir, self.work = client, directory, work
        self.manifest_text = work.request.manifest_json()
        self.throttle_ms, self.batch_cap = throttle_ms, batch_cap
        self.progress, self.worker_wait_s, self.stop = progress, worker_wait_s, stop
        self.canary = canary
        self.todo = directory.missing()
        self.cursor = 0                  # todo[:cursor] handed out in fresh batches
        self.retries = deque()           # Batch(retry=True) of one run each: first, each alone on a worker
        self.redo = deque()              # batches whose results were lost after they finished: next
        self.tasks = {}                  # key -> Task
        self.load = {}                   # worker -> slots in use
        self.workers = {}                # worker -> threads
        self.checked = set()             # hosts whose first result was recomputed here
        self.refused = set()             # hosts whose first result differed: nothing of theirs is written
        self.result = Outcome()
        self.stopping = False
        self.token = uuid.uuid4().hex[:8]
        self.counter = 0
        self.no_workers_since = None
        self.last_poll = -math.inf
        self.reconnect_s = reconnect_s
        self.disconnected_since = None   # when the client lost its scheduler (None: connected)
        self.address = _scheduler_address(client)

    # -- what to run next
    def _unassigned(self):
        return len(self.todo) - self.cursor + len(self.retries) + sum(len(b.positions) for b in self.redo)

    def _next_batch(self, free_slots, worker_threads):
        """The next batch for a worker with free_slots of its worker_threads free, or None."""
        if self.retries:
            if free_slots == worker_threads:  # a retried run runs alone on its worker
                return self.retries.popleft()
            return None
        if self.redo:
            return self.redo.popleft()
        n = batch_size(len(self.todo) - self.cursor, sum(self.workers.values()), self.batch_cap)
        if n == 0:
            return None
        b = Batch(self.todo[self.cursor:self.cursor + n])
        self.cursor += n
        return b

    def _submit(self, batch, worker, threads):
        self.counter += 1
        key = f"dock-runs-{self.token}-{self.counter}-{batch.positions[0]}x{len(batch.positions)}"
        fut = self.client.submit(run_batch_task, self.manifest_text, batch.positions, self.throttle_ms,
                                 key=key, workers=[worker], allow_other_workers=False, pure=False, retries=0)
        slots = threads if batch.retry else 1
        self.tasks[key] = Task(fut, batch, worker, slots)
        self.load[worker] = self.load.get(worker, 0) + slots

    def _assign(self):
        if self.stopping:
            return
        for worker, threads in self.workers.items():
            while self.load.get(worker, 0) < threads:
                b = self._next_batch(threads - self.load.get(worker, 0), threads)
                if b is None:
                    break
                self._submit(b, worker, threads)

    # -- the cluster's workers
    def _poll_workers(self, force=False):
        now = time.monotonic()
        if not force and now - self.last_poll < POLL_S:
            return
        self.last_poll = now
        try:
            current = dict(self.client.nthreads())
        except Exception:  # noqa: BLE001 - the scheduler went away: _connected() tells
            return
        for key, t in list(self.tasks.items()):
            if t.worker not in current:
                self._release(key)
                if t.future.status == "finished":
                    self._again(t, f"worker {t.worker} left with the results of a finished batch")
                elif t.future.status == "cancelled":  # by a lost scheduler, not by this worker: no strike
                    (self.retries if t.batch.retry else self.redo).appendleft(t.batch)
                else:
                    self._lost(t, f"worker {t.worker} died or left the cluster")
        for w in list(self.load):
            if w not in current:
                del self.load[w]
        self.workers = current
        self.result.workers_seen = max(self.result.workers_seen, len(current))
        self.result.threads = max(self.result.threads, sum(current.values()))
        if current:
            self.no_workers_since = None
        elif self.no_workers_since is None:
            self.no_workers_since = now
        elif now - self.no_workers_since > self.worker_wait_s and (self.tasks or self._unassigned()):
            self._fail(f"no Dask workers for {self.worker_wait_s:g} s; start workers (dask worker "
                       f"--nthreads 1 ...) and run the same command again to resume")

    # -- outcomes of tasks
    def _fail(self, message):
        if not self.result.error:
            self.result.error = message
        self.stopping = True

    def _release(self, key):
        t = self.tasks.pop(key)
        if t.worker in self.load:
            self.load[t.worker] = max(0, self.load[t.worker] - t.slots)
        return t

    def _lost(self, t, why):
        """A batch whose worker died while it ran: its strike. Its runs are retried one at a time."""
        t.future.cancel()
        b = t.batch
        if b.retry:
            run = self.work.key_text(b.positions[0])
            self._fail(f"run {run} killed its worker twice (first in a batch of {_runs(b.origin)}, then alone: "
                       f"{why}); run it alone with dock-sim to see why")
            return
        first = self.work.key_text(b.positions[0])
        if self.stopping:
            say(f"{why} while it held {_runs(len(b.positions))} from {first}: left for the next run (stopping)")
            return
        say(f"{why} while it held {_runs(len(b.positions))} from {first}: retrying them one at a time")
        self.retries.extend(Batch([p], retry=True, origin=len(b.positions)) for p in b.positions)

    def _again(self, t, why):
        """A batch that ran to its end but whose results are gone: the same batch again, no strike."""
        t.future.cancel()
        say(f"{why} ({_runs(len(t.batch.positions))} from {self.work.key_text(t.batch.positions[0])}): "
            f"running it again")
        (self.retries if t.batch.retry else self.redo).appendleft(t.batch)

    def _fetch(self, t):
        """The results of a finished task, or None when they went with its worker."""
        deadline = time.monotonic() + RESULT_TIMEOUT_S
        while time.monotonic() < deadline and t.future.status == "finished":
            try:
                return t.future.result(timeout=POLL_S)
            except TimeoutError:
                continue
            except Exception:  # noqa: BLE001 - cancelled or lost on the way
                return None
        return None

    def _write(self, t, results):
        """Checks and appends the results of a finished batch. The first result from each host is
        recomputed here first and must be the same (wall time aside): a host whose build or
        libraries differ would otherwise write other numbers into the sweep."""
        host = worker_host(t.worker)
        if host in self.refused:
            return
        if self.canary and host not in self.checked and results:
            self.checked.add(host)
            mine = native().run_batch(self.work, t.batch.positions[:1], 0)[0]
            if not same_result(mine, results[0]):
                self.refused.add(host)
                self._fail(f"worker {t.worker} computed run {self.work.key_text(t.batch.positions[0])} differently "
                           f"from this machine (its build or its libraries differ); nothing from host {host} was "
                           f"written")
                return
        try:
            codes = self.dir.append(results, t.batch.positions)
        except ValueError as exc:
            self._fail(f"batch from {self.work.key_text(t.batch.positions[0])}: {exc}")
            return
        except (OSError, RuntimeError) as exc:
            self.result.io_error = str(exc)
            self.stopping = True
            return
        self.result.executed += len(codes)
        for c in codes:
            self.result.outcomes[c] = self.result.outcomes.get(c, 0) + 1
        if self.progress:
            self.progress.executed = self.result.executed

    def _errored(self, t):
        from distributed.scheduler import KilledWorker
        exc = t.future.exception()
        if isinstance(exc, KilledWorker) or _is_comm_error(exc):
            self._lost(t, f"worker {t.worker} died")
            return
        hint = ""
        if isinstance(exc, ImportError):
            hint = "; a worker needs the venv with libdock-tools and the built libdock_sweep module (docs/distributed.md)"
        self._fail(f"{_one_line(exc)} (on worker {t.worker}){hint}")

    # -- the scheduler
    def _connected(self):
        """False while the client has lost its scheduler. Dask cancels every future at once then and
        tries to reconnect for its timeout; the batches held are put back (they ran, or not, on
        workers the driver can no longer reach: no strike) and handed out again if the scheduler
        comes back within reconnect_s. If it does not, the sweep stops: result.scheduler_lost."""
        status = self.client.status
        now = time.monotonic()
        if status == "running":
            if self.disconnected_since is not None:
                say(f"the Dask scheduler at {self.address} answers again: handing out the runs it lost")
                self.disconnected_since = None
                self._poll_workers(force=True)
            return True
        if self.disconnected_since is None:
            self.disconnected_since = now
            say(f"lost the connection to the Dask scheduler at {self.address}; waiting up to {self.reconnect_s:g} s "
                f"for it")
        for key, t in list(self.tasks.items()):   # their futures are cancelled: nothing to fetch
            self._release(key)
            (self.retries if t.batch.retry else self.redo).appendleft(t.batch)
        self.load.clear()
        if status in ("closing", "closed") or now - self.disconnected_since > self.reconnect_s + RECONNECT_GRACE_S:
            self.result.scheduler_lost = (f"lost the Dask scheduler at {self.address} (no answer for "
                                          f"{now - self.disconnected_since:.0f} s)")
            self.stopping = True
        return False

    # -- the loop
    def run(self):
        from distributed import wait
        self._poll_workers(force=True)
        while True:
            if self.stop is not None and self.stop.requested and not self.stopping:
                self.stopping = True
                self.result.stopped = True
            if not self._connected():
                if self.result.scheduler_lost or self.stopping:
                    break
                time.sleep(POLL_S)
                continue
            self._assign()
            if not self.tasks and (self.stopping or self._unassigned() == 0):
                break
            futures = [t.future for t in self.tasks.values()]
            done = set()
            if futures:
                try:
                    done, _ = wait(futures, timeout=POLL_S, return_when="FIRST_COMPLETED")
                except TimeoutError:
                    pass
                except Exception:  # noqa: BLE001 - futures cancelled (the scheduler went away, _connected)
                    done = {f for f in futures if f.status != "pending"}
            else:
                time.sleep(POLL_S)
            # Fetch what came back, hand out the next batches, then check and write: a worker holds
            # at most one batch of the driver's at any time (running, or finished and not yet
            # fetched), and it does not wait for the driver's writing.
            ended = []
            for key in [k for k, t in self.tasks.items() if t.future in done]:
                t = self.tasks[key]
                status = t.future.status
                results = self._fetch(t) if status == "finished" else None
                self._release(key)
                ended.append((t, status, results))
            self._assign()
            for t, status, results in ended:
                if status == "finished" and results is not None:
                    self._write(t, results)
                elif status == "finished":
                    self._again(t, f"the results of worker {t.worker} could not be fetched")
                elif status == "error":
                    self._errored(t)
                elif self.client.status != "running":  # the scheduler went away: _connected() puts it back
                    (self.retries if t.batch.retry else self.redo).appendleft(t.batch)
                else:  # cancelled by someone else: not the batch's doing
                    self._again(t, f"the scheduler cancelled a batch of worker {t.worker}")
            self._poll_workers()
            if self.progress:
                self.progress.tick()
        return self.result


def _scheduler_address(client):
    try:
        return client.scheduler.address
    except AttributeError:
        return "?"


def worker_host(address):
    """The host of a worker address: tcp://10.0.0.5:40331 -> 10.0.0.5."""
    rest = address.partition("://")[2] or address
    return rest.rpartition(":")[0] or rest


def _runs(n):
    return f"{n} run" if n == 1 else f"{n} runs"


def _is_comm_error(exc):
    try:
        from distributed.comm.core import CommClosedError
    except ImportError:  # pragma: no cover
        CommClosedError = ()
    return isinstance(exc, (CommClosedError, ConnectionError))


def _one_line(exc):
    text = " ".join(str(exc).split())
    return text if isinstance(exc, RuntimeError) and text.startswith("run ") else f"{type(exc).__name__}: {text}"
