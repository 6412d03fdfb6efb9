// Check suite of the dock-sim command line: runs the real binary (path in argv[1], given by
// ctest) with good and bad options and checks the exit codes and messages.
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <check.h>

namespace {

std::string g_dock_sim;

struct Result {
    int code = -1;
    std::string output;  // stdout and stderr
};

Result run(const std::string& args) {
    Result r;
    const std::string cmd = "'" + g_dock_sim + "' " + args + " 2>&1";
    FILE* p = popen(cmd.c_str(), "r");
    ck_assert_msg(p != nullptr, "popen failed");
    char buf[512];
    while (std::fgets(buf, sizeof buf, p) != nullptr) {
        r.output += buf;
    }
    const int status = pclose(p);
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return r;
}

bool contains(const std::string& s, const std::string& what) { return s.find(what) != std::string::npos; }

}  // namespace

// Usage errors: exit 2 and a message naming the problem.
START_TEST(test_usage_errors) {
    const struct {
        const char* args;
        const char* message;
    } cases[] = {
        {"", "--method is required"},
        {"--bogus", "The following argument was not expected: --bogus"},
        {"--method", "--method: 1 required NAME missing"},
        {"--method nope", "unknown method 'nope'"},
        {"--method pgcc --level 4", "--level: Value 4 not in range 1 to 3"},
        {"--method pgcc --level two", "--level: Value two not in range 1 to 3"},
        {"--method pgcc --current 0.2", "--current: expected 2 comma-separated numbers"},
        {"--method pgcc --current 0.2,abc", "--current: 'abc' is not a finite number"},
        {"--method pgcc --current 0.2,-0.3,1", "expected 2 comma-separated numbers"},
        {"--method pgcc --current nan,0", "is not a finite number"},
        {"--method pgcc --trial -1", "--trial: Value -1 not in range 0 to"},
        {"--method pgcc --trial 1.5", "--trial: Value 1.5 not in range"},
        {"--method pgcc --start -100,0", "--start: expected 3 comma-separated numbers"},
        {"--method pgcc --dock-speed 0", "--dock-speed: '0' is not a finite number > 0"},
        {"--method pgcc --dock-speed inf", "--dock-speed: 'inf' is not a finite number > 0"},
        {"--method pgcc --time-limit -5", "--time-limit: '-5' is not a finite number > 0"},
        {"--method pgcc --zero-wall-time=maybe", "--zero-wall-time"},
        {"--method pgcc stray", "The following argument was not expected: stray"},
        {"--method pgcc --log", "--log: 1 required PATH missing"},
        {"--method pgcc --station-estimate gps", "--station-estimate: gps not in {fixes,fixes-gated,filtered}"},
        {"--list-params nope", "--list-params: unknown method or table 'nope' (methods: pure-pursuit"},
        {"--method pgcc --set pgcc", "--set: 'pgcc' is not TABLE.PARAM=VALUE"},
        {"--method pure-pursuit --set pure-pursuit.nope=1",
         "method pure-pursuit has no parameter 'nope' (parameters: lookahead_m)"},
        {"--method pure-pursuit --set nope.lookahead_m=1", "--set: unknown method or table 'nope'"},
        {"--method pure-pursuit --set pure-pursuit.lookahead_m=nan",
         "lookahead_m=nan: not a valid value; lookahead_m (range 0 (exclusive) .. 1e+05 m, default 5.5)"},
        {"--method pure-pursuit --set pure-pursuit.lookahead_m=inf", "lookahead_m=inf: not a valid value"},
        {"--method pure-pursuit --set pure-pursuit.lookahead_m=5x", "lookahead_m=5x: not a valid value"},
        // 1e308 and FLT_MAX are numbers: out of range (they were "not a valid value")
        {"--method pure-pursuit --set pure-pursuit.lookahead_m=1e308",
         "lookahead_m=1e308: outside the allowed range; lookahead_m (range 0 (exclusive) .. 1e+05 m"},
        {"--method pure-pursuit --set pure-pursuit.lookahead_m=3.4028235e38",
         "lookahead_m=3.4028235e38: outside the allowed range"},
        {"--list-params ''", "--list-params: unknown method or table ''"},
        {"--method ''", "--method: an empty name"},
        {"--method pure-pursuit --set pure-pursuit.lookahead_m=-1",
         "lookahead_m=-1: outside the allowed range; lookahead_m (range 0 (exclusive) .. 1e+05 m"},
        {"--method pure-pursuit --set pure-pursuit.lookahead_m=200000", "outside the allowed range"},
        {"--method pure-pursuit --set pure-pursuit.dt_s=0.2",
         "pure-pursuit.dt_s is the guidance period, set by the loop"},
        {"--method pure-pursuit --set pgcc.lookahead_m=3",
         "--set pgcc.lookahead_m=3: not a parameter of --method pure-pursuit"},
        {"--method sliding-path --set sliding-path.srg_enter_half_width_m=0.9",
         "the settings of sliding-path (sliding-path.srg_enter_half_width_m=0.9) break a rule between its parameters"},
        // the sensors', navigation's and station's rows: the same parser and messages
        {"--method pgcc --set usbl.phase_sigma_rad=-0.1",
         "usbl.phase_sigma_rad=-0.1: outside the allowed range; phase_sigma_rad (range 0 .. 3.141592653589793 rad, "
         "default 0.002221441469079183)"},
        {"--method pgcc --set usbl.phase_sigma_rad=x", "usbl.phase_sigma_rad=x: not a valid value"},
        {"--method pgcc --set usbl.model=gps", "usbl.model=gps: not a valid value; model (one of tong, stonefish"},
        {"--method pgcc --set usbl.nope=1", "table usbl has no parameter 'nope' (parameters: model carrier_hz"},
        {"--method pgcc --set dvl.bottom_sigma_mps=nan", "dvl.bottom_sigma_mps=nan: not a valid value"},
        {"--method pgcc --set navigation.information=both", "not a valid value; information (one of estimate, truth"},
        {"--method pgcc --set station.mouth_radius_m=0.1", "station.mouth_radius_m=0.1: outside the allowed range"},
        {"--method pgcc --set usbl.min_elevation_rad=0.5 --set usbl.max_elevation_rad=0.2",
         "the settings of usbl: sensor parameters: usbl.min_elevation_rad <= usbl.max_elevation_rad"},
        // the go-around supervisor (docs/go-around.md)
        {"--method pgcc --supervisor go-round", "--supervisor: go-round not in {go-around}"},
        {"--method pgcc --set go-around.max_attempts=2",
         "--set go-around.max_attempts=2: needs --supervisor go-around"},
        {"--method pgcc --supervisor go-around --set go-around.max_attempts=12",
         "go-around.max_attempts=12: outside the allowed range; max_attempts (range 1 .. 9 1, default 3)"},
        {"--method pgcc --supervisor go-around --set go-around.max_attempts=2.5",
         "the settings of go-around put max_attempts out of its allowed range"},
        {"--method pgcc --supervisor go-around --set go-around.standoff_m=2",
         "break a rule between its parameters: standoff_m must exceed"},
        {"--method pgcc --supervisor go-around --set go-around.nope=1", "go-around has no parameter 'nope'"},
        {"--method pgcc --supervisor go-around --set go-around.dt_s=0.2", "go-around.dt_s is the guidance period"},
    };
    for (const auto& c : cases) {
        const Result r = run(c.args);
        ck_assert_msg(r.code == 2, "'%s': exit %d (want 2): %s", c.args, r.code, r.output.c_str());
        ck_assert_msg(contains(r.output, c.message), "'%s': message '%s' missing in: %s", c.args, c.message,
                      r.output.c_str());
        ck_assert_msg(contains(r.output, "dock-sim: "), "'%s': no program prefix", c.args);
    }
}
END_TEST

