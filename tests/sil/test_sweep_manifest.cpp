// Check suite of the manifest (sil/sweep/sweep_manifest.cpp): round trip, wrong types and
// ranges, version 1, deep nesting, mismatch errors and --force-new; law settings in the manifest
// and in the results.
// Runs use the deterministic fake of sweep_fake_run.hpp; shared fixtures: sweep_fixtures.hpp.

#include <cstring>

#include <libdock_formats/sweep_manifest_schema.hpp>
#include <nlohmann/json.hpp>

#include "sil/base/angle.hpp"
#include "sil/run/run_spec_check.hpp"
#include "sil/run/settings.hpp"
#include "sil/sweep/manifest_schema.hpp"
#include "sil/sweep/sweep_manifest.hpp"

#include "sweep_fixtures.hpp"  // last: it includes check.h
#include "throws.hpp"

using namespace sweep_test;

// ---- manifest -------------------------------------------------------------------------------

START_TEST(test_manifest_roundtrip) {
    SweepRequest r = small_request();
    r.start_heading_rad = 0.5;
    std::string json = sil::manifest_json(r);
    ck_assert(json == sil::manifest_json(r));  // deterministic
    SweepRequest back = sil::parse_manifest(json);
    ck_assert(sil::request_differences(back, r).empty());
    ck_assert(back.levels == r.levels && back.method_ids == r.method_ids && back.trials == r.trials);
    ck_assert(back.currents_u_mps == r.currents_u_mps && back.currents_v_mps == r.currents_v_mps);
    ck_assert(back.start_heading_rad == 0.5);
    ck_assert(json.find("\"run_count\": 72") != std::string::npos);
    ck_assert(json.find("\"manifest_version\": 2,") != std::string::npos);
    ck_assert(json.find("\"result_schema_version\": 3,") != std::string::npos);
    ck_assert(json.find("\"station_estimate\": \"fixes\"") != std::string::npos);
    ck_assert(json.find("\"law_settings\": []") != std::string::npos);
    ck_assert(json.find("\"pgcc\",\n    \"touchdown\"") != std::string::npos);
    r.station_estimate = "filtered";
    ck_assert(sil::parse_manifest(sil::manifest_json(r)).station_estimate == "filtered");
    ck_assert_int_eq(sil::request_differences(back, r).size(), 1);
    r.station_estimate = "fixes";

    SweepRequest other = r;
    other.trials = 4;
    other.currents_v_mps = {0.0};
    std::vector<std::string> d = sil::request_differences(r, other);
    ck_assert_int_eq(d.size(), 2);
    ck_assert(d[0].find("currents v_c") == 0);
    ck_assert(d[1] == "trials: manifest 3, request 4");

    const char* broken[] = {"",
                            "{",
                            "[]",
                            "{\"format\": \"other\"}",
                            "{\"format\": 7}",
                            "\"text\"",
                            "{\"format\": \"libdock-sweep-manifest\", \"manifest_version\": 2}",
                            "{\"format\": \"libdock-sweep-manifest\", \"manifest_version\": \"2\"}",
                            "{\"format\": \"libdock-sweep-manifest\", \"manifest_version\": 2.5}"};
    for (const char* b : broken) {
        bool threw = false;
        try {
            sil::parse_manifest(b);
        } catch (const std::invalid_argument&) {
            threw = true;
        }
        ck_assert_msg(threw, "manifest '%s' accepted", b);
    }
    // a manifest whose run_count disagrees with its own request is refused
    std::string bad = json;
    bad.replace(bad.find("\"run_count\": 72"), 15, "\"run_count\": 73");
    bool threw = false;
    try {
        sil::parse_manifest(bad);
    } catch (const std::invalid_argument& e) {
        threw = std::string(e.what()).find("run_count") != std::string::npos;
    }
    ck_assert(threw);
    // fields of the wrong type or out of range
    const struct {
        const char* from;
        const char* to;
    } edits[] = {{"\"trials\": 3", "\"trials\": \"3\""},
                 {"\"trials\": 3", "\"trials\": 3.5"},
                 {"\"trials\": 3", "\"trials\": -3"},
                 {"\"station_estimate\": \"fixes\"", "\"station_estimate\": \"gps\""},
                 {"\"law_settings\": []", "\"law_settings\": [7]"},
                 {"\"law_settings\": []", "\"law_settings\": {}"},
                 {"\"result_schema_version\": 3", "\"result_schema_version\": 1"},
                 {"\"result_schema_version\": 3", "\"result_schema_version\": 2"},
                 {"\"x_m\": -40.0", "\"x_m\": -1e400"},
                 {"\"x_m\": -40.0", "\"x_m\": 0.0"}};
    for (const auto& e : edits) {
        std::string m = json;
        ck_assert_msg(m.find(e.from) != std::string::npos, "%s not in the manifest", e.from);
        m.replace(m.find(e.from), std::strlen(e.from), e.to);
        bool refused = false;
        try {
            sil::parse_manifest(m);
        } catch (const std::invalid_argument&) {
            refused = true;
        }
        ck_assert_msg(refused, "manifest with %s accepted", e.to);
    }
}
END_TEST

