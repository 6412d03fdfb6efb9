"""`dock-tools inspect`: one run's log as a figure and a printed summary.

Panels: trajectory in the station frame (truth and estimate) and a zoom with the funnel drawn;
heading and its reference; surge and its reference; the law's mode over time (named); USBL fixes
(converted to a vehicle position in {D}) against truth; estimated against true current.
"""

from __future__ import annotations

import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from . import analysis, safe_write  # noqa: E402
from .constants import (MOUTH_RADIUS_M, MOUTH_X_M, OUTCOME_CODES, OUTCOME_NAMES, THROAT_RADIUS_M, THROAT_X_M,  # noqa: E402
                        TUBE_LENGTH_M, method_name, mode_name)
from .logio import read_run_log  # noqa: E402
from .plots import save_png  # noqa: E402


def funnel_outline():
    """Upper wall of the station (x, y) in {D}: mouth rim -> throat -> end of the tube; mirror for the lower."""
    x = np.array([MOUTH_X_M, THROAT_X_M, THROAT_X_M + TUBE_LENGTH_M])
    y = np.array([MOUTH_RADIUS_M, THROAT_RADIUS_M, THROAT_RADIUS_M])
    return x, y


def _draw_funnel(ax):
    x, y = funnel_outline()
    for s in (1, -1):
        ax.plot(x, s * y, color="k", lw=1.5)
    ax.plot([MOUTH_X_M, MOUTH_X_M], [-MOUTH_RADIUS_M, MOUTH_RADIUS_M], "k:", lw=0.8)
    ax.plot([THROAT_X_M, THROAT_X_M], [-THROAT_RADIUS_M, THROAT_RADIUS_M], "k:", lw=0.8)


def _decorate(ax, xlabel=None, ylabel=None, title=None, legend=False):
    """Axis labels, title, legend and grid of one panel of the inspect figure."""
    if xlabel is not None:
        ax.set_xlabel(xlabel)
    if ylabel is not None:
        ax.set_ylabel(ylabel)
    if title is not None:
        ax.set_title(title)
    if legend and ax.get_legend_handles_labels()[0]:  # a panel with nothing drawn has no legend
        ax.legend(fontsize=7)
    ax.grid(alpha=0.3)


def _t(arr):
    return arr["utime"].astype(float) * 1e-6


def usbl_positions(fixes, truth):
    """Vehicle position in {D} implied by each USBL fix, and the true position at the ping time.

    The fix is the transponder (station origin) relative to the vehicle in the body frame, so the
    vehicle is at -R(psi) rel, with psi the true heading at the measurement time (interpolated).
    Returns (t_measured [s], est (n, 2), true (n, 2)).
    """
    tm = fixes["utime_measured"].astype(float) * 1e-6
    tt = _t(truth)
    psi = np.interp(tm, tt, np.unwrap(truth["rpy_rad"][:, 2]))
    rx, ry = fixes["station_rel_x_m"], fixes["station_rel_y_m"]
    c, s = np.cos(psi), np.sin(psi)
    est = -np.column_stack((c * rx - s * ry, s * rx + c * ry))
    true = np.column_stack((np.interp(tm, tt, truth["pos_m"][:, 0]), np.interp(tm, tt, truth["pos_m"][:, 1])))
    return tm, est, true


