"""The figures of the region studies (regions.py, docs/regions.md), written through the write
rule (plots.save_png on a safe_write output directory)."""

from __future__ import annotations

import math

import numpy as np

from . import analysis
from .constants import method_label
from .regions import CLASS_COLOURS, CLASSES, _f, _select, agreement, attraction_rows, grid_maps, panels


def _edges(axis):
    a = np.asarray(axis, float)
    if a.size == 1:
        return np.array([a[0] - 0.5, a[0] + 0.5])
    mid = (a[1:] + a[:-1]) / 2.0
    return np.concatenate([[a[0] - (mid[0] - a[0])], mid, [a[-1] + (a[-1] - mid[-1])]])


def entrance_figure(study, out, name):
    """The outcome maps of an entrance-region study, one panel per (level, current): rows the
    currents, columns the levels; g = 0 drawn over each (black); returns the PNG's path."""
    import matplotlib.pyplot as plt
    from matplotlib.colors import ListedColormap
    from matplotlib.patches import Patch

    from .plots import save_png
    d_ax, y_ax, h_ax = study.axes
    levels = sorted(study.manifest["levels"])
    pan = panels(study)
    currents = sorted({p[2] for p in pan})
    fig, axes = plt.subplots(len(currents), len(levels), figsize=(4.0 * len(levels), 3.6 * len(currents) + 0.7),
                             squeeze=False, sharex=True, sharey=True)
    cmap = ListedColormap(CLASS_COLOURS)
    for level, mid, ci, cur in pan:
        ax = axes[currents.index(ci)][levels.index(level)]
        cls, gmap, _, _ = grid_maps(study, _select(study, level, mid, ci))
        c = np.ma.masked_less(cls[0].astype(float), 0)
        ax.pcolormesh(_edges(y_ax), _edges(h_ax), c, cmap=cmap, vmin=-0.5, vmax=3.5, shading="flat")
        g0 = gmap[0]
        if len(y_ax) > 1 and len(h_ax) > 1 and np.isfinite(g0).any() and np.nanmin(g0) < 0 < np.nanmax(g0):
            ax.contour(y_ax, h_ax, g0, levels=[0.0], colors="k", linewidths=1.2)
        a = agreement(study.g_literal[_select(study, level, mid, ci)], study.docked[_select(study, level, mid, ci)])
        ax.set_title(f"Level {level}, current ({cur[0]:g}, {cur[1]:g}) m/s\n"
                     f"g>0 docked {_f(a['share_g_pos_docked'], 2)}, g<=0 docked {_f(a['share_g_nonpos_docked'], 2)}",
                     fontsize=8)
        ax.grid(alpha=0.2)
    for ax in axes[-1]:
        ax.set_xlabel("start offset of the nose y [m]")
    for row in axes:
        row[0].set_ylabel("start heading [deg]")
    handles = [Patch(color=c, label=n) for c, n in zip(CLASS_COLOURS, CLASSES)]
    handles.append(plt.Line2D([], [], color="k", label=f"g = 0 (eq. 46 at the crossing, {study.reading} reading)"))
    fig.legend(handles=handles, loc="lower center", ncol=len(handles), fontsize=8)
    fig.suptitle(f"Entrance region, hold from {d_ax[0]:g} m before the mouth plane: outcome over the start",
                 fontsize=10)
    fig.tight_layout(rect=(0, 0.05, 1, 0.97))
    return save_png(fig, out, name)