// Defect 4: a manifest of 30,000 nested '[' crashed the hand-written reader (recursion). The depth
// is counted without recursion before nlohmann-json parses anything.
START_TEST(test_manifest_deep_nesting) {
    const std::string deep(30000, '[');
    ck_assert_int_eq(sil::json_nesting_depth(deep), 30000);
    ck_assert_int_eq(sil::json_nesting_depth("{\"a\": \"[[[[\", \"b\": [[1]]}"),
                     3);  // brackets in strings do not count
    std::string msg;
    try {
        sil::parse_manifest(deep);
    } catch (const std::invalid_argument& e) {
        msg = e.what();
    }
    ck_assert_msg(msg.find("nested 30000 levels deep") != std::string::npos, "%s", msg.c_str());
    std::string just_ok = sil::manifest_json(small_request());
    just_ok.replace(just_ok.rfind('}'), 1, ", \"extra\": " + std::string(15, '[') + std::string(15, ']') + "}");
    msg.clear();
    try {  // 16 levels: read (then refused by the schema, which has no "extra" key)
        sil::parse_manifest(just_ok);
    } catch (const std::invalid_argument& e) {
        msg = e.what();
    }
    ck_assert_msg(msg == "manifest: unknown key \"extra\"", "%s", msg.c_str());
    just_ok.replace(just_ok.find(std::string(15, '[')), 15, std::string(16, '['));
    just_ok.replace(just_ok.find(std::string(15, ']')), 15, std::string(16, ']'));
    msg.clear();
    try {
        sil::parse_manifest(just_ok);
    } catch (const std::invalid_argument& e) {
        msg = e.what();
    }
    ck_assert_msg(msg.find("nested 17 levels deep") != std::string::npos, "%s", msg.c_str());
    // in a directory: refused as a mismatch (exit 3), the log untouched
    TmpDir tmp;
    const std::string dir = tmp.sub("s");
    sil::run_sweep(small_request(), quiet_options(dir), fake_run);
    const std::string log = read_file(dir + "/results.lcmlog");
    write_file(dir + "/manifest.json", deep);
    msg = mismatch(small_request(), quiet_options(dir));
    ck_assert_msg(msg.find("nothing was changed") != std::string::npos, "%s", msg.c_str());
    ck_assert(read_file(dir + "/results.lcmlog") == log);
    // a version 1 manifest is refused by name
    std::string v1 = sil::manifest_json(small_request());
    v1.replace(v1.find("\"manifest_version\": 2"), 21, "\"manifest_version\": 1");
    write_file(dir + "/manifest.json", v1);
    msg = mismatch(small_request(), quiet_options(dir));
    ck_assert_msg(msg.find("manifest_version 1 (written by an older dock-sweep") != std::string::npos, "%s",
                  msg.c_str());
    ck_assert(read_file(dir + "/results.lcmlog") == log);
    ck_assert(read_file(dir + "/manifest.json") == v1);
}
END_TEST

