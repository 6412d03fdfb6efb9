// Check suite of the request and the work list (sil/sweep/sweep_request.cpp): method names and
// run keys, current-grid parsing, the protocol's run count, the lazily computed work list and its
// identity keying, the request's checks and caps.
// Runs use the deterministic fake of sweep_fake_run.hpp; shared fixtures: sweep_fixtures.hpp.

#include <cmath>
#include <set>
#include <stdexcept>

#include "sil/sweep/sweep_request.hpp"
#include "sil/vehicle/methods.hpp"

#include "sweep_fixtures.hpp"  // last: it includes check.h

using namespace sweep_test;

// ---- names and keys -------------------------------------------------------------------------

START_TEST(test_method_names) {
    // design.md: ids 1..8 in the order below (the survey's seven, then ours).
    const char* names[] = {"pure-pursuit", "pgcc",     "cross-track",  "fuzzy",
                           "touchdown",    "sideslip", "sliding-path", "alos-entry"};
    for (int id = 1; id <= 8; ++id) {
        const std::string name = sil::method_name(id);
        ck_assert_str_eq(name.c_str(), names[id - 1]);
        ck_assert_int_eq(sil::method_id(names[id - 1]), id);
    }
    // the bench's hold (no law, docs/regions.md) is id 0, outside libdock's table
    ck_assert_str_eq(sil::method_name(0).c_str(), "hold");
    ck_assert_int_eq(sil::method_id("hold"), 0);
    for (int bad : {sil::method_count() + 1, -1}) {
        bool threw = false;
        try {
            sil::method_name(bad);
        } catch (const std::invalid_argument&) {
            threw = true;
        }
        ck_assert_msg(threw, "method id %d accepted", bad);
    }
    bool threw = false;
    try {
        sil::method_id("PGCC");  // names are case-sensitive, as in libdock
    } catch (const std::invalid_argument& e) {
        threw = std::string(e.what()).find("sliding-path") != std::string::npos;  // lists the valid names
    }
    ck_assert(threw);
}
END_TEST

START_TEST(test_run_key_parse) {
    RunKey k = sil::parse_run_key("3:pgcc:40:7");
    ck_assert(k == (RunKey{3, 2, 40, 7}));
    ck_assert(sil::parse_run_key("1:5:0:0") == (RunKey{1, 5, 0, 0}));  // method by id
    const std::string text = sil::to_string(RunKey{2, 7, 80, 49});
    ck_assert_str_eq(text.c_str(), "2:sliding-path:80:49");
    ck_assert(sil::parse_run_key(sil::to_string(RunKey{2, 7, 80, 49})) == (RunKey{2, 7, 80, 49}));
    const std::string past = "1:" + std::to_string(sil::method_count() + 1) + ":0:0";  // an id past the table
    const char* bad[] = {"3:pgcc:40",   "4:pgcc:0:0", "0:pgcc:0:0", "1:nope:0:0",
                         "1:pgcc:-1:0", "1:pgcc:0:x", "",           past.c_str()};
    for (const char* b : bad) {
        bool threw = false;
        try {
            sil::parse_run_key(b);
        } catch (const std::invalid_argument&) {
            threw = true;
        }
        ck_assert_msg(threw, "'%s' accepted", b);
    }
    // ordering is lexicographic over (level, method, current index, trial)
    ck_assert(RunKey({1, 7, 80, 49}) < RunKey({2, 1, 0, 0}));
    ck_assert(RunKey({2, 1, 0, 5}) < RunKey({2, 1, 1, 0}));
    ck_assert(!(RunKey({2, 1, 1, 0}) < RunKey({2, 1, 1, 0})));
}
END_TEST

// ---- grid -----------------------------------------------------------------------------------

START_TEST(test_axis_range) {
    std::vector<double> a = sil::parse_current_axis("-0.4:0.4:0.1");
    const double want[] = {-0.4, -0.3, -0.2, -0.1, 0.0, 0.1, 0.2, 0.3, 0.4};  // the protocol axis
    ck_assert_int_eq(a.size(), 9);
    for (std::size_t i = 0; i < 9; ++i) {
        ck_assert_msg(a[i] == want[i], "axis[%zu] = %.17g, want %.17g", i, a[i], want[i]);  // exact: rounded to 1e-9
        ck_assert(!std::signbit(a[i]) || a[i] < 0);                                         // no -0
    }
    ck_assert(sil::parse_current_axis("protocol") == a);
    ck_assert(sil::protocol_current_axis() == a);
    std::vector<double> one = sil::parse_current_axis("0.2:0.2:0.1");
    ck_assert_int_eq(one.size(), 1);
    ck_assert(one[0] == 0.2);
}
END_TEST

