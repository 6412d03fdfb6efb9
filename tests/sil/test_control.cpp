// Check suite of the low-level controller (sil/vehicle/low_level_control.hpp): angle wrap,
// the thruster static map and its inverse, the yaw-first allocation (hand-derived golden values),
// and closed-loop behaviour on a small independent surge/yaw/heave model written here (not the
// plant): the yaw rate stays within r_max during a large heading step, surge and depth settle
// without steady-state error, the integrators do not wind up, bad input is rejected.
#include <check.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include "sil/base/angle.hpp"
#include "sil/sensing/rng.hpp"
#include "sil/vehicle/low_level_control.hpp"

namespace {

constexpr double kPi = 3.14159265358979323846;

// ------------------------------------------------------------------------------------------
// An independent 3-DOF test model (surge u, yaw rate r, heading psi, depth z, heave rate w) with
// thrusters that follow T = Tmax s|s| - K |s| u_a (the form the controller inverts), deliberately
// different numbers from the controller's model (inertia +10 %, damping +15 %, buoyancy -20 %), so
// that the feedback has work to do. Integrated with explicit Euler at 1 ms.
struct TestVehicle {
    double mass_surge = 58.0;        // 52 kg + 6 kg added [kg]
    double drag_quad = 78.0 * 1.15;  // [N/(m/s)^2]
    double inertia_yaw = 22.0;       // [kg m^2]
    double yaw_lin = 2.0 * 1.15;     // [N m s]
    double yaw_quad = 20.0 * 1.15;   // [N m s^2]
    double mass_heave = 110.0;       // [kg]
    double heave_lin = 30.0;         // [N s/m]
    double buoyancy = 4.4;           // upwards [N]
    double lever = 0.167;            // [m]
    double u = 0, r = 0, psi = 0, z = 0, w = 0;
    double cx = 0, cy = 0;  // current in {D} [m/s]

    static double thrust(double s, double ua, double tf, double tb, double kf, double kb) {
        s = std::fmax(-1.0, std::fmin(1.0, s));
        return (s >= 0) ? tf * s * s - kf * s * ua : -tb * s * s - kb * (-s) * ua;
    }
    // u is over ground along body x; the water-relative surge is u - u_c^B (sway neglected).
    void step(const double sp[3], double dt) {
        const double ucb = cx * std::cos(psi) + cy * std::sin(psi);
        const double ur = u - ucb;
        const double tp = thrust(sp[0], ur, 130.2, 54.7, 24.4, 10.25);
        const double ts = thrust(sp[1], ur, 130.2, 54.7, 24.4, 10.25);
        const double th = thrust(sp[2], 0.0, 100.2, 51.9, 18.8, 9.7);
        const double x = tp + ts - drag_quad * ur * std::fabs(ur);
        const double n = lever * (tp - ts) - yaw_lin * r - yaw_quad * r * std::fabs(r);
        const double zf = th - buoyancy - heave_lin * w;
        u += dt * x / mass_surge;  // constant current: d(u_r)/dt = du/dt (turning effect neglected)
        r += dt * n / inertia_yaw;
        psi += dt * r;
        w += dt * zf / mass_heave;
        z += dt * w;
    }
    dock::nav_estimate_t nav(int64_t utime) const {
        dock::nav_estimate_t e{};
        e.utime = utime;
        e.level = 1;
        e.heading_rad = sil::wrap_pi(psi);
        e.surge_mps = u;
        e.yaw_rate_radps = r;
        e.z_m = z;
        e.current_x_mps = cx;
        e.current_y_mps = cy;
        return e;
    }
};

struct Trace {
    double max_abs_r = 0.0;
    double max_abs_r_ref = 0.0;
    double max_abs_setpoint = 0.0;
    double max_u = -1e9;         // peak surge over ground [m/s]
    double max_u_at_s = 0.0;     // when (from the start of this trace) [s]
    double last_above_s = -1.0;  // last time (from the start of this trace) with u > 1.02 u_ref [s]
};

// Runs the controller against the test model for duration_s with constant references.
Trace run_closed_loop(sil::LowLevelControl& ctl, TestVehicle& v, double psi_ref, double u_ref, double duration_s,
                      double t0_s = 0.0) {
    Trace tr;
    const double dt_sim = 0.001;
    const int sub = static_cast<int>(std::lround(ctl.params().dt_s / dt_sim));
    const int n_ctl = static_cast<int>(std::lround(duration_s / ctl.params().dt_s));
    for (int k = 0; k < n_ctl; ++k) {
        const int64_t ut = static_cast<int64_t>(std::llround((t0_s + k * ctl.params().dt_s) * 1e6));
        sil::ControlDiagnostics d;
        const dock::thruster_cmd_t cmd = ctl.step(ut, psi_ref, u_ref, v.nav(ut), &d);
        tr.max_abs_r_ref = std::fmax(tr.max_abs_r_ref, std::fabs(d.yaw_rate_ref_radps));
        for (double s : cmd.setpoint) {
            tr.max_abs_setpoint = std::fmax(tr.max_abs_setpoint, std::fabs(s));
        }
        for (int i = 0; i < sub; ++i) {
            v.step(cmd.setpoint, dt_sim);
            tr.max_abs_r = std::fmax(tr.max_abs_r, std::fabs(v.r));
            if (v.u > tr.max_u) {
                tr.max_u = v.u;
                tr.max_u_at_s = (k * sub + i + 1) * dt_sim;
            }
            if (v.u > 1.02 * u_ref) {
                tr.last_above_s = (k * sub + i + 1) * dt_sim;
            }
        }
    }
    return tr;
}

}  // namespace