def summarise_run(run):
    """Printed summary of a run log: list of lines."""
    lines = [f"log: {run.path} ({run.index.size} bytes, {len(run.index)} events)"]
    counts = ", ".join(f"{ch} {run.count(ch)}" for ch in sorted(run.channels) if run.count(ch))
    lines.append(f"events per channel: {counts}")
    r = run.result
    if r is not None:
        lines.append(f"run: method {r['method']} (id {int(r['method_id'])}), level {int(r['level'])}, "
                     f"current ({r['current_x_mps']:+.2f}, {r['current_y_mps']:+.2f}) m/s, trial {int(r['trial'])}, "
                     f"seed {int(r['seed'])}, u_dock {r['dock_speed_mps']:.2f} m/s")
        lines.append(f"outcome: {OUTCOME_NAMES.get(int(r['outcome']), r['outcome_name'])} after "
                     f"{r['sim_time_s']:.1f} s of {r['time_limit_s']:.1f} s")
        if r["mouth_crossed"]:
            lines.append(f"entrance: t {r['mouth_time_s']:.2f} s, nose y {r['mouth_nose_y_m']:+.3f} m, {{B}} "
                         f"({r['mouth_cg_x_m']:+.3f}, {r['mouth_cg_y_m']:+.3f}) m, heading "
                         f"{np.degrees(r['mouth_heading_rad']):+.2f} deg, course {np.degrees(r['mouth_course_rad']):+.2f} "
                         f"deg, crab {np.degrees(r['mouth_crab_rad']):+.2f} deg, speed {r['mouth_speed_mps']:.3f} m/s")
            docked = int(r["outcome"]) == OUTCOME_CODES["docked"]
            for reading in analysis.READINGS:
                x, y, alpha, side = analysis.entrance_inputs(r, reading)
                ao, ea, w = analysis.entrance_terms(x, y, alpha, side)
                g_lit = float(analysis.geometric_value(x, y, alpha, side_y=side))
                g = g_lit if docked else min(g_lit, 0.0)
                lines.append(f"  g ({reading}): alpha_o {np.degrees(ao):+.2f} deg, e_alpha {np.degrees(ea):+.2f} deg, "
                             f"w {float(w):.2f}, g {g:+.3f}"
                             + ("" if g == g_lit else f" (did not dock: eq. 46 alone gives {g_lit:+.3f})"))
        else:
            lines.append("entrance: never crossed (g = -1)")
        if r["mouth_crossed"] and r["throat_crossed"]:
            col = analysis.collision_analysis(r["vehicle_mass_kg"], r["mouth_speed_mps"], r["throat_speed_mps"],
                                              r["thruster_impulse_ns"])
            lines.append(f"collision analysis: m_s1 {float(col['m_s1']):.2f}, m_s2 {float(col['m_s2']):.2f}, "
                         f"m_T {float(col['m_T']):.2f}, m_l {float(col['m_l']):.2f} N s; peak contact force "
                         f"{r['peak_contact_force_n']:.1f} N over {int(r['contact_steps'])} steps")
    else:
        lines.append("no RUN_RESULT event (the run did not finish?)")
    gr = run.channels.get("GUIDANCE_REF")
    if gr is not None and len(gr):
        modes = gr["mode"].astype(int)
        ch = np.flatnonzero(np.diff(modes)) + 1
        starts = np.concatenate(([0], ch))
        seq = ", ".join(f"{mode_name(modes[i])} @ {gr['utime'][i] * 1e-6:.1f} s" for i in starts[:12])
        more = f" (+{len(starts) - 12} more)" if len(starts) > 12 else ""
        lines.append(f"modes: {seq}{more}")
        bad = int((gr["status"] != 0).sum())
        if bad:
            lines.append(f"guidance steps with an error status: {bad}")
    truth = run.channels.get("PLANT_TRUTH")
    fx = run.channels.get("USBL_FIX")
    if fx is not None and len(fx) and truth is not None and len(truth):
        _, est, true = usbl_positions(fx, truth)
        err = np.linalg.norm(est - true, axis=1)
        out = fx["is_outlier"] != 0
        line = f"USBL: {len(fx)} fixes, {int(out.sum())} outliers drawn"
        if (~out).any():
            line += f"; error of the others median {np.median(err[~out]):.2f} m, max {err[~out].max():.2f} m"
        if out.any():
            line += f"; outliers' error median {np.median(err[out]):.2f} m"
        lines.append(line)
    nav = run.channels.get("NAV_ESTIMATE")
    if nav is not None and len(nav) and truth is not None and len(truth):
        tn = _t(nav)
        tt = _t(truth)
        ex = nav["x_m"] - np.interp(tn, tt, truth["pos_m"][:, 0])
        ey = nav["y_m"] - np.interp(tn, tt, truth["pos_m"][:, 1])
        cux = nav["current_x_mps"][-1] - truth["current_mps"][-1, 0]
        cuy = nav["current_y_mps"][-1] - truth["current_mps"][-1, 1]
        lines.append(f"navigation: position error RMS {np.sqrt(np.mean(ex ** 2 + ey ** 2)):.3f} m; final "
                     f"current error ({cux:+.3f}, {cuy:+.3f}) m/s")
    return lines


