// Low-level control of the vehicle side, in the style of COLA2 (the architecture the survey ran):
// a cascade heading -> yaw-rate reference -> yaw moment, a surge-velocity loop -> surge force and a
// depth hold -> heave force, each with feed-forward from the controller's model of the vehicle and
// integral anti-windup, then allocation to the three thrusters with the yaw moment kept ahead of
// surge, and the inversion of the thrusters' static map into normalised setpoints -1..1.
//
// Gains, rates and their sources: docs/parameters.md. Frames: docs/conventions.md (body x
// forward, y starboard, z down; heading from +x towards +y).
#pragma once

#include <cstdint>

#include <dock/nav_estimate_t.hpp>
#include <dock/thruster_cmd_t.hpp>

namespace sil {

/// The controller's copy of one thruster's static map (rotor speed settled, Stonefish form
/// T = rho D^3 kT |n| (D n - u_a), n = setpoint * n_max), written as
/// T(s, u_a) = T_max * s|s| - K_in * |s| * u_a with T_max = rho D^4 kT n_max^2 and
/// K_in = rho D^3 kT n_max, separate coefficients forward (s > 0) and backward (s < 0).
struct ThrusterStaticMap {
    double max_thrust_fwd_n = 130.2;            ///< thrust at s = +1, zero inflow [N]
    double max_thrust_back_n = 54.7;            ///< |thrust| at s = -1, zero inflow [N]
    double inflow_coeff_fwd_ns_per_m = 24.4;    ///< K_in forward [N s/m]
    double inflow_coeff_back_ns_per_m = 10.25;  ///< K_in backward [N s/m]

    /// Thrust [N] of setpoint s (clamped to -1..1) with axial inflow u_a [m/s].
    double thrust(double setpoint, double inflow_mps) const;
    /// Setpoint in -1..1 that gives thrust_n at inflow u_a (saturated at the ends of the map).
    double setpoint_for(double thrust_n, double inflow_mps) const;
    /// Largest forward / backward thrust the map can give at inflow u_a [N] (both >= 0).
    double max_fwd_at(double inflow_mps) const;
    double max_back_at(double inflow_mps) const;
};

/// Every number of the controller (units in the names). Defaults: docs/parameters.md.
struct LowLevelControlParams {
    double dt_s = 0.10;  ///< control period (10 Hz) [s]

    // heading -> yaw-rate reference (P, limited)
    double heading_kp_per_s = 0.8;     ///< r_ref = kp * wrap(psi_ref - psi) [1/s]
    double yaw_rate_max_radps = 0.20;  ///< r_max: |r_ref| <= r_max; the touchdown law gets the same value [rad/s]
    double yaw_rate_ref_slew_radps2 =
        0.10;  ///< slew limit of r_ref (keeps the rate loop from overshooting r_max) [rad/s^2]

    // yaw rate -> yaw moment (PI + feed-forward, anti-windup)
    double yaw_rate_kp_nm_s = 40.0;    ///< [N m / (rad/s)]
    double yaw_rate_ki_nm = 5.0;       ///< [N m / rad]
    double yaw_rate_i_limit_nm = 8.0;  ///< |ki * integral| limit [N m]

    // surge velocity over ground -> surge force (PI + feed-forward, anti-windup)
    double surge_kp_n_s_per_m = 60.0;    ///< [N / (m/s)]
    double surge_ki_n_per_m = 15.0;      ///< [N / m]
    double surge_i_limit_n = 40.0;       ///< |ki * integral| limit [N]
    double surge_ref_accel_mps2 = 0.15;  ///< slew limit of the surge reference [m/s^2]
    double surge_ref_max_mps = 1.5;      ///< |surge reference| is clamped to this [m/s]

    // depth hold with the heave thruster (PID + buoyancy feed-forward)
    double depth_ref_m = 0.0;          ///< depth of the station axis [m]
    double depth_kp_n_per_m = 30.0;    ///< [N/m]
    double depth_ki_n_per_ms = 3.0;    ///< [N/(m s)]
    double depth_kd_n_s_per_m = 60.0;  ///< [N s/m] on the low-passed depth rate
    double depth_rate_filter_s = 1.0;  ///< time constant of the first-order low-pass on the depth rate
                                       ///< (the estimate carries no heave velocity; the depth sensor is noisy) [s]
    double depth_i_limit_n = 15.0;     ///< |ki * integral| limit [N]

