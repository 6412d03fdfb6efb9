// The plant side of a run: see sil/run/plant_side.hpp.
#include "sil/run/plant_side.hpp"

#include "sil/run/plant_messages.hpp"

namespace sil {

PlantSide::PlantSide(Bus& bus, int level, std::uint64_t seed, double plant_step_s, const PlantSideConfig& config)
    : bus_(bus), level_(level), publish_truth_(config.publish_truth), plant_(sparus2_params(), config.station),
      line_of_sight_(plant_) {
    bus_.subscribe(channel::kThrusterCmd, &PlantSide::on_cmd, this);
    bus_.listen(channel::kThrusterCmd);
    if (level_ >= 2) {
        sensors_.reset(new SensorSuite(config.sensors, plant_step_s, seed));
        sensors_->set_line_of_sight(&line_of_sight_);
    }
}

void PlantSide::on_cmd(const lcm::ReceiveBuffer*, const std::string&, const dock::thruster_cmd_t* m) {
    for (int i = 0; i < 3; ++i) {
        setpoints_[static_cast<std::size_t>(i)] = m->setpoint[i];
    }
}

void PlantSide::step(double dt_s) { plant_.step(dt_s, setpoints_); }

void PlantSide::publish(std::int64_t utime, double t_s, bool control_tick, bool log_tick) {
    const PlantTruth& truth = plant_.truth();
    if (sensors_) {
        const SensorOutputs& out = sensors_->step(t_s, sensor_truth_of(truth.time_s, truth));
        if (out.has_usbl) {
            bus_.publish(channel::kUsblFix, out.usbl);
        }
        if (out.has_dvl) {
            bus_.publish(channel::kDvl, out.dvl);
        }
        if (out.has_ahrs_depth) {
            bus_.publish(channel::kAhrsDepth, out.ahrs_depth);
        }
    }
    if (((level_ == 1 || publish_truth_) && control_tick) || log_tick) {
        bus_.publish(channel::kPlantTruth, truth_message(utime, truth));
    }
    if (log_tick) {
        bus_.publish(channel::kThrusters, thrusters_message(utime, truth));
    }
}

}  // namespace sil
