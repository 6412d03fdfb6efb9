// Check suite of the USBL model (sil/sensing/sensors.hpp): geometry, its systematic terms, noise
// statistics against its parameters, the default accuracy, outliers, the run biases over seeds,
// range limits and bad truth.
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
using sensors_test::check_rate;
using sensors_test::check_sd;
using sensors_test::kDeg;
using sensors_test::kPi;
using sensors_test::Stats;
using sensors_test::truth_at;

// ------------------------------------------------------------------------------------ USBL

// A USBL with every noise and bias off and the transceiver at the CG.
sil::UsblParams exact_usbl() {
    sil::UsblParams p;
    p.tof_sigma_s = p.phase_sigma_rad = p.baseline_error_m = p.sound_speed_sigma_mps = p.depth_sigma_m = 0.0;
    p.lever_arm_m[0] = p.lever_arm_m[1] = p.lever_arm_m[2] = 0.0;
    p.dropout_prob_base = p.dropout_prob_per_m = p.outlier_prob = 0.0;
    return p;
}

START_TEST(test_usbl_geometry_noise_free) {
    sil::UsblModel usbl(exact_usbl(), 1);
    ck_assert(usbl.device_sound_speed_mps() == 1500.0);
    // Vehicle at (-100, 50, 10) m, heading 30 deg, level. Station vector in {D}: (100, -50, -10).
    // Body frame (rotate by -30 deg about z): x = 100 cos30 - 50 sin30 = 86.60254 - 25 = 61.60254,
    //   y = -100 sin30 - 50 cos30 = -50 - 43.30127 = -93.30127, z = -10.
    // range = sqrt(100^2 + 50^2 + 10^2) = sqrt(12600) = 112.24972; horizontal = sqrt(12500) = 111.80340
    // bearing = -atan(93.30127 / 61.60254) = -atan(1.514568) = -0.987246 rad (atan(1.5) = 0.982794,
    //   + 0.014568 / (1 + 1.5^2) = 0.004482); elevation = -atan(10 / 111.80340) = -atan(0.0894427) = -0.0892053 rad
    // latency = 2 * 112.24972 / 1500 = 0.14966630 s -> utime = 10 s + 149666 us
    dock::usbl_fix_t f{};
    ck_assert(usbl.measure(10.0, truth_at(-100.0, 50.0, 10.0, 30.0 * kDeg), f));
    ck_assert_double_eq_tol(f.range_m, 112.24972, 1e-5);
    ck_assert_double_eq_tol(f.bearing_rad, -0.987246, 2e-6);
    ck_assert_double_eq_tol(f.elevation_rad, -0.0892053, 1e-7);
    ck_assert_double_eq_tol(f.station_rel_x_m, 61.60254, 1e-5);
    ck_assert_double_eq_tol(f.station_rel_y_m, -93.30127, 1e-5);
    ck_assert_double_eq_tol(f.station_rel_z_m, -10.0, 1e-9);
    ck_assert_int_eq(f.utime_measured, 10000000);
    ck_assert_int_eq(f.utime, 10149666);
    ck_assert_int_eq(f.is_outlier, 0);

    // Pitched nose-up 10 deg at (-50, 0, 0), heading 0: station straight ahead in {D} appears
    // below the body x axis: body vector (50 cos10, 0, 50 sin10) = (49.24039, 0, 8.68241).
    sil::SensorTruth t = truth_at(-50.0, 0.0, 0.0, 0.0);
    t.rpy_rad[1] = 10.0 * kDeg;
    ck_assert(usbl.measure(0.0, t, f));
    ck_assert_double_eq_tol(f.range_m, 50.0, 1e-9);
    ck_assert_double_eq_tol(f.station_rel_x_m, 49.24039, 1e-5);
    ck_assert_double_eq_tol(f.station_rel_z_m, 8.68241, 1e-5);
    ck_assert_double_eq_tol(f.elevation_rad, 10.0 * kDeg, 1e-9);
    ck_assert_double_eq_tol(f.bearing_rad, 0.0, 1e-9);

    // Lever arm (0.5, 0.2, -0.16) m: the fix is taken at the transceiver. Vehicle at (-20, 3, 0),
    // heading 90 deg: transceiver in {D} at (-20, 3, 0) + R(90)(0.5, 0.2, -0.16) = (-20 - 0.2,
    // 3 + 0.5, -0.16) = (-20.2, 3.5, -0.16); station from it in {D}: (20.2, -3.5, 0.16); body
    // (rotate by -90 deg): x = -3.5, y = -20.2, z = 0.16. Range sqrt(20.2^2 + 3.5^2 + 0.16^2) =
    // sqrt(408.04 + 12.25 + 0.0256) = sqrt(420.3156) = 20.501600; latency 2 R / 1500 = 27335 us.
    sil::UsblParams la = exact_usbl();
    la.lever_arm_m[0] = 0.5;
    la.lever_arm_m[1] = 0.2;
    la.lever_arm_m[2] = -0.16;
    sil::UsblModel lever(la, 1);
    ck_assert(lever.measure(1.0, truth_at(-20.0, 3.0, 0.0, 90.0 * kDeg), f));
    ck_assert_double_eq_tol(f.station_rel_x_m, -3.5, 1e-9);
    ck_assert_double_eq_tol(f.station_rel_y_m, -20.2, 1e-9);
    ck_assert_double_eq_tol(f.station_rel_z_m, 0.16, 1e-9);
    ck_assert_double_eq_tol(f.range_m, 20.501600, 1e-6);
    ck_assert_int_eq(f.utime - f.utime_measured, 27335);
}
END_TEST

