// Check suite of the results log (sil/sweep/results_log.cpp): torn tails, a clean cut, damage in
// the middle, out-of-range fields, the reader-contract fixtures, schema 1 logs; each read back
// and resumed through the engine.
// Runs use the deterministic fake of sweep_fake_run.hpp; shared fixtures: sweep_fixtures.hpp.

#include <cmath>
#include <functional>
#include <map>

#include <libdock_formats/run_result_limits.hpp>
#include <nlohmann/json.hpp>

#include "libdock/go_around.h"
#include "sil/run/run.hpp"
#include "sil/run/run_spec_check.hpp"
#include "sil/run/scenario.hpp"
#include "sil/sweep/result_limits.hpp"
#include "sil/sweep/results_log.hpp"
#include "sil/vehicle/law_settings.hpp"

#include "sweep_fixtures.hpp"  // last: it includes check.h

using namespace sweep_test;

// Cuts the log of a finished sweep, resumes, and checks what was copied aside, cut and re-done.
static void check_cut_and_resume(std::size_t keep_events, std::size_t extra_bytes, const char* problem_word) {
    TmpDir tmp;
    const std::string dir = tmp.sub("s");
    const std::string log = dir + "/results.lcmlog";
    SweepRequest r = small_request();
    sil::run_sweep(r, quiet_options(dir), fake_run);
    const std::string full = read_file(log);
    std::vector<std::size_t> offs = event_offsets(full);
    ck_assert_int_eq(offs.size(), 72);
    ck_assert_int_eq(offs[0], 0);
    // keep `keep_events` whole events plus `extra_bytes` of the next one
    const std::size_t cut = offs[keep_events] + extra_bytes;
    write_file(log, full.substr(0, cut));

    const sil::WorkList work(r);
    sil::ResultsLogScan scan = sil::scan_results_file(log, &work, {});
    ck_assert_int_eq(scan.valid_events, static_cast<int64_t>(keep_events));
    ck_assert_int_eq(scan.file_bytes, static_cast<int64_t>(cut));
    if (extra_bytes == 0) {
        ck_assert(scan.damaged.empty());
    } else {
        ck_assert_int_eq(scan.damaged.size(), 1);
        ck_assert(scan.tail_damaged() && !scan.middle_damaged());
        ck_assert_int_eq(scan.damaged[0].offset, static_cast<int64_t>(offs[keep_events]));
        ck_assert_int_eq(scan.damaged[0].bytes, static_cast<int64_t>(extra_bytes));
        ck_assert_msg(scan.damaged[0].reason.find(problem_word) != std::string::npos, "problem: %s",
                      scan.damaged[0].reason.c_str());
    }

    sil::SweepSummary s = sil::run_sweep(r, quiet_options(dir), fake_run);
    ck_assert_int_eq(s.truncated_bytes, static_cast<int64_t>(extra_bytes));
    ck_assert_int_eq(s.resumed, keep_events);
    ck_assert_int_eq(s.executed, 72 - keep_events);
    ck_assert_int_eq(s.remaining, 0);
    sil::ResultsLogScan after = sil::scan_results_file(log, &work, {});
    ck_assert(after.damaged.empty());
    ck_assert_int_eq(after.valid_events, 72);
    ck_assert(full.compare(0, offs[keep_events], read_file(log), 0, offs[keep_events]) == 0);  // kept prefix intact
    ck_assert(result_set(log) == expected_set(r));
    // the cut bytes were copied aside first, exactly
    if (extra_bytes > 0) {
        ck_assert(read_file(log + ".damaged-1") == full.substr(offs[keep_events], extra_bytes));
    } else {
        ck_assert(!fs::exists(log + ".damaged-1"));
    }
}

START_TEST(test_torn_tail_mid_payload) {
    // the last event cut in its payload: 71 kept, the torn bytes dropped, 1 run re-done
    check_cut_and_resume(71, 28 + 10 + 40, "torn event (");
}
END_TEST

START_TEST(test_torn_tail_mid_header) { check_cut_and_resume(50, 13, "torn event header (13 of 28 bytes)"); }
END_TEST

START_TEST(test_clean_cut_between_events) { check_cut_and_resume(30, 0, ""); }
END_TEST

