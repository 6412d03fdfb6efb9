// Check suite of dock-sweep's command line (sil/apps/sweep_cli.cpp, sil::sweep_main): usage
// errors (exit 2) before anything is created, a sweep, its resume, a mismatch (exit 3),
// --force-new, a run error (exit 1).
// Runs use the deterministic fake of sweep_fake_run.hpp; shared fixtures: sweep_fixtures.hpp.

#include "sweep_fixtures.hpp"  // last: it includes check.h

using namespace sweep_test;

// ---- the command line -----------------------------------------------------------------------

START_TEST(test_cli_errors) {
    TmpDir tmp;
    const std::string dir = tmp.sub("cli");
    ck_assert_int_eq(run_cli({"--help"}), 0);
    ck_assert_int_eq(run_cli({"--trials", "1"}), 2);                           // no --out
    ck_assert_int_eq(run_cli({"--out", dir}), 2);                              // no trials / --full
    ck_assert_int_eq(run_cli({"--out", dir, "--trials", "1", "--bogus"}), 2);  // unknown option
    ck_assert_int_eq(run_cli({"--out", dir, "--full", "--trials", "2"}), 2);   // --full fixes trials
    ck_assert_int_eq(run_cli({"--out", dir, "--trials", "0"}), 2);
    ck_assert_int_eq(run_cli({"--out", dir, "--trials", "two"}), 2);
    ck_assert_int_eq(run_cli({"--out", dir, "--trials", "1", "--levels", "1,4"}), 2);
    ck_assert_int_eq(run_cli({"--out", dir, "--trials", "1", "--methods", "pgcc,nope"}), 2);
    ck_assert_int_eq(run_cli({"--out", dir, "--trials", "1", "--grid", "0:1:0.3"}), 2);
    ck_assert_int_eq(run_cli({"--out", dir, "--trials", "1", "--start", "-40,0"}), 2);
    ck_assert_int_eq(run_cli({"--out", dir, "--trials", "1", "--start", "-40,0,200"}), 2);
    ck_assert_int_eq(run_cli({"--out", dir, "--trials", "1", "--jobs", "0"}), 2);
    ck_assert_int_eq(run_cli({"--out", dir, "--trials", "1", "--log-run", "1:pgcc:0"}), 2);
    ck_assert_int_eq(run_cli({"--out", dir, "--trials", "1", "--log-failures=maybe"}), 2);
    ck_assert_int_eq(run_cli({"--out", dir, "--trials"}), 2);                               // missing value
    ck_assert_int_eq(run_cli({"--out", dir, "--trials", "1", "--workers", "threads"}), 2);  // the option is gone
    ck_assert_int_eq(run_cli({"--out", dir, "--trials", "1", "--set", "pgcc"}), 2);
    ck_assert_int_eq(run_cli({"--out", dir, "--trials", "1", "--set", "pgcc.nope=1"}), 2);
    ck_assert_int_eq(run_cli({"--out", dir, "--trials", "1", "--set", "pure-pursuit.lookahead_m=-1"}), 2);
    ck_assert_int_eq(
        run_cli({"--out", dir, "--trials", "1", "--methods", "pgcc", "--set", "pure-pursuit.lookahead_m=8"}), 2);
    ck_assert_int_eq(run_cli({"--out", dir, "--trials", "1", "--station-estimate", "gps"}), 2);
    ck_assert_int_eq(run_cli({"--out", dir, "--trials", "1", "--set", "usbl.phase_sigma_rad=-1"}), 2);
    ck_assert_int_eq(run_cli({"--out", dir, "--trials", "1", "--set", "usbl.model=3"}), 2);
    ck_assert_int_eq(run_cli({"--out", dir, "--trials", "1", "--set", "navigation.nope=1"}), 2);
    ck_assert_int_eq(run_cli({"--out", dir, "--trials", "1", "--set", "usbl.min_range_m=2000"}), 2);
    ck_assert_int_eq(run_cli({"--out", dir, "--full", "--station-estimate", "filtered"}), 2);
    // Defect 8: a request over the run-count cap is a usage error before anything is allocated
    ck_assert_int_eq(run_cli({"--out", dir, "--trials", "1000000"}), 2);
    ck_assert_int_eq(run_cli({"--out", dir, "--trials", "100000"}), 2);
    // Defect 5: an impossible start is refused before the directory exists
    ck_assert_int_eq(run_cli({"--out", dir, "--trials", "1", "--start", "-1e6,0,0"}), 2);
    ck_assert_int_eq(run_cli({"--out", dir, "--trials", "1", "--start", "0,0,0"}), 2);
    ck_assert(!fs::exists(dir));  // nothing was created by a refused command
    // ... so the corrected command starts the sweep
    ck_assert_int_eq(run_cli({"--out", dir, "--trials", "1", "--levels", "1", "--methods", "pgcc", "--grid", "0",
                              "--start", "-40,0,0", "--quiet"}),
                     0);
}
END_TEST

START_TEST(test_cli_sweep_resume_mismatch) {
    TmpDir tmp;
    const std::string dir = tmp.sub("cli");
    std::vector<std::string> cmd = {"--out",      dir,
                                    "--levels",   "2",
                                    "--methods",  "pure-pursuit,sideslip",
                                    "--grid",     "-0.1:0.1:0.1",
                                    "--trials=2", "--start",
                                    "-40,0,0",    "--jobs",
                                    "2",          "--quiet"};
    ck_assert_int_eq(run_cli(cmd), 0);
    SweepRequest r;
    r.levels = {2};
    r.method_ids = {1, 6};
    r.currents_u_mps = r.currents_v_mps = {-0.1, 0.0, 0.1};
    r.trials = 2;
    r.start_x_m = -40.0;
    ck_assert(result_set(dir + "/results.lcmlog") == expected_set(r));  // 1 * 2 * 9 * 2 = 36 runs
    ck_assert_int_eq(result_set(dir + "/results.lcmlog").size(), 36);
    ck_assert_int_eq(run_cli(cmd), 0);  // resume of a finished sweep: nothing to do
    ck_assert_int_eq(result_set(dir + "/results.lcmlog").size(), 36);
    std::vector<std::string> other = cmd;
    other[8] = "--trials=3";
    ck_assert_int_eq(run_cli(other), 3);  // manifest mismatch
    other.push_back("--force-new");
    ck_assert_int_eq(run_cli(other), 0);
    ck_assert_int_eq(result_set(dir + "/results.lcmlog").size(), 54);
    // a run error gives exit code 1
    auto failing = [](const sil::RunSpec&) -> dock::run_result_t { throw std::runtime_error("no plant"); };
    ck_assert_int_eq(run_cli({"--out", tmp.sub("f"), "--trials", "1", "--levels", "1", "--methods", "pgcc", "--grid",
                              "0", "--quiet"},
                             failing),
                     1);
}
END_TEST

int main() {
    return run_suite("sweep_cli", {
                                      {"cli_errors", test_cli_errors},
                                      {"cli_sweep_resume_mismatch", test_cli_sweep_resume_mismatch},
                                  });
}
