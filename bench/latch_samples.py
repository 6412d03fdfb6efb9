#!/usr/bin/env python3
"""What touchdown's latch takes from a noisy PID output (docs/fidelity.md, "The PID as printed").

    .venv/bin/python bench/latch_samples.py LOG ...

Each LOG is a dock-sim event log of a touchdown run. From GUIDANCE_REF: the heading reference of
the first final-alignment step (the latched beta, to within the cosine's first step: the switch
comes on the first step with d <= d_f, where s = d / d_f is within 0.1 u_dock / d_f of 1), against
the mean and standard deviation of the cross-track phase's heading references over the 20 s before
the switch (the crab angle the PID was holding) and the distance of the switch from PLANT_TRUTH's
CG. Prints one line per log.
"""

import sys

import numpy as np

from libdock_tools.logio import read_run_log

TD_CROSS_TRACK, TD_FINAL_ALIGN = 10, 11


def main(paths):
    print("| log | switch at x_B [m] | latched beta [deg] | cross-track psi_d, last 20 s: mean (sd) [deg] | "
          "latched - mean [deg] |")
    print("|---|---|---|---|---|")
    for p in paths:
        run = read_run_log(p, ["GUIDANCE_REF", "PLANT_TRUTH"])
        g = run["GUIDANCE_REF"]
        t, mode, psi = g["utime"] * 1e-6, g["mode"], g["heading_ref_rad"]
        idx = np.flatnonzero(mode == TD_FINAL_ALIGN)
        if idx.size == 0:
            print(f"| {p} | no switch | | | |")
            continue
        k = idx[0]
        win = (mode == TD_CROSS_TRACK) & (t >= t[k] - 20.0) & (t < t[k])
        tr = run["PLANT_TRUTH"]
        j = int(np.searchsorted(tr["utime"] * 1e-6, t[k]))
        x_sw = tr["pos_m"][min(j, len(tr) - 1)][0]
        m, s = np.degrees(psi[win].mean()), np.degrees(psi[win].std())
        b = np.degrees(psi[k])
        print(f"| {p.split('/')[-1]} | {x_sw:.2f} | {b:.1f} | {m:.1f} ({s:.1f}) | {b - m:+.1f} |")


if __name__ == "__main__":
    main(sys.argv[1:])