def crossing_figure(study, out, name):
    """Part 1 at the crossing: every run whose nose crossed the mouth plane, at its nose's y and its
    heading there, coloured by outcome; over it g = 0 of eq. (46) for a vehicle at that nose
    position and heading ({B} 0.8 m behind the nose, survey reading): the survey's Fig. 20 test,
    g > 0 exactly where the vehicle enters. One panel per (level, current) as entrance_figure."""
    import matplotlib.pyplot as plt
    from matplotlib.patches import Patch

    from .constants import MOUTH_RADIUS_M, MOUTH_X_M
    from .logio import NOSE_AHEAD_M
    from .plots import save_png
    levels = sorted(study.manifest["levels"])
    pan = panels(study)
    currents = sorted({p[2] for p in pan})
    r = study.rows
    crossed = r["mouth_crossed"] != 0
    ys, hs = r["mouth_nose_y_m"][crossed], np.degrees(r["mouth_heading_rad"][crossed])
    # the rim's neighbourhood: +-1 m at least, +-2 m at most (the figure is about the funnel, not the misses)
    ylim = (max(-2.0, min(-1.0, float(np.min(ys)))) if ys.size else -1.0,
            min(2.0, max(1.0, float(np.max(ys)))) if ys.size else 1.0)
    hlim = (min(-30.0, float(np.min(hs))) if hs.size else -30.0, max(30.0, float(np.max(hs))) if hs.size else 30.0)
    yy, hh = np.meshgrid(np.linspace(*ylim, 301), np.linspace(*hlim, 301))
    a = np.radians(hh)
    if study.reading == "nose":  # alpha_o from the nose itself
        gx, gy = np.full_like(yy, MOUTH_X_M), yy
    else:  # {B} 0.8 m behind the nose (the course reading drawn without crab: alpha = the heading)
        gx, gy = MOUTH_X_M - NOSE_AHEAD_M * np.cos(a), yy - NOSE_AHEAD_M * np.sin(a)
    g = analysis.geometric_value(gx, gy, a, side_y=yy)
    fig, axes = plt.subplots(len(currents), len(levels), figsize=(4.0 * len(levels), 3.6 * len(currents) + 0.7),
                             squeeze=False, sharex=True, sharey=True)
    for level, mid, ci, cur in pan:
        ax = axes[currents.index(ci)][levels.index(level)]
        sel = _select(study, level, mid, ci) & crossed
        ax.contour(yy, hh, g, levels=[0.0], colors="k", linewidths=1.2)
        for c in (2, 1, 3, 0):  # docked on top
            m = sel & (study.cls == c)
            ax.scatter(r["mouth_nose_y_m"][m], np.degrees(r["mouth_heading_rad"][m]), s=4, color=CLASS_COLOURS[c],
                       linewidths=0)
        for y0 in (-MOUTH_RADIUS_M, MOUTH_RADIUS_M):
            ax.axvline(y0, color="k", ls=":", lw=0.8)
        n_not = int((_select(study, level, mid, ci) & ~crossed).sum())
        ax.set_title(f"Level {level}, current ({cur[0]:g}, {cur[1]:g}) m/s; not crossed: {n_not}", fontsize=8)
        ax.set_xlim(*ylim)
        ax.set_ylim(*hlim)
        ax.grid(alpha=0.2)
    for ax in axes[-1]:
        ax.set_xlabel("nose y at the mouth crossing [m]")
    for row in axes:
        row[0].set_ylabel("heading at the crossing [deg]")
    handles = [Patch(color=c, label=n) for c, n in zip(CLASS_COLOURS, CLASSES)]
    handles.append(plt.Line2D([], [], color="k", label=f"g = 0 (eq. 46, {study.reading} reading)"))
    handles.append(plt.Line2D([], [], color="k", ls=":", label="rim (mouth radius)"))
    fig.legend(handles=handles, loc="lower center", ncol=len(handles), fontsize=8)
    fig.suptitle("Entrance region at the crossing: the pose where the nose meets the mouth plane, by outcome",
                 fontsize=10)
    fig.tight_layout(rect=(0, 0.05, 1, 0.97))
    return save_png(fig, out, name)


def attraction_figure(study, out, name, level, ci, what="docked"):
    """One panel per law at (level, current ci): over (offset, heading) the share of the start
    distances (and trials) that dock (what='docked') or the mean g over them (what='g')."""
    import matplotlib.pyplot as plt

    from .plots import save_png
    d_ax, y_ax, h_ax = study.axes
    mids = [m for m in study.manifest["method_ids"]]
    ncol = min(4, len(mids))
    nrow = (len(mids) + ncol - 1) // ncol
    fig, axes = plt.subplots(nrow, ncol, figsize=(3.3 * ncol + 1.2, 3.2 * nrow + 0.8), squeeze=False,
                             sharex=True, sharey=True, constrained_layout=True)
    rows = {r["method_id"]: r for r in attraction_rows(study) if r["level"] == level and r["current_index"] == ci}
    mesh = None
    for k, mid in enumerate(mids):
        ax = axes[k // ncol][k % ncol]
        _, _, dmap, gsmap = grid_maps(study, _select(study, level, mid, ci))
        if what == "docked":
            m = np.nanmean(np.where(np.isfinite(dmap), dmap, np.nan), axis=0)
            mesh = ax.pcolormesh(_edges(y_ax), _edges(h_ax), m, cmap="Greens", vmin=0, vmax=1, shading="flat")
        else:
            m = np.nanmean(gsmap, axis=0)
            mesh = ax.pcolormesh(_edges(y_ax), _edges(h_ax), m, cmap="RdYlGn", vmin=-1, vmax=1, shading="flat")
        r = rows.get(mid)
        share = np.mean(r["area_share"]) if r else math.nan
        ax.set_title(f"{method_label(mid)}\ndocked {r['docked'] if r else 0}/{r['runs'] if r else 0}, "
                     f"mean area share {_f(share, 2)}", fontsize=8)
    for k in range(len(mids), nrow * ncol):
        axes[k // ncol][k % ncol].axis("off")
    for ax in axes[-1]:
        ax.set_xlabel("start offset y [m]")
    for row in axes:
        row[0].set_ylabel("start heading [deg]")
    u, v = study.manifest["currents_u_mps"], study.manifest["currents_v_mps"]
    cur = (u[ci // len(v)], v[ci % len(v)])
    label = ("share of the start distances that dock" if what == "docked" else
             "mean g over the start distances (min(g, 0) when not docked)")
    fig.colorbar(mesh, ax=axes.ravel().tolist(), shrink=0.9, aspect=30, label=label)
    fig.suptitle(f"Region of attraction, Level {level}, current ({cur[0]:g}, {cur[1]:g}) m/s, distances "
                 f"{', '.join(f'{d:g}' for d in d_ax)} m", fontsize=10)
    return save_png(fig, out, name)