def draw_inspect(run):
    """The inspect figure of a run log (returns the matplotlib figure)."""
    ch = run.channels
    truth, nav, gr = ch.get("PLANT_TRUTH"), ch.get("NAV_ESTIMATE"), ch.get("GUIDANCE_REF")
    fx, sc = ch.get("USBL_FIX"), ch.get("SECTION_CROSSING")
    has = lambda a: a is not None and len(a) > 0  # noqa: E731
    fig, axs = plt.subplots(3, 3, figsize=(15, 11))
    title = os.path.basename(run.path)
    if run.result is not None:
        r = run.result
        title = (f"{r['method']}, level {int(r['level'])}, current ({r['current_x_mps']:+.2f}, "
                 f"{r['current_y_mps']:+.2f}) m/s, trial {int(r['trial'])}: {r['outcome_name']}")
    fig.suptitle(title)

    ax = axs[0, 0]
    if has(truth):
        ax.plot(truth["pos_m"][:, 0], truth["pos_m"][:, 1], "k-", lw=1, label="truth (CG)")
    if has(nav):
        ax.plot(nav["x_m"], nav["y_m"], "b--", lw=0.8, label="estimate")
    _draw_funnel(ax)
    _decorate(ax, xlabel="x [m]", ylabel="y [m] (starboard)", title="trajectory in {D}", legend=True)

    ax = axs[0, 1]
    if has(truth):
        near = truth["pos_m"][:, 0] > -15.0
        ax.plot(truth["pos_m"][near, 0], truth["pos_m"][near, 1], "k-", lw=1, label="CG")
        ax.plot(truth["nose_m"][near, 0], truth["nose_m"][near, 1], "g-", lw=1, label="nose")
    if has(sc):
        ax.plot(sc["x_m"], sc["y_m"], "ro", ms=4, label="section crossings")
    _draw_funnel(ax)
    ax.set_xlim(-15, TUBE_LENGTH_M + 0.5)
    ax.set_ylim(-3, 3)
    _decorate(ax, xlabel="x [m]", title="last 15 m with the funnel", legend=True)

    ax = axs[0, 2]
    if has(truth):
        near = truth["pos_m"][:, 0] > -2.0
        ax.plot(truth["nose_m"][near, 0], truth["nose_m"][near, 1], "g-", lw=1, label="nose")
    _draw_funnel(ax)
    if has(sc):
        ax.plot(sc["x_m"], sc["y_m"], "ro", ms=4)
    ax.set_xlim(-2.0, TUBE_LENGTH_M + 0.2)
    ax.set_aspect("equal")
    _decorate(ax, xlabel="x [m]", title="entrance (nose)")

    ax = axs[1, 0]
    if has(truth):
        ax.plot(_t(truth), np.degrees(truth["rpy_rad"][:, 2]), "k-", lw=1, label="true heading")
    if has(nav):
        ax.plot(_t(nav), np.degrees(nav["heading_rad"]), "b--", lw=0.8, label="estimated")
    if has(gr):
        ax.step(_t(gr), np.degrees(gr["heading_ref_rad"]), "r-", lw=0.8, where="post", label="reference")
    _decorate(ax, xlabel="t [s]", ylabel="heading [deg]", legend=True)

    ax = axs[1, 1]
    if has(truth):
        ax.plot(_t(truth), truth["nu_ground"][:, 0], "k-", lw=1, label="surge over ground (truth)")
    if has(nav):
        ax.plot(_t(nav), nav["surge_mps"], "b--", lw=0.8, label="estimated")
    if has(gr):
        ax.step(_t(gr), gr["surge_ref_mps"], "r-", lw=0.8, where="post", label="reference")
    _decorate(ax, xlabel="t [s]", ylabel="surge [m/s]", legend=True)

    ax = axs[1, 2]
    if has(gr):
        modes = gr["mode"].astype(int)
        uniq = np.unique(modes)
        ax.step(_t(gr), np.searchsorted(uniq, modes), "m-", where="post")
        ax.set_yticks(np.arange(len(uniq)), [mode_name(m) for m in uniq], fontsize=7)
        ax.set_title(f"law mode ({method_name(gr['method'][0])})")
    else:
        ax.text(0.5, 0.5, "no GUIDANCE_REF events", ha="center", transform=ax.transAxes)
    ax.set_xlabel("t [s]")
    ax.grid(alpha=0.3)

    ax = axs[2, 0]
    if has(fx) and has(truth):
        tm, est, true = usbl_positions(fx, truth)
        out = fx["is_outlier"] != 0
        d = est - true
        lim = 1.3 * float(np.abs(d[~out]).max()) if (~out).any() else float(np.abs(d).max())
        lim = max(lim, 0.05)
        ax.plot(tm[~out], d[~out, 0], "b.", ms=3, label="x error")
        ax.plot(tm[~out], d[~out, 1], "r.", ms=3, label="y error")
        if out.any():
            ax.plot(tm[out], np.clip(np.linalg.norm(d[out], axis=1), -lim, lim * 0.97), "kx", ms=4,
                    label=f"outliers: |error| (clipped), {int(out.sum())}")
        ax.set_ylim(-lim, lim)
        ax.set_ylabel("USBL fix - truth [m]")
        ax.legend(fontsize=7)
    else:
        ax.text(0.5, 0.5, "no USBL_FIX events", ha="center", transform=ax.transAxes)
    ax.set_xlabel("t (ping) [s]")
    ax.set_title("USBL fixes against truth")
    ax.grid(alpha=0.3)

    ax = axs[2, 1]
    if has(fx) and has(truth):
        tm, est, true = usbl_positions(fx, truth)
        out = fx["is_outlier"] != 0
        ax.plot(true[:, 0], true[:, 1], "k-", lw=1, label="truth at ping")
        ax.plot(est[~out, 0], est[~out, 1], "b.", ms=3, label="USBL fix")
        if (~out).any():
            span = np.abs(est[~out, 1] - true[~out, 1]).max() + np.abs(true[:, 1]).max()
            ax.set_ylim(-1.3 * span - 0.1, 1.3 * span + 0.1)
        ax.set_xlabel("x [m]")
        ax.set_ylabel("y [m]")
        ax.legend(fontsize=7)
    else:
        ax.text(0.5, 0.5, "no USBL_FIX events", ha="center", transform=ax.transAxes)
    ax.set_title("USBL fixes in {D} (outliers left out)")
    ax.grid(alpha=0.3)

    ax = axs[2, 2]
    if has(truth):
        ax.plot(_t(truth), truth["current_mps"][:, 0], "k-", lw=1, label="true u_c")
        ax.plot(_t(truth), truth["current_mps"][:, 1], "k:", lw=1, label="true v_c")
    if has(nav):
        ax.plot(_t(nav), nav["current_x_mps"], "b-", lw=0.8, label="estimated u_c")
        ax.plot(_t(nav), nav["current_y_mps"], "r-", lw=0.8, label="estimated v_c")
    _decorate(ax, xlabel="t [s]", ylabel="current [m/s]", title="current: estimate against truth",
              legend=True)

    fig.tight_layout()
    return fig


INSPECT_DPI = 90


def inspect_figure(run, path, inputs=()):
    """Draws the inspect figure and writes it as the PNG `path` under the write rule (the run's log
    is an input: never replaced). Returns the absolute path."""
    path = os.path.abspath(path)
    with safe_write.output_dir(os.path.dirname(path), list(inputs) + [run.path]) as od:
        od.check(os.path.basename(path))
        return save_png(draw_inspect(run), od, os.path.basename(path), dpi=INSPECT_DPI)


def inspect_log(log_path, out_dir=None):
    """Reads a run log, writes <out_dir>/<log name>.png, returns (png path, summary lines)."""
    run = read_run_log(log_path)
    if out_dir is None:
        out_dir = os.path.dirname(os.path.abspath(log_path))
    base = os.path.splitext(os.path.basename(log_path))[0]
    png = inspect_figure(run, os.path.join(out_dir, base + ".png"), inputs=[log_path])
    lines = summarise_run(run) + list(run.index.warnings)
    return png, lines
