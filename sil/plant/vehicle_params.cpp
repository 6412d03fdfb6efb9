#include "sil/plant/vehicle_params.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "sil/base/angle.hpp"
#include "sil/base/param_check.hpp"

namespace sil {

namespace {
const ParamCheck require{"VehicleParams"};
bool non_negative(double x) { return std::isfinite(x) && x >= 0.0; }
}  // namespace

void validate(const VehicleParams& p) {
    require(finite_positive(p.rho_kgpm3), "rho_kgpm3 must be > 0");
    require(finite_positive(p.gravity_mps2), "gravity_mps2 must be > 0");
    require(finite_positive(p.mass_kg), "mass_kg must be > 0");
    for (double i : p.inertia_kgm2) {
        require(finite_positive(i), "inertia_kgm2 must be > 0");
    }
    require(finite_positive(p.length_m), "length_m must be > 0");
    require(finite_positive(p.hull_radius_m) && 2.0 * p.hull_radius_m < p.length_m,
            "hull_radius_m must be > 0 and below length_m / 2");
    require(std::isfinite(p.net_buoyancy_n), "net_buoyancy_n must be finite");
    require(p.buoyancy_n() > 0.0, "buoyancy (weight + net_buoyancy_n) must be > 0");
    require(non_negative(p.cb_above_cg_m), "cb_above_cg_m must be >= 0");
    for (double a : p.added_mass) {
        require(non_negative(a), "added_mass entries must be >= 0");
    }
    for (double d : p.linear_damping) {
        require(non_negative(d), "linear_damping entries must be >= 0");
    }
    require(non_negative(p.surge_quadratic_damping), "surge_quadratic_damping must be >= 0");
    require(non_negative(p.roll_quadratic_damping), "roll_quadratic_damping must be >= 0");
    require(non_negative(p.crossflow_cd), "crossflow_cd must be >= 0");
    require(p.crossflow_strips >= 1 && p.crossflow_strips <= 64, "crossflow_strips must be 1..64");
    require(std::isfinite(p.stern_lift_x_m) && std::fabs(p.stern_lift_x_m) <= p.length_m,
            "stern_lift_x_m must lie on the hull");
    require(non_negative(p.stern_lift_kgpm), "stern_lift_kgpm must be >= 0");
    for (const ThrusterParams& t : p.thrusters) {
        validate(t);
    }
    require(finite_positive(p.max_surge_speed_mps), "max_surge_speed_mps must be > 0");
}

double lamb_k1_prolate_spheroid(double a_m, double b_m) {
    if (!(finite_positive(a_m) && finite_positive(b_m) && a_m > b_m)) {
        throw std::invalid_argument("lamb_k1_prolate_spheroid: need a > b > 0");
    }
    const double e2 = 1.0 - (b_m / a_m) * (b_m / a_m);
    const double e = std::sqrt(e2);
    const double alpha0 = 2.0 * (1.0 - e2) / (e2 * e) * (0.5 * std::log((1.0 + e) / (1.0 - e)) - e);
    return alpha0 / (2.0 - alpha0);
}

double calibrate_surge_drag(const VehicleParams& p) {
    const double u = p.max_surge_speed_mps;
    if (!finite_positive(u)) {
        throw std::invalid_argument("calibrate_surge_drag: max_surge_speed_mps must be > 0");
    }
    double thrust = 0.0;
    for (int i = kThrusterPort; i <= kThrusterStarboard; ++i) {
        const ThrusterParams& t = p.thrusters[i];
        validate(t);
        // Steady straight motion: inflow along the surge axis equals the surge speed through water.
        thrust += t.axis[0] * propeller_thrust_n(t, p.rho_kgpm3, t.max_rps, t.axis[0] * u);
    }
    const double xuu = (thrust - p.linear_damping[0] * u) / (u * u);
    if (!(std::isfinite(xuu) && xuu > 0.0)) {
        throw std::invalid_argument("calibrate_surge_drag: full thrust at max_surge_speed_mps does not exceed the "
                                    "linear surge damping; no positive X_|u|u balances it");
    }
    return xuu;
}

VehicleParams sparus2_params() {
    VehicleParams p;
    p.rho_kgpm3 = 1025.0;  // sea water (assumption; Stonefish's scene uses 1000)
    p.gravity_mps2 = 9.81;
    p.mass_kg = 52.0;                   // survey Table 3 (weight in air)
    p.inertia_kgm2 = {0.47, 6.1, 6.1};  // Stonefish sparus2.scn, computed from its parts
    p.length_m = 1.6;                   // Table 3
    p.hull_radius_m = 0.115;            // Table 3: hull diameter 230 mm
    p.net_buoyancy_n = 5.5;             // Stonefish sparus2.scn: slightly positive
    p.cb_above_cg_m = 0.04;             // Stonefish sparus2.scn: CB about 4 cm above CG

    const double r = p.hull_radius_m;
    const double len = p.length_m;
    const double slender = p.rho_kgpm3 * kPi * r * r * len;                            // rho pi r^2 L [kg]
    p.added_mass[0] = lamb_k1_prolate_spheroid(0.5 * len, r) * p.displaced_mass_kg();  // X_udot
    p.added_mass[1] = slender;                     // Y_vdot (slender-body strip theory)
    p.added_mass[2] = slender;                     // Z_wdot
    p.added_mass[3] = 0.0;                         // K_pdot: body of revolution
    p.added_mass[4] = slender * len * len / 12.0;  // M_qdot = rho pi r^2 L^3 / 12
    p.added_mass[5] = slender * len * len / 12.0;  // N_rdot

    p.linear_damping = {5.0, 10.0, 10.0, 2.0, 5.0, 5.0};  // assumption (low-speed viscous floor)
    p.roll_quadratic_damping = 0.5;                       // assumption
    p.crossflow_cd = 1.2;                                 // circular cylinder, subcritical Re (Hoerner)
    p.crossflow_strips = 16;

    // Stern lift sized to 1.25 x the slender-body Munk moment (A_vv - A_uu) u v, so the finless hull
    // is statically stable in pitch (no pitch actuator) and yaw, as the real vehicle runs straight.
    p.stern_lift_x_m = -0.573;  // the surge-thruster nacelles' station
    p.stern_lift_kgpm = 1.25 * (p.added_mass[1] - p.added_mass[0]) / std::fabs(p.stern_lift_x_m);

    const double n_max = 4000.0 / 60.0;  // Stonefish: max 4000 rpm
    const double tau = 0.2;              // rotor time constant: assumption
    ThrusterParams port;
    port.position_m = {-0.573, -0.167, 0.0};
    port.axis = {1.0, 0.0, 0.0};
    port.diameter_m = 0.08;
    port.kt_forward = 0.698;
    port.kt_backward = 0.293;
    port.max_rps = n_max;
    port.time_constant_s = tau;
    ThrusterParams stbd = port;
    stbd.position_m = {-0.573, 0.167, 0.0};
    ThrusterParams heave = port;
    heave.position_m = {0.0, 0.0, 0.07};
    heave.axis = {0.0, 0.0, 1.0};
    heave.kt_forward = 0.537;
    heave.kt_backward = 0.278;
    p.thrusters = {port, stbd, heave};

    p.max_surge_speed_mps = 1.54;  // Table 3: 3 kn
    p.surge_quadratic_damping = calibrate_surge_drag(p);
    validate(p);
    return p;
}

}  // namespace sil
