// The laws' parameters as settings tables: see sil/vehicle/law_settings.hpp.
// With methods.cpp and guidance_adapter.cpp, the only SIL sources that include libdock (it reads
// the tables; the adapter applies the settings).
#include "sil/vehicle/law_settings.hpp"

#include <stdexcept>
#include <string>

#include "libdock/dock_law.h"
#include "libdock/dock_params.h"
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

}  // namespace sil
