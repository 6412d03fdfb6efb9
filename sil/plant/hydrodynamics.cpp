#include "sil/plant/hydrodynamics.hpp"

#include <cmath>

#include <Eigen/LU>

namespace sil {

Hydrodynamics::Hydrodynamics(const VehicleParams& params) : p_(params) {
    validate(p_);
    m_rb_.setZero();
    m_rb_(0, 0) = m_rb_(1, 1) = m_rb_(2, 2) = p_.mass_kg;
    for (int i = 0; i < 3; ++i) {
        m_rb_(3 + i, 3 + i) = p_.inertia_kgm2[i];
        i_rb_[i] = p_.inertia_kgm2[i];
    }
    m_a_.setZero();
    for (int i = 0; i < 6; ++i) {
        m_a_(i, i) = p_.added_mass[i];
    }
    a_lin_ = Eigen::Vector3d(p_.added_mass[0], p_.added_mass[1], p_.added_mass[2]);
    a_rot_ = Eigen::Vector3d(p_.added_mass[3], p_.added_mass[4], p_.added_mass[5]);
    m_inv_ = (m_rb_ + m_a_).inverse();
    const int n = p_.crossflow_strips;
    const double dx = p_.length_m / n;
    strip_coeff_ = 0.5 * p_.rho_kgpm3 * p_.crossflow_cd * (2.0 * p_.hull_radius_m) * dx;
    for (int i = 0; i < 64; ++i) {
        strip_x_[i] = (i < n) ? (-0.5 * p_.length_m + (i + 0.5) * dx) : 0.0;
    }
    weight_ = p_.weight_n();
    buoyancy_ = p_.buoyancy_n();
}

Vector6d Hydrodynamics::rigid_coriolis(const Vector6d& nu) const {
    const Eigen::Vector3d v = nu.head<3>();
    const Eigen::Vector3d w = nu.tail<3>();
    Vector6d c;
    c.head<3>() = p_.mass_kg * w.cross(v);
    c.tail<3>() = w.cross(i_rb_.cwiseProduct(w));
    return c;
}

Vector6d Hydrodynamics::wrench(const Vector6d& nu_r, const Eigen::Matrix3d& R_db) const {
    const double u = nu_r[0], v = nu_r[1], w = nu_r[2];
    const double p = nu_r[3], q = nu_r[4], r = nu_r[5];
    const Eigen::Vector3d lin = nu_r.head<3>();
    const Eigen::Vector3d ang = nu_r.tail<3>();
    Vector6d f;

    // Added-mass Coriolis and centripetal terms (diagonal M_A, Fossen 2011 eq. 6.43):
    // C_A(nu_r) nu_r = [w x (A1 v); v x (A1 v) + w x (A2 w)]; the applied wrench is its negative.
    // Its second part holds the Munk moment (A_uu - A_vv) u v, destabilising for a slender hull.
    const Eigen::Vector3d a1v = a_lin_.cwiseProduct(lin);
    const Eigen::Vector3d a2w = a_rot_.cwiseProduct(ang);
    f.head<3>() = -ang.cross(a1v);
    f.tail<3>() = -(lin.cross(a1v) + ang.cross(a2w));

    // Linear damping on every axis, quadratic surge and roll damping.
    const std::array<double, 6>& dl = p_.linear_damping;
    f[0] -= (dl[0] + p_.surge_quadratic_damping * std::fabs(u)) * u;
    f[1] -= dl[1] * v;
    f[2] -= dl[2] * w;
    f[3] -= (dl[3] + p_.roll_quadratic_damping * std::fabs(p)) * p;
    f[4] -= dl[4] * q;
    f[5] -= dl[5] * r;

    // Cross-flow drag of the hull cylinder, strip by strip (Fossen 2011 eq. 6.89-6.90 generalised
    // to heave/pitch): local sway speed v + x r, local heave speed w - x q at strip station x.
    double fy = 0.0, fz = 0.0, mz = 0.0, my = 0.0;
    for (int i = 0; i < p_.crossflow_strips; ++i) {
        const double x = strip_x_[i];
        const double vl = v + x * r;
        const double wl = w - x * q;
        const double dy = -strip_coeff_ * std::fabs(vl) * vl;
        const double dz = -strip_coeff_ * std::fabs(wl) * wl;
        fy += dy;
        fz += dz;
        mz += x * dy;  // moment about z of a y-force at station x
        my -= x * dz;  // moment about y of a z-force at station x
    }

    // Stern lift at x_s: a lateral force opposing the local cross speed, proportional to |u| (the
    // lift of a surface at small incidence, k |u| * cross speed). With |u| it always dissipates
    // energy; with u it would turn into negative yaw/pitch damping when going astern.
    const double xs = p_.stern_lift_x_m;
    const double ku = p_.stern_lift_kgpm * std::fabs(u);
    const double ly = -ku * (v + xs * r);
    const double lz = -ku * (w - xs * q);
    fy += ly;
    fz += lz;
    mz += xs * ly;
    my -= xs * lz;

    f[1] += fy;
    f[2] += fz;
    f[4] += my;
    f[5] += mz;

    // Restoring: weight at the CG along +z_D, buoyancy at r_b = (0, 0, -BG) along -z_D.
    const Eigen::Vector3d k_b = R_db.row(2).transpose();  // z_D expressed in the body frame
    const Eigen::Vector3d fg = weight_ * k_b;
    const Eigen::Vector3d fb = -buoyancy_ * k_b;
    const Eigen::Vector3d rb(0.0, 0.0, -p_.cb_above_cg_m);
    f.head<3>() += fg + fb;
    f.tail<3>() += rb.cross(fb);
    return f;
}

Vector6d Hydrodynamics::relative_acceleration(const Vector6d& nu_r, const Eigen::Matrix3d& R_db,
                                              const Vector6d& tau_ext) const {
    return m_inv_ * (tau_ext + wrench(nu_r, R_db) - rigid_coriolis(nu_r));
}

Vector6d Hydrodynamics::rigid_body_wrench(const Vector6d& nu_r, const Vector6d& nu_r_dot) const {
    // M_RB nu_r_dot + C_RB(nu_r) nu_r without the gyroscopic w x (I w): ODE's body frame update
    // of I_D = R I R^T supplies that part when the torque is handed over in {D} as R I w_dot.
    Vector6d w;
    w.head<3>() = p_.mass_kg * (nu_r_dot.head<3>() + nu_r.tail<3>().cross(nu_r.head<3>()));
    w.tail<3>() = i_rb_.cwiseProduct(nu_r_dot.tail<3>());
    return w;
}

}  // namespace sil
