// Check suite: the ALOS entry law (libdock/alos_entry.h, docs/alos-entry.md) in the SIL's closed
// loop (sil::run_one: the Sparus II plant, its sensors, the navigation filter, the low level), on
// currents off the protocol's grid:
//  - Level 2, current (0.15, 0.25) m/s: the crab the law holds converges to the one the plant needs
//    on a constant current, through the DVL-filter's current estimate and the USBL fixes (the
//    feed-forward of (M2) plus the ALOS estimate b_hat); the vehicle holds the aimed line and
//    enters with its heading pointing at the station centre from {B} (eq. 43);
//  - Level 3, current (0.45, 0.03) m/s: the along current exceeds u_dock = 0.3 m/s, so the managed
//    surge goes astern through the water while the speed over ground along the axis stays u_dock;
//  - Level 3, current (0, 0.4) m/s: holding u_dock would need a 53 deg crab; the crab is held at
//    its limit and the speed along the axis raised to u_c + |v_c| / tan(0.4) = 0.946 m/s (M3).
// Each run writes its event log, read back here (PLANT_TRUTH: the true state; GUIDANCE_REF: the
// law's output), and must dock.
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <lcm/lcm-cpp.hpp>

#include <dock/guidance_ref_t.hpp>
#include <dock/plant_truth_t.hpp>
#include <dock/run_result_t.hpp>

#include "sil/base/angle.hpp"
#include "sil/run/run.hpp"
#include "sil/vehicle/methods.hpp"

#include <check.h>  // last: its macros clash with the standard headers when included before them

namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

// The samples of one run's log inside a window of the true x of {B}.
struct Window {
    std::vector<double> heading_rad;      // true heading
    std::vector<double> ground_x_mps;     // velocity over ground along x of {D}
    std::vector<double> ground_y_mps;     // velocity over ground along y of {D}
    std::vector<double> water_u_mps;      // surge through the water (body x)
    std::vector<double> heading_ref_rad;  // the law's heading reference
    std::vector<double> surge_ref_mps;    // the law's surge reference
    std::vector<int> flags;               // the law's flags
    std::vector<int> modes;               // every mode of the run, in order of first appearance
};

template <class Msg> Msg decode(const lcm::LogEvent* e) {
    Msg m;
    const int n = m.decode(e->data, 0, e->datalen);
    ck_assert_int_eq(n, e->datalen);
    return m;
}

double mean(const std::vector<double>& v) {
    double s = 0.0;
    for (double x : v)
        s += x;
    return v.empty() ? NAN : s / static_cast<double>(v.size());
}

double stddev(const std::vector<double>& v) {
    const double m = mean(v);
    double s = 0.0;
    for (double x : v)
        s += (x - m) * (x - m);
    return v.size() < 2 ? NAN : std::sqrt(s / static_cast<double>(v.size() - 1));
}

// Runs the law once with a log; fills the window x_lo <= x_B <= x_hi (the guidance output is
// taken from the GUIDANCE_REF that follows each PLANT_TRUTH sample in the window).
dock::run_result_t run(int level, double u_c, double v_c, double x_lo, double x_hi, Window* w) {
    sil::RunSpec s;
    s.method_id = sil::method_id("alos-entry");
    s.level = level;
    s.current_x_mps = u_c;
    s.current_y_mps = v_c;
    s.current_index = -1;  // off the protocol's grid
    s.trial = 1000;
    s.log_path = "test_alos_entry_run_" + std::to_string(static_cast<long>(getpid())) + ".lcmlog";
    const dock::run_result_t r = sil::run_one(s);
    lcm::LogFile log(s.log_path, "r");
    ck_assert(log.good());
    bool inside = false;
    for (const lcm::LogEvent* e = log.readNextEvent(); e != nullptr; e = log.readNextEvent()) {
        const std::string ch = e->channel;
        if (ch == "PLANT_TRUTH") {
            const dock::plant_truth_t t = decode<dock::plant_truth_t>(e);
            inside = t.pos_m[0] >= x_lo && t.pos_m[0] <= x_hi;
            if (inside) {
                const double psi = t.rpy_rad[2];
                w->heading_rad.push_back(psi);
                w->ground_x_mps.push_back(t.nu_ground[0] * std::cos(psi) - t.nu_ground[1] * std::sin(psi));
                w->ground_y_mps.push_back(t.nu_ground[0] * std::sin(psi) + t.nu_ground[1] * std::cos(psi));
                w->water_u_mps.push_back(t.nu_water[0]);
            }
        } else if (ch == "GUIDANCE_REF") {
            const dock::guidance_ref_t g = decode<dock::guidance_ref_t>(e);
            ck_assert_int_eq(g.status, 0);
            if (w->modes.empty() || w->modes.back() != g.mode) w->modes.push_back(g.mode);
            if (inside) {
                w->heading_ref_rad.push_back(g.heading_ref_rad);
                w->surge_ref_mps.push_back(g.surge_ref_mps);
                w->flags.push_back(g.flags);
            }
        }
    }
    std::remove(s.log_path.c_str());
    ck_assert_msg(r.outcome == 0, "not docked: %s", r.outcome_name.c_str());
    ck_assert_int_gt(static_cast<int>(w->heading_rad.size()), 50);
    ck_assert_int_gt(static_cast<int>(w->heading_ref_rad.size()), 50);
    return r;
}

constexpr int kFlagCrabLimited = 1 << 3;  // DOCK_FLAG_CRAB_LIMITED (libdock/dock_types.h)
constexpr int kModeApproach = 60;         // DOCK_MODE_AE_APPROACH
constexpr int kModeInside = 61;           // DOCK_MODE_AE_INSIDE

}  // namespace