START_TEST(test_usbl_systematic_terms_exact) {
    // Sound-speed error and baseline error alone (no white noise): Tong's model scales the range
    // by c_dev / c and each direction cosine by (c_dev / c) (d / d_dev), so each horizontal
    // coordinate by (c_dev / c)^2 (d / d_dev). First the spacing alone (c_dev = c), then the
    // drawn sound speed alone (d_dev = d).
    sil::UsblParams p = exact_usbl();
    p.baseline_error_m = 0.0002;  // d = 0.0288462, d_dev = 0.0290462: d / d_dev = 0.993114
    sil::UsblModel usbl(p, 1);
    dock::usbl_fix_t f{};
    // Station 100 m ahead, 0 m across (heading 0, vehicle at (-100, 0, 0)): x = 100 * d / d_dev.
    ck_assert(usbl.measure(0.0, truth_at(-100.0, 0.0, 0.0, 0.0), f));
    const double d = 1500.0 / 26000.0 / 2.0;
    ck_assert_double_eq_tol(f.station_rel_x_m, 100.0 * d / (d + 0.0002), 1e-9);
    ck_assert_double_eq_tol(f.range_m, 100.0, 1e-9);  // the range does not depend on the spacing
    ck_assert_double_eq_tol(usbl.cosine_scale(), d / (d + 0.0002), 1e-15);
    // The sound-speed draw: c_dev = c + sigma n with n from Rng(seed, stream::sound_speed).
    sil::UsblParams q = exact_usbl();
    q.sound_speed_sigma_mps = 3.0;
    const std::uint64_t seed = sil::derive_seed(2, 6, 55, 7);
    sil::UsblModel drawn(q, seed);
    sil::Rng rc(seed, sil::stream::sound_speed);
    const double c_dev = 1500.0 + 3.0 * rc.normal();
    ck_assert(drawn.device_sound_speed_mps() == c_dev);
    ck_assert(drawn.measure(0.0, truth_at(-100.0, 0.0, 0.0, 0.0), f));
    ck_assert_double_eq_tol(f.range_m, 100.0 * c_dev / 1500.0, 1e-9);
    ck_assert_double_eq_tol(f.station_rel_x_m, 100.0 * (c_dev / 1500.0) * (c_dev / 1500.0), 1e-9);
    // the same seed draws the same sound speed after a reseed
    drawn.reseed(seed);
    ck_assert(drawn.device_sound_speed_mps() == c_dev);
}
END_TEST

