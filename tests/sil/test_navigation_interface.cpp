// Check suite of the navigation's interface (sil/sensing/navigation.hpp): the Level 1 pass-through,
// non-finite inputs and invalid arguments refused, the default parameters matched to the sensors'.
#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include <Eigen/Dense>

#include "navigation_fixtures.hpp"
#include "sil/sensing/navigation.hpp"
#include "sil/sensing/sensors.hpp"
#include "throws.hpp"

// check.h last: its fail() macro clashes with <ios> (pulled in by Eigen).
#include <check.h>

namespace {

using nav_test::Kinematic;
using nav_test::kPi;

template <typename F> bool throws_invalid(F f) { return sil_test::throws<std::invalid_argument>(f); }

START_TEST(test_default_params_matched) {
    sil::SensorParams sp = sil::default_sensor_params();
    sp.usbl.phase_sigma_rad = 0.01;
    sp.usbl.tof_sigma_s = 2e-5;
    sp.dvl.rate_hz = 4.0;
    const sil::NavigationParams np = sil::default_navigation_params(sp);
    // axis sigma = (c / f) sigma_phi / (2 pi d) = (1500 / 26000) * 0.01 / (2 pi * 0.0288462) = 0.01 / pi
    // (d is half the wavelength c / f)
    ck_assert_double_eq_tol(np.usbl_axis_sigma, 0.01 / kPi, 1e-15);
    ck_assert_double_eq_tol(np.usbl_range_sigma_m, 1500.0 * 2e-5 / 2.0, 1e-15);  // 0.015 m
    ck_assert_double_eq_tol(np.usbl_scale_sigma, 2.0 * 3.0 / 1500.0, 1e-15);     // (1 + s)^2 ~ 1 + 2 s
    ck_assert(np.usbl_lever_arm_x_m == sp.usbl.lever_arm_m[0] && np.usbl_lever_arm_y_m == sp.usbl.lever_arm_m[1]);
    ck_assert_double_eq_tol(np.dvl_period_s, 0.25, 1e-15);
    ck_assert(np.heading_sigma_rad == sp.ahrs_depth.heading_sigma_rad);
    ck_assert(np.heading_bias_sigma_rad == sp.ahrs_depth.heading_bias_sigma_rad);
    ck_assert(np.dvl_water_sigma_mps == sp.dvl.water_sigma_mps);
}
END_TEST

// --------------------------------------------------------------------------- level 1, inputs

START_TEST(test_level1_pass_through) {
    sil::Navigation nav;
    nav.reset(1, sil::NavPrior{});
    const Kinematic kin{0.3, -0.4, 1.5};
    const sil::SensorTruth t = kin.at(12.0);
    ck_assert(nav.on_truth(t));
    const dock::nav_estimate_t& e = nav.step(12.0);
    ck_assert_int_eq(e.level, 1);
    ck_assert_int_eq(e.utime, 12000000);
    ck_assert_double_eq_tol(e.x_m, -288.0, 1e-12);
    ck_assert_double_eq_tol(e.y_m, 1.5, 1e-12);
    ck_assert_double_eq_tol(e.heading_rad, t.rpy_rad[2], 1e-12);
    ck_assert_double_eq_tol(e.vel_x_mps, 1.0, 1e-12);
    ck_assert_double_eq_tol(e.vel_y_mps, 0.0, 1e-12);
    ck_assert_double_eq_tol(e.current_x_mps, 0.3, 1e-12);
    ck_assert_double_eq_tol(e.current_y_mps, -0.4, 1e-12);
    ck_assert_double_eq_tol(e.surge_mps, t.nu_ground[0], 1e-15);
    ck_assert_double_eq_tol(e.yaw_rate_radps, t.nu_ground[5], 1e-15);
    for (int i = 0; i < 4; ++i) {
        ck_assert(e.pos_cov_m2[i] == 0.0 && e.current_cov_m2ps2[i] == 0.0);
    }
    // Level 1 ignores sensor fixes
    dock::usbl_fix_t f{};
    f.range_m = 10.0;
    f.utime = f.utime_measured = 12000000;
    nav.on_usbl(f);
    nav.step(12.01);
    ck_assert_double_eq_tol(nav.estimate().x_m, -288.0, 1e-12);
    // non-finite truth refused, estimate kept
    sil::SensorTruth bad = t;
    bad.pos_m[0] = NAN;
    ck_assert(!nav.on_truth(bad));
    nav.step(12.02);
    ck_assert_double_eq_tol(nav.estimate().x_m, -288.0, 1e-12);
}
END_TEST

START_TEST(test_non_finite_inputs_rejected) {
    sil::Navigation nav;
    nav.reset(2, sil::NavPrior{});
    nav.step(0.0);
    const Eigen::Vector2d p0 = nav.position();
    const Eigen::Matrix2d P0 = nav.position_cov();
    dock::usbl_fix_t f{};
    f.range_m = NAN;
    ck_assert(!nav.on_usbl(f));
    f.range_m = 300.0;
    f.bearing_rad = INFINITY;
    ck_assert(!nav.on_usbl(f));
    f.bearing_rad = 0.0;
    f.utime_measured = 10;
    f.utime = 5;  // delivered before it was measured
    ck_assert(!nav.on_usbl(f));
    dock::dvl_t d{};
    d.bottom_valid = 1;
    d.bottom_vel_mps[0] = NAN;
    ck_assert(!nav.on_dvl(d));
    dock::ahrs_depth_t a{};
    a.heading_rad = NAN;
    ck_assert(!nav.on_ahrs_depth(a));
    ck_assert_int_eq(nav.stats().inputs_rejected, 5);
    nav.step(0.0);
    ck_assert(nav.position() == p0);
    ck_assert(nav.position_cov() == P0);
    ck_assert(std::isfinite(nav.estimate().x_m) && std::isfinite(nav.estimate().heading_rad));
    // an invalid-flagged DVL track with NaN values is fine (not used)
    d.bottom_valid = 0;
    d.water_valid = 0;
    ck_assert(nav.on_dvl(d));
}
END_TEST

START_TEST(test_invalid_arguments) {
    sil::Navigation nav;
    ck_assert(throws_invalid([&] { nav.reset(0, sil::NavPrior{}); }));
    ck_assert(throws_invalid([&] { nav.reset(4, sil::NavPrior{}); }));
    sil::NavPrior bad;
    bad.sigma_m = 0.0;
    ck_assert(throws_invalid([&] { nav.reset(2, bad); }));
    bad = sil::NavPrior{};
    bad.x_m = NAN;
    ck_assert(throws_invalid([&] { nav.reset(2, bad); }));
    sil::NavigationParams np = sil::default_navigation_params();
    np.gate_probability = 1.0;
    ck_assert(throws_invalid([&] { sil::Navigation n2(np); }));
    np = sil::default_navigation_params();
    np.dvl_period_s = 0.0;
    ck_assert(throws_invalid([&] { sil::Navigation n2(np); }));
    nav.reset(2, sil::NavPrior{});
    nav.step(1.0);
    ck_assert(throws_invalid([&] { nav.step(0.5); }));
    ck_assert(throws_invalid([&] { nav.step(NAN); }));
    // gate threshold: -2 ln(1 - 0.999) = -2 ln(0.001) = 13.8155
    ck_assert_double_eq_tol(nav.gate_threshold(), 13.815510557964274, 1e-9);
}
END_TEST

Suite* navigation_suite() {
    Suite* s = suite_create("navigation");
    TCase* tc = tcase_create("interface");
    tcase_add_test(tc, test_level1_pass_through);
    tcase_add_test(tc, test_non_finite_inputs_rejected);
    tcase_add_test(tc, test_invalid_arguments);
    tcase_add_test(tc, test_default_params_matched);
    suite_add_tcase(s, tc);
    return s;
}

}  // namespace

int main() {
    SRunner* sr = srunner_create(navigation_suite());
    srunner_run_all(sr, CK_NORMAL);
    const int failed = srunner_ntests_failed(sr);
    srunner_free(sr);
    return failed == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
