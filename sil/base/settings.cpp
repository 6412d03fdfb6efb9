// Settings tables and their one parser: see sil/base/settings.hpp.
#include "sil/base/settings.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <stdexcept>

#include "sil/base/text.hpp"

namespace sil {

namespace {

constexpr double kMaxFloat = static_cast<double>(std::numeric_limits<float>::max());

std::string bound(const SettingRow& row, double v, const std::string& text) {
    if (!text.empty()) return text;
    return row.single_precision ? format_float(static_cast<float>(v)) : format_number(v);
}

// The value a row holds for v: a float row rounds it to float.
double stored(const SettingRow& row, double v) {
    return row.single_precision ? static_cast<double>(static_cast<float>(v)) : v;
}

std::string table_names(const std::vector<SettingTable>& tables) {
    std::string laws, bench;
    for (const SettingTable& t : tables) {
        std::string& list = t.id < kFirstBenchTableId ? laws : bench;
        list += (list.empty() ? "" : " ") + t.name;
    }
    return "methods: " + laws + "; sensors, navigation and station: " + bench;
}

}  // namespace

SettingCatalog::SettingCatalog(std::vector<SettingTable> tables) : tables_(std::move(tables)) {}

const SettingTable& SettingCatalog::table(int id) const {
    for (const SettingTable& t : tables_) {
        if (t.id == id) return t;
    }
    throw std::invalid_argument("unknown settings table id " + std::to_string(id));
}

const SettingTable& SettingCatalog::table(const std::string& name) const {
    for (const SettingTable& t : tables_) {
        if (t.name == name) return t;
    }
    throw std::invalid_argument("unknown method or table '" + name + "' (" + table_names(tables_) + ")");
}

std::string SettingCatalog::describe(const SettingRow& row) {
    if (row.choice) {
        std::string list;
        for (std::size_t i = 0; i < row.choices.size(); ++i)
            list += (i ? ", " : "") + row.choices[i];
        const auto d = static_cast<std::size_t>(row.default_value);
        return row.name + " (one of " + list + " or their numbers 0.." + std::to_string(row.choices.size() - 1) +
               "; default " + (d < row.choices.size() ? row.choices[d] : std::to_string(d)) + ")";
    }
    return row.name + " (range " + bound(row, row.min_value, row.min_text) + " .. " +
           bound(row, row.max_value, row.max_text) + " " + row.unit + ", default " +
           value_text(row, row.default_value) + ")";
}

std::string SettingCatalog::value_text(const SettingRow& row, double value) {
    if (row.choice) {
        const auto i = static_cast<std::size_t>(value);
        if (value >= 0.0 && i < row.choices.size()) return row.choices[i];
    }
    return row.single_precision ? format_float(static_cast<float>(value)) : format_number(value);
}

Setting SettingCatalog::parse(const std::string& text) const {
    // What the messages echo of the input: at most kShownBytes of each part, bytes outside
    // printable ASCII as \xNN (a 100 kB name was echoed whole, control bytes included).
    constexpr std::size_t kShownBytes = 64;
    const auto shown = [](const std::string& s) { return quoted_for_message(s, kShownBytes); };
    const std::size_t dot = text.find('.');
    const std::size_t eq = text.find('=');
    if (dot == std::string::npos || eq == std::string::npos || dot > eq) {
        throw std::invalid_argument("'" + shown(text) +
                                    "' is not TABLE.PARAM=VALUE (e.g. pure-pursuit.lookahead_m=5, "
                                    "usbl.phase_sigma_rad=0.004)");
    }
    const std::string name = trim(text.substr(0, dot));
    const std::string param = trim(text.substr(dot + 1, eq - dot - 1));
    const std::string value = trim(text.substr(eq + 1));
    const SettingTable* found_table = nullptr;
    try {
        found_table = &table(name);  // throws, naming the tables
    } catch (const std::invalid_argument& e) {
        std::string msg = e.what();  // the name it quotes, shown as the others
        const std::size_t at = msg.find("'" + name + "'");
        if (at != std::string::npos) msg.replace(at, name.size() + 2, "'" + shown(name) + "'");
        throw std::invalid_argument(msg);
    }
    const SettingTable& t = *found_table;
    std::uint32_t index = 0;
    bool found = false;
    for (std::uint32_t i = 0; i < t.rows.size() && !found; ++i) {
        if (t.rows[i].name == param) {
            index = i;
            found = true;
        }
    }
    if (!found) {
        std::string names;
        for (const SettingRow& r : t.rows) {
            if (r.fixed.empty()) names += (names.empty() ? "" : " ") + r.name;
        }
        throw std::invalid_argument((t.id < kFirstBenchTableId ? "method " : "table ") + name + " has no parameter '" +
                                    shown(param) + "' (parameters: " + names + ")");
    }
    const SettingRow& row = t.rows[index];
    if (!row.fixed.empty()) throw std::invalid_argument(name + "." + param + " is " + row.fixed);
    double v = 0.0;
    bool ok = false;
    if (row.choice) {
        for (std::size_t c = 0; c < row.choices.size() && !ok; ++c) {
            if (value == row.choices[c]) {
                v = static_cast<double>(c);
                ok = true;
            }
        }
        long long n = 0;
        if (!ok && parse_int(value, 0, static_cast<long long>(row.choices.size()) - 1, &n)) {
            v = static_cast<double>(n);
            ok = true;
        }
    } else {
        ok = parse_double(value, &v);  // a finite number: 1e308 and FLT_MAX are numbers, out of range below
    }
    // a float row: a number beyond the float range is out of it (before it is rounded to a float)
    const bool representable = row.choice || !row.single_precision || std::fabs(v) <= kMaxFloat;
    if (ok && !row.choice) v = stored(row, v);
    if (!ok || !representable || !(v >= stored(row, row.min_value) && v <= stored(row, row.max_value))) {
        throw std::invalid_argument(name + "." + param + "=" + shown(value) + ": " +
                                    (ok ? "outside the allowed range" : "not a valid value") + "; " + describe(row));
    }
    return Setting{t.id, index, v};
}

std::vector<Setting> SettingCatalog::normalise(const std::vector<Setting>& settings) const {
    std::map<std::pair<int, std::uint32_t>, double> last;
    for (const Setting& s : settings)
        last[{s.table_id, s.index}] = s.value;
    std::vector<Setting> out;
    std::map<int, SettingValues> by_table;
    for (const auto& [key, value] : last) {
        const SettingTable& t = table(key.first);
        if (key.second >= t.rows.size()) throw std::invalid_argument("parameter index out of the table " + t.name);
        const SettingRow& row = t.rows[key.second];
        by_table[key.first].emplace_back(key.second, value);
        if (value != stored(row, row.default_value)) out.push_back(Setting{key.first, key.second, value});
    }
    for (const auto& [id, values] : by_table) {
        const SettingTable& t = table(id);
        if (t.check) t.check(values);
    }
    return out;
}

std::string SettingCatalog::text(const Setting& s) const {
    const SettingTable& t = table(s.table_id);
    if (s.index >= t.rows.size()) throw std::invalid_argument("parameter index out of the table " + t.name);
    return t.name + "." + t.rows[s.index].name + "=" + value_text(t.rows[s.index], s.value);
}

std::string SettingCatalog::text(const std::vector<Setting>& settings) const {
    std::string out;
    for (const Setting& s : settings)
        out += (out.empty() ? "" : ";") + text(s);
    return out;
}

std::vector<Setting> SettingCatalog::parse_list(const std::vector<std::string>& items) const {
    std::vector<Setting> parsed;
    for (const std::string& s : items) {
        parsed.push_back(parse(s));
        const std::string canonical = text(parsed.back());
        if (s != canonical) {  // one spelling per value: the results carry text()'s
            throw std::invalid_argument("'" + s + "' is not in the canonical form ('" + canonical + "')");
        }
    }
    std::vector<Setting> norm = normalise(parsed);
    if (norm.size() != parsed.size() || text(norm) != text(parsed)) {
        throw std::invalid_argument("not in the canonical form (table order, no defaults, no repeats)");
    }
    return norm;
}

std::string SettingCatalog::table_text(const std::string& name) const {
    const SettingTable& t = table(name);
    std::string out = t.name + " parameters (--set " + t.name + ".NAME=VALUE)" +
                      (t.what.empty() ? std::string() : ": " + t.what) + ":\n";
    for (const SettingRow& row : t.rows) {
        char line[512];
        std::string kind = row.unit, range;
        if (row.choice) {
            kind = "choice";
            for (std::size_t c = 0; c < row.choices.size(); ++c)
                range += (c ? "|" : "") + row.choices[c];
        } else {
            range = bound(row, row.min_value, row.min_text) + " .. " + bound(row, row.max_value, row.max_text);
        }
        std::snprintf(line, sizeof line, "  %-30s %-9s %-31s default %s%s\n", row.name.c_str(), kind.c_str(),
                      range.c_str(), value_text(row, row.default_value).c_str(),
                      row.fixed.empty() ? "" : (" (" + row.fixed + ")").c_str());
        out += line;
        if (!row.source.empty()) out += "      source: " + row.source + "\n";
    }
    return out;
}

SettingValues values_of(const std::vector<Setting>& settings, int table_id) {
    SettingValues out;
    for (const Setting& s : settings) {
        if (s.table_id == table_id) out.emplace_back(s.index, s.value);
    }
    return out;
}

}  // namespace sil
