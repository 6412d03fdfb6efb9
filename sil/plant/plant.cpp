#include "sil/plant/plant.hpp"

#include <algorithm>
#include <cmath>
#include <mutex>
#include <stdexcept>
#include <string>

#include "sil/base/angle.hpp"

namespace sil {

namespace {

std::once_flag g_ode_init_once;

struct OdeThreadData {
    OdeThreadData() {
        if (dAllocateODEDataForThread(dAllocateMaskAll) == 0) {
            throw std::runtime_error("dAllocateODEDataForThread failed");
        }
    }
    ~OdeThreadData() { dCleanupODEAllDataForThread(); }
};

constexpr int kEndStopContacts = 4;  // capsule-box gives at most a few points
// Clearance beyond the hull radius (and the facets' chord depth) under which the station parts are
// collided at all (StationGeometry::may_touch): contacts need overlap, 1 cm is far more than any
// collider tolerance (test_station checks the bound against dCollide on random poses).
constexpr double kReachMarginM = 0.01;

Eigen::Matrix3d body_rotation(dBodyID b) {
    const dReal* r = dBodyGetRotation(b);  // 3x4, row-major
    Eigen::Matrix3d m;
    m << r[0], r[1], r[2], r[4], r[5], r[6], r[8], r[9], r[10];
    return m;
}

Eigen::Matrix3d rotation_from_rpy(double roll, double pitch, double yaw) {
    const double cr = std::cos(roll), sr = std::sin(roll);
    const double cp = std::cos(pitch), sp = std::sin(pitch);
    const double cy = std::cos(yaw), sy = std::sin(yaw);
    Eigen::Matrix3d m;  // R = Rz(yaw) Ry(pitch) Rx(roll), body -> {D}
    // clang-format off: the matrix row by row
    m << cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr, sy * cp, sy * sp * sr + cy * cr,
        sy * sp * cr - cy * sr, -sp, cp * sr, cp * cr;
    // clang-format on
    return m;
}

// atan2 gives [-pi, pi]; map +pi to -pi so that the range is [-pi, pi). Not sil::wrap_pi: that one
// rounds every value through fmod(a + pi, 2 pi) - pi, which would move in-range headings by an ulp.
double fold_atan2(double a) { return (a >= kPi) ? a - 2.0 * kPi : a; }

void check_finite_array(const double* v, int n, const char* what) {
    for (int i = 0; i < n; ++i) {
        if (!std::isfinite(v[i])) {
            throw std::invalid_argument(std::string("Plant::reset: ") + what + " must be finite");
        }
    }
}

}  // namespace

FreeBodyStepper::FreeBodyStepper(dBodyID body, const dMass* mass) : body_(body) {
    const auto require = [](bool ok, const char* what) {
        if (!ok) {
            throw std::logic_error(std::string("FreeBodyStepper: the body must have ") + what);
        }
    };
    require(body != nullptr, "an ODE body");
    require(dBodyIsKinematic(body) == 0, "a mass (not kinematic)");
    require(dBodyGetGyroscopicMode(body) == 0, "the gyroscopic term off");
    require(dBodyGetFiniteRotationMode(body) == 0, "infinitesimal rotation mode");
    require(dBodyGetLinearDamping(body) == 0.0 && dBodyGetAngularDamping(body) == 0.0, "no damping");
    require(dBodyGetMaxAngularSpeed(body) == dInfinity, "no angular speed limit");
    dVector3 g;
    dWorldGetGravity(dBodyGetWorld(body), g);
    require(g[0] == 0.0 && g[1] == 0.0 && g[2] == 0.0, "a world without gravity");
    dMass m;
    if (mass != nullptr) {
        m = *mass;
    } else {
        dBodyGetMass(body, &m);
    }
    // dBodySetMass: invMass = dRecip(mass), invI = dInvertPDMatrix(I) (the same routine, public).
    inv_mass_ = dRecip(m.mass);
    require(dInvertPDMatrix(m.I, inv_inertia_, 3) != 0, "a positive definite inertia");
}

void FreeBodyStepper::step(double h, const double force_d[3], const double torque_d[3]) const {
    if (dBodyGetNumJoints(body_) != 0) {
        throw std::logic_error("FreeBodyStepper::step: the body has joints (use a world step)");
    }
    const dReal* facc0 = dBodyGetForce(body_);
    const dReal* tacc0 = dBodyGetTorque(body_);
    const dReal* pos = dBodyGetPosition(body_);
    const dReal* q = dBodyGetQuaternion(body_);
    const dReal* R = dBodyGetRotation(body_);
    const dReal* lv = dBodyGetLinearVel(body_);
    const dReal* av = dBodyGetAngularVel(body_);
    // dBodyAddForce / dBodyAddTorque: the accumulators.
    const dReal facc[3] = {facc0[0] + force_d[0], facc0[1] + force_d[1], facc0[2] + force_d[2]};
    const bool had_acc =
        facc0[0] != 0.0 || facc0[1] != 0.0 || facc0[2] != 0.0 || tacc0[0] != 0.0 || tacc0[1] != 0.0 || tacc0[2] != 0.0;
    // Velocity update (quickstep.cpp Stage6a; step.cpp Stage4 without constraint forces):
    // v += (h invMass) facc; tacc *= h; w += invI_D tacc, invI_D = R invI R^T (Stage0).
    dMatrix3 tmp;
    dMatrix3 inv_i_d;
    dMultiply2_333(tmp, inv_inertia_, R);
    dMultiply0_333(inv_i_d, R, tmp);
    const dReal k = h * inv_mass_;
    const dReal v[3] = {lv[0] + k * facc[0], lv[1] + k * facc[1], lv[2] + k * facc[2]};
    const dReal tacc_h[3] = {(tacc0[0] + torque_d[0]) * h, (tacc0[1] + torque_d[1]) * h, (tacc0[2] + torque_d[2]) * h};
    dReal w[3] = {av[0], av[1], av[2]};
    dMultiplyAdd0_331(w, inv_i_d, tacc_h);
    // dxStepBody: pos += h v; q += h dq(w, q); dBodySetQuaternion does dxStepBody's dNormalize4 + dQtoR.
    dReal dq[4];
    dDQfromW(dq, w, q);
    const dQuaternion qn = {q[0] + h * dq[0], q[1] + h * dq[1], q[2] + h * dq[2], q[3] + h * dq[3]};
    dBodySetPosition(body_, pos[0] + h * v[0], pos[1] + h * v[1], pos[2] + h * v[2]);
    dBodySetQuaternion(body_, qn);
    dBodySetLinearVel(body_, v[0], v[1], v[2]);
    dBodySetAngularVel(body_, w[0], w[1], w[2]);
    if (had_acc) {
        dBodySetForce(body_, 0.0, 0.0, 0.0);
        dBodySetTorque(body_, 0.0, 0.0, 0.0);
    }
}

std::mutex& ode_trimesh_mutex() {
    static std::mutex m;
    return m;
}

void ode_thread_init() {
    std::call_once(g_ode_init_once, [] {
        if (dInitODE2(0) == 0) {
            throw std::runtime_error("dInitODE2 failed");
        }
    });
    thread_local OdeThreadData data;
    (void)data;
}

Plant::Plant() : Plant(sparus2_params(), StationParams{}, PlantOptions{}) {}

Plant::Plant(const VehicleParams& vehicle, const StationParams& station, const PlantOptions& options)
    : hydro_(vehicle), thrusters_(vehicle.thrusters, vehicle.rho_kgpm3), opt_(options) {
    validate(station);
    if (opt_.near_substeps < 1 || opt_.near_substeps > 100) {
        throw std::invalid_argument("PlantOptions: near_substeps must be 1..100");
    }
    if (!(std::isfinite(opt_.slow_speed_mps) && opt_.slow_speed_mps >= 0.0)) {
        throw std::invalid_argument("PlantOptions: slow_speed_mps must be >= 0");
    }
    if (!(std::isfinite(opt_.near_margin_m) && opt_.near_margin_m >= 0.0)) {
        throw std::invalid_argument("PlantOptions: near_margin_m must be >= 0");
    }
    if (opt_.max_contacts < 1 || opt_.max_contacts > static_cast<int>(contacts_.size()) - kEndStopContacts) {
        throw std::invalid_argument("PlantOptions: max_contacts must be 1..60");
    }
    ode_thread_init();
    world_ = dWorldCreate();
    // ODE 0.16 steps every world through one process-wide default threading object unless the
    // world has its own; two threads stepping two worlds at once corrupt its job list (ODE
    // INTERNAL ERROR in ReleaseAJob / WaitWakeup). A self-threaded implementation per world runs
    // the step's jobs in the calling thread, like the default object (also self-threaded) did.
    threading_ = dThreadingAllocateSelfThreadedImplementation();
    if (threading_ == nullptr) {
        dWorldDestroy(world_);
        throw std::runtime_error("dThreadingAllocateSelfThreadedImplementation failed");
    }
    dWorldSetStepThreadingImplementation(world_, dThreadingImplementationGetFunctions(threading_), threading_);
    dWorldSetGravity(world_, 0.0, 0.0, 0.0);  // weight and buoyancy are in Hydrodynamics::wrench
    dWorldSetERP(world_, 0.2);
    dWorldSetCFM(world_, 1e-9);
    dWorldSetContactSurfaceLayer(world_, 0.001);
    dWorldSetContactMaxCorrectingVel(world_, 0.5);
    space_ = dSimpleSpaceCreate(nullptr);
    dSpaceSetCleanup(space_, 0);  // geoms are destroyed explicitly below
    contact_group_ = dJointGroupCreate(0);

    // The contact solver's mass matrix is M_RB + M_A (diagonal, about the CG): the body carries
    // the rotational added mass and the least translational one; helper bodies, tied to the hull
    // during contact steps only, carry the rest of each translational axis (docs/plant.md).
    const std::array<double, 6>& am = vehicle.added_mass;
    const double a_min = std::min({am[0], am[1], am[2]});
    hull_mass_kg_ = vehicle.mass_kg + a_min;
    for (int i = 0; i < 3; ++i) {
        hull_inertia_[i] = vehicle.inertia_kgm2[i] + am[3 + i];
    }
    body_ = dBodyCreate(world_);
    dMass m;
    dMassSetZero(&m);
    dMassSetParameters(&m, hull_mass_kg_, 0.0, 0.0, 0.0, hull_inertia_[0], hull_inertia_[1], hull_inertia_[2], 0.0, 0.0,
                       0.0);
    dBodySetMass(body_, &m);
    // One helper per distinct extra mass, moving with the hull along every axis that has it.
    for (int i = 0; i < 3; ++i) {
        const double extra = am[i] - a_min;
        if (!(extra > 0.0)) {
            continue;
        }
        AddedMassBody* a = nullptr;
        for (int k = 0; k < added_count_; ++k) {
            if (added_[k].mass_kg == extra) {
                a = &added_[k];
            }
        }
        if (a == nullptr) {
            a = &added_[added_count_++];
            a->body = dBodyCreate(world_);
            a->mass_kg = extra;
            dMass hm;
            dMassSetSphereTotal(&hm, extra, vehicle.hull_radius_m);  // its rotation is not coupled
            dBodySetMass(a->body, &hm);
            dBodySetGyroscopicMode(a->body, 0);
            dBodySetAutoDisableFlag(a->body, 0);
        }
        a->axes[a->axis_count++] = i;
    }
    dMassSetZero(&rigid_mass_);
    dMassSetParameters(&rigid_mass_, vehicle.mass_kg, 0.0, 0.0, 0.0, vehicle.inertia_kgm2[0], vehicle.inertia_kgm2[1],
                       vehicle.inertia_kgm2[2], 0.0, 0.0, 0.0);
    // Gyroscopic term off: Hydrodynamics already contains w x (I w) in C_RB, and ODE 0.16's own
    // (implicit) gyroscopic handling would not cancel it exactly (it drained roll and fed energy
    // into the other axes in a no-damping energy test). See substep().
    dBodySetGyroscopicMode(body_, 0);
    dBodySetAutoDisableFlag(body_, 0);
    // Joint-free steps integrate the model's acceleration; the mass they divide the handed force by
    // only scales it (F = M a, then a = F / M). The rigid one keeps open-water motion bit for bit
    // what it was before the contact solver got the added mass.
    free_step_ = std::make_unique<FreeBodyStepper>(body_, &rigid_mass_);

    // Hull: a capsule of the vehicle's length and diameter along body x (ODE capsules run along
    // their local z; rotate +90 deg about y so that local z -> body x).
    const double r = vehicle.hull_radius_m;
    hull_ = dCreateCapsule(space_, r, vehicle.length_m - 2.0 * r);
    dGeomSetBody(hull_, body_);
    dMatrix3 off;
    dRFromAxisAndAngle(off, 0.0, 1.0, 0.0, 0.5 * kPi);
    dGeomSetOffsetRotation(hull_, off);

    station_ = std::make_unique<StationGeometry>(station, space_);
    ray_ = dCreateRay(nullptr, 1.0);
    dGeomRaySetParams(ray_, 1, 0);  // first contact, no backface culling: any crossing counts
    const std::array<double, 6>& b = station_->bounds();
    const double reach = 0.5 * vehicle.length_m + opt_.near_margin_m;
    for (int i = 0; i < 3; ++i) {
        near_lo_[i] = b[i] - reach;
        near_hi_[i] = b[3 + i] + reach;
    }
}

Plant::~Plant() {
    station_.reset();
    if (ray_ != nullptr) {
        dGeomDestroy(ray_);
    }
    if (hull_ != nullptr) {
        dGeomDestroy(hull_);
    }
    if (contact_group_ != nullptr) {
        dJointGroupDestroy(contact_group_);
    }
    if (body_ != nullptr) {
        dBodyDestroy(body_);
    }
    if (space_ != nullptr) {
        dSpaceDestroy(space_);
    }
    if (world_ != nullptr) {
        dWorldDestroy(world_);
    }
    if (threading_ != nullptr) {
        dThreadingFreeImplementation(threading_);  // after the world that used it
    }
}

void Plant::reset(double x_m, double y_m, double heading_rad, double current_x_mps, double current_y_mps) {
    PlantInitialState s;
    s.pos_m = {x_m, y_m, 0.0};
    s.rpy_rad = {0.0, 0.0, heading_rad};
    s.current_mps = {current_x_mps, current_y_mps};
    reset(s);
}

void Plant::reset(const PlantInitialState& s) {
    check_finite_array(s.pos_m.data(), 3, "pos_m");
    check_finite_array(s.rpy_rad.data(), 3, "rpy_rad");
    check_finite_array(s.nu_ground.data(), 6, "nu_ground");
    check_finite_array(s.current_mps.data(), 2, "current_mps");
    dJointGroupEmpty(contact_group_);
    const Eigen::Matrix3d R = rotation_from_rpy(s.rpy_rad[0], s.rpy_rad[1], s.rpy_rad[2]);
    dMatrix3 rm;
    for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) {
            rm[4 * i + j] = R(i, j);
        }
        rm[4 * i + 3] = 0.0;
    }
    dBodySetPosition(body_, s.pos_m[0], s.pos_m[1], s.pos_m[2]);
    dBodySetRotation(body_, rm);
    const Eigen::Vector3d v = R * Eigen::Vector3d(s.nu_ground[0], s.nu_ground[1], s.nu_ground[2]);
    const Eigen::Vector3d w = R * Eigen::Vector3d(s.nu_ground[3], s.nu_ground[4], s.nu_ground[5]);
    dBodySetLinearVel(body_, v[0], v[1], v[2]);
    dBodySetAngularVel(body_, w[0], w[1], w[2]);
    dBodySetForce(body_, 0.0, 0.0, 0.0);
    dBodySetTorque(body_, 0.0, 0.0, 0.0);
    current_d_ = Eigen::Vector3d(s.current_mps[0], s.current_mps[1], 0.0);
    thrusters_.reset();
    truth_ = PlantTruth{};
    has_reset_ = true;
    update_truth();
}

