// The plant side of a run (docs/sil-loop.md): the plant, the sensors (Levels 2/3) and what they
// publish. It receives THRUSTER_CMD (held until the next one) and publishes USBL_FIX, DVL,
// AHRS_DEPTH (Levels 2/3), PLANT_TRUTH (the Level 1 navigation's input at the control rate; with a
// log also at the log rate) and THRUSTERS (with a log).
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>

#include <lcm/lcm-cpp.hpp>

#include <dock/thruster_cmd_t.hpp>

#include "sil/messaging/bus.hpp"
#include "sil/plant/plant.hpp"
#include "sil/sensing/sensors.hpp"

namespace sil {

/// What a run's settings make of the plant side (sil/run/settings.hpp).
struct PlantSideConfig {
    SensorParams sensors = default_sensor_params();  ///< the sensors of Levels 2/3
    StationParams station;                           ///< the station's geometry
    bool publish_truth = false;  ///< Levels 2/3: also PLANT_TRUTH at the control rate (navigation.information=truth)
};

class PlantSide {
  public:
    /// Subscribes THRUSTER_CMD on the bus; builds the plant with the config's station and, at
    /// Levels 2/3, the sensors (seeded with `seed`), their USBL's line of sight the plant's.
    PlantSide(Bus& bus, int level, std::uint64_t seed, double plant_step_s,
              const PlantSideConfig& config = PlantSideConfig{});
    PlantSide(const PlantSide&) = delete;
    PlantSide& operator=(const PlantSide&) = delete;

    Plant& plant() { return plant_; }
    const PlantTruth& truth() const { return plant_.truth(); }

    /// One plant step with the setpoints of the last THRUSTER_CMD (zero before the first). Throws
    /// std::runtime_error when the plant's state becomes non-finite (the run diverged).
    void step(double dt_s);

    /// Publishes what is due after the step at utime (t_s): the sensor messages; PLANT_TRUTH at
    /// Level 1 (or with publish_truth) on control ticks, and on log ticks; THRUSTERS on log ticks.
    void publish(std::int64_t utime, double t_s, bool control_tick, bool log_tick);

  private:
    void on_cmd(const lcm::ReceiveBuffer*, const std::string&, const dock::thruster_cmd_t* m);

    // The USBL's line of sight: a segment test against the plant's geometry.
    class PlantLineOfSight : public LineOfSight {
      public:
        explicit PlantLineOfSight(const Plant& plant) : plant_(plant) {}
        bool clear(const double a[3], const double b[3]) const override { return plant_.segment_clear(a, b); }

      private:
        const Plant& plant_;
    };

    Bus& bus_;
    int level_;
    bool publish_truth_;
    Plant plant_;
    PlantLineOfSight line_of_sight_;
    std::unique_ptr<SensorSuite> sensors_;
    std::array<double, 3> setpoints_{0.0, 0.0, 0.0};
};

}  // namespace sil
