#include "sil/plant/thrusters.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "sil/base/param_check.hpp"

namespace sil {

namespace {
const ParamCheck require{"ThrusterParams"};
}  // namespace

void validate(const ThrusterParams& p) {
    for (double c : p.position_m) {
        require(std::isfinite(c), "position_m must be finite");
    }
    const double n2 = p.axis[0] * p.axis[0] + p.axis[1] * p.axis[1] + p.axis[2] * p.axis[2];
    require(std::isfinite(n2) && std::fabs(n2 - 1.0) < 1e-9, "axis must be a unit vector");
    require(std::isfinite(p.diameter_m) && p.diameter_m > 0.0, "diameter_m must be > 0");
    require(std::isfinite(p.kt_forward) && p.kt_forward > 0.0, "kt_forward must be > 0");
    require(std::isfinite(p.kt_backward) && p.kt_backward > 0.0, "kt_backward must be > 0");
    require(std::isfinite(p.max_rps) && p.max_rps > 0.0, "max_rps must be > 0");
    require(std::isfinite(p.time_constant_s) && p.time_constant_s > 0.0, "time_constant_s must be > 0");
}

double propeller_thrust_n(const ThrusterParams& p, double rho_kgpm3, double n_rps, double inflow_mps) {
    const double kt = (n_rps >= 0.0) ? p.kt_forward : p.kt_backward;
    const double d = p.diameter_m;
    return rho_kgpm3 * d * d * d * kt * std::fabs(n_rps) * (d * n_rps - inflow_mps);
}

Thrusters::Thrusters(const std::array<ThrusterParams, 3>& params, double rho_kgpm3) : params_(params), rho_(rho_kgpm3) {
    for (const ThrusterParams& p : params_) {
        validate(p);
    }
    if (!(std::isfinite(rho_kgpm3) && rho_kgpm3 > 0.0)) {
        throw std::invalid_argument("Thrusters: rho_kgpm3 must be > 0");
    }
    reset();
}

void Thrusters::reset() { state_ = ThrusterState{}; }

Eigen::Matrix<double, 6, 1> Thrusters::step(double dt_s, const std::array<double, 3>& setpoints,
                                            const Eigen::Matrix<double, 6, 1>& nu_r) {
    if (!(std::isfinite(dt_s) && dt_s > 0.0)) {
        throw std::invalid_argument("Thrusters::step: dt_s must be finite and > 0");
    }
    if (dt_s != cached_dt_s_) {  // exact first-order discretisation, recomputed only when dt changes
        for (int i = 0; i < kThrusterCount; ++i) {
            cached_alpha_[i] = 1.0 - std::exp(-dt_s / params_[i].time_constant_s);
        }
        cached_dt_s_ = dt_s;
    }
    Eigen::Matrix<double, 6, 1> wrench = Eigen::Matrix<double, 6, 1>::Zero();
    const Eigen::Vector3d v_r = nu_r.head<3>();
    const Eigen::Vector3d w = nu_r.tail<3>();
    for (int i = 0; i < kThrusterCount; ++i) {
        const double s = setpoints[i];
        if (!std::isfinite(s)) {
            throw std::invalid_argument("Thrusters::step: setpoint " + std::to_string(i) + " is not finite");
        }
        const double sc = s > 1.0 ? 1.0 : (s < -1.0 ? -1.0 : s);
        const ThrusterParams& p = params_[i];
        state_.setpoint[i] = sc;
        const double n_cmd = sc * p.max_rps;
        state_.rotor_rps[i] += (n_cmd - state_.rotor_rps[i]) * cached_alpha_[i];
        const Eigen::Vector3d r(p.position_m[0], p.position_m[1], p.position_m[2]);
        const Eigen::Vector3d a(p.axis[0], p.axis[1], p.axis[2]);
        // Water velocity past the thruster seen from the vehicle: the thruster moves at v_r + w x r
        // through the water, so the axial inflow is the component of that along the axis.
        const double inflow = a.dot(v_r + w.cross(r));
        const double t = propeller_thrust_n(p, rho_, state_.rotor_rps[i], inflow);
        state_.thrust_n[i] = t;
        const Eigen::Vector3d f = t * a;
        wrench.head<3>() += f;
        wrench.tail<3>() += r.cross(f);
    }
    state_.surge_force_n = wrench[0];
    state_.heave_force_n = wrench[2];
    state_.yaw_moment_nm = wrench[5];
    return wrench;
}

}  // namespace sil