// ------------------------------------------------------------------------------------------
START_TEST(test_wrap_angle) {
    ck_assert_double_eq_tol(sil::wrap_pi(0.0), 0.0, 1e-15);
    ck_assert_double_eq_tol(sil::wrap_pi(kPi), -kPi, 1e-12);  // [-pi, pi): pi maps to -pi
    ck_assert_double_eq_tol(sil::wrap_pi(-kPi), -kPi, 1e-12);
    ck_assert_double_eq_tol(sil::wrap_pi(3.0 * kPi / 2.0), -kPi / 2.0, 1e-12);
    ck_assert_double_eq_tol(sil::wrap_pi(-7.0), -7.0 + 2.0 * kPi, 1e-12);
    ck_assert_double_eq_tol(sil::wrap_pi(20.0), 20.0 - 6.0 * kPi, 1e-12);
}
END_TEST

START_TEST(test_static_map) {
    sil::ThrusterStaticMap m;
    m.max_thrust_fwd_n = 100.0;
    m.max_thrust_back_n = 40.0;
    m.inflow_coeff_fwd_ns_per_m = 20.0;
    m.inflow_coeff_back_ns_per_m = 8.0;
    // zero inflow: T = 100 * 0.5^2 = 25 N; back: -40 * 0.5^2 = -10 N
    ck_assert_double_eq_tol(m.thrust(0.5, 0.0), 25.0, 1e-12);
    ck_assert_double_eq_tol(m.thrust(-0.5, 0.0), -10.0, 1e-12);
    ck_assert_double_eq_tol(m.setpoint_for(25.0, 0.0), 0.5, 1e-12);
    ck_assert_double_eq_tol(m.setpoint_for(-10.0, 0.0), -0.5, 1e-12);
    // inflow 1 m/s, T = 60 N: 100 s^2 - 20 s - 60 = 0 -> s = (20 + sqrt(400 + 24000)) / 200
    //   = (20 + 156.2050) / 200 = 0.8810250
    ck_assert_double_eq_tol(m.setpoint_for(60.0, 1.0), 0.8810250, 1e-6);
    // inflow 1 m/s, T = -20 N: 40 a^2 + 8 a - 20 = 0 -> a = (-8 + sqrt(64 + 3200)) / 80
    //   = (-8 + 57.1314) / 80 = 0.6141428, s = -a
    ck_assert_double_eq_tol(m.setpoint_for(-20.0, 1.0), -0.6141428, 1e-6);
    // limits at inflow 1 m/s: forward 100 - 20 = 80 N, backward 40 + 8 = 48 N
    ck_assert_double_eq_tol(m.max_fwd_at(1.0), 80.0, 1e-12);
    ck_assert_double_eq_tol(m.max_back_at(1.0), 48.0, 1e-12);
    // beyond the map: saturates at +-1; non-finite: 0
    ck_assert_double_eq_tol(m.setpoint_for(500.0, 0.0), 1.0, 1e-15);
    ck_assert_double_eq_tol(m.setpoint_for(-500.0, 0.0), -1.0, 1e-15);
    ck_assert_double_eq(m.setpoint_for(NAN, 0.0), 0.0);
}
END_TEST

