// Check suite of the USBL's survey-simulator model and of the field of view and line of sight both
// models share (sil/sensing/sensors.hpp, docs/sensing.md): the Stonefish-form expression's mean and
// covariance over many draws against its formula, in both readings of its noise figures; its
// fixed draw count; the elevation limits of both ends on hand-placed geometries; the line of
// sight against the real plant (the station's trimesh and the hull, Plant::segment_clear).
// Statistical bounds: 5 standard errors of the estimator (fixed seeds: repeatable).
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "sil/plant/plant.hpp"
#include "sil/sensing/seed.hpp"
#include "sil/sensing/sensors.hpp"

#include <check.h>  // last: it defines a macro named fail

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

struct Stats {
    int n = 0;
    double sum = 0.0, sum2 = 0.0;
    void add(double v) {
        ++n;
        sum += v;
        sum2 += v * v;
    }
    double mean() const { return sum / n; }
    double sd() const { return std::sqrt(sum2 / n - mean() * mean()); }
};

void check_mean(const Stats& s, double mean, double sigma, const char* what) {
    const double tol = 5.0 * sigma / std::sqrt(static_cast<double>(s.n));
    ck_assert_msg(std::fabs(s.mean() - mean) < tol, "%s: mean %.6g, expected %.6g +- %.3g", what, s.mean(), mean, tol);
}
void check_sd(const Stats& s, double sigma, const char* what) {
    const double tol = 5.0 * sigma / std::sqrt(2.0 * s.n);
    ck_assert_msg(std::fabs(s.sd() - sigma) < tol, "%s: sd %.6g, expected %.6g +- %.3g", what, s.sd(), sigma, tol);
}

sil::SensorTruth truth_at(double x, double y, double z, double psi, double pitch = 0.0) {
    sil::SensorTruth t;
    t.pos_m[0] = x;
    t.pos_m[1] = y;
    t.pos_m[2] = z;
    t.rpy_rad[1] = pitch;
    t.rpy_rad[2] = psi;
    return t;
}

// The Stonefish model with the transceiver at the CG.
sil::UsblParams stonefish() {
    sil::UsblParams p;
    p.model = static_cast<int>(sil::UsblModelKind::Stonefish);
    p.lever_arm_m[0] = p.lever_arm_m[1] = p.lever_arm_m[2] = 0.0;
    return p;
}

