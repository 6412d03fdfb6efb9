// The vehicle computer as a process of its own (dock-vehicle; docs/sil-loop.md, "Split
// processes"): the same sil::VehicleSide that sil::run_one builds (navigation, the guidance
// adapter with libdock or the PIL firmware, low-level control) on a bus of its own, linked to a
// real LCM, stepping in lock-step with a plant process over the handshake of
// lcmtypes/lockstep.lcm. The run's set-up (level, navigation prior, docking speed, station
// estimate) comes in SIM_START; the law, its settings and the controller are the vehicle's own.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "sil/messaging/lcm_link.hpp"
#include "sil/pil/pil_config.hpp"
#include "sil/vehicle/law_settings.hpp"
#include "sil/vehicle/low_level_control.hpp"

namespace sil {

/// What the vehicle computer is configured with (its command line and its own vehicle model).
struct VehicleServerConfig {
    int method_id = 0;               ///< the law it runs, dock_method_t 1..7
    std::vector<Setting> settings;   ///< its --set rows away from the defaults: its law's and the navigation's
    std::string settings_text;       ///< their canonical text (run_result_t's law_settings; a run asking
                                     ///< for other settings is refused)
    PilEndpoint pil;                 ///< processor-in-the-loop: the law on the firmware
    LowLevelControlParams control;   ///< its controller (control.dt_s: its control period)
    int connect_timeout_ms = 60000;  ///< how long to wait for a SIM_START [ms]
    int peer_timeout_ms = 2000;      ///< how long to wait for the next tick, beyond the plant's pacing [ms]
};

/// How serving a run ended.
enum class VehicleServerEnd {
    Finished,   ///< the plant ended the run (SIM_STEP end): outcome / outcome_name are its outcome
    NoPlant,    ///< no SIM_START within the connect timeout
    PlantLost,  ///< the plant stopped sending ticks within the timeout
    Refused,    ///< the SIM_START asked for a run this vehicle does not serve (text says why)
    Failed,     ///< the link broke, messages were lost or arrived out of order (text says why)
};

struct VehicleServerResult {
    VehicleServerEnd end = VehicleServerEnd::Failed;
    std::string text;                     ///< one line: what happened (the cause for every end but Finished)
    int outcome = -1;                     ///< Finished: the run's outcome code
    std::string outcome_name;             ///< Finished: its name
    std::int64_t ticks = 0;               ///< control ticks served
    std::int64_t last_utime = 0;          ///< simulated time of the last tick served [us]
    std::string guidance_fault;           ///< the law's failure (PIL), when a tick answered FAULT or LINK_FAULT
    bool guidance_fault_is_link = false;  ///< the tick answered LINK_FAULT: the PIL link or emulator failed
    // the run's identity, from SIM_START
    int level = 0;
    double current_x_mps = 0.0;
    double current_y_mps = 0.0;
    int current_index = -1;
    int trial = 0;
    std::int64_t messages_sent = 0;      ///< contract messages published (NAV_ESTIMATE, GUIDANCE_REF, THRUSTER_CMD)
    std::int64_t messages_received = 0;  ///< contract messages received (the vehicle's inputs)
};

/// Serves one run on an LCM at lcm_url: waits for a SIM_START, answers READY (or REFUSED), then
/// every SIM_STEP tick with the vehicle side's messages and DONE (or FAULT), until SIM_STEP end, a
/// lost plant or a broken link. Never waits longer than the configured timeouts. Throws
/// std::runtime_error when LCM refuses the URL.
VehicleServerResult serve_vehicle_run(const std::string& lcm_url, const VehicleServerConfig& config);

/// Where the law runs: "host" or "pil".
std::string guidance_kind(const PilEndpoint& pil);

}  // namespace sil
