"""`inspect` on a synthetic single-run log (every channel a dock-sim log has)."""

import math
import os
import subprocess
import sys

import numpy as np
import pytest

from libdock_tools import inspect_run
from libdock_tools._lcm import dock
from libdock_tools.logio import LogWarning, read_run_log

from conftest import result_msg, write_log

USBL_OFFSET = (0.3, 0.4)  # every synthetic fix is off by (0.3, 0.4) m: |error| = 0.5 m


def make_run_log(path, outlier=False):
    """30 s along y = 0.1 m at 1 m/s, heading 0, from x = -30 to 0; truth and estimates at 10 Hz.
    outlier: one more fix at t = 10.05 s (pinged at 10.0 s), flagged, 40 m off along y."""
    ev = []
    if outlier:
        f = dock.usbl_fix_t()
        f.utime, f.utime_measured, f.is_outlier = 10_050_000, 10_000_000, 1
        f.station_rel_x_m, f.station_rel_y_m = -(-30.0 + 10.0), -(0.1 + 40.0)
        ev.append(("USBL_FIX", f, f.utime))
    for k in range(301):
        t = k * 0.1
        us = int(round(t * 1e6))
        x, y = -30.0 + t, 0.1
        tr = dock.plant_truth_t()
        tr.utime = us
        tr.pos_m = [x, y, 0.0]
        tr.rpy_rad = [0.0, 0.0, 0.0]
        tr.nu_ground = [1.0, 0.0, 0.0, 0.0, 0.0, 0.0]
        tr.nu_water = [0.9, 0.2, 0.0, 0.0, 0.0, 0.0]
        tr.nose_m = [x + 0.8, y, 0.0]
        tr.current_mps = [0.1, -0.2, 0.0]
        ev.append(("PLANT_TRUTH", tr, us))
        nav = dock.nav_estimate_t()
        nav.utime, nav.level, nav.x_m, nav.y_m = us, 2, x, y + 0.05       # 5 cm cross-track error
        nav.surge_mps, nav.current_x_mps, nav.current_y_mps = 1.0, 0.1, -0.15
        ev.append(("NAV_ESTIMATE", nav, us))
        gr = dock.guidance_ref_t()
        gr.utime, gr.method, gr.mode = us, 5, 10 if t < 20.0 else 11
        gr.surge_ref_mps, gr.dock_speed_mps = 1.0, 1.0
        ev.append(("GUIDANCE_REF", gr, us))
        if k % 10 == 5:                                  # one fix per second, pinged 0.2 s earlier
            f = dock.usbl_fix_t()
            f.utime, f.utime_measured = us, us - 200_000
            tm = t - 0.2
            xe, ye = -30.0 + tm + USBL_OFFSET[0], y + USBL_OFFSET[1]
            f.station_rel_x_m, f.station_rel_y_m = -xe, -ye   # heading 0: body = {D}
            f.range_m = math.hypot(xe, ye)
            ev.append(("USBL_FIX", f, us))
    for sec, t, xs in ((1, 28.5, -0.7), (2, 29.2, 0.0)):
        sc = dock.section_crossing_t()
        sc.utime, sc.section, sc.x_m, sc.y_m, sc.speed_mps = int(t * 1e6), sec, xs, 0.1, 1.0
        ev.append(("SECTION_CROSSING", sc, int(t * 1e6)))
    ev.sort(key=lambda e: e[2])
    rr = result_msg(method_id=5, level=2, outcome=0, mouth_nose_y_m=0.1, mouth_heading_rad=0.0, mouth_time_s=28.5,
                    thruster_impulse_ns=3.0, sim_time_s=30.0, current_x_mps=0.1, current_y_mps=-0.2)
    ev.append(("RUN_RESULT", rr, 30_000_000))
    return write_log(path, ev)


def test_usbl_position_conversion_rotated():
    # heading 90 deg, vehicle at (-10, 3): station - vehicle in {D} = (10, -3); in the body frame
    # (x_b = cos psi dx + sin psi dy, y_b = -sin psi dx + cos psi dy) = (-3, -10). Back: -R(psi) rel = (-10, 3).
    truth = np.zeros(2, dtype=[("utime", "i8"), ("pos_m", "f8", (3,)), ("rpy_rad", "f8", (3,))])
    truth["utime"] = [0, 1_000_000]
    truth["pos_m"] = [[-10, 3, 0], [-10, 3, 0]]
    truth["rpy_rad"][:, 2] = math.pi / 2
    fx = np.zeros(1, dtype=[("utime_measured", "i8"), ("station_rel_x_m", "f8"), ("station_rel_y_m", "f8")])
    fx["utime_measured"], fx["station_rel_x_m"], fx["station_rel_y_m"] = 500_000, -3.0, -10.0
    t, est, true = inspect_run.usbl_positions(fx, truth)
    assert est[0] == pytest.approx([-10.0, 3.0]) and true[0] == pytest.approx([-10.0, 3.0])


