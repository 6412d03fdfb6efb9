"""The data frames (libdock_tools.frames, columns): one row per run of a sweep equal to its results log
field by field, unique identities, g in each reading computed here independently, units in every
column name, the sweep's settings, partial sweeps and duplicates; a run's log as one frame per
channel with one row per event."""

import json
import math
import os
import warnings

import pandas as pd
import pytest

import libdock_tools
from libdock_tools import columns, frames
from libdock_tools._lcm import dock
from libdock_tools.logio import CHANNEL_TYPES, LogError, LogWarning

from conftest import (LONG_SETTINGS, decode_log, event_offsets, result_msg, varied_manifest, varied_results,
                      write_log, write_sweep)

RESULT_FIELDS = list(dock.run_result_t.__slots__)


def load_quiet(path):
    """load_runs with its notes' warnings silenced (the notes stay in attrs["notes"])."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", LogWarning)
        return libdock_tools.load_runs(path)


def own_g(m, reading):
    """g of one run, computed here with math (docs/scoring.md): x, y, alpha by reading; alpha_o =
    atan2(-y, -x); e = wrap(alpha - alpha_o); w = 1 if sgn(y_nose) = sgn(e) else 3.05;
    g = 1 - w |e| (1 + |alpha_o|); -1 when the mouth was not crossed; min(g, 0) when not docked."""
    if not m.mouth_crossed:
        return -1.0
    if reading == "nose":
        x, y, alpha = m.mouth_nose_x_m, m.mouth_nose_y_m, m.mouth_heading_rad
    else:
        x, y = m.mouth_cg_x_m, m.mouth_cg_y_m
        alpha = m.mouth_heading_rad if reading == "survey" else m.mouth_course_rad
    ao = math.atan2(-y, -x)
    e = (alpha - ao + math.pi) % (2 * math.pi) - math.pi
    sgn = lambda v: (v > 0) - (v < 0)  # noqa: E731
    w = 1.0 if sgn(m.mouth_nose_y_m) == sgn(e) else 3.05
    g = 1.0 - w * abs(e) * (1.0 + abs(ao))
    return g if m.outcome == 0 else min(g, 0.0)


def test_runs_equal_the_results_log_field_by_field(varied_sweep):
    df = load_quiet(varied_sweep)
    events = decode_log(os.path.join(varied_sweep, "results.lcmlog"))
    msgs = [dock.run_result_t.decode(p) for ch, p in events]
    assert len(df) == len(msgs) == 72
    ident = df.set_index(["level", "method_id", "current_index", "trial"])
    assert ident.index.is_unique
    for m in msgs:
        row = ident.loc[(m.level, m.method_id, m.current_index, m.trial)]
        for f in RESULT_FIELDS:
            if f in ("level", "method_id", "current_index", "trial"):
                continue
            assert row[f] == getattr(m, f), (f, row[f], getattr(m, f))
        for reading in ("survey", "nose", "course"):
            assert row[f"g_{reading}"] == pytest.approx(own_g(m, reading), abs=1e-12), reading
    # every field of the type is a column, once; identity first; g and the settings after
    assert set(RESULT_FIELDS) <= set(df.columns) and df.columns.is_unique
    assert list(df.columns[:8]) == ["level", "method", "method_id", "current_index", "current_x_mps",
                                    "current_y_mps", "trial", "seed"]
    assert list(df.columns[-4:]) == ["g_survey", "g_nose", "g_course", "guidance"]
    # the long law settings survive whole (77 characters)
    assert set(df.loc[df.method == "sliding-path", "law_settings"]) == {";".join(LONG_SETTINGS)}
    assert set(df.loc[df.method == "pure-pursuit", "law_settings"]) == {""}


def test_rows_sorted_by_identity_whatever_the_log_order(tmp_path):
    msgs = varied_results()
    a = load_quiet(write_sweep(tmp_path / "a", msgs, varied_manifest()))
    b = load_quiet(write_sweep(tmp_path / "b", msgs[::-1], varied_manifest()))
    pd.testing.assert_frame_equal(a, b)
    keys = list(zip(a.level, a.method_id, a.current_index, a.trial))
    assert keys == sorted(keys) and len(set(keys)) == len(keys)


def test_attrs_hold_the_sweep_settings(varied_sweep):
    df = load_quiet(varied_sweep)
    a = df.attrs
    manifest = json.load(open(os.path.join(varied_sweep, "manifest.json")))
    assert a["manifest"] == manifest
    assert a["law_settings"] == LONG_SETTINGS and a["station_estimate"] == "fixes" and a["guidance"] == "host"
    assert a["runs"] == a["expected_runs"] == 72 and a["complete"] is True and a["notes"] == []
    assert a["source"] == os.path.abspath(varied_sweep)
    assert set(df.guidance) == {"host"}
    # the runs' own station estimate: truth at Level 1, the manifest's elsewhere
    assert set(df.loc[df.level == 1, "station_estimate"]) == {"truth"}
    assert set(df.loc[df.level == 2, "station_estimate"]) == {"fixes"}
    assert a["units"]["mouth_speed_mps"] == "m/s" and a["units"]["g_survey"] == "1"


def test_guidance_pil_from_the_manifest(tmp_path):
    d = write_sweep(tmp_path / "pil", varied_results(), varied_manifest(guidance="pil"))
    df = load_quiet(d)
    assert set(df.guidance) == {"pil"} and df.attrs["guidance"] == "pil"


def test_partial_sweep_holds_what_it_has_and_says_so(tmp_path):
    msgs = varied_results()[:30]
    d = write_sweep(tmp_path / "part", msgs, varied_manifest())
    with pytest.warns(LogWarning, match="partial sweep: 30 of the manifest's 72 runs"):
        df = libdock_tools.load_runs(d)
    assert len(df) == 30 and df.attrs["complete"] is False and df.attrs["expected_runs"] == 72
    assert any(n.startswith("partial sweep: 30 of the manifest's 72 runs (41.7%)") for n in df.attrs["notes"])


def test_without_a_manifest(tmp_path):
    d = tmp_path / "bare"
    d.mkdir()
    from conftest import write_results
    write_results(d / "results.lcmlog", varied_results())
    df = load_quiet(d)
    assert len(df) == 72 and "guidance" not in df.columns
    assert df.attrs["manifest"] == {} and df.attrs["expected_runs"] is None and df.attrs["complete"] is False
    assert any("no manifest" in n for n in df.attrs["notes"])


def test_a_run_written_twice_keeps_the_last(tmp_path):
    msgs = varied_results()
    again = result_msg(**{f: getattr(msgs[5], f) for f in RESULT_FIELDS if f not in ("method", "outcome_name")})
    again.sim_time_s = 123.25
    d = write_sweep(tmp_path / "dup", msgs + [again], varied_manifest())
    df = load_quiet(d)
    assert len(df) == 72
    row = df[(df.level == again.level) & (df.method_id == again.method_id) & (df.trial == again.trial)
             & (df.current_index == again.current_index)]
    assert row.sim_time_s.tolist() == [123.25]
    assert any(n.startswith("1 duplicate runs") for n in df.attrs["notes"])


def test_torn_last_event_is_a_note_and_the_complete_runs_are_kept(varied_sweep):
    log = os.path.join(varied_sweep, "results.lcmlog")
    offs = event_offsets(log)
    data = open(log, "rb").read()
    with open(log, "wb") as fh:
        fh.write(data[:offs[-1] + 50])
    with pytest.warns(LogWarning, match=f"incomplete last event at byte {offs[-1]}"):
        df = libdock_tools.load_runs(varied_sweep)
    assert len(df) == 71 and df.attrs["complete"] is False


# --- units in every column name -------------------------------------------------------------------

# Hand-written expectations (not read from columns.py): one column of each unit.
EXPECTED_UNITS = {
    "current_x_mps": "m/s", "mouth_nose_y_m": "m", "mouth_heading_rad": "rad", "mouth_time_s": "s",
    "vehicle_mass_kg": "kg", "thruster_impulse_ns": "N s", "peak_contact_force_n": "N", "yaw_moment_nm": "N m",
    "yaw_rate_radps": "rad/s", "rotor_port_rps": "rev/s", "pos_cov_xy_m2": "m^2",
    "current_cov_yx_m2ps2": "m^2/s^2", "utime_us": "us", "time_s": "s", "nu_ground_r_radps": "rad/s",
    "g_survey": "1", "setpoint_heave": "1", "contact_steps": "count", "trial": "-", "method": "-",
}


def test_units_of_hand_picked_columns():
    for name, unit in EXPECTED_UNITS.items():
        assert columns.unit_of(name) == unit, name


def test_every_field_of_every_type_has_a_unit_or_is_listed():
    for ch, t in CHANNEL_TYPES.items():
        for name, dims in zip(t.__slots__, t.__dimensions__):
            if name.startswith("utime"):
                names = columns.time_columns(name)
            elif dims:
                names = columns.array_columns(t.__name__, name, int(dims[0]))
            else:
                names = (name,)
            for n in names:
                assert columns.unit_of(n) is not None, f"{ch}.{name}: column {n} has no unit suffix and is not listed"
    # a listed name never ends in a unit suffix (it would read as that unit)
    for name in columns.DIMENSIONLESS:
        assert not any(name.endswith(s) for s, _ in columns.UNIT_SUFFIXES), name
    # every array row names a field that exists, with its size
    for (tname, field), names in columns.ARRAY_COLUMNS.items():
        t = getattr(dock, tname)
        dims = dict(zip(t.__slots__, t.__dimensions__))[field]
        assert dims and int(dims[0]) == len(names), (tname, field)


# --- a run's log ---------------------------------------------------------------------------------

def run_log_events():
    """A small run log: every channel of the contract, several events each, and one unknown channel."""
    ev = []
    for k in range(4):
        t = 100_000 * k + 7  # microseconds
        nav = dock.nav_estimate_t()
        nav.utime, nav.level, nav.x_m, nav.y_m = t, 2, -300.0 + k, 0.5 * k
        nav.pos_cov_m2 = [1.0 + k, 0.25, 0.5, 2.0]
        nav.current_cov_m2ps2 = [0.01, 0.02, 0.03, 0.04]
        ev.append(("NAV_ESTIMATE", nav, t))
        pt = dock.plant_truth_t()
        pt.utime, pt.pos_m, pt.rpy_rad = t, [-300.0 + k, 0.1, 0.2], [0.01, 0.02, 0.03 * k]
        pt.nu_ground, pt.nu_water = [1.0, 0.1, 0.0, 0.0, 0.0, 0.05], [0.9, 0.2, 0.0, 0.0, 0.0, 0.05]
        pt.nose_m, pt.current_mps = [-299.2 + k, 0.1, 0.2], [0.1, -0.2, 0.0]
        ev.append(("PLANT_TRUTH", pt, t))
        th = dock.thrusters_t()
        th.utime, th.setpoint, th.rotor_rps, th.thrust_n = t, [0.5, -0.5, 0.0], [20.0, -20.0, 0.0], [10.0, -9.0, 0.0]
        ev.append(("THRUSTERS", th, t))
        if k % 2 == 0:
            fix = dock.usbl_fix_t()
            fix.utime, fix.utime_measured, fix.range_m = t, t - 50_000, 300.0 - k
            ev.append(("USBL_FIX", fix, t))
    for name, t in (("DVL", dock.dvl_t()), ("AHRS_DEPTH", dock.ahrs_depth_t()), ("GUIDANCE_REF", dock.guidance_ref_t()),
                    ("THRUSTER_CMD", dock.thruster_cmd_t()), ("SECTION_CROSSING", dock.section_crossing_t())):
        t.utime = 500_000
        ev.append((name, t, 500_000))
    ev.append(("SOMETHING_ELSE", b"\x00\x01\x02", 500_001))
    ev.append(("RUN_RESULT", result_msg(trial=3, mouth_nose_y_m=0.1), 600_000))
    return ev


def test_run_log_one_frame_per_channel_one_row_per_event(tmp_path):
    p = write_log(tmp_path / "run.lcmlog", run_log_events())
    with pytest.warns(LogWarning, match="1 events on channels these tools do not read .SOMETHING_ELSE."):
        fr = libdock_tools.load_run_log(p)
    counts = {}
    for ch, _ in decode_log(p):
        counts[ch] = counts.get(ch, 0) + 1
    del counts["SOMETHING_ELSE"]
    assert {ch: len(f) for ch, f in fr.items()} == counts
    assert list(fr) == [ch for ch in CHANNEL_TYPES if ch in counts]   # the contract's channel order
    nav = fr["NAV_ESTIMATE"]
    assert list(nav.columns[:2]) == ["time_s", "utime_us"]
    assert nav.time_s.tolist() == [0.000007, 0.100007, 0.200007, 0.300007]
    assert nav.utime_us.tolist() == [7, 100_007, 200_007, 300_007]
    assert nav.pos_cov_xx_m2.tolist() == [1.0, 2.0, 3.0, 4.0] and set(nav.pos_cov_xy_m2) == {0.25}
    assert set(nav.pos_cov_yx_m2) == {0.5} and set(nav.current_cov_yy_m2ps2) == {0.04}
    pt = fr["PLANT_TRUTH"]
    assert pt.pos_x_m.tolist() == [-300.0, -299.0, -298.0, -297.0] and set(pt.pos_z_m) == {0.2}
    assert pt.heading_rad.tolist() == pytest.approx([0.0, 0.03, 0.06, 0.09])
    assert set(pt.nu_ground_u_mps) == {1.0} and set(pt.nu_ground_r_radps) == {0.05} and set(pt.nu_water_v_mps) == {0.2}
    assert set(pt.current_y_mps) == {-0.2} and set(pt.nose_z_m) == {0.2}
    th = fr["THRUSTERS"]
    assert set(th.setpoint_port) == {0.5} and set(th.setpoint_starboard) == {-0.5} and set(th.thrust_starboard_n) == {-9.0}
    fix = fr["USBL_FIX"]
    assert list(fix.columns[:4]) == ["time_s", "time_measured_s", "utime_us", "utime_measured_us"]
    assert fix.time_measured_s.tolist() == pytest.approx([-0.049993, 0.150007])
    rr = fr["RUN_RESULT"]
    assert len(rr) == 1 and rr.trial.tolist() == [3] and "g_survey" in rr.columns and "guidance" not in rr.columns
    for ch, f in fr.items():
        assert f.columns.is_unique, ch
        assert all(columns.unit_of(c) is not None for c in f.columns), ch
        assert f.attrs["channel"] == ch and f.attrs["lcm_type"] == f"dock.{CHANNEL_TYPES[ch].__name__}"


def test_run_log_torn_last_event_and_corrupt_middle(tmp_path):
    p = write_log(tmp_path / "run.lcmlog", run_log_events())
    data = open(p, "rb").read()
    offs = event_offsets(p)
    torn = tmp_path / "torn.lcmlog"
    torn.write_bytes(data[:offs[-1] + 40])
    with pytest.warns(LogWarning, match=f"incomplete last event at byte {offs[-1]}"):
        fr = libdock_tools.load_run_log(torn)
    assert "RUN_RESULT" not in fr and len(fr["NAV_ESTIMATE"]) == 4
    bad = bytearray(data)
    bad[offs[3]:offs[3] + 4] = b"\x00\x00\x00\x00"
    (tmp_path / "bad.lcmlog").write_bytes(bytes(bad))
    with pytest.raises(LogError, match="bad sync word") as ei:
        libdock_tools.load_run_log(tmp_path / "bad.lcmlog")
    assert ei.value.offset == offs[3]


def test_public_names():
    import sys
    assert set(libdock_tools.__all__) == {"load_runs", "load_run_log", "export_runs", "export_run_log"}
    assert libdock_tools.load_runs is frames.load_runs
    with pytest.raises(AttributeError):
        libdock_tools.no_such_name  # noqa: B018
    assert "pandas" in sys.modules