bool Plant::near_station() const {
    const dReal* p = dBodyGetPosition(body_);
    return p[0] >= near_lo_[0] && p[0] <= near_hi_[0] && p[1] >= near_lo_[1] && p[1] <= near_hi_[1] &&
           p[2] >= near_lo_[2] && p[2] <= near_hi_[2];
}

void Plant::substep(double h, const std::array<double, 3>& setpoints, bool near, Eigen::Vector3d& impulse,
                    int& contacts) {
    const Eigen::Matrix3d R = body_rotation(body_);
    const dReal* lv = dBodyGetLinearVel(body_);
    const dReal* av = dBodyGetAngularVel(body_);
    Vector6d nu_r;
    nu_r.head<3>() = R.transpose() * (Eigen::Vector3d(lv[0], lv[1], lv[2]) - current_d_);
    nu_r.tail<3>() = R.transpose() * Eigen::Vector3d(av[0], av[1], av[2]);

    const Vector6d tau_thr = thrusters_.step(h, setpoints, nu_r);
    const Vector6d nu_r_dot = hydro_.relative_acceleration(nu_r, R, tau_thr);
    // Equivalent wrench for a body of mass m and inertia I (gyroscopic term off) integrating
    // m a_D = F_D and I_D w_dot_D = T_D in {D}. With a_D = R (v_dot + w x v) and w_dot_D = R w_dot:
    // F_D = R m (v_r_dot + w x v_r) (Fossen Property 8.1), T_D = R I w_dot. For the joint-free step
    // m, I are the rigid ones (free_step_); contact steps use the ODE body's (add_contact_step_wrench).
    const Vector6d tau_ode = hydro_.rigid_body_wrench(nu_r, nu_r_dot);
    const Eigen::Vector3d f = R * tau_ode.head<3>();
    const Eigen::Vector3d t = R * tau_ode.tail<3>();

    int n = 0;
    if (near) {
        // Collide only with the parts the hull can touch: a station part more than the margin
        // clear of the capsule gives no contact (the same contacts, without the collider's cost).
        const dReal* p = dBodyGetPosition(body_);
        const Eigen::Vector3d half_axis = R.col(0) * (0.5 * hydro_.params().length_m - hydro_.params().hull_radius_m);
        const double a[3] = {p[0] - half_axis[0], p[1] - half_axis[1], p[2] - half_axis[2]};
        const double b[3] = {p[0] + half_axis[0], p[1] + half_axis[1], p[2] + half_axis[2]};
        const StationReach reach = station_->may_touch(a, b, hydro_.params().hull_radius_m, kReachMarginM);
        if (reach.wall || reach.end_stop) {
            // The capsule-trimesh collider (OPCODE's OBBCollider with its touched-triangle list and
            // box cache) is one process-wide object in this ODE build: one thread at a time. Its
            // result depends only on the two geoms' poses and the mesh (temporal coherence is
            // off), not on which run or thread used it before. The end stop (capsule-box) is
            // collided under the same lock for simplicity; it costs microseconds, near the
            // station only.
            const std::lock_guard<std::mutex> lock(ode_trimesh_mutex());
            if (reach.wall) {
                n = dCollide(hull_, station_->geom(), opt_.max_contacts, &contacts_[0].geom, sizeof(dContact));
            }
            if (reach.end_stop && station_->end_stop_geom() != nullptr && n < static_cast<int>(contacts_.size())) {
                const int room = std::min(kEndStopContacts, static_cast<int>(contacts_.size()) - n);
                n += dCollide(hull_, station_->end_stop_geom(), room, &contacts_[n].geom, sizeof(dContact));
            }
        }
        if (n == 0) {
            // No contact joints: dWorldStep would do the free step (its Stage4 without constraint
            // forces is the same arithmetic as quickstep's).
            free_step_->step(h, f.data(), t.data());
            contacts = 0;
            return;
        }
        add_contact_step_wrench(R, nu_r, nu_r_dot);
        const StationParams& sp = station_->params();
        for (int i = 0; i < n; ++i) {
            dContact& c = contacts_[i];
            // The solver sees M_RB + M_A, so its normal impulse and the friction bound on it are
            // the physical ones.
            c.surface.mode = dContactBounce | dContactSoftERP | dContactSoftCFM | dContactApprox1;
            c.surface.mu = sp.friction_mu;
            c.surface.bounce = sp.bounce;
            c.surface.bounce_vel = sp.bounce_min_vel_mps;
            c.surface.soft_erp = sp.soft_erp;
            c.surface.soft_cfm = sp.soft_cfm;
            dJointID j = dJointCreateContact(world_, contact_group_, &c);
            dJointAttach(j, body_, nullptr);
            dJointSetFeedback(j, &feedback_[i]);
        }
        // dWorldStep (Dantzig LCP) near the station: its result does not depend on ODE's global
        // random generator, which dWorldQuickStep uses to reorder constraints.
        dWorldStep(world_, h);
        // The contact impulse on the hull (the joints' force on it, the solver's mass being the
        // vehicle's with its added mass).
        Eigen::Vector3d f_contact = Eigen::Vector3d::Zero();
        for (int i = 0; i < n; ++i) {
            f_contact += Eigen::Vector3d(feedback_[i].f1[0], feedback_[i].f1[1], feedback_[i].f1[2]);
        }
        impulse += h * f_contact;
        dJointGroupEmpty(contact_group_);
    } else {
        free_step_->step(h, f.data(), t.data());  // what dWorldQuickStep does for one joint-free body
    }
    contacts = n;
}

