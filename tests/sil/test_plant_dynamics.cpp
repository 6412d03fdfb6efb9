// Check suite of the plant's dynamics in free water (sil/plant/plant.hpp): steady speed, drift with
// the current, added mass in the acceleration from rest, restoring moments, directional
// stability, frames and reset, and its input checks.
// Golden values are derived by hand in the comments from docs/parameters.md.
#include <array>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include "plant_fixtures.hpp"
#include "sil/plant/plant.hpp"
#include "throws.hpp"

// check.h last: it defines a macro named fail that clashes with std::basic_ios::fail.
#include <check.h>

namespace {

using plant_test::depth_hold;
using plant_test::kDt;
using sil_test::throws;

// ------------------------------------------------------------------------------ free water

START_TEST(test_steady_full_speed) {
    // Full forward thrust in still water settles at the calibrated 1.54 m/s (Table 3: 3 kn).
    sil::Plant p;
    p.reset(-500.0, 0.0, 0.0, 0.0, 0.0);
    for (int i = 0; i < 6000; ++i) {
        p.step(kDt, {1.0, 1.0, depth_hold(p.truth())});
    }
    const sil::PlantTruth& t = p.truth();
    ck_assert_double_eq_tol(t.nu_ground[0], 1.54, 0.05 * 1.54);
    ck_assert_double_eq_tol(t.nu_ground[1], 0.0, 1e-6);
    ck_assert_double_eq_tol(t.rpy_rad[2], 0.0, 1e-6);
    ck_assert_double_eq_tol(t.pos_m[2], 0.0, 0.02);
    // The thrust balances the drag: 2 * 92.6358 N at 1.54 m/s (see test_hydrodynamics).
    ck_assert_double_eq_tol(t.surge_force_n, 185.27, 0.05 * 185.27);
}
END_TEST

START_TEST(test_drift_with_current) {
    // Thrusters off, current (0.3, -0.2) m/s: after the transient the vehicle moves with the water.
    sil::Plant p;
    p.reset(-500.0, 0.0, 0.7, 0.3, -0.2);
    for (int i = 0; i < 12000; ++i) {
        p.step(kDt, {0.0, 0.0, depth_hold(p.truth())});
    }
    const double x0 = p.truth().pos_m[0], y0 = p.truth().pos_m[1];
    for (int i = 0; i < 1000; ++i) {
        p.step(kDt, {0.0, 0.0, depth_hold(p.truth())});
    }
    const double vx = (p.truth().pos_m[0] - x0) / 10.0;
    const double vy = (p.truth().pos_m[1] - y0) / 10.0;
    const double c = std::sqrt(0.3 * 0.3 + 0.2 * 0.2);
    ck_assert_double_le(std::hypot(vx - 0.3, vy + 0.2), 0.01 * c);
    const sil::PlantTruth& t = p.truth();
    ck_assert_double_le(std::hypot(t.nu_water[0], t.nu_water[1]), 0.01 * c);
    ck_assert_double_eq(t.current_mps[0], 0.3);
    ck_assert_double_eq(t.current_mps[1], -0.2);
}
END_TEST

START_TEST(test_added_mass_from_rest) {
    // Rotor time constant 1e-6 s: the rotors reach n_max within the first step, so the first
    // step's acceleration is the thrust over the total inertia.
    // Surge: 2 * rho D^4 kT n^2 = 2 * 130.2437 = 260.4874 N; m + X_udot = 52 + 1.902 = 53.902 kg;
    //   a = 4.83261 m/s^2 -> u after 0.01 s = 0.0483261 m/s (rigid mass alone: 0.0500937).
    // Heave: 100.2018 - 5.5 (net buoyancy) = 94.7018 N; m + Z_wdot = 52 + 68.138 = 120.138 kg;
    //   a = 0.788275 m/s^2 -> w after 0.01 s = 0.00788275 m/s (rigid mass alone: 0.0182119).
    sil::VehicleParams vp = sil::sparus2_params();
    for (auto& th : vp.thrusters) {
        th.time_constant_s = 1e-6;
    }
    sil::Plant p(vp, sil::StationParams{});
    p.reset(-100.0, 0.0, 0.0, 0.0, 0.0);
    p.step(kDt, {1.0, 1.0, 0.0});
    ck_assert_double_eq_tol(p.truth().nu_ground[0], 0.0483261, 0.002 * 0.0483261);
    p.reset(-100.0, 0.0, 0.0, 0.0, 0.0);
    p.step(kDt, {0.0, 0.0, 1.0});
    ck_assert_double_eq_tol(p.truth().nu_ground[2], 0.00788275, 0.002 * 0.00788275);
    ck_assert_double_eq_tol(p.truth().nu_ground[0], 0.0, 1e-12);
}
END_TEST

START_TEST(test_roll_restoring) {
    // Rolled 0.5 rad at rest. Linearised: omega_n = sqrt(B BG / Ixx) = sqrt(515.62*0.04/0.47)
    // = 6.624 rad/s, zeta = K_p / (2 sqrt(B BG Ixx)) = 2 / (2 * 3.113) = 0.321, omega_d = 6.273;
    // released from rest, the first zero crossing is at (pi - atan(sqrt(1-zeta^2)/zeta)) / omega_d
    // = (3.1416 - 1.2445) / 6.273 = 0.302 s (+-20 % for the sin and |p|p nonlinearities).
    sil::Plant p;
    sil::PlantInitialState s;
    s.pos_m = {-100.0, 0.0, 0.0};
    s.rpy_rad = {0.5, 0.0, 0.3};
    p.reset(s);
    double t_cross = -1.0;
    double peak_late = 0.0;
    for (int i = 0; i < 3000; ++i) {
        p.step(kDt, {0.0, 0.0, depth_hold(p.truth())});
        const double roll = p.truth().rpy_rad[0];
        if (t_cross < 0.0 && roll <= 0.0) {
            t_cross = p.truth().time_s;
        }
        if (p.truth().time_s > 20.0) {
            peak_late = std::fmax(peak_late, std::fabs(roll));
        }
    }
    ck_assert_double_ge(t_cross, 0.24);
    ck_assert_double_le(t_cross, 0.36);
    ck_assert_double_le(peak_late, 0.01);
}
END_TEST

START_TEST(test_pitch_restoring) {
    // Pitched 0.3 rad nose up at rest: the CB above the CG brings it back (and holds it level).
    sil::Plant p;
    sil::PlantInitialState s;
    s.pos_m = {-100.0, 0.0, 0.0};
    s.rpy_rad = {0.0, 0.3, 0.0};
    p.reset(s);
    double min_pitch = 1.0;
    for (int i = 0; i < 4000; ++i) {
        p.step(kDt, {0.0, 0.0, depth_hold(p.truth())});
        min_pitch = std::fmin(min_pitch, p.truth().rpy_rad[1]);
    }
    ck_assert_double_lt(min_pitch, 0.0);                         // it swung through level
    ck_assert_double_le(std::fabs(p.truth().rpy_rad[1]), 0.01);  // and settled there
}
END_TEST

// Runs at full thrust until steady, kicks the yaw (axis 5) or pitch (axis 4) rate, and returns
// the largest |rate| and |pitch| in the last 5 s of a 25 s run afterwards.
std::array<double, 2> after_kick(const sil::VehicleParams& vp, int axis, double kick_radps) {
    sil::Plant p(vp, sil::StationParams{});
    sil::PlantInitialState s;
    s.pos_m = {-500.0, 0.0, 0.0};
    s.nu_ground = {1.5, 0.0, 0.0, 0.0, 0.0, 0.0};
    p.reset(s);
    for (int i = 0; i < 2000; ++i) {
        p.step(kDt, {1.0, 1.0, depth_hold(p.truth())});
    }
    sil::PlantInitialState k;
    const sil::PlantTruth& t = p.truth();
    k.pos_m = t.pos_m;
    k.rpy_rad = t.rpy_rad;
    for (int j = 0; j < 6; ++j) {
        k.nu_ground[j] = t.nu_ground[j];
    }
    k.nu_ground[axis] += kick_radps;
    p.reset(k);
    std::array<double, 2> late{0.0, 0.0};
    for (int i = 0; i < 2500; ++i) {
        p.step(kDt, {1.0, 1.0, depth_hold(p.truth())});
        if (i >= 2000) {
            late[0] = std::fmax(late[0], std::fabs(p.truth().nu_ground[axis]));
            late[1] = std::fmax(late[1], std::fabs(p.truth().rpy_rad[1]));
        }
    }
    return late;
}

START_TEST(test_directional_stability) {
    // At 1.54 m/s the Munk moment's pitch stiffness (Z_wdot - X_udot) u^2 = 66.24 * 2.37 = 157 N m/rad
    // exceeds the restoring B BG = 20.6 N m/rad; the stern lift (1.25 x Munk) makes the hull
    // stable: a 0.3 rad/s kick in yaw or pitch dies out.
    const sil::VehicleParams vp = sil::sparus2_params();
    std::array<double, 2> yaw = after_kick(vp, 5, 0.3);
    ck_assert_double_le(yaw[0], 1e-3);
    std::array<double, 2> pitch = after_kick(vp, 4, 0.3);
    ck_assert_double_le(pitch[0], 1e-3);
    ck_assert_double_le(pitch[1], 5e-3);
    // Without the stern lift the same small kick makes the hull diverge in pitch.
    sil::VehicleParams bare = vp;
    bare.stern_lift_kgpm = 0.0;
    pitch = after_kick(bare, 4, 0.05);
    ck_assert_double_ge(pitch[1], 0.2);
}
END_TEST

START_TEST(test_frames_and_reset) {
    // Heading pi is reported as -pi ([-pi, pi)); nose = CG + 0.8 m along the heading.
    sil::Plant p;
    p.reset(-10.0, 2.0, 3.14159265358979323846, 0.0, 0.0);
    ck_assert_double_eq_tol(p.truth().rpy_rad[2], -3.14159265358979323846, 1e-12);
    p.reset(-10.0, 2.0, 0.5, 0.3, 0.0);
    const sil::PlantTruth& t = p.truth();
    ck_assert_double_eq_tol(t.nose_m[0], -10.0 + 0.8 * std::cos(0.5), 1e-12);
    ck_assert_double_eq_tol(t.nose_m[1], 2.0 + 0.8 * std::sin(0.5), 1e-12);
    ck_assert_double_eq_tol(t.nose_m[2], 0.0, 1e-12);
    // At rest over ground in a current (0.3, 0): through the water the vehicle moves at -c,
    // in the body frame (-0.3 cos 0.5, +0.3 sin 0.5).
    ck_assert_double_eq_tol(t.nu_water[0], -0.3 * std::cos(0.5), 1e-12);
    ck_assert_double_eq_tol(t.nu_water[1], 0.3 * std::sin(0.5), 1e-12);
    ck_assert_double_eq_tol(t.nu_ground[0], 0.0, 1e-12);
    ck_assert_double_eq(t.time_s, 0.0);
    // Turning: port forward, starboard back -> yaw rate to starboard (r > 0), heading grows.
    p.reset(-50.0, 0.0, 0.0, 0.0, 0.0);
    for (int i = 0; i < 200; ++i) {
        p.step(kDt, {0.5, -0.5, depth_hold(p.truth())});
    }
    ck_assert_double_gt(p.truth().nu_ground[5], 0.0);
    ck_assert_double_gt(p.truth().rpy_rad[2], 0.0);
    ck_assert_double_gt(p.truth().yaw_moment_nm, 0.0);
    ck_assert_double_eq_tol(p.truth().time_s, 2.0, 1e-9);
    ck_assert_int_eq(static_cast<int>(p.truth().step_count), 200);
}
END_TEST

// ---------------------------------------------------------------------------------- errors

START_TEST(test_bad_input) {
    sil::Plant p;
    ck_assert(throws<std::logic_error>([&] { p.step(kDt, {0.0, 0.0, 0.0}); }));
    p.reset(-10.0, 0.0, 0.0, 0.0, 0.0);
    ck_assert(throws<std::invalid_argument>([&] { p.step(0.0, {0.0, 0.0, 0.0}); }));
    ck_assert(throws<std::invalid_argument>([&] { p.step(0.06, {0.0, 0.0, 0.0}); }));
    ck_assert(throws<std::invalid_argument>([&] { p.step(std::nan(""), {0.0, 0.0, 0.0}); }));
    ck_assert(throws<std::invalid_argument>([&] { p.step(kDt, {0.0, std::nan(""), 0.0}); }));
    ck_assert(throws<std::invalid_argument>([&] { p.step(kDt, {0.0, 0.0, HUGE_VAL}); }));
    ck_assert(throws<std::invalid_argument>([&] { p.reset(std::nan(""), 0.0, 0.0, 0.0, 0.0); }));
    ck_assert(throws<std::invalid_argument>([&] { p.reset(0.0, 0.0, 0.0, HUGE_VAL, 0.0); }));
    // A rejected step leaves the state untouched.
    ck_assert_double_eq(p.truth().time_s, 0.0);
    sil::PlantOptions o;
    o.near_substeps = 0;
    ck_assert(throws<std::invalid_argument>([&] { sil::Plant q(sil::sparus2_params(), sil::StationParams{}, o); }));
    o = sil::PlantOptions{};
    o.max_contacts = 65;
    ck_assert(throws<std::invalid_argument>([&] { sil::Plant q(sil::sparus2_params(), sil::StationParams{}, o); }));
    sil::StationParams sp;
    sp.throat_radius_m = 0.6;
    ck_assert(throws<std::invalid_argument>([&] { sil::Plant q(sil::sparus2_params(), sp); }));
}
END_TEST

Suite* plant_suite() {
    Suite* s = suite_create("plant");
    TCase* tc = tcase_create("free_water");
    tcase_add_test(tc, test_steady_full_speed);
    tcase_add_test(tc, test_drift_with_current);
    tcase_add_test(tc, test_added_mass_from_rest);
    tcase_add_test(tc, test_roll_restoring);
    tcase_add_test(tc, test_pitch_restoring);
    tcase_add_test(tc, test_directional_stability);
    tcase_add_test(tc, test_frames_and_reset);
    suite_add_tcase(s, tc);
    tc = tcase_create("errors");
    tcase_add_test(tc, test_bad_input);
    suite_add_tcase(s, tc);
    return s;
}

}  // namespace

int main() {
    SRunner* sr = srunner_create(plant_suite());
    srunner_run_all(sr, CK_NORMAL);
    const int failed = srunner_ntests_failed(sr);
    srunner_free(sr);
    return failed == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