START_TEST(test_manifest_mismatch_error) {
    TmpDir tmp;
    const std::string dir = tmp.sub("sweep");
    SweepRequest r = small_request();
    sil::SweepSummary s = sil::run_sweep(r, quiet_options(dir), fake_run);
    ck_assert_int_eq(s.remaining, 0);
    const std::string log_before = read_file(dir + "/results.lcmlog");

    SweepRequest other = r;
    other.trials = 2;
    std::string msg = mismatch(other, quiet_options(dir));
    ck_assert_msg(msg.find("different sweep") != std::string::npos, "message: %s", msg.c_str());
    ck_assert_msg(msg.find("trials: manifest 3, request 2") != std::string::npos, "message: %s", msg.c_str());
    ck_assert_msg(msg.find("--force-new") != std::string::npos, "message: %s", msg.c_str());
    ck_assert(read_file(dir + "/results.lcmlog") == log_before);  // untouched
    // the laws on the firmware (--pil) are another sweep than on the host library
    SweepRequest on_pil = r;
    on_pil.guidance = "pil";
    msg = mismatch(on_pil, quiet_options(dir));
    ck_assert_msg(msg.find("guidance: manifest host, request pil") != std::string::npos, "message: %s", msg.c_str());
    ck_assert(read_file(dir + "/results.lcmlog") == log_before);
    // a manifest written before the key existed reads as the host library
    {
        std::string m = read_file(dir + "/manifest.json");
        const std::size_t at = m.find("  \"guidance\": \"host\",\n");
        ck_assert(at != std::string::npos);
        m.erase(at, std::string("  \"guidance\": \"host\",\n").size());
        ck_assert_str_eq(sil::parse_manifest(m).guidance.c_str(), "host");
    }

    // --force-new moves the old files aside and runs the new request
    sil::SweepOptions o = quiet_options(dir);
    o.force_new = true;
    s = sil::run_sweep(other, o, fake_run);
    ck_assert_int_eq(s.resumed, 0);
    ck_assert_int_eq(s.executed, 48);
    ck_assert(read_file(dir + "/results.lcmlog.old-1") == log_before);
    ck_assert(result_set(dir + "/results.lcmlog") == expected_set(other));
    // Defect 2: a second --force-new moves to fresh names and never onto the first one's files
    const std::string manifest_before = read_file(dir + "/manifest.json.old-1");
    const std::string log_second = read_file(dir + "/results.lcmlog");
    s = sil::run_sweep(r, o, fake_run);
    ck_assert_int_eq(s.executed, 72);
    ck_assert(read_file(dir + "/results.lcmlog.old-1") == log_before);
    ck_assert(read_file(dir + "/manifest.json.old-1") == manifest_before);
    ck_assert(read_file(dir + "/results.lcmlog.old-2") == log_second);
    ck_assert(sil::parse_manifest(read_file(dir + "/manifest.json.old-2")).trials == 2);

    // a corrupt manifest is a mismatch too, and so is a results log without a manifest
    write_file(dir + "/manifest.json", "{ not json");
    msg = mismatch(other, quiet_options(dir));
    ck_assert_msg(msg.find("cannot be used as this sweep's manifest") != std::string::npos, "message: %s", msg.c_str());
    fs::remove(dir + "/manifest.json");
    msg = mismatch(other, quiet_options(dir));
    ck_assert_msg(msg.find("without manifest.json") != std::string::npos, "message: %s", msg.c_str());
}
END_TEST

// ---- law settings ---------------------------------------------------------------------------

