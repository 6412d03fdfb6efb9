// Check suite of the engine (sil/sweep/sweep_engine.cpp): a full sweep checked against runs
// computed without it, re-runs, 1 vs 4 jobs, stop and resume, run errors, worker set-up errors,
// progress and messages, per-run logs.
// Runs use the deterministic fake of sweep_fake_run.hpp; shared fixtures: sweep_fixtures.hpp.

#include <atomic>
#include <mutex>
#include <set>
#include <sstream>

#include "sil/sweep/results_log.hpp"
#include "sil/sweep/sweep_manifest.hpp"

#include "sweep_fixtures.hpp"  // last: it includes check.h

using namespace sweep_test;

// ---- the engine and the results log ---------------------------------------------------------

START_TEST(test_full_sweep_and_rerun) {
    TmpDir tmp;
    const std::string dir = tmp.sub("a");
    SweepRequest r = small_request();
    std::atomic<int> calls{0};
    auto counting = [&](const sil::RunSpec& s) {
        ++calls;
        return fake_run(s);
    };
    sil::SweepSummary s = sil::run_sweep(r, quiet_options(dir), counting);
    ck_assert_int_eq(s.total, 72);
    ck_assert_int_eq(s.executed, 72);
    ck_assert_int_eq(s.resumed, 0);
    ck_assert_int_eq(s.remaining, 0);
    ck_assert(s.error.empty());
    ck_assert_int_eq(calls.load(), 72);
    std::size_t n_outcomes = 0;
    for (const auto& kv : s.outcomes)
        n_outcomes += kv.second;
    ck_assert_int_eq(n_outcomes, 72);
    ck_assert(result_set(dir + "/results.lcmlog") == expected_set(r));
    ck_assert(sil::parse_manifest(read_file(dir + "/manifest.json")).trials == 3);

    // event numbers and timestamps are the completion sequence 0, 1, 2, ... on RUN_RESULT
    std::vector<LogEvent> ev = read_with_lcm(dir + "/results.lcmlog");
    ck_assert_int_eq(ev.size(), 72);
    for (std::size_t i = 0; i < ev.size(); ++i) {
        ck_assert_int_eq(ev[i].eventnum, static_cast<int64_t>(i));
        ck_assert_int_eq(ev[i].timestamp, static_cast<int64_t>(i));
        ck_assert_str_eq(ev[i].channel.c_str(), "RUN_RESULT");
    }
    // the engine's own reader agrees with LCM's
    const sil::WorkList work(r);
    sil::ResultsLogScan scan = sil::scan_results_file(dir + "/results.lcmlog", &work, {});
    ck_assert(scan.damaged.empty());
    ck_assert(scan.first_event_valid);
    ck_assert_int_eq(scan.valid_events, 72);

    // re-running the same request runs nothing and leaves the log byte for byte as it was
    const std::string before = read_file(dir + "/results.lcmlog");
    calls = 0;
    s = sil::run_sweep(r, quiet_options(dir), counting);
    ck_assert_int_eq(s.resumed, 72);
    ck_assert_int_eq(s.executed, 0);
    ck_assert_int_eq(s.remaining, 0);
    ck_assert_int_eq(calls.load(), 0);
    ck_assert(read_file(dir + "/results.lcmlog") == before);
}
END_TEST

START_TEST(test_jobs_give_same_results) {
    TmpDir tmp;
    SweepRequest r = small_request();
    std::atomic<int> inits{0}, cleanups{0};
    sil::SweepOptions o1 = quiet_options(tmp.sub("one"), 1);
    sil::SweepOptions o4 = quiet_options(tmp.sub("four"), 4);
    o4.thread_init = [&] { ++inits; };
    o4.thread_cleanup = [&] { ++cleanups; };
    sil::run_sweep(r, o1, fake_run);
    sil::run_sweep(r, o4, fake_run);
    ck_assert_int_eq(inits.load(), 4);  // every worker thread calls the per-thread hooks once
    ck_assert_int_eq(cleanups.load(), 4);
    ck_assert(result_set(tmp.sub("one") + "/results.lcmlog") == result_set(tmp.sub("four") + "/results.lcmlog"));
}
END_TEST