// Allocation golden values, l = 0.167 m, T_fwd = 77 N, T_back = 43 N (hand arithmetic).
START_TEST(test_allocation) {
    double t[2];
    double x = 0;
    double n = 0;
    // Unsaturated: X = 40, N = 1.67 -> d = 1.67 / 0.334 = 5, c = 20 -> port 25, stbd 15.
    sil::allocate_surge_yaw(40.0, 1.67, 0.167, 77.0, 43.0, t, &x, &n);
    ck_assert_double_eq_tol(t[0], 25.0, 1e-9);
    ck_assert_double_eq_tol(t[1], 15.0, 1e-9);
    ck_assert_double_eq_tol(x, 40.0, 1e-9);
    ck_assert_double_eq_tol(n, 1.67, 1e-9);
    // Surge saturated, yaw kept: X = 200, N = 5 -> d = 14.97006, c = 100 clipped to 77 - 14.97006
    //   = 62.02994 -> port 77, stbd 47.05988, X = 124.05988, N = 0.167 * 29.94012 = 5.
    sil::allocate_surge_yaw(200.0, 5.0, 0.167, 77.0, 43.0, t, &x, &n);
    ck_assert_double_eq_tol(t[0], 77.0, 1e-9);
    ck_assert_double_eq_tol(t[1], 47.05988, 1e-5);
    ck_assert_double_eq_tol(x, 124.05988, 1e-5);
    ck_assert_double_eq_tol(n, 5.0, 1e-9);
    // Negative yaw with reverse surge: X = -100, N = -3 -> d = -8.98204, c = -50 clipped to
    //   -43 + 8.98204 = -34.01796 -> port -43, stbd -25.03593, N = 0.167 * (-17.96407) = -3.
    sil::allocate_surge_yaw(-100.0, -3.0, 0.167, 77.0, 43.0, t, &x, &n);
    ck_assert_double_eq_tol(t[0], -43.0, 1e-9);
    ck_assert_double_eq_tol(t[1], -25.03593, 1e-5);
    ck_assert_double_eq_tol(n, -3.0, 1e-9);
    // Yaw beyond the pair: N = 50 -> d = 149.7 clipped to (77 + 43) / 2 = 60; c range [17, 17]
    //   -> port 77, stbd -43, X = 34 whatever the surge demand, N = 0.167 * 120 = 20.04.
    sil::allocate_surge_yaw(0.0, 50.0, 0.167, 77.0, 43.0, t, &x, &n);
    ck_assert_double_eq_tol(t[0], 77.0, 1e-9);
    ck_assert_double_eq_tol(t[1], -43.0, 1e-9);
    ck_assert_double_eq_tol(x, 34.0, 1e-9);
    ck_assert_double_eq_tol(n, 20.04, 1e-9);
}
END_TEST

