// User-set law parameters through libdock's descriptor table: see sil/vehicle/law_settings.hpp.
// With methods.cpp and guidance_adapter.cpp, the only SIL sources that include libdock (it reads
// the tables; the adapter applies the settings).
#include "sil/vehicle/law_settings.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include "libdock/dock_law.h"
#include "libdock/dock_params.h"
#include "libdock/go_around.h"
#include "sil/base/text.hpp"
#include "sil/vehicle/methods.hpp"

namespace sil {

namespace {

constexpr float kGuidanceDtS = 0.1f;  // the loop's guidance period (loop_rates::kGuidancePeriodS)

struct Table {
    const dock_param_desc_t* rows = nullptr;
    std::uint32_t count = 0;
};

Table table_of(int method_id) {
    Table t;
    if (dock_law_param_table(static_cast<dock_method_t>(method_id), &t.rows, &t.count) != DOCK_OK) {
        throw std::invalid_argument("unknown method id " + std::to_string(method_id));
    }
    return t;
}

Table supervisor_table() {
    Table t;
    (void)dock_go_around_param_table(&t.rows, &t.count);  // non-NULL arguments: cannot fail
    return t;
}

std::string text_or(const char* s, const char* fallback) { return s != nullptr ? s : fallback; }

// A range bound as the user reads it: the inclusive "> 0" bound and FLT_MAX ("no bound") by name.
std::string bound_text(float v) {
    if (v == DOCK_PARAM_MIN_POSITIVE) return "0 (exclusive)";
    if (v == DOCK_PARAM_MAX_FINITE) return "any";
    if (v == -DOCK_PARAM_MAX_FINITE) return "any";
    return format_float(v);
}

// "name (range lo..hi unit, default d)" or "name (one of a, b, c; default a)".
std::string describe(const dock_param_desc_t& row) {
    const std::string name = text_or(row.name, "?");
    if (row.kind == DOCK_PARAM_CHOICE) {
        std::string list;
        for (int i = 0; i <= static_cast<int>(row.max_value); ++i) {
            list += (i ? ", " : "") + (row.choice_names ? text_or(row.choice_names[i], "?") : std::to_string(i));
        }
        const int d = static_cast<int>(row.default_value);
        return name + " (one of " + list + " or their numbers 0.." + std::to_string(static_cast<int>(row.max_value)) +
               "; default " + (row.choice_names ? text_or(row.choice_names[d], "?") : std::to_string(d)) + ")";
    }
    return name + " (range " + bound_text(row.min_value) + " .. " + bound_text(row.max_value) + " " +
           text_or(row.unit, "") + ", default " + format_float(row.default_value) + ")";
}

std::string value_text(const dock_param_desc_t& row, float v) {
    if (row.kind == DOCK_PARAM_CHOICE && row.choice_names != nullptr) {
        const int i = static_cast<int>(v);
        if (i >= 0 && i <= static_cast<int>(row.max_value) && row.choice_names[i] != nullptr)
            return row.choice_names[i];
    }
    return format_float(v);
}

// What the messages echo of the input: at most kShownBytes of each part, bytes outside printable
// ASCII as \xNN (a 100 kB name was echoed whole, control bytes included).
constexpr std::size_t kShownBytes = 64;
std::string shown(const std::string& s) { return quoted_for_message(s, kShownBytes); }

// Splits "OWNER.PARAM=VALUE"; throws for another shape.
void split_setting(const std::string& text, std::string* owner, std::string* param, std::string* value) {
    const std::size_t dot = text.find('.');
    const std::size_t eq = text.find('=');
    if (dot == std::string::npos || eq == std::string::npos || dot > eq) {
        throw std::invalid_argument("'" + shown(text) +
                                    "' is not METHOD.PARAM=VALUE (e.g. pure-pursuit.lookahead_m=5)");
    }
    *owner = trim(text.substr(0, dot));
    *param = trim(text.substr(dot + 1, eq - dot - 1));
    *value = trim(text.substr(eq + 1));
}

// The index of param in table t (row 0, the guidance period, refused); throws listing the names.
std::uint32_t find_row(const Table& t, const std::string& owner, const std::string& param, bool law, int method) {
    std::uint32_t index = 0;
    const dock_status_t st = law ? dock_law_param_find(static_cast<dock_method_t>(method), param.c_str(), &index)
                                 : dock_param_table_find(t.rows, t.count, param.c_str(), &index);
    if (st != DOCK_OK) {
        std::string names;
        for (std::uint32_t i = 1; i < t.count; ++i)
            names += (i > 1 ? " " : "") + text_or(t.rows[i].name, "?");
        throw std::invalid_argument(std::string(law ? "method " : "") + owner + " has no parameter '" + shown(param) +
                                    "' (parameters: " + names + ")");
    }
    if (index == 0) {
        throw std::invalid_argument(owner + "." + param + " is the guidance period, set by the loop (0.1 s)");
    }
    return index;
}

// The value text of a row checked against the row alone; throws naming the row and its range.
float row_value_of(const dock_param_desc_t& row, const std::string& owner, const std::string& param,
                   const std::string& value) {
    double v = 0.0;
    bool ok = false;
    if (row.kind == DOCK_PARAM_CHOICE) {
        for (int c = 0; row.choice_names != nullptr && c <= static_cast<int>(row.max_value); ++c) {
            if (row.choice_names[c] != nullptr && value == row.choice_names[c]) {
                v = c;
                ok = true;
            }
        }
        long long n = 0;
        if (!ok && parse_int(value, 0, static_cast<long long>(row.max_value), &n)) {
            v = static_cast<double>(n);
            ok = true;
        }
    } else {
        ok = parse_double(value, &v);  // a finite number: 1e308 and FLT_MAX are numbers, out of range below
    }
    const auto f = static_cast<float>(v);
    const bool in_range =
        std::fabs(v) <= static_cast<double>(DOCK_PARAM_MAX_FINITE) && f >= row.min_value && f <= row.max_value;
    if (!ok || !in_range) {
        throw std::invalid_argument(owner + "." + param + "=" + shown(value) + ": " +
                                    (ok ? "outside the allowed range" : "not a valid value") + "; " + describe(row));
    }
    return f;
}

// The --list-params text of a table.
std::string table_text(const Table& t, const std::string& owner) {
    std::string out = owner + " parameters (--set " + owner + ".NAME=VALUE):\n";
    for (std::uint32_t i = 0; i < t.count; ++i) {
        const dock_param_desc_t& row = t.rows[i];
        char line[512];
        if (row.kind == DOCK_PARAM_CHOICE) {
            std::string list;
            for (int c = 0; c <= static_cast<int>(row.max_value); ++c) {
                list += (c ? "|" : "") + (row.choice_names ? text_or(row.choice_names[c], "?") : std::to_string(c));
            }
            std::snprintf(line, sizeof line, "  %-28s %-8s %-31s default %s\n", text_or(row.name, "?").c_str(),
                          "choice", list.c_str(), value_text(row, row.default_value).c_str());
        } else {
            const std::string range = bound_text(row.min_value) + " .. " + bound_text(row.max_value);
            std::snprintf(line, sizeof line, "  %-28s %-8s %-31s default %s%s\n", text_or(row.name, "?").c_str(),
                          text_or(row.unit, "").c_str(), range.c_str(), format_float(row.default_value).c_str(),
                          i == 0 ? " (set by the loop: 0.1)" : "");
        }
        out += line;
    }
    return out;
}

}  // namespace

std::vector<LawParamInfo> law_param_table(int method_id) {
    const Table t = table_of(method_id);
    std::vector<LawParamInfo> out;
    for (std::uint32_t i = 0; i < t.count; ++i) {
        const dock_param_desc_t& row = t.rows[i];
        LawParamInfo p;
        p.name = text_or(row.name, "");
        p.unit = text_or(row.unit, "");
        p.choice = row.kind == DOCK_PARAM_CHOICE;
        p.min_value = row.min_value;
        p.max_value = row.max_value;
        p.default_value = row.default_value;
        if (p.choice && row.choice_names != nullptr) {
            for (int c = 0; c <= static_cast<int>(row.max_value); ++c)
                p.choices.push_back(text_or(row.choice_names[c], ""));
        }
        out.push_back(p);
    }
    return out;
}

LawSetting parse_law_setting(const std::string& text) {
    std::string method, param, value;
    split_setting(text, &method, &param, &value);
    LawSetting s;
    try {
        s.method_id = method_id(method);  // throws, listing the methods
    } catch (const std::invalid_argument& e) {
        std::string msg = e.what();  // the name it quotes, shown as the others
        const std::size_t at = msg.find("'" + method + "'");
        if (at != std::string::npos) msg.replace(at, method.size() + 2, "'" + shown(method) + "'");
        throw std::invalid_argument(msg);
    }
    const Table t = table_of(s.method_id);
    s.index = find_row(t, method, param, true, s.method_id);
    s.value = row_value_of(t.rows[s.index], method, param, value);
    return s;
}

std::vector<LawSetting> normalise_law_settings(const std::vector<LawSetting>& settings) {
    std::map<std::pair<int, std::uint32_t>, float> last;
    for (const LawSetting& s : settings)
        last[{s.method_id, s.index}] = s.value;
    std::vector<LawSetting> out;
    std::map<int, dock_law_params_t> params;
    for (const auto& [key, value] : last) {
        const Table t = table_of(key.first);
        if (key.second >= t.count) throw std::invalid_argument("parameter index out of the table");
        if (!params.count(key.first)) {
            dock_law_params_t p{};
            if (dock_law_default_params(static_cast<dock_method_t>(key.first), kGuidanceDtS, &p) != DOCK_OK) {
                throw std::invalid_argument("libdock has no defaults for method id " + std::to_string(key.first));
            }
            params[key.first] = p;
        }
        const dock_param_desc_t& row = t.rows[key.second];
        if (dock_law_param_set(&params[key.first], key.second, value) != DOCK_OK) {
            throw std::invalid_argument(method_name(key.first) + "." + text_or(row.name, "?") + "=" +
                                        value_text(row, value) + ": refused; " + describe(row));
        }
        if (value != row.default_value) out.push_back(LawSetting{key.first, key.second, value});
    }
    for (auto& [method, p] : params) {
        std::int32_t bad = -1;
        const dock_status_t st = dock_law_param_check(&p, &bad);
        if (st != DOCK_OK) {
            const Table t = table_of(method);
            const std::string name = method_name(method);
            if (bad >= 0 && static_cast<std::uint32_t>(bad) < t.count) {
                throw std::invalid_argument("the settings of " + name + " put " + text_or(t.rows[bad].name, "?") +
                                            " out of its allowed range together with the others; " +
                                            describe(t.rows[bad]));
            }
            std::string mine;
            for (const LawSetting& x : out) {
                if (x.method_id == method) mine += (mine.empty() ? "" : ", ") + law_setting_text(x);
            }
            throw std::invalid_argument("the settings of " + name + " (" + mine +
                                        ") break a rule between its parameters (docs/parameters.md)");
        }
    }
    return out;
}

std::string law_setting_text(const LawSetting& s) {
    const Table t = table_of(s.method_id);
    if (s.index >= t.count) throw std::invalid_argument("parameter index out of the table");
    return method_name(s.method_id) + "." + text_or(t.rows[s.index].name, "?") + "=" +
           value_text(t.rows[s.index], s.value);
}

std::string law_settings_text(const std::vector<LawSetting>& settings) {
    std::string out;
    for (const LawSetting& s : settings)
        out += (out.empty() ? "" : ";") + law_setting_text(s);
    return out;
}

std::vector<LawSetting> parse_law_settings_list(const std::vector<std::string>& items) {
    std::vector<LawSetting> parsed;
    for (const std::string& s : items) {
        parsed.push_back(parse_law_setting(s));
        const std::string canonical = law_setting_text(parsed.back());
        if (s != canonical) {  // one spelling per value: the results carry law_setting_text's
            throw std::invalid_argument("'" + s + "' is not in the canonical form ('" + canonical + "')");
        }
    }
    std::vector<LawSetting> norm = normalise_law_settings(parsed);
    if (norm.size() != parsed.size() || law_settings_text(norm) != law_settings_text(parsed)) {
        throw std::invalid_argument("not in the canonical form (table order, no defaults, no repeats)");
    }
    return norm;
}

std::string law_param_table_text(int method_id) { return table_text(table_of(method_id), method_name(method_id)); }

// ---- the go-around supervisor ----------------------------------------------------------------

const char* const kGoAroundName = "go-around";

bool is_supervisor_setting(const std::string& text) {
    const std::string prefix = std::string(kGoAroundName) + ".";
    return trim(text).compare(0, prefix.size(), prefix) == 0;
}

SupervisorSetting parse_supervisor_setting(const std::string& text) {
    std::string owner, param, value;
    split_setting(text, &owner, &param, &value);
    if (owner != kGoAroundName) throw std::invalid_argument("'" + text + "' is not go-around.PARAM=VALUE");
    const Table t = supervisor_table();
    SupervisorSetting s;
    s.index = find_row(t, owner, param, false, 0);
    s.value = row_value_of(t.rows[s.index], owner, param, value);
    return s;
}

std::vector<SupervisorSetting> normalise_supervisor_settings(const std::vector<SupervisorSetting>& settings) {
    const Table t = supervisor_table();
    std::map<std::uint32_t, float> last;
    for (const SupervisorSetting& s : settings)
        last[s.index] = s.value;
    dock_go_around_params_t p{};
    (void)dock_go_around_default_params(&p);
    std::vector<SupervisorSetting> out;
    for (const auto& [index, value] : last) {
        if (index >= t.count) throw std::invalid_argument("parameter index out of the table");
        const dock_param_desc_t& row = t.rows[index];
        if (dock_param_table_set(t.rows, t.count, &p, index, value) != DOCK_OK) {
            throw std::invalid_argument(std::string(kGoAroundName) + "." + text_or(row.name, "?") + "=" +
                                        value_text(row, value) + ": refused; " + describe(row));
        }
        if (value != row.default_value) out.push_back(SupervisorSetting{index, value});
    }
    std::int32_t bad = -1;
    if (dock_go_around_param_check(&p, &bad) != DOCK_OK) {
        if (bad >= 0 && static_cast<std::uint32_t>(bad) < t.count) {
            throw std::invalid_argument("the settings of go-around put " + text_or(t.rows[bad].name, "?") +
                                        " out of its allowed range (" + describe(t.rows[bad]) +
                                        "; max_attempts must be a whole number)");
        }
        throw std::invalid_argument("the settings of go-around (" + supervisor_settings_text(out) +
                                    ") break a rule between its parameters: standoff_m must exceed gate_margin_m + "
                                    "nose_offset_m - mouth_x_m (docs/parameters.md)");
    }
    return out;
}

std::string supervisor_setting_text(const SupervisorSetting& s) {
    const Table t = supervisor_table();
    if (s.index >= t.count) throw std::invalid_argument("parameter index out of the table");
    return std::string(kGoAroundName) + "." + text_or(t.rows[s.index].name, "?") + "=" +
           value_text(t.rows[s.index], s.value);
}

std::string supervisor_settings_text(const std::vector<SupervisorSetting>& settings) {
    std::string out;
    for (const SupervisorSetting& s : settings)
        out += (out.empty() ? "" : ";") + supervisor_setting_text(s);
    return out;
}

std::vector<SupervisorSetting> parse_supervisor_settings_list(const std::vector<std::string>& items) {
    std::vector<SupervisorSetting> parsed;
    for (const std::string& s : items)
        parsed.push_back(parse_supervisor_setting(s));
    std::vector<SupervisorSetting> norm = normalise_supervisor_settings(parsed);
    if (norm.size() != parsed.size() || supervisor_settings_text(norm) != supervisor_settings_text(parsed)) {
        throw std::invalid_argument("not in the canonical form (table order, no defaults, no repeats)");
    }
    return norm;
}

std::string supervisor_param_table_text() { return table_text(supervisor_table(), kGoAroundName); }

SupervisorPlan supervisor_plan(const std::vector<SupervisorSetting>& settings) {
    const Table t = supervisor_table();
    dock_go_around_params_t p{};
    (void)dock_go_around_default_params(&p);
    for (const SupervisorSetting& s : settings) {
        if (dock_param_table_set(t.rows, t.count, &p, s.index, s.value) != DOCK_OK) {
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
