"""Geometric value g (eqs. 43-46), collision analysis (39-42), score and its standard deviation.

Golden values are worked out by hand below (atan values from a pocket calculation with the math
module, not from the code under test)."""

import math

import numpy as np
import pytest

from libdock_tools import analysis
from libdock_tools.sweep import summarise
from libdock_tools.logio import to_structured
from libdock_tools._lcm import dock

from conftest import result_msg

# Common numbers: a crossing at x_e = -0.7 m, |y_e| = 0.2 m
#   |alpha_o| = atan(0.2 / 0.7) = 0.2782996590 rad; 1 + |alpha_o| = 1.2782996590
A_O = 0.2782996590051114


def test_ideal_entry_on_the_axis_gives_one():
    # y_e = 0, alpha = 0: alpha_o = atan2(0, 0.7) = 0, e_alpha = 0 -> g = 1 - w * 0 * 1 = 1
    assert analysis.geometric_value(-0.7, 0.0, 0.0) == pytest.approx(1.0, abs=1e-12)


def test_alpha_o_points_at_the_station_centre():
    # From (-0.7, +0.2) the centre (0, 0) lies at bearing atan2(-0.2, 0.7) = -0.27830 rad
    ao, e, w = analysis.entrance_terms(-0.7, 0.2, 0.0)
    assert float(ao) == pytest.approx(-A_O, abs=1e-12)
    assert abs(A_O - math.atan(0.2 / 0.7)) < 1e-15


def test_weight_w1_starboard_side_heading_parallel():
    # y_e = +0.2, alpha = 0: e_alpha = 0 - (-0.27830) = +0.27830; sgn(y_e) = sgn(e_alpha) = +1 -> w1 = 1
    # g = 1 - 1 * 0.27830 * 1.27830 = 1 - 0.35575036 = 0.64424964
    ao, e, w = analysis.entrance_terms(-0.7, 0.2, 0.0)
    assert float(w) == 1.0
    assert float(analysis.geometric_value(-0.7, 0.2, 0.0)) == pytest.approx(0.6442496408, abs=1e-9)


def test_weight_w1_port_side_mirror():
    # y_e = -0.2, alpha = 0: alpha_o = +0.27830, e_alpha = -0.27830; both signs -1 -> w1; same g = 0.64424964
    ao, e, w = analysis.entrance_terms(-0.7, -0.2, 0.0)
    assert float(w) == 1.0
    assert float(analysis.geometric_value(-0.7, -0.2, 0.0)) == pytest.approx(0.6442496408, abs=1e-9)


def test_weight_w2_starboard_side_turned_past_the_centre():
    # y_e = +0.2, alpha = -0.5: e_alpha = -0.5 + 0.27830 = -0.22170; sgn(y_e) = +1 != sgn(e_alpha) = -1 -> w2 = 3.05
    # g = 1 - 3.05 * 0.22170034 * 1.27829966 = 1 - 3.05 * 0.28339947 = 1 - 0.86436838 = 0.13563162
    ao, e, w = analysis.entrance_terms(-0.7, 0.2, -0.5)
    assert float(w) == 3.05
    assert float(analysis.geometric_value(-0.7, 0.2, -0.5)) == pytest.approx(0.1356316156, abs=1e-9)


def test_weight_w2_port_side_mirror():
    # y_e = -0.2, alpha = +0.5: e_alpha = +0.22170, sgn(y_e) = -1 -> w2; same g = 0.13563162
    assert float(analysis.geometric_value(-0.7, -0.2, 0.5)) == pytest.approx(0.1356316156, abs=1e-9)


def test_e_alpha_is_wrapped():
    # y_e = +0.2, alpha = 3.0: alpha - alpha_o = 3.27830 > pi -> wrapped to 3.27830 - 2 pi = -3.00489
    # sgn(y_e) = + != sgn(e) = - -> w2; g = 1 - 3.05 * 3.00489 * 1.27830 = -10.71549
    ao, e, w = analysis.entrance_terms(-0.7, 0.2, 3.0)
    assert float(e) == pytest.approx(-3.004885648, abs=1e-9)
    assert float(analysis.geometric_value(-0.7, 0.2, 3.0)) == pytest.approx(-10.7154901132, abs=1e-8)


def test_on_the_axis_any_heading_error_takes_w2():
    # y_e = 0: sgn(y_e) = 0, e_alpha = 0.1 -> signs differ -> w2: g = 1 - 3.05 * 0.1 * (1 + 0) = 0.695
    assert float(analysis.geometric_value(-0.7, 0.0, 0.1)) == pytest.approx(0.695, abs=1e-12)


