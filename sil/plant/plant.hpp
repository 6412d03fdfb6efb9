// The Sparus II plant: one ODE rigid body carrying the vehicle, Fossen hydrodynamics in Eigen,
// three thrusters, and the funnel station as collision geometry. One Plant per run; plants in
// different threads may step at the same time (each world has its own step threading, station
// collisions are serialised by ode_trimesh_mutex(); docs/plant.md, "Threads").
//
// Frames: ODE's world frame IS the docking frame {D} (x towards the station, y starboard, z down);
// ODE gravity is off, weight and buoyancy come from sil::Hydrodynamics. The ODE body's frame is
// the body frame {B} (x forward, y starboard, z down) with its origin at the CG.
//
// Added mass: each (sub)step solves (M_RB + M_A) nu_r_dot = tau - C_RB nu_r - C_A nu_r - D nu_r - g
// for nu_r_dot from the current state and hands the integrator the wrench that makes the body
// accelerate by exactly that (F = R M (v_r_dot + w x v_r), T = R I w_dot for the mass M and inertia
// I the integrator divides by; ODE's gyroscopic term off). Explicit in the forces, no feedback of a
// lagged acceleration; see docs/plant.md for the stability argument at the 100 Hz step.
// Contacts see M_RB + M_A: the ODE body carries m + X_udot and I + diag(K_pdot, M_qdot, N_rdot),
// and during a contact step a helper body of Y_vdot - X_udot (= Z_wdot - X_udot), tied to the hull's
// velocity along body y and z by a linear motor, adds the rest of the sway and heave added mass to
// the contact solver (docs/plant.md, "Added mass in contacts").
//
// Note for the low-level controller: the vehicle is 5.5 N positively buoyant (Stonefish); depth
// must be held with the heave thruster (setpoint 2, positive = thrust towards body +z = down).
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <mutex>

#include <ode/ode.h>

#include "sil/plant/hydrodynamics.hpp"
#include "sil/plant/station.hpp"
#include "sil/plant/thrusters.hpp"
#include "sil/plant/vehicle_params.hpp"

namespace sil {

/// Recommended plant step: 100 Hz (docs/plant.md).
constexpr double kPlantStepS = 0.01;

/// Calls dInitODE2 once per process (thread-safe) and dAllocateODEDataForThread once per calling
/// thread (its cleanup runs when the thread ends). Plant's constructor calls it; safe to call again.
void ode_thread_init();

/// The process-wide lock around every dCollide with a trimesh. Debian's ODE 0.16.2 is built
/// without thread-local storage, so OPCODE's trimesh colliders and their caches are one
/// process-wide object (g_ccTrimeshCollidersCache; docs/plant.md, "Threads"). Plant::step takes
/// it around its station collisions; other code that collides with a trimesh while plants run in
/// other threads must take it too. (Building and destroying trimesh data touch only their own
/// objects and need no lock.)
std::mutex& ode_trimesh_mutex();

/// One step of a body without joints, done on the body directly with the arithmetic ODE 0.16's
/// dWorldQuickStep and dWorldStep use for such a body (their velocity update, then dxStepBody's
/// position and infinitesimal quaternion update; docs/plant.md, "Speed"): the same state bit for bit
/// (test_plant_step compares it with both steppers), without the world's island search, step-memory
/// arena and threading job list, which cost about 3,000 instructions per step for one body.
class FreeBodyStepper {
  public:
    /// Checks the modes the replica covers (std::logic_error naming the first one that differs):
    /// not kinematic, gyroscopic term off, infinitesimal rotation, no damping, no angular speed
    /// limit, zero world gravity. The step divides the force and torque by `mass` (default: the
    /// body's mass when constructed), as ODE would for a body of that mass.
    explicit FreeBodyStepper(dBodyID body, const dMass* mass = nullptr);
    /// Advances the body by h under force_d and torque_d ({D}, about the CG) plus whatever its
    /// accumulators hold, as dBodyAddForce + dBodyAddTorque + a world step would; the accumulators
    /// are empty afterwards. std::logic_error if a joint is attached to the body.
    void step(double h, const double force_d[3], const double torque_d[3]) const;

