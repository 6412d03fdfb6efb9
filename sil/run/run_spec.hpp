// What defines one docking run (sil::RunSpec): the data dock-sim, dock-sweep and the tests build,
// that sil::run_one runs and sil/run/run_spec_check.hpp checks.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "sil/messaging/wire_config.hpp"
#include "sil/pil/pil_config.hpp"
#include "sil/vehicle/law_settings.hpp"

namespace sil {

/// Everything that defines a run. A scenario is data: dock-sim and dock-sweep build one of these.
struct RunSpec {
    int method_id = 0;                  ///< dock_method_t (libdock/include/libdock/dock_law.h), 1..method_count(),
                                        ///< or kHoldMethodId (no law: sil/vehicle/methods.hpp)
    int level = 1;                      ///< benchmark level 1, 2 or 3 (docs/conventions.md)
    double current_x_mps = 0.0;         ///< ocean current in {D}, x [m/s]
    double current_y_mps = 0.0;         ///< ocean current in {D}, y [m/s]
    int current_index = -1;             ///< index in the sweep's current grid; -1 off the grid
    int trial = 0;                      ///< trial number within the current
    double start_x_m = -300.0;          ///< nominal start position in {D}, x [m]
    double start_y_m = 0.0;             ///< nominal start position in {D}, y [m]
    double start_heading_rad = 0.0;     ///< nominal start heading [rad]
    bool perturb_start = true;          ///< Level 1: perturb the start by the trial's seeded draw; false in the
                                        ///< region studies, whose grid is the sampling (docs/regions.md)
    double dock_speed_mps = 0.0;        ///< u_dock; 0 selects the level's default (1.0, 1.0, 0.3 m/s)
    double time_limit_s = 0.0;          ///< 0 selects the automatic limit (scales with distance / u_dock)
    std::string log_path;               ///< write a full LCM event log here; empty: no log
    bool zero_wall_time = false;        ///< write wall_time_s = 0 so that two logs compare byte for byte
    PilEndpoint pil;                    ///< processor-in-the-loop: the law runs on the firmware (docs/pil.md)
    std::vector<Setting> law_settings;  ///< every --set of the run: its law's rows (after libdock's defaults)
                                        ///< and the bench's (sensors, navigation, station; sil/run/settings.hpp)
    std::string station_estimate =
        "fixes";                   ///< Levels 2/3: "fixes", "fixes-gated" or "filtered" (sil::StationEstimate)
    WireEndpoint wire;             ///< a real LCM: the live tap, or the split run's link (docs/sil-loop.md)
    double realtime_factor = 0.0;  ///< > 0: simulated seconds per wall second the loop keeps to; 0 as fast as it goes
    std::string supervisor;        ///< "" (the law alone) or "go-around" (libdock/go_around.h, docs/go-around.md)
    std::vector<SupervisorSetting> supervisor_settings;  ///< the supervisor's parameters away from its defaults
};

}  // namespace sil
