// Check suite of the loop's rules without a run (sil/run/, docs/sil-loop.md): the level and scenario
// helpers, bad specs refused, and the outcome rules on synthetic samples.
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

using run_test::kPi;
using run_test::spec_of;

START_TEST(test_bad_specs) {
    const struct {
        const char* what;
        void (*edit)(sil::RunSpec&);
    } cases[] = {
        {"method 0", [](sil::RunSpec& s) { s.method_id = 0; }},
        {"method past the table", [](sil::RunSpec& s) { s.method_id = sil::method_count() + 1; }},
        {"level 4", [](sil::RunSpec& s) { s.level = 4; }},
        {"NaN current", [](sil::RunSpec& s) { s.current_x_mps = NAN; }},
        {"negative trial", [](sil::RunSpec& s) { s.trial = -1; }},
        {"start inside the funnel", [](sil::RunSpec& s) { s.start_x_m = -1.0; }},
        {"negative dock speed", [](sil::RunSpec& s) { s.dock_speed_mps = -1.0; }},
        {"infinite time limit", [](sil::RunSpec& s) { s.time_limit_s = INFINITY; }},
        {"current index -2", [](sil::RunSpec& s) { s.current_index = -2; }},
    };
    for (const auto& c : cases) {
        sil::RunSpec s = spec_of(3, 1, -40.0);
        c.edit(s);
        bool threw = false;
        try {
            sil::run_one(s);
        } catch (const std::invalid_argument&) {
            threw = true;
        }
        ck_assert_msg(threw, "no std::invalid_argument for %s", c.what);
    }
    sil::RunSpec s = spec_of(3, 1, -40.0);
    s.log_path =
        "/tmp/sil_test_run_absent_" + std::to_string(::getpid()) + "/x.lcmlog";  // a directory that is not there
    bool threw = false;
    try {
        sil::run_one(s);
    } catch (const std::runtime_error&) {
        threw = true;
    }
    ck_assert_msg(threw, "no std::runtime_error for an unwritable log path");
}
END_TEST

START_TEST(test_helpers) {
    ck_assert_double_eq(sil::level_dock_speed_mps(1), 1.0);
    ck_assert_double_eq(sil::level_dock_speed_mps(3), 0.3);
    // 300 m at 0.3 m/s: 1000 s * 1.5 + 60 = 1560 s
    ck_assert_double_eq_tol(sil::automatic_time_limit_s(300.0, 0.3), 1560.0, 1e-9);
    ck_assert_int_eq(sil::protocol_current_index(-0.4, -0.4), 0);
    ck_assert_int_eq(sil::protocol_current_index(0.0, 0.0), 40);   // 4 * 9 + 4
    ck_assert_int_eq(sil::protocol_current_index(0.2, -0.3), 55);  // 6 * 9 + 1
    ck_assert_int_eq(sil::protocol_current_index(0.4, 0.4), 80);
    ck_assert_int_eq(sil::protocol_current_index(0.25, 0.0), -1);
    ck_assert_int_eq(sil::protocol_current_index(0.5, 0.0), -1);
    ck_assert_str_eq(sil::outcome_name(sil::Outcome::Stuck).c_str(), "stuck");
    // crossing interpolation: x from -1.0 to -0.5 over [10, 10.01] s, plane -0.7 -> f = 0.6
    sil::NoseSample a;
    sil::NoseSample b;
    a.t_s = 10.0;
    b.t_s = 10.01;
    a.nose_m[0] = -1.0;
    b.nose_m[0] = -0.5;
    a.nose_m[1] = 0.1;
    b.nose_m[1] = 0.2;
    a.heading_rad = kPi - 0.1;  // across the wrap: +179.9 -> -179.9 deg goes the short way
    b.heading_rad = -kPi + 0.1;
    a.vel_d_mps[0] = 1.0;
    b.vel_d_mps[0] = 1.0;
    sil::Crossing c;
    ck_assert(sil::find_crossing(-0.7, a, b, &c));
    ck_assert_double_eq_tol(c.fraction, 0.6, 1e-12);
    ck_assert_double_eq_tol(c.t_s, 10.006, 1e-12);
    ck_assert_double_eq_tol(c.y_m, 0.16, 1e-12);
    ck_assert_double_eq_tol(c.heading_rad, -kPi + 0.02, 1e-12);  // pi - 0.1 + 0.6 * 0.2, wrapped
    ck_assert_double_eq_tol(c.speed_mps, 1.0, 1e-12);
    // course over ground atan2(0, 1) = 0; crab = heading - course = -pi + 0.02
    ck_assert_double_eq_tol(c.course_rad, 0.0, 1e-12);
    ck_assert_double_eq_tol(c.crab_rad, -kPi + 0.02, 1e-12);
    // the centre of gravity is interpolated at the same fraction: x -1.8 -> -1.3 gives -1.5,
    // y 0.3 -> -0.2 gives 0.3 + 0.6 * (-0.5) = 0.0; a velocity (0.6, -0.6) gives course -45 deg
    // and crab = heading - course = (-pi + 0.02) + pi/4
    a.cg_m[0] = -1.8;
    b.cg_m[0] = -1.3;
    a.cg_m[1] = 0.3;
    b.cg_m[1] = -0.2;
    a.vel_d_mps[0] = 0.6;
    b.vel_d_mps[0] = 0.6;
    a.vel_d_mps[1] = -0.6;
    b.vel_d_mps[1] = -0.6;
    ck_assert(sil::find_crossing(-0.7, a, b, &c));
    ck_assert_double_eq_tol(c.cg_x_m, -1.5, 1e-12);
    ck_assert_double_eq_tol(c.cg_y_m, 0.0, 1e-12);
    ck_assert_double_eq_tol(c.course_rad, -kPi / 4.0, 1e-12);
    ck_assert_double_eq_tol(c.crab_rad, -kPi + 0.02 + kPi / 4.0, 1e-12);
    // at rest the course is undefined: reported as the heading, crab 0
    for (int i = 0; i < 3; ++i) {
        a.vel_d_mps[i] = 0.0;
        b.vel_d_mps[i] = 0.0;
    }
    ck_assert(sil::find_crossing(-0.7, a, b, &c));
    ck_assert_double_eq_tol(c.course_rad, c.heading_rad, 1e-15);
    ck_assert_double_eq(c.crab_rad, 0.0);
    ck_assert(!sil::find_crossing(-0.7, b, a, &c));  // backwards is not a crossing
    ck_assert(!sil::find_crossing(-0.2, a, b, &c));  // not reached
}
END_TEST

