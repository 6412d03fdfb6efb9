// The checks of a run's specification that can be made before anything runs or is written: the
// rules of sil::run_one (its check of the spec and of the start pose), plus the caps that bound a
// run's simulated time and so the size of its event log. dock-sim and dock-sweep call it first, so
// a scenario the run would refuse never reaches a results directory.
#pragma once

#include <string>

#include "sil/run/run_spec.hpp"

namespace sil {

namespace run_caps {
/// Longest simulated time of any run, automatic or explicit limit [s] (10 h). The protocol's
/// slowest run (Level 3, 300 m at 0.3 m/s) has an automatic limit of 300 / 0.3 * 1.5 + 60 =
/// 1,560 s; a 5 km start at 0.3 m/s needs 5000 * sqrt(2) / 0.3 * 1.5 + 60 = 35,415 s.
constexpr double kMaxSimTimeS = 36000.0;
/// Smallest docking speed u_dock [m/s]; below it no start within 5 km fits under kMaxSimTimeS
/// anyway (1 km at 0.05 m/s: 30,060 s).
constexpr double kMinDockSpeedMps = 0.05;
/// Largest docking speed u_dock [m/s] (run_one's own bound).
constexpr double kMaxDockSpeedMps = 1.5;
/// |x| and |y| of the start within this [m] (run_one's own bound).
constexpr double kMaxStartDistanceM = 5000.0;
/// The mouth plane of the station in {D}, x [m] (StationParams::mouth_x_m).
constexpr double kMouthPlaneXM = -0.70;
/// Hull length of the vehicle [m] (sparus2_params().length_m): the nose is L/2 ahead of {B}.
constexpr double kVehicleLengthM = 1.6;
/// run_one's rule: the nominal start puts the nose at least 0.5 m in front of the mouth plane, the
/// Level 1 perturbation (up to 0.5 m) included: x_start <= -0.70 - 0.5 - 0.8 - 0.5 = -2.5 m.
constexpr double kMaxStartXM = kMouthPlaneXM - 0.5 - 0.5 * kVehicleLengthM - 0.5;
/// The nose's rule for a start without the Level 1 perturbation (RunSpec::perturb_start false, the
/// region studies): the nose, L/2 ahead of {B} along the heading, at least 0.5 m in front of the
/// mouth plane: x_start + 0.8 cos(heading) <= -0.70 - 0.5 = -1.2 m.
constexpr double kMaxUnperturbedNoseXM = kMouthPlaneXM - 0.5;
/// Largest realtime factor (simulated s per wall s) a paced run may ask for.
constexpr double kMaxRealtimeFactor = 1e6;
/// Longest connect or reply timeout of a split run [ms] (10 min).
constexpr int kMaxWireTimeoutMs = 600000;
}  // namespace run_caps

/// The simulated time limit a spec gets [s]: spec.time_limit_s, or the automatic limit of the
/// nominal start's distance (plus the Level 1 perturbation's largest 0.5 m per axis) at the spec's
/// docking speed. Requires a spec that passed check_run_spec's other rules.
double run_time_limit_bound_s(const RunSpec& spec);

/// Checks a spec: method 1..method_count() (libdock's table of the laws) or kHoldMethodId (without PIL,
/// supervisor, external vehicle or Level 1 perturbation), level 1..3, finite currents within +-5 m/s,
/// current index -1 or 0..32767, trial >= 0, finite start within 5 km with x <= run_caps::kMaxStartXM (unperturbed: the
/// nose's x <= kMaxUnperturbedNoseXM), heading within
/// +-180 deg, docking speed 0 (the level's) or kMinDockSpeedMps..kMaxDockSpeedMps, time limit 0
/// (automatic) or > 0, and the resulting limit <= run_caps::kMaxSimTimeS; station estimate
/// "fixes", "fixes-gated" or "filtered"; realtime factor 0 or up to 1e6; an external vehicle only
/// with an LCM URL and without a PIL endpoint (the vehicle process has it); wire timeouts
/// 1..600000 ms. Throws std::invalid_argument naming the field and its allowed range.
void check_run_spec(const RunSpec& spec);

}  // namespace sil
