// Check suite of the sensor models (sil/sensors.hpp): geometry, noise statistics against their
// parameters, latency, dropouts, outliers, schedule, determinism and input checks.
// Statistical bounds: 5 standard errors of the estimator unless stated (false-failure odds of
// about 1 in 1.7 million per check, and the seeds are fixed, so the outcome is repeatable).
#include <check.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include "sil/seed.hpp"
#include "sil/sensors.hpp"

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

struct Stats {
    int n = 0;
    double sum = 0.0;
    double sum2 = 0.0;
    void add(double v) {
        ++n;
        sum += v;
        sum2 += v * v;
    }
    double mean() const { return sum / n; }
    double sd() const { return std::sqrt(sum2 / n - mean() * mean()); }
};

// 5-sigma check of a sample standard deviation against sigma (sd of the estimate sigma/sqrt(2n)).
void check_sd(const Stats& s, double sigma, const char* what) {
    const double tol = 5.0 * sigma / std::sqrt(2.0 * s.n);
    ck_assert_msg(std::fabs(s.sd() - sigma) < tol, "%s: sd %.6g, expected %.6g +- %.3g", what, s.sd(), sigma, tol);
}
void check_mean(const Stats& s, double mean, double sigma, const char* what) {
    const double tol = 5.0 * sigma / std::sqrt(static_cast<double>(s.n));
    ck_assert_msg(std::fabs(s.mean() - mean) < tol, "%s: mean %.6g, expected %.6g +- %.3g", what, s.mean(), mean, tol);
}
void check_rate(int hits, int n, double p, const char* what) {
    const double rate = static_cast<double>(hits) / n;
    const double tol = 5.0 * std::sqrt(p * (1.0 - p) / n);
    ck_assert_msg(std::fabs(rate - p) < tol, "%s: rate %.5f, expected %.5f +- %.4f", what, rate, p, tol);
}

sil::SensorTruth truth_at(double x, double y, double z, double psi) {
    sil::SensorTruth t;
    t.pos_m[0] = x;
    t.pos_m[1] = y;
    t.pos_m[2] = z;
    t.rpy_rad[2] = psi;
    return t;
}

// ------------------------------------------------------------------------------------ USBL

START_TEST(test_usbl_geometry_noise_free) {
    sil::UsblParams p;
    p.range_sigma_m = p.range_sigma_per_m = p.bearing_sigma_rad = p.elevation_sigma_rad = 0.0;
    p.dropout_prob_base = p.dropout_prob_per_m = p.outlier_prob = 0.0;
    sil::UsblModel usbl(p, 1);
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
    // below the body x axis: elevation = +10 deg (positive down), range 50 m.
    sil::SensorTruth t = truth_at(-50.0, 0.0, 0.0, 0.0);
    t.rpy_rad[1] = 10.0 * kDeg;
    ck_assert(usbl.measure(0.0, t, f));
    ck_assert_double_eq_tol(f.range_m, 50.0, 1e-9);
    ck_assert_double_eq_tol(f.elevation_rad, 10.0 * kDeg, 1e-9);
    ck_assert_double_eq_tol(f.bearing_rad, 0.0, 1e-9);
}
END_TEST

