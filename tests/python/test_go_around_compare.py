"""dock-tools go-around: the supervisor's sweep against the single attempt (libdock_tools.supervisor),
on hand-made sweeps whose expected numbers follow from the runs written, and the run-log trace on
a hand-made log."""

import json
import os

import lcm
import pytest

from libdock_tools import cli, supervisor
from libdock_tools._lcm import dock
from libdock_tools.sweep import SweepError

from conftest import result_msg, sweep_manifest, write_sweep

CUR = [-0.1, 0.0, 0.1]


def _pair(tmp_path, supervised_manifest=None):
    """Level 1, pure pursuit, 3 x 3 currents, 1 trial. Single attempt: docked on the axis (g = 1) but
    at v_c = 0.1 m/s, where it times out without crossing (g = -1), 300 s and 100 N s each. With the
    supervisor the three v_c = 0.1 runs go around twice (attempts 3) and dock, 500 s and 160 N s."""
    bare, ga = [], []
    for iu, u in enumerate(CUR):
        for iv, v in enumerate(CUR):
            common = dict(method_id=1, level=1, current_x_mps=u, current_y_mps=v, current_index=iu * 3 + iv, trial=0,
                          seed=10 + iu * 3 + iv, sim_time_s=300.0, thruster_effort_ns=100.0)
            docked = dict(outcome=0, mouth_nose_y_m=0.0, mouth_heading_rad=0.0)
            missed = dict(outcome=2, mouth_crossed=0, throat_crossed=0)
            bare.append(result_msg(**common, **(missed if iv == 2 else docked)))
            if iv == 2:
                common.update(sim_time_s=500.0, thruster_effort_ns=160.0, attempts=3)
            ga.append(result_msg(**common, **docked))
    m = sweep_manifest([1], [1], CUR, 1)
    ms = dict(m, supervisor="go-around", supervisor_settings=[]) if supervised_manifest is None else supervised_manifest
    return write_sweep(tmp_path / "bare", bare, m), write_sweep(tmp_path / "ga", ga, ms)


def test_compare_by_hand(tmp_path):
    c = supervisor.compare(*_pair(tmp_path))
    assert c.runs == 9 and c.unpaired == 0
    (r,) = c.rows
    # trapezoid weights along v (0.05, 0.1, 0.05) / 0.2 with max(g, 0): 0.25 + 0.5 + 0 = 0.75 single,
    # all ones with the supervisor: 1
    assert r["score_single"] == pytest.approx(0.75)
    assert r["score_go_around"] == pytest.approx(1.0)
    assert (r["docked_single"], r["docked_go_around"]) == (6, 9)
    assert (r["went_around"], r["docked_after_going_around"], r["max_attempts"]) == (3, 3, 3)
    assert r["mean_attempts"] == pytest.approx((6 * 1 + 3 * 3) / 9)
    assert r["time_single_s"] == pytest.approx(300.0)
    assert r["time_go_around_s"] == pytest.approx((6 * 300.0 + 3 * 500.0) / 9)
    assert r["effort_go_around_ns"] == pytest.approx((6 * 100.0 + 3 * 160.0) / 9)
    text = supervisor.markdown(c)
    assert "| pure-pursuit | 9 | 0.7500 | 1.0000 | 6 | 9 | 3 (3) | 1.67 | 300.0 | 366.7 | 0.10 | 0.12 |" in text


def test_compare_refuses_a_wrong_pair(tmp_path):
    b, g = _pair(tmp_path)
    with pytest.raises(SweepError, match="give the sweep without it first"):
        supervisor.compare(g, b)
    with pytest.raises(SweepError, match="not run with --supervisor go-around"):
        supervisor.compare(b, b)
    other = dict(sweep_manifest([1], [1], CUR, 1), supervisor="go-around", supervisor_settings=[])
    other["station_estimate"] = "filtered"  # Levels 2/3 only: the Level 1 runs still read back
    with open(os.path.join(g, "manifest.json"), "w") as fh:
        json.dump(other, fh)
    with pytest.raises(SweepError, match="differ in 'station_estimate'"):
        supervisor.compare(b, g)


def test_cli_prints_the_table(tmp_path, capsys):
    b, g = _pair(tmp_path)
    assert cli.main(["go-around", b, g]) == 0
    out = capsys.readouterr().out
    assert "### Level 1" in out and "runs paired: 9; without a twin: 0" in out


def _log(path, steps):
    """steps: (utime_us, mode, contact_count, nose_x_m); one GUIDANCE_REF then one PLANT_TRUTH each."""
    log = lcm.EventLog(str(path), "w", overwrite=True)
    for t, mode, contact, nose in steps:
        g = dock.guidance_ref_t()
        g.utime, g.mode = t, mode
        log.write_event(t, "GUIDANCE_REF", g.encode())
        p = dock.plant_truth_t()
        p.utime, p.contact_count, p.nose_m = t + 1, contact, [nose, 0.0, 0.0]
        log.write_event(t + 1, "PLANT_TRUTH", p.encode())
    log.close()


def test_trace_run_log(tmp_path, capsys):
    # law (mode 1), stop (90), turn (91), outbound (92), the law again touching the station: 2
    # approaches, no contact going around, the nose at most -3 m while the supervisor drives
    p = tmp_path / "logs" / "a.lcmlog"
    os.makedirs(p.parent)
    _log(p, [(0, 1, 0, -10.0), (100, 90, 0, -4.0), (200, 91, 0, -3.0), (300, 92, 0, -5.0), (400, 1, 2, -0.5)])
    t = supervisor.trace_run_log(p)
    assert (t.approaches, t.contact_samples, t.contact_samples_total) == (2, 0, 1)
    assert t.nose_max_going_around_m == pytest.approx(-3.0)
    b, g = _pair(tmp_path)
    assert cli.main(["go-around", b, g, "--logs", str(p.parent)]) == 0
    assert "1 went around; contact while going around in 0" in capsys.readouterr().out
    # a contact during the turn: reported, exit 1
    _log(tmp_path / "logs" / "b.lcmlog", [(0, 1, 0, -10.0), (100, 90, 0, -4.0), (200, 91, 1, -0.8), (300, 92, 0, -5.0),
                                          (400, 1, 0, -0.5)])
    assert supervisor.trace_run_log(tmp_path / "logs" / "b.lcmlog").contact_samples == 1
    assert cli.main(["go-around", b, g, "--logs", str(p.parent)]) == 1
    out = capsys.readouterr().out
    assert "contact while going around in 1;" in out
    assert "contact while going around: b.lcmlog: 1 plant samples" in out
    assert "a.lcmlog" not in out


def test_cli_wrong_pair_is_exit_2(tmp_path, capsys):
    b, g = _pair(tmp_path)
    assert cli.main(["go-around", g, b]) == 2
    assert "give the sweep without it first" in capsys.readouterr().err