def test_timeout_and_non_finite_give_minus_one():
    g = analysis.geometric_value([-0.7, -0.7, -0.7], [0.0, 0.0, np.nan], [0.0, 0.0, 0.0],
                                 crossed=[True, False, True])
    # crossed ideal -> 1; never crossed (timeout) -> -1 whatever the stored numbers; NaN -> -1
    assert g.tolist() == [1.0, -1.0, -1.0]


def test_vectorised_shape_is_kept():
    y = np.zeros((4, 5))
    assert analysis.geometric_value(-0.7, y, 0.0).shape == (4, 5)


def test_collision_analysis_by_hand():
    # M = 52 kg, |v1| = 1.0 m/s, |v2| = 0.6 m/s, m_T = 10 N s:
    # m_s1 = 52, m_s2 = 31.2, m_l = m_T + m_s1 - m_s2 = 10 + 52 - 31.2 = 30.8 N s
    c = analysis.collision_analysis(52.0, 1.0, 0.6, 10.0)
    assert float(c["m_s1"]) == pytest.approx(52.0)
    assert float(c["m_s2"]) == pytest.approx(31.2)
    assert float(c["m_l"]) == pytest.approx(30.8)
    # speeds are magnitudes: -1.0 counts as 1.0; invalid rows (a section not crossed) are NaN
    c = analysis.collision_analysis([52.0, 52.0], [-1.0, 1.0], [0.6, 0.6], [10.0, 10.0], valid=[True, False])
    assert c["m_l"][0] == pytest.approx(30.8)
    assert np.isnan(c["m_l"][1])


def test_trapezoid_weights():
    # uniform step 0.1 over 5 points: 0.05, 0.1, 0.1, 0.1, 0.05 (sum = span 0.4)
    assert analysis.trapezoid_weights([-0.2, -0.1, 0.0, 0.1, 0.2]) == pytest.approx([0.05, 0.1, 0.1, 0.1, 0.05])
    # non-uniform 0, 1, 3: ends 0.5 and 1.0, middle (3 - 0) / 2 = 1.5
    assert analysis.trapezoid_weights([0.0, 1.0, 3.0]) == pytest.approx([0.5, 1.5, 1.0])
    assert analysis.trapezoid_weights([0.3]) == pytest.approx([1.0])
    with pytest.raises(ValueError):
        analysis.trapezoid_weights([0.0, 0.0])


GRID9 = np.round(np.arange(-4, 5) * 0.1, 10)


def test_score_all_ones_is_one_and_all_negative_is_zero():
    assert analysis.score(np.ones((9, 9)), GRID9, GRID9) == pytest.approx(1.0, abs=1e-12)
    assert analysis.score(-np.ones((9, 9)), GRID9, GRID9) == 0.0
    assert analysis.score(np.full((9, 9), -0.01), GRID9, GRID9) == 0.0


def test_score_known_mixture_3x3():
    # grid u = v = {-0.1, 0, 0.1}: 1-D weights 0.05, 0.1, 0.05; 2-D weights: corners 0.0025,
    # edges 0.005, centre 0.01; total 0.04 (= 0.2 x 0.2).
    g = np.array([[1.0, 0.5, -2.0],
                  [0.5, 0.8, -1.0],
                  [-1.0, -1.0, -1.0]])
    # positive part: corner 1 * 0.0025 + two edges 0.5 * 0.005 + centre 0.8 * 0.01 = 0.0025 + 0.005 + 0.008
    #              = 0.0155; score = 0.0155 / 0.04 = 0.3875
    c = [-0.1, 0.0, 0.1]
    assert analysis.score(g, c, c) == pytest.approx(0.3875, abs=1e-12)
    # a point without runs (NaN) counts as 0: centre only = 1 -> 0.01 / 0.04 = 0.25
    g2 = np.full((3, 3), np.nan)
    g2[1, 1] = 1.0
    assert analysis.score(g2, c, c) == pytest.approx(0.25, abs=1e-12)


def test_score_single_interior_point_on_the_full_grid():
    # 9 x 9 grid: an interior point weighs 0.1 * 0.1 = 0.01, the total is 0.8 * 0.8 = 0.64 -> 0.015625
    g = np.full((9, 9), -1.0)
    g[4, 4] = 1.0
    assert analysis.score(g, GRID9, GRID9) == pytest.approx(0.015625, abs=1e-12)


def test_score_batch_axes():
    maps = np.stack([np.ones((9, 9)), -np.ones((9, 9))])
    assert analysis.score(maps, GRID9, GRID9) == pytest.approx([1.0, 0.0])


