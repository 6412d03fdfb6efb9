// Check suite of the lock-step loop sil::run_one's runs (docs/sil-loop.md): straight docking, every
// law docks, the crossing records and the thrusters' impulse against the drag balance, the outcomes
// (missed, timeout), the plant's yaw rate within r_max.
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <lcm/lcm-cpp.hpp>

#include <dock/plant_truth_t.hpp>
#include <dock/run_result_t.hpp>
#include <dock/thrusters_t.hpp>
#include <dock/usbl_fix_t.hpp>

#include "sil/plant/plant.hpp"
#include "sil/plant/vehicle_params.hpp"
#include "sil/run/run.hpp"
#include "sil/run/run_recorder.hpp"
#include "sil/run/scenario.hpp"
#include "sil/sensing/seed.hpp"
#include "sil/vehicle/methods.hpp"

#include "run_fixtures.hpp"  // last: it includes check.h, whose macros clash with <fstream>

using run_test::decode;
using run_test::Event;
using run_test::kPi;
using run_test::read_log;
using run_test::spec_of;
using run_test::temp_path;

// No current, straight start at the protocol's -300 m: the nose crosses the mouth within 0.05 m
// of the axis, nearly straight, and the vehicle docks. The crossing speed is close to u_dock.
START_TEST(test_straight_docks) {
    sil::RunSpec s = spec_of(3, 1);
    const dock::run_result_t r = sil::run_one(s);
    ck_assert_str_eq(r.outcome_name.c_str(), "docked");
    ck_assert_int_eq(r.outcome, 0);
    ck_assert_int_eq(r.mouth_crossed, 1);
    ck_assert_int_eq(r.throat_crossed, 1);
    ck_assert_double_eq_tol(r.mouth_nose_x_m, -0.70, 1e-12);
    ck_assert_double_lt(std::fabs(r.mouth_nose_y_m), 0.05);
    ck_assert_double_lt(std::fabs(r.mouth_heading_rad), 2.0 * kPi / 180.0);
    ck_assert_double_eq_tol(r.mouth_speed_mps, 1.0, 0.05);
    ck_assert_double_eq_tol(r.throat_nose_x_m, 0.0, 1e-12);
    // Schema 2: {B} (the CG) is half the hull length (0.8 m) behind the nose along the heading,
    // which is within 2 deg of 0: x_B = -0.70 - 0.8 cos(psi) in [-1.5, -1.4995], |y_B - y_nose|
    // <= 0.8 sin(2 deg) = 0.028 m. Without current the course over ground is the heading within
    // the small sway of the straight run, so the crab angle is small; the speed is the same.
    ck_assert_int_eq(r.schema_version, 3);
    ck_assert_int_eq(r.attempts, 1);  // no supervisor: one approach
    ck_assert_str_eq(r.station_estimate.c_str(), "truth");
    ck_assert_str_eq(r.law_settings.c_str(), "");
    ck_assert_double_eq_tol(r.mouth_cg_x_m, -1.5, 5e-4);
    ck_assert_double_lt(std::fabs(r.mouth_cg_y_m - r.mouth_nose_y_m), 0.028);
    ck_assert_double_lt(std::fabs(r.mouth_crab_rad), 1.0 * kPi / 180.0);
    ck_assert_double_lt(std::fabs(sil::wrap_pi(r.mouth_heading_rad - r.mouth_course_rad - r.mouth_crab_rad)), 1e-12);
    ck_assert_double_eq_tol(r.throat_cg_x_m, -0.8, 5e-4);
    // 300 m at about 1 m/s plus the settle time, well inside the automatic limit 300*1.5+60 = 510 s
    ck_assert_double_gt(r.sim_time_s, 290.0);
    ck_assert_double_lt(r.sim_time_s, 330.0);
    ck_assert_double_eq_tol(r.time_limit_s, std::hypot(r.start_x_m, r.start_y_m) * 1.5 + 60.0, 1e-9);
    // docked: the end state is in the tube (CG within the tube radius of the axis)
    ck_assert_double_lt(std::fabs(r.final_y_m), 0.16);
}
END_TEST

// Every law docks at least one Level 1 run with no current (trials 0..2).
START_TEST(test_every_law_docks) {
    for (int m = 1; m <= sil::method_count(); ++m) {
        bool docked = false;
        std::string seen;
        for (int trial = 0; trial < 3 && !docked; ++trial) {
            sil::RunSpec s = spec_of(m, 1);
            s.trial = trial;
            const dock::run_result_t r = sil::run_one(s);
            docked = r.outcome == 0;
            seen += r.outcome_name + " ";
        }
        ck_assert_msg(docked, "method %d never docked: %s", m, seen.c_str());
    }
}
END_TEST