START_TEST(test_stop_and_resume) {
    TmpDir tmp;
    SweepRequest r = small_request();
    std::atomic<bool> stop{false};
    std::atomic<int> calls{0};
    std::mutex mu;
    std::set<RunKey> seen;
    auto stopping = [&](const sil::RunSpec& s) {
        if (++calls == 20) stop = true;  // ask to stop after the 20th run has started
        std::lock_guard<std::mutex> g(mu);
        seen.insert(RunKey{s.level, s.method_id, s.current_index, s.trial});
        return fake_run(s);
    };
    sil::SweepOptions o = quiet_options(tmp.sub("resumed"), 2);
    o.stop = &stop;
    sil::SweepSummary s = sil::run_sweep(r, o, stopping);
    ck_assert(s.stopped);
    ck_assert_int_ge(s.executed, 20);  // runs already started finish and are written
    ck_assert_int_le(s.executed, 21);
    ck_assert_int_eq(s.remaining, 72 - s.executed);
    const std::size_t first = s.executed;

    // resume: only the missing runs are executed
    std::set<RunKey> first_keys = seen;
    seen.clear();
    calls = 0;
    stop = false;
    o.stop = nullptr;
    s = sil::run_sweep(r, o, stopping);
    ck_assert_int_eq(s.resumed, first);
    ck_assert_int_eq(s.executed, 72 - first);
    ck_assert_int_eq(s.remaining, 0);
    for (const RunKey& k : seen)
        ck_assert_msg(first_keys.count(k) == 0, "run %s ran twice", sil::to_string(k).c_str());
    ck_assert_int_eq(first_keys.size() + seen.size(), 72);

    sil::run_sweep(r, quiet_options(tmp.sub("straight"), 2), fake_run);
    ck_assert(result_set(tmp.sub("resumed") + "/results.lcmlog") ==
              result_set(tmp.sub("straight") + "/results.lcmlog"));
    // event numbers continue across the resume
    std::vector<LogEvent> ev = read_with_lcm(tmp.sub("resumed") + "/results.lcmlog");
    for (std::size_t i = 0; i < ev.size(); ++i)
        ck_assert_int_eq(ev[i].eventnum, static_cast<int64_t>(i));
}
END_TEST

START_TEST(test_run_error_stops_and_resumes) {
    TmpDir tmp;
    const std::string dir = tmp.sub("s");
    SweepRequest r = small_request();
    auto failing = [](const sil::RunSpec& s) {
        if (s.level == 1 && s.method_id == 5 && s.current_index == 2 && s.trial == 1) {
            throw std::runtime_error("plant blew up");
        }
        return fake_run(s);
    };
    sil::SweepSummary s = sil::run_sweep(r, quiet_options(dir, 1), failing);
    ck_assert_str_eq(s.error.c_str(), "run 1:touchdown:2:1: plant blew up");
    ck_assert_int_gt(s.remaining, 0);
    ck_assert_int_eq(s.executed + s.remaining, 72);
    // the finished runs were kept; a run with a working function completes the sweep
    s = sil::run_sweep(r, quiet_options(dir, 2), fake_run);
    ck_assert(s.error.empty());
    ck_assert_int_eq(s.remaining, 0);
    ck_assert(result_set(dir + "/results.lcmlog") == expected_set(r));

    // a run function that answers with the wrong identity is refused
    auto wrong = [](const sil::RunSpec& s) {
        sil::RunSpec t = s;
        t.trial = s.trial + 100;
        return fake_run(t);
    };
    s = sil::run_sweep(r, quiet_options(tmp.sub("w"), 1), wrong);
    ck_assert_msg(s.error.find("bad result: run 3:pgcc:0:100 is not part of this sweep") != std::string::npos, "%s",
                  s.error.c_str());
    ck_assert_int_eq(s.executed, 0);
    auto wrong_current = [](const sil::RunSpec& s) {
        sil::RunSpec t = s;
        t.current_y_mps = s.current_y_mps + 0.05;
        return fake_run(t);
    };
    s = sil::run_sweep(r, quiet_options(tmp.sub("c"), 1), wrong_current);
    ck_assert_msg(s.error.find("not the grid's") != std::string::npos, "%s", s.error.c_str());
    ck_assert_int_eq(s.executed, 0);
}
END_TEST

START_TEST(test_thread_init_failure) {
    TmpDir tmp;
    sil::SweepOptions o = quiet_options(tmp.sub("s"), 2);
    o.thread_init = [] { throw std::runtime_error("no ODE"); };
    sil::SweepSummary s = sil::run_sweep(small_request(), o, fake_run);
    ck_assert_str_eq(s.error.c_str(), "worker set-up: no ODE");
    ck_assert_int_eq(s.executed, 0);
    ck_assert_int_eq(s.remaining, 72);
}
END_TEST