    // the controller's model of the vehicle (feed-forward and allocation)
    double surge_drag_lin_n_s_per_m = 0.0;      ///< linear surge drag X = d1 u_r + d2 u_r|u_r| [N/(m/s)]
    double surge_drag_quad_n_s2_per_m2 = 78.0;  ///< quadratic surge drag [N/(m/s)^2]
    double yaw_drag_lin_nm_s = 2.0;             ///< linear yaw damping [N m/(rad/s)]
    double yaw_drag_quad_nm_s2 = 20.0;          ///< quadratic yaw damping [N m/(rad/s)^2]
    double yaw_inertia_kgm2 = 20.0;             ///< rigid + added yaw inertia (feed-forward of dr_ref/dt) [kg m^2]
    double net_buoyancy_n = 5.5;                ///< buoyancy minus weight, upwards (> 0: floats) [N]
    double surge_thruster_lever_m = 0.167;      ///< |y| of the port/stbd surge thrusters [m]
    ThrusterStaticMap surge_map{};              ///< port and starboard surge thrusters
    ThrusterStaticMap heave_map{100.2, 51.9, 18.8, 9.7};  ///< heave thruster (thrust along +z, down)
};

/// What one control step did (for logs and tests).
struct ControlDiagnostics {
    double yaw_rate_ref_radps = 0.0;         ///< r_ref after the P, limit and slew
    double surge_ref_mps = 0.0;              ///< surge reference after clamp and slew
    double force_demand_n[3] = {0, 0, 0};    ///< demanded (X surge [N], N yaw [N m], Z heave [N])
    double force_achieved_n[3] = {0, 0, 0};  ///< what the allocation can give (same order)
    double thrust_n[3] = {0, 0, 0};          ///< per-thruster thrust (port, stbd, heave) [N]
    bool yaw_limited = false;                ///< the yaw moment could not be honoured in full
    bool surge_limited = false;              ///< surge was reduced (saturation or yaw priority)
    bool heave_limited = false;
};

/// Thrust allocation of the two surge thrusters (yaw kept ahead of surge). Given a surge force X
/// and a yaw moment N, the port/stbd thrusts are X/2 +- N/(2 l). If the pair saturates, the
/// differential d = N/(2 l) is kept (clamped only to what the pair can give at all,
/// |d| <= (T_fwd + T_back)/2), and the common part X/2 is reduced into
/// [-T_back + |d|, T_fwd - |d|]. Writes thrust[0] (port), thrust[1] (stbd); returns achieved X, N.
void allocate_surge_yaw(double surge_n, double yaw_nm, double lever_m, double max_fwd_n, double max_back_n,
                        double thrust_out[2], double* surge_achieved_n, double* yaw_achieved_nm);

/// The cascade. Fixed step dt_s; reset() clears integrators and filters.
class LowLevelControl {
  public:
    /// Throws std::invalid_argument for non-finite, non-positive or inconsistent parameters.
    explicit LowLevelControl(const LowLevelControlParams& params);

    void reset();

    /// One control step at estimate `nav` towards heading_ref_rad / surge_ref_mps (over ground,
    /// body x). Returns the setpoints stamped with utime; fills diag if not null. Non-finite
    /// references or estimate: the output is all-zero setpoints and the state is kept.
    dock::thruster_cmd_t step(int64_t utime, double heading_ref_rad, double surge_ref_mps,
                              const dock::nav_estimate_t& nav, ControlDiagnostics* diag = nullptr);

    const LowLevelControlParams& params() const { return p_; }

  private:
    LowLevelControlParams p_;
    double yaw_rate_ref_ = 0.0;
    double yaw_int_ = 0.0;  // integral of the yaw-rate error [rad]
    double surge_ref_ = 0.0;
    double surge_int_ = 0.0;   // integral of the surge error [m]
    double depth_int_ = 0.0;   // integral of the depth error [m s]
    double depth_rate_ = 0.0;  // low-passed depth rate [m/s]
    double prev_depth_ = 0.0;
    bool has_prev_ = false;
};

}  // namespace sil