// Per-axis statistics over many pings against the Stonefish form (USBLReal::CalcModel):
//   x_i = R m_i (1 + a_i) + phi n_phi,i,  m_i = cos(theta_i),  phi = R (c / f) sigma_phi / (2 pi d),
//   a_i = k_t sigma_t n_t,i + k_sv sigma_sv n_sv,i - e_d / d, every n independent N(0, 1), drawn per
//   axis; k_t = k_sv = 1 as its code reads the figures, k_t = c / (2 R), k_sv = 1 / c in its
//   header's units. So E[x_i] = R m_i (1 - e_d / d), Var[x_i] = (R m_i)^2 ((k_t sigma_t)^2 +
//   (k_sv sigma_sv)^2) + phi^2, Cov[x, y] = 0; z = r_z + sigma_z (n_1 - n_2): E = r_z (0 here),
//   Var = 2 sigma_z^2. No dropouts: every ping in range gives a fix.
void stonefish_stats_at(const sil::UsblParams& p, double range, double bearing_deg, int trial) {
    sil::UsblModel usbl(p, sil::derive_seed(2, 7, 3, trial));
    const sil::SensorTruth t = truth_at(-range, 0.0, 0.0, -bearing_deg * kDeg);
    const sil::UsblStonefishParams& q = p.stonefish;
    const double c = p.sound_speed_mps;
    const bool header = q.noise_units == static_cast<int>(sil::StonefishNoiseUnits::Header);
    const double kt = header ? c / (2.0 * range) : 1.0;
    const double ksv = header ? 1.0 / c : 1.0;
    const double frac2 = std::pow(kt * q.tof_sigma, 2) + std::pow(ksv * q.sound_velocity_sigma, 2);
    const double phi = range * (c / q.carrier_hz) * q.phase_sigma_rad / (2.0 * kPi * q.baseline_m);
    const double m[2] = {std::cos(bearing_deg * kDeg), std::sin(bearing_deg * kDeg)};
    double mean[2], sd[2];
    for (int i = 0; i < 2; ++i) {
        mean[i] = range * m[i] * (1.0 - q.baseline_error_m / q.baseline_m);
        sd[i] = std::sqrt(std::pow(range * m[i], 2) * frac2 + phi * phi);
    }
    const int n = 40000;
    Stats ex, ey, ez;
    double sxy = 0.0;
    for (int k = 0; k < n; ++k) {
        dock::usbl_fix_t f{};
        ck_assert_msg(usbl.measure(k * 1.0, t, f), "ping %d: no fix (the model has no dropouts)", k);
        ck_assert_int_eq(f.utime - f.utime_measured, std::llround(2.0 * range / c * 1e6));
        ck_assert_double_eq_tol(f.range_m, range, 1e-9);  // reported without noise, as its code does
        ck_assert_int_eq(f.is_outlier, 0);
        ex.add(f.station_rel_x_m);
        ey.add(f.station_rel_y_m);
        ez.add(f.station_rel_z_m);
        sxy += (f.station_rel_x_m - mean[0]) * (f.station_rel_y_m - mean[1]);
    }
    check_mean(ex, mean[0], sd[0], "x");
    check_mean(ey, mean[1], sd[1], "y");
    check_sd(ex, sd[0], "x");
    check_sd(ey, sd[1], "y");
    check_mean(ez, 0.0, std::sqrt(2.0) * q.depth_sigma_m, "z");
    check_sd(ez, std::sqrt(2.0) * q.depth_sigma_m, "z");
    const double cov = sxy / n;
    const double cov_tol = 5.0 * sd[0] * sd[1] / std::sqrt(static_cast<double>(n));
    ck_assert_msg(std::fabs(cov) < cov_tol, "cov(x, y) %.4g, expected 0 +- %.3g", cov, cov_tol);
    ck_assert_int_eq(usbl.stats().pings, n);
    ck_assert_int_eq(usbl.stats().dropouts, 0);
    std::printf("Stonefish USBL (%s units, s = %g) at %.0f m, bearing %.0f deg (%d pings): x mean %.4f sd %.4f m "
                "(model %.4f, %.4f), y mean %.4f sd %.4f m (model %.4f, %.4f)\n",
                header ? "header" : "code", q.sound_velocity_sigma, range, bearing_deg, n, ex.mean(), ex.sd(), mean[0],
                sd[0], ey.mean(), ey.sd(), mean[1], sd[1]);
}

}  // namespace

START_TEST(test_stonefish_code_units_s005) {
    // the experiment: a 5 % per-fix, per-axis fraction; the documented example otherwise
    sil::UsblParams p = stonefish();
    p.stonefish.sound_velocity_sigma = 0.05;
    stonefish_stats_at(p, 300.0, -20.0, 1);
}
END_TEST

START_TEST(test_stonefish_documented_example) {
    // sound_velocity 1.0 as its code reads it: 100 % of the coordinate per fix
    stonefish_stats_at(stonefish(), 20.0, 60.0, 2);
}
END_TEST

START_TEST(test_stonefish_header_units) {
    sil::UsblParams p = stonefish();
    p.stonefish.noise_units = static_cast<int>(sil::StonefishNoiseUnits::Header);
    stonefish_stats_at(p, 20.0, 60.0, 3);
    stonefish_stats_at(p, 300.0, 0.0, 4);
}
END_TEST

