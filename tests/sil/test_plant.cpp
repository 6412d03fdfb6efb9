// Check suite of the plant (sil/plant.hpp): steady speed, drift with the current, added mass in
// the acceleration from rest, restoring moments, collisions with the funnel (rim hit, straight
// entry, resting in the tube), long-run stability, determinism and input checks.
// Golden values are derived by hand in the comments from docs/parameters.md.
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <random>
#include <stdexcept>
#include <thread>
#include <vector>

#include "sil/plant/plant.hpp"
#include "throws.hpp"

// check.h last: it defines a macro named fail that clashes with std::basic_ios::fail.
#include <check.h>

#include "alloc_counter.hpp"  // g_alloc_count

namespace {

constexpr double kDt = 0.01;
constexpr double kPi = 3.14159265358979323846;
constexpr double kHullR = 0.115;
constexpr double kHalfSegment = 0.8 - kHullR;  // capsule axis segment half-length [m]

// Heave setpoint holding z = 0: feed-forward for the 5.5 N of net buoyancy
// (n = sqrt(5.5 / (rho D^4 kT)) = sqrt(5.5 / (0.041984 * 0.537)) = 15.62 rev/s -> 15.62 / 66.67
// = 0.2343), plus a PD term on depth (z down: above the target -> more downward thrust).
double depth_hold(const sil::PlantTruth& t) {
    const double s = 0.2343 - 2.0 * t.pos_m[2] - 2.0 * t.nu_ground[2];
    return s > 1.0 ? 1.0 : (s < -1.0 ? -1.0 : s);
}

// The funnel wall's cross-section in the (x, r) half-plane for the default station, written out
// from the stated geometry (mouth r 0.50 at x -0.70, throat r 0.16 at 0, tube to 1.60, end plate,
// wall 0.03 m): independent of sil::station_profile.
const double kWall[][2] = {{-0.70, 0.50}, {0.0, 0.16},  {1.60, 0.16}, {1.60, 0.0},
                           {1.63, 0.0},   {1.63, 0.19}, {0.0, 0.19},  {-0.70, 0.53}};
constexpr int kWallN = 8;

// Signed distance from (x, r) to the wall cross-section: negative inside the solid.
double wall_distance(double x, double r) {
    double dmin = 1e300;
    bool inside = false;
    for (int i = 0; i < kWallN; ++i) {
        const double* a = kWall[i];
        const double* b = kWall[(i + 1) % kWallN];
        const double ex = b[0] - a[0], er = b[1] - a[1];
        double t = ((x - a[0]) * ex + (r - a[1]) * er) / (ex * ex + er * er);
        t = t < 0.0 ? 0.0 : (t > 1.0 ? 1.0 : t);
        const double dx = x - (a[0] + t * ex), dr = r - (a[1] + t * er);
        dmin = std::fmin(dmin, std::sqrt(dx * dx + dr * dr));
        if ((a[1] > r) != (b[1] > r)) {
            const double xc = a[0] + (r - a[1]) / (b[1] - a[1]) * ex;
            if (x < xc) {
                inside = !inside;
            }
        }
    }
    return inside ? -dmin : dmin;
}

// Smallest distance of the hull's axis segment (17 samples) to the wall minus the hull radius:
// below zero means the hull overlaps the wall by that much.
double hull_clearance(const sil::PlantTruth& t) {
    double ax[3];
    for (int i = 0; i < 3; ++i) {
        ax[i] = (t.nose_m[i] - t.pos_m[i]) / 0.8;
    }
    double c = 1e300;
    for (int k = -8; k <= 8; ++k) {
        const double s = kHalfSegment * k / 8.0;
        const double x = t.pos_m[0] + s * ax[0];
        const double y = t.pos_m[1] + s * ax[1];
        const double z = t.pos_m[2] + s * ax[2];
        c = std::fmin(c, wall_distance(x, std::sqrt(y * y + z * z)) - kHullR);
    }
    return c;
}

double ground_speed(const sil::PlantTruth& t) {
    return std::sqrt(t.nu_ground[0] * t.nu_ground[0] + t.nu_ground[1] * t.nu_ground[1] +
                     t.nu_ground[2] * t.nu_ground[2]);
}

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

// ---------------------------------------------------------------------------------- station

START_TEST(test_rim_hit) {
    // Aimed at the rim: 4 m out, 0.45 m off the axis (hull spans y 0.335..0.565, rim r = 0.50),
    // full thrust. The hull hits the funnel, loses speed, and never overlaps a wall.
    sil::Plant p;
    p.reset(-4.0, 0.45, 0.0, 0.0, 0.0);
    double speed_before = 0.0;
    double first_contact_t = -1.0;
    double min_speed_after = 1e9;
    double worst_clearance = 1e9;
    int contact_steps = 0;
    double peak_force = 0.0;
    for (int i = 0; i < 1000; ++i) {
        p.step(kDt, {1.0, 1.0, depth_hold(p.truth())});
        const sil::PlantTruth& t = p.truth();
        worst_clearance = std::fmin(worst_clearance, hull_clearance(t));
        if (t.contact_count > 0) {
            ++contact_steps;
            peak_force = std::fmax(peak_force, t.contact_force_n);
            if (first_contact_t < 0.0) {
                first_contact_t = t.time_s;
            }
        }
        if (first_contact_t < 0.0) {
            speed_before = ground_speed(t);
        } else if (t.time_s <= first_contact_t + 1.0) {
            min_speed_after = std::fmin(min_speed_after, ground_speed(t));
        }
    }
    ck_assert_double_gt(first_contact_t, 0.0);
    ck_assert_int_gt(contact_steps, 0);
    ck_assert_double_gt(peak_force, 10.0);
    ck_assert_double_gt(speed_before, 1.4);
    ck_assert_double_lt(min_speed_after, 0.7 * speed_before);
    ck_assert_double_ge(worst_clearance, -0.02);  // 2 cm: contact softness plus 48-facet chords
}
END_TEST

// World-frame velocity over ground from the truth (body velocity and roll, pitch, heading).
std::array<double, 3> world_velocity(const sil::PlantTruth& t) {
    const double cr = std::cos(t.rpy_rad[0]), sr = std::sin(t.rpy_rad[0]);
    const double cp = std::cos(t.rpy_rad[1]), sp = std::sin(t.rpy_rad[1]);
    const double cy = std::cos(t.rpy_rad[2]), sy = std::sin(t.rpy_rad[2]);
    const double* v = t.nu_ground.data();
    return {cy * cp * v[0] + (cy * sp * sr - sy * cr) * v[1] + (cy * sp * cr + sy * sr) * v[2],
            sy * cp * v[0] + (sy * sp * sr + cy * cr) * v[1] + (sy * sp * cr - cy * sr) * v[2],
            -sp * v[0] + cp * sr * v[1] + cp * cr * v[2]};
}

START_TEST(test_contact_sees_added_mass) {
    // The contact solver must see M_RB + M_A. A frictionless, non-bouncing flat face (the rim
    // annulus of a station with a 0.30 m wall: x = -0.70, r 0.50..0.80, normal -x) is hit by the
    // nose cap of a hull on heading psi = 60 deg drifting at 0.3 m/s along +x, thrusters off. The
    // impulse J on the hull is along -x: in the body frame J_b = J (-cos psi, sin psi, 0), at the
    // cap's point furthest along +x, r_b = (L/2 - r + r cos psi, -r sin psi, 0) = (0.7425, -0.0996, 0).
    // Momentum balance about the CG, body frame (diagonal mass matrix):
    //   du = -J cos psi / (m + X_udot),  dv = J sin psi / (m + Y_vdot),
    //   dr = (r_b x J_b)_z / (Izz + N_rdot) = (r_x sin psi + r_y cos psi) J / (Izz + N_rdot)
    //      = (0.7425 * 0.8660 - 0.0996 * 0.5) J / (Izz + N_rdot) = 0.5932 J / (Izz + N_rdot).
    // Ratios, independent of J (so of the contact's softness and duration):
    //   dv / du = -tan psi (m + X_udot) / (m + Y_vdot) = -1.7321 * 53.902 / 120.138 = -0.7771
    //   dr / du = -0.5932 (m + X_udot) / ((Izz + N_rdot) cos psi) = -0.5932 * 53.902 / (20.636 * 0.5) = -3.099
    // (with the rigid body alone: -1.732 and -0.5932 * 52 / (6.1 * 0.5) = -10.11). The contact's
    // effect is the difference from a twin plant without collisions (one sub-step per step in both,
    // so they integrate alike away from the contact) after the first step in contact, which holds
    // about 99 % of the impulse (bounce 0); over later steps the twins' damping differs (dr decays).
    const sil::VehicleParams vp = sil::sparus2_params();
    sil::StationParams sp;
    sp.wall_thickness_m = 0.30;
    sp.friction_mu = 0.0;
    sp.bounce = 0.0;
    sil::PlantOptions on;
    on.near_substeps = 1;
    sil::PlantOptions off = on;
    off.collisions = false;
    sil::Plant hit(vp, sp, on);
    sil::Plant free_run(vp, sp, off);
    const double psi = 60.0 * kPi / 180.0;
    const double r = vp.hull_radius_m, h = 0.5 * vp.length_m - r;
    // Cap's +x point 2 cm before the face, at y = 0.65 (mid-annulus), z = 0.
    sil::PlantInitialState st;
    st.pos_m = {-0.72 - r - h * std::cos(psi), 0.65 - h * std::sin(psi), 0.0};
    st.rpy_rad = {0.0, 0.0, psi};
    st.nu_ground = {0.3 * std::cos(psi), -0.3 * std::sin(psi), 0.0, 0.0, 0.0, 0.0};
    hit.reset(st);
    free_run.reset(st);
    int contact_steps = 0;
    std::array<double, 3> impulse{0.0, 0.0, 0.0};
    for (int i = 0; i < 300 && contact_steps < 1; ++i) {
        hit.step(kDt, {0.0, 0.0, 0.0});
        free_run.step(kDt, {0.0, 0.0, 0.0});
        if (hit.truth().contact_count > 0 || contact_steps > 0) {
            ++contact_steps;
            for (int k = 0; k < 3; ++k) {
                impulse[k] += hit.truth().contact_force_d_n[k] * kDt;
            }
        }
    }
    ck_assert_int_eq(contact_steps, 1);
    const std::array<double, 3> va = world_velocity(hit.truth()), vb = world_velocity(free_run.truth());
    // The velocity change in the body frame of the heading at contact (it turns by 0.2 deg here).
    const double dvx = va[0] - vb[0], dvy = va[1] - vb[1];
    const double du = std::cos(psi) * dvx + std::sin(psi) * dvy;
    const double dv = -std::sin(psi) * dvx + std::cos(psi) * dvy;
    const double dr = hit.truth().nu_ground[5] - free_run.truth().nu_ground[5];
    const double mx = vp.mass_kg + vp.added_mass[0], my = vp.mass_kg + vp.added_mass[1];
    const double izz = vp.inertia_kgm2[2] + vp.added_mass[5];
    const double rx = h + r * std::cos(psi), ry = -r * std::sin(psi);
    const double want_vu = -std::tan(psi) * mx / my;
    const double want_ru = -(rx * std::sin(psi) + ry * std::cos(psi)) * mx / (izz * std::cos(psi));
    ck_assert_double_eq_tol(want_vu, -0.7771, 5e-4);
    ck_assert_double_eq_tol(want_ru, -3.099, 2e-3);
    ck_assert_double_eq_tol(dv / du, want_vu, 0.01 * std::fabs(want_vu));
    ck_assert_double_eq_tol(dr / du, want_ru, 0.01 * std::fabs(want_ru));
    ck_assert_double_lt(du, -0.05);  // a real knock (about -0.09 m/s)
    // The reported contact impulse: along the face normal, and it explains du.
    ck_assert_double_lt(impulse[0], 0.0);
    ck_assert_double_le(std::fabs(impulse[1]), 0.01 * std::fabs(impulse[0]));
    ck_assert_double_eq_tol(du, impulse[0] * std::cos(psi) / mx, 0.01 * std::fabs(du));
}
END_TEST

START_TEST(test_straight_entry_rests_in_tube) {
    // Down the axis at 0.6 setpoint for 9 s, then thrusters off (heave too) for 6 s. The hull slides
    // in, stops at the end plate, and rests floating against the tube's top: CG z = -(0.16 - 0.115)
    // = -0.045 m, the contact carrying the 5.5 N of net buoyancy.
    sil::Plant p;
    p.reset(-4.0, 0.0, 0.0, 0.0, 0.0);
    double worst_clearance = 1e9;
    for (int i = 0; i < 1500; ++i) {
        const bool driving = i < 900;
        const double s = driving ? 0.6 : 0.0;
        p.step(kDt, {s, s, driving ? depth_hold(p.truth()) : 0.0});
        worst_clearance = std::fmin(worst_clearance, hull_clearance(p.truth()));
    }
    const sil::PlantTruth& t = p.truth();
    ck_assert_double_ge(worst_clearance, -0.02);
    ck_assert_double_ge(t.pos_m[0], 0.6);  // CG inside the tube (tube x 0..1.6, hull half-length 0.8)
    ck_assert_double_le(t.nose_m[0], 1.62);
    ck_assert_double_le(std::hypot(t.pos_m[1], t.pos_m[2]), 0.16 - kHullR + 0.01);
    ck_assert_double_eq_tol(t.pos_m[2], -0.045, 0.01);
    ck_assert_double_le(ground_speed(t), 0.01);
    ck_assert_int_gt(t.contact_count, 0);
    ck_assert_double_eq_tol(t.contact_force_n, 5.5, 1.0);
    ck_assert(t.near_station);
}
END_TEST

START_TEST(test_far_steps_skip_collision) {
    sil::Plant p;
    p.reset(-50.0, 0.0, 0.0, 0.0, 0.0);
    p.step(kDt, {1.0, 1.0, 0.0});
    ck_assert(!p.truth().near_station);
    ck_assert_int_eq(p.truth().contact_count, 0);
    ck_assert_double_eq(p.truth().contact_force_n, 0.0);
    p.reset(-1.5, 0.0, 0.0, 0.0, 0.0);
    p.step(kDt, {0.0, 0.0, 0.0});
    ck_assert(p.truth().near_station);
}
END_TEST

// ----------------------------------------------------------------------- robustness, determinism

double uniform_pm1(std::mt19937_64& g) { return 2.0 * static_cast<double>(g() >> 11) * 0x1.0p-53 - 1.0; }

START_TEST(test_long_random_run_stable) {
    // 2000 s of random setpoints (held 2 s each) far from the station, then 60 s next to it.
    std::mt19937_64 g(20261212u);
    sil::Plant p;
    p.reset(-1000.0, 0.0, 0.0, 0.2, -0.3);
    std::array<double, 3> sp{0.0, 0.0, 0.0};
    double max_speed = 0.0, max_rate = 0.0;
    for (int i = 0; i < 200000; ++i) {
        if (i % 200 == 0) {
            sp = {uniform_pm1(g), uniform_pm1(g), uniform_pm1(g)};
        }
        p.step(kDt, sp);  // throws std::runtime_error on a non-finite state
        const sil::PlantTruth& t = p.truth();
        max_speed = std::fmax(max_speed, ground_speed(t));
        max_rate = std::fmax(max_rate, std::sqrt(t.nu_ground[3] * t.nu_ground[3] + t.nu_ground[4] * t.nu_ground[4] +
                                                 t.nu_ground[5] * t.nu_ground[5]));
    }
    ck_assert_double_le(max_speed, 3.0);
    ck_assert_double_le(max_rate, 5.0);
    p.reset(-2.5, 0.1, 0.0, 0.1, 0.1);
    double worst_clearance = 1e9;
    for (int i = 0; i < 6000; ++i) {
        if (i % 100 == 0) {
            sp = {0.5 + 0.5 * uniform_pm1(g), 0.5 + 0.5 * uniform_pm1(g), 0.0};
        }
        sp[2] = depth_hold(p.truth());
        p.step(kDt, sp);
        worst_clearance = std::fmin(worst_clearance, hull_clearance(p.truth()));
    }
    ck_assert_double_ge(worst_clearance, -0.02);
}
END_TEST

std::vector<double> record_run() {
    sil::Plant p;
    p.reset(-4.0, 0.3, 0.1, 0.2, -0.1);
    std::vector<double> out;
    for (int i = 0; i < 1000; ++i) {
        p.step(kDt, {0.9, 0.8, depth_hold(p.truth())});
        const sil::PlantTruth& t = p.truth();
        out.push_back(t.time_s);
        out.insert(out.end(), t.pos_m.begin(), t.pos_m.end());
        out.insert(out.end(), t.rpy_rad.begin(), t.rpy_rad.end());
        out.insert(out.end(), t.nu_ground.begin(), t.nu_ground.end());
        out.insert(out.end(), t.nu_water.begin(), t.nu_water.end());
        out.insert(out.end(), t.nose_m.begin(), t.nose_m.end());
        out.insert(out.end(), t.rotor_rps.begin(), t.rotor_rps.end());
        out.insert(out.end(), t.thrust_n.begin(), t.thrust_n.end());
        out.push_back(t.contact_count);
        out.push_back(t.contact_force_n);
    }
    return out;
}

START_TEST(test_determinism) {
    // The same run twice in this thread and once in another thread: bit-identical truth,
    // including the steps in contact with the funnel.
    const std::vector<double> a = record_run();
    const std::vector<double> b = record_run();
    std::vector<double> c;
    std::thread th([&c] { c = record_run(); });
    th.join();
    ck_assert_uint_eq(a.size(), b.size());
    ck_assert_uint_eq(a.size(), c.size());
    ck_assert_int_eq(std::memcmp(a.data(), b.data(), a.size() * sizeof(double)), 0);
    ck_assert_int_eq(std::memcmp(a.data(), c.data(), a.size() * sizeof(double)), 0);
    // 30 values per step (time 1, pos 3, rpy 3, nu 6 + 6, nose 3, rotors 3, thrust 3, then the
    // contact count at offset 28 and the force at 29).
    ck_assert_uint_eq(a.size(), 1000u * 30u);
    double contacts = 0.0;
    for (size_t i = 0; i < a.size(); i += 30) {
        contacts += a[i + 28];
    }
    ck_assert_double_gt(contacts, 0.0);  // the recorded run did touch the station
}
END_TEST

START_TEST(test_no_heap_per_step) {
    // Far from the station: no allocation at all. Near it: ODE grows its step arena and contact
    // joint group during the first contacts of a Plant's life; the same run again after a reset
    // allocates nothing.
    sil::Plant p;
    p.reset(-300.0, 0.0, 0.0, 0.1, 0.0);
    p.step(kDt, {0.5, 0.5, 0.2});
    long before = g_alloc_count;
    for (int i = 0; i < 10000; ++i) {
        p.step(kDt, {0.5, 0.5, 0.2});
    }
    ck_assert_int_eq(g_alloc_count - before, 0);
    int contacts = 0;
    for (int pass = 0; pass < 2; ++pass) {
        p.reset(-4.0, 0.3, 0.0, 0.0, 0.0);
        before = g_alloc_count;
        for (int i = 0; i < 1500; ++i) {
            p.step(kDt, {0.8, 0.8, depth_hold(p.truth())});
            contacts += p.truth().contact_count > 0 ? 1 : 0;
        }
    }
    ck_assert_int_eq(g_alloc_count - before, 0);
    ck_assert_int_gt(contacts, 100);  // the run did spend time in contact
}
END_TEST

// ------------------------------------------------------------------- the joint-free body step

using sil_test::throws;

// A body in its own world, as the plant sets it up (gravity off, gyroscopic term off).
struct OdeBody {
    dWorldID world = dWorldCreate();
    dBodyID body = dBodyCreate(world);
    OdeBody(const dMass& m, std::mt19937_64& g) {
        dWorldSetGravity(world, 0.0, 0.0, 0.0);
        dBodySetMass(body, &m);
        dBodySetGyroscopicMode(body, 0);
        dBodySetAutoDisableFlag(body, 0);
        dQuaternion q = {uniform_pm1(g), uniform_pm1(g), uniform_pm1(g), uniform_pm1(g)};
        dBodySetQuaternion(body, q);
        dBodySetPosition(body, 300.0 * uniform_pm1(g), 10.0 * uniform_pm1(g), uniform_pm1(g));
        dBodySetLinearVel(body, uniform_pm1(g), uniform_pm1(g), 0.1 * uniform_pm1(g));
        dBodySetAngularVel(body, uniform_pm1(g), 0.5 * uniform_pm1(g), 0.2 * uniform_pm1(g));
    }
    ~OdeBody() { dWorldDestroy(world); }
    // Position, quaternion, rotation (3x4), velocities: the whole integrated state.
    std::vector<double> state() const {
        std::vector<double> v;
        v.insert(v.end(), dBodyGetPosition(body), dBodyGetPosition(body) + 3);
        v.insert(v.end(), dBodyGetQuaternion(body), dBodyGetQuaternion(body) + 4);
        v.insert(v.end(), dBodyGetRotation(body), dBodyGetRotation(body) + 12);
        v.insert(v.end(), dBodyGetLinearVel(body), dBodyGetLinearVel(body) + 3);
        v.insert(v.end(), dBodyGetAngularVel(body), dBodyGetAngularVel(body) + 3);
        v.insert(v.end(), dBodyGetForce(body), dBodyGetForce(body) + 3);
        v.insert(v.end(), dBodyGetTorque(body), dBodyGetTorque(body) + 3);
        return v;
    }
};

START_TEST(test_free_step_matches_ode) {
    // The plant's joint-free step against dWorldQuickStep and dWorldStep on twin bodies: random
    // states, forces, torques and step sizes, the vehicle's diagonal inertia and a full one, and
    // forces already in the accumulators; every state value must be the same bits after every step.
    sil::ode_thread_init();
    std::mt19937_64 g(7u);
    const sil::VehicleParams vp = sil::sparus2_params();
    for (int variant = 0; variant < 4; ++variant) {
        dMass m;
        dMassSetZero(&m);
        if (variant % 2 == 0) {
            dMassSetParameters(&m, vp.mass_kg, 0.0, 0.0, 0.0, vp.inertia_kgm2[0], vp.inertia_kgm2[1],
                               vp.inertia_kgm2[2], 0.0, 0.0, 0.0);
        } else {
            dMassSetParameters(&m, 37.3, 0.0, 0.0, 0.0, 2.1, 5.7, 6.3, 0.31, -0.22, 0.17);
        }
        const bool use_step = variant >= 2;
        OdeBody mine(m, g);
        OdeBody ode(m, g);
        // Same start state for both (the second constructor drew other numbers).
        dBodySetPosition(ode.body, dBodyGetPosition(mine.body)[0], dBodyGetPosition(mine.body)[1],
                         dBodyGetPosition(mine.body)[2]);
        dBodySetQuaternion(ode.body, dBodyGetQuaternion(mine.body));
        dBodySetLinearVel(ode.body, dBodyGetLinearVel(mine.body)[0], dBodyGetLinearVel(mine.body)[1],
                          dBodyGetLinearVel(mine.body)[2]);
        dBodySetAngularVel(ode.body, dBodyGetAngularVel(mine.body)[0], dBodyGetAngularVel(mine.body)[1],
                           dBodyGetAngularVel(mine.body)[2]);
        ck_assert(mine.state() == ode.state());
        const sil::FreeBodyStepper stepper(mine.body);
        for (int i = 0; i < 3000; ++i) {
            const double h = (i % 3 == 0) ? 0.01 : (i % 3 == 1 ? 0.005 : 0.001 * (1.0 + 0.5 * uniform_pm1(g)));
            const double f[3] = {200.0 * uniform_pm1(g), 200.0 * uniform_pm1(g), 50.0 * uniform_pm1(g)};
            const double t[3] = {5.0 * uniform_pm1(g), 20.0 * uniform_pm1(g), 20.0 * uniform_pm1(g)};
            if (i % 7 == 0) {  // something already in the accumulators
                const double fa = 3.0 * uniform_pm1(g), ta = uniform_pm1(g);
                dBodyAddForce(mine.body, fa, 0.0, -fa);
                dBodyAddForce(ode.body, fa, 0.0, -fa);
                dBodyAddTorque(mine.body, 0.0, ta, 0.0);
                dBodyAddTorque(ode.body, 0.0, ta, 0.0);
            }
            stepper.step(h, f, t);
            dBodyAddForce(ode.body, f[0], f[1], f[2]);
            dBodyAddTorque(ode.body, t[0], t[1], t[2]);
            if (use_step) {
                dWorldStep(ode.world, h);
            } else {
                dWorldQuickStep(ode.world, h);
            }
            const std::vector<double> a = mine.state(), b = ode.state();
            ck_assert_msg(std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0,
                          "variant %d: the states differ after step %d", variant, i);
        }
        // The run moved and turned the body (the comparison was not of a body at rest).
        ck_assert_double_gt(std::fabs(dBodyGetQuaternion(mine.body)[0] - 0.5), 0.0);
    }
}
END_TEST

START_TEST(test_free_step_refuses_other_modes) {
    sil::ode_thread_init();
    std::mt19937_64 g(8u);
    dMass m;
    dMassSetSphereTotal(&m, 10.0, 0.2);
    {
        OdeBody b(m, g);
        dBodySetGyroscopicMode(b.body, 1);
        ck_assert(throws<std::logic_error>([&] { sil::FreeBodyStepper s(b.body); }));
    }
    {
        OdeBody b(m, g);
        dBodySetLinearDamping(b.body, 0.01);
        ck_assert(throws<std::logic_error>([&] { sil::FreeBodyStepper s(b.body); }));
    }
    {
        OdeBody b(m, g);
        dBodySetMaxAngularSpeed(b.body, 10.0);
        ck_assert(throws<std::logic_error>([&] { sil::FreeBodyStepper s(b.body); }));
    }
    {
        OdeBody b(m, g);
        dWorldSetGravity(b.world, 0.0, 0.0, 9.81);
        ck_assert(throws<std::logic_error>([&] { sil::FreeBodyStepper s(b.body); }));
    }
    {
        OdeBody b(m, g);
        dBodySetFiniteRotationMode(b.body, 1);
        ck_assert(throws<std::logic_error>([&] { sil::FreeBodyStepper s(b.body); }));
    }
    {
        // A joint attached after construction: step refuses.
        OdeBody b(m, g);
        const sil::FreeBodyStepper s(b.body);
        const double zero[3] = {0.0, 0.0, 0.0};
        s.step(0.01, zero, zero);
        dJointID j = dJointCreateBall(b.world, nullptr);
        dJointAttach(j, b.body, nullptr);
        ck_assert(throws<std::logic_error>([&] { s.step(0.01, zero, zero); }));
    }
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
    tc = tcase_create("station");
    tcase_add_test(tc, test_rim_hit);
    tcase_add_test(tc, test_contact_sees_added_mass);
    tcase_add_test(tc, test_straight_entry_rests_in_tube);
    tcase_add_test(tc, test_far_steps_skip_collision);
    suite_add_tcase(s, tc);
    tc = tcase_create("robustness");
    tcase_set_timeout(tc, 120);
    tcase_add_test(tc, test_long_random_run_stable);
    tcase_add_test(tc, test_determinism);
    tcase_add_test(tc, test_no_heap_per_step);
    suite_add_tcase(s, tc);
    tc = tcase_create("free_body_step");
    tcase_add_test(tc, test_free_step_matches_ode);
    tcase_add_test(tc, test_free_step_refuses_other_modes);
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