// A 150 deg heading step at cruise speed: |r_ref| <= r_max exactly, the vehicle's yaw rate
// within 2 % of r_max (the PI's residual overshoot), and the heading settles.
START_TEST(test_yaw_rate_limit_heading_step) {
    sil::LowLevelControlParams p;
    sil::LowLevelControl ctl(p);
    TestVehicle v;
    v.u = 1.0;
    run_closed_loop(ctl, v, 0.0, 1.0, 20.0);  // settle surge on heading 0
    const double step = 150.0 * kPi / 180.0;
    const Trace tr = run_closed_loop(ctl, v, step, 1.0, 60.0, 20.0);
    ck_assert_double_le(tr.max_abs_r_ref, p.yaw_rate_max_radps);
    ck_assert_double_le(tr.max_abs_r, 1.02 * p.yaw_rate_max_radps);
    // the limit is actually reached (the step is large enough to saturate the reference)
    ck_assert_double_ge(tr.max_abs_r, 0.95 * p.yaw_rate_max_radps);
    ck_assert_double_lt(std::fabs(sil::wrap_pi(v.psi - step)), 0.01);
    ck_assert_double_le(tr.max_abs_setpoint, 1.0);
    // and the other way round (-150 deg from there), same limits
    const Trace tr2 = run_closed_loop(ctl, v, sil::wrap_pi(step - 2.0 * step), 1.0, 60.0, 80.0);
    ck_assert_double_le(tr2.max_abs_r_ref, p.yaw_rate_max_radps);
    ck_assert_double_le(tr2.max_abs_r, 1.02 * p.yaw_rate_max_radps);
}
END_TEST

// Surge over ground settles on its reference with a head current and a cross current, and
// depth settles on the station axis from 2 m off, although the test model's drag and buoyancy
// differ from the controller's feed-forward model (the integrators remove the offset).
START_TEST(test_surge_and_depth_settle) {
    sil::LowLevelControlParams p;
    sil::LowLevelControl ctl(p);
    TestVehicle v;
    v.cx = -0.4;  // head current
    v.cy = 0.3;
    v.z = 2.0;
    run_closed_loop(ctl, v, 0.0, 1.0, 120.0);
    ck_assert_double_eq_tol(v.u, 1.0, 0.01);
    ck_assert_double_eq_tol(v.z, 0.0, 0.02);
    ck_assert_double_eq_tol(v.psi, 0.0, 0.01);
    // Level 3 speed with the current faster than u_dock behind the vehicle
    sil::LowLevelControl ctl3(p);
    TestVehicle v3;
    v3.cx = 0.4;
    run_closed_loop(ctl3, v3, 0.0, 0.3, 120.0);
    ck_assert_double_eq_tol(v3.u, 0.3, 0.01);
}
END_TEST