void Plant::add_contact_step_wrench(const Eigen::Matrix3d& R, const Vector6d& nu_r, const Vector6d& nu_r_dot) {
    // The model's acceleration of the CG in {D}, a_D = R (v_r_dot + w x v_r), and of the rotation,
    // w_dot: each body gets its mass times it, so without contacts the motors carry no force and
    // the hull moves as the model says; the contact impulses then act on M_RB + M_A.
    const Eigen::Vector3d a_body = nu_r_dot.head<3>() + nu_r.tail<3>().cross(nu_r.head<3>());
    const Eigen::Vector3d a_d = R * a_body;
    const Eigen::Vector3d f = R * (hull_mass_kg_ * a_body);
    const Eigen::Vector3d t = R * hull_inertia_.cwiseProduct(nu_r_dot.tail<3>());
    dBodyAddForce(body_, f[0], f[1], f[2]);
    dBodyAddTorque(body_, t[0], t[1], t[2]);
    const dReal* p = dBodyGetPosition(body_);
    const dReal* v = dBodyGetLinearVel(body_);
    for (int k = 0; k < added_count_; ++k) {
        const AddedMassBody& a = added_[k];
        // At the hull's CG (the motor rows then have no angular part) with its velocity; the
        // motor keeps the velocities along the hull's axes `a.axes` equal through the step.
        dBodySetPosition(a.body, p[0], p[1], p[2]);
        dBodySetLinearVel(a.body, v[0], v[1], v[2]);
        dBodySetAngularVel(a.body, 0.0, 0.0, 0.0);
        dBodySetTorque(a.body, 0.0, 0.0, 0.0);
        dBodySetForce(a.body, a.mass_kg * a_d[0], a.mass_kg * a_d[1], a.mass_kg * a_d[2]);
        dJointID j = dJointCreateLMotor(world_, contact_group_);
        dJointAttach(j, body_, a.body);
        dJointSetLMotorNumAxes(j, a.axis_count);
        static const int kVel[3] = {dParamVel1, dParamVel2, dParamVel3};
        static const int kFMax[3] = {dParamFMax1, dParamFMax2, dParamFMax3};
        for (int q = 0; q < a.axis_count; ++q) {
            const int ax = a.axes[q];
            dJointSetLMotorAxis(j, q, 0, R(0, ax), R(1, ax), R(2, ax));
            dJointSetLMotorParam(j, kVel[q], 0.0);
            dJointSetLMotorParam(j, kFMax[q], dInfinity);
        }
    }
}