START_TEST(test_axis_list) {
    std::vector<double> a = sil::parse_current_axis(" 0.1, -0.1 ");
    ck_assert_int_eq(a.size(), 2);
    ck_assert(a[0] == -0.1 && a[1] == 0.1);  // sorted ascending
    ck_assert(sil::parse_current_axis("0.25")[0] == 0.25);
    const char* bad[] = {"0:1:0.3",    "1:0:0.1", "0:1:0",    "0:1:-0.1", "a,b", "0.1,0.1", "6",
                         "-5.5:0:0.5", "",        "0.1,,0.2", "0:1",      "nan", "inf"};
    for (const char* b : bad) {
        bool threw = false;
        try {
            sil::parse_current_axis(b);
        } catch (const std::invalid_argument&) {
            threw = true;
        }
        ck_assert_msg(threw, "axis '%s' accepted", b);
    }
}
END_TEST

// ---- work list ------------------------------------------------------------------------------

START_TEST(test_protocol_count) {
    SweepRequest p = sil::protocol_request();
    // 9 x 9 currents x 50 trials x 3 levels = 12,150 runs per method, every method of the table
    // (97,200 with the eight methods).
    ck_assert_int_eq(p.grid_size(), 81);
    ck_assert_int_eq(static_cast<int>(p.method_ids.size()), sil::method_count());
    ck_assert_int_eq(p.run_count(), 12150 * sil::method_count());
    ck_assert_int_eq(sil::WorkList(p).size(), 12150 * sil::method_count());
    ck_assert(p.start_x_m == -300.0 && p.start_y_m == 0.0 && p.start_heading_rad == 0.0);
}
END_TEST

START_TEST(test_work_list_keys) {
    SweepRequest r = small_request();
    const sil::WorkList list(r);
    std::vector<sil::WorkItem> w;
    for (std::size_t n = 0; n < list.size(); ++n) {
        w.push_back(list.at(n));
        std::size_t back = 0;
        ck_assert(list.position_of(w.back().key, &back) && back == n);  // the index rule inverts
    }
    ck_assert_int_eq(w.size(), 72);
    std::size_t none = 0;
    ck_assert(!list.position_of(RunKey{2, 2, 0, 0}, &none));  // level 2 is not requested
    ck_assert(!list.position_of(RunKey{1, 2, 6, 0}, &none));  // the grid has 6 points
    ck_assert(!list.position_of(RunKey{1, 2, 0, 3},
                                &none));  // 3 trials: 0..2  // 2 levels * 2 methods * 6 currents * 3 trials
    std::set<RunKey> keys;
    for (const sil::WorkItem& it : w) {
        ck_assert(keys.insert(it.key).second);  // unique identities
        // current_index = i_u * n_v + i_v with n_v = 3
        int iu = it.key.current_index / 3, iv = it.key.current_index % 3;
        ck_assert(it.current_x_mps == r.currents_u_mps[static_cast<std::size_t>(iu)]);
        ck_assert(it.current_y_mps == r.currents_v_mps[static_cast<std::size_t>(iv)]);
        sil::RunSpec s = sil::make_run_spec(r, it);
        ck_assert_int_eq(s.level, it.key.level);
        ck_assert_int_eq(s.method_id, it.key.method_id);
        ck_assert_int_eq(s.current_index, it.key.current_index);
        ck_assert_int_eq(s.trial, it.key.trial);
        ck_assert(s.current_x_mps == it.current_x_mps && s.current_y_mps == it.current_y_mps);
        ck_assert(s.start_x_m == -40.0 && s.log_path.empty());
        ck_assert(s.dock_speed_mps == 0.0 && s.time_limit_s == 0.0);  // level defaults
    }
    // index 4 = (i_u 1, i_v 1): u_c 0.1, v_c 0.0
    bool found = false;
    for (const sil::WorkItem& it : w) {
        if (it.key.current_index == 4) found = it.current_x_mps == 0.1 && it.current_y_mps == 0.0;
    }
    ck_assert(found);
    // trial-major: the first 24 items are trial 0, the next 24 trial 1; Level 3 first in each.
    for (std::size_t i = 0; i < w.size(); ++i) {
        ck_assert_int_eq(w[i].key.trial, static_cast<int>(i / 24));
        ck_assert_int_eq(w[i].key.level, (i % 24) < 12 ? 3 : 1);
    }
}
END_TEST

