// Check suite of dock-sweep's reliability rules (issue "reliability, round 3"; docs/sweep.md), with
// the fake run function: the write rule at every output path the sweep writes (a link planted at
// each is never followed), the lock that holds when its file is deleted, a write error that leaves
// no torn event of the sweep's own, runs ended by a PIL link fault run again, the logs of finished
// runs on request, empty option values and --version. Each case failed before its fix.
#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "sil/run/outcome.hpp"
#include "sil/sweep/results_log.hpp"
#include "sil/sweep/sweep_dir.hpp"
#include "sil/sweep/sweep_engine.hpp"
#include "sil/sweep/sweep_manifest.hpp"
#include "sil/sweep/sweep_request.hpp"
#include "sweep_cli.hpp"
#include "sweep_fake_run.hpp"
#include "tmp_dir.hpp"

#include <check.h>  // last: it defines a macro named fail

namespace fs = std::filesystem;
using sil::RunKey;
using sil::SweepRequest;
using sweep_test::fake_run;

namespace {

using sil_test::TmpDir;

// 1 level x 2 methods x (2 x 2) grid x 2 trials = 16 runs, start -40 m.
SweepRequest small_request() {
    SweepRequest r;
    r.levels = {1};
    r.method_ids = {2, 5};
    r.currents_u_mps = {-0.1, 0.1};
    r.currents_v_mps = {-0.1, 0.1};
    r.trials = 2;
    r.start_x_m = -40.0;
    return r;
}
const std::vector<std::string> kRequest = {"--levels", "1", "--methods", "pgcc,touchdown", "--grid", "-0.1,0.1",
                                           "--trials", "2", "--start",   "-40,0,0",        "--quiet"};

sil::SweepOptions quiet_options(const std::string& dir, unsigned jobs = 2) {
    sil::SweepOptions o;
    o.out_dir = dir;
    o.jobs = jobs;
    return o;
}

std::string read_file(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

void write_file(const std::string& path, const std::string& bytes) { std::ofstream(path, std::ios::binary) << bytes; }

int run_cli(std::vector<std::string> args, const sil::RunFunction& run = fake_run) {
    std::vector<char*> argv;
    static std::string prog = "dock-sweep";
    argv.push_back(prog.data());
    for (std::string& a : args)
        argv.push_back(a.data());
    argv.push_back(nullptr);
    return sil::sweep_main(static_cast<int>(args.size() + 1), argv.data(), run);
}

std::vector<std::string> with(std::vector<std::string> a, const std::vector<std::string>& b) {
    a.insert(a.end(), b.begin(), b.end());
    return a;
}

// Identities of the events of a results log, in file order (read with the sweep's checking reader).
std::vector<RunKey> keys_of(const std::string& log, const sil::WorkList& work) {
    std::vector<RunKey> keys;
    const sil::ResultsLogScan scan =
        sil::scan_results_file(log, &work, [&](const dock::run_result_t& r, std::size_t, std::int64_t, std::int64_t) {
            keys.push_back(sil::key_of(r));
        });
    ck_assert_int_eq(scan.damaged.size(), 0);
    return keys;
}

// A victim: a file and a directory a planted link points at; they must stay as they are.
struct Victim {
    std::string file, dir;
    explicit Victim(const TmpDir& t) : file(t.sub("victim.bin")), dir(t.sub("victim-dir")) {
        write_file(file, "precious bytes");
        fs::create_directory(dir);
    }
    void check() const {
        ck_assert_str_eq(read_file(file).c_str(), "precious bytes");
        ck_assert(fs::is_empty(dir));
    }
};

}  // namespace

// ---- the write rule at every output path ------------------------------------------------------

START_TEST(test_links_at_the_directory_and_its_files_refused) {
    // DIR, DIR/manifest.json, DIR/results.lcmlog, DIR/.dock-sweep.lock and DIR/runs (with --log-run)
    // as links: exit 3, nothing behind the link touched
    TmpDir t;
    const Victim v(t);
    fs::create_directory_symlink(v.dir, t.sub("link-dir"));
    ck_assert_int_eq(run_cli(with({"--out", t.sub("link-dir")}, kRequest)), 3);
    ck_assert_int_eq(run_cli(with({"--out", t.sub("link-dir") + "/"}, kRequest)), 3);
    v.check();
    for (const char* name : {"manifest.json", "results.lcmlog", ".dock-sweep.lock"}) {
        const std::string dir = t.sub(std::string("d") + name);
        fs::create_directory(dir);
        fs::create_symlink(v.file, dir + "/" + name);
        ck_assert_msg(run_cli(with({"--out", dir}, kRequest)) == 3, "%s", name);
        ck_assert(fs::is_symlink(dir + "/" + name));
        v.check();
    }
    const std::string d = t.sub("runs-link");
    fs::create_directory(d);
    fs::create_directory_symlink(v.dir, d + "/runs");
    ck_assert_int_eq(run_cli(with({"--out", d, "--log-run", "1:pgcc:0:0"}, kRequest)), 3);
    ck_assert_int_eq(run_cli(with({"--out", d, "--log-failures"}, kRequest)), 3);
    v.check();
    ck_assert(!fs::exists(d + "/results.lcmlog") || fs::file_size(d + "/results.lcmlog") == 0);
}
END_TEST

START_TEST(test_link_at_a_run_log_refused_before_any_run) {
    TmpDir t;
    const Victim v(t);
    const std::string d = t.sub("s");
    fs::create_directories(d + "/runs");
    fs::create_symlink(v.file, d + "/runs/L1_pgcc_c0_t0.lcmlog");
    std::atomic<int> runs{0};
    const auto counting = [&](const sil::RunSpec& s) {
        ++runs;
        return fake_run(s);
    };
    ck_assert_int_eq(run_cli(with({"--out", d, "--log-run", "1:pgcc:0:0"}, kRequest), counting), 3);
    ck_assert_int_eq(runs.load(), 0);
    v.check();
}
END_TEST

START_TEST(test_links_at_fresh_names_are_skipped_not_followed) {
    // the names the sweep makes anew (a manifest's temporary, results.lcmlog.damaged-<n>,
    // *.old-<n>, a run log's .old-<n>) planted as links: each is passed over for the next free n
    TmpDir t;
    const Victim v(t);
    const std::string d = t.sub("s");
    fs::create_directories(d);
    fs::create_symlink(v.file, d + "/.manifest.json.tmp-1");
    ck_assert_int_eq(run_cli(with({"--out", d}, kRequest)), 0);
    v.check();
    // a torn tail copied aside: damaged-1 is a link, the copy goes to damaged-2
    const std::string log = d + "/results.lcmlog";
    write_file(log, read_file(log) + std::string("\xED\xA1\xDA\x01\x00\x00", 6));
    fs::create_symlink(v.file, log + ".damaged-1");
    ck_assert_int_eq(run_cli(with({"--out", d}, kRequest)), 0);
    ck_assert(read_file(log + ".damaged-2") == std::string("\xED\xA1\xDA\x01\x00\x00", 6));
    v.check();
    // --force-new: the old files move past planted links
    fs::create_symlink(v.file, d + "/manifest.json.old-1");
    fs::create_symlink(v.file, log + ".old-1");
    ck_assert_int_eq(run_cli(with({"--out", d, "--force-new"}, kRequest)), 0);
    ck_assert(fs::is_regular_file(d + "/manifest.json.old-2") && fs::is_regular_file(log + ".old-2"));
    v.check();
    // a run's earlier log moves past a planted .old-1
    ck_assert_int_eq(run_cli(with({"--out", d, "--log-run", "1:pgcc:0:0"}, kRequest)), 0);
    const std::string runlog = d + "/runs/L1_pgcc_c0_t0.lcmlog";
    ck_assert(fs::is_regular_file(runlog));
    fs::create_symlink(v.file, runlog + ".old-1");
    ck_assert_int_eq(run_cli(with({"--out", d, "--log-run", "1:pgcc:0:0"}, kRequest)), 0);
    ck_assert(fs::is_regular_file(runlog + ".old-2") && fs::is_regular_file(runlog));
    v.check();
}
END_TEST

// ---- the lock ---------------------------------------------------------------------------------

START_TEST(test_lock_holds_when_its_file_is_deleted) {
    // Deleting .dock-sweep.lock while a sweep ran let a second dock-sweep in (7 duplicate events in
    // a 9-run sweep): the directory itself is locked now.
    TmpDir t;
    const std::string d = t.sub("s");
    const SweepRequest r = small_request();
    const sil::WorkList work(r);
    {
        sil::SweepDirectory first(d, work, false, nullptr);
        ck_assert_int_eq(::unlink((d + "/.dock-sweep.lock").c_str()), 0);
        bool refused = false;
        try {
            sil::SweepDirectory second(d, work, false, nullptr);
        } catch (const std::runtime_error& e) {
            refused =
                std::string(e.what()).find("another dock-sweep is working in this directory") != std::string::npos;
        }
        ck_assert(refused);
    }
    // the same through two whole sweeps: the second, started while the first runs, is refused and
    // the log holds each run once
    std::atomic<int> second_exit{-1};
    std::atomic<bool> tried{false};
    const auto nested = [&](const sil::RunSpec& s) {
        if (!tried.exchange(true)) {
            ::unlink((d + "/.dock-sweep.lock").c_str());
            second_exit = run_cli(with({"--out", d}, kRequest));
        }
        return fake_run(s);
    };
    fs::remove_all(d);
    ck_assert_int_eq(run_cli(with({"--out", d, "--jobs", "1"}, kRequest), nested), 0);
    ck_assert_int_eq(second_exit.load(), 3);
    const std::vector<RunKey> keys = keys_of(d + "/results.lcmlog", work);
    ck_assert_int_eq(keys.size(), 16);
    ck_assert_int_eq(std::set<RunKey>(keys.begin(), keys.end()).size(), 16);
}
END_TEST

// ---- a write error: no torn event of the sweep's own --------------------------------------------

START_TEST(test_write_error_cuts_its_own_torn_event) {
    // EFBIG half-way through a batch left the sweep's own torn event at the end of the log (cut
    // only by the next resume); now the batch's bytes are cut at once.
    TmpDir t;
    const std::string d = t.sub("s");
    const SweepRequest r = small_request();
    const sil::WorkList work(r);
    sil::SweepDirectory dir(d, work, false, nullptr);
    const std::vector<std::size_t> todo = dir.missing();
    dir.append({fake_run(sil::make_run_spec(r, work.at(todo[0])))});
    const std::string log = dir.results_path();
    const auto before = fs::file_size(log);
    // room for 1.5 events more: the second event of the next batch of two is torn by EFBIG
    signal(SIGXFSZ, SIG_IGN);
    const rlim_t limit = static_cast<rlim_t>(before + before / 2 * 3);  // one event is `before` bytes
    struct rlimit rl {
        limit, RLIM_INFINITY
    };
    ck_assert_int_eq(setrlimit(RLIMIT_FSIZE, &rl), 0);
    bool threw = false;
    std::string msg;
    try {
        dir.append(
            {fake_run(sil::make_run_spec(r, work.at(todo[1]))), fake_run(sil::make_run_spec(r, work.at(todo[2])))});
    } catch (const std::runtime_error& e) {
        threw = true;
        msg = e.what();
    }
    rl.rlim_cur = RLIM_INFINITY;
    setrlimit(RLIMIT_FSIZE, &rl);
    ck_assert(threw);
    ck_assert_msg(msg.find("File too large") != std::string::npos && msg.find("were cut") != std::string::npos, "%s",
                  msg.c_str());
    ck_assert_int_eq(fs::file_size(log), before);  // the log ends at its last whole event
    ck_assert(!dir.done(todo[1]) && !dir.done(todo[2]));
    // the writer goes on where it was: the next append numbers its event 1
    dir.append({fake_run(sil::make_run_spec(r, work.at(todo[1])))});
    const std::vector<RunKey> keys = keys_of(log, work);
    ck_assert_int_eq(keys.size(), 2);
    const std::string bytes = read_file(log);
    ck_assert_int_eq(static_cast<unsigned char>(bytes[before + 11]), 1);  // event number 1 (big-endian int64)
}
END_TEST

// ---- a PIL link fault is not the law's outcome --------------------------------------------------

START_TEST(test_link_fault_is_written_and_run_again) {
    // A run ended by a link fault: written as link_fault (outcome 7), the sweep stops (exit 1);
    // the next run of the same command runs it again, the earlier event is not a duplicate.
    TmpDir t;
    const std::string d = t.sub("s");
    const RunKey faulty{1, 5, 3, 1};
    const auto flaky = [&](const sil::RunSpec& s) {
        dock::run_result_t r = fake_run(s);
        if (sil::key_of(r) == faulty) {
            r.outcome = static_cast<int8_t>(sil::Outcome::LinkFault);
            r.outcome_name = sil::outcome_name(sil::Outcome::LinkFault);
        }
        return r;
    };
    ck_assert_int_eq(run_cli(with({"--out", d, "--jobs", "1"}, kRequest), flaky), 1);
    const sil::WorkList work(small_request());
    std::vector<RunKey> keys = keys_of(d + "/results.lcmlog", work);
    ck_assert(std::find(keys.begin(), keys.end(), faulty) != keys.end());
    std::atomic<int> runs{0};
    RunKey rerun{};
    const auto counting = [&](const sil::RunSpec& s) {
        ++runs;
        rerun = RunKey{s.level, s.method_id, s.current_index, s.trial};
        return fake_run(s);
    };
    ck_assert_int_eq(run_cli(with({"--out", d, "--jobs", "1"}, kRequest), counting), 0);
    const std::size_t written = keys.size();
    keys = keys_of(d + "/results.lcmlog", work);
    ck_assert_int_eq(keys.size(), written + static_cast<std::size_t>(runs.load()));
    ck_assert_int_eq(std::count(keys.begin(), keys.end(), faulty), 2);  // the link_fault event and its run again
    ck_assert_int_eq(std::set<RunKey>(keys.begin(), keys.end()).size(), 16);
    // a finished directory: nothing runs, the link_fault event is not counted as a duplicate
    runs = 0;
    ck_assert_int_eq(run_cli(with({"--out", d}, kRequest), counting), 0);
    ck_assert_int_eq(runs.load(), 0);
    sil::SweepDirectory dir(d, work, false, nullptr);
    ck_assert_int_eq(dir.state().duplicates, 0);
    ck_assert_int_eq(dir.state().link_faults, 1);
    ck_assert_int_eq(dir.state().resumed, 16);
}
END_TEST

// ---- the logs of finished runs ----------------------------------------------------------------

START_TEST(test_logs_of_finished_runs_on_request) {
    // --log-run and --log-failures on a finished sweep wrote nothing and exited 0; now the runs are
    // run again for their logs and the results log is left as it is.
    TmpDir t;
    const std::string d = t.sub("s");
    ck_assert_int_eq(run_cli(with({"--out", d}, kRequest)), 0);
    const std::string log = read_file(d + "/results.lcmlog");
    ck_assert_int_eq(run_cli(with({"--out", d, "--log-run", "1:touchdown:2:1"}, kRequest)), 0);
    ck_assert(fs::is_regular_file(d + "/runs/L1_touchdown_c2_t1.lcmlog"));
    ck_assert(read_file(d + "/results.lcmlog") == log);
    // --log-failures: a log for every failed run, none for a docked one
    ck_assert_int_eq(run_cli(with({"--out", d, "--log-failures"}, kRequest)), 0);
    const SweepRequest r = small_request();
    const sil::WorkList work(r);
    std::size_t failed = 0;
    for (std::size_t n = 0; n < work.size(); ++n) {
        const sil::WorkItem w = work.at(n);
        const bool fails = fake_run(sil::make_run_spec(r, w)).outcome != 0;
        failed += fails ? 1 : 0;
        if (!(w.key == RunKey{1, 5, 2, 1})) {
            ck_assert_msg(fs::exists(sil::run_log_path(d, w.key)) == fails, "%s", sil::to_string(w.key).c_str());
        }
    }
    ck_assert_int_gt(failed, 0);
    ck_assert(read_file(d + "/results.lcmlog") == log);
    // again: the failures' logs exist, nothing runs
    std::atomic<int> runs{0};
    const auto counting = [&](const sil::RunSpec& s) {
        ++runs;
        return fake_run(s);
    };
    ck_assert_int_eq(run_cli(with({"--out", d, "--log-failures"}, kRequest), counting), 0);
    ck_assert_int_eq(runs.load(), 0);
}
END_TEST

// ---- option values ------------------------------------------------------------------------------

START_TEST(test_empty_values_and_version) {
    // --levels "" (and the others) ran the full default; --version said "--out is required"
    TmpDir t;
    for (const char* opt : {"--levels", "--methods", "--grid", "--grid-u", "--grid-v", "--start"}) {
        const std::string d = t.sub(std::string("e") + opt);
        ck_assert_msg(run_cli({"--out", d, "--trials", "1", opt, ""}) == 2, "%s", opt);
        ck_assert_msg(run_cli({"--out", d, "--trials", "1", opt, " "}) == 2, "%s", opt);
        ck_assert_msg(!fs::exists(d), "%s: the directory was made", opt);
        bool refused = false;
        try {
            sil::parse_sweep_line({"--out", d, "--trials", "1", opt, ""});
        } catch (const std::invalid_argument& e) {
            refused =
                std::string(e.what()) == std::string(opt) + ": an empty value (leave the option out for its default)";
        }
        ck_assert_msg(refused, "%s: parse_sweep_line", opt);
    }
    ck_assert_int_eq(run_cli({"--version"}), 0);
}
END_TEST

// ---- the PIL firmware's identity in the manifest ----------------------------------------------

START_TEST(test_pil_firmware_identity_in_the_manifest) {
    // the firmware was not part of the request: a PIL sweep run with a wrong image and resumed with
    // the right one ran nothing ("1 of 1 finished")
    SweepRequest a = small_request();
    a.guidance = "pil";
    a.pil_firmware_sha256 = std::string(64, 'a');
    SweepRequest b = a;
    b.pil_firmware_sha256 = std::string(64, 'b');
    const std::string m = sil::manifest_json(a);
    ck_assert(m.find("\"pil_firmware_sha256\": \"" + std::string(64, 'a') + "\"") != std::string::npos);
    const SweepRequest back = sil::parse_manifest(m);
    ck_assert_str_eq(back.pil_firmware_sha256.c_str(), a.pil_firmware_sha256.c_str());
    const std::vector<std::string> diff = sil::request_differences(back, b);
    ck_assert_int_eq(diff.size(), 1);
    const std::string want =
        "PIL firmware (SHA-256): manifest " + std::string(64, 'a') + ", request " + std::string(64, 'b');
    ck_assert_str_eq(diff[0].c_str(), want.c_str());
    // a host sweep's manifest has no such key (its bytes are as before)
    ck_assert(sil::manifest_json(small_request()).find("pil_firmware_sha256") == std::string::npos);
    // a PIL manifest without it matches no request; a malformed one is refused
    SweepRequest none = a;
    none.pil_firmware_sha256.clear();
    ck_assert_int_eq(sil::request_differences(none, a).size(), 1);
    std::string bad = m;
    bad.replace(bad.find(std::string(64, 'a')), 64, "xyz");
    bool refused = false;
    try {
        sil::parse_manifest(bad);
    } catch (const std::invalid_argument& e) {
        refused = std::string(e.what()).find("pil_firmware_sha256") != std::string::npos;
    }
    ck_assert(refused);
}
END_TEST

int main() {
    Suite* s = suite_create("sweep_rules");
    const struct {
        const char* name;
        const TTest* test;
    } cases[] = {
        {"links_at_the_directory_and_its_files_refused", test_links_at_the_directory_and_its_files_refused},
        {"link_at_a_run_log_refused_before_any_run", test_link_at_a_run_log_refused_before_any_run},
        {"links_at_fresh_names_are_skipped_not_followed", test_links_at_fresh_names_are_skipped_not_followed},
        {"lock_holds_when_its_file_is_deleted", test_lock_holds_when_its_file_is_deleted},
        {"write_error_cuts_its_own_torn_event", test_write_error_cuts_its_own_torn_event},
        {"link_fault_is_written_and_run_again", test_link_fault_is_written_and_run_again},
        {"logs_of_finished_runs_on_request", test_logs_of_finished_runs_on_request},
        {"empty_values_and_version", test_empty_values_and_version},
        {"pil_firmware_identity_in_the_manifest", test_pil_firmware_identity_in_the_manifest},
    };
    for (const auto& c : cases) {
        TCase* tc = tcase_create(c.name);
        tcase_set_timeout(tc, 120);
        tcase_add_test(tc, c.test);
        suite_add_tcase(s, tc);
    }
    SRunner* sr = srunner_create(s);
    srunner_run_all(sr, CK_NORMAL);
    const int failed = srunner_ntests_failed(sr);
    srunner_free(sr);
    return failed == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
