// The checks of one result from the limits table: see sil/sweep/result_limits.hpp.
#include "sil/sweep/result_limits.hpp"

#include <cmath>
#include <stdexcept>
#include <type_traits>
#include <utility>
#include <vector>

#include <libdock_formats/run_result_fields.hpp>
#include <libdock_formats/run_result_limits.hpp>
#include <nlohmann/json.hpp>

#include "sil/base/angle.hpp"
#include "sil/base/text.hpp"
#include "sil/run/outcome.hpp"
#include "sil/run/settings.hpp"
#include "sil/sensing/sensing_settings.hpp"
#include "sil/vehicle/methods.hpp"

namespace sil {

namespace {

using json = nlohmann::json;
using Result = dock::run_result_t;
using NumberGetter = double (*)(const Result&);

template <auto Member> double read_number(const Result& r) { return static_cast<double>(r.*Member); }

template <auto Member> constexpr NumberGetter number_getter() {
    using T = std::decay_t<decltype(std::declval<Result>().*Member)>;
    if constexpr (std::is_arithmetic_v<T>) {
        return &read_number<Member>;
    } else {
        return nullptr;
    }
}

// A field of dock.run_result_t, from the X-macro list generated from lcmtypes/run_result_t.lcm.
struct Field {
    const char* name;
    bool is_double;
    bool is_integer;
    NumberGetter get;  // nullptr for a string
};

#define SIL_FIELD(lcm_type, field)                                                                                     \
    Field{#field, std::is_same_v<decltype(Result::field), double>, std::is_integral_v<decltype(Result::field)>,        \
          number_getter<&Result::field>()},
const Field kFields[] = {LIBDOCK_RUN_RESULT_FIELDS(SIL_FIELD)};
#undef SIL_FIELD

[[noreturn]] void bad_table(const std::string& why) {
    throw std::logic_error("formats/run_result_limits.json: " + why);
}

const Field& field_named(const std::string& name) {
    for (const Field& f : kFields) {
        if (name == f.name) return f;
    }
    bad_table("names a field '" + name + "' that dock.run_result_t does not have");
}

// One row: every listed field within [min, max] (strict where marked, of |value| with abs).
struct Row {
    std::vector<const Field*> fields;
    bool has_min = false, has_max = false, min_exclusive = false, max_exclusive = false, abs = false;
    double min = 0.0, max = 0.0;
    std::string message;  // "{value}" stands for the value (an integer field's, as an integer)
};

struct Section {
    const Field* flag = nullptr;
    std::vector<const Field*> fields;  // the prefix's fields but the flag
    std::string message;
};

struct Table {
    ResultLimits limits;
    std::vector<Row> identity, values;
    std::vector<Section> sections;
    std::vector<std::string> estimates;
    std::string estimate_list;  // "truth, fixes, fixes-gated or filtered"
    std::string level1_estimate;
    std::string attempts_message;  // "{value}" the run's attempts, "{most}" the manifest's bound
    std::string truth_setting;     // the setting that gives the laws the truth at Levels 2/3
    std::vector<const Field*> doubles;
};

double number_at(const json& j, const char* key) {
    if (!j.contains(key) || !j.at(key).is_number()) bad_table(std::string("\"") + key + "\" is not a number");
    return j.at(key).get<double>();
}

std::vector<Row> rows_of(const json& list) {
    std::vector<Row> out;
    for (const json& j : list) {
        Row r;
        for (const json& f : j.at("fields"))
            r.fields.push_back(&field_named(f.get<std::string>()));
        r.has_min = j.contains("min");
        r.has_max = j.contains("max");
        if (r.has_min) r.min = number_at(j, "min");
        if (r.has_max) r.max = number_at(j, "max");
        r.min_exclusive = j.value("min_exclusive", false);
        r.max_exclusive = j.value("max_exclusive", false);
        r.abs = j.value("abs", false);
        r.message = j.at("message").get<std::string>();
        for (const Field* f : r.fields) {
            if (f->get == nullptr) bad_table("a range row names the string field '" + std::string(f->name) + "'");
            if (!f->is_integer && r.message.find("{value}") != std::string::npos)
                bad_table("{value} in the message of a row over the non-integer field '" + std::string(f->name) + "'");
        }
        out.push_back(r);
    }
    return out;
}

Table load_table() {
    Table t;
    try {
        const json j = json::parse(libdock_formats::kRunResultLimits);
        if (j.at("format").get<std::string>() != "libdock-run-result-limits") bad_table("not the limits format");
        const json& ev = j.at("event");
        t.limits.max_channel_bytes = ev.at("max_channel_bytes").get<std::int32_t>();
        t.limits.max_data_bytes = ev.at("max_data_bytes").get<std::int32_t>();
        t.limits.schema1_fingerprint = std::stoull(j.at("schema1_fingerprint").get<std::string>(), nullptr, 16);
        t.limits.schema2_fingerprint = std::stoull(j.at("schema2_fingerprint").get<std::string>(), nullptr, 16);
        t.limits.schema_version = j.at("schema_version").get<int>();
        const json& m = j.at("against_manifest");
        t.limits.current_tolerance_mps = number_at(m, "current_tolerance_mps");
        t.limits.start_tolerance_m = number_at(m, "start_tolerance_m");
        t.limits.heading_tolerance_rad = number_at(m, "heading_tolerance_rad");
        t.limits.level1_start_m = number_at(m, "level1_start_perturbation_m");
        t.limits.level1_heading_rad = number_at(m, "level1_heading_perturbation_deg") * kPi / 180.0;
        const json& at = m.at("attempts");
        field_named(at.at("field").get<std::string>());
        t.limits.attempts_without_supervisor = at.at("without_supervisor").get<int>();
        t.limits.supervisor_default_attempts = at.at("supervisor_default").get<int>();
        t.attempts_message = at.at("message").get<std::string>();
        t.identity = rows_of(j.at("identity"));
        t.values = rows_of(j.at("values"));
        for (const json& s : j.at("sections")) {
            Section sec;
            sec.flag = &field_named(s.at("flag").get<std::string>());
            const std::string prefix = s.at("prefix").get<std::string>();
            for (const Field& f : kFields) {
                if (std::string(f.name).rfind(prefix, 0) == 0 && &f != sec.flag) sec.fields.push_back(&f);
            }
            if (sec.fields.empty()) bad_table("section prefix '" + prefix + "' names no field");
            sec.message = s.at("message").get<std::string>();
            t.sections.push_back(sec);
        }
        const json& st = j.at("station_estimate");
        field_named(st.at("field").get<std::string>());
        t.estimates = st.at("names").get<std::vector<std::string>>();
        t.level1_estimate = st.at("level1").get<std::string>();
        t.truth_setting = st.at("truth_setting").get<std::string>();
        for (std::size_t i = 0; i < t.estimates.size(); ++i)
            t.estimate_list += (i == 0 ? "" : i + 1 == t.estimates.size() ? " or " : ", ") + t.estimates[i];
    } catch (const json::exception& e) {
        bad_table(e.what());
    } catch (const std::invalid_argument& e) {  // std::stoull
        bad_table(e.what());
    }
    for (const Field& f : kFields) {
        if (f.is_double) t.doubles.push_back(&f);
    }
    return t;
}

const Table& table() {
    static const Table t = load_table();
    return t;
}

std::string with_value(const std::string& message, const Field& f, double v) {
    const std::size_t at = message.find("{value}");
    if (at == std::string::npos) return message;
    (void)f;  // an integer field (load_table refuses {value} on another)
    return message.substr(0, at) + std::to_string(static_cast<long long>(v)) + message.substr(at + 7);
}

// The first row broken, or "".
std::string check_rows(const std::vector<Row>& rows, const Result& r) {
    for (const Row& row : rows) {
        for (const Field* f : row.fields) {
            const double raw = f->get(r);
            const double v = row.abs ? std::fabs(raw) : raw;
            const bool low = row.has_min && (row.min_exclusive ? !(v > row.min) : !(v >= row.min));
            const bool high = row.has_max && (row.max_exclusive ? !(v < row.max) : !(v <= row.max));
            if (low || high) return with_value(row.message, *f, raw);
        }
    }
    return "";
}

}  // namespace

const ResultLimits& result_limits() { return table().limits; }

std::string check_result_fields(const Result& r) {
    const Table& t = table();
    std::string problem = check_rows(t.identity, r);
    if (!problem.empty()) return problem;
    std::string name;
    try {
        name = method_name(r.method_id);
    } catch (const std::invalid_argument&) {
        return "method id " + std::to_string(r.method_id) + " is not " + method_id_range() + " or 0 (hold)";
    }
    if (r.method != name)
        return "method name '" + printable(r.method) + "' is not that of method id " + std::to_string(r.method_id);
    Outcome outcome{};
    if (!outcome_from_code(r.outcome, &outcome)) {
        return "outcome code " + std::to_string(r.outcome) + " is not " + outcome_code_range();
    }
    if (r.outcome_name != outcome_name(outcome)) {
        return "outcome name '" + printable(r.outcome_name) + "' is not that of outcome code " +
               std::to_string(r.outcome);
    }
    if ((r.mouth_crossed != 0 && r.mouth_crossed != 1) || (r.throat_crossed != 0 && r.throat_crossed != 1)) {
        return "crossing flags must be 0 or 1 (mouth " + std::to_string(r.mouth_crossed) + ", throat " +
               std::to_string(r.throat_crossed) + ")";
    }
    if (outcome == Outcome::Docked && !(r.mouth_crossed && r.throat_crossed))
        return "a docked run that did not cross both sections";
    if (r.throat_crossed && !r.mouth_crossed) return "throat crossed without the mouth";
    for (const Field* f : t.doubles) {
        if (!std::isfinite(f->get(r))) return "a value that is not finite";
    }
    for (const Section& s : t.sections) {
        if (s.flag->get(r) != 0.0) continue;
        for (const Field* f : s.fields) {
            if (f->get(r) != 0.0) return s.message;
        }
    }
    problem = check_rows(t.values, r);
    if (!problem.empty()) return problem;
    bool known = false;
    for (const std::string& e : t.estimates)
        known = known || r.station_estimate == e;
    if (!known) return "station estimate '" + printable(r.station_estimate) + "' is not " + t.estimate_list;
    // the level-1 estimate at Level 1, and at Levels 2/3 only with the navigation's truth as information
    const bool truth_setting = r.law_settings.find(t.truth_setting) != std::string::npos;
    if ((r.level == 1 || truth_setting) != (r.station_estimate == t.level1_estimate)) {
        return "station estimate '" + printable(r.station_estimate) + "' at level " + std::to_string(r.level) + " (" +
               t.level1_estimate + " at level 1 only, or with " + t.truth_setting + ")";
    }
    return "";
}

std::string check_result_against(const Result& r, const WorkList& work, std::size_t* position) {
    const ResultLimits& lim = result_limits();
    const RunKey key = key_of(r);
    if (!work.position_of(key, position)) return "run " + to_string(key) + " is not part of this sweep";
    const WorkItem w = work.at(*position);
    if (!(std::fabs(w.current_x_mps - r.current_x_mps) <= lim.current_tolerance_mps &&
          std::fabs(w.current_y_mps - r.current_y_mps) <= lim.current_tolerance_mps)) {
        return "run " + to_string(key) + " has current " + format_number(r.current_x_mps) + "," +
               format_number(r.current_y_mps) + ", not the grid's " + format_number(w.current_x_mps) + "," +
               format_number(w.current_y_mps);
    }
    const SweepRequest& q = work.request();
    const bool l1 = r.level == 1;
    const bool perturbed = l1 && !q.is_region();  // a region study's start is its start state's, exactly
    const double dp = perturbed ? lim.level1_start_m + lim.start_tolerance_m : lim.start_tolerance_m;
    const double dh = perturbed ? lim.level1_heading_rad + lim.heading_tolerance_rad : lim.heading_tolerance_rad;
    if (!(std::fabs(r.start_x_m - w.start.x_m) <= dp && std::fabs(r.start_y_m - w.start.y_m) <= dp &&
          std::fabs(wrap_pi(r.start_heading_rad - w.start.heading_rad)) <= dh)) {
        return "run " + to_string(key) + " started at " + format_number(r.start_x_m) + "," +
               format_number(r.start_y_m) + ", not at the manifest's start";
    }
    const RunSpec spec = make_run_spec(q, w);
    const bool truth =
        l1 || sensing_config(spec.law_settings).information == static_cast<int>(NavigationInformation::Truth);
    const std::string estimate = truth ? table().level1_estimate : q.station_estimate;
    if (r.station_estimate != estimate) {
        return "run " + to_string(key) + " has station estimate '" + printable(r.station_estimate) +
               "', the manifest '" + estimate + "'";
    }
    const int most =
        q.supervisor.empty() ? lim.attempts_without_supervisor : supervisor_plan(q.supervisor_settings).max_attempts;
    if (r.attempts > most) {
        std::string text = table().attempts_message;
        for (const auto& [mark, value] : {std::pair<std::string, int>{"{value}", r.attempts}, {"{most}", most}}) {
            const std::size_t i = text.find(mark);
            if (i != std::string::npos) text.replace(i, mark.size(), std::to_string(value));
        }
        return "run " + to_string(key) + " " + text;
    }
    const std::string settings = settings_text(spec.law_settings);
    if (r.law_settings != settings) {
        return "run " + to_string(key) + " has law settings '" + printable(r.law_settings) + "', the manifest '" +
               settings + "'";
    }
    return "";
}

}  // namespace sil