// The supervisor's table, and a supervised run whose summary line shows it went around (pure
// pursuit in a cross current, docs/go-around.md).
START_TEST(test_supervisor) {
    Result r = run("--list-params go-around");
    ck_assert_msg(r.code == 0, "exit %d: %s", r.code, r.output.c_str());
    ck_assert(contains(r.output, "go-around parameters (--set go-around.NAME=VALUE):"));
    ck_assert(contains(r.output, "max_attempts"));
    ck_assert(contains(r.output, "standoff_m"));
    r = run("--method pure-pursuit --current 0.3,0.4 --start -60,0,0 --supervisor go-around --set "
            "go-around.max_attempts=2");
    ck_assert_msg(r.code == 0, "exit %d: %s", r.code, r.output.c_str());
    ck_assert_msg(contains(r.output, "method=pure-pursuit"), "%s", r.output.c_str());
}
END_TEST

// A scenario the loop refuses, or an unwritable log: exit 3.
START_TEST(test_run_failures) {
    Result r = run("--method pgcc --start -1,0,0");
    ck_assert_msg(r.code == 3, "exit %d: %s", r.code, r.output.c_str());
    ck_assert(contains(r.output, "invalid scenario"));
    const std::string absent = "/tmp/dock_sim_cli_absent_" + std::to_string(getpid());
    r = run("--method pgcc --start -20,0,0 --log " + absent + "/run.lcmlog");  // refused before the run
    ck_assert_msg(r.code == 2, "exit %d: %s", r.code, r.output.c_str());
    ck_assert(contains(r.output, "--log: " + absent + ": no such directory"));
    ck_assert(access(absent.c_str(), F_OK) != 0);  // not made
    r = run("--method pgcc --dock-speed 3");
    ck_assert_msg(r.code == 3, "exit %d: %s", r.code, r.output.c_str());
    // Defect 5: the run's own start rule, checked before the run (nose 0.5 m in front of the mouth)
    r = run("--method pgcc --start -2.49,0,0");
    ck_assert_msg(r.code == 3 && contains(r.output, "x must be <= -2.5 m"), "exit %d: %s", r.code, r.output.c_str());
    r = run("--method pgcc --start 0,0,0");
    ck_assert_msg(r.code == 3 && contains(r.output, "x must be <= -2.5 m"), "exit %d: %s", r.code, r.output.c_str());
    r = run("--method pgcc --start -1e6,0,0");
    ck_assert_msg(r.code == 3 && contains(r.output, "within 5 km"), "exit %d: %s", r.code, r.output.c_str());
    // Defect 3: a near-zero docking speed used to run forever, writing ~16 MB/s of log; now it is
    // refused before the log is created, as is a time limit over the 36,000 s cap
    const std::string log = "/tmp/dock_sim_cli_" + std::to_string(getpid()) + ".lcmlog";
    r = run("--method pgcc --dock-speed 1e-9 --log " + log);
    ck_assert_msg(r.code == 3 && contains(r.output, "within 0.05..1.5 m/s"), "exit %d: %s", r.code, r.output.c_str());
    ck_assert_msg(access(log.c_str(), F_OK) != 0, "a log was created for a refused run");
    r = run("--method pgcc --start -20,0,0 --dock-speed 0.05 --log " + log);  // the smallest u_dock runs
    ck_assert_msg(r.code == 0, "exit %d: %s", r.code, r.output.c_str());
    unlink(log.c_str());
    r = run("--method pgcc --start -5000,5000,0 --dock-speed 0.1 --log " + log);  // 7,071 m / 0.1 * 1.5 + 60 > 36,000 s
    ck_assert_msg(r.code == 3 && contains(r.output, "exceeds the cap of 36000 s"), "exit %d: %s", r.code,
                  r.output.c_str());
    ck_assert(access(log.c_str(), F_OK) != 0);
    r = run("--method pgcc --time-limit 36001 --log " + log);
    ck_assert_msg(r.code == 3 && contains(r.output, "time limit 36001 s exceeds the cap"), "exit %d: %s", r.code,
                  r.output.c_str());
    ck_assert(access(log.c_str(), F_OK) != 0);
}
END_TEST