START_TEST(test_stonefish_fixed_draws) {
    // 8 normals per ping whatever the branch: a ping out of range leaves the next one as it would
    // have been (two models of the same seed, one pinged out of range first)
    sil::UsblModel a(stonefish(), 77), b(stonefish(), 77);
    dock::usbl_fix_t fa{}, fb{}, skip{};
    ck_assert(a.measure(0.0, truth_at(-50.0, 3.0, 0.0, 0.1), fa));
    ck_assert(!b.measure(0.0, truth_at(-5000.0, 0.0, 0.0, 0.0), skip));  // beyond the 1000 m range
    ck_assert(a.measure(1.0, truth_at(-40.0, 2.0, 0.0, 0.2), fa));
    ck_assert(b.measure(1.0, truth_at(-40.0, 2.0, 0.0, 0.2), fb));
    ck_assert(fa.station_rel_x_m == fb.station_rel_x_m && fa.station_rel_y_m == fb.station_rel_y_m &&
              fa.station_rel_z_m == fb.station_rel_z_m);
}
END_TEST

// ---- field of view: the elevation limits of both ends (noise off, transceiver at the CG) ------

namespace {

sil::UsblParams exact(int model) {
    sil::UsblParams p;
    p.model = model;
    p.tof_sigma_s = p.phase_sigma_rad = p.baseline_error_m = p.sound_speed_sigma_mps = p.depth_sigma_m = 0.0;
    p.lever_arm_m[0] = p.lever_arm_m[1] = p.lever_arm_m[2] = 0.0;
    p.dropout_prob_base = p.dropout_prob_per_m = 0.0;
    p.stonefish.tof_sigma = p.stonefish.sound_velocity_sigma = p.stonefish.phase_sigma_rad = 0.0;
    p.stonefish.baseline_error_m = p.stonefish.depth_sigma_m = 0.0;
    // the field of view of the simulator's documented example, and the line-of-sight test on
    p.min_elevation_rad = p.transponder_min_elevation_rad = -20.0 * kDeg;
    p.max_elevation_rad = p.transponder_max_elevation_rad = 90.0 * kDeg;
    p.occlusion = true;
    return p;
}

struct ViewCase {
    const char* what;
    double transponder_z_m;  // the transponder's depth (z down); the vehicle at (-10, 0, 0)
    double pitch_deg;        // the vehicle's pitch (nose up > 0)
    double transponder_min_elev_deg;
    bool fix;
};

// Elevations by hand, the vehicle 10 m in front of the transponder:
// - transponder 3 m deeper: atan2(-3, 10) = -16.70 deg >= -20: seen;
// - 5 m deeper: atan2(-5, 10) = -26.57 deg < -20: not seen;
// - level, the nose 30 deg up: the station 30 deg below the body's horizontal: not seen;
//   10 deg up: -10 deg: seen;
// - the transponder's own limit at 0: the transceiver must be above it: 3 m deeper transponder
//   sees the vehicle at +16.70 deg (seen); the transponder 3 m shallower sees it at -16.70 (not).
const ViewCase VIEW[] = {
    {"transponder 3 m deeper", 3.0, 0.0, -20.0, true},
    {"transponder 5 m deeper", 5.0, 0.0, -20.0, false},
    {"nose 30 deg up", 0.0, 30.0, -20.0, false},
    {"nose 10 deg up", 0.0, 10.0, -20.0, true},
    {"transponder limit 0, vehicle above", 3.0, 0.0, 0.0, true},
    {"transponder limit 0, vehicle below", -3.0, 0.0, 0.0, false},
};

}  // namespace

