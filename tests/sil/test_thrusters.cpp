// Check suite of the thruster model (sil/thrusters.hpp). Golden values by hand from
// T = rho D^3 kT |n| (D n - u_a) with rho = 1025 kg/m^3, D = 0.08 m, n_max = 4000/60 rev/s.
#include <cmath>
#include <cstdlib>
#include <limits>
#include <stdexcept>

#include "sil/plant/thrusters.hpp"
#include "sil/plant/vehicle_params.hpp"

// check.h last: it defines a macro named fail that clashes with std::basic_ios::fail.
#include <check.h>

namespace {

using Vec6 = Eigen::Matrix<double, 6, 1>;
constexpr double kRho = 1025.0;
constexpr double kNmax = 4000.0 / 60.0;  // 66.6667 rev/s

START_TEST(test_thrust_zero_inflow_forward) {
    // rho D^4 kT n^2 = 1025 * 4.096e-5 * 0.698 * 4444.444 = 0.041984 * 0.698 * 4444.444 = 130.2437 N
    const sil::VehicleParams p = sil::sparus2_params();
    const double t = sil::propeller_thrust_n(p.thrusters[0], kRho, kNmax, 0.0);
    ck_assert_double_eq_tol(t, 130.2437, 1e-3);
}
END_TEST

START_TEST(test_thrust_zero_inflow_backward) {
    // -rho D^4 kT_b n^2 = -0.041984 * 0.293 * 4444.444 = -54.6725 N
    const sil::VehicleParams p = sil::sparus2_params();
    const double t = sil::propeller_thrust_n(p.thrusters[0], kRho, -kNmax, 0.0);
    ck_assert_double_eq_tol(t, -54.6725, 1e-3);
}
END_TEST

START_TEST(test_thrust_with_inflow) {
    // rho D^3 kT n (D n - u_a), u_a = 1 m/s: 1025 * 5.12e-4 = 0.5248; * 0.698 = 0.3663104;
    // * 66.6667 = 24.42069; * (5.333333 - 1) = 105.8230 N
    const sil::VehicleParams p = sil::sparus2_params();
    const double t = sil::propeller_thrust_n(p.thrusters[0], kRho, kNmax, 1.0);
    ck_assert_double_eq_tol(t, 105.8230, 1e-3);
}
END_TEST

START_TEST(test_heave_thrust) {
    // 0.041984 * 0.537 * 4444.444 = 100.2018 N
    const sil::VehicleParams p = sil::sparus2_params();
    ck_assert_double_eq_tol(sil::propeller_thrust_n(p.thrusters[2], kRho, kNmax, 0.0), 100.2018, 1e-3);
}
END_TEST

START_TEST(test_rotor_first_order) {
    // After one step of dt = tau from rest: n = n_max (1 - e^-1) = 66.6667 * 0.6321206 = 42.1414 rev/s
    const sil::VehicleParams p = sil::sparus2_params();
    sil::Thrusters th(p.thrusters, kRho);
    const double tau = p.thrusters[0].time_constant_s;
    th.step(tau, {1.0, 0.0, 0.0}, Vec6::Zero());
    ck_assert_double_eq_tol(th.state().rotor_rps[0], 42.1414, 1e-3);
    ck_assert_double_eq_tol(th.state().rotor_rps[1], 0.0, 1e-12);
    // Two half steps equal one full step (exact discretisation).
    sil::Thrusters th2(p.thrusters, kRho);
    th2.step(0.5 * tau, {1.0, 0.0, 0.0}, Vec6::Zero());
    th2.step(0.5 * tau, {1.0, 0.0, 0.0}, Vec6::Zero());
    ck_assert_double_eq_tol(th2.state().rotor_rps[0], 42.1414, 1e-3);
}
END_TEST

START_TEST(test_saturation) {
    const sil::VehicleParams p = sil::sparus2_params();
    sil::Thrusters th(p.thrusters, kRho);
    for (int i = 0; i < 200; ++i) {
        th.step(0.05, {3.0, -7.0, 1.5}, Vec6::Zero());
    }
    ck_assert_double_eq(th.state().setpoint[0], 1.0);
    ck_assert_double_eq(th.state().setpoint[1], -1.0);
    ck_assert_double_eq_tol(th.state().rotor_rps[0], kNmax, 1e-9);
    ck_assert_double_eq_tol(th.state().rotor_rps[1], -kNmax, 1e-9);
    ck_assert_double_eq_tol(th.state().rotor_rps[2], kNmax, 1e-9);
}
END_TEST

START_TEST(test_wrench_signs) {
    // Port thruster (y = -0.167) full forward alone: surge +130.2437 N, yaw moment
    // M_z = x F_y - y F_x = +0.167 * 130.2437 = +21.7507 N m (nose turns to starboard).
    const sil::VehicleParams p = sil::sparus2_params();
    sil::Thrusters th(p.thrusters, kRho);
    Vec6 w;
    for (int i = 0; i < 400; ++i) {
        w = th.step(0.05, {1.0, 0.0, 0.0}, Vec6::Zero());
    }
    ck_assert_double_eq_tol(w[0], 130.2437, 1e-3);
    ck_assert_double_eq_tol(w[5], 21.7507, 1e-3);
    ck_assert_double_eq_tol(th.state().surge_force_n, 130.2437, 1e-3);
    ck_assert_double_eq_tol(th.state().yaw_moment_nm, 21.7507, 1e-3);
    // Heave full alone: +100.2018 N along body z (down), no moment (thruster on the z axis).
    sil::Thrusters th2(p.thrusters, kRho);
    for (int i = 0; i < 400; ++i) {
        w = th2.step(0.05, {0.0, 0.0, 1.0}, Vec6::Zero());
    }
    ck_assert_double_eq_tol(w[2], 100.2018, 1e-3);
    ck_assert_double_eq_tol(th2.state().heave_force_n, 100.2018, 1e-3);
    ck_assert_double_eq_tol(w.tail<3>().norm(), 0.0, 1e-9);
}
END_TEST

START_TEST(test_inflow_from_yaw_rate) {
    // Yaw rate r = 1 rad/s: the starboard thruster at y = +0.167 moves through the water at
    // (w x r)_x = -r y = -0.167 m/s, so its inflow is -0.167 and its thrust rises:
    // 24.42069 * (5.333333 + 0.167) = 134.3225 N; the port one sees +0.167: 24.42069 * 5.166333 = 126.1648 N.
    const sil::VehicleParams p = sil::sparus2_params();
    sil::Thrusters th(p.thrusters, kRho);
    Vec6 nu = Vec6::Zero();
    nu[5] = 1.0;
    for (int i = 0; i < 400; ++i) {
        th.step(0.05, {1.0, 1.0, 0.0}, nu);
    }
    ck_assert_double_eq_tol(th.state().thrust_n[1], 134.3225, 1e-3);
    ck_assert_double_eq_tol(th.state().thrust_n[0], 126.1648, 1e-3);
}
END_TEST

START_TEST(test_bad_input) {
    const sil::VehicleParams p = sil::sparus2_params();
    sil::Thrusters th(p.thrusters, kRho);
    bool thrown = false;
    try {
        th.step(0.01, {std::nan(""), 0.0, 0.0}, Vec6::Zero());
    } catch (const std::invalid_argument&) {
        thrown = true;
    }
    ck_assert(thrown);
    thrown = false;
    try {
        th.step(0.0, {0.0, 0.0, 0.0}, Vec6::Zero());
    } catch (const std::invalid_argument&) {
        thrown = true;
    }
    ck_assert(thrown);
    const struct {
        const char* what;
        void (*spoil)(sil::ThrusterParams&);
    } cases[] = {
        {"zero diameter", [](sil::ThrusterParams& t) { t.diameter_m = 0.0; }},
        {"non-unit axis",
         [](sil::ThrusterParams& t) {
             t.axis = {1.0, 1.0, 0.0};
         }},
        {"negative kT", [](sil::ThrusterParams& t) { t.kt_forward = -0.1; }},
        {"zero kT backward", [](sil::ThrusterParams& t) { t.kt_backward = 0.0; }},
        {"zero max rps", [](sil::ThrusterParams& t) { t.max_rps = 0.0; }},
        {"zero time constant", [](sil::ThrusterParams& t) { t.time_constant_s = 0.0; }},
        {"NaN position", [](sil::ThrusterParams& t) { t.position_m[0] = std::nan(""); }},
    };
    for (const auto& c : cases) {
        sil::ThrusterParams t = p.thrusters[0];
        c.spoil(t);
        thrown = false;
        try {
            sil::validate(t);
        } catch (const std::invalid_argument&) {
            thrown = true;
        }
        ck_assert_msg(thrown, "validate accepted: %s", c.what);
    }
}
END_TEST

Suite* thrusters_suite() {
    Suite* s = suite_create("thrusters");
    TCase* tc = tcase_create("thrust");
    tcase_add_test(tc, test_thrust_zero_inflow_forward);
    tcase_add_test(tc, test_thrust_zero_inflow_backward);
    tcase_add_test(tc, test_thrust_with_inflow);
    tcase_add_test(tc, test_heave_thrust);
    suite_add_tcase(s, tc);
    tc = tcase_create("rotor");
    tcase_add_test(tc, test_rotor_first_order);
    tcase_add_test(tc, test_saturation);
    suite_add_tcase(s, tc);
    tc = tcase_create("wrench");
    tcase_add_test(tc, test_wrench_signs);
    tcase_add_test(tc, test_inflow_from_yaw_rate);
    suite_add_tcase(s, tc);
    tc = tcase_create("errors");
    tcase_add_test(tc, test_bad_input);
    suite_add_tcase(s, tc);
    return s;
}

}  // namespace

int main() {
    SRunner* sr = srunner_create(thrusters_suite());
    srunner_run_all(sr, CK_NORMAL);
    const int failed = srunner_ntests_failed(sr);
    srunner_free(sr);
    return failed == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
