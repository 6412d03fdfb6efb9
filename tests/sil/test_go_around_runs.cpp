// Check suite of the go-around supervisor in the SIL loop (libdock/go_around.h, docs/go-around.md):
// with max_attempts 1 a supervised run is the bare run byte for byte; a run whose gate refuses its
// entries goes around, as its event log shows (stop, turn in place, outbound, the law again), its
// nose never reaching the mouth plane and no contact with the station while going around, at most
// max_attempts approaches, the mouth crossed only on the last; the automatic time limit grows by
// the extra attempts' time; bad supervisor specs are refused before the run.
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include <lcm/lcm-cpp.hpp>

#include <dock/guidance_ref_t.hpp>
#include <dock/plant_truth_t.hpp>
#include <dock/run_result_t.hpp>
#include <dock/section_crossing_t.hpp>

#include "sil/run/run.hpp"
#include "sil/run/run_spec_check.hpp"
#include "sil/run/scenario.hpp"
#include "sil/vehicle/law_settings.hpp"
#include "throws.hpp"

#include <check.h>  // last: its macros clash with some standard headers when included before them

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kModeStop = 90;      // DOCK_MODE_GA_STOP (libdock/dock_types.h)
constexpr int kModeTurn = 91;      // DOCK_MODE_GA_TURN
constexpr int kModeOutbound = 92;  // DOCK_MODE_GA_OUTBOUND

std::string temp_path(const std::string& tag) {
    return "test_go_around_" + tag + "_" + std::to_string(static_cast<long>(getpid())) + ".lcmlog";
}

std::vector<unsigned char> encoded(dock::run_result_t r) {
    r.wall_time_s = 0.0;
    std::vector<unsigned char> b(static_cast<std::size_t>(r.getEncodedSize()));
    r.encode(b.data(), 0, static_cast<int>(b.size()));
    return b;
}

sil::RunSpec spec_of(int method, int level, double cx, double cy, double x0) {
    sil::RunSpec s;
    s.method_id = method;
    s.level = level;
    s.current_x_mps = cx;
    s.current_y_mps = cy;
    s.start_x_m = x0;
    s.current_index = -1;
    s.trial = 3;
    return s;
}

sil::RunSpec supervised(sil::RunSpec s, const std::vector<std::string>& settings = {}) {
    s.supervisor = sil::kGoAroundName;
    std::vector<sil::SupervisorSetting> v;
    for (const std::string& t : settings)
        v.push_back(sil::parse_supervisor_setting(t));
    s.supervisor_settings = sil::normalise_supervisor_settings(v);
    return s;
}

// What a run's event log tells of the go-around.
struct GoAroundTrace {
    int approaches = 1;                   // 1 + the steps whose mode leaves OUTBOUND
    int aborts = 0;                       // steps whose mode enters STOP
    std::vector<int> modes;               // the supervisor's modes in the order they appear (each change)
    int contact_going_around = 0;         // PLANT_TRUTH samples in contact while the supervisor drives
    double nose_max_going_around = -1e9;  // largest nose x while the supervisor drives [m]
    double last_go_around_end_s = -1.0;   // time of the last step the supervisor drove [s]
    double mouth_crossing_s = -1.0;       // SECTION_CROSSING section 1 [s]
};

bool going_around(int mode) { return mode == kModeStop || mode == kModeTurn || mode == kModeOutbound; }

GoAroundTrace trace_of(const std::string& path) {
    lcm::LogFile log(path, "r");
    ck_assert_msg(log.good(), "cannot open %s", path.c_str());
    GoAroundTrace t;
    int mode = 0;
    for (const lcm::LogEvent* e = log.readNextEvent(); e != nullptr; e = log.readNextEvent()) {
        const std::string ch = e->channel;
        if (ch == "GUIDANCE_REF") {
            dock::guidance_ref_t g;
            g.decode(e->data, 0, e->datalen);
            if (g.mode != mode) {
                if (going_around(g.mode) || going_around(mode)) t.modes.push_back(g.mode);
                if (g.mode == kModeStop) ++t.aborts;
                if (mode == kModeOutbound) ++t.approaches;
            }
            mode = g.mode;
            if (going_around(mode)) t.last_go_around_end_s = static_cast<double>(g.utime) * 1e-6;
        } else if (ch == "PLANT_TRUTH" && going_around(mode)) {
            dock::plant_truth_t p;
            p.decode(e->data, 0, e->datalen);
            t.contact_going_around += p.contact_count > 0 ? 1 : 0;
            t.nose_max_going_around = std::max(t.nose_max_going_around, p.nose_m[0]);
        } else if (ch == "SECTION_CROSSING") {
            dock::section_crossing_t c;
            c.decode(e->data, 0, e->datalen);
            if (c.section == 1) t.mouth_crossing_s = static_cast<double>(c.utime) * 1e-6;
        }
    }
    return t;
}

}  // namespace

