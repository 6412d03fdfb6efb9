// COLA2-style low-level control: see sil/vehicle/low_level_control.hpp and
// docs/parameters.md.
#include "sil/vehicle/low_level_control.hpp"

#include "sil/base/angle.hpp"
#include "sil/base/param_check.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace sil {

namespace {

double clampd(double v, double lo, double hi) { return std::min(std::max(v, lo), hi); }

const ParamCheck require{"LowLevelControlParams"};

void check_map(const ThrusterStaticMap& m, const char* name) {
    if (!(finite_positive(m.max_thrust_fwd_n) && finite_positive(m.max_thrust_back_n) &&
          finite_nonnegative(m.inflow_coeff_fwd_ns_per_m) && finite_nonnegative(m.inflow_coeff_back_ns_per_m))) {
        throw std::invalid_argument(std::string("LowLevelControlParams: ") + name +
                                    ": thrusts must be finite and > 0, inflow coefficients finite and >= 0");
    }
}

}  // namespace

// ---------------------------------------------------------------- static map and its inverse
double ThrusterStaticMap::thrust(double setpoint, double inflow_mps) const {
    const double s = clampd(setpoint, -1.0, 1.0);
    if (s >= 0.0) {
        return max_thrust_fwd_n * s * s - inflow_coeff_fwd_ns_per_m * s * inflow_mps;
    }
    const double a = -s;
    return -max_thrust_back_n * a * a - inflow_coeff_back_ns_per_m * a * inflow_mps;
}

double ThrusterStaticMap::max_fwd_at(double inflow_mps) const {
    return std::max(0.0, max_thrust_fwd_n - inflow_coeff_fwd_ns_per_m * inflow_mps);
}

double ThrusterStaticMap::max_back_at(double inflow_mps) const {
    return std::max(0.0, max_thrust_back_n + inflow_coeff_back_ns_per_m * inflow_mps);
}

double ThrusterStaticMap::setpoint_for(double thrust_n, double inflow_mps) const {
    if (!std::isfinite(thrust_n) || !std::isfinite(inflow_mps)) {
        return 0.0;
    }
    // Forward branch: Tf s^2 - Kf u_a s - T = 0, positive root. Backward branch with a = -s:
    // Tb a^2 + Kb u_a a - |T| = 0, positive root. Both roots are >= 0 for any sign of u_a.
    double s = 0.0;
    if (thrust_n >= 0.0) {
        const double k = inflow_coeff_fwd_ns_per_m * inflow_mps;
        s = (k + std::sqrt(k * k + 4.0 * max_thrust_fwd_n * thrust_n)) / (2.0 * max_thrust_fwd_n);
    } else {
        const double k = inflow_coeff_back_ns_per_m * inflow_mps;
        s = -(-k + std::sqrt(k * k + 4.0 * max_thrust_back_n * (-thrust_n))) / (2.0 * max_thrust_back_n);
    }
    return clampd(s, -1.0, 1.0);
}

// ---------------------------------------------------------------- allocation
void allocate_surge_yaw(double surge_n, double yaw_nm, double lever_m, double max_fwd_n, double max_back_n,
                        double thrust_out[2], double* surge_achieved_n, double* yaw_achieved_nm) {
    // Port thruster at y = -l and starboard at y = +l, both along +x: the yaw moment about z (down)
    // is N = -y F_x summed = l (T_port - T_stbd), the surge force X = T_port + T_stbd.
    const double d_max = 0.5 * (max_fwd_n + max_back_n);
    const double d = clampd(yaw_nm / (2.0 * lever_m), -d_max, d_max);
    const double c_lo = -max_back_n + std::fabs(d);
    const double c_hi = max_fwd_n - std::fabs(d);
    const double c = clampd(0.5 * surge_n, c_lo, c_hi);
    thrust_out[0] = clampd(c + d, -max_back_n, max_fwd_n);
    thrust_out[1] = clampd(c - d, -max_back_n, max_fwd_n);
    *surge_achieved_n = thrust_out[0] + thrust_out[1];
    *yaw_achieved_nm = lever_m * (thrust_out[0] - thrust_out[1]);
}