// Per-axis error statistics over many pings at one geometry, against Tong's model:
//   R_m = k R + (c_dev sigma_t / 2) n_t,   cos_m,i = k (d / d_dev) cos_i + s n_i,
//   x_i = R_m cos_m,i,  k = c_dev / c,  s = (c_dev / f) sigma_phi / (2 pi d_dev),
// with n_t, n_i independent N(0, 1). So, exactly: E[x_i] = k R m_i with m_i = k (d / d_dev) cos_i;
// Var[x_i] = (k R)^2 s^2 + b^2 m_i^2 + b^2 s^2 with b = c_dev sigma_t / 2;
// Cov[x, y] = b^2 m_x m_y. Checks are 5 standard errors of the estimator.
void usbl_stats_at(double range, double bearing_deg, double baseline_error_m, int trial) {
    sil::UsblParams p;
    p.baseline_error_m = baseline_error_m;
    p.lever_arm_m[0] = p.lever_arm_m[1] = p.lever_arm_m[2] = 0.0;
    sil::UsblModel usbl(p, sil::derive_seed(2, 1, 0, trial));
    // Vehicle at -range on the x axis, heading psi = -bearing: the station at `bearing` in body.
    const double psi = -bearing_deg * kDeg;
    const sil::SensorTruth t = truth_at(-range, 0.0, 0.0, psi);
    const double cx = std::cos(bearing_deg * kDeg);
    const double cy = std::sin(bearing_deg * kDeg);
    const double c_dev = usbl.device_sound_speed_mps();
    const double k = c_dev / 1500.0;
    const double d = p.baseline_m;
    const double s = (c_dev / p.carrier_hz) * p.phase_sigma_rad / (2.0 * kPi * (d + baseline_error_m));
    const double b = c_dev * p.tof_sigma_s / 2.0;
    const double mx = k * d / (d + baseline_error_m) * cx;
    const double my = k * d / (d + baseline_error_m) * cy;
    const double ex_mean = k * range * mx, ey_mean = k * range * my;
    const double sx = std::sqrt(std::pow(k * range * s, 2) + b * b * mx * mx + b * b * s * s);
    const double sy = std::sqrt(std::pow(k * range * s, 2) + b * b * my * my + b * b * s * s);
    const double cov_xy = b * b * mx * my;
    ck_assert_double_eq_tol(usbl.axis_sigma(), s, 1e-15);
    ck_assert_double_eq_tol(usbl.range_sigma_m(), b, 1e-15);

    const int n = 40000;
    Stats ex, ey, er, ez;
    double sxy = 0.0;
    int fixes = 0;
    for (int i = 0; i < n; ++i) {
        dock::usbl_fix_t f{};
        if (!usbl.measure(i * 1.0, t, f)) {
            continue;
        }
        ++fixes;
        ck_assert_int_eq(f.is_outlier, 0);  // the default follows the survey's model: no outliers
        // latency: two-way travel time 2 R / c with the true c
        ck_assert_int_eq(f.utime - f.utime_measured, std::llround(2.0 * range / 1500.0 * 1e6));
        ex.add(f.station_rel_x_m);
        ey.add(f.station_rel_y_m);
        er.add(f.range_m);
        ez.add(f.station_rel_z_m);
        sxy += (f.station_rel_x_m - ex_mean) * (f.station_rel_y_m - ey_mean);
    }
    check_mean(ex, ex_mean, sx, "x along the array axis");
    check_mean(ey, ey_mean, sy, "y along the array axis");
    check_sd(ex, sx, "x along the array axis");
    check_sd(ey, sy, "y along the array axis");
    check_mean(er, k * range, b, "slant range");
    check_sd(er, b, "slant range");
    check_mean(ez, 0.0, std::sqrt(2.0) * p.depth_sigma_m, "vertical coordinate");
    check_sd(ez, std::sqrt(2.0) * p.depth_sigma_m, "vertical coordinate");
    // sample covariance: standard error sqrt((sx^2 sy^2 + cov^2) / n)
    const double cov = sxy / ex.n;
    const double cov_tol = 5.0 * std::sqrt((sx * sx * sy * sy + cov_xy * cov_xy) / ex.n);
    ck_assert_msg(std::fabs(cov - cov_xy) < cov_tol, "cov(x, y) %.4g, expected %.4g +- %.3g", cov, cov_xy, cov_tol);
    check_rate(n - fixes, n, usbl.dropout_prob_at(range), "dropout");
    ck_assert_int_eq(usbl.stats().pings, n);
    ck_assert_int_eq(usbl.stats().dropouts, n - fixes);
    ck_assert_int_eq(usbl.stats().outliers, 0);
    std::printf(
        "USBL at %.0f m, bearing %.0f deg, baseline error %.1f mm, c_dev %.3f m/s (%d pings): x mean err %+.4f "
        "sd %.4f m (model %.4f), y mean err %+.4f sd %.4f m (model %.4f); range sd %.4f m; Drms %.4f m = %.4f %% of R; "
        "dropouts %.4f (model %.4f)\n",
        range, bearing_deg, baseline_error_m * 1e3, c_dev, n, ex.mean() - range * cx, ex.sd(), sx,
        ey.mean() - range * cy, ey.sd(), sy, er.sd(), std::hypot(ex.sd(), ey.sd()),
        100.0 * std::hypot(ex.sd(), ey.sd()) / range, static_cast<double>(n - fixes) / n, usbl.dropout_prob_at(range));
}

