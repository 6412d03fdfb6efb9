// Where a run's messages also travel on a real LCM (docs/sil-loop.md, "Three ways a run's messages
// travel"): the URL of the live tap or of the split run, its time bounds, and what it reports
// back. Plain data, carried by sil::RunSpec; sil/messaging/lcm_link.hpp does the work.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

namespace sil {

/// Figures of a run's traffic on the wire, filled by the run (read them after run_one returns).
struct WireReport {
    std::int64_t messages_sent = 0;      ///< contract messages published on the wire
    std::int64_t bytes_sent = 0;         ///< their encoded bytes
    std::int64_t messages_received = 0;  ///< contract messages received from the vehicle (split run)
    std::int64_t ticks = 0;              ///< control ticks the vehicle answered (split run)
    double loop_wall_s = 0.0;            ///< wall time of the run's loop [s]
    double wait_wall_s = 0.0;            ///< of it, waiting for the vehicle's replies (split run) [s]
    std::string vehicle_guidance;        ///< split run: where the vehicle's law runs ("host", "pil")
    std::string failure;                 ///< the link failure that ended the run or stopped the tap; empty: none
};

/// A run's real LCM. A default-constructed endpoint has no URL: the run's messages stay on the
/// in-process bus only.
struct WireEndpoint {
    std::string lcm_url;                 ///< any LCM URL (udpm://..., tcpq://..., memq://); empty: none
    bool external_vehicle = false;       ///< split run: the vehicle computer is another process on the wire
    int connect_timeout_ms = 10000;      ///< split run: SIM_START until a vehicle answers [ms]
    int reply_timeout_ms = 2000;         ///< split run: each tick's reply [ms]
    std::shared_ptr<WireReport> report;  ///< optional: figures of the run's traffic

    bool enabled() const { return !lcm_url.empty(); }
};

}  // namespace sil