START_TEST(test_corrupt_event_in_the_middle) {
    // a bad sync word at event 40: only that event is lost; the 71 valid events, those behind it
    // included, are kept, the whole damaged file is copied aside and the log rewritten
    TmpDir tmp;
    const std::string dir = tmp.sub("s");
    const std::string log = dir + "/results.lcmlog";
    SweepRequest r = small_request();
    const sil::WorkList work(r);
    sil::run_sweep(r, quiet_options(dir), fake_run);
    std::string bytes = read_file(log);
    std::vector<std::size_t> offs = event_offsets(bytes);
    bytes[offs[40]] = 0x00;
    write_file(log, bytes);
    sil::ResultsLogScan scan = sil::scan_results_file(log, &work, {});
    ck_assert_int_eq(scan.valid_events, 71);
    ck_assert_int_eq(scan.damaged.size(), 1);
    ck_assert_int_eq(scan.damaged[0].offset, static_cast<int64_t>(offs[40]));
    ck_assert_int_eq(scan.damaged[0].bytes, static_cast<int64_t>(offs[41] - offs[40]));
    ck_assert_str_eq(scan.damaged[0].reason.c_str(), "bad sync word");
    ck_assert(scan.middle_damaged() && !scan.tail_damaged());
    sil::SweepSummary s = sil::run_sweep(r, quiet_options(dir), fake_run);
    ck_assert_int_eq(s.resumed, 71);
    ck_assert_int_eq(s.executed, 1);
    ck_assert_int_eq(s.truncated_bytes, static_cast<int64_t>(offs[41] - offs[40]));
    ck_assert(read_file(log + ".damaged-1") == bytes);  // the whole damaged file, byte for byte
    ck_assert(result_set(log) == expected_set(r));
    // event numbers run 0, 1, 2, ... again after the rewrite
    std::vector<LogEvent> ev = read_with_lcm(log);
    for (std::size_t i = 0; i < ev.size(); ++i)
        ck_assert_int_eq(ev[i].eventnum, static_cast<int64_t>(i));

    // an event whose payload is not a run_result_t (wrong type hash) is damage too
    bytes = read_file(log);
    offs = event_offsets(bytes);
    bytes[offs[60] + 28 + 10] ^= 0x5A;  // first byte of the payload's 8-byte fingerprint
    write_file(log, bytes);
    scan = sil::scan_results_file(log, &work, {});
    ck_assert_int_eq(scan.valid_events, 71);
    ck_assert_int_eq(scan.damaged.size(), 1);
    ck_assert_msg(scan.damaged[0].reason.find("does not decode") != std::string::npos, "%s",
                  scan.damaged[0].reason.c_str());
    s = sil::run_sweep(r, quiet_options(dir), fake_run);
    ck_assert_int_eq(s.executed, 1);
    ck_assert(read_file(log + ".damaged-2") == bytes);  // a fresh name: damaged-1 is kept
    ck_assert(result_set(log) == expected_set(r));
}
END_TEST

// Replaces the payload of event `index` by `r` (re-encoded, same length) in a log's bytes.
static std::string with_event(const std::string& bytes, std::size_t index, const dock::run_result_t& r) {
    const std::vector<std::size_t> offs = event_offsets(bytes);
    const std::vector<unsigned char> ev = sil::encode_result_event(r, static_cast<int64_t>(index));
    const std::size_t old_len = (index + 1 < offs.size() ? offs[index + 1] : bytes.size()) - offs[index];
    return bytes.substr(0, offs[index]) + std::string(ev.begin(), ev.end()) + bytes.substr(offs[index] + old_len);
}

