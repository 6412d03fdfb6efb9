"""dock-tools regions (docs/regions.md): the agreement numbers and the docking region's area on
hand-made results, the start states recovered from identity + manifest, the region manifest in the
tools' reader, and the command line's errors. Golden values are derived by hand in the comments."""

import math
import os

import numpy as np
import pytest

from libdock_tools import cli, logio, regions
from libdock_tools.sweep import SweepError, load_sweep

from conftest import result_msg, sweep_manifest, write_sweep

GRID_RULES = {"start_index_rule": "start_index = (i_d * len(offsets_m) + i_o) * len(headings_deg) + i_h",
              "trial_rule": "trial = k * start_states + start_index (k: the trial of the start state)"}
ENTRANCE_POSE = "nose at (-0.7 - distance, offset), heading = headings_deg * pi / 180, {B} 0.8 m behind the nose"
ATTRACTION_POSE = "{B} at (-distance, offset), heading = headings_deg * pi / 180"


def region_manifest(kind, distances, offsets, headings, method_ids, trials=1):
    m = sweep_manifest([1], [i or 1 for i in method_ids], [0.0], trials)
    del m["start"]
    n = len(distances) * len(offsets) * len(headings)
    m.update({"kind": kind, "method_ids": method_ids,
              "methods": ["hold" if i == 0 else m["methods"][k] for k, i in enumerate(method_ids)],
              "start_grid": dict(GRID_RULES, distances_m=distances, offsets_m=offsets, headings_deg=headings,
                                 start_states=n,
                                 pose_rule=ENTRANCE_POSE if kind == "entrance-region" else ATTRACTION_POSE),
              "run_count": len(method_ids) * n * trials})
    return m


def start_by_hand(kind, d, y, h_deg):
    """{B}'s start, written out here from docs/regions.md (not the tools' function)."""
    h = math.radians(h_deg)
    if kind == "entrance-region":
        return -0.7 - d - 0.8 * math.cos(h), y - 0.8 * math.sin(h), h
    return -d, y, h


# Crossing poses (docs/scoring.md's worked cases): A on the axis, heading 0: alpha_o = 0, e = 0, g = 1.
# B outside the rim, nose y = +0.9, heading 0, {B} at (-1.5, 0.9): alpha_o = atan2(-0.9, 1.5) =
# -0.540420, e = +0.540420, sgn(0.9) = sgn(e): w = 1, g = 1 - 0.540420 * 1.540420 = 0.167527 > 0.
# C on the axis with heading 1.0 rad: {B} at (-0.7 - 0.8 cos 1, -0.8 sin 1) = (-1.132242, -0.673177),
# alpha_o = atan2(0.673177, 1.132242) = atan(0.594552) = 0.536404 (atan 0.6 = 0.540420, minus
# 0.005448 / 1.36), e = 1 - 0.536404 = 0.463596; sgn(nose y = 0) = 0 differs from sgn(e): w = 3.05;
# g = 1 - 3.05 * 0.463596 * 1.536404 = 1 - 3.05 * 0.712271 = -1.172426.
POSE = {"A": dict(mouth_nose_y_m=0.0, mouth_heading_rad=0.0),
        "B": dict(mouth_nose_y_m=0.9, mouth_heading_rad=0.0, throat_crossed=0),
        "C": dict(mouth_nose_y_m=0.0, mouth_heading_rad=1.0, throat_crossed=0),
        "none": dict(mouth_crossed=0, throat_crossed=0)}


