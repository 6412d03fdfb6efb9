// Check suite of the Fossen-form hydrodynamics (sil/hydrodynamics.hpp) and the vehicle
// parameters (sil/vehicle_params.hpp). Golden values by hand (arithmetic in the comments) from
// the parameter values of docs/parameters.md:
//   m = 52 kg, B - W = 5.5 N, W = 52 * 9.81 = 510.12 N, B = 515.62 N, BG = 0.04 m,
//   rho = 1025, r = 0.115 m, L = 1.6 m, Cd = 1.2, linear damping (5, 10, 10, 2, 5, 5).
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>

#include "sil/plant/hydrodynamics.hpp"
#include "sil/plant/vehicle_params.hpp"

// check.h last: it defines a macro named fail that clashes with std::basic_ios::fail.
#include <check.h>

namespace {

using sil::Vector6d;

START_TEST(test_lamb_k1) {
    // Sphere limit: k1 -> 0.5.
    ck_assert_double_eq_tol(sil::lamb_k1_prolate_spheroid(1.0, 0.999), 0.5, 2e-3);
    // a/b = 0.8/0.115 = 6.9565: e^2 = 1 - 1/48.393 = 0.979336, e = 0.989614,
    // alpha0 = 2 (1 - e^2)/e^3 (0.5 ln((1+e)/(1-e)) - e) = 0.042645 * (2.62766 - 0.989614) = 0.069853,
    // k1 = alpha0 / (2 - alpha0) = 0.03619.
    ck_assert_double_eq_tol(sil::lamb_k1_prolate_spheroid(0.8, 0.115), 0.03619, 5e-5);
}
END_TEST

START_TEST(test_added_mass_values) {
    const sil::VehicleParams p = sil::sparus2_params();
    // displaced mass = B / g = 515.62 / 9.81 = 52.5607 kg; X_udot = 0.03619 * 52.5607 = 1.902 kg
    ck_assert_double_eq_tol(p.added_mass[0], 1.902, 2e-3);
    // rho pi r^2 L = 1025 * 3.14159 * 0.013225 * 1.6 = 68.138 kg
    ck_assert_double_eq_tol(p.added_mass[1], 68.138, 1e-2);
    ck_assert_double_eq_tol(p.added_mass[2], 68.138, 1e-2);
    // * L^2 / 12 = 68.138 * 2.56 / 12 = 14.536 kg m^2
    ck_assert_double_eq_tol(p.added_mass[4], 14.536, 1e-2);
    ck_assert_double_eq_tol(p.added_mass[5], 14.536, 1e-2);
}
END_TEST

START_TEST(test_surge_drag_calibration) {
    // Steady state at U = 1.54 m/s, both surge rotors at n = 66.6667 rev/s, inflow U:
    // per thruster rho D^3 kT n (D n - U) = 0.5248 * 0.698 * 66.6667 * (5.333333 - 1.54)
    //   = 24.42069 * 3.793333 = 92.6358 N; two: 185.2716 N.
    // X_|u|u = (185.2716 - X_u U) / U^2 = (185.2716 - 7.7) / 2.3716 = 74.874 N s^2/m^2.
    const sil::VehicleParams p = sil::sparus2_params();
    ck_assert_double_eq_tol(p.surge_quadratic_damping, 74.874, 2e-3);
    ck_assert_double_eq_tol(sil::calibrate_surge_drag(p), 74.874, 2e-3);
    // A target the thrusters cannot reach against the linear damping alone is refused.
    sil::VehicleParams q = p;
    q.max_surge_speed_mps = 5.2;  // D n = 5.33 m/s: inflow almost cancels the thrust
    bool thrown = false;
    try {
        sil::calibrate_surge_drag(q);
    } catch (const std::invalid_argument&) {
        thrown = true;
    }
    ck_assert(thrown);
}
END_TEST

START_TEST(test_rest_restoring) {
    // Level, at rest: only W - B = -5.5 N along body z (up), no moment.
    const sil::Hydrodynamics h(sil::sparus2_params());
    const Vector6d f = h.wrench(Vector6d::Zero(), Eigen::Matrix3d::Identity());
    ck_assert_double_eq_tol(f[2], -5.5, 1e-9);
    ck_assert_double_eq_tol(f[0], 0.0, 1e-12);
    ck_assert_double_eq_tol(f[1], 0.0, 1e-12);
    ck_assert_double_eq_tol(f.tail<3>().norm(), 0.0, 1e-12);
}
END_TEST

START_TEST(test_roll_pitch_restoring) {
    // Rolled by phi = 0.3 rad: K = -BG B sin(phi) = -0.04 * 515.62 * 0.295520 = -6.0951 N m.
    const sil::Hydrodynamics h(sil::sparus2_params());
    const double phi = 0.3;
    Eigen::Matrix3d rx;
    rx << 1, 0, 0, 0, std::cos(phi), -std::sin(phi), 0, std::sin(phi), std::cos(phi);
    Vector6d f = h.wrench(Vector6d::Zero(), rx);
    ck_assert_double_eq_tol(f[3], -6.0951, 1e-3);
    ck_assert_double_eq_tol(f[4], 0.0, 1e-12);
    // Pitched by theta = 0.3 rad (nose up): M = -BG B sin(theta) = -6.0951 N m.
    Eigen::Matrix3d ry;
    ry << std::cos(phi), 0, std::sin(phi), 0, 1, 0, -std::sin(phi), 0, std::cos(phi);
    f = h.wrench(Vector6d::Zero(), ry);
    ck_assert_double_eq_tol(f[4], -6.0951, 1e-3);
    ck_assert_double_eq_tol(f[3], 0.0, 1e-12);
}
END_TEST

START_TEST(test_surge_damping) {
    // u = 1 m/s: X = -(5 + 74.874 * 1) * 1 = -79.874 N.
    const sil::Hydrodynamics h(sil::sparus2_params());
    Vector6d nu = Vector6d::Zero();
    nu[0] = 1.0;
    const Vector6d f = h.wrench(nu, Eigen::Matrix3d::Identity());
    ck_assert_double_eq_tol(f[0], -79.874, 3e-3);
    ck_assert_double_eq_tol(f[1], 0.0, 1e-12);
    ck_assert_double_eq_tol(f[5], 0.0, 1e-12);
}
END_TEST

START_TEST(test_crossflow_sway_and_yaw) {
    const sil::Hydrodynamics h(sil::sparus2_params());
    // Pure sway v = 0.5 m/s: Y = -Y_v v - 0.5 rho Cd D L v|v| = -5 - 0.5*1025*1.2*0.23*1.6*0.25
    //   = -5 - 226.32 * 0.25 = -61.58 N; symmetric hull: no yaw moment.
    Vector6d nu = Vector6d::Zero();
    nu[1] = 0.5;
    Vector6d f = h.wrench(nu, Eigen::Matrix3d::Identity());
    ck_assert_double_eq_tol(f[1], -61.58, 1e-2);
    ck_assert_double_eq_tol(f[5], 0.0, 1e-9);
    // Pure yaw r = 1 rad/s: N = -N_r r - 0.5 rho Cd D r|r| int_{-L/2}^{L/2} |x|^3 dx
    //   = -5 - 141.45 * (2 * 0.8^4 / 4 = 0.2048) = -5 - 28.97 = -33.97 N m (strips: within 1 %).
    nu = Vector6d::Zero();
    nu[5] = 1.0;
    f = h.wrench(nu, Eigen::Matrix3d::Identity());
    ck_assert_double_eq_tol(f[5], -33.97, 0.34);
    ck_assert_double_eq_tol(f[1], 0.0, 1e-9);
}
END_TEST

START_TEST(test_munk_moment_and_stern_lift) {
    // u = 1, v = 0.1 m/s (no rotation). Munk moment of the added mass: (X_udot - Y_vdot) u v
    // = (1.902 - 68.138) * 0.1 = -6.6236 N m (turns the nose away from the flow). Stern lift
    // k = 1.25 (Y_vdot - X_udot) / 0.573 acting at x_s = -0.573: N = x_s (-k u v) = 1.25 * 6.6236
    // = +8.2795 N m. Cross-flow drag: symmetric, no moment. Net +1.6559 N m: statically stable.
    const sil::Hydrodynamics h(sil::sparus2_params());
    Vector6d nu = Vector6d::Zero();
    nu[0] = 1.0;
    nu[1] = 0.1;
    const Vector6d f = h.wrench(nu, Eigen::Matrix3d::Identity());
    ck_assert_double_eq_tol(f[5], 1.6559, 2e-3);
    // Pitch plane, w = 0.1: Munk (Z_wdot - X_udot) u w = +6.6236 (nose up, away from the flow),
    // stern lift -x_s k u w... = -8.2795: net -1.6559 N m (nose down, into the flow).
    nu[1] = 0.0;
    nu[2] = 0.1;
    const Vector6d g = h.wrench(nu, Eigen::Matrix3d::Identity());
    ck_assert_double_eq_tol(g[4], -1.6559, 2e-3);
}
END_TEST

START_TEST(test_added_mass_acts_as_inertia) {
    const sil::Hydrodynamics h(sil::sparus2_params());
    // From rest, level, surge force 100 N: a = 100 / (52 + 1.902) = 1.85521 m/s^2.
    Vector6d tau = Vector6d::Zero();
    tau[0] = 100.0;
    Vector6d a = h.relative_acceleration(Vector6d::Zero(), Eigen::Matrix3d::Identity(), tau);
    ck_assert_double_eq_tol(a[0], 1.85521, 1e-4);
    // Heave force 100 N (+ W - B = -5.5): a = 94.5 / (52 + 68.138) = 0.786596 m/s^2.
    tau = Vector6d::Zero();
    tau[2] = 100.0;
    a = h.relative_acceleration(Vector6d::Zero(), Eigen::Matrix3d::Identity(), tau);
    ck_assert_double_eq_tol(a[2], 0.786596, 1e-4);
    // Yaw moment 10 N m: r_dot = 10 / (6.1 + 14.536) = 0.48459 rad/s^2.
    tau = Vector6d::Zero();
    tau[5] = 10.0;
    a = h.relative_acceleration(Vector6d::Zero(), Eigen::Matrix3d::Identity(), tau);
    ck_assert_double_eq_tol(a[5], 0.48459, 1e-4);
    // The equivalent rigid-body wrench of that acceleration at rest is M_RB a: 6.1 * 0.48459.
    const Vector6d w = h.rigid_body_wrench(Vector6d::Zero(), a);
    ck_assert_double_eq_tol(w[5], 2.9560, 1e-3);
}
END_TEST

START_TEST(test_rigid_coriolis) {
    // nu = (1, 0, 0, 0, 0, 0.5): m w x v = 52 * (0, 0.5, 0) ... (0,0,0.5) x (1,0,0) = (0, 0.5, 0) -> 26 N.
    const sil::Hydrodynamics h(sil::sparus2_params());
    Vector6d nu = Vector6d::Zero();
    nu[0] = 1.0;
    nu[5] = 0.5;
    const Vector6d c = h.rigid_coriolis(nu);
    ck_assert_double_eq_tol(c[1], 26.0, 1e-9);
    ck_assert_double_eq_tol(c[0], 0.0, 1e-12);
    ck_assert_double_eq_tol(c.tail<3>().norm(), 0.0, 1e-12);  // w parallel to I w
    // The ODE hand-off of zero relative acceleration on that turn: the centripetal force
    // m w x v = 26 N along body y keeps the rigid body on the circle, no torque.
    const Vector6d w = h.rigid_body_wrench(nu, Vector6d::Zero());
    ck_assert_double_eq_tol(w[1], 26.0, 1e-9);
    ck_assert_double_eq_tol(w[0], 0.0, 1e-12);
    ck_assert_double_eq_tol(w.tail<3>().norm(), 0.0, 1e-12);
    // Spinning about an oblique axis: the hand-off torque holds no gyroscopic term (ODE's frame
    // update supplies it), so zero acceleration gives zero torque.
    Vector6d spin = Vector6d::Zero();
    spin << 0.0, 0.0, 0.0, 1.0, 0.5, 0.2;
    ck_assert_double_eq_tol(h.rigid_body_wrench(spin, Vector6d::Zero()).norm(), 0.0, 1e-12);
}
END_TEST

START_TEST(test_passivity) {
    // Without restoring (neutral, CB at CG, level) the hydrodynamic wrench never does positive
    // work on the vehicle: nu . f = -nu.C_A nu (= 0, C_A skew) - nu.D nu (<= 0) + stern lift (<= 0),
    // for any velocity, ahead or astern. 2000 seeded random velocities.
    sil::VehicleParams p = sil::sparus2_params();
    p.net_buoyancy_n = 0.0;
    p.cb_above_cg_m = 0.0;
    const sil::Hydrodynamics h(p);
    std::uint64_t x = 0x9E3779B97F4A7C15ULL;
    auto next = [&x]() {  // xorshift64, mapped to [-2, 2)
        x ^= x << 13;
        x ^= x >> 7;
        x ^= x << 17;
        return 4.0 * static_cast<double>(x >> 11) * 0x1.0p-53 - 2.0;
    };
    for (int k = 0; k < 2000; ++k) {
        Vector6d nu;
        for (int i = 0; i < 6; ++i) {
            nu[i] = next();
        }
        const Vector6d f = h.wrench(nu, Eigen::Matrix3d::Identity());
        ck_assert_double_le(nu.dot(f), 1e-9);
    }
    // The added-mass Coriolis part alone is workless: with all damping and lift off, nu . f = 0.
    p.linear_damping = {0, 0, 0, 0, 0, 0};
    p.surge_quadratic_damping = 0.0;
    p.roll_quadratic_damping = 0.0;
    p.crossflow_cd = 0.0;
    p.stern_lift_kgpm = 0.0;
    const sil::Hydrodynamics h0(p);
    Vector6d nu;
    nu << 1.0, 0.3, -0.2, 0.5, 0.4, -0.6;
    ck_assert_double_eq_tol(nu.dot(h0.wrench(nu, Eigen::Matrix3d::Identity())), 0.0, 1e-12);
}
END_TEST

START_TEST(test_param_validation) {
    const struct {
        const char* what;
        void (*spoil)(sil::VehicleParams&);
    } cases[] = {
        {"zero mass", [](sil::VehicleParams& p) { p.mass_kg = 0.0; }},
        {"negative inertia", [](sil::VehicleParams& p) { p.inertia_kgm2[1] = -1.0; }},
        {"NaN rho", [](sil::VehicleParams& p) { p.rho_kgpm3 = std::nan(""); }},
        {"hull wider than long", [](sil::VehicleParams& p) { p.hull_radius_m = 1.0; }},
        {"negative added mass", [](sil::VehicleParams& p) { p.added_mass[1] = -1.0; }},
        {"negative damping", [](sil::VehicleParams& p) { p.linear_damping[5] = -1.0; }},
        {"zero strips", [](sil::VehicleParams& p) { p.crossflow_strips = 0; }},
        {"too many strips", [](sil::VehicleParams& p) { p.crossflow_strips = 65; }},
        {"sinks through buoyancy < 0", [](sil::VehicleParams& p) { p.net_buoyancy_n = -1000.0; }},
        {"bad thruster", [](sil::VehicleParams& p) { p.thrusters[2].diameter_m = -1.0; }},
    };
    for (const auto& c : cases) {
        sil::VehicleParams p = sil::sparus2_params();
        c.spoil(p);
        bool thrown = false;
        try {
            sil::Hydrodynamics h(p);
        } catch (const std::invalid_argument&) {
            thrown = true;
        }
        ck_assert_msg(thrown, "Hydrodynamics accepted: %s", c.what);
    }
}
END_TEST

Suite* hydro_suite() {
    Suite* s = suite_create("hydrodynamics");
    TCase* tc = tcase_create("parameters");
    tcase_add_test(tc, test_lamb_k1);
    tcase_add_test(tc, test_added_mass_values);
    tcase_add_test(tc, test_surge_drag_calibration);
    tcase_add_test(tc, test_param_validation);
    suite_add_tcase(s, tc);
    tc = tcase_create("restoring");
    tcase_add_test(tc, test_rest_restoring);
    tcase_add_test(tc, test_roll_pitch_restoring);
    suite_add_tcase(s, tc);
    tc = tcase_create("damping");
    tcase_add_test(tc, test_surge_damping);
    tcase_add_test(tc, test_crossflow_sway_and_yaw);
    tcase_add_test(tc, test_munk_moment_and_stern_lift);
    tcase_add_test(tc, test_passivity);
    suite_add_tcase(s, tc);
    tc = tcase_create("inertia");
    tcase_add_test(tc, test_added_mass_acts_as_inertia);
    tcase_add_test(tc, test_rigid_coriolis);
    suite_add_tcase(s, tc);
    return s;
}

}  // namespace

int main() {
    SRunner* sr = srunner_create(hydro_suite());
    srunner_run_all(sr, CK_NORMAL);
    const int failed = srunner_ntests_failed(sr);
    srunner_free(sr);
    return failed == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