// ---------------------------------------------------------------- the cascade
LowLevelControl::LowLevelControl(const LowLevelControlParams& p) : p_(p) {
    require(finite_positive(p.dt_s) && p.dt_s <= 1.0, "dt_s must be finite, > 0 and <= 1 s");
    require(finite_positive(p.heading_kp_per_s), "heading_kp_per_s must be finite and > 0");
    require(finite_positive(p.yaw_rate_max_radps) && p.yaw_rate_max_radps < 2.0,
            "yaw_rate_max_radps must be finite, > 0 and < 2 rad/s");
    require(finite_positive(p.yaw_rate_ref_slew_radps2), "yaw_rate_ref_slew_radps2 must be finite and > 0");
    require(finite_nonnegative(p.yaw_rate_kp_nm_s) && finite_nonnegative(p.yaw_rate_ki_nm) &&
                finite_nonnegative(p.yaw_rate_i_limit_nm),
            "yaw-rate gains and integral limit must be finite and >= 0");
    require(finite_nonnegative(p.surge_kp_n_s_per_m) && finite_nonnegative(p.surge_ki_n_per_m) &&
                finite_nonnegative(p.surge_i_limit_n),
            "surge gains and integral limit must be finite and >= 0");
    require(finite_positive(p.surge_ref_accel_mps2), "surge_ref_accel_mps2 must be finite and > 0");
    require(finite_positive(p.surge_ref_max_mps), "surge_ref_max_mps must be finite and > 0");
    require(std::isfinite(p.depth_ref_m), "depth_ref_m must be finite");
    require(finite_nonnegative(p.depth_kp_n_per_m) && finite_nonnegative(p.depth_ki_n_per_ms) &&
                finite_nonnegative(p.depth_kd_n_s_per_m) && finite_nonnegative(p.depth_i_limit_n) &&
                finite_nonnegative(p.depth_rate_filter_s),
            "depth gains and integral limit must be finite and >= 0");
    require(finite_nonnegative(p.surge_drag_lin_n_s_per_m) && finite_nonnegative(p.surge_drag_quad_n_s2_per_m2) &&
                finite_nonnegative(p.yaw_drag_lin_nm_s) && finite_nonnegative(p.yaw_drag_quad_nm_s2) &&
                finite_nonnegative(p.yaw_inertia_kgm2),
            "model coefficients must be finite and >= 0");
    require(std::isfinite(p.net_buoyancy_n), "net_buoyancy_n must be finite");
    require(finite_positive(p.surge_thruster_lever_m), "surge_thruster_lever_m must be finite and > 0");
    check_map(p.surge_map, "surge_map");
    check_map(p.heave_map, "heave_map");
}

void LowLevelControl::reset() {
    yaw_rate_ref_ = 0.0;
    yaw_int_ = 0.0;
    surge_ref_ = 0.0;
    surge_int_ = 0.0;
    depth_int_ = 0.0;
    depth_rate_ = 0.0;
    prev_depth_ = 0.0;
    has_prev_ = false;
}

