// Fossen-form hydrodynamics of the Sparus II (Fossen 2011, Ch. 6-10), in the body frame at the CG:
//
//   (M_RB + M_A) nu_r_dot + C_RB(nu_r) nu_r + C_A(nu_r) nu_r + D(nu_r) nu_r + g(R) = tau
//
// with nu_r = nu - [R^T v_c; 0] the velocity relative to a uniform, constant, irrotational
// current v_c. C_RB is parametrised independently of the linear velocity (Fossen Property 8.1),
// so M_RB nu_dot + C_RB(nu) nu = M_RB nu_r_dot + C_RB(nu_r) nu_r exactly, and the ground-frame
// rigid-body dynamics the ODE body integrates follow from nu_r_dot. See docs/plant.md.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "sil/plant/vehicle_params.hpp"

namespace sil {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

class Hydrodynamics {
  public:
    /// Validates the parameters (std::invalid_argument) and precomputes the matrices.
    explicit Hydrodynamics(const VehicleParams& params);

    /// The hydrodynamic + restoring wrench on the vehicle, body frame about the CG:
    ///   -C_A(nu_r) nu_r - D(nu_r) nu_r + stern lift - g(R)
    /// R_db rotates body vectors into {D} (z down). Pure function of its arguments.
    Vector6d wrench(const Vector6d& nu_r, const Eigen::Matrix3d& R_db) const;

    /// Relative acceleration nu_r_dot = M^-1 (tau_ext + wrench(nu_r, R) - C_RB(nu_r) nu_r),
    /// M = M_RB + M_A: the added mass acts as inertia.
    Vector6d relative_acceleration(const Vector6d& nu_r, const Eigen::Matrix3d& R_db, const Vector6d& tau_ext) const;

    /// The wrench (body frame, about the CG) to put on an ODE body of mass m and inertia I with
    /// ODE's gyroscopic term OFF (dBodySetGyroscopicMode(b, 0)), so that it accelerates as the
    /// full model says: [m (v_r_dot + w x v_r); I w_dot]. ODE then integrates m a_D = R f and
    /// I_D w_dot_D = R t, i.e. exactly nu_dot of the model (Fossen Property 8.1 for the current).
    Vector6d rigid_body_wrench(const Vector6d& nu_r, const Vector6d& nu_r_dot) const;

    /// C_RB(nu) nu = [m w x v; w x (I w)].
    Vector6d rigid_coriolis(const Vector6d& nu) const;

    const Matrix6d& mass_rigid() const { return m_rb_; }
    const Matrix6d& mass_added() const { return m_a_; }
    const Matrix6d& mass_total_inverse() const { return m_inv_; }
    const VehicleParams& params() const { return p_; }

  private:
    VehicleParams p_;
    Matrix6d m_rb_;
    Matrix6d m_a_;
    Matrix6d m_inv_;
    Eigen::Vector3d a_lin_;  // diag of the translational added mass
    Eigen::Vector3d a_rot_;  // diag of the rotational added mass
    Eigen::Vector3d i_rb_;   // principal rigid inertia
    double strip_coeff_;     // 0.5 rho Cd D dx per strip [kg/m^2 * m]
    double strip_x_[64];
    double weight_;
    double buoyancy_;
};

}  // namespace sil