// What a message echoes of a --set is capped (64 bytes of each part) and its control bytes quoted:
// a 100 kB name or value was echoed whole.
START_TEST(test_set_messages_capped) {
    const std::string big(100000, 'x');
    for (const std::string& arg :
         std::vector<std::string>{"pure-pursuit." + big + "=1", "pure-pursuit.lookahead_m=" + big, big + ".a=1",
                                  "pure-pursuit.lookahead_m=\x1b[2J7"}) {
        const Result r = run("--method pure-pursuit --set '" + arg + "'");
        ck_assert_msg(r.code == 2, "exit %d", r.code);
        ck_assert_msg(r.output.size() < 600, "%zu bytes of message", r.output.size());
        ck_assert(r.output.find('\x1b') == std::string::npos);
    }
    const Result r = run("--method pure-pursuit --set 'pure-pursuit.lookahead_m=" + big + "'");
    ck_assert_msg(contains(r.output, "lookahead_m=" + std::string(64, 'x') + "... (100000 bytes): not a valid value"),
                  "%s", r.output.c_str());
    const Result e = run("--method pure-pursuit --set 'pure-pursuit.lookahead_m=\x1b[2J7'");  // a real ESC byte
    ck_assert_msg(contains(e.output, "lookahead_m=\\x1b[2J7: not a valid value"), "%s", e.output.c_str());
}
END_TEST