// With max_attempts 1 the supervisor never takes over: the results are the bare runs' byte for byte
// (the time limit too: no extra attempt), at each level, for laws of different kinds.
START_TEST(test_one_attempt_is_the_bare_law) {
    const struct {
        int method, level;
        double cx, cy;
    } cases[] = {{1, 1, 0.0, 0.4}, {3, 2, 0.2, -0.3}, {5, 3, -0.1, 0.2}, {7, 1, 0.3, 0.3}};
    for (const auto& c : cases) {
        const sil::RunSpec bare = spec_of(c.method, c.level, c.cx, c.cy, -60.0);
        const dock::run_result_t a = sil::run_one(bare);
        const dock::run_result_t b = sil::run_one(supervised(bare, {"go-around.max_attempts=1"}));
        ck_assert_msg(encoded(a) == encoded(b), "method %d level %d: the supervised run differs", c.method, c.level);
    }
}
END_TEST

// Pure pursuit cannot hold the axis in a cross current: at Level 1 in (0.3, 0.4) m/s from -60 m its
// gate predicts a miss (it reaches the gate 2.7 m off the axis, crabbed 26 deg). The run goes
// around twice, then takes its third approach to the end.
START_TEST(test_goes_around_to_the_bound) {
    const std::string path = temp_path("around");
    sil::RunSpec s = supervised(spec_of(1, 1, 0.3, 0.4, -60.0));
    s.log_path = path;
    s.zero_wall_time = true;
    const dock::run_result_t r = sil::run_one(s);
    const GoAroundTrace t = trace_of(path);
    std::remove(path.c_str());
    ck_assert_int_eq(t.aborts, 2);
    ck_assert_int_eq(t.approaches, 3);  // max_attempts (default 3)
    // each go-around: stop, turn in place, out along the axis, then the law (mode 1, pursuit)
    const std::vector<int> want = {kModeStop, kModeTurn, kModeOutbound, 1, kModeStop, kModeTurn, kModeOutbound, 1};
    ck_assert_msg(t.modes == want, "modes seen: %zu changes", t.modes.size());
    ck_assert_int_eq(t.contact_going_around, 0);
    ck_assert_msg(t.nose_max_going_around < -0.7 - 1.0, "nose at %.2f while going around", t.nose_max_going_around);
    // the mouth is crossed on the last approach only, after the last go-around
    ck_assert_int_eq(r.mouth_crossed, 1);
    ck_assert(t.mouth_crossing_s > t.last_go_around_end_s);
    ck_assert(r.mouth_time_s > t.last_go_around_end_s);
}
END_TEST

// Level 3 (0.3 m/s), (0, 0.2) m/s, two attempts at most: pure pursuit reaches the gate off the
// axis and crabbed, goes around once, no contact going around.
START_TEST(test_goes_around_at_level3) {
    const std::string path = temp_path("around3");
    sil::RunSpec s = supervised(spec_of(1, 3, 0.0, 0.2, -40.0), {"go-around.max_attempts=2"});
    s.log_path = path;
    s.zero_wall_time = true;
    (void)sil::run_one(s);
    const GoAroundTrace t = trace_of(path);
    std::remove(path.c_str());
    ck_assert_int_eq(t.aborts, 1);
    ck_assert_int_eq(t.approaches, 2);
    ck_assert_int_eq(t.contact_going_around, 0);
    ck_assert(t.nose_max_going_around < -0.7);
}
END_TEST

