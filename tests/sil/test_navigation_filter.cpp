// Check suite of the navigation filter (sil/sensing/navigation.hpp) driven by the sensor models over a
// simple kinematic truth: a straight 300 m approach at 1 m/s over ground in a cross current,
// heading crabbed into the current with a small oscillation: consistency (NEES), outliers and the
// gate, re-initialisation, bottom-lock loss, identity, the delayed correction. Prints the measured
// figures.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include <Eigen/Dense>

#include "navigation_fixtures.hpp"
#include "sil/sensing/navigation.hpp"
#include "sil/sensing/rng.hpp"
#include "sil/sensing/seed.hpp"
#include "sil/sensing/sensors.hpp"

// check.h last: its fail() macro clashes with <ios> (pulled in by Eigen).
#include <check.h>

namespace {

using nav_test::kDt;
using nav_test::Kinematic;

// chi-square quantiles with 2 degrees of freedom: x = -2 ln(1 - p)
constexpr double kChi2_2_99 = 9.210340371976184;    // p = 0.99: -2 ln 0.01
constexpr double kChi2_2_1e6 = 27.631021115928547;  // p = 1 - 1e-6: -2 ln 1e-6

struct Result {
    int steps = 0;
    int inside99 = 0;   // NEES <= chi2_2(0.99)
    int inside3sx = 0;  // |ex| <= 3 sigma_x
    int inside3sy = 0;
    double nees_sum = 0.0;
    double err2_sum = 0.0;  // position error squared, summed
    double max_err = 0.0;
    double final_err = 0.0;
    double final_nees = 0.0;     // NEES of the last step, with the published covariance
    double final_sigma_m = 0.0;  // sqrt of the published covariance's larger eigenvalue at the last step
    double max_nees = 0.0;       // largest NEES after the first fixes
    double near_err2_sum = 0.0;  // within 40 m of the station
    int near_steps = 0;
    double cur_err_final = 0.0;
    double cur_err_max_after60 = 0.0;
    int cur_inside3s = 0;
    int cur_steps = 0;
    std::int32_t used = 0, rejected = 0;
    int outliers_delivered = 0;
    int outliers_rejected = 0;  // delivered outliers that the gate refused
    int good_rejected = 0;      // non-outlier fixes refused
    sil::NavStats stats{};
    double last_x = 0.0;
    double pred2_sum = 0.0;       // trace of the published covariance, summed (the predicted err2_sum)
    double near_pred2_sum = 0.0;  // same, within 40 m
    int over_1e6 = 0;             // steps with NEES > chi2_2(1 - 1e-6)
    // The filter's own state against the truth as the biased sensors see it (the frame rotated
    // by the run's heading bias b and scaled by its sound-speed error): the filter's consistency
    // within its frame, with its own covariance (position_cov()).
    double frame_nees_sum = 0.0;
    double heading_bias = 0.0;  // the run's drawn heading bias [rad]
    double range_scale = 1.0;   // the run's c_dev / c
};

// The default sensors without the run-constant errors (heading bias, sound-speed error).
sil::SensorParams unbiased_sensor_params() {
    sil::SensorParams sp = sil::default_sensor_params();
    sp.ahrs_depth.heading_bias_sigma_rad = 0.0;
    sp.usbl.sound_speed_sigma_mps = 0.0;
    return sp;
}

Result run_approach(const Kinematic& kin, int trial, const sil::SensorParams& sp, double duration_s = 290.0,
                    double prior_offset_m = 0.0, double prior_sigma_m = 5.0, int nav_every = 1,
                    sil::StationEstimate mode = sil::StationEstimate::Filtered) {
    const std::uint64_t seed = sil::derive_seed(2, 1, 40, trial);
    sil::SensorSuite sensors(sp, kDt, seed);
    sil::Navigation nav(sil::default_navigation_params(sp));
    // Prior: truth + N(0, sigma^2) per axis (the survey's GPS fix at the surface), + an offset.
    sil::Rng prior_rng(seed, sil::stream::nav_prior);
    sil::NavPrior prior;
    const sil::SensorTruth t0 = kin.at(0.0);
    prior.x_m = t0.pos_m[0] + prior_sigma_m * prior_rng.normal() + prior_offset_m;
    prior.y_m = t0.pos_m[1] + prior_sigma_m * prior_rng.normal();
    prior.sigma_m = prior_sigma_m;
    prior.heading_rad = t0.rpy_rad[2];
    nav.reset(2, prior, mode);
    Result r;
    r.heading_bias = sensors.ahrs_depth().heading_bias_rad();
    r.range_scale = sensors.usbl().range_scale();
    const double k2 = r.range_scale * sensors.usbl().cosine_scale();  // (c_dev / c)^2 (d / d_dev)
    const double cb = std::cos(r.heading_bias), sb = std::sin(r.heading_bias);
    const int n = static_cast<int>(std::lround(duration_s / kDt));
    bool pending_fix = false;
    bool pending_outlier = false;
    for (int k = 0; k <= n; ++k) {
        const double t = k * kDt;
        const sil::SensorTruth truth = kin.at(t);
        const sil::SensorOutputs& o = sensors.step(t, truth);
        if (o.has_ahrs_depth) {
            nav.on_ahrs_depth(o.ahrs_depth);
        }
        if (o.has_dvl) {
            nav.on_dvl(o.dvl);
        }
        if (o.has_usbl) {
            nav.on_usbl(o.usbl);
            pending_outlier = o.usbl.is_outlier != 0;
            pending_fix = true;
            r.outliers_delivered += pending_outlier;
        }
        if (k % nav_every != 0) {
            continue;  // the navigation runs at a lower rate than the sensors (as in the run loop)
        }
        const std::int32_t rej_before = nav.estimate().usbl_fixes_rejected;
        const dock::nav_estimate_t& e = nav.step(t);
        if (pending_fix) {
            const bool rejected = e.usbl_fixes_rejected > rej_before;
            r.outliers_rejected += (pending_outlier && rejected);
            r.good_rejected += (!pending_outlier && rejected);
            pending_fix = false;
        }
        const double ex = e.x_m - truth.pos_m[0];
        const double ey = e.y_m - truth.pos_m[1];
        const double pxx = e.pos_cov_m2[0], pxy = e.pos_cov_m2[1], pyy = e.pos_cov_m2[3];
        const double det = pxx * pyy - pxy * pxy;
        const double nees = (pyy * ex * ex - 2.0 * pxy * ex * ey + pxx * ey * ey) / det;
        const double err = std::hypot(ex, ey);
        // The truth in the frame of the fixes: z = R(b) (k2 p + (k2 - 1) R(psi) l) (noise-free fix,
        // docs/sensing.md), l the lever arm.
        const double psi = truth.rpy_rad[2];
        const double lx = sp.usbl.lever_arm_m[0] * std::cos(psi) - sp.usbl.lever_arm_m[1] * std::sin(psi);
        const double ly = sp.usbl.lever_arm_m[0] * std::sin(psi) + sp.usbl.lever_arm_m[1] * std::cos(psi);
        const double fx0 = k2 * truth.pos_m[0] + (k2 - 1.0) * lx;
        const double fy0 = k2 * truth.pos_m[1] + (k2 - 1.0) * ly;
        const Eigen::Vector2d fe = nav.position() - Eigen::Vector2d(cb * fx0 - sb * fy0, sb * fx0 + cb * fy0);
        const double frame_nees = fe.dot(nav.position_cov().inverse() * fe);
        if (t >= 10.0) {  // after the first fixes
            ++r.steps;
            r.nees_sum += nees;
            r.frame_nees_sum += frame_nees;
            r.over_1e6 += (nees > kChi2_2_1e6);
            r.pred2_sum += pxx + pyy;
            r.inside99 += (nees <= kChi2_2_99);
            r.inside3sx += (std::fabs(ex) <= 3.0 * std::sqrt(pxx));
            r.inside3sy += (std::fabs(ey) <= 3.0 * std::sqrt(pyy));
            r.err2_sum += err * err;
            r.max_err = std::fmax(r.max_err, err);
            if (truth.pos_m[0] > -40.0) {
                r.near_pred2_sum += pxx + pyy;
                r.near_err2_sum += err * err;
                ++r.near_steps;
            }
        }
        const double cex = e.current_x_mps - kin.cx;
        const double cey = e.current_y_mps - kin.cy;
        const double cerr = std::hypot(cex, cey);
        if (t >= 60.0) {
            r.cur_err_max_after60 = std::fmax(r.cur_err_max_after60, cerr);
            ++r.cur_steps;
            r.cur_inside3s += (std::fabs(cex) <= 3.0 * std::sqrt(e.current_cov_m2ps2[0]) &&
                               std::fabs(cey) <= 3.0 * std::sqrt(e.current_cov_m2ps2[3]));
        }
        r.final_err = err;
        r.final_nees = nees;
        r.final_sigma_m = std::sqrt(0.5 * (pxx + pyy) + std::sqrt(0.25 * (pxx - pyy) * (pxx - pyy) + pxy * pxy));
        if (t >= 10.0) r.max_nees = std::fmax(r.max_nees, nees);
        r.cur_err_final = cerr;
        r.last_x = e.x_m;
    }
    r.used = nav.estimate().usbl_fixes_used;
    r.rejected = nav.estimate().usbl_fixes_rejected;
    r.stats = nav.stats();
    return r;
}

// ----------------------------------------------------------------------- consistency (NEES)

START_TEST(test_filter_consistency_straight_approach) {
    const Kinematic kin{0.2, 0.3, 0.0};
    const int trials = 20;
    long steps = 0, in99 = 0, in3x = 0, in3y = 0, over = 0;
    double nees = 0.0, err2 = 0.0, near2 = 0.0, pred2 = 0.0, near_pred2 = 0.0, maxerr = 0.0, cur_final_max = 0.0;
    double frame_nees = 0.0, frame_trial_sum = 0.0, frame_trial_sum2 = 0.0, cur_excess_max = -1.0;
    double nees_trial_sum = 0.0, nees_trial_sum2 = 0.0;
    long near = 0, cur_in = 0, cur_n = 0;
    long used = 0, rejected = 0, good_rej = 0;
    for (int tr = 0; tr < trials; ++tr) {
        const Result r = run_approach(kin, tr, sil::default_sensor_params());
        steps += r.steps;
        in99 += r.inside99;
        in3x += r.inside3sx;
        in3y += r.inside3sy;
        over += r.over_1e6;
        nees += r.nees_sum;
        frame_nees += r.frame_nees_sum;
        frame_trial_sum += r.frame_nees_sum / r.steps;
        frame_trial_sum2 += std::pow(r.frame_nees_sum / r.steps, 2);
        nees_trial_sum += r.nees_sum / r.steps;
        nees_trial_sum2 += std::pow(r.nees_sum / r.steps, 2);
        err2 += r.err2_sum;
        pred2 += r.pred2_sum;
        near2 += r.near_err2_sum;
        near_pred2 += r.near_pred2_sum;
        near += r.near_steps;
        maxerr = std::fmax(maxerr, r.max_err);
        cur_final_max = std::fmax(cur_final_max, r.cur_err_final);
        // The current is measured with the biased heading: rotated by b, an error of |c| |b|.
        cur_excess_max =
            std::fmax(cur_excess_max, r.cur_err_max_after60 - std::hypot(0.2, 0.3) * std::fabs(r.heading_bias));
        cur_in += r.cur_inside3s;
        cur_n += r.cur_steps;
        used += r.used;
        rejected += r.rejected;
        good_rej += r.good_rejected;
        ck_assert_int_eq(r.outliers_delivered, 0);  // the default follows the survey's model
        ck_assert_int_eq(r.stats.usbl_stale, 0);
        ck_assert_int_eq(r.stats.inputs_rejected, 0);
    }
    const double f99 = static_cast<double>(in99) / steps;
    const double f3x = static_cast<double>(in3x) / steps;
    const double f3y = static_cast<double>(in3y) / steps;
    const double mean_nees = nees / steps;
    const double mean_frame_nees = frame_nees / steps;
    const double frame_trial_sd = std::sqrt(frame_trial_sum2 / trials - std::pow(frame_trial_sum / trials, 2));
    std::printf(
        "filter, %d trials x 290 s, current (0.2, 0.3) m/s: position RMS err %.3f m (predicted %.3f), within "
        "40 m of the station %.3f m (predicted %.3f), max %.3f m; mean NEES %.3f (2 expected); NEES <= "
        "chi2(0.99) in %.2f %% of steps, > chi2(1 - 1e-6) in %ld; |ex| <= 3 sigma in %.1f %%, |ey| in %.1f %%\n",
        trials, std::sqrt(err2 / steps), std::sqrt(pred2 / steps), std::sqrt(near2 / near),
        std::sqrt(near_pred2 / near), maxerr, mean_nees, 100.0 * f99, over, 100.0 * f3x, 100.0 * f3y);
    std::printf("filter in the frame of the fixes (its own covariance): mean NEES %.3f, per-trial mean sd %.3f; "
                "against the truth: per-trial mean sd %.3f; MSE measured / predicted %.3f (within 40 m %.3f)\n",
                mean_frame_nees, frame_trial_sd,
                std::sqrt(nees_trial_sum2 / trials - std::pow(nees_trial_sum / trials, 2)), err2 / pred2,
                near2 / near_pred2);
    std::printf("current estimate: max |error| after 60 s minus |c||b| %.4f m/s, final max %.4f m/s, inside 3 sigma in "
                "%.1f %% of steps; fixes used %ld, rejected %ld (good fixes: all)\n",
                cur_excess_max, cur_final_max, 100.0 * cur_in / cur_n, used, rejected);
    (void)good_rej;
    // Tolerances (derived; 20 trials of about 290 fixes each):
    // - The filter in its own frame: each trial's mean NEES is one independent sample; a
    //   consistent filter has mean 2. Not over-confident: the mean over trials at most 2 + 5
    //   standard errors (sd of the trial means / sqrt(20)), and not under-confident either: at
    //   least 2 - 5 standard errors (measured here 1.58 with a standard error of 0.17: the
    //   allowance of q_model and the scale drift makes it conservative, within the window). The
    //   former lower bound 2/3 ("variances at most 3 times the true ones") is where a filter with
    //   a covariance 3 times too large sits, so half its draws passed; such a filter (every noise
    //   variance of the navigation parameters times 3: the same gains, P times 3) gives 0.53 here,
    //   with the standard error 0.06: refused.
    const double frame_se = frame_trial_sd / std::sqrt(static_cast<double>(trials));
    ck_assert_msg(mean_frame_nees <= 2.0 + 5.0 * frame_se, "frame NEES %.3f > 2 + 5 * %.3f", mean_frame_nees, frame_se);
    ck_assert_msg(mean_frame_nees >= 2.0 - 5.0 * frame_se, "frame NEES %.3f < 2 - 5 * %.3f", mean_frame_nees, frame_se);
    // - Against the truth with the published covariance (the run's heading bias and sound-speed
    //   error are drawn once per trial, so the squared error is a mean over 20 draws of each
    //   run-constant term, the rest over thousands of fixes): measured / predicted mean squared
    //   error within the 99.9 % interval of chi2(20) / 20, [5.398 / 20, 47.498 / 20] =
    //   [0.270, 2.375] (the worst case of any mix of the two kinds of term), over the whole
    //   approach and within 40 m of the station. Twenty draws of the run-constant errors cannot
    //   tell a covariance 3 times too large from a consistent one here (the ratio 1.43 / 3 = 0.48
    //   lies inside the interval): the frame NEES above, taken over thousands of fixes with the
    //   run's biases removed, is the check that does.
    const double ratio_all = err2 / pred2;
    const double ratio_near = near2 / near_pred2;
    ck_assert_msg(ratio_all >= 0.270 && ratio_all <= 2.375, "MSE ratio %.3f", ratio_all);
    ck_assert_msg(ratio_near >= 0.270 && ratio_near <= 2.375, "MSE ratio within 40 m %.3f", ratio_near);
    // - The mean NEES against the truth: 2 within 5 standard errors of the 20 trial means.
    const double nees_se =
        std::sqrt((nees_trial_sum2 / trials - std::pow(nees_trial_sum / trials, 2)) / static_cast<double>(trials));
    ck_assert_msg(std::fabs(mean_nees - 2.0) <= 5.0 * nees_se, "NEES %.3f, 2 +- 5 * %.3f", mean_nees, nees_se);
    // - No step beyond the 1 - 1e-6 quantile of chi2(2) (27.63): with about 5800 independent
    //   fixes in all, a consistent Gaussian error exceeds it with probability 0.6 %.
    ck_assert_int_eq(over, 0);
    ck_assert(f99 >= 0.95 && f3x >= 0.95 && f3y >= 0.95);
    // - The current: error after 60 s at most the heading bias's |c| |b| plus 0.01 m/s (the
    //   stated tolerance of the current filter), inside 3 sigma in >= 95 % of steps.
    ck_assert_msg(cur_excess_max < 0.01, "current error beyond |c||b|: %.4f", cur_excess_max);
    ck_assert(static_cast<double>(cur_in) / cur_n >= 0.95);
    // - The gate's false rejections (no outliers by default): nominal rate 0.1 %; at most
    //   n p + 5 sqrt(n p (1 - p)) of the n fixes.
    const double n_fix = static_cast<double>(used + rejected);
    ck_assert(rejected <= n_fix * 0.001 + 5.0 * std::sqrt(n_fix * 0.001 * 0.999));
}
END_TEST

START_TEST(test_filter_at_run_loop_rate) {
    // Sensors every 0.01 s, navigation every 0.05 s (the run loop's control rate, sil/scenario.hpp).
    const Kinematic kin{-0.4, 0.4, -3.0};
    long steps = 0, in99 = 0;
    double nees = 0.0, cur_max = 0.0;
    for (int tr = 0; tr < 5; ++tr) {
        const Result r = run_approach(kin, 100 + tr, sil::default_sensor_params(), 290.0, 0.0, 5.0, 5);
        steps += r.steps;
        in99 += r.inside99;
        nees += r.nees_sum;
        // the current error beyond the heading bias's share |c| |b|
        cur_max = std::fmax(cur_max, r.cur_err_max_after60 - std::hypot(0.4, 0.4) * std::fabs(r.heading_bias));
        ck_assert_int_eq(r.stats.usbl_stale, 0);
    }
    std::printf("filter at 20 Hz, 5 trials, current (-0.4, 0.4) m/s: mean NEES %.3f, NEES <= chi2(0.99) in %.1f %%, "
                "current max err after 60 s beyond |c||b| %.4f m/s\n",
                nees / steps, 100.0 * in99 / steps, cur_max);
    ck_assert(static_cast<double>(in99) / steps >= 0.95);
    ck_assert(cur_max < 0.01);
}
END_TEST

START_TEST(test_outliers_rejected) {
    sil::SensorParams sp = sil::default_sensor_params();
    sp.usbl.outlier_prob = 0.2;
    const Kinematic kin{-0.3, -0.2, 2.0};
    const Result r = run_approach(kin, 3, sp);
    std::printf("outlier test (p = 0.2): outliers delivered %d, rejected %d; good fixes rejected %d; used %d\n",
                r.outliers_delivered, r.outliers_rejected, r.good_rejected, r.used);
    ck_assert_int_gt(r.outliers_delivered, 20);
    ck_assert(r.outliers_rejected >= (r.outliers_delivered * 95) / 100);
    ck_assert_int_eq(r.rejected, r.outliers_rejected + r.good_rejected);
    std::printf("outlier test: final error %.3f m, published sigma %.3f m, final NEES %.2f, largest NEES %.2f\n",
                r.final_err, r.final_sigma_m, r.final_nees, r.max_nees);
    // The estimate stays consistent with its own covariance through the outliers: every step's
    // NEES within chi2_2(1 - 1e-6) = 27.63 (a consistent Gaussian error exceeds it at a step with
    // probability 1e-6; measured: the largest 8.6). The former bound, a final error under 0.5 m,
    // passed with the USBL lever arm left out of the sensor model (a 0.5 m systematic error: final
    // error 0.35 m, NEES 57).
    ck_assert_msg(r.max_nees <= kChi2_2_1e6, "largest NEES %.2f > %.2f", r.max_nees, kChi2_2_1e6);
    ck_assert_msg(r.final_nees <= kChi2_2_1e6, "final NEES %.2f > %.2f", r.final_nees, kChi2_2_1e6);
}
END_TEST

START_TEST(test_reinit_after_wrong_prior) {
    // Prior 60 m off with a confident 1 m sigma: the gate refuses the first fixes, and after
    // reinit_after_rejections (10) in a row the filter restarts from the fix and converges.
    // (Run biases off: the test is about the gate and the re-initialisation, not the biases.)
    const Kinematic kin{0.1, 0.0, 0.0};
    const Result r = run_approach(kin, 1, unbiased_sensor_params(), 120.0, 60.0, 1.0);
    ck_assert_int_ge(r.stats.usbl_reinit, 1);
    ck_assert_int_ge(r.rejected, 9);
    std::printf("re-initialisation: final error %.3f m, published sigma %.3f m, final NEES %.2f\n", r.final_err,
                r.final_sigma_m, r.final_nees);
    // Converged after the restart: the final error within its own covariance's chi2_2(1 - 1e-6)
    // region (measured NEES 0.17; the former bound of 1.0 m passed with the lever arm left out of
    // the sensor model: 0.52 m, NEES 179).
    ck_assert_msg(r.final_nees <= kChi2_2_1e6, "final NEES %.2f > %.2f", r.final_nees, kChi2_2_1e6);
}
END_TEST

START_TEST(test_bottom_lock_loss_fallback) {
    // No bottom lock from 100 s to 160 s (vehicle 0.2 m above the seabed): dead reckoning runs on
    // water-track + the current estimate; the covariance keeps covering the error.
    Kinematic kin{0.25, -0.3, 0.0};
    kin.depth_at_t[0] = 100.0;
    kin.depth_at_t[1] = 160.0;
    const Result r = run_approach(kin, 2, unbiased_sensor_params());  // the fallback, not the biases
    ck_assert_int_gt(r.stats.dvl_water_fallback, 5000);
    ck_assert(static_cast<double>(r.inside99) / r.steps >= 0.95);
    std::printf("bottom-lock loss: max error %.3f m, largest NEES %.2f, steps beyond chi2(1 - 1e-6) %d\n", r.max_err,
                r.max_nees, r.over_1e6);
    // The covariance covers the error at every step of the fallback, not just 99 % of them: no
    // step beyond chi2_2(1 - 1e-6) (the former max_err < 2.0 m was ten times the error measured).
    ck_assert_int_eq(r.over_1e6, 0);
}
END_TEST

// ------------------------------------------------------------------------ identity / trials

START_TEST(test_same_identity_same_estimate) {
    // Every mode: the same run identity gives the same bits, the next trial different ones.
    const Kinematic kin{0.2, 0.3, 0.0};
    for (sil::StationEstimate mode :
         {sil::StationEstimate::Fixes, sil::StationEstimate::FixesGated, sil::StationEstimate::Filtered}) {
        const auto sp = sil::default_sensor_params();
        const Result a = run_approach(kin, 5, sp, 60.0, 0.0, 5.0, 1, mode);
        const Result b = run_approach(kin, 5, sp, 60.0, 0.0, 5.0, 1, mode);
        const Result c = run_approach(kin, 6, sp, 60.0, 0.0, 5.0, 1, mode);
        ck_assert(a.last_x == b.last_x);
        ck_assert(a.err2_sum == b.err2_sum);
        ck_assert(a.heading_bias == b.heading_bias && a.heading_bias != c.heading_bias);
        ck_assert(a.last_x != c.last_x);
    }
}
END_TEST

// ------------------------------------------------------------------------ delayed correction

START_TEST(test_latency_delayed_correction) {
    // Noise-free dead reckoning at 1 m/s along x; prior exact with sigma 1 m. A fix measured
    // 0.4 s before it is delivered says where the vehicle WAS (0.4 m behind). Applied at its
    // measurement time, it leaves the estimate on the truth; applied as if current it would pull
    // the estimate 0.4 m * K back (K ~ 1 for an exact fix against a 1 m prior).
    sil::NavigationParams np = sil::default_navigation_params();
    np.usbl_range_sigma_m = 0.01;
    np.usbl_axis_sigma = 1e-4;
    np.usbl_scale_sigma = 0.0;
    np.usbl_lever_arm_x_m = 0.0;
    np.heading_sigma_rad = 0.0;
    np.heading_bias_sigma_rad = 0.0;
    sil::Navigation nav(np);
    sil::NavPrior prior;
    prior.x_m = -100.0;
    prior.y_m = 0.0;
    prior.sigma_m = 1.0;
    nav.reset(3, prior, sil::StationEstimate::Filtered);
    for (int k = 0; k <= 200; ++k) {  // 2 s at 1 m/s: x goes -100 -> -98
        const double t = k * kDt;
        const std::int64_t us = std::llround(t * 1e6);
        if (k % 5 == 0) {
            dock::ahrs_depth_t a{};
            a.utime = us;
            nav.on_ahrs_depth(a);  // heading 0
        }
        if (k % 20 == 0) {
            dock::dvl_t d{};
            d.utime = us;
            d.bottom_valid = 1;
            d.bottom_vel_mps[0] = 1.0;
            d.water_valid = 1;
            d.water_vel_mps[0] = 1.0;
            nav.on_dvl(d);
        }
        if (k == 200) {
            // measured at t = 1.6 s (x = -98.4: station 98.4 m ahead), delivered at 2.0 s
            dock::usbl_fix_t f{};
            f.utime_measured = 1600000;
            f.utime = 2000000;
            f.range_m = 98.4;
            f.station_rel_x_m = 98.4;
            nav.on_usbl(f);
        }
        nav.step(t);
    }
    const dock::nav_estimate_t& e = nav.estimate();
    ck_assert_int_eq(e.usbl_fixes_used, 1);
    ck_assert_double_eq_tol(e.x_m, -98.0, 1e-3);
    ck_assert_double_eq_tol(e.y_m, 0.0, 1e-6);
    ck_assert(e.pos_cov_m2[0] < 0.01);  // the fix collapsed the 1 m prior
    ck_assert_double_eq_tol(e.vel_x_mps, 1.0, 1e-12);
    ck_assert_double_eq_tol(e.current_x_mps, 0.0, 1e-12);
    // a fix older than the history window is stale, not applied
    dock::usbl_fix_t old{};
    old.utime_measured = 0;
    old.utime = 2010000;
    old.range_m = 50.0;  // would be a huge jump
    old.station_rel_x_m = 50.0;
    nav.on_usbl(old);
    nav.step(2.01);
    ck_assert_int_eq(nav.stats().usbl_stale, 0);  // 2 s is inside the 5 s window: it is gated instead
    ck_assert_int_eq(nav.estimate().usbl_fixes_rejected, 1);
}
END_TEST

Suite* navigation_suite() {
    Suite* s = suite_create("navigation");
    TCase* tc = tcase_create("filter");
    tcase_set_timeout(tc, 120);
    tcase_add_test(tc, test_filter_consistency_straight_approach);
    tcase_add_test(tc, test_filter_at_run_loop_rate);
    tcase_add_test(tc, test_outliers_rejected);
    tcase_add_test(tc, test_reinit_after_wrong_prior);
    tcase_add_test(tc, test_bottom_lock_loss_fallback);
    tcase_add_test(tc, test_same_identity_same_estimate);
    tcase_add_test(tc, test_latency_delayed_correction);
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
