"""Benchmarks of the readers: synthesise a full-study results log (85,050 RUN_RESULT events), then
time reading it and scoring it (goal: reading + scoring under 10 s), and time the data frames
against that read (load_runs, the export to Parquet and CSV; goal: load_runs under 10 s)."""

from __future__ import annotations

import os
import tempfile
import time
import warnings

from . import synth
from .constants import TRIALS_PER_CURRENT
from .logio import LogWarning, read_results
from .sweep import load_manifest, summarise

GOAL_S = 10.0


def run_bench(work_dir=None, repeats=3, keep=False, **synth_kw):
    """Returns a dict of figures (seconds, counts). Prints nothing. synth_kw (levels, methods,
    currents, trials) shrinks the synthetic study; the default is the full 85,050-run study."""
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


def run_frame_bench(sweep_dir=None, work_dir=None, repeats=3, keep=False, trials=TRIALS_PER_CURRENT):
    """Times frames.load_runs against the scoring read (sweep.load_sweep: the manifest and the
    results log into arrays, what `dock-tools score` reads), interleaved so that both see the same
    machine load, in wall time and in this process's CPU time (which other jobs on a shared
    machine disturb much less), then the export to Parquet and to CSV (load + write, what `dock-tools export`
    costs), the files' sizes and reading them back with pandas. sweep_dir: a sweep to measure;
    None synthesises one (`trials` per current: 50 gives the 85,050-run study, 10 the default
    sweep's 17,010). Returns a dict of figures; prints nothing."""
    import pandas as pd

    from .export import export_runs
    from .frames import load_runs
    from .sweep import load_sweep

    tmp = None
    if work_dir is None:
        tmp = tempfile.TemporaryDirectory(prefix="dock-bench-export-")
        work_dir = tmp.name
    try:
        t_write = None
        if sweep_dir is None:
            sweep_dir = os.path.join(work_dir, "sweep")
            t0 = time.perf_counter()
            synth.write_sweep_dir(sweep_dir, trials=trials)
            t_write = time.perf_counter() - t0
        rpath = os.path.join(sweep_dir, "results.lcmlog")
        out = {"sweep": os.path.abspath(sweep_dir), "synthetic": t_write is not None, "write_s": t_write,
               "log_bytes": os.path.getsize(rpath), "repeats": max(1, repeats), "goal_s": GOAL_S}
        reads, loads, reads_cpu, loads_cpu = [], [], [], []
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", LogWarning)
            for _ in range(out["repeats"]):
                t0, c0 = time.perf_counter(), time.process_time()
                sw = load_sweep(sweep_dir)
                t1, c1 = time.perf_counter(), time.process_time()
                frame = load_runs(sweep_dir)
                t2, c2 = time.perf_counter(), time.process_time()
                reads.append(t1 - t0)
                loads.append(t2 - t1)
                reads_cpu.append(c1 - c0)
                loads_cpu.append(c2 - c1)
            out.update(runs=len(sw.results), rows=len(frame), columns=frame.shape[1], read_s=min(reads),
                       load_runs_s=min(loads), ratio=min(loads) / min(reads),
                       pair_ratios=[b / a for a, b in zip(reads, loads)], read_cpu_s=min(reads_cpu),
                       load_runs_cpu_s=min(loads_cpu), ratio_cpu=min(loads_cpu) / min(reads_cpu))
            for fmt in ("parquet", "csv"):
                path = os.path.join(work_dir, f"runs.{fmt}")
                best = best_read = float("inf")
                for _ in range(out["repeats"]):
                    t0 = time.perf_counter()
                    export_runs(sweep_dir, path)
                    best = min(best, time.perf_counter() - t0)
                    t0 = time.perf_counter()
                    back = pd.read_parquet(path) if fmt == "parquet" else pd.read_csv(path, keep_default_na=False)
                    best_read = min(best_read, time.perf_counter() - t0)
                assert len(back) == len(frame)
                out[f"{fmt}_export_s"] = best
                out[f"{fmt}_bytes"] = os.path.getsize(path)
                out[f"{fmt}_read_s"] = best_read
        out["work_dir"] = work_dir if keep else None
        return out
    finally:
        if tmp is not None and not keep:
            tmp.cleanup()


def format_frame_bench(r):
    src = "synthetic sweep (libdock_tools.synth: made-up numbers)" if r["synthetic"] else f"sweep {r['sweep']}"
    pairs = ", ".join(f"{x:.2f}" for x in r["pair_ratios"])
    return "\n".join([
        f"data-frame benchmark: {r['runs']} RUN_RESULT events ({r['log_bytes'] / 1e6:.1f} MB), {src}",
        f"  scoring read (load_sweep: manifest + results log into arrays): {r['read_s']:.2f} s",
        f"  load_runs (the same read + the frame, g in three readings):    {r['load_runs_s']:.2f} s "
        f"({r['rows']} rows x {r['columns']} columns; goal < {r['goal_s']:.0f} s: "
        f"{'met' if r['load_runs_s'] < r['goal_s'] else 'NOT met'})",
        f"  load_runs / scoring read: {r['ratio']:.2f} (best of {r['repeats']} each; per pair: {pairs})",
        f"  CPU time of this process (less sensitive to other jobs): scoring read {r['read_cpu_s']:.2f} s, "
        f"load_runs {r['load_runs_cpu_s']:.2f} s, ratio {r['ratio_cpu']:.2f}",
        f"  export Parquet (load + write): {r['parquet_export_s']:.2f} s, {r['parquet_bytes'] / 1e6:.2f} MB; "
        f"pandas.read_parquet {r['parquet_read_s']:.3f} s",
        f"  export CSV (load + write):     {r['csv_export_s']:.2f} s, {r['csv_bytes'] / 1e6:.2f} MB; "
        f"pandas.read_csv {r['csv_read_s']:.3f} s",
    ])