START_TEST(test_usbl_statistics_300m) {
    ck_assert_double_eq_tol(sil::UsblModel(sil::UsblParams{}).dropout_prob_at(300.0), 0.17, 1e-12);
    usbl_stats_at(300.0, -20.0, 0.0, 0);
    usbl_stats_at(300.0, 0.0, 0.0, 1);
}
END_TEST

START_TEST(test_usbl_statistics_short_range) {
    ck_assert_double_eq_tol(sil::UsblModel(sil::UsblParams{}).dropout_prob_at(20.0), 0.03, 1e-12);
    usbl_stats_at(20.0, 60.0, 0.0002, 2);
    usbl_stats_at(5.0, -135.0, 0.0, 3);
}
END_TEST

START_TEST(test_usbl_default_accuracy) {
    // The default phase noise gives the stated accuracy: horizontal Drms = 0.1 % of the slant
    // range from the phase term (sqrt(2) R s = 0.001 R with s = sigma_phi / pi at d = lambda / 2),
    // and the time of flight a range sigma of c sigma_t / 2 = 1500 * 1e-5 / 2 = 0.0075 m.
    sil::UsblParams p;
    p.sound_speed_sigma_mps = 0.0;
    sil::UsblModel usbl(p);
    ck_assert_double_eq_tol(std::sqrt(2.0) * usbl.axis_sigma(), 0.001, 1e-12);
    ck_assert_double_eq_tol(usbl.range_sigma_m(), 0.0075, 1e-12);
}
END_TEST

START_TEST(test_usbl_outliers_when_enabled) {
    // Our outlier model (off by default): rate, and a range error of at least 5 m.
    sil::UsblParams p;
    p.outlier_prob = 0.2;
    p.dropout_prob_base = p.dropout_prob_per_m = 0.0;
    sil::UsblModel usbl(p, sil::derive_seed(2, 2, 3, 4));
    const double range = 100.0;
    int outliers = 0;
    const int n = 20000;
    for (int i = 0; i < n; ++i) {
        dock::usbl_fix_t f{};
        ck_assert(usbl.measure(i, truth_at(-range, 0.0, 0.0, 0.0), f));
        if (f.is_outlier) {
            ++outliers;
            // 5 m minus the range's own scale error (|k - 1| R < 5 sigma_c / c * R = 1 m) and noise
            ck_assert(std::fabs(f.range_m - range) > 5.0 - 1.1);
        }
    }
    check_rate(outliers, n, 0.2, "outlier");
    ck_assert_int_eq(usbl.stats().outliers, outliers);
}
END_TEST