def test_summary_score_and_std_by_hand():
    # Grid: u = {0} (one value: weight 1), v = {0, 0.1} (weights 0.05, 0.05). Two trials.
    # trial 0: g = 1 at both currents -> trial score (0.05 + 0.05) / 0.1 = 1
    # trial 1: g = 1 at v = 0, timeout (g = -1) at v = 0.1 -> trial score 0.05 / 0.1 = 0.5
    # mean map: g_bar = (1, 0) -> score 0.5 ; trial mean 0.75 ;
    # trial std (ddof = 1) = sqrt(((1 - 0.75)^2 + (0.5 - 0.75)^2) / 1) = sqrt(0.125) = 0.35355339
    ideal = dict(mouth_nose_y_m=0.0, mouth_heading_rad=0.0)
    msgs = [
        result_msg(current_x_mps=0.0, current_y_mps=0.0, trial=0, **ideal),
        result_msg(current_x_mps=0.0, current_y_mps=0.1, trial=0, **ideal),
        result_msg(current_x_mps=0.0, current_y_mps=0.0, trial=1, **ideal),
        result_msg(current_x_mps=0.0, current_y_mps=0.1, trial=1, outcome=2, mouth_crossed=0, throat_crossed=0),
    ]
    r = to_structured(msgs, dock.run_result_t)
    s = summarise(r, {"trials": 2})
    assert s.gbar[0, 0].ravel().tolist() == pytest.approx([1.0, 0.0])
    assert s.score[0, 0] == pytest.approx(0.5)
    assert s.score_mean[0, 0] == pytest.approx(0.75)
    assert s.score_std[0, 0] == pytest.approx(math.sqrt(0.125))
    assert s.n_trial_maps[0, 0] == 2
    assert s.counts[0, 0, :3].tolist() == [3, 0, 1]


def test_summary_drops_duplicates_keeping_the_last():
    # The same run written twice (a resumed sweep): the last copy (a timeout) is used -> g_bar = -1.
    msgs = [result_msg(trial=0, mouth_nose_y_m=0.0, mouth_heading_rad=0.0),
            result_msg(trial=0, outcome=2, mouth_crossed=0, throat_crossed=0)]
    s = summarise(to_structured(msgs, dock.run_result_t), {})
    assert s.duplicates == 1
    assert s.gbar[0, 0, 0, 0] == -1.0
    assert s.runs[0, 0] == 1


def test_link_faults_are_counted_not_scored():
    """A run a PIL link fault ended (outcome 7) is not the law's: counted, left out of g and the score;
    its run done again (a later event) is scored. Grid u = {0}, v = {0, 0.1}, one trial:
    v = 0: a link fault, then the run again, ideal (g = 1); v = 0.1: a link fault only (no result):
    g_bar = (1, nan) -> score (0.05 * 1) / 0.1 = 0.5 (a missing point counts as a failure)."""
    ideal = dict(mouth_nose_y_m=0.0, mouth_heading_rad=0.0)
    link = dict(outcome=7, mouth_crossed=0, throat_crossed=0)
    msgs = [result_msg(current_x_mps=0.0, current_y_mps=0.0, **link),
            result_msg(current_x_mps=0.0, current_y_mps=0.1, **link),
            result_msg(current_x_mps=0.0, current_y_mps=0.0, **ideal)]
    s = summarise(to_structured(msgs, dock.run_result_t), {"currents_u_mps": [0.0], "currents_v_mps": [0.0, 0.1],
                                                           "trials": 1})
    assert s.gbar[0, 0, 0].tolist()[0] == 1.0 and math.isnan(s.gbar[0, 0, 0, 1])
    assert s.score[0, 0] == pytest.approx(0.5)
    assert s.runs[0, 0] == 1 and s.duplicates == 0
    names = s.count_names
    assert s.counts[0, 0, names.index("link_fault")] == 2 and s.counts[0, 0, names.index("docked")] == 1
    assert any("2 runs ended by a PIL link fault" in n for n in s.notes)


# Hand-computed crossings in the survey reading (docs/scoring.md). The nose meets the mouth plane
# x = -0.7 m; {B} (the CG) is 0.8 m behind it along the heading. A current towards +y, so the crab
# angle that holds a line points the nose to -y: heading psi = -10 deg = -0.1745329 rad,
# 0.8 cos(10 deg) = 0.7878462, 0.8 sin(10 deg) = 0.1389185, x_B = -0.7 - 0.7878462 = -1.4878462.
PSI = -math.radians(10.0)
X_B = -0.7 - 0.8 * math.cos(math.radians(10.0))


def crossing(y_b, psi=PSI, course=None, outcome=0):
    nose_y = y_b + 0.8 * math.sin(psi)
    return result_msg(outcome=outcome, mouth_nose_y_m=nose_y, mouth_heading_rad=psi, mouth_cg_x_m=X_B,
                      mouth_cg_y_m=y_b, mouth_course_rad=psi if course is None else course)