// Anti-windup: a vehicle held still (stuck against the station) for 100 s with a surge
// reference of 1 m/s. The integral part stays within its limit, so the demand is at most
// feed-forward + kp * error + limit = 78 * 1^2 + 60 * 1 + 40 = 178 N (defaults).
START_TEST(test_no_windup_when_stuck) {
    sil::LowLevelControlParams p;
    sil::LowLevelControl ctl(p);
    TestVehicle v;
    sil::ControlDiagnostics d;
    for (int k = 0; k < 1000; ++k) {                            // 100 s at the default 10 Hz
        ctl.step(k * 100000, 0.0, 1.0, v.nav(k * 100000), &d);  // v never moves
    }
    ck_assert_double_le(d.force_demand_n[0], 78.0 + 60.0 + 40.0 + 1e-9);
    ck_assert_double_ge(d.force_demand_n[0], 78.0 + 60.0 + 40.0 - 1e-6);  // at the clamp
    // Released: the surge recovers without a long overshoot from a wound-up integrator. Bound on
    // the peak: at the peak du/dt = 0, so the thrust equals the test model's drag 89.7 u^2
    // (78 * 1.15, no current). The demand is the feed-forward 78 * 1^2 (on u_ref) + kp (1 - u)
    // + the integral, at most its 40 N clamp: 78 + 60 (1 - u) + 40 = 89.7 u^2 gives
    // u = (-60 + sqrt(60^2 + 4 * 89.7 * 178)) / (2 * 89.7) = (-60 + 259.74) / 179.4 = 1.1134 m/s.
    // That is the worst case (integral at the clamp throughout), and the clamp is what keeps it
    // there. How long: linearised at 1 m/s, m du/dt = -(kp + 2 * 89.7) du + dI, dI/dt = -ki du,
    // i.e. 58 s^2 + 239.4 s + 15 = 0 with the slow root s = (-239.4 + sqrt(239.4^2 - 4 * 58 * 15))
    // / 116 = -0.0638 1/s (tau = 15.7 s): from the peak (about 0.11 m/s over, reached within the
    // first 5 s) to 2 % takes tau ln(0.11 / 0.02) = 26.8 s. So u is within 2 % of u_ref after at
    // most 5 + 26.8 = 31.8 s, rounded up to 32 s (a wound-up integral beyond the clamp would
    // hold it longer).
    const Trace tr = run_closed_loop(ctl, v, 0.0, 1.0, 60.0, 100.0);
    std::printf(
        "surge recovery after 100 s stuck: peak %.4f m/s (bound 1.1134), last above 1.02 m/s at %.1f s (bound 32)\n",
        tr.max_u, tr.last_above_s);
    ck_assert_double_le(tr.max_u, 1.1134);
    ck_assert_double_le(tr.max_u_at_s, 5.0);
    ck_assert_double_le(tr.last_above_s, 32.0);
    ck_assert_double_eq_tol(v.u, 1.0, 0.02);

    // Conditional integration: with a generous clamp (10 kN) and a demand the thrusters cannot
    // give (u_ref 1.5 m/s held still: 78 * 1.5^2 + 60 * 1.5 = 265.5 N > 2 * 130.2 N), the integral
    // stops growing once the pair saturates (it grew only during the 10 s reference ramp), so the
    // demand is the same after 50 s and after 100 s, far below feed-forward + P + clamp.
    sil::LowLevelControlParams q;
    q.surge_i_limit_n = 1.0e4;
    sil::LowLevelControl ctl2(q);
    TestVehicle still;
    double demand_50s = 0.0;
    for (int k = 0; k < 1000; ++k) {  // 100 s at 10 Hz
        ctl2.step(k * 100000, 0.0, 1.5, still.nav(k * 100000), &d);
        if (k == 499) {
            demand_50s = d.force_demand_n[0];
        }
    }
    ck_assert(d.surge_limited);
    ck_assert_double_eq_tol(d.force_demand_n[0], demand_50s, 1e-9);
    ck_assert_double_le(d.force_demand_n[0], 265.5 + 15.0 * 1.5 * 10.0);  // ramp-time integral at most
}
END_TEST

// Yaw ahead of surge: with the surge pair saturated (a large surge demand) a heading error still
// gets the full yaw moment it asks for.
START_TEST(test_yaw_priority) {
    sil::LowLevelControlParams p;
    p.surge_ref_max_mps = 3.0;
    p.surge_ref_accel_mps2 = 100.0;  // no slew: saturate at once
    sil::LowLevelControl ctl(p);
    TestVehicle v;
    v.u = 0.5;
    sil::ControlDiagnostics d;
    ctl.step(0, 0.5, 3.0, v.nav(0), &d);
    ck_assert(d.surge_limited);
    ck_assert(!d.yaw_limited);
    ck_assert_double_gt(d.force_demand_n[1], 0.0);
    ck_assert_double_eq_tol(d.force_achieved_n[1], d.force_demand_n[1], 1e-9);
    ck_assert_double_lt(d.force_achieved_n[0], d.force_demand_n[0]);
}
END_TEST