START_TEST(test_field_of_view) {
    const ViewCase& c = VIEW[_i % 6];
    const int model = _i / 6;  // both models
    sil::UsblParams p = exact(model);
    p.transponder_m[2] = c.transponder_z_m;
    p.transponder_min_elevation_rad = c.transponder_min_elev_deg * kDeg;
    sil::UsblModel usbl(p, 5);
    dock::usbl_fix_t f{};
    const sil::SensorTruth t = truth_at(-10.0, 0.0, 0.0, 0.0, c.pitch_deg * kDeg);
    ck_assert_msg(usbl.measure(0.0, t, f) == c.fix, "%s (model %d)", c.what, model);
    ck_assert_msg(usbl.in_view(t) == c.fix, "%s (model %d): in_view", c.what, model);
    ck_assert_int_eq(usbl.stats().out_of_view, c.fix ? 0 : 1);
    if (c.fix) {
        // noise off: the measured transponder is where it is (body axes, range 10.x m)
        const double dz = c.transponder_z_m;
        ck_assert_double_eq_tol(std::hypot(std::hypot(f.station_rel_x_m, f.station_rel_y_m), f.station_rel_z_m),
                                std::hypot(10.0, dz), 1e-9);
    }
}
END_TEST

// ---- line of sight against the plant's geometry ---------------------------------------------

namespace {

class PlantLos : public sil::LineOfSight {
  public:
    explicit PlantLos(const sil::Plant& p) : plant_(p) {}
    bool clear(const double a[3], const double b[3]) const override { return plant_.segment_clear(a, b); }

  private:
    const sil::Plant& plant_;
};

sil::SensorTruth truth_of(const sil::Plant& plant) { return sil::sensor_truth_of(0.0, plant.truth()); }

}  // namespace

START_TEST(test_line_of_sight_station) {
    // The default transponder at the {D} origin, inside the tube behind the funnel; the default
    // transceiver 0.5 m ahead of the CG and 0.16 m above the axis. Geometry (docs/parameters.md):
    // mouth radius 0.5 at x = -0.7, throat 0.16 at x = 0, wall 0.03 thick, tube to x = 1.6.
    sil::Plant plant;
    const PlantLos los(plant);
    sil::UsblParams p = exact(static_cast<int>(sil::UsblModelKind::Tong));
    p.lever_arm_m[0] = 0.5;
    p.lever_arm_m[2] = -0.16;
    sil::UsblModel usbl(p, 9);
    dock::usbl_fix_t f{};
    // 1. In plain sight: 20 m out on the axis, the segment from (-19.5, 0, -0.16) to the origin
    //    enters the mouth and stays inside the cone (its distance from the axis at x is
    //    0.16 |x| / 19.5, at most 6 mm inside the funnel).
    plant.reset(-20.0, 0.0, 0.0, 0.0, 0.0);
    ck_assert(usbl.measure(0.0, truth_of(plant), f, &los));
    // 2. Beside the funnel: CG at (-0.4, 3, 0), the transceiver at (0.1, 3, -0.16): the segment to
    //    the origin runs almost across the axis and crosses the tube's wall (radius 0.16..0.19 at
    //    x 0..0.1): no fix, counted as occluded; without the test, a fix.
    plant.reset(-0.4, 3.0, 0.0, 0.0, 0.0);
    ck_assert(!usbl.measure(1.0, truth_of(plant), f, &los));
    ck_assert_int_eq(usbl.stats().occluded, 1);
    sil::UsblParams open = p;
    open.occlusion = false;
    sil::UsblModel blind(open, 9);
    ck_assert(blind.measure(1.0, truth_of(plant), f, &los));
    // 3. Behind the station on the axis (CG at 4, heading pi, transceiver at (3.5, 0, -0.16)): the
    //    segment runs through the end stop and the tube's back: hidden.
    plant.reset(4.0, 0.0, kPi, 0.0, 0.0);
    ck_assert(!usbl.measure(2.0, truth_of(plant), f, &los));
    ck_assert_int_eq(usbl.stats().occluded, 2);
    // 4. The transponder mounted above the mouth rim (-0.7, 0, -0.6), out of the wall (radius
    //    0.53): from beside the funnel (case 2) it is in plain sight.
    sil::UsblParams rim = p;
    rim.transponder_m[0] = -0.7;
    rim.transponder_m[2] = -0.6;
    sil::UsblModel above(rim, 9);
    plant.reset(-0.4, 3.0, 0.0, 0.0, 0.0);
    ck_assert(above.measure(3.0, truth_of(plant), f, &los));
    // ... and hidden from behind the station low down: CG at (3, 0, 0.4) heading pi, transceiver
    // at (2.5, 0, 0.24): the segment to (-0.7, 0, -0.6) meets the end stop at z = 0.004 (x = 1.6)
    // and, descending to z = -0.42 at x = 0, the tube's wall (radius 0.16..0.19) near x = 0.9.
    plant.reset(sil::PlantInitialState{{3.0, 0.0, 0.4}, {0.0, 0.0, kPi}, {}, {}});
    ck_assert(!above.measure(4.0, truth_of(plant), f, &los));
}
END_TEST