// Defect 6: fields that decode but cannot be right are checked, and such an event is treated like
// a damaged one: reported with its offset, copied aside with the file, its run redone.
START_TEST(test_out_of_range_fields) {
    SweepRequest r = small_request();
    const sil::WorkList work(r);
    std::vector<dock::run_result_t> results;
    TmpDir tmp;
    const std::string dir = tmp.sub("s");
    const std::string log = dir + "/results.lcmlog";
    sil::run_sweep(r, quiet_options(dir, 1), fake_run);
    for (const LogEvent& e : read_with_lcm(log))
        results.push_back(e.result);
    // a docked and a not-crossed run of the log, to change
    std::size_t docked = 0, missed_nc = 0;
    for (std::size_t i = 1; i < results.size(); ++i) {
        if (results[i].outcome == 0 && docked == 0) docked = i;
        if (!results[i].mouth_crossed && missed_nc == 0) missed_nc = i;
    }
    ck_assert(docked > 0 && missed_nc > 0);
    const struct {
        const char* what;
        std::size_t event;
        std::function<void(dock::run_result_t&)> change;
        const char* reason;
    } cases[] = {
        {"outcome 99", docked, [](dock::run_result_t& x) { x.outcome = 99; }, "outcome code 99 is not 0..7"},
        {"outcome -1", docked, [](dock::run_result_t& x) { x.outcome = -1; }, "outcome code -1 is not 0..7"},
        {"outcome name", docked, [](dock::run_result_t& x) { x.outcome_name = "missed"; }, "outcome name 'missed'"},
        {"NaN mouth y", docked, [](dock::run_result_t& x) { x.mouth_nose_y_m = NAN; }, "not finite"},
        {"inf sim time", docked, [](dock::run_result_t& x) { x.sim_time_s = INFINITY; }, "not finite"},
        {"docked, throat not crossed", docked,
         [](dock::run_result_t& x) {
             x.throat_crossed = 0;
             x.throat_time_s = 0;
             x.throat_speed_mps = 0;
         },
         "a docked run that did not cross both"},
        {"throat without mouth", docked,
         [](dock::run_result_t& x) {
             x.outcome = 1;
             x.outcome_name = "missed";
             x.mouth_crossed = 0;
         },
         "throat crossed without the mouth"},
        {"crossing flag 2", docked, [](dock::run_result_t& x) { x.mouth_crossed = 2; },
         "crossing flags must be 0 or 1"},
        {"values of an uncrossed section", missed_nc, [](dock::run_result_t& x) { x.mouth_nose_y_m = 0.3; },
         "mouth not crossed but"},
        {"level 4", docked, [](dock::run_result_t& x) { x.level = 4; }, "level 4 is not 1, 2 or 3"},
        {"method id past the table", docked, [](dock::run_result_t& x) { x.method_id = 100; },
         "method id 100 is not 1.."},
        {"method name", docked, [](dock::run_result_t& x) { x.method = "pgcc2"; }, "method name 'pgcc2'"},
        {"schema 4", docked, [](dock::run_result_t& x) { x.schema_version = 4; }, "schema_version 4 is not 3"},
        {"attempts 0", docked, [](dock::run_result_t& x) { x.attempts = 0; }, "attempts 0 is not 1..9"},
        {"attempts 10", docked, [](dock::run_result_t& x) { x.attempts = 10; }, "attempts 10 is not 1..9"},
        {"attempts without a supervisor", docked, [](dock::run_result_t& x) { x.attempts = 2; },
         "made 2 attempts, the manifest allows 1"},
        {"negative effort", docked, [](dock::run_result_t& x) { x.thruster_effort_ns = -1.0; },
         "negative thruster effort"},
        {"start moved", docked, [](dock::run_result_t& x) { x.start_x_m = -41.0; }, "not at the manifest's start"},
        {"trial beyond the request", docked, [](dock::run_result_t& x) { x.trial = 3; }, "is not part of this sweep"},
        {"current off the grid", docked, [](dock::run_result_t& x) { x.current_y_mps += 0.01; }, "not the grid's"},
        {"station estimate", docked, [](dock::run_result_t& x) { x.station_estimate = "gps"; },
         "station estimate 'gps'"},
        {"law settings", docked, [](dock::run_result_t& x) { x.law_settings = "pgcc.gain=2"; }, "has law settings"},
    };
    const std::string good = read_file(log);
    int n = 0;
    for (const auto& c : cases) {
        dock::run_result_t bad = results[c.event];
        c.change(bad);
        const std::string bytes = with_event(good, c.event, bad);
        write_file(log, bytes);
        sil::ResultsLogScan scan = sil::scan_results_file(log, &work, {});
        ck_assert_msg(scan.damaged.size() == 1 && scan.valid_events == 71, "%s: %zu damaged, %lld valid", c.what,
                      scan.damaged.size(), static_cast<long long>(scan.valid_events));
        ck_assert_msg(scan.damaged[0].reason.find(c.reason) != std::string::npos, "%s: reason '%s'", c.what,
                      scan.damaged[0].reason.c_str());
        ck_assert_int_eq(scan.damaged[0].offset, static_cast<int64_t>(event_offsets(bytes)[c.event]));
        sil::SweepSummary s = sil::run_sweep(r, quiet_options(dir, 1), fake_run);
        ck_assert_msg(s.resumed == 71 && s.executed == 1, "%s: resumed %zu executed %zu", c.what, s.resumed,
                      s.executed);
        ck_assert(read_file(log + ".damaged-" + std::to_string(++n)) == bytes);
        ck_assert(result_set(log) == expected_set(r));
        write_file(log, good);
    }
    // the same checks refuse the event when it is the first one: the log is not touched
    dock::run_result_t bad = results[0];
    bad.outcome = 99;
    const std::string bytes = with_event(good, 0, bad);
    write_file(log, bytes);
    std::string msg = mismatch(r, quiet_options(dir, 1));
    ck_assert_msg(msg.find("first event is not a valid result of this sweep (outcome code 99 is not 0..7 at byte 0)") !=
                      std::string::npos,
                  "%s", msg.c_str());
    ck_assert(read_file(log) == bytes);
}
END_TEST