// Depth hold with the depth sensor's noise (sigma 0.02 m, docs/parameters.md) on the
// estimate: the low-passed depth rate keeps the heave setpoint calm (sd below 0.1 around its
// buoyancy trim of about sqrt(5.5 / 100.2) = 0.23) and the true depth within a few cm.
START_TEST(test_depth_with_noise) {
    sil::LowLevelControlParams p;
    sil::LowLevelControl ctl(p);
    TestVehicle v;
    v.u = 1.0;
    sil::Rng rng(12345, 99);
    const double dt_sim = 0.001;
    const int sub = static_cast<int>(std::lround(p.dt_s / dt_sim));
    double sum = 0.0;
    double sum2 = 0.0;
    double zmax = 0.0;
    int n = 0;
    for (int k = 0; k < 1200; ++k) {  // 120 s
        dock::nav_estimate_t e = v.nav(k * 100000);
        e.z_m += rng.normal(0.0, 0.02);
        const dock::thruster_cmd_t cmd = ctl.step(k * 100000, 0.0, 1.0, e);
        if (k >= 300) {
            sum += cmd.setpoint[2];
            sum2 += cmd.setpoint[2] * cmd.setpoint[2];
            zmax = std::fmax(zmax, std::fabs(v.z));
            ++n;
        }
        for (int i = 0; i < sub; ++i) {
            v.step(cmd.setpoint, dt_sim);
        }
    }
    const double mean = sum / n;
    const double sd = std::sqrt(std::fmax(0.0, sum2 / n - mean * mean));
    ck_assert_double_lt(sd, 0.1);
    ck_assert_double_eq_tol(mean, 0.21, 0.05);  // the test model's buoyancy is 4.4 N: sqrt(4.4 / 100.2) = 0.21
    ck_assert_double_lt(zmax, 0.05);
}
END_TEST

START_TEST(test_bad_input_and_params) {
    sil::LowLevelControlParams p;
    sil::LowLevelControl ctl(p);
    TestVehicle v;
    sil::ControlDiagnostics d;
    const dock::thruster_cmd_t c = ctl.step(7, NAN, 1.0, v.nav(7), &d);
    ck_assert_int_eq(c.utime, 7);
    for (double s : c.setpoint) {
        ck_assert_double_eq(s, 0.0);
    }
    dock::nav_estimate_t bad = v.nav(0);
    bad.yaw_rate_radps = INFINITY;
    const dock::thruster_cmd_t c2 = ctl.step(8, 0.0, 1.0, bad, &d);
    ck_assert_double_eq(c2.setpoint[0], 0.0);

    const struct {
        const char* what;
        void (*edit)(sil::LowLevelControlParams&);
    } cases[] = {
        {"dt 0", [](sil::LowLevelControlParams& q) { q.dt_s = 0.0; }},
        {"dt NaN", [](sil::LowLevelControlParams& q) { q.dt_s = NAN; }},
        {"r_max 0", [](sil::LowLevelControlParams& q) { q.yaw_rate_max_radps = 0.0; }},
        {"negative gain", [](sil::LowLevelControlParams& q) { q.surge_kp_n_s_per_m = -1.0; }},
        {"lever 0", [](sil::LowLevelControlParams& q) { q.surge_thruster_lever_m = 0.0; }},
        {"map thrust 0", [](sil::LowLevelControlParams& q) { q.surge_map.max_thrust_fwd_n = 0.0; }},
        {"buoyancy inf", [](sil::LowLevelControlParams& q) { q.net_buoyancy_n = INFINITY; }},
    };
    for (const auto& c3 : cases) {
        sil::LowLevelControlParams q;
        c3.edit(q);
        bool threw = false;
        try {
            sil::LowLevelControl bad_ctl(q);
        } catch (const std::invalid_argument&) {
            threw = true;
        }
        ck_assert_msg(threw, "no exception for %s", c3.what);
    }
}
END_TEST

int main() {
    Suite* s = suite_create("low_level_control");
    TCase* tc_unit = tcase_create("units");
    tcase_add_test(tc_unit, test_wrap_angle);
    tcase_add_test(tc_unit, test_static_map);
    tcase_add_test(tc_unit, test_allocation);
    tcase_add_test(tc_unit, test_bad_input_and_params);
    suite_add_tcase(s, tc_unit);
    TCase* tc_loop = tcase_create("closed_loop");
    tcase_add_test(tc_loop, test_yaw_rate_limit_heading_step);
    tcase_add_test(tc_loop, test_surge_and_depth_settle);
    tcase_add_test(tc_loop, test_no_windup_when_stuck);
    tcase_add_test(tc_loop, test_yaw_priority);
    tcase_add_test(tc_loop, test_depth_with_noise);
    suite_add_tcase(s, tc_loop);
    SRunner* sr = srunner_create(s);
    srunner_run_all(sr, CK_NORMAL);
    const int failed = srunner_ntests_failed(sr);
    srunner_free(sr);
    return failed == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
