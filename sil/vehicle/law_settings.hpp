// User-set law parameters (`--set METHOD.PARAM=VALUE`), resolved through libdock's parameter
// descriptor table (libdock/include/libdock/dock_params.h): parsing, checking with the law's own
// validation, the canonical text of run_result_t::law_settings and the --list-params table.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace sil {

/// One law parameter set away from its default (a `--set METHOD.PARAM=VALUE`, resolved through
/// libdock's parameter descriptor table).
struct LawSetting {
    int method_id = 0;        ///< dock_method_t, 1..method_count() (methods.hpp)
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

/// The parameter table of a method id 1..method_count(); throws std::invalid_argument for another id.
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

/// Parses law_settings_text's output back (the manifest's list); throws std::invalid_argument.
std::vector<LawSetting> parse_law_settings_list(const std::vector<std::string>& items);

/// The text of one setting: "method.param=value".
std::string law_setting_text(const LawSetting& setting);

/// The table of a method for `dock-sim --list-params METHOD`: one line per parameter with unit,
/// range (or the choices) and default.
std::string law_param_table_text(int method_id);

}  // namespace sil
