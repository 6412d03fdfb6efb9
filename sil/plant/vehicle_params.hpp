// Parameters of the Sparus II plant: rigid body, added mass, damping, restoring, thrusters.
// Every number, its unit and its source: docs/parameters.md. Defaults: sil::sparus2_params().
//
// Body frame {B}: origin at the centre of gravity (CG), x forward along the hull axis, y starboard,
// z down (Fossen's convention). All coefficients are stored as positive magnitudes; the signs are
// applied in sil::Hydrodynamics (forces oppose the motion).
#pragma once

#include <array>

#include "sil/plant/thrusters.hpp"

namespace sil {

struct VehicleParams {
    // Environment
    double rho_kgpm3 = 0.0;     ///< water density [kg/m^3]
    double gravity_mps2 = 0.0;  ///< gravitational acceleration [m/s^2]
    // Rigid body and hull
    double mass_kg = 0.0;                  ///< mass in air m [kg]
    std::array<double, 3> inertia_kgm2{};  ///< principal rigid-body inertia about the CG (Ixx, Iyy, Izz) [kg m^2]
    double length_m = 0.0;                 ///< hull length L (nose at x = +L/2) [m]
    double hull_radius_m = 0.0;            ///< hull radius r [m]
    // Restoring
    double net_buoyancy_n = 0.0;  ///< B - W (> 0: the vehicle floats up) [N]
    double cb_above_cg_m = 0.0;   ///< centre of buoyancy above the CG (BG) [m]
    // Added mass (diagonal of M_A, positive): X_udot, Y_vdot, Z_wdot [kg], K_pdot, M_qdot, N_rdot [kg m^2]
    std::array<double, 6> added_mass{};
    // Linear damping (diagonal of D_l, positive): X_u, Y_v, Z_w [N s/m], K_p, M_q, N_r [N m s]
    std::array<double, 6> linear_damping{};
    double surge_quadratic_damping = 0.0;  ///< X_|u|u [N s^2/m^2], calibrated (see calibrate_surge_drag)
    double roll_quadratic_damping = 0.0;   ///< K_|p|p [N m s^2]
    double crossflow_cd = 0.0;             ///< cross-flow drag coefficient of the hull cylinder [1]
    int crossflow_strips = 0;              ///< strips of the cross-flow integral over the hull [count]
    // Stern lift (hull afterbody + thruster nacelles), counteracting the Munk moment
    double stern_lift_x_m = 0.0;   ///< body x of the stern lift's point of action [m] (< 0)
    double stern_lift_kgpm = 0.0;  ///< lift coefficient k: Y = -k |u| v_s, Z = -k |u| w_s [kg/m]
    // Thrusters (index as sil::ThrusterIndex)
    std::array<ThrusterParams, 3> thrusters{};
    // Calibration target
    double max_surge_speed_mps = 0.0;  ///< steady surge speed at full forward thrust in still water [m/s]

    double weight_n() const { return mass_kg * gravity_mps2; }
    double buoyancy_n() const { return weight_n() + net_buoyancy_n; }
    double displaced_mass_kg() const { return buoyancy_n() / gravity_mps2; }
};

/// Throws std::invalid_argument naming the first bad field.
void validate(const VehicleParams& p);

/// Lamb's longitudinal added-mass coefficient k1 of a prolate spheroid with semi-axes a > b
/// (Fossen, Handbook of Marine Craft Hydrodynamics and Motion Control, 2011, Sec. 6.3.2).
double lamb_k1_prolate_spheroid(double a_m, double b_m);

/// Solves the still-water steady surge balance at full forward rotor speed for X_|u|u:
///   sum of surge thrusters T(n_max, u_a = U) = X_u U + X_|u|u U^2,   U = p.max_surge_speed_mps
/// (no trial runs: the equation is linear in X_|u|u). Throws std::invalid_argument if the thrust
/// at U cannot balance the linear damping alone (X_|u|u would be <= 0).
double calibrate_surge_drag(const VehicleParams& p);

/// The Sparus II with every default of docs/parameters.md, surge drag calibrated.
VehicleParams sparus2_params();

}  // namespace sil
