// The station's geometry as a settings table: see sil/plant/station_settings.hpp.
#include "sil/plant/station_settings.hpp"

#include <stdexcept>
#include <string>

namespace sil {

namespace {

StationParams apply(const SettingValues& values) {
    StationParams p;
    for (const auto& [index, value] : values) {
        if (index != 0) throw std::invalid_argument("station: row out of the table");
        p.mouth_radius_m = value;
    }
    validate(p);
    return p;
}

}  // namespace

SettingTable station_setting_table() {
    SettingTable t;
    t.id = kStationTableId;
    t.name = "station";
    t.what = "the funnel station's assumed geometry (docs/vehicle-and-station-sources.md)";
    SettingRow r;
    r.name = "mouth_radius_m";
    r.unit = "m";
    r.min_value = 0.2;
    r.max_value = 5.0;
    r.default_value = StationParams{}.mouth_radius_m;
    r.source = "assumption: phi_dock = 1.0 m, with the mouth plane 0.7 m in front of the centre g <= 0 exactly "
               "outside the rim in the nose reading, not in the survey reading (docs/regions.md; Fig. 15 not "
               "available); the throat (0.16 m) and the mouth plane stay";
    t.rows.push_back(r);
    t.check = [](const SettingValues& values) {
        try {
            (void)apply(values);
        } catch (const std::invalid_argument& e) {
            throw std::invalid_argument(std::string("the settings of station: ") + e.what());
        }
    };
    return t;
}

StationParams station_params(const std::vector<Setting>& settings) {
    return apply(values_of(settings, kStationTableId));
}

}  // namespace sil