START_TEST(test_progress_and_messages) {
    TmpDir tmp;
    const std::string dir = tmp.sub("s");
    std::ostringstream log;
    sil::SweepOptions o = quiet_options(dir, 2);
    o.log = &log;
    o.progress_line = true;
    o.progress_tty = false;  // a line per 10 s and a final one
    sil::run_sweep(small_request(), o, fake_run);
    ck_assert_msg(log.str().find("dock-sweep: 72/72 runs (100.0%), ") != std::string::npos, "%s", log.str().c_str());
    ck_assert_msg(log.str().find("ETA 0s\n") != std::string::npos, "%s", log.str().c_str());
    // a resume announces what it skips; a torn tail is reported with its byte offset
    std::string bytes = read_file(dir + "/results.lcmlog");
    write_file(dir + "/results.lcmlog", bytes.substr(0, bytes.size() - 5));
    std::ostringstream log2;
    o.log = &log2;
    o.progress_line = false;
    sil::run_sweep(small_request(), o, fake_run);
    const std::string m = log2.str();
    ck_assert_msg(
        m.find("torn event (") != std::string::npos && m.find("kept 71 events; copied the ") != std::string::npos &&
            m.find(" damaged bytes to " + dir + "/results.lcmlog.damaged-1 and cut the file to ") != std::string::npos,
        "%s", m.c_str());
    ck_assert_msg(m.find("71 of 72 runs already finished, 1 to run") != std::string::npos, "%s", m.c_str());
    ck_assert_msg(m.find("runs/s") == std::string::npos, "progress line printed although off: %s", m.c_str());
}
END_TEST

START_TEST(test_per_run_logs) {
    TmpDir tmp;
    const std::string dir = tmp.sub("s");
    SweepRequest r = small_request();
    sil::SweepOptions o = quiet_options(dir);
    o.log_failures = true;
    o.log_runs = {RunKey{3, 2, 5, 2}};
    std::atomic<int> calls{0};
    auto counting = [&](const sil::RunSpec& s) {
        ++calls;
        return fake_run(s);
    };
    sil::SweepSummary s = sil::run_sweep(r, o, counting);
    ck_assert_int_eq(s.remaining, 0);
    // expected logs: every non-docked run, plus 3:pgcc:5:2
    std::set<std::string> want;
    const sil::WorkList list(r);
    for (std::size_t n = 0; n < list.size(); ++n) {
        const sil::WorkItem w = list.at(n);
        dock::run_result_t res = fake_run(sil::make_run_spec(r, w));
        if (res.outcome != 0 || w.key == RunKey{3, 2, 5, 2}) want.insert(sil::run_log_path(dir, w.key));
    }
    std::set<std::string> got;
    for (const auto& e : fs::directory_iterator(dir + "/runs"))
        got.insert(e.path().string());
    ck_assert(got == want);
    ck_assert(sil::run_log_path(dir, RunKey{3, 2, 5, 2}) == dir + "/runs/L3_pgcc_c5_t2.lcmlog");
    // each failure ran twice (once more with its log), except the explicitly logged run
    std::size_t failures = 0;
    for (const auto& kv : s.outcomes)
        failures += kv.first != 0 ? kv.second : 0;
    bool logged_run_failed =
        fake_run(sil::make_run_spec(r, sil::WorkItem{RunKey{3, 2, 5, 2}, r.currents_u_mps[1], r.currents_v_mps[2]}))
            .outcome != 0;
    ck_assert_int_eq(calls.load(), static_cast<int>(72 + failures - (logged_run_failed ? 1 : 0)));
    ck_assert_int_gt(failures, 0);  // the fake's ~40% failure rate: the option was exercised
    // the per-run log holds the run's result
    std::vector<LogEvent> ev = read_with_lcm(sil::run_log_path(dir, RunKey{3, 2, 5, 2}));
    ck_assert_int_eq(ev.size(), 1);
    ck_assert(sil::key_of(ev[0].result) == (RunKey{3, 2, 5, 2}));

    // a --log-run outside the request is refused
    sil::SweepOptions bad = quiet_options(tmp.sub("b"));
    bad.log_runs = {RunKey{2, 2, 0, 0}};
    bool threw = false;
    try {
        sil::run_sweep(r, bad, fake_run);
    } catch (const std::invalid_argument&) {
        threw = true;
    }
    ck_assert(threw);
}
END_TEST

int main() {
    return run_suite("sweep_engine", {
                                         {"full_sweep_and_rerun", test_full_sweep_and_rerun},
                                         {"jobs_give_same_results", test_jobs_give_same_results},
                                         {"stop_and_resume", test_stop_and_resume},
                                         {"run_error_stops_and_resumes", test_run_error_stops_and_resumes},
                                         {"thread_init_failure", test_thread_init_failure},
                                         {"progress_and_messages", test_progress_and_messages},
                                         {"per_run_logs", test_per_run_logs},
                                     });
}