// The outcome rules on synthetic samples (station: mouth -0.70 m, R 0.50 m, throat 0.16 m).
START_TEST(test_outcome_rules) {
    sil::Outcome o = sil::Outcome::Timeout;
    const double centre[3] = {-5.0, 0.0, 0.0};
    // stuck: in contact with the nose held at -0.9 m: ends exactly 10 s after the last progress
    {
        sil::OutcomeRules rules{sil::OutcomeLimits{}};
        const double nose[3] = {-0.9, 0.0, 0.0};
        bool ended = false;
        double t_end = -1.0;
        for (int k = 0; k <= 1200 && !ended; ++k) {
            const double t = 0.01 * k;
            ended = rules.check(t, centre, nose, 1, false, &o);
            t_end = t;
        }
        ck_assert(ended);
        ck_assert(o == sil::Outcome::Stuck);
        ck_assert_double_eq_tol(t_end, 10.0, 1e-9);
    }
    // the same without contact never ends before the limit, then times out
    {
        sil::OutcomeRules rules{sil::OutcomeLimits{}};
        const double nose[3] = {-0.9, 0.0, 0.0};
        for (int k = 0; k < 2000; ++k) {
            ck_assert(!rules.check(0.01 * k, centre, nose, 0, false, &o));
        }
        ck_assert(rules.check(20.0, centre, nose, 0, true, &o));
        ck_assert(o == sil::Outcome::Timeout);
    }
    // progress of more than 5 cm every few seconds in contact is not stuck
    {
        sil::OutcomeRules rules{sil::OutcomeLimits{}};
        for (int k = 0; k < 3000; ++k) {
            const double nose[3] = {-30.0 + 0.0003 * k, 0.0, 0.0};  // 3 cm/s
            ck_assert(!rules.check(0.01 * k, centre, nose, 1, false, &o));
        }
    }
    // a first mouth crossing outside the radius (0.6 m) does not end the run (the hull may still
    // meet the rim or the cone and slide in); a later inside one is ignored
    {
        sil::OutcomeRules rules{sil::OutcomeLimits{}};
        rules.on_mouth_crossing(0.6, 0.0);
        rules.on_mouth_crossing(0.1, 0.0);
        ck_assert(rules.mouth_crossed() && !rules.crossed_inside_rim());
        const double nose[3] = {-0.69, 0.6, 0.0};
        ck_assert(!rules.check(1.0, centre, nose, 0, false, &o));
        // ... but backing 2 m away from the mouth plane after it is a miss (x < -2.70)
        const double away[3] = {-2.71, 0.9, 0.0};
        ck_assert(rules.check(2.0, centre, away, 0, false, &o));
        ck_assert(o == sil::Outcome::Missed);
        // radius in 3-D: y 0.4, z 0.4 -> 0.566 m > 0.5 m
        sil::OutcomeRules r3{sil::OutcomeLimits{}};
        r3.on_mouth_crossing(0.4, 0.4);
        ck_assert(!r3.crossed_inside_rim());
        // the tube at the throat plane: 0.16 + 0.05 m
        ck_assert(r3.in_tube(0.21, 0.0) && !r3.in_tube(0.15, 0.15));
    }
    // missed beside the station: the CG at x >= 0, 0.8 m off the axis
    {
        sil::OutcomeRules rules{sil::OutcomeLimits{}};
        const double cg[3] = {0.05, 0.8, 0.0};
        const double nose[3] = {0.85, 0.8, 0.0};
        ck_assert(rules.check(1.0, cg, nose, 0, false, &o));
        ck_assert(o == sil::Outcome::Missed);
    }
    // missed after backing out: crossed inside the rim, then the nose 2 m in front of the mouth (x < -2.70)
    {
        sil::OutcomeRules rules{sil::OutcomeLimits{}};
        rules.on_mouth_crossing(0.1, 0.0);
        const double in[3] = {-0.5, 0.1, 0.0};
        ck_assert(!rules.check(1.0, centre, in, 1, false, &o));
        const double out1[3] = {-2.69, 0.1, 0.0};
        ck_assert(!rules.check(2.0, centre, out1, 0, false, &o));
        const double out2[3] = {-2.71, 0.1, 0.0};
        ck_assert(rules.check(3.0, centre, out2, 0, false, &o));
        ck_assert(o == sil::Outcome::Missed);
    }
    // docked: 1 s past the throat inside throat radius + 0.05 m; leaving the tube restarts the clock
    {
        sil::OutcomeRules rules{sil::OutcomeLimits{}};
        rules.on_mouth_crossing(0.1, 0.0);
        rules.on_throat_crossing();
        const double cg[3] = {-0.7, 0.0, 0.0};
        const double in[3] = {0.1, 0.2, 0.0};     // 0.20 <= 0.16 + 0.05
        const double wide[3] = {0.1, 0.22, 0.0};  // 0.22 > 0.21: not in the tube
        ck_assert(!rules.check(5.00, cg, in, 0, false, &o));
        ck_assert(!rules.check(5.50, cg, wide, 0, false, &o));
        ck_assert(!rules.check(5.60, cg, in, 0, false, &o));
        ck_assert(!rules.check(6.59, cg, in, 0, false, &o));
        ck_assert(rules.check(6.60, cg, in, 0, false, &o));
        ck_assert(o == sil::Outcome::Docked);
    }
    // diverged: non-finite, or 10 km away
    {
        sil::OutcomeRules rules{sil::OutcomeLimits{}};
        const double nan_cg[3] = {NAN, 0.0, 0.0};
        const double nose[3] = {-5.0, 0.0, 0.0};
        ck_assert(rules.check(1.0, nan_cg, nose, 0, false, &o));
        ck_assert(o == sil::Outcome::Diverged);
        const double far[3] = {-2.0e4, 0.0, 0.0};
        ck_assert(rules.check(1.0, far, nose, 0, false, &o));
        ck_assert(o == sil::Outcome::Diverged);
    }
}
END_TEST

int main() {
    Suite* s = suite_create("run");
    TCase* quick = tcase_create("helpers_and_specs");
    tcase_add_test(quick, test_helpers);
    tcase_add_test(quick, test_bad_specs);
    tcase_add_test(quick, test_outcome_rules);
    suite_add_tcase(s, quick);
    SRunner* sr = srunner_create(s);
    srunner_run_all(sr, CK_NORMAL);
    const int failed = srunner_ntests_failed(sr);
    srunner_free(sr);
    return failed == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
