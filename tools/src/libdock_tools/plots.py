"""Figures of the study (matplotlib, Agg backend).

Colour: the survey's 'hot' map read so that black is a perfect entrance (g = 1) and white a
failure (g <= 0): matplotlib's 'hot_r' over [0, 1].
- gmap_figure: g over entrance offset and heading for our station geometry (survey Fig. 19);
- score_summary_figure: scores per method and level (Fig. 21);
- method_map_figure: per method and level, the 3-D view and the 2-D map of g_bar over the current
  grid (Figs. 22-27).
Each draw_* function returns the figure; all_figures and gmap_figure write them as PNG under the
write rule (safe_write: temporary + rename, never through a link, never over an input).
"""

from __future__ import annotations

import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from . import analysis, safe_write  # noqa: E402
from .constants import MOUTH_RADIUS_M, MOUTH_X_M, method_name  # noqa: E402

CMAP = "hot_r"
DPI = 110
GMAP_NAME = "gmap.png"


def save_png(fig, out, name, dpi=DPI):
    """Writes `fig` as the PNG `name` of the OutputDir `out` (temporary + rename) and closes it;
    returns the file's path."""
    try:
        with out.open(name, "wb") as fh:
            fig.savefig(fh, format="png", dpi=dpi)
    finally:
        plt.close(fig)
    return out.file_path(name)


def draw_gmap(x_e=MOUTH_X_M, radius=MOUTH_RADIUS_M, max_heading_deg=60.0, n=241):
    """g (eq. 46) over entrance offset y_e in [-R, R] and heading alpha, at the mouth plane x_e."""
    y = np.linspace(-radius, radius, n)
    a = np.radians(np.linspace(-max_heading_deg, max_heading_deg, n))
    Y, A = np.meshgrid(y, a, indexing="xy")
    G = analysis.geometric_value(np.full_like(Y, x_e), Y, A)
    fig, ax = plt.subplots(figsize=(6.4, 5.0))
    im = ax.pcolormesh(y, np.degrees(a), G, cmap=CMAP, vmin=0.0, vmax=1.0, shading="auto")
    cs = ax.contour(y, np.degrees(a), G, levels=[0.0, 0.5, 0.9], colors=["0.4", "0.6", "0.8"], linewidths=0.8)
    ax.clabel(cs, fmt="g=%.1f", fontsize=7)
    ao = np.degrees(np.arctan2(-y, -x_e))
    ax.plot(y, ao, "c--", lw=1.0, label=r"$\alpha_o$ (g = 1)")
    ax.set_xlabel(r"entrance offset $y_e$ [m]")
    ax.set_ylabel(r"heading at the entrance $\alpha$ [deg]")
    ax.set_title(f"Geometric value g at the mouth plane x = {x_e:.2f} m (R = {radius:.2f} m)")
    ax.legend(loc="upper right", fontsize=8)
    fig.colorbar(im, ax=ax, label="g (white: g <= 0)")
    fig.tight_layout()
    return fig


def gmap_path(out):
    """Where `dock-tools gmap --out OUT` writes: OUT/gmap.png for a directory (an existing one, or
    a path ending in '/'), else OUT itself, which must end in .png (ValueError otherwise)."""
    text = os.fspath(out)
    if text.endswith("/") or os.path.isdir(text):
        return os.path.join(text, GMAP_NAME)
    if not text.lower().endswith(".png"):
        raise ValueError(f"--out '{safe_write.quote_path(text)}': the figure is a PNG: give a path ending in .png "
                         f"or a directory (gmap.png is written in it)")
    return text


def gmap_figure(out, inputs=()):
    """Writes the g map (draw_gmap) at gmap_path(out); returns the file's absolute path."""
    path = os.path.abspath(gmap_path(out))
    with safe_write.output_dir(os.path.dirname(path), inputs) as od:
        od.check(os.path.basename(path))
        return save_png(draw_gmap(), od, os.path.basename(path))


def draw_score_summary(summary):
    """Grouped bars: score of the mean map per method, one group per method, one bar per level;
    error bars: +- the std of the per-trial-map scores (drawn around the score of the mean map)."""
    s = summary
    L, M = len(s.levels), len(s.methods)
    fig, ax = plt.subplots(figsize=(max(6.0, 1.1 * M + 2), 4.2))
    width = 0.8 / max(L, 1)
    x = np.arange(M)
    colours = plt.get_cmap("viridis")(np.linspace(0.15, 0.85, max(L, 1)))
    for i, lvl in enumerate(s.levels):
        sc = np.nan_to_num(s.score[i], nan=0.0)
        err = np.nan_to_num(s.score_std[i], nan=0.0)
        ax.bar(x + (i - (L - 1) / 2) * width, sc, width, yerr=err, capsize=2, color=colours[i],
               label=f"level {int(lvl)}")
    ax.set_xticks(x, [method_name(m) for m in s.methods], rotation=30, ha="right")
    ax.set_ylim(0.0, 1.05)
    ax.set_ylabel("score")
    ax.set_title("Score per method and level (bars: mean map; whiskers: +- std of per-trial scores)", fontsize=9)
    ax.legend(fontsize=8)
    ax.grid(axis="y", alpha=0.3)
    fig.tight_layout()
    return fig


