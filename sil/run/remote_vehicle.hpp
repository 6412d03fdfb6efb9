// The split run's vehicle computer as the plant process sees it (docs/sil-loop.md, "Split
// processes"): another process on a real LCM, driven in lock-step over the handshake of
// lcmtypes/lockstep.lcm. It takes VehicleSide's place in sil::run_one's loop: tick() is called at
// the same control ticks and returns with the vehicle's NAV_ESTIMATE, GUIDANCE_REF and
// THRUSTER_CMD of that tick queued on the plant's bus, in the order the vehicle published them.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include <dock/sim_start_t.hpp>
#include <dock/vehicle_state_t.hpp>

#include "sil/messaging/bus.hpp"
#include "sil/messaging/lcm_link.hpp"

namespace sil {

/// The split run's vehicle stopped answering within the reply timeout, lost messages, aborted
/// or the link broke (the run's outcome is vehicle_lost); what() names it in one line.
class VehicleLost : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

class RemoteVehicle {
  public:
    /// Brings the vehicle's messages from `link` into `bus` and listens for VEHICLE_STATE. `start`
    /// is the run's SIM_START (its run_id nonzero).
    RemoteVehicle(Bus& bus, LcmLink& link, const dock::sim_start_t& start, int connect_timeout_ms);
    RemoteVehicle(const RemoteVehicle&) = delete;
    RemoteVehicle& operator=(const RemoteVehicle&) = delete;

    /// Sends SIM_START every 100 ms until a vehicle answers READY. Throws std::runtime_error when
    /// none answers within the connect timeout, when it refuses the run or runs another law.
    void connect();

    /// One control tick at utime, as VehicleSide::tick: SIM_STEP, then waits for the vehicle's
    /// DONE, at most the reply timeout (the first tick: the connect timeout when longer, for the
    /// vehicle's own start-up). Throws VehicleLost, or GuidanceFault when the vehicle's law
    /// failed (its FAULT).
    void tick(std::int64_t utime, bool guidance_tick);

    /// SIM_STEP end with the run's outcome (sent whatever happened: a vehicle still there stops).
    void finish(int outcome, const std::string& outcome_name);

    std::int64_t ticks() const { return tick_; }               ///< ticks answered
    double wait_s() const { return wait_s_; }                  ///< wall time waiting for replies [s]
    const std::string& guidance() const { return guidance_; }  ///< the vehicle's READY: "host" or "pil"

  private:
    void on_state(const dock::vehicle_state_t& m);
    std::int64_t inputs_sent() const;
    [[noreturn]] void lost(const std::string& why);

    LcmLink& link_;
    dock::sim_start_t start_;
    int connect_timeout_ms_;
    std::vector<const char*> inputs_;  // the vehicle's input channels at the run's level
    std::vector<dock::vehicle_state_t> replies_;
    std::int64_t tick_ = 0;
    double wait_s_ = 0.0;
    std::string guidance_;
};

}  // namespace sil