def test_inspect_synthetic_run(tmp_path):
    p = make_run_log(tmp_path / "run.lcmlog")
    run = read_run_log(p)
    assert run.count("PLANT_TRUTH") == 301 and run.count("USBL_FIX") == 30 and run.count("SECTION_CROSSING") == 2
    png, lines = inspect_run.inspect_log(p, str(tmp_path / "out"))
    assert os.path.getsize(png) > 20000
    text = "\n".join(lines)
    # entrance: y_e = 0.1 at x_e = -0.7, alpha = 0: alpha_o = -atan(1/7) = -0.1418971 rad (-8.13 deg),
    # e_alpha = +0.1418971, w1 = 1; g = 1 - 0.1418971 * 1.1418971 = 1 - 0.1620318 = 0.8379682
    assert "alpha_o -8.13 deg" in text and "w 1.00" in text and "g +0.838" in text
    # m_l = m_T + M|v1| - M|v2| = 3 + 52 * 1.0 - 52 * 0.8 = 13.4 N s
    assert "m_l 13.40 N s" in text
    assert "modes: td-cross-track @ 0.0 s, td-final-align @ 20.0 s" in text
    assert "USBL: 30 fixes, 0 outliers drawn; error of the others median 0.50 m, max 0.50 m" in text
    # navigation: 5 cm lateral error everywhere; current estimate (0.1, -0.15) against (0.1, -0.2)
    assert "position error RMS 0.050 m; final current error (+0.000, +0.050) m/s" in text
    assert "outcome: docked" in text and "method touchdown (id 5), level 2" in text


def test_cli_inspect(tmp_path):
    p = make_run_log(tmp_path / "run.lcmlog")
    cp = subprocess.run([sys.executable, "-m", "libdock_tools.cli", "inspect", p, "--out", str(tmp_path / "o")],
                        capture_output=True, text=True, env={**os.environ, "MPLBACKEND": "Agg"})
    assert cp.returncode == 0, cp.stderr
    png = tmp_path / "o" / "run.png"
    assert cp.stdout.splitlines()[-1] == f"figure: {png}"
    # the printed summary is the run's (values derived in test_inspect_synthetic_run)
    for line in ("outcome: docked", "g +0.838", "m_l 13.40 N s", "modes: td-cross-track @ 0.0 s, td-final-align @ 20.0 s",
                 "USBL: 30 fixes, 0 outliers drawn; error of the others median 0.50 m, max 0.50 m"):
        assert line in cp.stdout, line
    # the figure draws the run: the reference in red ("r-"), the estimate in blue ("b--"), the nose in
    # green ("g-", (0, 0.5, 0)); a blank figure has none of them
    import matplotlib.image
    img = matplotlib.image.imread(png)[..., :3]
    for rgb in ((1.0, 0.0, 0.0), (0.0, 0.0, 1.0), (0.0, 0.5, 0.0)):
        assert (np.abs(img - np.asarray(rgb)).max(axis=-1) < 0.06).sum() > 200, rgb


def test_inspect_truncated_run_log_still_works(tmp_path):
    # A dock-sim killed mid-write: last event incomplete, no RUN_RESULT; inspect warns and goes on.
    p = make_run_log(tmp_path / "run.lcmlog")
    data = open(p, "rb").read()
    (tmp_path / "cut.lcmlog").write_bytes(data[:len(data) - 100])
    with pytest.warns(LogWarning, match="incomplete last event"):
        png, lines = inspect_run.inspect_log(str(tmp_path / "cut.lcmlog"), str(tmp_path))
    text = "\n".join(lines)
    assert "no RUN_RESULT event" in text and "incomplete last event" in text and os.path.isfile(png)


def test_inspect_usbl_outlier_reported_apart(tmp_path):
    p = make_run_log(tmp_path / "run.lcmlog", outlier=True)
    png, lines = inspect_run.inspect_log(p, str(tmp_path))
    text = "\n".join(lines)
    assert "USBL: 31 fixes, 1 outliers drawn; error of the others median 0.50 m, max 0.50 m; " \
           "outliers' error median 40.00 m" in text


def _cli(*args):
    return subprocess.run([sys.executable, "-m", "libdock_tools.cli", *args], capture_output=True, text=True,
                          env={**os.environ, "MPLBACKEND": "Agg"})


def test_inspect_refuses_a_results_log(tmp_path):
    """A sweep's results log was inspected as one run (its last result), with a matplotlib warning
    and its source line on stderr."""
    from conftest import write_results
    log = write_results(tmp_path / "results.lcmlog", [result_msg(trial=t) for t in range(3)])
    cp = _cli("inspect", log)
    assert cp.returncode == 2, cp.stdout
    assert cp.stderr.count("\n") == 1 and "3 RUN_RESULT events: this is not one run's log but a sweep's results log" \
        in cp.stderr and "Warning" not in cp.stderr, cp.stderr
    assert not (tmp_path / "results.png").exists()


def test_inspect_refuses_two_run_logs_joined(tmp_path):
    """Two run logs concatenated were inspected as one run."""
    a = make_run_log(tmp_path / "a.lcmlog")
    data = open(a, "rb").read()
    (tmp_path / "ab.lcmlog").write_bytes(data + data)
    cp = _cli("inspect", str(tmp_path / "ab.lcmlog"))
    assert cp.returncode == 2 and "2 RUN_RESULT events" in cp.stderr and "two logs joined" in cp.stderr, cp.stderr
    # the second log cut before its RUN_RESULT: found by its event numbers starting again at 0
    (tmp_path / "ab2.lcmlog").write_bytes(data + data[:len(data) // 2])
    cp = _cli("inspect", str(tmp_path / "ab2.lcmlog"))
    assert cp.returncode == 2 and f"numbered 0 after" in cp.stderr and f"at byte {len(data)}" in cp.stderr, cp.stderr
    assert not (tmp_path / "ab.png").exists() and not (tmp_path / "ab2.png").exists()


def test_inspect_of_a_run_with_empty_panels_prints_no_warning(tmp_path):
    """A run log without navigation or guidance events: the panels without data get no legend and no
    matplotlib warning reaches stderr."""
    log = write_log(tmp_path / "bare.lcmlog", [("RUN_RESULT", result_msg(), 1000)])
    cp = _cli("inspect", log)
    assert cp.returncode == 0, cp.stderr
    assert "Warning" not in cp.stderr and "legend" not in cp.stderr, cp.stderr
