// The sweep manifest: see sil/sweep/sweep_manifest.hpp.
#include "sil/sweep/sweep_manifest.hpp"

#include <cmath>
#include <set>

#include <nlohmann/json.hpp>

#include "sil/base/angle.hpp"
#include "sil/base/text.hpp"
#include "sil/run/settings.hpp"
#include "sil/sweep/manifest_schema.hpp"
#include "sil/sweep/results_log.hpp"
#include "sil/vehicle/methods.hpp"

#ifndef SIL_SWEEP_VERSION
#define SIL_SWEEP_VERSION "unknown"
#endif

namespace sil {

namespace {

using json = nlohmann::ordered_json;

const char* const kManifestFormat = "libdock-sweep-manifest";
// The region kinds' rules, as the manifest states them (the schema holds each as a const).
const char* const kStartIndexRule = "start_index = (i_d * len(offsets_m) + i_o) * len(headings_deg) + i_h";
const char* const kTrialRule = "trial = k * start_states + start_index (k: the trial of the start state)";
const char* const kEntrancePoseRule =
    "nose at (-0.7 - distance, offset), heading = headings_deg * pi / 180, {B} 0.8 m behind the nose";
const char* const kAttractionPoseRule = "{B} at (-distance, offset), heading = headings_deg * pi / 180";
constexpr double kAxisTolerance = 1e-9;  // currents compare equal within this [m/s]

[[noreturn]] void fail(const std::string& why) { throw std::invalid_argument("manifest: " + why); }

const json& member(const json& obj, const char* key) {
    const auto it = obj.find(key);
    if (it == obj.end()) fail(std::string("missing \"") + key + "\"");
    return *it;
}

const json& array(const json& obj, const char* key) {
    const json& v = member(obj, key);
    if (!v.is_array()) fail(std::string("\"") + key + "\" is not an array");
    return v;
}

const std::string& string_of(const json& obj, const char* key) {
    const json& v = member(obj, key);
    if (!v.is_string()) fail(std::string("\"") + key + "\" is not a string");
    return v.get_ref<const std::string&>();
}

std::vector<double> number_list(const json& obj, const char* key) {
    std::vector<double> out;
    for (const json& v : array(obj, key)) {
        if (!v.is_number()) fail(std::string("\"") + key + "\" holds a non-number");
        out.push_back(v.get<double>());
    }
    return out;
}

std::string list_text(const std::vector<double>& v) {
    std::string s = "[";
    for (std::size_t i = 0; i < v.size(); ++i)
        s += (i ? ", " : "") + format_number(v[i]);
    return s + "]";
}

std::string list_text(const std::vector<int>& v) {
    std::string s = "[";
    for (std::size_t i = 0; i < v.size(); ++i)
        s += (i ? ", " : "") + std::to_string(v[i]);
    return s + "]";
}

std::vector<std::string> settings_list(const SweepRequest& r) {
    std::vector<std::string> out;
    for (const Setting& s : r.law_settings)
        out.push_back(setting_text(s));
    return out;
}

}  // namespace

int json_nesting_depth(const std::string& t) {
    int depth = 0, deepest = 0;
    bool in_string = false;
    for (std::size_t i = 0; i < t.size(); ++i) {
        const char c = t[i];
        if (in_string) {
            if (c == '\\') {
                ++i;
            } else if (c == '"') {
                in_string = false;
            }
        } else if (c == '"') {
            in_string = true;
        } else if (c == '[' || c == '{') {
            deepest = std::max(deepest, ++depth);
        } else if (c == ']' || c == '}') {
            --depth;
        }
    }
    return deepest;
}

const char* software_version() { return SIL_SWEEP_VERSION; }

std::string manifest_json(const SweepRequest& r) {
    std::vector<std::string> names;
    for (int m : r.method_ids)
        names.push_back(method_name(m));
    json j;
    j["format"] = kManifestFormat;
    j["manifest_version"] = kManifestVersion;
    j["result_schema_version"] = kResultSchemaVersion;
    j["software_version"] = SIL_SWEEP_VERSION;
    if (r.is_region()) j["kind"] = r.kind;  // a protocol sweep's manifest keeps the layout of before
    j["levels"] = r.levels;
    j["methods"] = names;
    j["method_ids"] = r.method_ids;
    j["currents_u_mps"] = r.currents_u_mps;
    j["currents_v_mps"] = r.currents_v_mps;
    j["current_index_rule"] = "current_index = i_u * len(currents_v_mps) + i_v";
    j["grid_size"] = r.grid_size();
    j["trials"] = r.trials;
    if (r.is_region()) {
        j["start_grid"] = {
            {"distances_m", r.start_distances_m},
            {"offsets_m", r.start_offsets_m},
            {"headings_deg", r.start_headings_deg},
            {"start_states", r.start_state_count()},
            {"start_index_rule", kStartIndexRule},
            {"trial_rule", kTrialRule},
            {"pose_rule", r.kind == sweep_kind::kEntranceRegion ? kEntrancePoseRule : kAttractionPoseRule}};
    } else {
        j["start"] = {{"x_m", r.start_x_m},
                      {"y_m", r.start_y_m},
                      {"heading_rad", r.start_heading_rad},
                      {"heading_deg", r.start_heading_rad * 180.0 / kPi}};
    }
    j["law_settings"] = settings_list(r);
    j["station_estimate"] = r.station_estimate;
    j["guidance"] = r.guidance;
    if (r.guidance == "pil") j["pil_firmware_sha256"] = r.pil_firmware_sha256;  // host manifests: no key
    if (!r.supervisor.empty()) {  // only then: a sweep without it keeps the layout of before
        j["supervisor"] = r.supervisor;
        std::vector<std::string> sup;
        for (const SupervisorSetting& x : r.supervisor_settings)
            sup.push_back(supervisor_setting_text(x));
        j["supervisor_settings"] = sup;
    }
    j["run_count"] = r.run_count();
    j["results_log"] = "results.lcmlog";
    j["results_channel"] = kResultsChannel;
    j["event_timestamp"] = "completion sequence number 0, 1, 2, ... (not a time)";
    return j.dump(2) + "\n";
}

SweepRequest parse_manifest(const std::string& text) {
    if (text.size() > manifest_max_bytes()) {
        fail(std::to_string(text.size()) + " bytes, more than the " + std::to_string(manifest_max_bytes()) +
             " a manifest may have");
    }
    const int depth = json_nesting_depth(text);
    if (depth > manifest_max_depth()) {
        fail("nested " + std::to_string(depth) + " levels deep, more than the " + std::to_string(manifest_max_depth()) +
             " a manifest may have");
    }
    json doc;
    std::vector<std::set<std::string>> keys;  // of each open object: a key twice is refused
    std::string repeated;
    const json::parser_callback_t no_repeats = [&](int, json::parse_event_t event, json& parsed) {
        if (event == json::parse_event_t::object_start) {
            keys.emplace_back();
        } else if (event == json::parse_event_t::object_end) {
            keys.pop_back();
        } else if (event == json::parse_event_t::key && repeated.empty() &&
                   !keys.back().insert(parsed.get<std::string>()).second) {
            repeated = parsed.get<std::string>();
        }
        return true;
    };
    try {
        doc = json::parse(text, no_repeats);
    } catch (const json::exception& e) {  // parse_error, out_of_range (number overflow), ...
        fail("not valid JSON (" + printable(e.what()) + ")");
    }
    if (!repeated.empty()) fail("not valid JSON (the key \"" + printable(repeated) + "\" twice in one object)");
    if (!doc.is_object()) fail("not a JSON object");
    // which format and version this is, before the schema of version 2 applies
    if (string_of(doc, "format") != kManifestFormat) fail(std::string("\"format\" is not \"") + kManifestFormat + "\"");
    const json& version = member(doc, "manifest_version");
    if (!version.is_number_integer()) fail("\"manifest_version\" is not an integer");
    if (version.get<long long>() == 1) {
        fail("manifest_version 1 (written by an older dock-sweep, before law settings and the station estimate were "
             "recorded); this program reads version 2: use another --out directory or --force-new");
    }
    if (version.get<long long>() != kManifestVersion) {
        fail("manifest_version " + version.dump() + " (this program reads " + std::to_string(kManifestVersion) + ")");
    }
    // a results log of the schema before this one, refused by name (the schema would only say "3")
    const auto schema = doc.find("result_schema_version");
    if (schema != doc.end() && schema->is_number_integer() && schema->get<long long>() == 2) {
        fail("result_schema_version 2 (written by an older dock-sweep, before the run result recorded its attempts "
             "and thruster effort); this program writes " +
             std::to_string(kResultSchemaVersion) + ": use another --out directory or --force-new");
    }
    // formats/sweep_manifest.schema.json: every key, type and range (the tools apply the same file)
    const std::string problem = manifest_schema_problem(text);
    if (!problem.empty()) fail(problem);
    // the rules a schema cannot state (the schema's x-libdock-rules, in its order)
    SweepRequest r;
    for (const json& v : doc.at("levels"))
        r.levels.push_back(v.get<int>());
    for (const json& v : doc.at("method_ids"))
        r.method_ids.push_back(v.get<int>());
    const json& names = doc.at("methods");
    if (names.size() != r.method_ids.size()) fail("\"methods\" and \"method_ids\" disagree");
    for (std::size_t i = 0; i < names.size(); ++i) {
        if (names[i].get<std::string>() != method_name(r.method_ids[i]))
            fail("\"methods\" and \"method_ids\" disagree");
    }
    r.currents_u_mps = number_list(doc, "currents_u_mps");
    r.currents_v_mps = number_list(doc, "currents_v_mps");
    for (const char* key : {"currents_u_mps", "currents_v_mps"}) {
        const std::vector<double>& axis = std::string(key) == "currents_u_mps" ? r.currents_u_mps : r.currents_v_mps;
        for (std::size_t i = 1; i < axis.size(); ++i) {
            if (!(axis[i] - axis[i - 1] >= kAxisTolerance)) fail(std::string("\"") + key + "\" does not ascend");
        }
    }
    if (r.grid_size() > kMaxGridSize)
        fail("the current grid has more than " + std::to_string(kMaxGridSize) + " points");
    if (doc.contains("grid_size") && doc.at("grid_size").get<std::size_t>() != r.grid_size()) {
        fail("grid_size " + doc.at("grid_size").dump() + " does not match its own axes (" +
             std::to_string(r.grid_size()) + ")");
    }
    r.trials = doc.at("trials").get<int>();
    if (doc.contains("kind")) {  // a region study (the schema: then start_grid and no start)
        r.kind = doc.at("kind").get<std::string>();
        const json& g = doc.at("start_grid");
        r.start_distances_m = number_list(g, "distances_m");
        r.start_offsets_m = number_list(g, "offsets_m");
        r.start_headings_deg = number_list(g, "headings_deg");
        for (const char* key : {"distances_m", "offsets_m", "headings_deg"}) {
            const std::vector<double> axis = number_list(g, key);
            for (std::size_t i = 1; i < axis.size(); ++i) {
                if (!(axis[i] - axis[i - 1] >= kAxisTolerance))
                    fail(std::string("\"start_grid\".\"") + key + "\" does not ascend");
            }
        }
        if (g.at("start_states").get<unsigned long long>() != r.start_state_count()) {
            fail("start_grid.start_states " + g.at("start_states").dump() + " does not match its own axes (" +
                 std::to_string(r.start_state_count()) + ")");
        }
    } else {
        const json& start = doc.at("start");
        r.start_x_m = start.at("x_m").get<double>();
        r.start_y_m = start.at("y_m").get<double>();
        r.start_heading_rad = start.at("heading_rad").get<double>();
    }
    r.station_estimate = doc.at("station_estimate").get<std::string>();
    // "guidance" came after the first version-2 manifests: absent means the host library
    r.guidance = doc.contains("guidance") ? doc.at("guidance").get<std::string>() : std::string("host");
    const json& count = doc.at("run_count");
    if (count.get<unsigned long long>() != r.run_count()) {
        fail("run_count " + count.dump() + " does not match its own request (" + std::to_string(r.run_count()) + ")");
    }
    // libdock's parameter table (this program only): names, ranges, defaults, order, spelling
    std::vector<std::string> settings = doc.at("law_settings").get<std::vector<std::string>>();
    try {
        r.law_settings = parse_settings_list(settings);
    } catch (const std::invalid_argument& e) {
        fail(std::string("\"law_settings\": ") + e.what());
    }
    // the firmware's identity (the schema: 64 hex digits, a "pil" sweep only; a PIL manifest from
    // before it records none, so no request matches it)
    if (doc.contains("pil_firmware_sha256")) r.pil_firmware_sha256 = doc.at("pil_firmware_sha256").get<std::string>();
    // the go-around supervisor (the schema: both keys or neither, on the host or in a "pil" sweep; the
    // parameter row's names, ranges and spelling here, docs/go-around.md)
    if (doc.contains("supervisor")) {
        r.supervisor = doc.at("supervisor").get<std::string>();
        try {
            r.supervisor_settings =
                parse_supervisor_settings_list(doc.at("supervisor_settings").get<std::vector<std::string>>());
        } catch (const std::invalid_argument& e) {
            fail(std::string("\"supervisor_settings\": ") + e.what());
        }
    }
    try {
        validate_request(r);
    } catch (const std::invalid_argument& e) {
        fail(std::string("the request it describes is invalid: ") + e.what());
    }
    return r;
}

std::vector<std::string> request_differences(const SweepRequest& a, const SweepRequest& b) {
    std::vector<std::string> d;
    const auto methods = [](const std::vector<int>& v) {
        std::string s;
        for (std::size_t i = 0; i < v.size(); ++i) {
            std::string name;
            try {
                name = method_name(v[i]);
            } catch (const std::invalid_argument&) {
                name = std::to_string(v[i]);
            }
            s += (i ? "," : "") + name;
        }
        return s;
    };
    const auto axes_equal = [](const std::vector<double>& x, const std::vector<double>& y) {
        if (x.size() != y.size()) return false;
        for (std::size_t i = 0; i < x.size(); ++i) {
            if (std::fabs(x[i] - y[i]) > kAxisTolerance) return false;
        }
        return true;
    };
    if (a.kind != b.kind) d.push_back("kind: manifest " + a.kind + ", request " + b.kind);
    if (!axes_equal(a.start_distances_m, b.start_distances_m)) {
        d.push_back("start distances: manifest " + list_text(a.start_distances_m) + ", request " +
                    list_text(b.start_distances_m));
    }
    if (!axes_equal(a.start_offsets_m, b.start_offsets_m)) {
        d.push_back("start offsets: manifest " + list_text(a.start_offsets_m) + ", request " +
                    list_text(b.start_offsets_m));
    }
    if (!axes_equal(a.start_headings_deg, b.start_headings_deg)) {
        d.push_back("start headings [deg]: manifest " + list_text(a.start_headings_deg) + ", request " +
                    list_text(b.start_headings_deg));
    }
    if (a.levels != b.levels)
        d.push_back("levels: manifest " + list_text(a.levels) + ", request " + list_text(b.levels));
    if (a.method_ids != b.method_ids) {
        d.push_back("methods: manifest " + methods(a.method_ids) + ", request " + methods(b.method_ids));
    }
    if (!axes_equal(a.currents_u_mps, b.currents_u_mps)) {
        d.push_back("currents u_c: manifest " + list_text(a.currents_u_mps) + ", request " +
                    list_text(b.currents_u_mps));
    }
    if (!axes_equal(a.currents_v_mps, b.currents_v_mps)) {
        d.push_back("currents v_c: manifest " + list_text(a.currents_v_mps) + ", request " +
                    list_text(b.currents_v_mps));
    }
    if (a.trials != b.trials)
        d.push_back("trials: manifest " + std::to_string(a.trials) + ", request " + std::to_string(b.trials));
    if (std::fabs(a.start_x_m - b.start_x_m) > 1e-9 || std::fabs(a.start_y_m - b.start_y_m) > 1e-9 ||
        std::fabs(a.start_heading_rad - b.start_heading_rad) > 1e-12) {
        const auto pose = [](const SweepRequest& r) {
            return format_number(r.start_x_m) + "," + format_number(r.start_y_m) + "," +
                   format_number(r.start_heading_rad * 180.0 / kPi) + "deg";
        };
        d.push_back("start: manifest " + pose(a) + ", request " + pose(b));
    }
    const std::string sa = settings_text(a.law_settings), sb = settings_text(b.law_settings);
    if (sa != sb) d.push_back("law settings: manifest '" + sa + "', request '" + sb + "'");
    if (a.station_estimate != b.station_estimate) {
        d.push_back("station estimate: manifest " + a.station_estimate + ", request " + b.station_estimate);
    }
    if (a.guidance != b.guidance) d.push_back("guidance: manifest " + a.guidance + ", request " + b.guidance);
    const auto sup = [](const SweepRequest& r) {
        return r.supervisor.empty()
                   ? std::string("none")
                   : r.supervisor + (r.supervisor_settings.empty()
                                         ? std::string()
                                         : " (" + supervisor_settings_text(r.supervisor_settings) + ")");
    };
    if (sup(a) != sup(b)) d.push_back("supervisor: manifest " + sup(a) + ", request " + sup(b));
    if (a.guidance == b.guidance && a.pil_firmware_sha256 != b.pil_firmware_sha256) {
        const auto id = [](const std::string& h) { return h.empty() ? std::string("(none recorded)") : h; };
        d.push_back("PIL firmware (SHA-256): manifest " + id(a.pil_firmware_sha256) + ", request " +
                    id(b.pil_firmware_sha256));
    }
    return d;
}

}  // namespace sil
