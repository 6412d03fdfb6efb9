"""Scoring benchmark: synthesise a full-study results log (constants.FULL_STUDY_RUNS RUN_RESULT
events: 97,200 with the eight methods, 85,050 with the survey's seven), then time reading it and
scoring it. Goal (issue 4): reading + scoring under 10 s."""

from __future__ import annotations

import os
import tempfile
import time

from . import synth
from .logio import read_results
from .sweep import load_manifest, summarise

GOAL_S = 10.0


def run_bench(work_dir=None, repeats=3, keep=False, **synth_kw):
    """Returns a dict of figures (seconds, counts). Prints nothing. synth_kw (levels, methods,
    currents, trials) shrinks the synthetic study; the default is the full study (every method)."""
    tmp = None
    if work_dir is None:
        tmp = tempfile.TemporaryDirectory(prefix="dock-bench-")
        work_dir = tmp.name
    try:
        t0 = time.perf_counter()
        n = synth.write_sweep_dir(work_dir, **synth_kw)
        t_write = time.perf_counter() - t0
        rpath = os.path.join(work_dir, "results.lcmlog")
        size = os.path.getsize(rpath)
        manifest, _ = load_manifest(work_dir)
        best_read = best_score = best_total = float("inf")
        for _ in range(max(1, repeats)):
            t0 = time.perf_counter()
            res, _idx = read_results(rpath)
            t1 = time.perf_counter()
            summ = summarise(res, manifest)
            t2 = time.perf_counter()
            best_read = min(best_read, t1 - t0)
            best_score = min(best_score, t2 - t1)
            best_total = min(best_total, t2 - t0)
        return {"runs": n, "bytes": size, "write_s": t_write, "read_s": best_read, "score_s": best_score,
                "total_s": best_total, "goal_s": GOAL_S, "repeats": repeats,
                "runs_per_s": n / best_total, "scored_runs": int(summ.runs.sum()),
                "work_dir": work_dir if keep else None}
    finally:
        if tmp is not None and not keep:
            tmp.cleanup()


def format_bench(r):
    return "\n".join([
        f"scoring benchmark: {r['runs']} synthetic RUN_RESULT events, {r['bytes'] / 1e6:.1f} MB",
        f"  synthesise + write log: {r['write_s']:.2f} s (not timed against the goal)",
        f"  read (framing check + lcm.EventLog + decode + arrays): {r['read_s']:.2f} s",
        f"  score (g, mean maps, scores, per-trial std, counts):    {r['score_s']:.2f} s",
        f"  read + score: {r['total_s']:.2f} s (best of {r['repeats']}; goal < {r['goal_s']:.0f} s: "
        f"{'met' if r['total_s'] < r['goal_s'] else 'NOT met'}), {r['runs_per_s']:.0f} runs/s",
    ])
