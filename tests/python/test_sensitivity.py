"""The sensitivity study (libdock_tools.sensitivity): its rows, its study file, its tables, figure and
report, on synthetic sweeps (no dock-sweep needed; tests/dask runs a real study row)."""

import json
import math
import os

import pytest

from libdock_tools import cli, sensitivity
from libdock_tools.sensitivity import Row, StudyError

from conftest import result_msg, sweep_manifest, write_sweep

# The defaults the study scales (as the C++ tables give them; only the names it uses).
DEFAULTS = {
    "usbl.phase_sigma_rad": 0.001 * math.pi / math.sqrt(2.0), "usbl.tof_sigma_s": 1e-5,
    "usbl.sound_speed_sigma_mps": 3.0, "usbl.baseline_error_m": 0.0, "ahrs.heading_sigma_rad": 0.1 * math.pi / 180,
    "ahrs.heading_bias_sigma_rad": math.pi / 180, "usbl.lever_arm_x_m": 0.5, "usbl.lever_arm_y_m": 0.0,
    "usbl.lever_arm_z_m": -0.16, "usbl.dropout_prob_base": 0.02, "usbl.dropout_prob_per_m": 0.0005,
    "dvl.bottom_sigma_mps": 0.003, "dvl.altitude_sigma_m": 0.03, "dvl.water_sigma_mps": 0.0075,
    "station.mouth_radius_m": 0.5, "sliding-path.srg_enter_half_width_m": 0.25,
    "sliding-path.srg_leave_half_width_m": 0.5,
}


def test_rows_scale_each_source_alone():
    rows = {r.name: r for r in sensitivity.default_rows(DEFAULTS)}
    assert rows["default"].settings == []
    # x3 of the phase noise: 3 * 0.001 pi / sqrt(2) = 6.6643e-3, every other source untouched
    (s,) = rows["usbl-phase-x3"].settings
    name, value = s.split("=")
    assert name == "usbl.phase_sigma_rad" and float(value) == pytest.approx(6.664324407237549e-3, rel=1e-15)
    # x0 writes 0 exactly; the lever arm scales its three components together
    assert rows["lever-arm-x0"].settings == ["usbl.lever_arm_x_m=0", "usbl.lever_arm_y_m=0", "usbl.lever_arm_z_m=0"]
    assert rows["lever-arm-x10"].settings == ["usbl.lever_arm_x_m=5.0", "usbl.lever_arm_y_m=0",
                                              "usbl.lever_arm_z_m=-1.6"]
    # a source whose default is 0 is scaled from its named reference (1e-4 m)
    assert rows["baseline-x3"].settings == ["usbl.baseline_error_m=0.00030000000000000003"]
    assert "baseline-x0" not in rows
    # every source has x0, x3, x10 (x1 is the default row)
    for name, _, _, ref in sensitivity.SOURCES:
        if ref is None:
            assert {f"{name}-x0", f"{name}-x3", f"{name}-x10"} <= set(rows)
    # the assumptions at x0.5 and x2
    assert rows["mouth-radius-x0.5"].settings == ["station.mouth_radius_m=0.25"]
    assert rows["mouth-radius-x2"].settings == ["station.mouth_radius_m=1.0"]
    # the survey simulator's s from 0 to 0.2
    assert [r.multiplier for r in rows.values() if r.source == "stonefish-s" and r.multiplier is not None] == \
        [0.0, 0.01, 0.05, 0.1, 0.2]


def test_all_off_zeroes_every_source():
    rows = {r.name: r for r in sensitivity.default_rows(DEFAULTS)}
    off = dict(s.split("=") for s in rows["all-off"].settings)
    for _, _, params, _ in sensitivity.SOURCES:
        for p in params:
            assert float(off[p]) == 0.0, p
    assert off["usbl.occlusion"] == "off"
    assert rows["truth"].settings == ["navigation.information=truth"]


def test_row_names_are_distinct_directory_names():
    names = [r.name for r in sensitivity.default_rows(DEFAULTS)]
    assert len(names) == len(set(names))
    assert all("/" not in n and not n.startswith(".") for n in names)


def test_select_rows():
    rows = sensitivity.default_rows(DEFAULTS)
    got = sensitivity.select_rows(rows, "truth,default")
    assert [r.name for r in got] == ["default", "truth"]  # study order
    with pytest.raises(StudyError, match="no row nope"):
        sensitivity.select_rows(rows, "default,nope")


def test_sweep_args_of_a_row():
    study = sensitivity.study_json([2], "protocol", 1, [Row("r", "s", 3.0, "l", ["usbl.tof_sigma_s=3e-05"])])
    args = sensitivity.sweep_args(study, 2, Row(**study["rows"][0]))
    assert args == ["--out", None, "--levels", "2", "--methods", "all", "--grid", "protocol", "--trials", "1",
                    "--quiet", "--set", "usbl.tof_sigma_s=3e-05"]


