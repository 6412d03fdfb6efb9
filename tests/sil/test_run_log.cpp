// Check suite of the lock-step loop's event log (sil::run_one, docs/sil-loop.md): readable, complete,
// ends with RUN_RESULT, byte-identical re-runs, and seeds and noise that differ per trial.
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <lcm/lcm-cpp.hpp>

#include <dock/plant_truth_t.hpp>
#include <dock/run_result_t.hpp>
#include <dock/thrusters_t.hpp>
#include <dock/usbl_fix_t.hpp>

#include "sil/plant/plant.hpp"
#include "sil/plant/vehicle_params.hpp"
#include "sil/run/run.hpp"
#include "sil/run/run_recorder.hpp"
#include "sil/run/scenario.hpp"
#include "sil/sensing/seed.hpp"
#include "sil/vehicle/methods.hpp"

#include "run_fixtures.hpp"  // last: it includes check.h, whose macros clash with <fstream>

using run_test::decode;
using run_test::Event;
using run_test::file_bytes;
using run_test::kPi;
using run_test::read_log;
using run_test::spec_of;
using run_test::temp_path;

// The event log: readable with lcm::LogFile, simulated-time stamps (non-decreasing, starting at
// 0), every channel present at Level 2, RUN_RESULT last and equal to the returned result.
START_TEST(test_log_readable) {
    const std::string path = temp_path("readable");
    sil::RunSpec s = spec_of(3, 2, -40.0);
    s.log_path = path;
    s.zero_wall_time = true;
    const dock::run_result_t r = sil::run_one(s);
    const std::vector<Event> ev = read_log(path);
    std::remove(path.c_str());
    ck_assert_uint_gt(ev.size(), 100);
    ck_assert_int_eq(ev.front().timestamp, 0);
    std::map<std::string, int> count;
    for (std::size_t i = 0; i < ev.size(); ++i) {
        if (i > 0) {
            ck_assert_int_ge(ev[i].timestamp, ev[i - 1].timestamp);
        }
        ++count[ev[i].channel];
    }
    for (const char* c : {"NAV_ESTIMATE", "PLANT_TRUTH", "USBL_FIX", "DVL", "AHRS_DEPTH", "GUIDANCE_REF",
                          "THRUSTER_CMD", "THRUSTERS", "SECTION_CROSSING", "RUN_RESULT"}) {
        ck_assert_msg(count[c] > 0, "no %s event", c);
    }
    ck_assert_int_eq(count["RUN_RESULT"], 1);
    ck_assert_int_eq(count["SECTION_CROSSING"], 2);
    ck_assert_str_eq(ev.back().channel.c_str(), "RUN_RESULT");
    ck_assert_int_eq(ev.back().timestamp, static_cast<int64_t>(std::llround(r.sim_time_s * 1e6)));
    const dock::run_result_t back = decode<dock::run_result_t>(ev.back());
    ck_assert_str_eq(back.outcome_name.c_str(), r.outcome_name.c_str());
    ck_assert_double_eq(back.mouth_nose_y_m, r.mouth_nose_y_m);
    ck_assert_double_eq(back.wall_time_s, 0.0);
    // rates: 10 Hz guidance and control over the run's simulated time
    const double n_expect = r.sim_time_s * 10.0;
    ck_assert_double_eq_tol(count["GUIDANCE_REF"], n_expect, 2.0);
    ck_assert_double_eq_tol(count["THRUSTER_CMD"], n_expect, 2.0);
    // PLANT_TRUTH timestamps are the messages' utime (simulated time, not wall clock)
    for (const Event& e : ev) {
        if (e.channel == "PLANT_TRUTH") {
            ck_assert_int_eq(decode<dock::plant_truth_t>(e).utime, e.timestamp);
        }
    }
}
END_TEST

