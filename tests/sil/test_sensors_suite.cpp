// Check suite of the sensor suite (sil::SensorSuite, sil/sensing/sensors.hpp): the schedule and
// latency of its messages, determinism, the in-flight queue, invalid parameters and steps.
// Statistical bounds: 5 standard errors of the estimator unless stated (false-failure odds of
// about 1 in 1.7 million per check, and the seeds are fixed, so the outcome is repeatable).
#include <check.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include "sensor_fixtures.hpp"
#include "sil/sensing/rng.hpp"
#include "sil/sensing/seed.hpp"
#include "sil/sensing/sensors.hpp"
#include "throws.hpp"

namespace {

using sensors_test::truth_at;

// ------------------------------------------------------------------------------------ suite

START_TEST(test_suite_schedule_and_latency) {
    const double dt = 0.01;
    sil::SensorSuite suite(sil::default_sensor_params(), dt, sil::derive_seed(2, 1, 40, 0));
    ck_assert_int_eq(suite.steps_per_usbl(), 100);
    ck_assert_int_eq(suite.steps_per_dvl(), 20);
    ck_assert_int_eq(suite.steps_per_ahrs_depth(), 10);  // 10 Hz AHRS/depth at a 0.01 s step
    const sil::SensorTruth t = truth_at(-300.0, 0.0, 0.0, 0.0);
    int n_ahrs = 0, n_dvl = 0, n_usbl = 0;
    for (int k = 0; k < 10000; ++k) {  // 100 s
        const double ts = k * dt;
        const sil::SensorOutputs& o = suite.step(ts, t);
        n_ahrs += o.has_ahrs_depth;
        n_dvl += o.has_dvl;
        if (o.has_ahrs_depth) {
            ck_assert_int_eq(k % 10, 0);
            ck_assert_int_eq(o.ahrs_depth.utime, std::llround(ts * 1e6));
        }
        if (o.has_dvl) {
            ck_assert_int_eq(k % 20, 0);
        }
        if (o.has_usbl) {
            ++n_usbl;
            // pings at whole seconds; the transceiver (0.5 m ahead of the CG, 0.16 m up) is
            // sqrt(299.5^2 + 0.16^2) = 299.500043 m from the station: travel time 2 R / 1500 =
            // 0.3993334 s, so the fix arrives on the first step at or after it, step 40 of the second
            ck_assert_int_eq(o.usbl.utime_measured % 1000000, 0);
            ck_assert_int_eq(o.usbl.utime - o.usbl.utime_measured, 399333);
            ck_assert_int_eq(k % 100, 40);
            ck_assert(o.usbl.utime <= std::llround(ts * 1e6) && std::llround(ts * 1e6) < o.usbl.utime + 10000);
        }
    }
    ck_assert_int_eq(n_ahrs, 1000);  // 100 s at 10 Hz
    ck_assert_int_eq(n_dvl, 500);
    ck_assert_int_eq(suite.usbl().stats().pings, 100);
    ck_assert_int_eq(n_usbl, 100 - suite.usbl().stats().dropouts);
    ck_assert_int_eq(suite.usbl_overflow(), 0);
}
END_TEST

START_TEST(test_suite_determinism) {
    const double dt = 0.01;
    const std::uint64_t seed = sil::derive_seed(2, 3, 12, 4);
    sil::SensorSuite a(sil::default_sensor_params(), dt, seed);
    sil::SensorSuite b(sil::default_sensor_params(), dt, seed);
    sil::SensorSuite c(sil::default_sensor_params(), dt, sil::derive_seed(2, 3, 12, 5));  // next trial
    sil::SensorTruth t = truth_at(-200.0, 10.0, 0.0, 0.1);
    t.nu_ground[0] = 1.0;
    t.nu_water[0] = 0.9;
    int same_as_other_trial = 0;
    int compared = 0;
    for (int k = 0; k < 3000; ++k) {
        const sil::SensorOutputs& oa = a.step(k * dt, t);
        const sil::SensorOutputs& ob = b.step(k * dt, t);
        const sil::SensorOutputs& oc = c.step(k * dt, t);
        ck_assert_int_eq(oa.has_usbl, ob.has_usbl);
        if (oa.has_usbl) {
            ck_assert(oa.usbl.range_m == ob.usbl.range_m && oa.usbl.bearing_rad == ob.usbl.bearing_rad);
        }
        if (oa.has_dvl) {
            ck_assert(oa.dvl.bottom_vel_mps[0] == ob.dvl.bottom_vel_mps[0]);
            ck_assert(oa.dvl.water_vel_mps[1] == ob.dvl.water_vel_mps[1]);
            same_as_other_trial += (oa.dvl.bottom_vel_mps[0] == oc.dvl.bottom_vel_mps[0]);
            ++compared;
        }
        if (oa.has_ahrs_depth) {
            ck_assert(oa.ahrs_depth.heading_rad == ob.ahrs_depth.heading_rad);
            same_as_other_trial += (oa.ahrs_depth.heading_rad == oc.ahrs_depth.heading_rad);
            ++compared;
        }
    }
    ck_assert_int_gt(compared, 100);
    ck_assert_int_eq(same_as_other_trial, 0);
    // reset with the same seed replays the same sequence
    a.reset(seed);
    sil::SensorSuite d(sil::default_sensor_params(), dt, seed);
    for (int k = 0; k < 500; ++k) {
        const sil::SensorOutputs& oa = a.step(k * dt, t);
        const sil::SensorOutputs& od = d.step(k * dt, t);
        if (oa.has_dvl) {
            ck_assert(oa.dvl.bottom_vel_mps[1] == od.dvl.bottom_vel_mps[1]);
        }
    }
}
END_TEST

START_TEST(test_suite_in_flight_queue) {
    // At 1000 m the travel time exceeds the ping period: two fixes travel at once and still
    // arrive in order, each 2 R / 1500 after its ping with R = sqrt(999.5^2 + 0.16^2) =
    // 999.500013 m (transceiver 0.5 m ahead of the CG, 0.16 m up): 1332667 us.
    sil::SensorParams p = sil::default_sensor_params();
    p.usbl.dropout_prob_base = p.usbl.dropout_prob_per_m = 0.0;
    p.usbl.max_range_m = 2000.0;
    sil::SensorSuite s(p, 0.01, 77);
    const sil::SensorTruth t = truth_at(-1000.0, 0.0, 0.0, 0.0);
    std::int64_t last = -1;
    int n = 0;
    for (int k = 0; k < 1000; ++k) {
        const sil::SensorOutputs& o = s.step(k * 0.01, t);
        if (o.has_usbl) {
            ck_assert_int_gt(o.usbl.utime_measured, last);
            last = o.usbl.utime_measured;
            ck_assert_int_eq(o.usbl.utime - o.usbl.utime_measured, 1332667);
            ++n;
        }
    }
    ck_assert_int_eq(n, 9);  // pings at 0..9 s; those at 0..8 s have arrived by 9.99 s
}
END_TEST

START_TEST(test_invalid_params_and_steps) {
    sil::SensorParams p = sil::default_sensor_params();
    p.usbl.phase_sigma_rad = -1.0;
    ck_assert(sil_test::throws<std::invalid_argument>([&] { sil::validate_sensor_params(p); }));
    p = sil::default_sensor_params();
    p.usbl.outlier_prob = 1.5;
    ck_assert(sil_test::throws<std::invalid_argument>([&] { sil::validate_sensor_params(p); }));
    p = sil::default_sensor_params();
    p.usbl.baseline_error_m = 0.02;  // more than half the 0.0288 m spacing
    ck_assert(sil_test::throws<std::invalid_argument>([&] { sil::validate_sensor_params(p); }));
    p = sil::default_sensor_params();
    p.ahrs_depth.heading_bias_sigma_rad = NAN;
    ck_assert(sil_test::throws<std::invalid_argument>([&] { sil::validate_sensor_params(p); }));
    p = sil::default_sensor_params();
    p.usbl.lever_arm_m[1] = INFINITY;
    ck_assert(sil_test::throws<std::invalid_argument>([&] { sil::validate_sensor_params(p); }));
    p = sil::default_sensor_params();
    p.dvl.water_sigma_mps = NAN;
    ck_assert(sil_test::throws<std::invalid_argument>([&] { sil::SensorSuite s(p, 0.01, 1); }));
    p = sil::default_sensor_params();
    // 1 Hz with dt = 0.03 s is 33.3 steps: refused
    ck_assert(sil_test::throws<std::invalid_argument>([&] { sil::SensorSuite s(p, 0.03, 1); }));
    ck_assert(sil_test::throws<std::invalid_argument>([&] { sil::SensorSuite s(p, 0.0, 1); }));
    sil::SensorSuite s(p, 0.01, 1);
    const sil::SensorTruth t = truth_at(-10.0, 0.0, 0.0, 0.0);
    s.step(1.0, t);
    ck_assert(sil_test::throws<std::invalid_argument>([&] { s.step(0.5, t); }));
    ck_assert(sil_test::throws<std::invalid_argument>([&] { s.step(NAN, t); }));
}
END_TEST

Suite* sensors_suite() {
    Suite* s = suite_create("sensors");
    TCase* tc = tcase_create("suite");
    tcase_add_test(tc, test_suite_schedule_and_latency);
    tcase_add_test(tc, test_suite_determinism);
    tcase_add_test(tc, test_suite_in_flight_queue);
    tcase_add_test(tc, test_invalid_params_and_steps);
    suite_add_tcase(s, tc);
    return s;
}

}  // namespace

int main() {
    SRunner* sr = srunner_create(sensors_suite());
    srunner_run_all(sr, CK_NORMAL);
    const int failed = srunner_ntests_failed(sr);
    srunner_free(sr);
    return failed == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
