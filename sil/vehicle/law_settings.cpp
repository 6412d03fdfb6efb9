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
    // What the messages echo of the input: at most kShownBytes of each part, bytes outside
    // printable ASCII as \xNN (a 100 kB name was echoed whole, control bytes included).
    constexpr std::size_t kShownBytes = 64;
    const auto shown = [](const std::string& s) { return quoted_for_message(s, kShownBytes); };
    const std::size_t dot = text.find('.');
    const std::size_t eq = text.find('=');
    if (dot == std::string::npos || eq == std::string::npos || dot > eq) {
        throw std::invalid_argument("'" + shown(text) +
                                    "' is not METHOD.PARAM=VALUE (e.g. pure-pursuit.lookahead_m=5)");
    }
    const std::string method = trim(text.substr(0, dot));
    const std::string param = trim(text.substr(dot + 1, eq - dot - 1));
    const std::string value = trim(text.substr(eq + 1));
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
    if (dock_law_param_find(static_cast<dock_method_t>(s.method_id), param.c_str(), &s.index) != DOCK_OK) {
        std::string names;
        for (std::uint32_t i = 1; i < t.count; ++i)
            names += (i > 1 ? " " : "") + text_or(t.rows[i].name, "?");
        throw std::invalid_argument("method " + method + " has no parameter '" + shown(param) +
                                    "' (parameters: " + names + ")");
    }
    const dock_param_desc_t& row = t.rows[s.index];
    if (s.index == 0) {
        throw std::invalid_argument(method + "." + param + " is the guidance period, set by the loop (0.1 s)");
    }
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
        throw std::invalid_argument(method + "." + param + "=" + shown(value) + ": " +
                                    (ok ? "outside the allowed range" : "not a valid value") + "; " + describe(row));
    }
    s.value = f;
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
    for (const std::string& s : items)
        parsed.push_back(parse_law_setting(s));
    std::vector<LawSetting> norm = normalise_law_settings(parsed);
    if (norm.size() != parsed.size() || law_settings_text(norm) != law_settings_text(parsed)) {
        throw std::invalid_argument("not in the canonical form (table order, no defaults, no repeats)");
    }
    return norm;
}

std::string law_param_table_text(int method_id) {
    const Table t = table_of(method_id);
    std::string out = method_name(method_id) + " parameters (--set " + method_name(method_id) + ".NAME=VALUE):\n";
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

}  // namespace sil