// The crossing records and the thrusters' surge impulse m_T of a straight entry. Without
// contact, from the mouth (x = -0.70) to the throat (x = 0) the surge balance is
// M_tot du/dt = T - X_u u - X_|u|u u|u|; over 0.7 m at a nearly constant u the impulse is
// m_T = (M_tot * (u2 - u1) + drag(u) * (t2 - t1)), with drag from the plant's parameters
// (independent of the loop's integration). Tolerance 3 %.
START_TEST(test_crossings_and_impulse) {
    const std::string path = temp_path("impulse");
    sil::RunSpec s = spec_of(3, 1, -40.0);
    s.log_path = path;
    const dock::run_result_t r = sil::run_one(s);
    ck_assert_int_eq(r.outcome, 0);
    // Hull radius 0.115 m < throat 0.16 m: a centred entry touches nothing before the throat
    // (PLANT_TRUTH at 10 Hz; a later touch of the tube's end stop would not matter here).
    int contacts_before = 0;
    int truth_events = 0;
    double effort_10hz = 0.0;  // the surge thrusters' |T| summed over the log's 10 Hz THRUSTERS samples x 0.1 s
    for (const Event& e : read_log(path)) {
        if (e.channel == "THRUSTERS" && e.timestamp < static_cast<int64_t>(std::llround(r.sim_time_s * 1e6))) {
            const dock::thrusters_t t = decode<dock::thrusters_t>(e);
            effort_10hz += (std::fabs(t.thrust_n[0]) + std::fabs(t.thrust_n[1])) * 0.1;
        }
        if (e.channel == "PLANT_TRUTH") {
            const dock::plant_truth_t t = decode<dock::plant_truth_t>(e);
            ++truth_events;
            if (static_cast<double>(t.utime) * 1e-6 < r.throat_time_s && t.contact_count > 0) {
                ++contacts_before;
            }
        }
    }
    std::remove(path.c_str());
    ck_assert_int_gt(truth_events, 300);
    ck_assert_int_eq(contacts_before, 0);
    const double t12 = r.throat_time_s - r.mouth_time_s;
    ck_assert_double_eq_tol(t12, 0.70 / r.mouth_speed_mps, 0.05);
    const sil::VehicleParams vp = sil::sparus2_params();
    const double u = 0.5 * (r.mouth_speed_mps + r.throat_speed_mps);
    const double drag = vp.linear_damping[0] * u + vp.surge_quadratic_damping * u * u;
    const double m_tot = vp.mass_kg + vp.added_mass[0];
    const double expect = m_tot * (r.throat_speed_mps - r.mouth_speed_mps) + drag * t12;
    ck_assert_double_gt(expect, 10.0);
    ck_assert_double_eq_tol(r.thruster_impulse_ns, expect, 0.03 * expect);
    ck_assert_double_eq_tol(r.vehicle_mass_kg, vp.mass_kg, 1e-12);
    // schema 3: the effort over the run (trapezoid per plant step) against the 10 Hz samples of the
    // log (rectangle rule; the thrust varies slowly once the rotors are up), and above the impulse
    ck_assert_double_gt(effort_10hz, 1000.0);
    ck_assert_double_eq_tol(r.thruster_effort_ns, effort_10hz, 0.02 * effort_10hz);
    ck_assert_double_gt(r.thruster_effort_ns, r.thruster_impulse_ns);
}
END_TEST

// Outcome rules: a start 3 m beside the axis, 4 m in front of the station, cannot turn in:
// the nose reaches the mouth plane outside the rim -> missed at once. A short limit -> timeout.
START_TEST(test_outcomes) {
    sil::RunSpec s = spec_of(1, 1, -4.5);
    s.start_y_m = 3.0;
    const dock::run_result_t m = sil::run_one(s);
    ck_assert_str_eq(m.outcome_name.c_str(), "missed");
    ck_assert_int_eq(m.outcome, 1);
    ck_assert_int_eq(m.mouth_crossed, 1);
    ck_assert_double_gt(std::fabs(m.mouth_nose_y_m), 0.5);
    ck_assert_int_eq(m.throat_crossed, 0);
    ck_assert_double_lt(m.sim_time_s, 20.0);

    sil::RunSpec t = spec_of(3, 3, -100.0);
    t.time_limit_s = 5.0;
    const dock::run_result_t to = sil::run_one(t);
    ck_assert_str_eq(to.outcome_name.c_str(), "timeout");
    ck_assert_int_eq(to.outcome, 2);
    ck_assert_int_eq(to.mouth_crossed, 0);
    ck_assert_double_eq_tol(to.sim_time_s, 5.0, 1e-9);
    ck_assert_double_eq_tol(to.dock_speed_mps, 0.3, 1e-12);  // Level 3 default
    ck_assert_double_gt(to.final_x_m, -100.0);               // it did start moving
}
END_TEST

// A 90 deg heading error at the start (Level 1, seen in the log's PLANT_TRUTH at 10 Hz): the
// plant's yaw rate stays within r_max (3 % for the rate loop's residual overshoot) and reaches it.
START_TEST(test_plant_yaw_rate_limit) {
    const std::string path = temp_path("yaw");
    sil::RunSpec s = spec_of(3, 1, -60.0);
    s.start_heading_rad = kPi / 2.0;
    s.time_limit_s = 40.0;
    s.log_path = path;
    sil::run_one(s);
    const double r_max =
        sil::controller_params_for(sil::sparus2_params(), sil::loop_rates::kControlPeriodS).yaw_rate_max_radps;
    double peak = 0.0;
    int n = 0;
    for (const Event& e : read_log(path)) {
        if (e.channel == "PLANT_TRUTH") {
            peak = std::fmax(peak, std::fabs(decode<dock::plant_truth_t>(e).nu_ground[5]));
            ++n;
        }
    }
    std::remove(path.c_str());
    ck_assert_int_ge(n, 300);
    ck_assert_double_le(peak, 1.03 * r_max);
    ck_assert_double_ge(peak, 0.9 * r_max);
}
END_TEST

int main() {
    Suite* s = suite_create("run");
    TCase* runs = tcase_create("runs");
    tcase_set_timeout(runs, 300);
    tcase_add_test(runs, test_straight_docks);
    tcase_add_test(runs, test_every_law_docks);
    tcase_add_test(runs, test_crossings_and_impulse);
    tcase_add_test(runs, test_outcomes);
    tcase_add_test(runs, test_plant_yaw_rate_limit);
    suite_add_tcase(s, runs);
    SRunner* sr = srunner_create(s);
    srunner_run_all(sr, CK_NORMAL);
    const int failed = srunner_ntests_failed(sr);
    srunner_free(sr);
    return failed == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
