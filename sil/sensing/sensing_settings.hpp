// The sensors' and the navigation's parameters as settings tables (sil/base/settings.hpp), the
// laws' treatment for them: one row per number of sensors.hpp and navigation.hpp a run can set
// (name, unit, range, default, source), the tables usbl, dvl, ahrs, depth and navigation, and the
// configuration a run's settings give (docs/parameters.md, "Sensors and navigation").
#pragma once

#include <vector>

#include "sil/base/settings.hpp"
#include "sil/sensing/navigation.hpp"
#include "sil/sensing/sensors.hpp"

namespace sil {

/// Table ids of the sensing tables.
namespace sensing_table {
constexpr int kUsbl = kFirstBenchTableId;
constexpr int kDvl = kFirstBenchTableId + 1;
constexpr int kAhrs = kFirstBenchTableId + 2;
constexpr int kDepth = kFirstBenchTableId + 3;
constexpr int kNavigation = kFirstBenchTableId + 4;
}  // namespace sensing_table

/// Where the laws' information comes from at Levels 2 and 3 (navigation.information).
enum class NavigationInformation : int {
    Estimate = 0,  ///< the sensors through the navigation (the default)
    Truth = 1,     ///< the plant's truth, as at Level 1 (a reference for the sensitivity study)
};

/// What a run's sensing settings give: the sensors, the navigation (its measurement figures
/// matched to the sensors, default_navigation_params, then its own rows), the navigation prior's
/// sigma and the information source.
struct SensingConfig {
    SensorParams sensors = default_sensor_params();
    NavigationParams navigation = default_navigation_params();
    double prior_sigma_m = NavPrior{}.sigma_m;  ///< the surface fix's sigma per axis [m]
    int information = 0;                        ///< NavigationInformation
};

/// The tables usbl, dvl, ahrs, depth and navigation, each checked with the models' own validate.
std::vector<SettingTable> sensing_setting_tables();

/// The defaults with the rows of these tables in `settings` applied (other tables' rows ignored).
/// Throws std::invalid_argument for a set the models refuse.
SensingConfig sensing_config(const std::vector<Setting>& settings);

}  // namespace sil
