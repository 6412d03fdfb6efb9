// Every settings table of a run in one catalog (sil/base/settings.hpp): the laws' (libdock's
// descriptor tables, sil/vehicle/law_settings.hpp), the sensors' and the navigation's
// (sil/sensing/sensing_settings.hpp) and the station's (sil/plant/station_settings.hpp). The one
// parser of `--set TABLE.PARAM=VALUE` (dock-sim, dock-sweep, dock-tools sweep), the canonical text
// of RUN_RESULT.law_settings and of the manifest's list, and --list-params (docs/parameters.md).
#pragma once

#include <string>
#include <vector>

#include "sil/base/settings.hpp"

namespace sil {

/// The catalog of every table: the laws in method-id order, then usbl, dvl, ahrs, depth,
/// navigation, station.
const SettingCatalog& setting_catalog();

/// SettingCatalog::parse on the catalog.
Setting parse_setting(const std::string& text);
/// SettingCatalog::normalise on the catalog: last wins, defaults dropped, table then row order,
/// each table's own check (libdock's for a law, the models' validate for the others).
std::vector<Setting> normalise_settings(const std::vector<Setting>& settings);
/// "table.param=value".
std::string setting_text(const Setting& setting);
/// The texts joined by ';' (RUN_RESULT.law_settings).
std::string settings_text(const std::vector<Setting>& settings);
/// The manifest's list back, in the canonical form; throws std::invalid_argument.
std::vector<Setting> parse_settings_list(const std::vector<std::string>& items);
/// --list-params TABLE: a method's or a bench table's rows; throws std::invalid_argument naming
/// every table for an unknown name.
std::string setting_table_text(const std::string& table);
/// True for a law's table id (a method), false for the bench's tables.
bool is_law_table(int table_id);

}  // namespace sil
