// The set-up shared by every run: see sil/run/scenario.hpp and docs/sil-loop.md.
#include "sil/run/scenario.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "sil/base/angle.hpp"
#include "sil/vehicle/law_settings.hpp"

namespace sil {

double level_dock_speed_mps(int level) {
    switch (level) {
    case 1: return 1.0;  // survey Section V-A
    case 2: return 1.0;  // V-B
    case 3: return 0.3;  // V-C
    default: break;
    }
    throw std::invalid_argument("level must be 1, 2 or 3 (got " + std::to_string(level) + ")");
}

double automatic_time_limit_s(double distance_m, double dock_speed_mps) {
    if (!(std::isfinite(distance_m) && distance_m >= 0.0 && std::isfinite(dock_speed_mps) && dock_speed_mps > 0.0)) {
        throw std::invalid_argument("automatic_time_limit_s: need a finite distance >= 0 and a docking speed > 0");
    }
    return distance_m / dock_speed_mps * time_limit::kTimeLimitFactor + time_limit::kTimeLimitMarginS;
}

double spec_automatic_time_limit_s(const RunSpec& spec, double distance_m, double dock_speed_mps) {
    const double base = automatic_time_limit_s(distance_m, dock_speed_mps);
    if (spec.supervisor.empty()) {
        if (!spec.supervisor_settings.empty()) throw std::invalid_argument("supervisor settings without a supervisor");
        return base;
    }
    if (spec.supervisor != kGoAroundName) {
        throw std::invalid_argument("supervisor must be '' or 'go-around' (got '" + spec.supervisor + "')");
    }
    const SupervisorPlan plan = supervisor_plan(spec.supervisor_settings);
    const double per_attempt_s =
        dock_speed_mps / plan.stop_decel_mps2 + kPi / plan.turn_rate_radps + 2.0 * plan.standoff_m / dock_speed_mps;
    return base + static_cast<double>(plan.max_attempts - 1) * time_limit::kTimeLimitFactor * per_attempt_s;
}

int protocol_current_index(double current_x_mps, double current_y_mps) {
    const auto axis_index = [](double c) -> int {
        if (!std::isfinite(c)) {
            return -1;
        }
        const long i = std::lround((c + 0.4) / 0.1);
        if (i < 0 || i > 8) {
            return -1;
        }
        const double on_grid = -0.4 + 0.1 * static_cast<double>(i);
        return (std::fabs(on_grid - c) <= 1e-9) ? static_cast<int>(i) : -1;
    };
    const int iu = axis_index(current_x_mps);
    const int iv = axis_index(current_y_mps);
    return (iu < 0 || iv < 0) ? -1 : iu * 9 + iv;
}

LowLevelControlParams controller_params_for(const VehicleParams& v, double control_period_s) {
    validate(v);
    LowLevelControlParams p;
    p.dt_s = control_period_s;
    p.surge_drag_lin_n_s_per_m = v.linear_damping[0];
    p.surge_drag_quad_n_s2_per_m2 = v.surge_quadratic_damping;
    p.yaw_drag_lin_nm_s = v.linear_damping[5];
    // Cross-flow drag of the hull turning in place: moment = 0.5 rho Cd (2 r) r|r| * int |x|^3 dx
    // over the length, int_{-L/2}^{L/2} |x|^3 dx = L^4 / 32.
    const double len = v.length_m;
    p.yaw_drag_quad_nm_s2 = 0.5 * v.rho_kgpm3 * v.crossflow_cd * 2.0 * v.hull_radius_m * len * len * len * len / 32.0;
    p.yaw_inertia_kgm2 = v.inertia_kgm2[2] + v.added_mass[5];
    p.net_buoyancy_n = v.net_buoyancy_n;
    p.surge_thruster_lever_m = std::fabs(v.thrusters[kThrusterPort].position_m[1]);
    // Static map of a propeller T = rho D^3 kT |n| (D n - u_a) with n = s n_max:
    //   T_max = rho D^4 kT n_max^2, K_in = rho D^3 kT n_max.
    const auto map_of = [&v](const ThrusterParams& t) {
        ThrusterStaticMap m;
        const double d3 = t.diameter_m * t.diameter_m * t.diameter_m;
        m.max_thrust_fwd_n = v.rho_kgpm3 * d3 * t.diameter_m * t.kt_forward * t.max_rps * t.max_rps;
        m.max_thrust_back_n = v.rho_kgpm3 * d3 * t.diameter_m * t.kt_backward * t.max_rps * t.max_rps;
        m.inflow_coeff_fwd_ns_per_m = v.rho_kgpm3 * d3 * t.kt_forward * t.max_rps;
        m.inflow_coeff_back_ns_per_m = v.rho_kgpm3 * d3 * t.kt_backward * t.max_rps;
        return m;
    };
    p.surge_map = map_of(v.thrusters[kThrusterPort]);
    p.heave_map = map_of(v.thrusters[kThrusterHeave]);
    return p;
}

}  // namespace sil
