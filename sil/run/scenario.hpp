// The set-up of a run that is the same for every run (docs/sil-loop.md): the loop's fixed rates,
// the docking speed of each level, the automatic time limit, the Level 1 start perturbation, the
// protocol grid's index of a current, and the low-level controller tuned on the plant's model.
#pragma once

#include "sil/base/angle.hpp"
#include "sil/plant/vehicle_params.hpp"
#include "sil/run/run_spec.hpp"
#include "sil/vehicle/low_level_control.hpp"

namespace sil {

/// Fixed rates of the loop (the plant step itself comes from the plant: sil::kPlantStepS).
namespace loop_rates {
constexpr double kControlPeriodS = 0.10;   ///< navigation step + low-level control (10 Hz)
constexpr double kGuidancePeriodS = 0.10;  ///< libdock guidance step (10 Hz)
constexpr double kLogPeriodS = 0.10;       ///< PLANT_TRUTH / THRUSTERS in an event log (10 Hz)
}  // namespace loop_rates

/// The automatic time limit: distance / u_dock * kTimeLimitFactor + kTimeLimitMarginS.
namespace time_limit {
constexpr double kTimeLimitFactor = 1.5;    ///< [1]
constexpr double kTimeLimitMarginS = 60.0;  ///< [s]
}  // namespace time_limit

/// Level 1 start perturbation (uniform, from Rng(seed, stream::start_perturbation), drawn x, y,
/// heading in that order).
namespace start_perturbation {
constexpr double kPositionM = 0.5;                 ///< x and y in +-0.5 m
constexpr double kHeadingRad = 1.0 * kPi / 180.0;  ///< heading in +-1 deg
}  // namespace start_perturbation

/// Default docking speed of a level (1.0, 1.0, 0.3 m/s); throws std::invalid_argument otherwise.
double level_dock_speed_mps(int level);

/// The automatic time limit: distance / u_dock * 1.5 + 60 s.
double automatic_time_limit_s(double distance_m, double dock_speed_mps);

/// The automatic time limit of a spec from its start distance: automatic_time_limit_s, plus with
/// the go-around supervisor the time of its extra attempts, (max_attempts - 1) * 1.5 *
/// (u_dock / stop_decel + pi / turn_rate + 2 standoff / u_dock): each extra attempt stops, turns in
/// place, flies out to the stand-off point and approaches again from it (docs/go-around.md). Throws
/// std::invalid_argument for an unknown supervisor or settings libdock refuses.
double spec_automatic_time_limit_s(const RunSpec& spec, double distance_m, double dock_speed_mps);

/// The protocol grid index of a current (9 x 9, -0.4..0.4 step 0.1 on both axes, index
/// i_u * 9 + i_v as in sil::SweepRequest) if it lies on the grid within 1e-9 m/s, else -1.
int protocol_current_index(double current_x_mps, double current_y_mps);

/// The low-level controller tuned on the plant's nominal model: its feed-forward drag, inertia and
/// buoyancy and its thruster maps come from the vehicle parameters (a vehicle's controller is
/// configured with its own model); gains and rates are the defaults of LowLevelControlParams.
LowLevelControlParams controller_params_for(const VehicleParams& vehicle, double control_period_s);

}  // namespace sil