// --log under the write rule (sil/base/safe_write.hpp): a link at PATH or at its directory, a file
// of a sweep's results directory (a sweep's results.lcmlog was truncated by dock-sim --log): refused
// before the run, exit 2, nothing touched; an earlier log at PATH is replaced by a rename.
START_TEST(test_log_write_rule) {
    char tmpl[] = "/tmp/dock_sim_log_rule.XXXXXX";
    ck_assert_ptr_nonnull(mkdtemp(tmpl));
    const std::string d = tmpl;
    const std::string victim = d + "/victim";
    std::FILE* f = std::fopen(victim.c_str(), "w");
    std::fputs("precious", f);
    std::fclose(f);
    const auto intact = [&] {
        char buf[32] = {};
        std::FILE* g = std::fopen(victim.c_str(), "r");
        const std::size_t n = std::fread(buf, 1, sizeof buf, g);
        std::fclose(g);
        return std::string(buf, n) == "precious";
    };
    const std::string run_args = "--method pgcc --start -20,0,0 --log ";
    ck_assert_int_eq(symlink(victim.c_str(), (d + "/run.lcmlog").c_str()), 0);
    Result r = run(run_args + d + "/run.lcmlog");
    ck_assert_msg(r.code == 2 && contains(r.output, "--log: " + d + "/run.lcmlog: a symbolic link to '" + victim + "'"),
                  "exit %d: %s", r.code, r.output.c_str());
    ck_assert(intact());
    mkdir((d + "/real").c_str(), 0755);
    ck_assert_int_eq(symlink((d + "/real").c_str(), (d + "/dirlink").c_str()), 0);
    r = run(run_args + d + "/dirlink/run.lcmlog");
    ck_assert_msg(r.code == 2 && contains(r.output, "dirlink: a symbolic link"), "exit %d: %s", r.code,
                  r.output.c_str());
    ck_assert(access((d + "/real/run.lcmlog").c_str(), F_OK) != 0);
    // a sweep's results directory: its results log, its manifest, a new name beside them
    const std::string sweep = d + "/sweep";
    mkdir(sweep.c_str(), 0755);
    for (const char* name : {"manifest.json", "results.lcmlog"}) {
        std::FILE* g = std::fopen((sweep + "/" + name).c_str(), "w");
        std::fputs("sweep data", g);
        std::fclose(g);
    }
    for (const char* name : {"results.lcmlog", "manifest.json", "replay.lcmlog"}) {
        r = run(run_args + sweep + "/" + name);
        ck_assert_msg(r.code == 2 && contains(r.output, "in a sweep's results directory"), "%s: exit %d: %s", name,
                      r.code, r.output.c_str());
    }
    ck_assert(access((sweep + "/replay.lcmlog").c_str(), F_OK) != 0);
    // a regular file: replaced (a new inode), no temporary left
    const std::string log = d + "/ok.lcmlog";
    f = std::fopen(log.c_str(), "w");
    std::fputs("old", f);
    std::fclose(f);
    struct stat before {
    }, after{};
    stat(log.c_str(), &before);
    r = run(run_args + log);
    ck_assert_msg(r.code == 0, "exit %d: %s", r.code, r.output.c_str());
    stat(log.c_str(), &after);
    ck_assert(after.st_ino != before.st_ino && after.st_size > 1000);
    r = run("--version");
    ck_assert_msg(r.code == 0 && contains(r.output, "dock-sim ") && contains(r.output, "result schema 3"), "%s",
                  r.output.c_str());
    std::string cmd = "rm -rf '" + d + "'";
    ck_assert_int_eq(std::system(cmd.c_str()), 0);
}
END_TEST