// Error statistics over many fixes at one position; prints the measured figures.
void usbl_stats_at(double range) {
    sil::UsblModel usbl(sil::UsblParams{}, sil::derive_seed(2, 1, 0, 0));
    const sil::UsblParams& p = usbl.params();
    // Vehicle on the approach axis at -range, heading 20 deg (station 20 deg to port).
    const double psi = 20.0 * kDeg;
    const sil::SensorTruth t = truth_at(-range, 0.0, 0.0, psi);
    const double true_bearing = -psi;
    const int n = 40000;
    Stats er, eb, ee, lat_err, along_err;
    int fixes = 0;
    int outliers = 0;
    for (int i = 0; i < n; ++i) {
        dock::usbl_fix_t f{};
        if (!usbl.measure(i * 1.0, t, f)) {
            continue;
        }
        ++fixes;
        // latency: two-way travel time 2 R / c (300 m: 0.4 s exactly; 20 m: 26666.7 us)
        ck_assert_int_eq(f.utime - f.utime_measured, std::llround(2.0 * range / 1500.0 * 1e6));
        if (f.is_outlier) {
            ++outliers;
            // outlier range error at least 5 m (minus a few sigma of the ordinary noise)
            ck_assert(std::fabs(f.range_m - range) > 5.0 - 5.0 * usbl.range_sigma_at(range));
            continue;
        }
        er.add(f.range_m - range);
        eb.add(sil::wrap_pi(f.bearing_rad - true_bearing));
        ee.add(f.elevation_rad);
        // horizontal position error of the implied vehicle position, across / along the line of sight
        const double h = f.range_m * std::cos(f.elevation_rad);
        const double b = f.bearing_rad + psi;  // line-of-sight angle in {D}, using the true heading
        const double x = -h * std::cos(b);
        const double y = -h * std::sin(b);
        lat_err.add(y);
        along_err.add(x + range);
    }
    const double sr = usbl.range_sigma_at(range);
    check_mean(er, 0.0, sr, "range error");
    check_sd(er, sr, "range error");
    check_mean(eb, 0.0, p.bearing_sigma_rad, "bearing error");
    check_sd(eb, p.bearing_sigma_rad, "bearing error");
    check_mean(ee, 0.0, p.elevation_sigma_rad, "elevation error");
    check_sd(ee, p.elevation_sigma_rad, "elevation error");
    // lateral error sd = R * sigma_bearing (small angles): 300 m -> 1.047 m, 20 m -> 0.0698 m
    check_sd(lat_err, range * p.bearing_sigma_rad, "lateral error");
    check_rate(n - fixes, n, usbl.dropout_prob_at(range), "dropout");
    check_rate(outliers, fixes, p.outlier_prob, "outlier");
    ck_assert_int_eq(usbl.stats().pings, n);
    ck_assert_int_eq(usbl.stats().dropouts, n - fixes);
    ck_assert_int_eq(usbl.stats().outliers, outliers);
    std::printf("USBL at %.0f m (%d pings): range err mean %.4f sd %.4f m (model %.4f); bearing err sd %.4f deg; "
                "elevation err sd %.4f deg; lateral err sd %.4f m, along err sd %.4f m; dropouts %.4f (model %.4f); "
                "outliers %.4f; latency %.6f s\n",
                range, n, er.mean(), er.sd(), sr, eb.sd() / kDeg, ee.sd() / kDeg, lat_err.sd(), along_err.sd(),
                static_cast<double>(n - fixes) / n, usbl.dropout_prob_at(range), static_cast<double>(outliers) / fixes,
                2.0 * range / 1500.0);
}

START_TEST(test_usbl_statistics_300m) {
    ck_assert_double_eq_tol(sil::UsblModel(sil::UsblParams{}).range_sigma_at(300.0), std::sqrt(0.05 * 0.05 + 0.3 * 0.3), 1e-12);
    ck_assert_double_eq_tol(sil::UsblModel(sil::UsblParams{}).dropout_prob_at(300.0), 0.17, 1e-12);
    usbl_stats_at(300.0);
}
END_TEST

START_TEST(test_usbl_statistics_20m) {
    ck_assert_double_eq_tol(sil::UsblModel(sil::UsblParams{}).dropout_prob_at(20.0), 0.03, 1e-12);
    usbl_stats_at(20.0);
}
END_TEST