START_TEST(test_request_validation) {
    auto rejects = [](SweepRequest r, const char* what) {
        bool threw = false;
        try {
            sil::WorkList w(r);
        } catch (const std::invalid_argument&) {
            threw = true;
        }
        ck_assert_msg(threw, "accepted: %s", what);
    };
    SweepRequest r = small_request();
    r.levels = {};
    rejects(r, "no levels");
    r = small_request();
    r.levels = {1, 4};
    rejects(r, "level 4");
    r = small_request();
    r.levels = {2, 2};
    rejects(r, "repeated level");
    r = small_request();
    r.method_ids = {3, 3};
    rejects(r, "repeated method");
    r = small_request();
    r.method_ids = {0};
    rejects(r, "method 0");
    r = small_request();
    r.currents_v_mps = {0.2, 0.1};
    rejects(r, "descending axis");
    r = small_request();
    r.currents_u_mps = {};
    rejects(r, "empty axis");
    r = small_request();
    r.trials = 0;
    rejects(r, "0 trials");
    r = small_request();
    r.start_x_m = NAN;
    rejects(r, "NaN start");
    // the start pose is checked with the run's own rules before anything is written
    r = small_request();
    r.start_x_m = -1e6;
    rejects(r, "start 1000 km away");
    r = small_request();
    r.start_x_m = 0.0;
    rejects(r, "start at the station");
    r = small_request();
    r.start_x_m = -2.49;  // the nose rule: x <= -0.70 - 0.5 - 0.8 - 0.5 = -2.5 m
    rejects(r, "start 1 cm too close");
    r.start_x_m = -2.5;
    sil::WorkList ok(r);
    ck_assert_int_eq(ok.size(), 72);
    // the time-limit cap: 5 km at Level 3's 0.3 m/s needs hypot(5000, 5000) / 0.3 * 1.5 + 60 =
    // 35,415 s (under 36,000 s); the same start along both axes plus 1 km more does not fit
    r = small_request();
    r.start_x_m = -5000.0;
    r.start_y_m = 5000.0;
    sil::WorkList far(r);
    ck_assert_int_eq(far.size(), 72);
    r.start_x_m = -5001.0;
    rejects(r, "start beyond 5 km");
    // the run count cap: the default request with 1,000,000 trials is 3 * methods * 81 * 1e6 runs
    r = sil::protocol_request();
    r.trials = 1000000;
    std::string msg;
    try {
        sil::WorkList w(r);
    } catch (const std::invalid_argument& e) {
        msg = e.what();
    }
    const std::string count =
        std::to_string(243000000LL * sil::method_count()) + " runs; a sweep holds at most 2000000";
    ck_assert_msg(msg.find(count) != std::string::npos, "%s", msg.c_str());
    // 2,000,000 runs exactly (8 x 8 grid of one level and method, 31,250 trials) is accepted, and
    // its work list is computed from the index: the object stays small
    r = small_request();
    r.levels = {2};
    r.method_ids = {4};
    r.currents_u_mps = r.currents_v_mps = sil::parse_current_axis("-0.35:0.35:0.1");
    r.trials = 31250;
    sil::WorkList big(r);
    ck_assert_int_eq(big.size(), 2000000);
    ck_assert_int_lt(sizeof(big), 1024);
    for (std::size_t n : {std::size_t{0}, std::size_t{1999999}, std::size_t{1234567}}) {
        std::size_t back = 0;
        ck_assert(big.position_of(big.at(n).key, &back) && back == n);
    }
    ck_assert_int_eq(big.at(1999999).key.trial, 31249);
    r.trials = 31251;
    rejects(r, "2,000,064 runs");
}
END_TEST

int main() {
    return run_suite("sweep_request", {
                                          {"method_names", test_method_names},
                                          {"run_key_parse", test_run_key_parse},
                                          {"axis_range", test_axis_range},
                                          {"axis_list", test_axis_list},
                                          {"protocol_count", test_protocol_count},
                                          {"work_list_keys", test_work_list_keys},
                                          {"request_validation", test_request_validation},
                                      });
}
