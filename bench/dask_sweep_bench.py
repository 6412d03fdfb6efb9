#!/usr/bin/env python3
"""Runs per second of the same sweep on dock-sweep's threads and on dock-tools sweep's local Dask
cluster (docs/distributed.md, "Measured here"). Prints its figures; not a timed test.

    .venv/bin/python bench/dask_sweep_bench.py [--dock-sweep build/sil/dock-sweep] [--trials 2] [--jobs N]
                                               [--pairs 1]

Each program runs the request into a fresh directory, one after the other (dock-sweep first,
then the Dask path; with --pairs P the pairs alternate the order, A B, B A, ...), with N = the
machine's cores threads / worker processes. The request (default: levels 1,2,3, every method
(3,402 runs with the survey's seven, 3,888 with the eight), the protocol's 9 x 9 grid, 2 trials,
start -300,0,0; about 35 s on 2 idle cores for the seven) is large enough that the Dask path's
fixed cost (about 2.4 s
wall and 2.2 CPU s to start Python and the cluster and to close it, measured on an 18-run sweep)
and its last batches are a few per cent of the whole. Figures per program: wall time of the whole
process (start to exit, cluster start included), runs/s over that wall time, the program's own
runs/s (its summary line), CPU seconds of the process and its children (median over the pairs);
then the ratio Dask / threads of the wall-time rates and of the CPU seconds per run, pair by pair
(on a machine shared with other jobs the CPU ratio is the steadier one). The result sets are
compared (wall time aside) and must be equal.
"""

import argparse
import os
import re
import resource
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, os.path.join(ROOT, "tests", "dask"))

from conftest import load_results  # noqa: E402  (the tests' independent results parser)
from libdock_tools.constants import METHOD_NAMES  # noqa: E402


def machine():
    model = "?"
    try:
        with open("/proc/cpuinfo") as fh:
            model = next(line.split(":", 1)[1].strip() for line in fh if line.startswith("model name"))
    except (OSError, StopIteration):
        pass
    return f"nproc {os.cpu_count()}, {model}"


def timed(cmd):
    """(wall s, cpu s of the children, stderr) of one run of cmd."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.monotonic()
    r = subprocess.run(cmd, capture_output=True, text=True)
    wall = time.monotonic() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    if r.returncode != 0:
        sys.exit(f"{cmd[0]} failed ({r.returncode}):\n{r.stderr}")
    return wall, cpu, r.stderr


def own_rate(stderr):
    m = re.search(r"runs finished .* ([0-9.]+) runs/s", stderr)
    return float(m.group(1)) if m else float("nan")


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--dock-sweep", default=os.path.join(ROOT, "build", "sil", "dock-sweep"))
    p.add_argument("--trials", type=int, default=2, help="trials per current (default 2: 3,402 runs)")
    p.add_argument("--jobs", type=int, default=os.cpu_count() or 1, help="threads / worker processes (default: cores)")
    p.add_argument("--batch-size", type=int, help="dock-tools sweep --batch-size (default: its own)")
    p.add_argument("--pairs", type=int, default=1, help="pairs of runs, alternating the order (default 1)")
    a = p.parse_args(argv)
    request = ["--levels", "1,2,3", "--methods", "all", "--grid", "protocol", "--trials", str(a.trials),
               "--start", "-300,0,0", "--quiet", "--jobs", str(a.jobs)]
    runs = 3 * len(METHOD_NAMES) * 81 * a.trials
    load0 = os.getloadavg()
    figures = {"threads": [], "dask": []}
    orders = []
    same = True
    for i in range(a.pairs):
        with tempfile.TemporaryDirectory(prefix="dock-dask-bench-") as tmp:
            cmds = {"threads": [a.dock_sweep, "--out", os.path.join(tmp, "threads"), *request],
                    "dask": [sys.executable, "-m", "libdock_tools.cli", "sweep", "--out", os.path.join(tmp, "dask"),
                             *request]}
            if a.batch_size:
                cmds["dask"][4:4] = ["--batch-size", str(a.batch_size)]
            order = ["threads", "dask"] if i % 2 == 0 else ["dask", "threads"]
            orders.append(order)
            for name in order:
                figures[name].append(timed(cmds[name]))
            same = same and load_results(os.path.join(tmp, "threads", "results.lcmlog")) == \
                load_results(os.path.join(tmp, "dask", "results.lcmlog"))
    load1 = os.getloadavg()
    print(f"machine: {machine()}; load average {load0[0]:.2f} before, {load1[0]:.2f} after")
    print(f"request: levels 1,2,3 x {len(METHOD_NAMES)} methods x 9 x 9 currents x {a.trials} trial(s), start -300,0,0: "
          f"{runs} runs; "
          f"{a.jobs} threads / worker processes; {a.pairs} pair(s), orders: "
          f"{'; '.join(', '.join(o) for o in orders)}")
    print(f"{'median':22} {'wall s':>8} {'runs/s':>8} {'own runs/s':>11} {'cpu s':>8}")
    for name, label in (("threads", "dock-sweep (threads)"), ("dask", "dock-tools sweep")):
        f = figures[name]
        wall, cpu = median([x[0] for x in f]), median([x[1] for x in f])
        print(f"{label:22} {wall:8.2f} {runs / wall:8.2f} {median([own_rate(x[2]) for x in f]):11.2f} {cpu:8.2f}")
    rate = [t[0] / d[0] for t, d in zip(figures["threads"], figures["dask"])]
    cpu = [d[1] / t[1] for t, d in zip(figures["threads"], figures["dask"])]
    print(f"Dask / threads, runs/s over the whole process: median {median(rate):.3f} (pairs: "
          f"{', '.join(f'{r:.3f}' for r in rate)}); CPU s per run: median {median(cpu):.3f} (pairs: "
          f"{', '.join(f'{r:.3f}' for r in cpu)})")
    print(f"result sets equal: {same}")
    return 0 if same else 1


def median(xs):
    xs = sorted(xs)
    n = len(xs)
    return xs[n // 2] if n % 2 else 0.5 * (xs[n // 2 - 1] + xs[n // 2])


if __name__ == "__main__":
    sys.exit(main())
