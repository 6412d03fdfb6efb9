// The laws' parameters as settings tables: see sil/vehicle/law_settings.hpp.
// With methods.cpp and guidance_adapter.cpp, the only SIL sources that include libdock (it reads
// the tables; the adapter applies the settings).
#include "sil/vehicle/law_settings.hpp"

#include <stdexcept>
#include <string>
#include <utility>

#include "libdock/dock_law.h"
#include "libdock/dock_params.h"
#include "libdock/go_around.h"
#include "sil/vehicle/methods.hpp"

namespace sil {

namespace {

constexpr float kGuidanceDtS = 0.1f;  // the loop's guidance period (loop_rates::kGuidancePeriodS)

std::string text_or(const char* s, const char* fallback) { return s != nullptr ? s : fallback; }

SettingRow row_of(const dock_param_desc_t& d, std::uint32_t index) {
    SettingRow r;
    r.name = text_or(d.name, "?");
    r.unit = text_or(d.unit, "");
    r.choice = d.kind == DOCK_PARAM_CHOICE;
    r.min_value = static_cast<double>(d.min_value);
    r.max_value = static_cast<double>(d.max_value);
    r.default_value = static_cast<double>(d.default_value);
    r.single_precision = true;
    if (r.choice) {
        for (int c = 0; c <= static_cast<int>(d.max_value); ++c)
            r.choices.push_back(d.choice_names != nullptr ? text_or(d.choice_names[c], "?") : std::to_string(c));
    }
    // The inclusive "> 0" bound and FLT_MAX ("no bound") by name.
    if (d.min_value == DOCK_PARAM_MIN_POSITIVE) r.min_text = "0 (exclusive)";
    if (d.min_value == -DOCK_PARAM_MAX_FINITE) r.min_text = "any";
    if (d.max_value == DOCK_PARAM_MAX_FINITE) r.max_text = "any";
    if (index == 0) r.fixed = "the guidance period, set by the loop (0.1 s)";
    return r;
}

// libdock's check of a law's whole parameter set: the rows set on its defaults, then
// dock_law_param_check (a rule between parameters included).
void check_law(int method_id, const std::vector<SettingRow>& rows, const SettingValues& values) {
    const std::string name = method_name(method_id);
    dock_law_params_t p{};
    if (dock_law_default_params(static_cast<dock_method_t>(method_id), kGuidanceDtS, &p) != DOCK_OK) {
        throw std::invalid_argument("libdock has no defaults for method " + name);
    }
    for (const auto& [index, value] : values) {
        if (dock_law_param_set(&p, index, static_cast<float>(value)) != DOCK_OK) {
            throw std::invalid_argument(name + "." + rows[index].name + "=" +
                                        SettingCatalog::value_text(rows[index], value) + ": refused; " +
                                        SettingCatalog::describe(rows[index]));
        }
    }
    std::int32_t bad = -1;
    if (dock_law_param_check(&p, &bad) != DOCK_OK) {
        if (bad >= 0 && static_cast<std::size_t>(bad) < rows.size()) {
            throw std::invalid_argument("the settings of " + name + " put " + rows[static_cast<std::size_t>(bad)].name +
                                        " out of its allowed range together with the others; " +
                                        SettingCatalog::describe(rows[static_cast<std::size_t>(bad)]));
        }
        std::string mine;
        for (const auto& [index, value] : values) {
            if (value != static_cast<double>(static_cast<float>(rows[index].default_value))) {
                mine += (mine.empty() ? "" : ", ") + name + "." + rows[index].name + "=" +
                        SettingCatalog::value_text(rows[index], value);
            }
        }
        throw std::invalid_argument("the settings of " + name + " (" + mine +
                                    ") break a rule between its parameters (docs/parameters.md)");
    }
}

// The go-around supervisor's table (dock_go_around_param_table) as a settings table of its own
// catalog: the supervisor's settings are the manifest's supervisor_settings, not law_settings.
constexpr int kSupervisorTableId = 1;

void check_supervisor(const std::vector<SettingRow>& rows, const SettingValues& values) {
    const dock_param_desc_t* desc = nullptr;
    std::uint32_t count = 0;
    (void)dock_go_around_param_table(&desc, &count);  // non-NULL arguments: cannot fail
    dock_go_around_params_t p{};
    (void)dock_go_around_default_params(&p);
    std::string mine;
    for (const auto& [index, value] : values) {
        if (dock_param_table_set(desc, count, &p, index, static_cast<float>(value)) != DOCK_OK) {
            throw std::invalid_argument(std::string(kGoAroundName) + "." + rows[index].name + "=" +
                                        SettingCatalog::value_text(rows[index], value) + ": refused; " +
                                        SettingCatalog::describe(rows[index]));
        }
        if (value != rows[index].default_value) {
            mine += (mine.empty() ? "" : ";") + std::string(kGoAroundName) + "." + rows[index].name + "=" +
                    SettingCatalog::value_text(rows[index], value);
        }
    }
    std::int32_t bad = -1;
    if (dock_go_around_param_check(&p, &bad) != DOCK_OK) {
        if (bad >= 0 && static_cast<std::size_t>(bad) < rows.size()) {
            throw std::invalid_argument("the settings of go-around put " + rows[static_cast<std::size_t>(bad)].name +
                                        " out of its allowed range (" +
                                        SettingCatalog::describe(rows[static_cast<std::size_t>(bad)]) +
                                        "; max_attempts must be a whole number)");
        }
        throw std::invalid_argument("the settings of go-around (" + mine +
                                    ") break a rule between its parameters: standoff_m must exceed gate_margin_m + "
                                    "nose_offset_m - mouth_x_m (docs/parameters.md)");
    }
}

const SettingCatalog& supervisor_catalog() {
    static const SettingCatalog catalog = [] {
        const dock_param_desc_t* desc = nullptr;
        std::uint32_t count = 0;
        (void)dock_go_around_param_table(&desc, &count);
        SettingTable t;
        t.id = kSupervisorTableId;
        t.name = kGoAroundName;
        t.what = "libdock's go-around supervisor (docs/go-around.md)";
        for (std::uint32_t i = 0; i < count; ++i)
            t.rows.push_back(row_of(desc[i], i));
        t.check = [rows = t.rows](const SettingValues& values) { check_supervisor(rows, values); };
        return SettingCatalog({t});
    }();
    return catalog;
}

Setting as_setting(const SupervisorSetting& s) {
    return Setting{kSupervisorTableId, s.index, static_cast<double>(s.value)};
}

SupervisorSetting as_supervisor(const Setting& s) { return SupervisorSetting{s.index, static_cast<float>(s.value)}; }

std::vector<SupervisorSetting> as_supervisor(const std::vector<Setting>& v) {
    std::vector<SupervisorSetting> out;
    for (const Setting& s : v)
        out.push_back(as_supervisor(s));
    return out;
}

std::vector<Setting> as_settings(const std::vector<SupervisorSetting>& v) {
    std::vector<Setting> out;
    for (const SupervisorSetting& s : v)
        out.push_back(as_setting(s));
    return out;
}

}  // namespace

std::vector<SettingTable> law_setting_tables() {
    std::vector<SettingTable> out;
    for (int id = DOCK_METHOD_FIRST; id <= DOCK_METHOD_LAST; ++id) {
        const dock_param_desc_t* rows = nullptr;
        std::uint32_t count = 0;
        if (dock_law_param_table(static_cast<dock_method_t>(id), &rows, &count) != DOCK_OK) {
            throw std::logic_error("libdock has no parameter table for method id " + std::to_string(id));
        }
        SettingTable t;
        t.id = id;
        t.name = method_name(id);
        t.what = "libdock's " + t.name + " law (docs/parameters.md)";
        for (std::uint32_t i = 0; i < count; ++i)
            t.rows.push_back(row_of(rows[i], i));
        t.check = [id, rows = t.rows](const SettingValues& values) { check_law(id, rows, values); };
        out.push_back(std::move(t));
    }
    return out;
}

// ---- the go-around supervisor ----------------------------------------------------------------

const char* const kGoAroundName = "go-around";

bool is_supervisor_setting(const std::string& text) {
    const std::string prefix = std::string(kGoAroundName) + ".";
    const std::size_t first = text.find_first_not_of(" \t");
    return first != std::string::npos && text.compare(first, prefix.size(), prefix) == 0;
}

SupervisorSetting parse_supervisor_setting(const std::string& text) {
    return as_supervisor(supervisor_catalog().parse(text));
}

std::vector<SupervisorSetting> normalise_supervisor_settings(const std::vector<SupervisorSetting>& settings) {
    return as_supervisor(supervisor_catalog().normalise(as_settings(settings)));
}

std::string supervisor_setting_text(const SupervisorSetting& s) { return supervisor_catalog().text(as_setting(s)); }

std::string supervisor_settings_text(const std::vector<SupervisorSetting>& settings) {
    return supervisor_catalog().text(as_settings(settings));
}

std::vector<SupervisorSetting> parse_supervisor_settings_list(const std::vector<std::string>& items) {
    return as_supervisor(supervisor_catalog().parse_list(items));
}

std::string supervisor_param_table_text() { return supervisor_catalog().table_text(kGoAroundName); }

SupervisorPlan supervisor_plan(const std::vector<SupervisorSetting>& settings) {
    const dock_param_desc_t* desc = nullptr;
    std::uint32_t count = 0;
    (void)dock_go_around_param_table(&desc, &count);
    dock_go_around_params_t p{};
    (void)dock_go_around_default_params(&p);
    for (const SupervisorSetting& s : settings) {
        if (dock_param_table_set(desc, count, &p, s.index, s.value) != DOCK_OK) {
            throw std::invalid_argument("go-around: a setting libdock refuses");
        }
    }
    if (dock_go_around_validate(&p) != DOCK_OK) throw std::invalid_argument("go-around: settings libdock refuses");
    SupervisorPlan plan;
    plan.max_attempts = static_cast<int>(p.max_attempts);
    plan.standoff_m = static_cast<double>(p.standoff_m);
    plan.stop_decel_mps2 = static_cast<double>(p.stop_decel_mps2);
    plan.turn_rate_radps = static_cast<double>(p.turn_rate_radps);
    return plan;
}

}  // namespace sil