def run(kind, manifest, trial, outcome, pose, method_id=0, **kw):
    g = manifest["start_grid"]
    s = trial % g["start_states"]
    no, nh = len(g["offsets_m"]), len(g["headings_deg"])
    d, y, h = g["distances_m"][s // (no * nh)], g["offsets_m"][(s // nh) % no], g["headings_deg"][s % nh]
    x0, y0, h0 = start_by_hand(kind, d, y, h)
    p = dict(POSE[pose])
    if outcome == 0:
        p.pop("throat_crossed", None)  # a docked run crossed both sections (the readers' rule)
    elif pose == "A":
        p["throat_crossed"] = 0
    return result_msg(method_id=method_id, method="hold" if method_id == 0 else kw.pop("method"), level=1,
                      current_index=0, trial=trial, outcome=outcome, start_x_m=x0, start_y_m=y0,
                      start_heading_rad=h0, seed=trial + 1, **p, **kw)


# 9 start states; (outcome, pose) of each: docked 0, missed 1, stuck 3.
ENTRANCE_RUNS = [(0, "A"), (0, "A"), (3, "B"), (1, "none"), (0, "C"), (1, "C"), (1, "B"), (0, "A"), (1, "none")]


def entrance_sweep(tmp_path, extra=()):
    m = region_manifest("entrance-region", [3.0], [-0.5, 0.0, 0.5], [-10.0, 0.0, 10.0], [0])
    msgs = [run("entrance-region", m, t, o, p) for t, (o, p) in enumerate(ENTRANCE_RUNS)]
    msgs += [run("entrance-region", m, t, o, p) for t, o, p in extra]
    return write_sweep(tmp_path / "entrance", msgs, m)


def test_g_of_the_poses_by_hand(tmp_path):
    st = regions.load_study(entrance_sweep(tmp_path))
    g = dict(zip(st.rows["trial"].tolist(), st.g_literal.tolist()))
    assert g[0] == pytest.approx(1.0)
    assert g[2] == pytest.approx(0.167527, abs=1e-6)
    assert g[3] == -1.0
    alpha_o = math.atan2(0.8 * math.sin(1.0), 0.7 + 0.8 * math.cos(1.0))
    assert alpha_o == pytest.approx(0.536404, abs=1e-5)
    assert g[4] == pytest.approx(-1.172426, abs=1e-5)


def test_agreement_by_hand(tmp_path):
    st = regions.load_study(entrance_sweep(tmp_path))
    (r,) = regions.entrance_rows(st)
    # g > 0: runs 0, 1, 7 (A) and 2, 6 (B): 5, of them docked 0, 1, 7: 3 -> 0.6
    # g <= 0: runs 3, 8 (no crossing) and 4, 5 (C): 4, of them docked 4: 1 -> 0.25
    # agree: 3 (g > 0 and docked) + 3 (g <= 0, not docked: 3, 5, 8) = 6 of 9
    assert (r["g_pos"], r["g_pos_docked"], r["g_nonpos"], r["g_nonpos_docked"]) == (5, 3, 4, 1)
    assert r["share_g_pos_docked"] == pytest.approx(0.6)
    assert r["share_g_nonpos_docked"] == pytest.approx(0.25)
    assert r["agree"] == 6 and r["share_agree"] == pytest.approx(6 / 9)
    assert (r["docked"], r["stuck"], r["missed"], r["other"]) == (4, 1, 4, 0)
    assert r["runs"] == 9 and r["expected"] == 9


def test_a_repeated_run_counts_once_the_last_written(tmp_path):
    # run 3 written again after the others, docked on the axis: g > 0 now 6 (4 docked), g <= 0 3 (1)
    st = regions.load_study(entrance_sweep(tmp_path, extra=[(3, 0, "A")]))
    assert st.duplicates == 1
    (r,) = regions.entrance_rows(st)
    assert (r["g_pos"], r["g_pos_docked"], r["g_nonpos"], r["g_nonpos_docked"]) == (6, 4, 3, 1)


def test_start_states_from_identity_and_manifest(tmp_path):
    st = regions.load_study(entrance_sweep(tmp_path))
    # trial 5 = start index 5 = (0 * 3 + 1) * 3 + 2: offset 0, heading +10 deg
    i = int(np.flatnonzero(st.rows["trial"] == 5)[0])
    assert (st.distance_m[i], st.offset_m[i], st.heading_deg[i]) == (3.0, 0.0, 10.0)
    x, y, h = logio.region_start_pose(st.manifest, 5)
    assert x == pytest.approx(-3.7 - 0.787846, abs=1e-6) and y == pytest.approx(-0.138919, abs=1e-6)
    assert h == pytest.approx(0.174533, abs=1e-6)


def test_a_start_off_its_state_is_refused_by_the_reader(tmp_path):
    m = region_manifest("entrance-region", [3.0], [-0.5, 0.0, 0.5], [-10.0, 0.0, 10.0], [0])
    msgs = [run("entrance-region", m, t, o, p) for t, (o, p) in enumerate(ENTRANCE_RUNS)]
    msgs[4].start_y_m += 0.01  # the Level 1 perturbation's tolerance does not apply to a region study
    sw = load_sweep(write_sweep(tmp_path / "off", msgs, m))
    assert len(sw.results) == 8
    assert any("not at the manifest's start" in w for w in sw.warnings), sw.warnings


def test_area_and_volume_by_hand():
    # offsets [-1, 0, 1]: trapezoid weights [0.5, 1, 0.5] m; headings [-10, 0, 10]: [5, 10, 5] deg.
    # A plus-shaped docked set [[0,1,0],[1,1,1],[0,1,0]] (heading x offset): 5 + 5 + 10 + 5 + 5 = 30
    # m deg of the grid's 20 deg x 2 m = 40: share 0.75. A full second plane: 40 (share 1).
    # Distances [20, 40]: weights [10, 10] m: volume 10 * 30 + 10 * 40 = 700 of 800 m m deg: 0.875.
    plus = np.array([[0, 1, 0], [1, 1, 1], [0, 1, 0]], float)
    dmap = np.stack([plus, np.ones((3, 3))])
    a, s = regions.region_area(dmap, [-1.0, 0.0, 1.0], [-10.0, 0.0, 10.0])
    assert a.tolist() == pytest.approx([30.0, 40.0]) and s.tolist() == pytest.approx([0.75, 1.0])
    v, vs = regions.region_volume(dmap, [20.0, 40.0], [-1.0, 0.0, 1.0], [-10.0, 0.0, 10.0])
    assert v == pytest.approx(700.0) and vs == pytest.approx(0.875)
    assert math.isnan(regions.region_volume(dmap[:1], [20.0], [-1.0, 0.0, 1.0], [-10.0, 0.0, 10.0])[0])


def test_attraction_rows_by_hand(tmp_path):
    # one law (pgcc), distances [20, 40] x offsets [-1, 0, 1] x headings [-10, 0, 10]: at 20 m the
    # plus shape docks (5 states), at 40 m every state (9); the rest never cross (g = -1).
    m = region_manifest("region-of-attraction", [20.0, 40.0], [-1.0, 0.0, 1.0], [-10.0, 0.0, 10.0], [2])
    msgs = []
    for t in range(18):
        i_d, i_o, i_h = t // 9, (t // 3) % 3, t % 3
        dock_ = i_d == 1 or i_o == 1 or i_h == 1
        msgs.append(run("region-of-attraction", m, t, 0 if dock_ else 1, "A" if dock_ else "none", method_id=2,
                        method="pgcc"))
    st = regions.load_study(write_sweep(tmp_path / "roa", msgs, m))
    (r,) = regions.attraction_rows(st)
    assert r["docked"] == 14 and r["runs"] == 18
    assert r["area_m_deg"] == pytest.approx([30.0, 40.0]) and r["area_share"] == pytest.approx([0.75, 1.0])
    assert r["volume_m2_deg"] == pytest.approx(700.0)
    assert r["mean_g"] == pytest.approx((14 - 4) / 18)  # g = 1 docked on the axis, -1 never crossed


def test_outputs_written_and_printed(tmp_path, capsys):
    d = entrance_sweep(tmp_path)
    out = tmp_path / "out"
    assert cli.main(["regions", d, "--out", str(out)]) == 0
    text = capsys.readouterr().out
    assert "| 1 | (0, 0) | 9 / 9 | 5 | 3 | 0.600 | 4 | 1 | 0.250 |" in text
    assert sorted(os.listdir(out)) == ["regions_entrance.csv", "regions_entrance.md", "regions_entrance.png",
                                       "regions_entrance_crossing.png"]
    assert cli.main(["report", d, "--out", str(tmp_path / "rep")]) == 0
    html = open(tmp_path / "rep" / "index.html", encoding="utf-8").read()
    assert "Entrance region from the physics" in html and "regions_entrance.png" in html


def test_errors_exit_2(tmp_path, capsys, small_sweep):
    assert cli.main(["regions", small_sweep]) == 2  # a protocol sweep is no region study
    assert "not a region study" in capsys.readouterr().err
    assert not os.path.exists(os.path.join(small_sweep, "regions"))
    d = entrance_sweep(tmp_path)
    assert cli.main(["score", d]) == 2  # a region study is not scored over the current grid
    assert "dock-tools regions" in capsys.readouterr().err
    m = region_manifest("entrance-region", [3.0], [0.0], [0.0], [2])  # an entrance study runs hold only
    bad = write_sweep(tmp_path / "bad", [], m)
    assert cli.main(["regions", bad]) == 2
    assert "runs method hold only" in capsys.readouterr().err
    with pytest.raises(SweepError):
        regions.load_study(bad)


def test_the_protocol_report_takes_region_sections(tmp_path, small_sweep):
    d = entrance_sweep(tmp_path)
    out = tmp_path / "rep"
    assert cli.main(["report", small_sweep, "--regions", d, "--out", str(out)]) == 0
    html = open(out / "index.html", encoding="utf-8").read()
    assert "Entrance region from the physics" in html and "region1/regions_entrance.png" in html
    assert os.path.isfile(out / "region1" / "regions_entrance_crossing.png")
