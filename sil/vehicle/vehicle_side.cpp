// The vehicle computer of a run: see sil/vehicle/vehicle_side.hpp.
#include "sil/vehicle/vehicle_side.hpp"

#include "sil/sensing/sensors.hpp"

namespace sil {

VehicleSide::VehicleSide(Bus& bus, int level, const NavPrior& prior, StationEstimate station_estimate,
                         const GuidanceConfig& guidance, const LowLevelControlParams& control, bool logging,
                         const NavigationParams& navigation, bool truth_information)
    : bus_(bus), logging_(logging), nav_(navigation), guidance_(guidance), control_(control) {
    // The truth as information: the navigation's Level 1 pass-through, whatever the run's level.
    nav_.reset(truth_information ? 1 : level, prior, station_estimate);
    if (level == 1 || truth_information) {
        bus_.subscribe(channel::kPlantTruth, &VehicleSide::on_truth, this);
        bus_.listen(channel::kPlantTruth);
    } else {
        bus_.subscribe(channel::kUsblFix, &VehicleSide::on_usbl, this);
        bus_.subscribe(channel::kDvl, &VehicleSide::on_dvl, this);
        bus_.subscribe(channel::kAhrsDepth, &VehicleSide::on_ahrs, this);
        bus_.listen(channel::kUsblFix);
        bus_.listen(channel::kDvl);
        bus_.listen(channel::kAhrsDepth);
    }
}

void VehicleSide::on_truth(const lcm::ReceiveBuffer*, const std::string&, const dock::plant_truth_t* m) {
    nav_.on_truth(sensor_truth_of(static_cast<double>(m->utime) * 1e-6, *m));
}
void VehicleSide::on_usbl(const lcm::ReceiveBuffer*, const std::string&, const dock::usbl_fix_t* m) {
    nav_.on_usbl(*m);
}
void VehicleSide::on_dvl(const lcm::ReceiveBuffer*, const std::string&, const dock::dvl_t* m) { nav_.on_dvl(*m); }
void VehicleSide::on_ahrs(const lcm::ReceiveBuffer*, const std::string&, const dock::ahrs_depth_t* m) {
    nav_.on_ahrs_depth(*m);
}

void VehicleSide::tick(std::int64_t utime, bool guidance_tick) {
    est_ = nav_.step(static_cast<double>(utime) * 1e-6);
    if (guidance_tick || !has_ref_) {
        ref_ = guidance_.step(est_);
        has_ref_ = true;
    }
    cmd_ = control_.step(utime, ref_.heading_ref_rad, ref_.surge_ref_mps, est_);
    if (logging_) {
        bus_.publish(channel::kNavEstimate, est_);
        if (guidance_tick) {
            bus_.publish(channel::kGuidanceRef, ref_);
        }
    }
    bus_.publish(channel::kThrusterCmd, cmd_);
}

}  // namespace sil
