// User-set law parameters (`--set METHOD.PARAM=VALUE`), resolved through libdock's parameter
// descriptor table (libdock/include/libdock/dock_params.h): parsing, checking with the law's own
// validation, the canonical text of run_result_t::law_settings and the --list-params table; and
// the same for the go-around supervisor's table (`--set go-around.PARAM=VALUE`, go_around.h).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace sil {

/// One law parameter set away from its default (a `--set METHOD.PARAM=VALUE`, resolved through
/// libdock's parameter descriptor table).
struct LawSetting {
    int method_id = 0;        ///< dock_method_t 1..7
    std::uint32_t index = 0;  ///< row of the method's parameter table (dock_law_param_table)
    float value = 0.0f;       ///< the value (a CHOICE parameter: the choice's number)
};

/// One row of a method's parameter table, as the command line shows it.
struct LawParamInfo {
    std::string name;        ///< e.g. "lookahead_m"
    std::string unit;        ///< e.g. "m"
    bool choice = false;     ///< a CHOICE parameter (value = choice number)
    float min_value = 0.0f;  ///< allowed range, inclusive
    float max_value = 0.0f;
    float default_value = 0.0f;
    std::vector<std::string> choices;  ///< CHOICE: the names of values 0, 1, ...
};

/// The parameter table of a method id 1..7; throws std::invalid_argument for another id.
std::vector<LawParamInfo> law_param_table(int method_id);

/// Parses "METHOD.PARAM=VALUE" (a CHOICE parameter takes a choice name or its number). Throws
/// std::invalid_argument naming the parameter and its allowed range for an unknown method or
/// parameter, a malformed, non-finite or out-of-range value.
LawSetting parse_law_setting(const std::string& text);

/// Normalises a list of settings: the last setting of a parameter wins, values equal to the
/// default are dropped, the rest sorted by method id then table order. Then checks each method's
/// whole parameter set with libdock's own check (dock_law_param_check), so a combination the law
/// rejects is refused too; throws std::invalid_argument naming the parameter and its range.
std::vector<LawSetting> normalise_law_settings(const std::vector<LawSetting>& settings);

/// "method.param=value" joined by ';' (values in the shortest text that parses back to the same
/// float, choice parameters by name), in the order given.
std::string law_settings_text(const std::vector<LawSetting>& settings);

/// Parses law_settings_text's output back (the manifest's list): each item exactly as
/// law_setting_text writes it, the list as normalise_law_settings leaves it; throws
/// std::invalid_argument.
std::vector<LawSetting> parse_law_settings_list(const std::vector<std::string>& items);

/// The text of one setting: "method.param=value".
std::string law_setting_text(const LawSetting& setting);

/// The table of a method for `dock-sim --list-params METHOD`: one line per parameter with unit,
/// range (or the choices) and default.
std::string law_param_table_text(int method_id);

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
/// Parses "go-around.PARAM=VALUE"; throws std::invalid_argument as parse_law_setting does.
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