START_TEST(test_usbl_range_limits_and_bad_truth) {
    sil::UsblParams p;
    p.dropout_prob_base = p.dropout_prob_per_m = 0.0;
    sil::UsblModel usbl(p, 3);
    dock::usbl_fix_t f{};
    ck_assert(!usbl.measure(0.0, truth_at(-1500.0, 0.0, 0.0, 0.0), f));  // beyond 1000 m
    ck_assert(!usbl.measure(0.0, truth_at(-0.2, 0.0, 0.0, 0.0), f));     // inside 0.5 m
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
    check_mean(eh, 0.0, 0.1 * kDeg, "heading error");
    check_sd(eh, 0.1 * kDeg, "heading error");
    check_sd(er, 0.001, "yaw-rate error");
    check_mean(ed, 0.0, 0.02, "depth error");
    check_sd(ed, 0.02, "depth error");
    sil::SensorTruth bad = t;
    bad.pos_m[2] = NAN;
    dock::ahrs_depth_t m{};
    ck_assert(!ahrs.measure(0.0, bad, m));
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
            // pings at whole seconds, delivered 0.4 s later (2 * 300 / 1500), i.e. on step 40 of the second
            ck_assert_int_eq(o.usbl.utime_measured % 1000000, 0);
            ck_assert_int_eq(o.usbl.utime - o.usbl.utime_measured, 400000);
            ck_assert_int_eq(k % 100, 40);
            ck_assert_int_eq(o.usbl.utime, std::llround(ts * 1e6));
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
    // At 1000 m the travel time (1.333 s) exceeds the ping period: two fixes travel at once and
    // still arrive in order, each 1333333 us after its ping.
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
            ck_assert_int_eq(o.usbl.utime - o.usbl.utime_measured, 1333333);
            ++n;
        }
    }
    ck_assert_int_eq(n, 9);  // pings at 0..9 s; those at 0..8 s have arrived by 9.99 s
}
END_TEST

START_TEST(test_invalid_params_and_steps) {
    sil::SensorParams p = sil::default_sensor_params();
    p.usbl.bearing_sigma_rad = -1.0;
    ck_assert(([&] { try { sil::validate_sensor_params(p); } catch (const std::invalid_argument&) { return true; } return false; })());
    p = sil::default_sensor_params();
    p.usbl.outlier_prob = 1.5;
    ck_assert(([&] { try { sil::validate_sensor_params(p); } catch (const std::invalid_argument&) { return true; } return false; })());
    p = sil::default_sensor_params();
    p.dvl.water_sigma_mps = NAN;
    ck_assert(([&] { try { sil::SensorSuite s(p, 0.01, 1); } catch (const std::invalid_argument&) { return true; } return false; })());
    p = sil::default_sensor_params();
    // 1 Hz with dt = 0.03 s is 33.3 steps: refused
    ck_assert(([&] { try { sil::SensorSuite s(p, 0.03, 1); } catch (const std::invalid_argument&) { return true; } return false; })());
    ck_assert(([&] { try { sil::SensorSuite s(p, 0.0, 1); } catch (const std::invalid_argument&) { return true; } return false; })());
    sil::SensorSuite s(p, 0.01, 1);
    const sil::SensorTruth t = truth_at(-10.0, 0.0, 0.0, 0.0);
    s.step(1.0, t);
    ck_assert(([&] { try { s.step(0.5, t); } catch (const std::invalid_argument&) { return true; } return false; })());
    ck_assert(([&] { try { s.step(NAN, t); } catch (const std::invalid_argument&) { return true; } return false; })());
}
END_TEST

Suite* sensors_suite() {
    Suite* s = suite_create("sensors");
    TCase* tc = tcase_create("usbl");
    tcase_add_test(tc, test_usbl_geometry_noise_free);
    tcase_add_test(tc, test_usbl_statistics_300m);
    tcase_add_test(tc, test_usbl_statistics_20m);
    tcase_add_test(tc, test_usbl_range_limits_and_bad_truth);
    suite_add_tcase(s, tc);
    tc = tcase_create("dvl");
    tcase_add_test(tc, test_dvl_statistics);
    tcase_add_test(tc, test_dvl_bottom_lock_limits);
    suite_add_tcase(s, tc);
    tc = tcase_create("ahrs_depth");
    tcase_add_test(tc, test_ahrs_depth_statistics);
    tcase_add_test(tc, test_wrap_pi);
    suite_add_tcase(s, tc);
    tc = tcase_create("suite");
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
