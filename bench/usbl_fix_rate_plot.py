#!/usr/bin/env python3
"""The figure of bench_usbl_fix_rate's CSV: fix rate against the nose's distance to the mouth plane,
one panel per offset (on the axis, 0.5 m off), one line per choice of field of view, line of sight
and transponder mount (docs/sensing.md, "Field of view and line of sight").

    .venv/bin/python bench/usbl_fix_rate_plot.py fix_rate.csv fix_rate.png
"""

import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

MOUTH_X_M = -0.7
CHOICES = ["no view limit, no line of sight", "view + line of sight, transponder at {D} origin (default)",
           "... transponder at the mouth centre", "... transponder above the rim"]


def main(src, out):
    rows = list(csv.DictReader(open(src)))
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2), sharey=True)
    for ax, off in zip(axes, ("0.0", "0.5")):
        for c, name in enumerate(CHOICES):
            pts = [(MOUTH_X_M - float(r["nose_x_m"]), int(r["fixes"]) / int(r["pings"]))
                   for r in rows if r["choice"] == str(c) and r["offset_m"] == off]
            pts.sort()
            ax.plot([p[0] for p in pts], [p[1] for p in pts], lw=1.3, label=name, alpha=0.85,
                    ls=["-", "-", "--", ":"][c])
        ax.set_xscale("symlog", linthresh=1.0)
        ax.set_xlim(-1.0, 300.0)
        ax.axvline(0.0, color="0.5", lw=0.8)
        ax.set_xlabel("nose's distance in front of the mouth plane [m] (< 0: inside the funnel)")
        ax.set_title(f"straight approach, {off} m off the axis", fontsize=10)
        ax.grid(alpha=0.3)
    axes[0].set_ylabel("fix rate (fixes per ping)")
    axes[0].legend(fontsize=7, loc="lower left")
    fig.suptitle("USBL fixes against distance (Tong model with its dropouts; bench_usbl_fix_rate)", fontsize=10)
    fig.tight_layout()
    fig.savefig(out, dpi=110)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