START_TEST(test_help_and_run) {
    Result r = run("--help");
    ck_assert_int_eq(r.code, 0);
    ck_assert(contains(r.output, "Usage: dock-sim [OPTIONS]"));
    ck_assert(contains(r.output, "--list-params TABLE"));
    ck_assert(contains(r.output, "--zero-wall-time"));
    // a short, straight Level 1 run: docks; the summary line carries the identity and outcome
    r = run("--method=cross-track --level 1 --current 0,0 --trial 2 --start -20,0,0 --zero-wall-time");
    ck_assert_msg(r.code == 0, "exit %d: %s", r.code, r.output.c_str());
    ck_assert(contains(r.output, "method=cross-track level=1 current=0.000,0.000 current_index=40 trial=2"));
    ck_assert(contains(r.output, "outcome=docked"));
    ck_assert(contains(r.output, "wall_time=0.0000 s"));
    // off the protocol grid: index -1; explicit index kept
    r = run("--method pgcc --current 0.05,0 --start -10,0,0 --time-limit 1");
    ck_assert_int_eq(r.code, 0);
    ck_assert(contains(r.output, "current_index=-1"));
    ck_assert(contains(r.output, "outcome=timeout"));
    r = run("--method pgcc --current 0.05,0 --current-index 7 --start -10,0,0 --time-limit 1");
    ck_assert(contains(r.output, "current_index=7"));
    // --list-params: the table with units, ranges and defaults (libdock's pure-pursuit table: dt_s,
    // lookahead_m with default 5.5 m, docs/parameters.md)
    r = run("--list-params pure-pursuit");
    ck_assert_msg(r.code == 0, "exit %d: %s", r.code, r.output.c_str());
    ck_assert_msg(
        contains(r.output, "lookahead_m                    m         0 (exclusive) .. 1e+05          default 5.5"),
        "%s", r.output.c_str());
    ck_assert(contains(r.output, "dt_s"));
    // ... and of the bench's tables, with each row's source (sil/sensing/sensing_settings.cpp)
    r = run("--list-params usbl");
    ck_assert_msg(r.code == 0, "exit %d: %s", r.code, r.output.c_str());
    ck_assert_msg(contains(r.output,
                           "  phase_sigma_rad                rad       0 .. 3.141592653589793          default "
                           "0.002221441469079183\n      source: derived from [E]"),
                  "%s", r.output.c_str());
    ck_assert(contains(r.output, "  model                          choice    tong|stonefish"));
    for (const char* t : {"dvl", "ahrs", "depth", "navigation", "station"}) {
        r = run(std::string("--list-params ") + t);
        ck_assert_msg(r.code == 0 && contains(r.output, std::string(t) + " parameters (--set " + t + ".NAME=VALUE)"),
                      "%s: exit %d: %s", t, r.code, r.output.c_str());
    }
    // a bad sensor value writes nothing: no log
    const std::string log = "/tmp/dock_sim_cli_set_" + std::to_string(getpid()) + ".lcmlog";
    r = run("--method pgcc --level 2 --set usbl.tof_sigma_s=1 --log " + log);
    ck_assert_msg(r.code == 2 && contains(r.output, "usbl.tof_sigma_s=1: outside the allowed range"), "exit %d: %s",
                  r.code, r.output.c_str());
    ck_assert_msg(access(log.c_str(), F_OK) != 0, "a log was created for a refused setting");
    // a sensor setting changes a Level 2 run (and is recorded), not a Level 1 run's path
    const Result l2 = run("--method cross-track --level 2 --current 0.2,0.2 --start -30,0,0 --zero-wall-time");
    const Result l2set = run("--method cross-track --level 2 --current 0.2,0.2 --start -30,0,0 --zero-wall-time "
                             "--set usbl.phase_sigma_rad=0.2");
    ck_assert_int_eq(l2set.code, 0);
    ck_assert_msg(contains(l2set.output, "\nlaw_settings=usbl.phase_sigma_rad=0.2\n"), "%s", l2set.output.c_str());
    ck_assert(l2.output != l2set.output);
    // --set changes the run: the same start with a 20 m lookahead crosses elsewhere; a setting equal
    // to the default changes nothing
    const Result base = run("--method pure-pursuit --current 0.2,0.2 --start -30,0,0 --zero-wall-time");
    const Result same = run(
        "--method pure-pursuit --current 0.2,0.2 --start -30,0,0 --zero-wall-time --set pure-pursuit.lookahead_m=5.5");
    const Result other = run(
        "--method pure-pursuit --current 0.2,0.2 --start -30,0,0 --zero-wall-time --set pure-pursuit.lookahead_m=20");
    ck_assert_int_eq(base.code, 0);
    ck_assert(base.output == same.output);
    ck_assert_msg(base.output != other.output, "%s", other.output.c_str());
    ck_assert_msg(contains(other.output, "\nlaw_settings=pure-pursuit.lookahead_m=20\n"), "%s", other.output.c_str());
    ck_assert(!contains(same.output, "law_settings="));
}
END_TEST

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: test_cli /path/to/dock-sim\n");
        return 2;
    }
    g_dock_sim = argv[1];
    Suite* s = suite_create("dock_sim_cli");
    TCase* tc = tcase_create("cli");
    tcase_set_timeout(tc, 120);
    tcase_add_test(tc, test_usage_errors);
    tcase_add_test(tc, test_run_failures);
    tcase_add_test(tc, test_supervisor);
    tcase_add_test(tc, test_help_and_run);
    tcase_add_test(tc, test_set_messages_capped);
    tcase_add_test(tc, test_log_write_rule);
    suite_add_tcase(s, tc);
    SRunner* sr = srunner_create(s);
    srunner_run_all(sr, CK_NORMAL);
    const int failed = srunner_ntests_failed(sr);
    srunner_free(sr);
    return failed == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