// Same identity twice: byte-identical logs with zero_wall_time; without it, the logs differ only
// in RUN_RESULT's wall_time_s.
START_TEST(test_logs_deterministic) {
    const std::string a = temp_path("det_a");
    const std::string b = temp_path("det_b");
    sil::RunSpec s = spec_of(6, 2, -40.0);
    s.current_x_mps = 0.1;
    s.current_y_mps = -0.2;
    s.current_index = 48;
    s.trial = 3;
    s.zero_wall_time = true;
    s.log_path = a;
    sil::run_one(s);
    s.log_path = b;
    sil::run_one(s);
    const std::vector<char> fa = file_bytes(a);
    const std::vector<char> fb = file_bytes(b);
    ck_assert_uint_gt(fa.size(), 10000);
    ck_assert_msg(fa == fb, "logs of the same identity differ");

    s.zero_wall_time = false;
    s.log_path = a;
    const dock::run_result_t ra = sil::run_one(s);
    s.log_path = b;
    const dock::run_result_t rb = sil::run_one(s);
    ck_assert_double_gt(ra.wall_time_s, 0.0);
    const std::vector<Event> ea = read_log(a);
    const std::vector<Event> eb = read_log(b);
    std::remove(a.c_str());
    std::remove(b.c_str());
    ck_assert_uint_eq(ea.size(), eb.size());
    for (std::size_t i = 0; i + 1 < ea.size(); ++i) {
        ck_assert(ea[i].channel == eb[i].channel && ea[i].timestamp == eb[i].timestamp && ea[i].data == eb[i].data);
    }
    dock::run_result_t xa = decode<dock::run_result_t>(ea.back());
    dock::run_result_t xb = decode<dock::run_result_t>(eb.back());
    xa.wall_time_s = 0.0;
    xb.wall_time_s = 0.0;
    std::vector<uint8_t> ba(static_cast<std::size_t>(xa.getEncodedSize()));
    std::vector<uint8_t> bb(static_cast<std::size_t>(xb.getEncodedSize()));
    xa.encode(ba.data(), 0, static_cast<int>(ba.size()));
    xb.encode(bb.data(), 0, static_cast<int>(bb.size()));
    ck_assert(ba == bb);
    (void)rb;
}
END_TEST

// Seeds: result.seed = derive_seed(level, method, current_index, trial); two trials at Level 2
// draw different sensor noise (the USBL fixes differ), the same trial the same.
START_TEST(test_trials_differ) {
    const std::string a = temp_path("trial_a");
    const std::string b = temp_path("trial_b");
    sil::RunSpec s = spec_of(2, 2, -40.0);
    s.time_limit_s = 10.0;
    s.log_path = a;
    s.trial = 0;
    const dock::run_result_t ra = sil::run_one(s);
    s.log_path = b;
    s.trial = 1;
    const dock::run_result_t rb = sil::run_one(s);
    ck_assert_int_eq(ra.seed, static_cast<int64_t>(sil::derive_seed(2, 2, 40, 0)));
    ck_assert_int_eq(rb.seed, static_cast<int64_t>(sil::derive_seed(2, 2, 40, 1)));
    ck_assert_int_ne(ra.seed, rb.seed);
    std::vector<double> ua;
    std::vector<double> ub;
    for (const Event& e : read_log(a)) {
        if (e.channel == "USBL_FIX") {
            ua.push_back(decode<dock::usbl_fix_t>(e).range_m);
        }
    }
    for (const Event& e : read_log(b)) {
        if (e.channel == "USBL_FIX") {
            ub.push_back(decode<dock::usbl_fix_t>(e).range_m);
        }
    }
    std::remove(a.c_str());
    std::remove(b.c_str());
    ck_assert_uint_ge(ua.size(), 5);
    ck_assert_uint_ge(ub.size(), 5);
    ck_assert_double_ne(ua[0], ub[0]);
    // Level 1 trials differ by the start perturbation only: within +-0.5 m, +-1 deg
    sil::RunSpec l1 = spec_of(3, 1, -40.0);
    l1.time_limit_s = 1.0;
    std::set<double> ys;
    for (int trial = 0; trial < 5; ++trial) {
        l1.trial = trial;
        const dock::run_result_t r = sil::run_one(l1);
        ck_assert_double_le(std::fabs(r.start_x_m + 40.0), 0.5);
        ck_assert_double_le(std::fabs(r.start_y_m), 0.5);
        ck_assert_double_le(std::fabs(r.start_heading_rad), kPi / 180.0);
        ys.insert(r.start_y_m);
    }
    ck_assert_uint_eq(ys.size(), 5);
}
END_TEST

int main() {
    Suite* s = suite_create("run");
    TCase* logs = tcase_create("logs");
    tcase_set_timeout(logs, 300);
    tcase_add_test(logs, test_log_readable);
    tcase_add_test(logs, test_logs_deterministic);
    tcase_add_test(logs, test_trials_differ);
    suite_add_tcase(s, logs);
    SRunner* sr = srunner_create(s);
    srunner_run_all(sr, CK_NORMAL);
    const int failed = srunner_ntests_failed(sr);
    srunner_free(sr);
    return failed == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
