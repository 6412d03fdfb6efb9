#!/usr/bin/env python3
"""Runs of one method outside the benchmark protocol, for tuning (docs/alos-entry.md).

    .venv/bin/python bench/offgrid_runs.py --method alos-entry [--levels 1,2,3] [--trials 1000:1001]
        [--axis -0.45:0.45:0.1] [--set alos-entry.PARAM=VALUE ...] [--jobs 2] [--per-current]

Every run is a `dock-sim` run (build/sil/dock-sim, or --dock-sim PATH) with trial numbers from
--trials (default 1000 and 1001; the protocol's are 0..49, refused here) and currents from the
product of --axis with itself (default -0.45, -0.35, ..., 0.45 m/s; a value of the protocol's
9 x 9 grid is refused), so no run here is a run of the benchmark. Each run writes its event log to
a temporary directory (in /dev/shm when it exists), from which its RUN_RESULT is read and the log
deleted. Prints per level, with the tools' definitions (docs/scoring.md): the score of the mean map
over these currents in the survey, nose and course readings, the docked count, the mean m_l, the
mean speed over ground at the mouth, the mean |heading| at the mouth and the mean simulated time
of the docked runs; with --per-current the survey-reading g_bar of every current.
"""

import argparse
import concurrent.futures
import os
import subprocess
import sys
import tempfile

import numpy as np

from libdock_tools.analysis import collision_analysis, entrance_g, score
from libdock_tools.logio import read_run_log

FIELDS = ("level", "current_x_mps", "current_y_mps", "trial", "outcome", "outcome_name", "mouth_crossed",
          "mouth_nose_x_m", "mouth_nose_y_m", "mouth_cg_x_m", "mouth_cg_y_m", "mouth_heading_rad",
          "mouth_course_rad", "mouth_speed_mps", "throat_crossed", "throat_speed_mps", "vehicle_mass_kg",
          "thruster_impulse_ns", "sim_time_s")


def axis(spec):
    lo, hi, step = (float(t) for t in spec.split(":"))
    n = int(round((hi - lo) / step)) + 1
    return np.round(lo + step * np.arange(n), 9)


def trials(spec):
    if ":" in spec:
        a, b = (int(t) for t in spec.split(":"))
        return list(range(a, b + 1))
    return [int(t) for t in spec.split(",")]


def one_run(args):
    exe, tmp, method, level, u, v, trial, sets = args
    log = os.path.join(tmp, f"L{level}_{u:+.3f}_{v:+.3f}_t{trial}.lcmlog")
    cmd = [exe, "--method", method, "--level", str(level), "--current", f"{u:.6f},{v:.6f}", "--trial", str(trial),
           "--log", log]
    for s in sets:
        cmd += ["--set", s]
    subprocess.run(cmd, check=True, capture_output=True, text=True)
    try:
        res = read_run_log(log, ["RUN_RESULT"]).result
    finally:
        os.unlink(log)
    return {k: res[k] for k in FIELDS}


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--method", required=True)
    ap.add_argument("--levels", default="1,2,3")
    ap.add_argument("--trials", default="1000:1001")
    ap.add_argument("--axis", default="-0.45:0.45:0.1")
    ap.add_argument("--set", action="append", default=[])
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--dock-sim", default=os.path.join(os.path.dirname(__file__), "..", "build", "sil", "dock-sim"))
    ap.add_argument("--per-current", action="store_true", help="print g_bar of every current (survey reading)")
    a = ap.parse_args(argv)
    ax = axis(a.axis)
    on_grid = np.isclose(ax * 10.0, np.round(ax * 10.0), atol=1e-6) & (np.abs(ax) <= 0.4 + 1e-9)
    if np.any(on_grid):
        sys.exit("offgrid_runs: --axis holds a value of the protocol grid")
    tr = trials(a.trials)
    if min(tr) < 50:
        sys.exit("offgrid_runs: trials below 50 are the protocol's")
    levels = [int(t) for t in a.levels.split(",")]
    shm = "/dev/shm" if os.path.isdir("/dev/shm") else None
    with tempfile.TemporaryDirectory(dir=shm, prefix="offgrid-") as tmp:
        work = [(a.dock_sim, tmp, a.method, lv, u, v, t, a.set) for lv in levels for u in ax for v in ax for t in tr]
        with concurrent.futures.ThreadPoolExecutor(a.jobs) as ex:
            runs = list(ex.map(one_run, work))
    for lv in levels:
        rr = [x for x in runs if int(x["level"]) == lv]
        rows = {k: np.array([x[k] for x in rr]) for k in FIELDS}
        docked = rows["outcome"] == 0
        scores = {}
        for reading in ("survey", "nose", "course"):
            g = entrance_g(rows, reading)
            gbar = np.zeros((ax.size, ax.size))
            for k in range(len(rr)):
                iu = int(np.argmin(np.abs(ax - rows["current_x_mps"][k])))
                iv = int(np.argmin(np.abs(ax - rows["current_y_mps"][k])))
                gbar[iu, iv] += g[k] / len(tr)
            scores[reading] = (float(score(gbar, ax, ax)), gbar)
        both = (rows["mouth_crossed"] != 0) & (rows["throat_crossed"] != 0)
        ml = collision_analysis(rows["vehicle_mass_kg"], rows["mouth_speed_mps"], rows["throat_speed_mps"],
                                rows["thruster_impulse_ns"], both)["m_l"]
        crossed = rows["mouth_crossed"] != 0
        print(f"level {lv}: score survey {scores['survey'][0]:.3f} nose {scores['nose'][0]:.3f} "
              f"course {scores['course'][0]:.3f}  docked {int(docked.sum())}/{len(rr)}  "
              f"m_l {np.nanmean(ml):.1f} N s  mouth speed {np.mean(rows['mouth_speed_mps'][crossed]):.2f} m/s "
              f"(max {np.max(rows['mouth_speed_mps'][crossed]):.2f})  "
              f"|heading| {np.degrees(np.mean(np.abs(rows['mouth_heading_rad'][crossed]))):.1f} deg  "
              f"time docked {np.mean(rows['sim_time_s'][docked]) if docked.any() else float('nan'):.0f} s")
        if a.per_current:
            gbar = scores["survey"][1]
            for iu, u in enumerate(ax):
                print("   u %+.2f: " % u + " ".join("%+.2f" % gbar[iu, iv] for iv in range(ax.size)))
        for k in np.flatnonzero(~docked)[:12]:
            print(f"   not docked: u {rows['current_x_mps'][k]:+.2f} v {rows['current_y_mps'][k]:+.2f} "
                  f"trial {rows['trial'][k]} {rows['outcome_name'][k]} nose_y {rows['mouth_nose_y_m'][k]:+.3f} "
                  f"heading {np.degrees(rows['mouth_heading_rad'][k]):+.1f} deg")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