// The reader contract on the shared fixtures (tests/data/contract/expected.json, also read by
// tests/python/test_logio.py): the same events accepted, the same damage found at the same bytes.
START_TEST(test_reader_contract_fixtures) {
    const std::string dir = std::string(LIBDOCK_TEST_DATA_DIR) + "/contract";
    const nlohmann::json cases = nlohmann::json::parse(read_file(dir + "/expected.json"));
    const sil::WorkList work(sil::parse_manifest(read_file(dir + "/manifest.json")));
    ck_assert_int_ge(cases.size(), 13);
    for (const auto& [name, want] : cases.items()) {
        std::vector<std::vector<int>> keys;
        const sil::ResultsLogScan scan = sil::scan_results_file(
            dir + "/" + name + ".events", &work, [&](const dock::run_result_t& r, std::size_t, int64_t, int64_t) {
                keys.push_back({r.level, r.method_id, r.current_index, r.trial});
            });
        if (!want["refused"].is_null()) {
            ck_assert_msg(!scan.first_event_valid && !scan.torn_only, "%s: not refused", name.c_str());
            ck_assert_msg(scan.first_event_problem.find(want["refused"].get<std::string>()) != std::string::npos,
                          "%s: %s", name.c_str(), scan.first_event_problem.c_str());
            continue;
        }
        ck_assert_msg(keys == want["accepted"].get<std::vector<std::vector<int>>>(), "%s: other events accepted",
                      name.c_str());
        ck_assert_msg(scan.torn_only == keys.empty(), "%s: torn_only %d", name.c_str(), scan.torn_only);
        ck_assert_msg(scan.damaged.size() == want["damaged"].size(), "%s: %zu damaged ranges", name.c_str(),
                      scan.damaged.size());
        for (std::size_t i = 0; i < scan.damaged.size(); ++i) {
            ck_assert_int_eq(scan.damaged[i].offset, want["damaged"][i][0].get<int64_t>());
            ck_assert_msg(scan.damaged[i].reason.find(want["damaged"][i][1].get<std::string>()) != std::string::npos,
                          "%s: reason '%s'", name.c_str(), scan.damaged[i].reason.c_str());
        }
    }
}
END_TEST

START_TEST(test_schema1_log_refused) {
    // results logs in the schema 1 and 2 layouts (tests/data/README.md) are refused by name and left
    // as they are
    for (const char* schema : {"1", "2"}) {
        TmpDir tmp;
        const std::string dir = tmp.sub("s");
        SweepRequest r = small_request();
        sil::run_sweep(r, quiet_options(dir), fake_run);
        const std::string old_log =
            read_file(std::string(LIBDOCK_TEST_DATA_DIR) + "/results-schema" + schema + ".events");
        ck_assert_int_gt(old_log.size(), 28);
        write_file(dir + "/results.lcmlog", old_log);
        std::string msg;
        try {
            sil::run_sweep(r, quiet_options(dir), fake_run);
        } catch (const std::runtime_error& e) {
            msg = e.what();
        }
        ck_assert_msg(msg.find(std::string("schema ") + schema + " results log") != std::string::npos, "message: %s",
                      msg.c_str());
        ck_assert_msg(msg.find("this build reads schema 3") != std::string::npos, "message: %s", msg.c_str());
        ck_assert(read_file(dir + "/results.lcmlog") == old_log);
    }
}
END_TEST

