// What a run records of the plant, and how it ends (docs/sil-loop.md): the section crossings of
// the nose (interpolated within the plant step), the thrusters' surge impulse between them, the
// surge thrusters' effort over the run, the contact statistics, and the outcome rules. sil::RunRecorder is fed the
// plant's truth after every plant step and writes its part of dock::run_result_t.
#pragma once

#include <cstdint>
#include <string>

#include <dock/run_result_t.hpp>

#include "sil/plant/plant.hpp"
#include "sil/plant/station.hpp"
#include "sil/run/outcome.hpp"

namespace sil {

/// The outcome rules' constants (docs/sil-loop.md).
namespace outcome_rules {
constexpr double kSettleS = 1.0;          ///< docked: nose past the throat and in the tube this long [s]
constexpr double kTubeToleranceM = 0.05;  ///< nose within throat radius + this counts as in the tube [m]
constexpr double kStuckS = 10.0;          ///< stuck: in contact and no 5 cm of nose progress for this long [s]
constexpr double kStuckProgressM = 0.05;  ///< [m]
constexpr double kBackOutM = 2.0;         ///< missed: nose this far back in front of the mouth after crossing it [m]
constexpr double kDivergedM = 1.0e4;      ///< diverged: |CG position| beyond this [m]
}  // namespace outcome_rules

/// One sample of the nose for the crossing interpolation.
struct NoseSample {
    double t_s = 0.0;
    double nose_m[3] = {0, 0, 0};  ///< nose in {D}
    double cg_m[3] = {0, 0, 0};    ///< centre of gravity ({B}'s origin) in {D}
    double heading_rad = 0.0;
    double vel_d_mps[3] = {0, 0, 0};  ///< velocity over ground in {D}
};

/// The nose sample of a plant state (velocity over ground rotated to {D}).
NoseSample nose_sample(const PlantTruth& truth);

/// A plane crossing interpolated linearly within one step.
struct Crossing {
    double fraction = 0.0;  ///< where in the step (0..1]
    double t_s = 0.0;
    double x_m = 0.0;          ///< nose at the crossing, x (= the plane's x)
    double y_m = 0.0;          ///< nose at the crossing, y
    double z_m = 0.0;          ///< nose at the crossing, z
    double cg_x_m = 0.0;       ///< centre of gravity at the crossing, x
    double cg_y_m = 0.0;       ///< centre of gravity at the crossing, y
    double heading_rad = 0.0;  ///< interpolated along the shorter arc
    double vel_x_mps = 0.0;
    double vel_y_mps = 0.0;
    double speed_mps = 0.0;   ///< |velocity over ground| (3-D)
    double course_rad = 0.0;  ///< course over ground atan2(v_y, v_x); the heading below kStillSpeedMps
    double crab_rad = 0.0;    ///< wrap(heading - course); 0 below kStillSpeedMps
};

/// Below this horizontal speed over ground the course is undefined: it is reported as the heading
/// (crab angle 0) [m/s].
constexpr double kStillSpeedMps = 1.0e-6;

/// True if the nose goes from x < plane_x at a to x >= plane_x at b (a forward crossing); fills c
/// (nose, centre of gravity and velocity interpolated linearly at the crossing fraction).
bool find_crossing(double plane_x_m, const NoseSample& a, const NoseSample& b, Crossing* c);

/// The station geometry the outcome rules need (from StationParams).
struct OutcomeLimits {
    double mouth_x_m = -0.70;       ///< mouth plane [m]
    double mouth_radius_m = 0.50;   ///< mouth inner radius [m]
    double throat_radius_m = 0.16;  ///< throat / tube inner radius [m]
};

/// The outcome rules of docs/sil-loop.md, fed once per plant step (first match wins: diverged,
/// missed, docked, stuck, timeout). The outcome comes from the physics: crossing the mouth plane
/// outside the rim does not end a run (the hull may still meet the rim or the cone and slide in).
/// The recorder reports the section crossings it detects.
class OutcomeRules {
  public:
    explicit OutcomeRules(const OutcomeLimits& limits) : lim_(limits) {}

    /// The nose's first crossing of the mouth plane, at (y, z) (later calls are ignored).
    void on_mouth_crossing(double y_m, double z_m);
    /// The nose's first crossing of the throat plane inside the tube, after the mouth crossing.
    void on_throat_crossing() { throat_crossed_ = true; }

    bool mouth_crossed() const { return mouth_crossed_; }
    /// The mouth crossing lay inside the rim (sqrt(y^2 + z^2) <= mouth radius); informative only.
    bool crossed_inside_rim() const { return inside_rim_; }
    bool throat_crossed() const { return throat_crossed_; }
    /// True where a nose point at the throat plane is inside the tube (throat radius + tolerance).
    bool in_tube(double y_m, double z_m) const;

    /// After the plant step that ended at t_s; at_limit: this is the last step the time limit
    /// allows. Returns true when the run ends, with *outcome set.
    bool check(double t_s, const double cg_m[3], const double nose_m[3], int contact_count, bool at_limit,
               Outcome* outcome);

  private:
    OutcomeLimits lim_;
    bool mouth_crossed_ = false;
    bool inside_rim_ = false;
    bool throat_crossed_ = false;
    bool in_tube_ = false;
    double in_tube_since_s_ = 0.0;
    bool has_progress_ = false;
    double best_nose_x_m_ = 0.0;
    double progress_time_s_ = 0.0;
};

/// The crossings found in one plant step (at most one of each section).
struct StepCrossings {
    bool mouth = false;
    bool throat = false;
    Crossing mouth_crossing;
    Crossing throat_crossing;
};

/// The run recorder: sections, impulse, contacts and outcome of one run.
class RunRecorder {
  public:
    RunRecorder(const StationParams& station, double plant_step_s);

    /// After the plant step from `prev` to `now` (`stepped` false for the initial state at k = 0,
    /// which is only counted for contacts). Returns the crossings found in this step.
    const StepCrossings& on_plant_step(const PlantTruth& prev, const PlantTruth& now, bool stepped);

    /// The outcome rules after the step that ended at t_s (`at_limit`: the last step the time
    /// limit allows). Returns true when the run ends, with *outcome set.
    bool check(double t_s, const PlantTruth& now, bool at_limit, Outcome* outcome);

    /// Writes the sections, the impulse, the effort and the contact statistics into r.
    void fill(dock::run_result_t& r) const;

  private:
    OutcomeRules rules_;
    double mouth_x_m_;
    double dt_s_;
    StepCrossings step_{};
    bool mouth_recorded_ = false;
    bool throat_recorded_ = false;
    Crossing mouth_{};
    Crossing throat_{};
    double impulse_ns_ = 0.0;  // m_T: thrusters' surge impulse from the mouth to the throat crossing
    double effort_ns_ = 0.0;   // integral of |T_port| + |T_starboard| over the run (trapezoid) [N s]
    std::int64_t contact_steps_ = 0;
    double peak_contact_n_ = 0.0;
};

}  // namespace sil