  private:
    dBodyID body_;
    double inv_mass_ = 0.0;
    dMatrix3 inv_inertia_{};  // body frame, as dBodySetMass inverts it (dInvertPDMatrix)
};

/// Ground truth after a step (mirrors dock::plant_truth_t and dock::thrusters_t).
struct PlantTruth {
    double time_s = 0.0;                  ///< simulated time since reset [s]
    std::int64_t step_count = 0;          ///< plant steps since reset [count]
    std::array<double, 3> pos_m{};        ///< CG in {D} (z down) [m]
    std::array<double, 3> rpy_rad{};      ///< roll, pitch, heading (ZYX), heading in [-pi, pi) [rad]
    std::array<double, 6> nu_ground{};    ///< body velocity over ground (u, v, w [m/s], p, q, r [rad/s])
    std::array<double, 6> nu_water{};     ///< body velocity relative to the water
    std::array<double, 3> nose_m{};       ///< nose tip (x = +L/2 on the hull axis) in {D} [m]
    std::array<double, 3> current_mps{};  ///< true current in {D} [m/s]
    int contact_count = 0;                ///< most vehicle-station contact points in any sub-step of the step [count]
    double contact_force_n = 0.0;  ///< |mean over the step of the summed contact force| [N] (impulse = this * dt)
    std::array<double, 3> contact_force_d_n{};  ///< that mean contact force on the vehicle, in {D} [N]
                                                ///< (physical: includes the added-mass share, docs/plant.md)
    bool near_station = false;                  ///< the step ran with collision and sub-steps
    std::array<double, 3> setpoint{};           ///< clamped thruster setpoints [1]
    std::array<double, 3> rotor_rps{};          ///< rotor speeds [rev/s]
    std::array<double, 3> thrust_n{};           ///< thrust along each thruster axis [N]
    double surge_force_n = 0.0;                 ///< thrusters' force along body x [N]
    double yaw_moment_nm = 0.0;                 ///< thrusters' moment about body z [N m]
    double heave_force_n = 0.0;                 ///< thrusters' force along body z [N]
};

/// Full initial state for reset (tests, special starts).
struct PlantInitialState {
    std::array<double, 3> pos_m{};        ///< CG in {D} [m]
    std::array<double, 3> rpy_rad{};      ///< roll, pitch, heading [rad]
    std::array<double, 6> nu_ground{};    ///< body velocity over ground [m/s, rad/s]
    std::array<double, 2> current_mps{};  ///< current in {D}, x and y [m/s]
};

struct PlantOptions {
    bool collisions = true;       ///< collide the hull with the station when near it
    int near_substeps = 2;        ///< sub-steps per plant step near the station when moving fast [count]
    double slow_speed_mps = 0.3;  ///< near the station but slower than this over ground: one sub-step [m/s]
    double near_margin_m = 0.5;   ///< extra reach of the bounding test [m]
    int max_contacts = 16;  ///< hull-funnel contact points per sub-step (1..60; + up to 4 on the end stop) [count]
};

class Plant {
  public:
    /// Sparus II defaults, default station and options.
    Plant();
    /// Validates everything (std::invalid_argument).
    Plant(const VehicleParams& vehicle, const StationParams& station, const PlantOptions& options = PlantOptions{});
    ~Plant();
    Plant(const Plant&) = delete;
    Plant& operator=(const Plant&) = delete;

    /// Vehicle at rest over ground at (x, y, z = 0) with the given heading, level, rotors stopped;
    /// uniform current (current_x, current_y, 0) in {D}, constant until the next reset.
    void reset(double x_m, double y_m, double heading_rad, double current_x_mps, double current_y_mps);
    void reset(const PlantInitialState& s);

    /// Advances one plant step of dt_s (0 < dt_s <= 0.05 s; 0.01 recommended) with the setpoints
    /// (port, starboard, heave; clamped to -1..1). Throws std::invalid_argument for a bad dt or a
    /// non-finite setpoint, std::logic_error before the first reset, std::runtime_error if the
    /// state becomes non-finite.
    void step(double dt_s, const std::array<double, 3>& setpoints);

    const PlantTruth& truth() const { return truth_; }
    const ThrusterState& thruster_state() const { return thrusters_.state(); }
    /// True when the straight segment from a to b ({D}, m) crosses neither the station (its
    /// trimesh and end stop) nor the hull: a ray cast against the ODE geometry of the last step
    /// (the USBL's line of sight, docs/sensing.md). The last millimetre at each end is not
    /// tested, so an end on a surface does not block itself; an end inside the hull (an idealised
    /// mount) is not hidden by the hull. Takes ode_trimesh_mutex().
    bool segment_clear(const double a[3], const double b[3]) const;
    /// True when p ({D}, m) lies inside the hull's capsule.
    bool inside_hull(const double p[3]) const;
    const Hydrodynamics& hydrodynamics() const { return hydro_; }
    const VehicleParams& vehicle_params() const { return hydro_.params(); }
    const StationGeometry& station() const { return *station_; }

  private:
    void substep(double h, const std::array<double, 3>& setpoints, bool near, Eigen::Vector3d& impulse, int& contacts);
    void add_contact_step_wrench(const Eigen::Matrix3d& R, const Vector6d& nu_r, const Vector6d& nu_r_dot);

    // A helper body of translational added mass beyond the least one (contact steps only): it
    // moves with the hull along the body axes listed (sway and heave for a body of revolution).
    struct AddedMassBody {
        dBodyID body = nullptr;
        double mass_kg = 0.0;
        int axis_count = 0;
        std::array<int, 3> axes{};
    };
    bool near_station() const;
    void update_truth();

    Hydrodynamics hydro_;
    Thrusters thrusters_;
    PlantOptions opt_;
    dWorldID world_ = nullptr;
    dThreadingImplementationID threading_ = nullptr;  // this world's own step threading (docs/plant.md, "Threads")
    dSpaceID space_ = nullptr;
    dBodyID body_ = nullptr;
    dGeomID hull_ = nullptr;
    dGeomID ray_ = nullptr;  // segment_clear's ray (in no space: it never takes part in contacts)
    dJointGroupID contact_group_ = nullptr;
    std::unique_ptr<FreeBodyStepper> free_step_;              // every (sub)step without contact joints
    dMass rigid_mass_{};                                      // what free_step_ divides by: m, I (open water as before)
    double hull_mass_kg_ = 0.0;                               // the ODE body: m + least translational added mass
    Eigen::Vector3d hull_inertia_ = Eigen::Vector3d::Zero();  // the ODE body: I + rotational added mass
    std::array<AddedMassBody, 3> added_{};
    int added_count_ = 0;
    std::unique_ptr<StationGeometry> station_;
    std::array<dContact, 64> contacts_{};
    std::array<dJointFeedback, 64> feedback_{};
    Eigen::Vector3d current_d_ = Eigen::Vector3d::Zero();
    double near_lo_[3] = {0, 0, 0};
    double near_hi_[3] = {0, 0, 0};
    bool has_reset_ = false;
    PlantTruth truth_;
};

}  // namespace sil