START_TEST(test_law_settings) {
    // through libdock's tables (docs/parameters.md): pure-pursuit's lookahead_m (row 1, default
    // 5.5 m); sliding-path's lookahead_m (row 1) comes before its sigma (row 2)
    const sil::Setting a = sil::parse_setting("pure-pursuit.lookahead_m=20");
    ck_assert_int_eq(a.table_id, 1);
    ck_assert_int_eq(a.index, 1);
    ck_assert(a.value == 20.0);
    ck_assert_text(sil::setting_text(a), "pure-pursuit.lookahead_m=20");
    // normalised: the last setting of a parameter wins, defaults dropped, method then table order
    std::vector<sil::Setting> in = {
        sil::parse_setting("sliding-path.sigma=0.25"), sil::parse_setting("pure-pursuit.lookahead_m=3"),
        sil::parse_setting("sliding-path.lookahead_m=7.5"), sil::parse_setting("pure-pursuit.lookahead_m=20"),
        sil::parse_setting("sliding-path.srg_max_ratio=0.5")};  // its default
    const std::vector<sil::Setting> n = sil::normalise_settings(in);
    ck_assert_text(sil::settings_text(n),
                   "pure-pursuit.lookahead_m=20;sliding-path.lookahead_m=7.5;sliding-path.sigma=0.25");
    // values print so that they parse back to the same float: 0.1f is 0.100000001490116...
    const sil::Setting f = sil::parse_setting("sliding-path.sigma=0.1");
    ck_assert_text(sil::setting_text(f), "sliding-path.sigma=0.1");
    ck_assert(sil::parse_setting(sil::setting_text(f)).value == f.value);
    // the manifest keeps the list; a resume with other settings is another sweep
    SweepRequest r = small_request();
    r.method_ids = {1, 7};
    r.law_settings = n;
    SweepRequest back = sil::parse_manifest(sil::manifest_json(r));
    ck_assert_text(sil::settings_text(back.law_settings), sil::settings_text(n).c_str());
    ck_assert(sil::manifest_json(r).find("\"pure-pursuit.lookahead_m=20\",") != std::string::npos);
    SweepRequest other = r;
    other.law_settings = {sil::parse_setting("pure-pursuit.lookahead_m=21")};
    std::vector<std::string> d = sil::request_differences(r, other);
    ck_assert_int_eq(d.size(), 1);
    ck_assert_text(d[0], "law settings: manifest 'pure-pursuit.lookahead_m=20;sliding-path.lookahead_m=7.5;"
                         "sliding-path.sigma=0.25', request 'pure-pursuit.lookahead_m=21'");
    // a manifest list not in canonical form (a default, or out of order) is refused
    std::string m = sil::manifest_json(r);
    m.replace(m.find("\"pure-pursuit.lookahead_m=20\""), 29, "\"pure-pursuit.lookahead_m=5.5\"");
    bool refused = false;
    try {
        sil::parse_manifest(m);
    } catch (const std::invalid_argument& e) {
        refused = std::string(e.what()).find("canonical") != std::string::npos;
    }
    ck_assert(refused);
    // each run gets its method's settings, and the results carry them
    const sil::WorkList w(r);
    TmpDir tmp;
    sil::SweepSummary s = sil::run_sweep(r, quiet_options(tmp.sub("s")), fake_run);
    ck_assert_int_eq(s.executed, 72);
    for (const LogEvent& e : read_with_lcm(tmp.sub("s") + "/results.lcmlog")) {
        const char* want = e.result.method_id == 1 ? "pure-pursuit.lookahead_m=20"
                                                   : "sliding-path.lookahead_m=7.5;sliding-path.sigma=0.25";
        ck_assert_text(e.result.law_settings, want);
    }
    bool mismatch = false;
    try {
        sil::run_sweep(other, quiet_options(tmp.sub("s")), fake_run);
    } catch (const sil::ManifestMismatch& e) {
        mismatch = std::string(e.what()).find("law settings: manifest") != std::string::npos;
    }
    ck_assert(mismatch);
    // settings of a method outside the request are refused
    other.method_ids = {7};
    bool threw = false;
    try {
        sil::WorkList x(other);
    } catch (const std::invalid_argument&) {
        threw = true;
    }
    ck_assert(threw);
}
END_TEST

