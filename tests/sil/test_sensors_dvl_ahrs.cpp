// Check suite of the DVL and AHRS/depth models (sil/sensing/sensors.hpp): noise statistics against
// their parameters, the DVL's bottom-lock limits, the heading wrapped to (-pi, pi].
// Statistical bounds: 5 standard errors of the estimator unless stated (false-failure odds of
// about 1 in 1.7 million per check, and the seeds are fixed, so the outcome is repeatable).
#include <check.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "sensor_fixtures.hpp"
#include "sil/sensing/rng.hpp"
#include "sil/sensing/seed.hpp"
#include "sil/sensing/sensors.hpp"

namespace {

using sensors_test::check_mean;
using sensors_test::check_sd;
using sensors_test::kDeg;
using sensors_test::kPi;
using sensors_test::Stats;
using sensors_test::truth_at;

// ------------------------------------------------------------------------------------- DVL

START_TEST(test_dvl_statistics) {
    sil::DvlModel dvl(sil::DvlParams{}, sil::derive_seed(2, 2, 5, 1));
    sil::SensorTruth t = truth_at(-100.0, 3.0, 0.0, 0.4);
    const double vg[3] = {1.0, -0.1, 0.02};
    const double vw[3] = {0.8, 0.15, 0.02};
    for (int i = 0; i < 3; ++i) {
        t.nu_ground[i] = vg[i];
        t.nu_water[i] = vw[i];
    }
    Stats eb[3], ew[3], ea;
    const int n = 40000;
    for (int k = 0; k < n; ++k) {
        dock::dvl_t m{};
        dvl.measure(k * 0.2, t, m);
        ck_assert_int_eq(m.bottom_valid, 1);
        ck_assert_int_eq(m.water_valid, 1);
        for (int i = 0; i < 3; ++i) {
            eb[i].add(m.bottom_vel_mps[i] - vg[i]);
            ew[i].add(m.water_vel_mps[i] - vw[i]);
        }
        ea.add(m.altitude_m - 1.0);  // seabed 1 m below the station axis, vehicle at z = 0
    }
    for (int i = 0; i < 3; ++i) {
        check_mean(eb[i], 0.0, 0.003, "bottom-track error");
        check_sd(eb[i], 0.003, "bottom-track error");
        check_mean(ew[i], 0.0, 0.0075, "water-track error");
        check_sd(ew[i], 0.0075, "water-track error");
    }
    check_mean(ea, 0.0, 0.03, "altitude error");
    check_sd(ea, 0.03, "altitude error");
    std::printf("DVL (%d samples): bottom-track err sd %.5f %.5f %.5f m/s; water-track err sd %.5f %.5f %.5f m/s; "
                "altitude err sd %.4f m\n",
                n, eb[0].sd(), eb[1].sd(), eb[2].sd(), ew[0].sd(), ew[1].sd(), ew[2].sd(), ea.sd());
}
END_TEST

START_TEST(test_dvl_bottom_lock_limits) {
    sil::DvlModel dvl(sil::DvlParams{}, 9);
    dock::dvl_t m{};
    dvl.measure(1.0, truth_at(-10.0, 0.0, 0.7, 0.0), m);  // altitude 0.3 m < 0.5 m
    ck_assert_int_eq(m.bottom_valid, 0);
    ck_assert_int_eq(m.water_valid, 1);
    ck_assert_int_eq(m.utime, 1000000);
    dvl.measure(1.0, truth_at(-10.0, 0.0, -60.0, 0.0), m);  // altitude 61 m > 50 m
    ck_assert_int_eq(m.bottom_valid, 0);
    dvl.measure(1.0, truth_at(-10.0, 0.0, 0.0, 0.0), m);
    ck_assert_int_eq(m.bottom_valid, 1);
    sil::SensorTruth bad = truth_at(-10.0, 0.0, 0.0, 0.0);
    bad.rpy_rad[0] = INFINITY;
    dvl.measure(1.0, bad, m);
    ck_assert_int_eq(m.bottom_valid, 0);
    ck_assert_int_eq(m.water_valid, 0);
}
END_TEST

// -------------------------------------------------------------------------------- AHRS/depth

START_TEST(test_ahrs_depth_statistics) {
    sil::AhrsDepthModel ahrs(sil::AhrsDepthParams{}, sil::derive_seed(3, 7, 80, 49));
    // heading near +pi so that wrapping is exercised: errors are taken through wrap_pi
    sil::SensorTruth t = truth_at(-5.0, 0.0, 0.25, kPi - 0.001);
    t.nu_ground[5] = 0.05;
    Stats eh, er, ed;
    const int n = 40000;
    int wrapped = 0;
    for (int k = 0; k < n; ++k) {
        dock::ahrs_depth_t m{};
        ck_assert(ahrs.measure(k * 0.05, t, m));
        ck_assert(m.heading_rad >= -kPi && m.heading_rad < kPi);
        wrapped += (m.heading_rad < 0.0);
        eh.add(sil::wrap_pi(m.heading_rad - t.rpy_rad[2]));
        er.add(m.yaw_rate_radps - 0.05);
        ed.add(m.depth_m - 0.25);
    }
    ck_assert_int_gt(wrapped, 0);
    // the heading error is the run's bias plus white noise: mean = bias, sd = the white sigma
    ck_assert(ahrs.heading_bias_rad() != 0.0);
    check_mean(eh, ahrs.heading_bias_rad(), 0.1 * kDeg, "heading error");
    check_sd(eh, 0.1 * kDeg, "heading error");
    check_sd(er, 0.001, "yaw-rate error");
    check_mean(ed, 0.0, 0.02, "depth error");
    check_sd(ed, 0.02, "depth error");
    sil::SensorTruth bad = t;
    bad.pos_m[2] = NAN;
    dock::ahrs_depth_t m{};
    ck_assert(!ahrs.measure(0.0, bad, m));

    // The bias comes from its own stream: with it switched off, the white noise, yaw-rate and
    // depth draws are the same bits (one sensor's branch never shifts another draw).
    sil::AhrsDepthParams nob;
    nob.heading_bias_sigma_rad = 0.0;
    sil::AhrsDepthModel a1(sil::AhrsDepthParams{}, 99), a0(nob, 99);
    ck_assert(a0.heading_bias_rad() == 0.0);
    for (int k = 0; k < 100; ++k) {
        dock::ahrs_depth_t m1{}, m0{};
        const sil::SensorTruth tt = truth_at(-5.0, 0.0, 0.25, 0.3);
        ck_assert(a1.measure(k * 0.1, tt, m1) && a0.measure(k * 0.1, tt, m0));
        ck_assert_double_eq_tol(m1.heading_rad - a1.heading_bias_rad(), m0.heading_rad, 1e-15);
        ck_assert(m1.depth_m == m0.depth_m && m1.yaw_rate_radps == m0.yaw_rate_radps);
    }
}
END_TEST

START_TEST(test_wrap_pi) {
    ck_assert_double_eq_tol(sil::wrap_pi(0.0), 0.0, 1e-15);
    ck_assert_double_eq_tol(sil::wrap_pi(kPi), -kPi, 1e-12);  // [-pi, pi)
    ck_assert_double_eq_tol(sil::wrap_pi(-kPi), -kPi, 1e-12);
    ck_assert_double_eq_tol(sil::wrap_pi(3.0 * kPi / 2.0), -kPi / 2.0, 1e-12);
    ck_assert_double_eq_tol(sil::wrap_pi(-7.0), -7.0 + 2.0 * kPi, 1e-12);
    ck_assert_double_eq_tol(sil::wrap_pi(100.0), 100.0 - 32.0 * kPi, 1e-12);
    ck_assert(std::isnan(sil::wrap_pi(NAN)));
}
END_TEST

Suite* sensors_suite() {
    Suite* s = suite_create("sensors");
    TCase* tc = tcase_create("dvl");
    tcase_add_test(tc, test_dvl_statistics);
    tcase_add_test(tc, test_dvl_bottom_lock_limits);
    suite_add_tcase(s, tc);
    tc = tcase_create("ahrs_depth");
    tcase_add_test(tc, test_ahrs_depth_statistics);
    tcase_add_test(tc, test_wrap_pi);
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