dock::thruster_cmd_t LowLevelControl::step(int64_t utime, double heading_ref_rad, double surge_ref_mps,
                                           const dock::nav_estimate_t& nav, ControlDiagnostics* diag) {
    dock::thruster_cmd_t cmd{};
    cmd.utime = utime;
    const bool ok = std::isfinite(heading_ref_rad) && std::isfinite(surge_ref_mps) && std::isfinite(nav.heading_rad) &&
                    std::isfinite(nav.yaw_rate_radps) && std::isfinite(nav.surge_mps) && std::isfinite(nav.z_m) &&
                    std::isfinite(nav.current_x_mps) && std::isfinite(nav.current_y_mps);
    ControlDiagnostics d{};
    if (!ok) {
        if (diag != nullptr) {
            *diag = d;
        }
        return cmd;  // all setpoints 0, state kept
    }
    const double dt = p_.dt_s;
    const double psi = nav.heading_rad;

    // Heading -> yaw-rate reference: P, limited to r_max, slew-limited.
    const double r_cmd =
        clampd(p_.heading_kp_per_s * wrap_pi(heading_ref_rad - psi), -p_.yaw_rate_max_radps, p_.yaw_rate_max_radps);
    const double r_prev = yaw_rate_ref_;
    const double dr_max = p_.yaw_rate_ref_slew_radps2 * dt;
    const double r_ref =
        clampd(r_prev + clampd(r_cmd - r_prev, -dr_max, dr_max), -p_.yaw_rate_max_radps, p_.yaw_rate_max_radps);
    const double r_ref_dot = (r_ref - r_prev) / dt;

    // Yaw rate -> yaw moment: feed-forward (inertia and damping at the reference) + PI.
    const double e_r = r_ref - nav.yaw_rate_radps;
    const double n_ff = p_.yaw_inertia_kgm2 * r_ref_dot + p_.yaw_drag_lin_nm_s * r_ref +
                        p_.yaw_drag_quad_nm_s2 * r_ref * std::fabs(r_ref);
    const double yaw_int_lim = (p_.yaw_rate_ki_nm > 0.0) ? p_.yaw_rate_i_limit_nm / p_.yaw_rate_ki_nm : 0.0;
    const double yaw_int_new = clampd(yaw_int_ + e_r * dt, -yaw_int_lim, yaw_int_lim);
    const double n_dem = n_ff + p_.yaw_rate_kp_nm_s * e_r + p_.yaw_rate_ki_nm * yaw_int_new;

    // Surge over ground -> surge force: feed-forward from the drag at the speed through water the
    // reference implies (estimated current in the body frame), + PI on the speed over ground.
    const double u_target = clampd(surge_ref_mps, -p_.surge_ref_max_mps, p_.surge_ref_max_mps);
    const double du_max = p_.surge_ref_accel_mps2 * dt;
    const double u_ref = surge_ref_ + clampd(u_target - surge_ref_, -du_max, du_max);
    const double c = std::cos(psi);
    const double s = std::sin(psi);
    const double uc_body = nav.current_x_mps * c + nav.current_y_mps * s;
    const double ur_ref = u_ref - uc_body;
    const double ur_est = nav.surge_mps - uc_body;  // inflow of the surge thrusters
    const double x_ff =
        p_.surge_drag_lin_n_s_per_m * ur_ref + p_.surge_drag_quad_n_s2_per_m2 * ur_ref * std::fabs(ur_ref);
    const double e_u = u_ref - nav.surge_mps;
    const double surge_int_lim = (p_.surge_ki_n_per_m > 0.0) ? p_.surge_i_limit_n / p_.surge_ki_n_per_m : 0.0;
    const double surge_int_new = clampd(surge_int_ + e_u * dt, -surge_int_lim, surge_int_lim);
    const double x_dem = x_ff + p_.surge_kp_n_s_per_m * e_u + p_.surge_ki_n_per_m * surge_int_new;

    // Depth hold: buoyancy feed-forward + PID (derivative on the measured depth).
    const double z = nav.z_m;
    const double z_rate_raw = has_prev_ ? (z - prev_depth_) / dt : 0.0;
    const double z_rate = depth_rate_ + dt / (p_.depth_rate_filter_s + dt) * (z_rate_raw - depth_rate_);
    const double e_z = p_.depth_ref_m - z;
    const double depth_int_lim = (p_.depth_ki_n_per_ms > 0.0) ? p_.depth_i_limit_n / p_.depth_ki_n_per_ms : 0.0;
    const double depth_int_new = clampd(depth_int_ + e_z * dt, -depth_int_lim, depth_int_lim);
    const double z_dem = p_.net_buoyancy_n + p_.depth_kp_n_per_m * e_z + p_.depth_ki_n_per_ms * depth_int_new -
                         p_.depth_kd_n_s_per_m * z_rate;

    // Allocation: yaw ahead of surge on the port/stbd pair; heave alone.
    double thrust[3] = {0.0, 0.0, 0.0};
    double x_ach = 0.0;
    double n_ach = 0.0;
    const double fwd = p_.surge_map.max_fwd_at(ur_est);
    const double back = p_.surge_map.max_back_at(ur_est);
    allocate_surge_yaw(x_dem, n_dem, p_.surge_thruster_lever_m, fwd, back, thrust, &x_ach, &n_ach);
    thrust[2] = clampd(z_dem, -p_.heave_map.max_back_at(0.0), p_.heave_map.max_fwd_at(0.0));
    const double z_ach = thrust[2];

    // Anti-windup by conditional integration: keep the old integral when the allocation could not
    // give the demand and the error pushes further into that saturation.
    constexpr double kSatEps = 1e-9;
    const bool yaw_lim = std::fabs(n_dem - n_ach) > kSatEps;
    const bool surge_lim = std::fabs(x_dem - x_ach) > kSatEps;
    const bool heave_lim = std::fabs(z_dem - z_ach) > kSatEps;
    yaw_int_ = (yaw_lim && e_r * (n_dem - n_ach) > 0.0) ? yaw_int_ : yaw_int_new;
    surge_int_ = (surge_lim && e_u * (x_dem - x_ach) > 0.0) ? surge_int_ : surge_int_new;
    depth_int_ = (heave_lim && e_z * (z_dem - z_ach) > 0.0) ? depth_int_ : depth_int_new;
    yaw_rate_ref_ = r_ref;
    surge_ref_ = u_ref;
    prev_depth_ = z;
    depth_rate_ = z_rate;
    has_prev_ = true;

    cmd.setpoint[0] = p_.surge_map.setpoint_for(thrust[0], ur_est);
    cmd.setpoint[1] = p_.surge_map.setpoint_for(thrust[1], ur_est);
    cmd.setpoint[2] = p_.heave_map.setpoint_for(thrust[2], 0.0);

    if (diag != nullptr) {
        d.yaw_rate_ref_radps = r_ref;
        d.surge_ref_mps = u_ref;
        d.force_demand_n[0] = x_dem;
        d.force_demand_n[1] = n_dem;
        d.force_demand_n[2] = z_dem;
        d.force_achieved_n[0] = x_ach;
        d.force_achieved_n[1] = n_ach;
        d.force_achieved_n[2] = z_ach;
        for (int i = 0; i < 3; ++i) {
            d.thrust_n[i] = thrust[i];
        }
        d.yaw_limited = yaw_lim;
        d.surge_limited = surge_lim;
        d.heave_limited = heave_lim;
        *diag = d;
    }
    return cmd;
}

}  // namespace sil