START_TEST(test_bench_settings) {
    // The sensors', navigation's and station's rows go through the same table format and parser
    // (sil/run/settings.hpp): after the laws in the normalised list, to every run of the request.
    const std::vector<sil::Setting> n = sil::normalise_settings(
        {sil::parse_setting("usbl.phase_sigma_rad=0.004"), sil::parse_setting("pure-pursuit.lookahead_m=20"),
         sil::parse_setting("usbl.model=stonefish"), sil::parse_setting("station.mouth_radius_m=0.6"),
         sil::parse_setting("dvl.bottom_sigma_mps=0.003")});  // the DVL's default: dropped
    ck_assert_text(sil::settings_text(n), "pure-pursuit.lookahead_m=20;usbl.model=stonefish;usbl.phase_sigma_rad=0.004;"
                                          "station.mouth_radius_m=0.6");
    ck_assert(n[2].value == 0.004);  // a double row keeps the double
    SweepRequest r = small_request();
    r.method_ids = {1, 3};
    r.law_settings = n;
    const SweepRequest back = sil::parse_manifest(sil::manifest_json(r));
    ck_assert_text(sil::settings_text(back.law_settings), sil::settings_text(n).c_str());
    TmpDir tmp;
    sil::SweepSummary s = sil::run_sweep(r, quiet_options(tmp.sub("s")), fake_run);
    ck_assert_int_eq(s.executed, 72);
    for (const LogEvent& e : read_with_lcm(tmp.sub("s") + "/results.lcmlog")) {
        const char* want = e.result.method_id == 1
                               ? "pure-pursuit.lookahead_m=20;usbl.model=stonefish;usbl.phase_sigma_rad=0.004;"
                                 "station.mouth_radius_m=0.6"
                               : "usbl.model=stonefish;usbl.phase_sigma_rad=0.004;station.mouth_radius_m=0.6";
        ck_assert_text(e.result.law_settings, want);
    }
    // a resume with another sensor value is another sweep: refused, nothing written
    SweepRequest other = r;
    other.law_settings = sil::normalise_settings(
        {sil::parse_setting("pure-pursuit.lookahead_m=20"), sil::parse_setting("usbl.model=stonefish"),
         sil::parse_setting("usbl.phase_sigma_rad=0.005"), sil::parse_setting("station.mouth_radius_m=0.6")});
    const std::uintmax_t size_before = std::filesystem::file_size(tmp.sub("s") + "/results.lcmlog");
    bool mismatch = false;
    try {
        sil::run_sweep(other, quiet_options(tmp.sub("s")), fake_run);
    } catch (const sil::ManifestMismatch& e) {
        mismatch = std::string(e.what()).find("usbl.phase_sigma_rad=0.004") != std::string::npos;
    }
    ck_assert(mismatch);
    ck_assert(std::filesystem::file_size(tmp.sub("s") + "/results.lcmlog") == size_before);
    // bad values: named, with the row's range
    const struct {
        const char* text;
        const char* says;
    } bad[] = {
        {"usbl.phase_sigma_rad=-1", "usbl.phase_sigma_rad=-1: outside the allowed range; phase_sigma_rad (range 0 .."},
        {"usbl.phase_sigma_rad=abc", "not a valid value"},
        {"usbl.model=magic", "not a valid value; model (one of tong, stonefish"},
        {"usbl.nope=1", "table usbl has no parameter 'nope'"},
        {"sonar.range_m=3", "unknown method or table 'sonar'"},
        {"navigation.information=2", "not a valid value"},
    };
    for (const auto& b : bad) {
        bool threw = false;
        try {
            (void)sil::parse_setting(b.text);
        } catch (const std::invalid_argument& e) {
            threw = std::string(e.what()).find(b.says) != std::string::npos;
        }
        ck_assert_msg(threw, "%s", b.text);
    }
    // a combination the model refuses is refused as a whole
    bool refused = false;
    try {
        (void)sil::normalise_settings(
            {sil::parse_setting("usbl.min_range_m=600"), sil::parse_setting("usbl.max_range_m=500")});
    } catch (const std::invalid_argument& e) {
        refused = std::string(e.what()).find("the settings of usbl") != std::string::npos;
    }
    ck_assert(refused);
}
END_TEST

