// The vehicle computer of a run (docs/sil-loop.md): navigation, guidance (libdock through
// sil::GuidanceAdapter) and low-level control. It subscribes to what the vehicle senses (the
// sensor messages at Levels 2/3, PLANT_TRUTH at Level 1) and publishes THRUSTER_CMD, plus
// NAV_ESTIMATE and GUIDANCE_REF when the run writes a log.
#pragma once

#include <cstdint>
#include <string>

#include <lcm/lcm-cpp.hpp>

#include <dock/ahrs_depth_t.hpp>
#include <dock/dvl_t.hpp>
#include <dock/guidance_ref_t.hpp>
#include <dock/nav_estimate_t.hpp>
#include <dock/plant_truth_t.hpp>
#include <dock/thruster_cmd_t.hpp>
#include <dock/usbl_fix_t.hpp>

#include "sil/messaging/bus.hpp"
#include "sil/sensing/navigation.hpp"
#include "sil/vehicle/guidance_adapter.hpp"
#include "sil/vehicle/low_level_control.hpp"

namespace sil {

class VehicleSide {
  public:
    /// Builds the navigation (with `navigation`'s parameters, reset at `level` from `prior`, with
    /// the Level 2/3 station-estimate mode), the law and the controller, and subscribes its inputs
    /// on the bus. `logging`: also publish NAV_ESTIMATE / GUIDANCE_REF. `truth_information`: at
    /// Levels 2/3 the navigation passes PLANT_TRUTH through as at Level 1 (navigation.information).
    VehicleSide(Bus& bus, int level, const NavPrior& prior, StationEstimate station_estimate,
                const GuidanceConfig& guidance, const LowLevelControlParams& control, bool logging,
                const NavigationParams& navigation = default_navigation_params(), bool truth_information = false);
    VehicleSide(const VehicleSide&) = delete;
    VehicleSide& operator=(const VehicleSide&) = delete;

    /// One control tick at utime (navigation step, the guidance step when `guidance_tick`,
    /// the controller): publishes THRUSTER_CMD (and the log-only messages).
    void tick(std::int64_t utime, bool guidance_tick);

    const dock::nav_estimate_t& estimate() const { return est_; }
    const dock::guidance_ref_t& reference() const { return ref_; }
    /// Approaches begun so far (GuidanceAdapter::attempts).
    int attempts() const { return guidance_.attempts(); }

  private:
    void on_truth(const lcm::ReceiveBuffer*, const std::string&, const dock::plant_truth_t* m);
    void on_usbl(const lcm::ReceiveBuffer*, const std::string&, const dock::usbl_fix_t* m);
    void on_dvl(const lcm::ReceiveBuffer*, const std::string&, const dock::dvl_t* m);
    void on_ahrs(const lcm::ReceiveBuffer*, const std::string&, const dock::ahrs_depth_t* m);

    Bus& bus_;
    bool logging_;
    Navigation nav_;
    GuidanceAdapter guidance_;
    LowLevelControl control_;
    dock::nav_estimate_t est_{};
    dock::guidance_ref_t ref_{};
    dock::thruster_cmd_t cmd_{};
    bool has_ref_ = false;
};

}  // namespace sil