// The automatic time limit: the bare run's plus (max_attempts - 1) * 1.5 * (u / a + pi / r +
// 2 standoff / u) = 2 * 1.5 * (1 / 0.15 + pi / 0.2 + 60 / 1) = 3 * 82.374630 = 247.123889 s at
// u_dock 1 m/s (defaults: a = 0.15 m/s^2, r = 0.2 rad/s, standoff 30 m).
START_TEST(test_time_limit) {
    const sil::RunSpec bare = spec_of(3, 2, 0.0, 0.0, -60.0);
    const double extra = 2.0 * 1.5 * (1.0 / 0.15 + kPi / 0.2 + 2.0 * 30.0 / 1.0);
    ck_assert_double_eq_tol(extra, 247.123889, 1e-6);
    const double bound_diff = sil::run_time_limit_bound_s(supervised(bare)) - sil::run_time_limit_bound_s(bare);
    ck_assert_double_eq_tol(bound_diff, extra, 1e-4);  // the parameters are floats (0.15f, 0.2f)
    const dock::run_result_t a = sil::run_one(bare);
    const dock::run_result_t b = sil::run_one(supervised(bare));
    const double limit_diff = b.time_limit_s - a.time_limit_s;
    ck_assert_double_eq_tol(limit_diff, extra, 1e-4);
    // 5 attempts, a 50 m stand-off at Level 3 (0.3 m/s): 4 * 1.5 * (2 + 15.707963 + 333.333333)
    const sil::RunSpec l3 = spec_of(3, 3, 0.0, 0.0, -60.0);
    const double extra3 = 4.0 * 1.5 * (0.3 / 0.15 + kPi / 0.2 + 2.0 * 50.0 / 0.3);
    const double diff3 =
        sil::run_time_limit_bound_s(supervised(l3, {"go-around.max_attempts=5", "go-around.standoff_m=50"})) -
        sil::run_time_limit_bound_s(l3);
    ck_assert_double_eq_tol(diff3, extra3, 1e-3);
}
END_TEST

START_TEST(test_bad_specs) {
    sil::RunSpec s = spec_of(3, 1, 0.0, 0.0, -60.0);
    s.supervisor = "go-round";
    ck_assert(sil_test::throws<std::invalid_argument>([&] { sil::check_run_spec(s); }));
    ck_assert(sil_test::throws<std::invalid_argument>([&] { (void)sil::run_one(s); }));
    s = spec_of(3, 1, 0.0, 0.0, -60.0);
    s.supervisor_settings = {sil::parse_supervisor_setting("go-around.max_attempts=2")};
    ck_assert(sil_test::throws<std::invalid_argument>([&] { sil::check_run_spec(s); }));
    // a split run: dock-vehicle runs the law alone, so the supervisor is refused there
    s = supervised(spec_of(3, 1, 0.0, 0.0, -60.0));
    s.wire.lcm_url = "memq://";
    sil::check_run_spec(s);  // the live tap alone is fine
    s.wire.external_vehicle = true;
    ck_assert(sil_test::throws<std::invalid_argument>([&] { sil::check_run_spec(s); }));
    // settings the supervisor's own check refuses: a fractional count, a stand-off inside the gate
    ck_assert(sil_test::throws<std::invalid_argument>(
        [] { (void)supervised(sil::RunSpec{}, {"go-around.max_attempts=2.5"}); }));
    ck_assert(
        sil_test::throws<std::invalid_argument>([] { (void)supervised(sil::RunSpec{}, {"go-around.standoff_m=2"}); }));
    ck_assert(
        sil_test::throws<std::invalid_argument>([] { (void)sil::parse_supervisor_setting("go-around.bogus=1"); }));
    ck_assert(
        sil_test::throws<std::invalid_argument>([] { (void)sil::parse_supervisor_setting("go-around.dt_s=0.2"); }));
    ck_assert(sil_test::throws<std::invalid_argument>(
        [] { (void)sil::parse_supervisor_setting("go-around.max_attempts=10"); }));
    // the canonical text: defaults dropped, table order, the last of a parameter wins
    const std::vector<sil::SupervisorSetting> n =
        sil::normalise_supervisor_settings({sil::parse_supervisor_setting("go-around.standoff_m=40"),
                                            sil::parse_supervisor_setting("go-around.max_attempts=2"),
                                            sil::parse_supervisor_setting("go-around.gate_margin_m=1.5"),
                                            sil::parse_supervisor_setting("go-around.standoff_m=45")});
    const std::string text = sil::supervisor_settings_text(n);
    ck_assert_str_eq(text.c_str(), "go-around.max_attempts=2;go-around.standoff_m=45");
}
END_TEST

int main() {
    Suite* s = suite_create("go_around_runs");
    TCase* tc = tcase_create("runs");
    tcase_set_timeout(tc, 300);
    tcase_add_test(tc, test_one_attempt_is_the_bare_law);
    tcase_add_test(tc, test_goes_around_to_the_bound);
    tcase_add_test(tc, test_goes_around_at_level3);
    tcase_add_test(tc, test_time_limit);
    tcase_add_test(tc, test_bad_specs);
    suite_add_tcase(s, tc);
    SRunner* sr = srunner_create(s);
    srunner_run_all(sr, CK_NORMAL);
    const int failed = srunner_ntests_failed(sr);
    srunner_free(sr);
    return failed == 0 ? 0 : 1;
}
