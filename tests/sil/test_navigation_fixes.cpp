// Check suite of the navigation's station estimate from the fixes (sil/sensing/navigation.hpp, the
// modes fixes and fixes-gated): hand-derived fixes and their covariance, the gate against the held
// prediction, and the ways a fix goes stale, on noise-free messages.
#include <cmath>
#include <cstdint>
#include <cstdlib>

#include <Eigen/Dense>

#include "navigation_fixtures.hpp"
#include "sil/sensing/navigation.hpp"

// check.h last: its fail() macro clashes with <ios> (pulled in by Eigen).
#include <check.h>

namespace {

using nav_test::kDt;
using nav_test::kPi;

// ----------------------------------------------------------------- station estimate: fixes

// Feeds noise-free AHRS (heading psi, 10 Hz) and DVL bottom-track (surge u, 5 Hz) messages at
// step k of a 0.01 s loop.
void feed_motion(sil::Navigation& nav, int k, double psi, double u) {
    const std::int64_t us = std::llround(k * kDt * 1e6);
    if (k % 10 == 0) {
        dock::ahrs_depth_t a{};
        a.utime = us;
        a.heading_rad = psi;
        nav.on_ahrs_depth(a);
    }
    if (k % 20 == 0) {
        dock::dvl_t d{};
        d.utime = us;
        d.bottom_valid = 1;
        d.bottom_vel_mps[0] = u;
        d.water_valid = 1;
        d.water_vel_mps[0] = u;
        nav.on_dvl(d);
    }
}

sil::NavigationParams exact_nav_params() {
    sil::NavigationParams np = sil::default_navigation_params();
    np.usbl_range_sigma_m = 0.01;
    np.usbl_axis_sigma = 0.001;
    np.usbl_scale_sigma = 0.0;
    np.usbl_lever_arm_x_m = 0.5;
    np.usbl_lever_arm_y_m = 0.0;
    np.heading_sigma_rad = 0.0;
    np.heading_bias_sigma_rad = 0.0;
    np.dvl_bottom_sigma_mps = 0.0;
    np.position_random_walk_m2ps = 1e-4;
    return np;
}

// A fix of the transponder at (x, y) from the transceiver (body frame), measured at t_m_us and
// delivered at t_us.
dock::usbl_fix_t fix_at(double x, double y, std::int64_t t_m_us, std::int64_t t_us) {
    dock::usbl_fix_t f{};
    f.utime_measured = t_m_us;
    f.utime = t_us;
    f.station_rel_x_m = x;
    f.station_rel_y_m = y;
    f.range_m = std::hypot(x, y);
    f.bearing_rad = std::atan2(y, x);
    return f;
}

START_TEST(test_fixes_mode_hand_derived) {
    // Heading 90 deg, surge 1 m/s: velocity over ground in {D} R(90)(1, 0) = (0, 1) m/s.
    // Prior at t = 0: (-2, -11.7), sigma 1 m. A fix measured at t = 1.0 s, delivered at 1.4 s:
    // transponder at (10, -2) from the transceiver, which is 0.5 m ahead of the CG, so the
    // station is at (10.5, -2) from the CG in the body frame and the CG at
    // p = -R(90)(10.5, -2) = -(2, 10.5) = (-2, -10.5) in {D} at t = 1.0 s.
    sil::Navigation nav(exact_nav_params());
    sil::NavPrior prior;
    prior.x_m = -2.0;
    prior.y_m = -11.7;
    prior.sigma_m = 1.0;
    nav.reset(2, prior);  // the default mode: fixes
    ck_assert(nav.mode() == sil::StationEstimate::Fixes);
    const double psi = 90.0 * kPi / 180.0;
    for (int k = 0; k <= 200; ++k) {  // 2 s
        feed_motion(nav, k, psi, 1.0);
        if (k == 140) {
            nav.on_usbl(fix_at(10.0, -2.0, 1000000, 1400000));
        }
        const dock::nav_estimate_t& e = nav.step(k * kDt);
        if (k == 50) {
            // before the first fix: the prior moved by dead reckoning, (-2, -11.7 + 0.5)
            ck_assert(!nav.has_held_fix());
            ck_assert_double_eq_tol(e.x_m, -2.0, 1e-9);
            ck_assert_double_eq_tol(e.y_m, -11.2, 1e-9);
            ck_assert_int_eq(e.usbl_fixes_used, 0);
        }
        if (k == 139) {
            ck_assert_double_eq_tol(e.y_m, -11.7 + 1.39, 1e-9);
        }
        if (k == 140) {
            // the fix at its measurement time plus the 0.4 s of dead reckoning since: (-2, -10.1)
            ck_assert(nav.has_held_fix());
            ck_assert_int_eq(e.usbl_fixes_used, 1);
            ck_assert_double_eq_tol(e.x_m, -2.0, 1e-9);
            ck_assert_double_eq_tol(e.y_m, -10.1, 1e-9);
            // Covariance: in the body frame sigma_R^2 u u^T + (r sigma_a)^2 I, r^2 = 104,
            // u u^T = [[100, -20], [-20, 4]] / 104: S_xx = 1e-4 * 100 / 104 + 104e-6 = 2.0015385e-4,
            // S_yy = 1e-4 * 4 / 104 + 104e-6 = 1.0784615e-4, S_xy = -20e-4 / 104 = -1.9230769e-5.
            // Rotated by 90 deg: [[S_yy, -S_xy], [-S_xy, S_xx]]; plus the process noise of the 0.4 s
            // since the fix, q = 1e-4 m^2/s (the only term left): 4e-5 per axis.
            ck_assert_double_eq_tol(e.pos_cov_m2[0], 1.0784615e-4 + 4e-5, 1e-10);
            ck_assert_double_eq_tol(e.pos_cov_m2[1], 1.9230769e-5, 1e-10);
            ck_assert_double_eq_tol(e.pos_cov_m2[2], 1.9230769e-5, 1e-10);
            ck_assert_double_eq_tol(e.pos_cov_m2[3], 2.0015385e-4 + 4e-5, 1e-10);
        }
    }
    // held between fixes with the dead reckoning: at 2.0 s, (-2, -10.5 + 1.0)
    ck_assert_double_eq_tol(nav.estimate().x_m, -2.0, 1e-9);
    ck_assert_double_eq_tol(nav.estimate().y_m, -9.5, 1e-9);
    ck_assert_double_eq_tol(nav.estimate().vel_y_mps, 1.0, 1e-12);
    // The filter ran beside it with its gate; its own state weights the prior in: at t_m the
    // prior predicts y = -11.7 + 1.0 = -10.7, 0.2 m short of the fix, with P ~ 1 m^2 against
    // R_yy = 2.0015e-4 m^2, so it sits 0.2 * 2.0015e-4 / (1 + 2.0015e-4) = 4.0e-5 m below it.
    ck_assert_int_eq(nav.stats().filter_fixes_used, 1);
    ck_assert_double_eq_tol(nav.position().y() - nav.estimate().y_m, -4.0e-5, 0.2e-5);

    // A fix measured before the held one (1.0 s) is not taken: stale.
    nav.on_usbl(fix_at(30.0, 0.0, 900000, 2010000));
    nav.step(2.01);
    ck_assert_int_eq(nav.stats().usbl_stale, 1);
    ck_assert_int_eq(nav.estimate().usbl_fixes_used, 1);
    ck_assert_double_eq_tol(nav.estimate().y_m, -9.49, 1e-9);

    // Filtered mode, same inputs: the published position is the filter's.
    sil::Navigation f(exact_nav_params());
    f.reset(2, prior, sil::StationEstimate::Filtered);
    for (int k = 0; k <= 200; ++k) {
        feed_motion(f, k, psi, 1.0);
        if (k == 140) {
            f.on_usbl(fix_at(10.0, -2.0, 1000000, 1400000));
        }
        f.step(k * kDt);
    }
    ck_assert(f.estimate().x_m == f.position().x() && f.estimate().y_m == f.position().y());
    ck_assert(!f.has_held_fix());
}
END_TEST

START_TEST(test_fixes_gated_against_held_prediction) {
    // Heading 0, surge 1 m/s from (-50, 0): fixes every second agree with the dead reckoning;
    // at 5 s one fix 20 m off. `fixes` takes it; `fixes-gated` refuses it (NIS far above 13.8)
    // and keeps the held estimate; 10 such fixes in a row re-initialise it.
    for (sil::StationEstimate mode : {sil::StationEstimate::Fixes, sil::StationEstimate::FixesGated}) {
        sil::Navigation nav(exact_nav_params());
        sil::NavPrior prior;
        prior.x_m = -50.0;
        prior.sigma_m = 0.5;
        nav.reset(2, prior, mode);
        int reinit_fix_count = 0;
        for (int k = 0; k <= 2000; ++k) {  // 20 s
            feed_motion(nav, k, 0.0, 1.0);
            const double t = k * kDt;
            if (k % 100 == 0 && k > 0) {
                // true CG x = -50 + t; the transceiver 0.5 m ahead: the station at 49.5 - t ahead
                const double off =
                    (k >= 500 && (mode == sil::StationEstimate::Fixes ? k == 500 : k >= 1000)) ? 20.0 : 0.0;
                if (off != 0.0) {
                    ++reinit_fix_count;
                }
                nav.on_usbl(fix_at(49.5 - t, off, k * 10000, k * 10000));
            }
            const dock::nav_estimate_t& e = nav.step(t);
            if (k == 500) {
                if (mode == sil::StationEstimate::Fixes) {
                    ck_assert_double_eq_tol(e.y_m, -20.0, 1e-9);  // taken as it is
                } else {
                    ck_assert_double_eq_tol(e.y_m, 0.0, 1e-9);  // held estimate kept
                }
            }
        }
        const sil::NavStats& st = nav.stats();
        if (mode == sil::StationEstimate::Fixes) {
            ck_assert_int_eq(st.held_fixes_used, 20);
            ck_assert_int_eq(st.held_fixes_rejected, 0);
            ck_assert_double_eq_tol(nav.estimate().y_m, 0.0, 1e-9);  // the next good fix restored it
        } else {
            // fixes 10..20 s are off: the first 9 are refused, the 10th re-initialises, the
            // rest agree with it
            ck_assert_int_eq(reinit_fix_count, 11);
            ck_assert_int_eq(st.held_fixes_rejected, 9);
            ck_assert_int_eq(st.held_reinit, 1);
            ck_assert_int_eq(st.held_fixes_used, 11);
            ck_assert_int_eq(nav.estimate().usbl_fixes_rejected, 9);
            ck_assert_double_eq_tol(nav.estimate().y_m, -20.0, 1e-9);
            ck_assert(st.last_held_nis < 13.8155);
        }
    }
}
END_TEST

START_TEST(test_stale_fixes) {
    // The three ways a fix is not used, each counted once in usbl_stale, in every mode.
    for (sil::StationEstimate mode :
         {sil::StationEstimate::Fixes, sil::StationEstimate::FixesGated, sil::StationEstimate::Filtered}) {
        sil::Navigation nav(exact_nav_params());
        sil::NavPrior prior;
        prior.x_m = -50.0;
        nav.reset(2, prior, mode);
        for (int k = 0; k <= 700; ++k) {  // 7 s at 1 m/s
            feed_motion(nav, k, 0.0, 1.0);
            nav.step(k * kDt);
        }
        // 1. measured 6.5 s ago, outside the 5 s history window
        nav.on_usbl(fix_at(49.5, 0.0, 500000, 7000000));
        nav.step(7.01);
        ck_assert_int_eq(nav.stats().usbl_stale, 1);
        // 2. no AHRS heading within 1.5 periods (0.15 s) of its measurement time: the AHRS
        //    stops at 7.0 s; a fix measured at 7.3 s
        for (int k = 702; k <= 740; ++k) {
            nav.step(k * kDt);  // no more messages
        }
        nav.on_usbl(fix_at(42.2, 0.0, 7300000, 7400000));
        nav.step(7.41);
        ck_assert_int_eq(nav.stats().usbl_stale, 2);
        // 3. more than kPendingFixes (4) fixes between two steps: the oldest is dropped
        for (int i = 0; i < sil::Navigation::kPendingFixes + 1; ++i) {
            nav.on_usbl(fix_at(42.0, 0.0, 7000000, 7420000));
        }
        ck_assert_int_eq(nav.stats().usbl_stale, 3);
        nav.step(7.42);
        ck_assert_int_eq(nav.stats().usbl_stale, 3);  // the 4 queued ones had a heading and history
        ck_assert_int_eq(nav.stats().inputs_rejected, 0);
    }
}
END_TEST

Suite* navigation_suite() {
    Suite* s = suite_create("navigation");
    TCase* tc = tcase_create("filter");
    tcase_set_timeout(tc, 120);
    tcase_add_test(tc, test_fixes_mode_hand_derived);
    tcase_add_test(tc, test_fixes_gated_against_held_prediction);
    tcase_add_test(tc, test_stale_fixes);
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