def g_of(msg, reading, literal=False):
    r = to_structured([msg], dock.run_result_t)
    return float(analysis.entrance_g(r, reading, literal=literal)[0])


def test_survey_reading_crabbed_on_the_axis():
    # {B} on the axis (y_B = 0), crabbed -10 deg, moving along the axis (course 0).
    # survey: alpha_o = atan2(0, 1.4878) = 0, e_alpha = -0.1745329; nose y = -0.1389 < 0 and
    #   e_alpha < 0: w1 = 1; g = 1 - 0.1745329 = 0.8254671.
    # nose:   alpha_o = atan2(0.1389185, 0.7) = 0.1959096, e_alpha = -0.1745329 - 0.1959096 = -0.3704425,
    #   w1; g = 1 - 0.3704425 * 1.1959096 = 0.5569842 (the reading that halves a crabbing law's g).
    # course: alpha = 0 = alpha_o: g = 1.
    m = crossing(0.0, course=0.0)
    assert g_of(m, "survey") == pytest.approx(0.8254671, abs=1e-7)
    assert g_of(m, "nose") == pytest.approx(0.5569842, abs=1e-7)
    assert g_of(m, "course") == pytest.approx(1.0, abs=1e-12)


def test_survey_reading_offset_downstream():
    # {B} 0.2 m downstream (+y), crabbed -10 deg: nose y = 0.2 - 0.1389185 = +0.0610815.
    # alpha_o = atan2(-0.2, 1.4878462) = -0.1336215, e_alpha = -0.1745329 + 0.1336215 = -0.0409114;
    # sgn(nose y) = +1 != sgn(e_alpha) = -1: w2 = 3.05; g = 1 - 3.05 * 0.0409114 * 1.1336215 = 0.8585469.
    assert g_of(crossing(0.2), "survey") == pytest.approx(0.8585469, abs=1e-7)


def test_survey_reading_offset_upstream():
    # {B} 0.2 m upstream (-y), crabbed -10 deg: nose y = -0.3389185.
    # alpha_o = atan2(0.2, 1.4878462) = +0.1336215, e_alpha = -0.1745329 - 0.1336215 = -0.3081544;
    # both signs negative: w1 = 1; g = 1 - 0.3081544 * 1.1336215 = 0.6506695.
    assert g_of(crossing(-0.2), "survey") == pytest.approx(0.6506695, abs=1e-7)


def test_survey_reading_outside_the_rim():
    # heading 0, {B} 0.9 m off the axis: the nose crosses at y = 0.9, outside the 0.5 m rim.
    # x_B = -1.5, alpha_o = atan2(-0.9, 1.5) = -0.5404195, e_alpha = +0.5404195, w1;
    # eq. 46 gives 1 - 0.5404195 * 1.5404195 = 0.1675273. Not docked (missed): min(g, 0) = 0;
    # if the contacts had slid it in (docked), the formula's value stands.
    m = result_msg(outcome=1, mouth_nose_y_m=0.9, mouth_heading_rad=0.0, mouth_cg_x_m=-1.5, mouth_cg_y_m=0.9)
    assert g_of(m, "survey") == 0.0
    assert g_of(m, "survey", literal=True) == pytest.approx(0.1675273, abs=1e-7)
    m.outcome = 0
    assert g_of(m, "survey") == pytest.approx(0.1675273, abs=1e-7)
    # a run that never crossed: -1 in every reading
    m.mouth_crossed = 0
    assert all(g_of(m, r) == -1.0 for r in analysis.READINGS)


def test_unknown_reading_is_an_error():
    with pytest.raises(ValueError, match="unknown reading 'tail'"):
        analysis.check_reading("tail")


def test_summary_non_docked_rule_and_literal():
    # one run aimed at the centre from y = 0.6 (outcome missed): the non-docked rule gives g_bar = 0,
    # the literal formula g_bar = 1 (nose reading: alpha = alpha_o = -atan(6/7))
    msgs = [result_msg(outcome=1, mouth_nose_y_m=0.6, mouth_heading_rad=-math.atan(6 / 7), throat_crossed=0)]
    r = to_structured(msgs, dock.run_result_t)
    s = summarise(r, {}, reading="nose")
    assert s.gbar[0, 0, 0, 0] == 0.0 and s.score[0, 0] == 0.0 and s.capped == 1 and not s.literal_g
    s = summarise(r, {}, reading="nose", literal_g=True)
    assert s.gbar[0, 0, 0, 0] == pytest.approx(1.0) and s.score[0, 0] == pytest.approx(1.0) and s.literal_g