// ---- the schema: formats/sweep_manifest.schema.json ----------------------------------------

// The schema's numbers and lists are this program's (the request's caps, the run's start rule,
// libdock's method names, the station estimates a run takes): the one definition and the code
// that runs agree.
START_TEST(test_schema_is_the_programs) {
    const nlohmann::json s = nlohmann::json::parse(libdock_formats::kSweepManifestSchema);
    const nlohmann::json& p = s.at("properties");
    for (int id = 1; id <= sil::method_count(); ++id)
        ck_assert_text(p["methods"]["items"]["enum"][static_cast<std::size_t>(id - 1)].get<std::string>(),
                       sil::method_name(id));
    // then the bench's method without a law, id 0 (docs/regions.md)
    ck_assert_int_eq(p["methods"]["items"]["enum"].size(), sil::method_count() + 1);
    ck_assert_text(p["methods"]["items"]["enum"][static_cast<std::size_t>(sil::method_count())].get<std::string>(),
                   sil::method_name(sil::kHoldMethodId));
    ck_assert_int_eq(p["method_ids"]["items"]["maximum"].get<int>(), sil::method_count());
    ck_assert_int_eq(p["method_ids"]["items"]["minimum"].get<int>(), sil::kHoldMethodId);
    const nlohmann::json& start = p["start"]["properties"];
    ck_assert(start["x_m"]["maximum"].get<double>() == sil::run_caps::kMaxStartXM);
    ck_assert(start["x_m"]["minimum"].get<double>() == -sil::run_caps::kMaxStartDistanceM);
    ck_assert(start["y_m"]["maximum"].get<double>() == sil::run_caps::kMaxStartDistanceM);
    ck_assert(start["heading_rad"]["maximum"].get<double>() == sil::kPi + 1e-12);  // check_run_spec's bound
    ck_assert_int_eq(p["currents_u_mps"]["maxItems"].get<std::size_t>(), sil::kMaxGridSize);
    ck_assert_int_eq(p["grid_size"]["maximum"].get<std::size_t>(), sil::kMaxGridSize);
    ck_assert_int_eq(p["run_count"]["maximum"].get<std::size_t>(), sil::kMaxRunCount);
    ck_assert_int_eq(p["trials"]["maximum"].get<long long>(), 2147483647LL);
    ck_assert_int_eq(sil::manifest_max_bytes(), 1 << 20);
    ck_assert_int_eq(sil::manifest_max_depth(), 16);
    // the currents' bound is the grid parser's: 5 m/s is read, a little more is refused
    ck_assert(p["currents_u_mps"]["items"]["maximum"].get<double>() == 5.0);
    ck_assert(sil::parse_current_axis("5")[0] == 5.0);
    ck_assert(sil_test::throws<std::invalid_argument>([] { sil::parse_current_axis("5.0000001"); }));
    // the station estimates are those a run takes (and "truth", Level 1's, is none of them)
    for (const auto& name : p["station_estimate"]["enum"]) {
        sil::RunSpec spec;
        spec.method_id = 1;
        spec.level = 2;
        spec.station_estimate = name.get<std::string>();
        sil::check_run_spec(spec);
    }
    ck_assert_int_eq(p["station_estimate"]["enum"].size(), 3);
    // every key this program writes is a property of the schema, and the written text conforms:
    // a host sweep's manifest and a PIL sweep's (with the firmware's SHA-256)
    SweepRequest pil = small_request();
    pil.guidance = "pil";
    pil.pil_firmware_sha256 = "0123456789abcdef0123456789abcdef0123456789abcdef0123456789abcdef";
    for (const SweepRequest& r : {small_request(), pil}) {
        const nlohmann::json written = nlohmann::json::parse(sil::manifest_json(r));
        for (const auto& [key, value] : written.items())
            ck_assert_msg(p.contains(key), "manifest_json writes \"%s\", which the schema lacks", key.c_str());
        ck_assert_text(sil::manifest_schema_problem(sil::manifest_json(r)), "");
    }
    ck_assert(nlohmann::json::parse(sil::manifest_json(pil)).contains("pil_firmware_sha256"));
}
END_TEST