// The limits table (formats/run_result_limits.json) holds this program's caps: the run's own
// limits and the Level 1 start perturbation, the event size limits, the schema it reads.
START_TEST(test_limits_table_is_the_programs) {
    const sil::ResultLimits& lim = sil::result_limits();
    ck_assert_int_eq(lim.schema_version, sil::kRunResultSchemaVersion);
    // the older layouts' fingerprints: schema 2's is the first 8 bytes of tests/data/results-schema2.events'
    // payload (28-byte header, channel "RUN_RESULT"), written by the schema 2 build
    const std::string old2 = read_file(std::string(LIBDOCK_TEST_DATA_DIR) + "/results-schema2.events");
    ck_assert_int_gt(old2.size(), 28 + 10 + 8);
    std::uint64_t fp2 = 0;
    for (std::size_t i = 0; i < 8; ++i)
        fp2 = (fp2 << 8) | static_cast<unsigned char>(old2[28 + 10 + i]);
    ck_assert(lim.schema2_fingerprint == fp2);
    ck_assert(lim.schema1_fingerprint != lim.schema2_fingerprint);
    // the attempts rule: the table's copy of the go-around row's default is libdock's, its bound libdock's cap
    ck_assert_int_eq(lim.attempts_without_supervisor, 1);
    ck_assert_int_eq(lim.supervisor_default_attempts, sil::supervisor_plan({}).max_attempts);
    ck_assert_int_eq(lim.max_channel_bytes, 256);
    ck_assert_int_eq(lim.max_data_bytes, 1 << 20);
    ck_assert(lim.level1_start_m == sil::start_perturbation::kPositionM);
    ck_assert(lim.level1_heading_rad == sil::start_perturbation::kHeadingRad);
    ck_assert(lim.current_tolerance_mps == 1e-9);  // the grid's rounding (sweep_request.cpp)
    const nlohmann::json t = nlohmann::json::parse(libdock_formats::kRunResultLimits);
    std::map<std::string, nlohmann::json> rows;
    for (const auto& row : t["values"])
        for (const auto& f : row["fields"])
            rows[f.get<std::string>()] = row;
    ck_assert(rows["dock_speed_mps"]["max"].get<double>() == sil::run_caps::kMaxDockSpeedMps);
    ck_assert(rows["attempts"]["max"].get<int>() == DOCK_GO_AROUND_MAX_ATTEMPTS);
    ck_assert(rows["attempts"]["min"].get<int>() == 1);
    ck_assert(rows["thruster_effort_ns"]["min"].get<double>() == 0.0);
    ck_assert(rows["time_limit_s"]["max"].get<double>() == sil::run_caps::kMaxSimTimeS);
    ck_assert(rows["start_x_m"]["max"].get<double>() ==
              sil::run_caps::kMaxStartDistanceM + sil::start_perturbation::kPositionM);
    // the table is read, not copied: each row's bound decides, just beyond it and at it
    dock::run_result_t r = fake_run(sil::make_run_spec(small_request(), sil::WorkList(small_request()).at(0)));
    ck_assert_text(sil::check_result_fields(r), "");
    r.dock_speed_mps = std::nextafter(1.5, 2.0);
    ck_assert_text(sil::check_result_fields(r), "u_dock not in (0, 1.5] m/s");
    r.dock_speed_mps = 1.5;
    ck_assert_text(sil::check_result_fields(r), "");
    r.contact_steps = -1;
    ck_assert_text(sil::check_result_fields(r), "contact steps -1 is negative");
    r.contact_steps = 0;
    r.attempts = DOCK_GO_AROUND_MAX_ATTEMPTS;
    ck_assert_text(sil::check_result_fields(r), "");
    r.attempts = DOCK_GO_AROUND_MAX_ATTEMPTS + 1;
    ck_assert_text(sil::check_result_fields(r), "attempts 10 is not 1..9");
}
END_TEST

int main() {
    return run_suite("results_log", {
                                        {"torn_tail_mid_payload", test_torn_tail_mid_payload},
                                        {"torn_tail_mid_header", test_torn_tail_mid_header},
                                        {"clean_cut_between_events", test_clean_cut_between_events},
                                        {"corrupt_event_in_the_middle", test_corrupt_event_in_the_middle},
                                        {"out_of_range_fields", test_out_of_range_fields},
                                        {"reader_contract_fixtures", test_reader_contract_fixtures},
                                        {"schema1_log_refused", test_schema1_log_refused},
                                        {"limits_table_is_the_programs", test_limits_table_is_the_programs},
                                    });
}