bool Plant::inside_hull(const double p[3]) const {
    dReal radius = 0.0, length = 0.0;
    dGeomCapsuleGetParams(hull_, &radius, &length);
    const dReal* c = dGeomGetPosition(hull_);
    const dReal* R = dGeomGetRotation(hull_);  // the capsule's axis is its local z: column 2
    const double ax[3] = {R[2], R[6], R[10]};
    const double d[3] = {p[0] - c[0], p[1] - c[1], p[2] - c[2]};
    double t = d[0] * ax[0] + d[1] * ax[1] + d[2] * ax[2];
    t = std::clamp(t, -0.5 * length, 0.5 * length);
    const double e[3] = {d[0] - t * ax[0], d[1] - t * ax[1], d[2] - t * ax[2]};
    return e[0] * e[0] + e[1] * e[1] + e[2] * e[2] < radius * radius;
}

bool Plant::segment_clear(const double a[3], const double b[3]) const {
    constexpr double kEndMarginM = 1e-3;  // an end on a surface does not block itself
    const double d[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
    const double len = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    if (!(len > 2.0 * kEndMarginM)) {
        return true;
    }
    const double u[3] = {d[0] / len, d[1] / len, d[2] / len};
    dGeomRaySet(ray_, a[0] + kEndMarginM * u[0], a[1] + kEndMarginM * u[1], a[2] + kEndMarginM * u[2], u[0], u[1],
                u[2]);
    dGeomRaySetLength(ray_, len - 2.0 * kEndMarginM);
    dContactGeom c[1];
    // The hull hides what lies behind it; an end inside it (an idealised mount, e.g. a transceiver
    // at the CG) is not hidden by the hull it sits in.
    if (!inside_hull(a) && !inside_hull(b) && dCollide(ray_, hull_, 1, c, sizeof(dContactGeom)) > 0) {
        return false;
    }
    const std::lock_guard<std::mutex> lock(ode_trimesh_mutex());
    if (dCollide(ray_, station_->geom(), 1, c, sizeof(dContactGeom)) > 0) {
        return false;
    }
    return station_->end_stop_geom() == nullptr ||
           dCollide(ray_, station_->end_stop_geom(), 1, c, sizeof(dContactGeom)) == 0;
}

void Plant::step(double dt_s, const std::array<double, 3>& setpoints) {
    if (!has_reset_) {
        throw std::logic_error("Plant::step called before reset");
    }
    if (!(std::isfinite(dt_s) && dt_s > 0.0 && dt_s <= 0.05)) {
        throw std::invalid_argument("Plant::step: dt_s must be in (0, 0.05] s");
    }
    for (int i = 0; i < 3; ++i) {
        if (!std::isfinite(setpoints[i])) {
            throw std::invalid_argument("Plant::step: setpoint " + std::to_string(i) + " is not finite");
        }
    }
    const bool near = opt_.collisions && near_station();
    int nsub = 1;
    if (near) {
        const dReal* v = dBodyGetLinearVel(body_);
        const double speed2 = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
        nsub = (speed2 > opt_.slow_speed_mps * opt_.slow_speed_mps) ? opt_.near_substeps : 1;
    }
    const double h = dt_s / nsub;
    Eigen::Vector3d impulse = Eigen::Vector3d::Zero();
    int max_contacts = 0;
    for (int k = 0; k < nsub; ++k) {
        int c = 0;
        substep(h, setpoints, near, impulse, c);
        max_contacts = std::max(max_contacts, c);
    }
    truth_.time_s += dt_s;
    truth_.step_count += 1;
    truth_.near_station = near;
    truth_.contact_count = max_contacts;
    const Eigen::Vector3d mean_force = impulse / dt_s;
    truth_.contact_force_d_n = {mean_force[0], mean_force[1], mean_force[2]};
    truth_.contact_force_n = mean_force.norm();
    update_truth();
}

void Plant::update_truth() {
    const Eigen::Matrix3d R = body_rotation(body_);
    const dReal* p = dBodyGetPosition(body_);
    const dReal* lv = dBodyGetLinearVel(body_);
    const dReal* av = dBodyGetAngularVel(body_);
    const Eigen::Vector3d vg = R.transpose() * Eigen::Vector3d(lv[0], lv[1], lv[2]);
    const Eigen::Vector3d vw = R.transpose() * (Eigen::Vector3d(lv[0], lv[1], lv[2]) - current_d_);
    const Eigen::Vector3d w = R.transpose() * Eigen::Vector3d(av[0], av[1], av[2]);
    const Eigen::Vector3d nose = Eigen::Vector3d(p[0], p[1], p[2]) + R.col(0) * (0.5 * hydro_.params().length_m);
    double sum = 0.0;
    for (int i = 0; i < 3; ++i) {
        truth_.pos_m[i] = p[i];
        truth_.nu_ground[i] = vg[i];
        truth_.nu_ground[3 + i] = w[i];
        truth_.nu_water[i] = vw[i];
        truth_.nu_water[3 + i] = w[i];
        truth_.nose_m[i] = nose[i];
        truth_.current_mps[i] = current_d_[i];
        sum += p[i] + vg[i] + w[i];
    }
    const double s20 = std::max(-1.0, std::min(1.0, R(2, 0)));
    truth_.rpy_rad = {std::atan2(R(2, 1), R(2, 2)), -std::asin(s20), fold_atan2(std::atan2(R(1, 0), R(0, 0)))};
    const ThrusterState& ts = thrusters_.state();
    truth_.setpoint = ts.setpoint;
    truth_.rotor_rps = ts.rotor_rps;
    truth_.thrust_n = ts.thrust_n;
    truth_.surge_force_n = ts.surge_force_n;
    truth_.yaw_moment_nm = ts.yaw_moment_nm;
    truth_.heave_force_n = ts.heave_force_n;
    if (!std::isfinite(sum)) {
        throw std::runtime_error("Plant: the vehicle state became non-finite at t = " + std::to_string(truth_.time_s) +
                                 " s");
    }
}

}  // namespace sil