// Level 2, current (0.15, 0.25), u_dock 1: the plan holds u_x = u_dock, so the plant needs the
// through-water velocity (1 - 0.15, -0.25) along its axis: heading psi* = atan2(-0.25, 0.85)
// = -16.39 deg (within the 0.40 rad crab limit). Over x_B in [-40, -10] m, 260 s after the start
// from rest (about 8 time constants 1 / (gamma Delta) = 33 s of the ALOS estimate): the true
// heading within 2 deg of psi* (the per-run AHRS bias, sigma 1 deg, and the current estimate's
// error are what b_hat takes up), the heading reference settled (standard deviation below 1 deg:
// what is left is the USBL fixes' noise, 0.1 % of the range), the lateral speed over ground below
// 0.03 m/s on average and the speed along the axis within 0.05 m/s of u_dock. At the entrance,
// eq. (43): alpha_o = atan2(-y_B, -x_B) within 2 deg of the heading.
START_TEST(test_crab_converges_level2) {
    Window w;
    const dock::run_result_t r = run(2, 0.15, 0.25, -40.0, -10.0, &w);
    const double psi_star = std::atan2(-0.25, 0.85);
    ck_assert_msg(std::fabs(mean(w.heading_rad) - psi_star) < 2.0 * kDeg, "heading %g deg, psi* %g deg",
                  mean(w.heading_rad) / kDeg, psi_star / kDeg);
    ck_assert_msg(stddev(w.heading_ref_rad) < 1.0 * kDeg, "heading reference sd %g deg",
                  stddev(w.heading_ref_rad) / kDeg);
    ck_assert_msg(std::fabs(mean(w.ground_y_mps)) < 0.03, "lateral speed %g", mean(w.ground_y_mps));
    ck_assert_double_eq_tol(mean(w.ground_x_mps), 1.0, 0.05);
    const double alpha_o = std::atan2(-r.mouth_cg_y_m, -r.mouth_cg_x_m);
    ck_assert_msg(std::fabs(sil::wrap_pi(r.mouth_heading_rad - alpha_o)) < 2.0 * kDeg,
                  "entrance: heading %g deg, bearing to the centre %g deg", r.mouth_heading_rad / kDeg, alpha_o / kDeg);
    ck_assert(w.modes.size() == 2 && w.modes[0] == kModeApproach && w.modes[1] == kModeInside);
}
END_TEST

// Level 3, current (0.45, 0.03), u_dock 0.3: a = 0.3 - 0.45 = -0.15, the astern plan of (M2):
// the body against its through-water velocity (-0.15, -0.03), heading atan2(0.03, 0.15)
// = +11.31 deg (the nose downstream), 0.153 m/s astern through the water. Over x_B in
// [-100, -10] m: surge through the water below -0.08 m/s (astern), the speed over ground along
// the axis within 0.04 m/s of u_dock, the true heading within 3 deg of +11.31 deg; the surge
// references over ground are positive and never raised by the crab limit.
START_TEST(test_astern_level3) {
    Window w;
    const dock::run_result_t r = run(3, 0.45, 0.03, -100.0, -10.0, &w);
    ck_assert_msg(mean(w.water_u_mps) < -0.08, "through-water surge %g", mean(w.water_u_mps));
    ck_assert_double_eq_tol(mean(w.ground_x_mps), 0.3, 0.04);
    ck_assert_msg(std::fabs(mean(w.heading_rad) - std::atan2(0.03, 0.15)) < 3.0 * kDeg, "heading %g deg",
                  mean(w.heading_rad) / kDeg);
    for (std::size_t k = 0; k < w.surge_ref_mps.size(); ++k) {
        ck_assert_double_gt(w.surge_ref_mps[k], 0.0);
        ck_assert_int_eq(w.flags[k] & kFlagCrabLimited, 0);
    }
    ck_assert_double_eq_tol(r.mouth_speed_mps, 0.3, 0.1);
}
END_TEST

// Level 3, current (0, 0.4), u_dock 0.3: holding u_dock would need the crab atan2(0.4, 0.3)
// = 53 deg > 0.40 rad. (M3): the crab held at -0.40 rad (-22.9 deg) and the speed along the
// axis u_x = 0 + 0.4 / tan(0.4) = 0.946 m/s: over x_B in [-100, -10] m the speed along x within
// 0.05 m/s of it, the heading within 2 deg of -22.9 deg, DOCK_FLAG_CRAB_LIMITED on every step.
START_TEST(test_crab_limit_level3) {
    Window w;
    (void)run(3, 0.0, 0.4, -100.0, -10.0, &w);
    ck_assert_double_eq_tol(mean(w.ground_x_mps), 0.4 / std::tan(0.4), 0.05);
    ck_assert_msg(std::fabs(mean(w.heading_rad) + 0.4) < 2.0 * kDeg, "heading %g deg", mean(w.heading_rad) / kDeg);
    for (int f : w.flags)
        ck_assert_int_eq(f & kFlagCrabLimited, kFlagCrabLimited);
}
END_TEST

int main() {
    Suite* s = suite_create("alos_entry_run");
    TCase* tc = tcase_create("closed_loop");
    tcase_add_test(tc, test_crab_converges_level2);
    tcase_add_test(tc, test_astern_level3);
    tcase_add_test(tc, test_crab_limit_level3);
    suite_add_tcase(s, tc);
    SRunner* sr = srunner_create(s);
    srunner_run_all(sr, CK_NORMAL);
    const int failed = srunner_ntests_failed(sr);
    srunner_free(sr);
    return failed == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