def test_study_file_round_trip_and_refusal(tmp_path):
    rows = [Row("default", "reference", 1.0, "every default"), Row("a-x3", "a", 3.0, "a x3", ["x.y=1"])]
    study = sensitivity.study_json([2, 3], "protocol", 1, rows)
    d = tmp_path / "study"
    sensitivity.prepare(str(d), study)
    back = sensitivity.load_study(str(d))
    assert back["levels"] == [2, 3] and back["rows"] == rows
    sensitivity.prepare(str(d), study)  # the same study: accepted (a resume)
    other = sensitivity.study_json([2, 3], "protocol", 1, rows[:1])
    with pytest.raises(StudyError, match="another study"):
        sensitivity.prepare(str(d), other)
    # one level of the study at a time is the same study; a level it does not hold is not
    sensitivity.prepare(str(d), sensitivity.study_json([3], "protocol", 1, rows))
    with pytest.raises(StudyError, match="a study of levels 2, 3"):
        sensitivity.prepare(str(d), sensitivity.study_json([1, 2], "protocol", 1, rows))
    assert sensitivity.load_study(str(d))["levels"] == [2, 3]  # the record is not rewritten
    (d / "study.json").write_text('{"format": "x"}')
    with pytest.raises(StudyError, match="format"):
        sensitivity.load_study(str(d))
    with pytest.raises(StudyError, match="no such file"):
        sensitivity.load_study(str(tmp_path / "nothing"))


def _row_sweep(path, level, g_nose_y):
    """A one-level, one-trial 3 x 3 sweep of pure-pursuit whose every run docks with the nose at
    g_nose_y (heading 0): g = 1 - w |alpha_o| (1 + |alpha_o|) with alpha_o = atan2(-y, 0.8 + 0.7)."""
    cur = [-0.1, 0.0, 0.1]
    msgs = []
    for iu, u in enumerate(cur):
        for iv, v in enumerate(cur):
            msgs.append(result_msg(method_id=1, level=level, current_x_mps=u, current_y_mps=v,
                                   current_index=iu * 3 + iv, trial=0, outcome=0, mouth_nose_y_m=g_nose_y,
                                   mouth_heading_rad=0.0, thruster_impulse_ns=5.0))
    m = sweep_manifest([level], [1], cur, 1)
    return write_sweep(path, msgs, m)


def test_tables_figure_and_report(tmp_path):
    rows = [Row("default", "reference", 1.0, "every default"),
            Row("a-x0", "a", 0.0, "a x0", ["x.y=0"]), Row("a-x3", "a", 3.0, "a x3", ["x.y=3"]),
            Row("b-x3", "b", 3.0, "b x3 (not run)", ["z.w=3"])]
    study = sensitivity.study_json([2], "-0.1:0.1:0.1", 1, rows)
    d = str(tmp_path / "study")
    sensitivity.prepare(d, study)
    _row_sweep(os.path.join(d, "L2", "default"), 2, 0.0)   # g = 1 at every current
    _row_sweep(os.path.join(d, "L2", "a-x0"), 2, 0.0)
    _row_sweep(os.path.join(d, "L2", "a-x3"), 2, 0.2)      # every run docks 0.2 m off
    st = sensitivity.load_study(d)
    got = sensitivity.collect(d, st)[2]
    by = {r.name: sc for r, sc, _ in got}
    assert by["default"]["pure-pursuit"] == pytest.approx(1.0)
    assert by["b-x3"] is None
    # the nose 0.2 m off, {B} 0.8 m behind it, heading 0 (survey reading: {B}'s pose): alpha_o =
    # atan2(-0.2, 0.7 + 0.8) = -0.13255 rad, e_alpha = +0.13255, sgn(dy) = sgn(e_alpha): w = 1,
    # g = 1 - 0.13255 * (1 + 0.13255) = 0.84988 at every current, so the score is g
    ao = math.atan2(-0.2, 1.5)
    assert by["a-x3"]["pure-pursuit"] == pytest.approx(1.0 - abs(ao) * (1.0 + abs(ao)), abs=1e-6)
    md = sensitivity.markdown_level(2, got, ["pure-pursuit"])
    assert "| a x3 | 0.850 (-0.150) | 9 |" in md
    assert "| b x3 (not run) | not run | |" in md
    path = cli.main(["report", d, "--out", str(tmp_path / "rep")])
    assert path == 0
    html = (tmp_path / "rep" / "index.html").read_text()
    assert "sensitivity_level2.png" in html and "0.850 (-0.150)" in html
    assert os.path.getsize(tmp_path / "rep" / "figures" / "sensitivity_level2.png") > 1000
    csvt = (tmp_path / "rep" / "tables" / "sensitivity_level2.csv").read_text().splitlines()
    assert csvt[0].startswith("level,row,source,multiplier,settings,pure-pursuit")
    assert json.loads((tmp_path / "study" / "study.json").read_text())["format"] == sensitivity.STUDY_FORMAT
