// The station's assumed geometry as a settings table (sil/base/settings.hpp): the funnel's mouth
// radius, our assumption for the survey's Fig. 15 (docs/vehicle-and-station-sources.md), so that
// the sensitivity study can ask what the results owe to it.
#pragma once

#include <vector>

#include "sil/base/settings.hpp"
#include "sil/plant/station.hpp"

namespace sil {

/// Table id of the station table.
constexpr int kStationTableId = kFirstBenchTableId + 5;

/// The table "station", checked with validate(StationParams).
SettingTable station_setting_table();

/// The default station with the rows of its table in `settings` applied (other rows ignored).
StationParams station_params(const std::vector<Setting>& settings);

}  // namespace sil