def draw_method_map(summary, level_index, method_index):
    """3-D view and 2-D map of g_bar over the current grid for one method and level."""
    s = summary
    gb = s.gbar[level_index, method_index]           # (NU, NV)
    U, V = np.meshgrid(s.u, s.v, indexing="ij")
    shown = np.clip(np.nan_to_num(gb, nan=-1.0), 0.0, 1.0)
    fig = plt.figure(figsize=(10.5, 4.4))
    ax3 = fig.add_subplot(1, 2, 1, projection="3d")
    cmap = plt.get_cmap(CMAP)
    z = np.clip(np.nan_to_num(gb, nan=-1.0), -1.0, 1.0)  # drawn clipped to [-1, 1]; no run: -1
    if gb.shape[0] > 1 and gb.shape[1] > 1:
        ax3.plot_surface(U, V, z, facecolors=cmap(shown), rstride=1, cstride=1,
                         linewidth=0.3, edgecolor="0.5", shade=False)
    else:
        ax3.scatter(U.ravel(), V.ravel(), z.ravel(), c=cmap(shown.ravel()))
    ax3.set_xlabel(r"$u_c$ [m/s]")
    ax3.set_ylabel(r"$v_c$ [m/s]")
    ax3.set_zlabel(r"$\bar g$ (clipped at -1)")
    ax3.set_zlim(-1.0, 1.0)
    ax2 = fig.add_subplot(1, 2, 2)
    du = (s.u[1] - s.u[0]) if len(s.u) > 1 else 0.1
    dv = (s.v[1] - s.v[0]) if len(s.v) > 1 else 0.1
    im = ax2.imshow(shown.T, origin="lower", cmap=CMAP, vmin=0.0, vmax=1.0, aspect="auto",
                    extent=(s.u[0] - du / 2, s.u[-1] + du / 2, s.v[0] - dv / 2, s.v[-1] + dv / 2))
    for i in range(len(s.u)):
        for j in range(len(s.v)):
            val = gb[i, j]
            txt = "--" if not np.isfinite(val) else f"{val:.2f}"
            ax2.text(s.u[i], s.v[j], txt, ha="center", va="center", fontsize=6,
                     color="white" if np.isfinite(val) and val > 0.55 else "black")
    ax2.set_xlabel(r"$u_c$ [m/s] (> 0 towards the station)")
    ax2.set_ylabel(r"$v_c$ [m/s]")
    fig.colorbar(im, ax=ax2, label=r"$\bar g$ (white: $\leq 0$)")
    lvl, mid = int(s.levels[level_index]), int(s.methods[method_index])
    sc = s.score[level_index, method_index]
    fig.suptitle(f"{method_name(mid)}, level {lvl}: mean geometric value over the current grid "
                 f"(score {sc:.3f}, {int(s.runs[level_index, method_index])} runs)", fontsize=10)
    fig.tight_layout()
    return fig


def draw_collision(summary):
    """g against the momentum lost m_l (eq. 42) for the runs that crossed both sections: the
    survey tuned g's weights so that g reflects the collision analysis."""
    s = summary
    ok = np.isfinite(s.run_m_l)
    fig, ax = plt.subplots(figsize=(6.4, 4.4))
    for lvl in s.levels:
        m = ok & (s.run_level == lvl)
        if m.any():
            ax.plot(s.run_m_l[m], s.g[m], ".", ms=3, alpha=0.6, label=f"level {int(lvl)} ({int(m.sum())} runs)")
    if ok.sum() > 2 and np.ptp(s.run_m_l[ok]) > 0:
        r = np.corrcoef(s.run_m_l[ok], s.g[ok])[0, 1]
        ax.set_title(f"g against momentum lost (runs through the throat), Pearson r = {r:.2f}", fontsize=9)
    else:
        ax.set_title("g against momentum lost (runs through the throat)", fontsize=9)
    ax.set_xlabel(r"$m_l = m_T + m_{s1} - m_{s2}$ [N s]")
    ax.set_ylabel("g")
    ax.grid(alpha=0.3)
    if ok.any():
        ax.legend(fontsize=8)
    fig.tight_layout()
    return fig


def _figure_plan(summary):
    """[(figure key, PNG file name, function drawing it)] of every figure of a summary."""
    plan = [("gmap", GMAP_NAME, draw_gmap), ("scores", "scores.png", lambda: draw_score_summary(summary)),
            ("collision", "collision.png", lambda: draw_collision(summary))]
    for i, lvl in enumerate(summary.levels):
        for j, mid in enumerate(summary.methods):
            if summary.runs[i, j] > 0:
                key = f"gbar_level{int(lvl)}_{method_name(mid)}"
                plan.append((key, key + ".png", lambda i=i, j=j: draw_method_map(summary, i, j)))
    return plan


def figure_names(summary):
    """{figure key: PNG file name} of every figure all_figures writes for a summary."""
    return {key: name for key, name, _ in _figure_plan(summary)}


def all_figures(summary, out, inputs=()):
    """Writes every figure of a summary into `out` (a directory path or a safe_write.OutputDir);
    every name is checked against the write rule before the first is written. Returns {key: path}."""
    plan = _figure_plan(summary)
    with safe_write.as_output_dir(out, inputs) as od:
        od.check_all(name for _, name, _ in plan)
        return {key: save_png(draw(), od, name) for key, name, draw in plan}
