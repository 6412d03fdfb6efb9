// The three thrusters of the Sparus II: inflow-dependent propeller thrust, saturation and
// first-order rotor dynamics. Units SI; rotor speed n in rev/s.
//
// Thrust model (Stonefish-style, see docs/plant.md):
//   T = rho * D^3 * kT * |n| * (D * n - u_a)
// with kT = kT_forward for n >= 0 and kT_backward for n < 0, u_a the axial inflow speed (water
// velocity relative to the thruster along its axis, positive when the thruster moves along +axis).
// Rotor: dn/dt = (n_cmd - n) / tau, n_cmd = clamp(setpoint, -1, 1) * n_max (exact discretisation).
#pragma once

#include <array>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace sil {

/// Index of each thruster in setpoint / state arrays (as in dock::thruster_cmd_t).
enum ThrusterIndex : int { kThrusterPort = 0, kThrusterStarboard = 1, kThrusterHeave = 2 };
constexpr int kThrusterCount = 3;

/// One thruster: mounting and propeller. Defaults: none (see sil::sparus2_params()).
struct ThrusterParams {
    std::array<double, 3> position_m{};  ///< propeller position in the body frame (x fwd, y stbd, z down) [m]
    std::array<double, 3> axis{};        ///< unit thrust direction for n > 0, body frame [1]
    double diameter_m = 0.0;             ///< propeller diameter D [m]
    double kt_forward = 0.0;             ///< thrust coefficient for n >= 0 [1]
    double kt_backward = 0.0;            ///< thrust coefficient for n < 0 [1]
    double max_rps = 0.0;                ///< rotor speed at setpoint 1 (saturation) [rev/s]
    double time_constant_s = 0.0;        ///< first-order rotor time constant tau [s] (> 0)
};

/// Throws std::invalid_argument naming the bad field.
void validate(const ThrusterParams& p);

/// Thrust [N] of one propeller at rotor speed n [rev/s] and axial inflow u_a [m/s].
double propeller_thrust_n(const ThrusterParams& p, double rho_kgpm3, double n_rps, double inflow_mps);

/// Rotor states of the three thrusters and the wrench they put on the vehicle.
struct ThrusterState {
    std::array<double, 3> setpoint{};   ///< last setpoint after clamping to -1..1 [1]
    std::array<double, 3> rotor_rps{};  ///< rotor speeds [rev/s]
    std::array<double, 3> thrust_n{};   ///< thrust along each axis [N]
    double surge_force_n = 0.0;         ///< summed force along body x [N]
    double yaw_moment_nm = 0.0;         ///< summed moment about body z [N m]
    double heave_force_n = 0.0;         ///< summed force along body z [N]
};

class Thrusters {
  public:
    Thrusters(const std::array<ThrusterParams, 3>& params, double rho_kgpm3);

    /// Rotors stopped, zero thrust.
    void reset();

    /// Advances the rotors by dt_s towards the clamped setpoints (non-finite setpoint: throws
    /// std::invalid_argument), then computes the thrust from the new rotor speeds and the water
    /// velocity nu_r (body frame, relative to the water: u,v,w,p,q,r). Returns the body wrench
    /// (Fx, Fy, Fz, Mx, My, Mz) about the body origin (the CG).
    Eigen::Matrix<double, 6, 1> step(double dt_s, const std::array<double, 3>& setpoints,
                                     const Eigen::Matrix<double, 6, 1>& nu_r);

    const ThrusterState& state() const { return state_; }
    const std::array<ThrusterParams, 3>& params() const { return params_; }

  private:
    std::array<ThrusterParams, 3> params_;
    double rho_;
    ThrusterState state_;
    double cached_dt_s_ = -1.0;
    std::array<double, 3> cached_alpha_{};
};

}  // namespace sil
