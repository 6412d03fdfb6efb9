// The pre-run checks of a RunSpec: see sil/run/run_spec_check.hpp.
#include "sil/run/run_spec_check.hpp"

#include <cmath>
#include <stdexcept>

#include "sil/base/angle.hpp"
#include "sil/base/text.hpp"
#include "sil/run/scenario.hpp"
#include "sil/vehicle/law_settings.hpp"
#include "sil/vehicle/methods.hpp"

namespace sil {

double run_time_limit_bound_s(const RunSpec& spec) {
    if (spec.time_limit_s > 0.0) return spec.time_limit_s;
    const double u_dock = spec.dock_speed_mps > 0.0 ? spec.dock_speed_mps : level_dock_speed_mps(spec.level);
    const double p = (spec.level == 1 && spec.perturb_start) ? start_perturbation::kPositionM : 0.0;
    const double distance = std::hypot(std::fabs(spec.start_x_m) + p, std::fabs(spec.start_y_m) + p);
    return spec_automatic_time_limit_s(spec, distance, u_dock);
}

void check_run_spec(const RunSpec& s) {
    const auto bad = [](const std::string& what) { throw std::invalid_argument(what); };
    if ((s.method_id < 1 || s.method_id > method_count()) && s.method_id != kHoldMethodId) {
        bad("method id must be " + method_id_range() + " (got " + std::to_string(s.method_id) + ")");
    }
    if (s.method_id == kHoldMethodId) {
        if (s.perturb_start) bad("hold runs in the entrance-region study only: its start is not perturbed");
        if (s.pil.enabled() || !s.supervisor.empty() || s.wire.external_vehicle) {
            bad("hold runs no law: not with --pil, a supervisor or an external vehicle");
        }
    }
    if (s.level < 1 || s.level > 3) bad("level must be 1, 2 or 3 (got " + std::to_string(s.level) + ")");
    if (!(std::isfinite(s.current_x_mps) && std::isfinite(s.current_y_mps)) || std::fabs(s.current_x_mps) > 5.0 ||
        std::fabs(s.current_y_mps) > 5.0) {
        bad("current components must be finite and within +-5 m/s");
    }
    if (s.current_index < -1 || s.current_index > 32767) bad("current index must be -1 (off the grid) or 0..32767");
    if (s.trial < 0) bad("trial must be >= 0");
    if (!(std::isfinite(s.start_x_m) && std::isfinite(s.start_y_m) && std::isfinite(s.start_heading_rad))) {
        bad("start pose must be finite");
    }
    if (std::fabs(s.start_x_m) > run_caps::kMaxStartDistanceM ||
        std::fabs(s.start_y_m) > run_caps::kMaxStartDistanceM) {
        bad("start position must be within 5 km of the station (|x|, |y| <= 5000 m; got " + format_number(s.start_x_m) +
            ", " + format_number(s.start_y_m) + ")");
    }
    const double nose_x_m = s.start_x_m + 0.5 * run_caps::kVehicleLengthM * std::cos(s.start_heading_rad);
    if (!s.perturb_start) {
        if (nose_x_m > run_caps::kMaxUnperturbedNoseXM + 1e-9) {
            bad("start " + format_number(s.start_x_m) + "," + format_number(s.start_y_m) +
                " puts the nose at x = " + format_number(nose_x_m) +
                " m, less than 0.5 m in front of the mouth plane (x = -0.7 m): the nose "
                "must be at x <= " +
                format_number(run_caps::kMaxUnperturbedNoseXM) + " m");
        }
    } else if (s.start_x_m > run_caps::kMaxStartXM) {
        bad("start x " + format_number(s.start_x_m) +
            " m puts the nose less than 0.5 m in front of the mouth plane "
            "(x = -0.7 m, nose 0.8 m ahead, Level 1 perturbation 0.5 m): x must be <= " +
            format_number(run_caps::kMaxStartXM) + " m");
    }
    if (std::fabs(s.start_heading_rad) > kPi + 1e-12) bad("start heading must be within +-180 deg");
    if (!(std::isfinite(s.dock_speed_mps) &&
          (s.dock_speed_mps == 0.0 ||
           (s.dock_speed_mps >= run_caps::kMinDockSpeedMps && s.dock_speed_mps <= run_caps::kMaxDockSpeedMps)))) {
        bad("docking speed must be 0 (the level's default) or within " + format_number(run_caps::kMinDockSpeedMps) +
            ".." + format_number(run_caps::kMaxDockSpeedMps) + " m/s (got " + format_number(s.dock_speed_mps) + ")");
    }
    if (!s.supervisor.empty() && s.supervisor != kGoAroundName) {
        bad("supervisor must be 'go-around' or none (got '" + s.supervisor + "')");
    }
    if (s.supervisor.empty() && !s.supervisor_settings.empty()) bad("go-around settings without the supervisor");
    if (!(std::isfinite(s.time_limit_s) && s.time_limit_s >= 0.0)) {
        bad("time limit must be 0 (automatic) or > 0 s (got " + format_number(s.time_limit_s) + ")");
    }
    const double limit = run_time_limit_bound_s(s);
    if (!(limit <= run_caps::kMaxSimTimeS)) {
        bad(std::string(s.time_limit_s > 0.0 ? "time limit " : "automatic time limit (distance / u_dock * 1.5 + 60) ") +
            format_number(limit) + " s exceeds the cap of " + format_number(run_caps::kMaxSimTimeS) +
            " s simulated; start closer, dock faster or set a shorter --time-limit");
    }
    if (s.station_estimate != "fixes" && s.station_estimate != "fixes-gated" && s.station_estimate != "filtered") {
        bad("station estimate must be 'fixes', 'fixes-gated' or 'filtered' (got '" + s.station_estimate + "')");
    }
    if (!(std::isfinite(s.realtime_factor) && s.realtime_factor >= 0.0 &&
          s.realtime_factor <= run_caps::kMaxRealtimeFactor)) {
        bad("realtime factor must be 0 (as fast as it goes) or > 0 up to 1e6");
    }
    if (s.wire.external_vehicle) {
        if (!s.wire.enabled()) bad("an external vehicle needs an LCM URL to reach it");
        if (s.pil.enabled()) bad("in a split run the law runs in the vehicle process: give it the PIL endpoint");
        if (!s.supervisor.empty())
            bad("the go-around supervisor runs in this process only, not with an external vehicle");
    }
    const auto bound = [&](int ms, const char* what) {
        if (ms < 1 || ms > run_caps::kMaxWireTimeoutMs) bad(std::string(what) + " must be 1..600000 ms");
    };
    bound(s.wire.connect_timeout_ms, "the connect timeout");
    bound(s.wire.reply_timeout_ms, "the reply timeout");
}

}  // namespace sil