// Issue 18, item 12: dock-sweep and the tools read a manifest the same way, from the schema (the
// same cases against the tools' reader: tests/python/test_formats.py, tests/corruption/
// format_agreement.py).
START_TEST(test_manifest_edits_read_as_the_tools_read_them) {
    SweepRequest r = small_request();
    r.law_settings = {sil::parse_setting("pgcc.lookahead_m=4")};
    const std::string json = sil::manifest_json(r);
    ck_assert(json.find("\"pgcc.lookahead_m=4\"") != std::string::npos);
    const auto refusal = [](const std::string& text) {
        try {
            sil::parse_manifest(text);
        } catch (const std::invalid_argument& e) {
            return std::string(e.what());
        }
        return std::string();
    };
    const auto edited = [&](const std::string& from, const std::string& to) {
        std::string m = json;
        ck_assert_msg(m.find(from) != std::string::npos, "%s", from.c_str());
        return m.replace(m.find(from), from.size(), to);
    };
    // "4.0" resumed here (read as 4) while the tools refused the whole log: now the schema refuses it
    ck_assert_text(refusal(edited("\"pgcc.lookahead_m=4\"", "\"pgcc.lookahead_m=4.0\"")),
                   "manifest: \"law_settings\" is not a list of distinct \"table.param=value\" texts (a law's table "
                   "or the bench's: usbl, dvl, ahrs, depth, navigation, station), each value as dock-sweep writes it "
                   "(the shortest number that reads back as the same float, or a choice name)");
    // a spelling the pattern admits but settings_text would not write: libdock's table refuses it
    const std::string long_spelling = refusal(edited("\"pgcc.lookahead_m=4\"", "\"pgcc.lookahead_m=4.00000001\""));
    ck_assert_msg(long_spelling.find("not in the canonical form ('pgcc.lookahead_m=4')") != std::string::npos, "%s",
                  long_spelling.c_str());
    // a setting of a method outside the request: refused by the schema's rule, as by the tools
    ck_assert_text(refusal(edited("\"pgcc.lookahead_m=4\"", "\"fuzzy.max_rate_rad_s=0.2\"")),
                   "manifest: \"law_settings\" holds a setting of fuzzy, a method not in \"methods\"");
    // a misspelt key was ignored (the sweep read as host): now refused by name
    ck_assert_text(refusal(edited("\"guidance\": \"host\"", "\"guidnce\": \"pil\"")),
                   "manifest: unknown key \"guidnce\"");
    // in a directory: the edited manifest is refused with nothing changed, where it resumed before
    TmpDir tmp;
    const std::string dir = tmp.sub("s");
    sil::run_sweep(r, quiet_options(dir), fake_run);
    const std::string log = read_file(dir + "/results.lcmlog");
    write_file(dir + "/manifest.json", edited("\"pgcc.lookahead_m=4\"", "\"pgcc.lookahead_m=4.0\""));
    const std::string msg = mismatch(r, quiet_options(dir));
    ck_assert_msg(msg.find("\"law_settings\" is not a list") != std::string::npos, "%s", msg.c_str());
    ck_assert(read_file(dir + "/results.lcmlog") == log);
}
END_TEST

int main() {
    return run_suite("sweep_manifest", {
                                           {"manifest_roundtrip", test_manifest_roundtrip},
                                           {"manifest_deep_nesting", test_manifest_deep_nesting},
                                           {"manifest_mismatch_error", test_manifest_mismatch_error},
                                           {"law_settings", test_law_settings},
                                           {"bench_settings", test_bench_settings},
                                           {"schema_is_the_programs", test_schema_is_the_programs},
                                           {"manifest_edits_read_as_the_tools_read_them",
                                            test_manifest_edits_read_as_the_tools_read_them},
                                       });
}