START_TEST(test_run_biases_over_seeds) {
    // The heading bias and the sound-speed error are one normal draw per run from their own
    // streams: over many run identities their mean is 0 and their sd the configured sigma
    // (5 standard errors: sigma / sqrt(n) for the mean, sigma / sqrt(2 n) for the sd).
    Stats hb, cs;
    const sil::AhrsDepthParams ap;
    const sil::UsblParams up;
    int n = 0;
    for (int level = 2; level <= 3; ++level) {
        for (int m = 1; m <= 7; ++m) {
            for (int ci = 0; ci < 81; ++ci) {
                for (int trial = 0; trial < 10; ++trial) {
                    const std::uint64_t seed = sil::derive_seed(level, m, ci, trial);
                    hb.add(sil::AhrsDepthModel(ap, seed).heading_bias_rad());
                    cs.add(sil::UsblModel(up, seed).device_sound_speed_mps() - up.sound_speed_mps);
                    ++n;
                }
            }
        }
    }
    ck_assert_int_eq(n, 11340);
    check_mean(hb, 0.0, ap.heading_bias_sigma_rad, "heading bias");
    check_sd(hb, ap.heading_bias_sigma_rad, "heading bias");
    check_mean(cs, 0.0, up.sound_speed_sigma_mps, "sound-speed error");
    check_sd(cs, up.sound_speed_sigma_mps, "sound-speed error");
    std::printf("run biases over %d run identities: heading bias mean %+.4f sd %.4f deg (sigma %.2f); sound-speed "
                "error mean %+.3f sd %.3f m/s (sigma %.1f)\n",
                n, hb.mean() / kDeg, hb.sd() / kDeg, ap.heading_bias_sigma_rad / kDeg, cs.mean(), cs.sd(),
                up.sound_speed_sigma_mps);
}
END_TEST

START_TEST(test_usbl_range_limits_and_bad_truth) {
    sil::UsblParams p;
    p.dropout_prob_base = p.dropout_prob_per_m = 0.0;
    sil::UsblModel usbl(p, 3);
    dock::usbl_fix_t f{};
    ck_assert(!usbl.measure(0.0, truth_at(-1500.0, 0.0, 0.0, 0.0), f));  // beyond 1000 m
    ck_assert(!usbl.measure(0.0, truth_at(-0.3, 0.0, 0.16, 0.0),
                            f));  // transceiver (CG + (0.5, 0, -0.16)) 0.2 m from the station
    sil::SensorTruth bad = truth_at(-10.0, 0.0, 0.0, 0.0);
    bad.nu_ground[0] = NAN;
    ck_assert(!usbl.measure(0.0, bad, f));
    ck_assert(!usbl.measure(NAN, truth_at(-10.0, 0.0, 0.0, 0.0), f));
    ck_assert_int_eq(usbl.stats().dropouts, 4);
    sil::UsblParams always;
    always.dropout_prob_base = 1.0;
    sil::UsblModel never(always, 3);
    for (int i = 0; i < 100; ++i) {
        ck_assert(!never.measure(i, truth_at(-10.0, 0.0, 0.0, 0.0), f));
    }
    // dropout probability is clamped to 1 at long range
    sil::UsblParams steep;
    steep.dropout_prob_per_m = 0.01;
    ck_assert_double_eq(sil::UsblModel(steep).dropout_prob_at(500.0), 1.0);
}
END_TEST

Suite* sensors_suite() {
    Suite* s = suite_create("sensors");
    TCase* tc = tcase_create("usbl");
    tcase_add_test(tc, test_usbl_geometry_noise_free);
    tcase_add_test(tc, test_usbl_systematic_terms_exact);
    tcase_add_test(tc, test_usbl_statistics_300m);
    tcase_add_test(tc, test_usbl_statistics_short_range);
    tcase_add_test(tc, test_usbl_default_accuracy);
    tcase_add_test(tc, test_usbl_outliers_when_enabled);
    tcase_add_test(tc, test_run_biases_over_seeds);
    tcase_add_test(tc, test_usbl_range_limits_and_bad_truth);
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