START_TEST(test_line_of_sight_hull) {
    // The transceiver 1 m behind the CG on the axis (0.2 m behind the tail of the 1.6 m hull):
    // facing the station the segment runs through the vehicle's own hull; facing away it is clear.
    sil::Plant plant;
    const PlantLos los(plant);
    sil::UsblParams p = exact(static_cast<int>(sil::UsblModelKind::Stonefish));
    p.lever_arm_m[0] = -1.0;
    sil::UsblModel usbl(p, 11);
    dock::usbl_fix_t f{};
    plant.reset(-20.0, 0.0, 0.0, 0.0, 0.0);
    ck_assert(!usbl.measure(0.0, truth_of(plant), f, &los));
    ck_assert_int_eq(usbl.stats().occluded, 1);
    plant.reset(-20.0, 0.0, kPi, 0.0, 0.0);
    ck_assert(usbl.measure(1.0, truth_of(plant), f, &los));
    // the segment itself, by hand: along the axis through the hull, and 0.2 m above it (clear)
    plant.reset(-20.0, 0.0, 0.0, 0.0, 0.0);
    const double a[3] = {-22.0, 0.0, 0.0}, b[3] = {-18.0, 0.0, 0.0};
    const double c[3] = {-22.0, 0.0, -0.2}, d[3] = {-18.0, 0.0, -0.2};
    ck_assert(!plant.segment_clear(a, b));
    ck_assert(plant.segment_clear(c, d));
    // an end inside the hull (an idealised transceiver at the CG) is not hidden by that hull; the
    // station still hides it (behind the station: the end stop and the tube)
    const double cg[3] = {-20.0, 0.0, 0.0}, tp[3] = {0.0, 0.0, 0.0};
    ck_assert(plant.inside_hull(cg) && !plant.inside_hull(c));
    ck_assert(plant.segment_clear(cg, tp));
    sil::UsblParams at_cg = exact(static_cast<int>(sil::UsblModelKind::Tong));
    sil::UsblModel idealised(at_cg, 12);
    ck_assert(idealised.measure(2.0, truth_of(plant), f, &los));
    plant.reset(4.0, 0.0, kPi, 0.0, 0.0);
    ck_assert(!idealised.measure(3.0, truth_of(plant), f, &los));
}
END_TEST

static Suite* usbl_models_suite() {
    Suite* s = suite_create("usbl_models");
    TCase* tc = tcase_create("stonefish");
    tcase_set_timeout(tc, 120);
    tcase_add_test(tc, test_stonefish_code_units_s005);
    tcase_add_test(tc, test_stonefish_documented_example);
    tcase_add_test(tc, test_stonefish_header_units);
    tcase_add_test(tc, test_stonefish_fixed_draws);
    suite_add_tcase(s, tc);
    tc = tcase_create("view");
    tcase_add_loop_test(tc, test_field_of_view, 0, 12);
    tcase_add_test(tc, test_line_of_sight_station);
    tcase_add_test(tc, test_line_of_sight_hull);
    suite_add_tcase(s, tc);
    return s;
}

int main() {
    SRunner* sr = srunner_create(usbl_models_suite());
    srunner_run_all(sr, CK_NORMAL);
    const int failed = srunner_ntests_failed(sr);
    srunner_free(sr);
    return failed == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
