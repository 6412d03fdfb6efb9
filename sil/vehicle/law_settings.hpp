// The laws' parameters as settings tables (sil/base/settings.hpp): one table per method of
// libdock's table of the laws, its rows libdock's parameter descriptor rows
// (libdock/include/libdock/dock_params.h), its check libdock's own (dock_law_param_check). The one
// parser over these and the bench's other tables is sil/run/settings.hpp; the guidance adapter
// applies a run's law rows after libdock's defaults. The go-around supervisor's table
// (`--set go-around.PARAM=VALUE`, libdock/go_around.h) is a settings table of its own catalog: its
// settings are the manifest's supervisor_settings.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "sil/base/settings.hpp"

namespace sil {

/// The name settings had when only the laws had tables.
using LawSetting = Setting;

/// One table per method (id = dock_method_t, name = the method's name), in id order: every row of
/// libdock's descriptor table as a float row (row 0, dt_s, is the loop's and not settable).
std::vector<SettingTable> law_setting_tables();

// ---- the go-around supervisor (libdock/go_around.h) ----------------------------------------

/// The supervisor's name on the command line, in --set and in the manifest: "go-around".
extern const char* const kGoAroundName;

/// One supervisor parameter set away from its default (`--set go-around.PARAM=VALUE`).
struct SupervisorSetting {
    std::uint32_t index = 0;  ///< row of the supervisor's table (dock_go_around_param_table)
    float value = 0.0f;
};

/// True when text names the supervisor ("go-around.PARAM=VALUE").
bool is_supervisor_setting(const std::string& text);
/// Parses "go-around.PARAM=VALUE"; throws std::invalid_argument as SettingCatalog::parse does.
SupervisorSetting parse_supervisor_setting(const std::string& text);
/// The last setting of a parameter wins, defaults dropped, table order; then the whole set is
/// checked with libdock's dock_go_around_param_check (its rules included); throws
/// std::invalid_argument naming the parameter and its range.
std::vector<SupervisorSetting> normalise_supervisor_settings(const std::vector<SupervisorSetting>& settings);
/// "go-around.param=value"
std::string supervisor_setting_text(const SupervisorSetting& setting);
/// The texts joined by ';' in the order given.
std::string supervisor_settings_text(const std::vector<SupervisorSetting>& settings);
/// Parses the manifest's list back (canonical form required); throws std::invalid_argument.
std::vector<SupervisorSetting> parse_supervisor_settings_list(const std::vector<std::string>& items);
/// `dock-sim --list-params go-around`.
std::string supervisor_param_table_text();

/// What the run needs of the supervisor's parameters (defaults, then the settings): for its
/// automatic time limit (sil/run/scenario.hpp).
struct SupervisorPlan {
    int max_attempts = 1;          ///< most approaches [count]
    double standoff_m = 0.0;       ///< stand-off distance [m]
    double stop_decel_mps2 = 0.0;  ///< deceleration of a stop [m/s^2]
    double turn_rate_radps = 0.0;  ///< the turn in place's rate [rad/s]
};
/// The plan of a set of (normalised) settings; throws std::invalid_argument when libdock refuses them.
SupervisorPlan supervisor_plan(const std::vector<SupervisorSetting>& settings);

}  // namespace sil
