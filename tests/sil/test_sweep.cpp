// Check suite of the sweep (sil/src/sweep_*.cpp, results_log.cpp, run_spec_check.cpp): names and
// run keys, current-grid parsing, the lazily computed work list and its identity keying, the
// request's caps, the manifest and its mismatch errors, the results log (torn, corrupt and
// out-of-range events, what is copied aside, resume), the thread pool, per-run logs and the
// command line. Runs use the deterministic fake of sweep_fake_run.hpp, so the suite takes about a second.
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <lcm/eventlog.h>
#include <nlohmann/json.hpp>

#include "sil/run/run_spec_check.hpp"
#include "sil/sweep/results_log.hpp"
#include "sil/sweep/sweep_dir.hpp"
#include "sil/sweep/sweep_engine.hpp"
#include "sil/sweep/sweep_manifest.hpp"
#include "sil/sweep/sweep_request.hpp"
#include "sil/vehicle/law_settings.hpp"
#include "sil/vehicle/methods.hpp"
#include "sweep_cli.hpp"
#include "sweep_fake_run.hpp"

#include <check.h>  // last: it defines a macro named fail

namespace fs = std::filesystem;
using sil::RunKey;
using sil::SweepRequest;
using sweep_test::fake_run;

namespace {

std::string make_tmpdir() {
    const char* base = std::getenv("TMPDIR");
    std::string tmpl = std::string(base != nullptr && *base != '\0' ? base : "/tmp") + "/sil_sweep_test.XXXXXX";
    std::vector<char> buf(tmpl.begin(), tmpl.end());
    buf.push_back('\0');
    ck_assert_ptr_nonnull(mkdtemp(buf.data()));
    return std::string(buf.data());
}

struct TmpDir {
    std::string path = make_tmpdir();
    ~TmpDir() {
        std::error_code ec;
        fs::remove_all(path, ec);
    }
    std::string sub(const std::string& name) const { return (fs::path(path) / name).string(); }
};

// 2 levels x 2 methods x (2 x 3) grid x 3 trials = 72 runs.
SweepRequest small_request() {
    SweepRequest r;
    r.levels = {1, 3};
    r.method_ids = {2, 5};
    r.currents_u_mps = {-0.1, 0.1};
    r.currents_v_mps = {-0.2, 0.0, 0.2};
    r.trials = 3;
    r.start_x_m = -40.0;
    r.start_y_m = 0.0;
    r.start_heading_rad = 0.0;
    return r;
}

sil::SweepOptions quiet_options(const std::string& dir, unsigned jobs = 2) {
    sil::SweepOptions o;
    o.out_dir = dir;
    o.jobs = jobs;
    o.log = nullptr;
    return o;
}

// Encoded bytes of a result with the wall time cleared: what must agree between two sweeps.
std::vector<unsigned char> canonical(const dock::run_result_t& r) {
    dock::run_result_t c = r;
    c.wall_time_s = 0.0;
    std::vector<unsigned char> b(static_cast<std::size_t>(c.getEncodedSize()));
    c.encode(b.data(), 0, static_cast<int>(b.size()));
    return b;
}

struct LogEvent {
    int64_t eventnum;
    int64_t timestamp;
    std::string channel;
    dock::run_result_t result;
};

// Reads a results log with LCM's own reader (independent of sil::scan_results).
std::vector<LogEvent> read_with_lcm(const std::string& path) {
    std::vector<LogEvent> out;
    lcm_eventlog_t* log = lcm_eventlog_create(path.c_str(), "r");
    ck_assert_msg(log != nullptr, "cannot open %s", path.c_str());
    while (lcm_eventlog_event_t* ev = lcm_eventlog_read_next_event(log)) {
        LogEvent e;
        e.eventnum = ev->eventnum;
        e.timestamp = ev->timestamp;
        e.channel.assign(ev->channel, static_cast<std::size_t>(ev->channellen));
        ck_assert_int_eq(e.result.decode(ev->data, 0, ev->datalen), ev->datalen);
        out.push_back(e);
        lcm_eventlog_free_event(ev);
    }
    lcm_eventlog_destroy(log);
    return out;
}

std::map<RunKey, std::vector<unsigned char>> result_set(const std::string& path) {
    std::map<RunKey, std::vector<unsigned char>> set;
    for (const LogEvent& e : read_with_lcm(path)) {
        bool inserted = set.emplace(sil::key_of(e.result), canonical(e.result)).second;
        ck_assert_msg(inserted, "duplicate run %s in %s", sil::to_string(sil::key_of(e.result)).c_str(), path.c_str());
    }
    return set;
}

// The expected result set of a request: fake_run over every work item, computed without the engine.
std::map<RunKey, std::vector<unsigned char>> expected_set(const SweepRequest& r) {
    std::map<RunKey, std::vector<unsigned char>> set;
    const std::size_t nv = r.currents_v_mps.size();
    for (int level : r.levels) {
        for (int m : r.method_ids) {
            for (std::size_t iu = 0; iu < r.currents_u_mps.size(); ++iu) {
                for (std::size_t iv = 0; iv < nv; ++iv) {
                    for (int t = 0; t < r.trials; ++t) {
                        sil::RunSpec s;
                        s.level = level;
                        s.method_id = m;
                        s.current_x_mps = r.currents_u_mps[iu];
                        s.current_y_mps = r.currents_v_mps[iv];
                        s.current_index = static_cast<int>(iu * nv + iv);
                        s.trial = t;
                        s.start_x_m = r.start_x_m;
                        s.start_y_m = r.start_y_m;
                        s.start_heading_rad = r.start_heading_rad;
                        set[RunKey{level, m, s.current_index, t}] = canonical(fake_run(s));
                    }
                }
            }
        }
    }
    return set;
}

std::string read_file(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

void write_file(const std::string& path, const std::string& bytes) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out << bytes;
}

// Byte offsets where each event of a results log starts (header: 4 sync + 8 + 8 + 4 + 4 bytes).
std::vector<std::size_t> event_offsets(const std::string& bytes) {
    std::vector<std::size_t> offs;
    std::size_t p = 0;
    auto be32 = [&](std::size_t at) {
        return (static_cast<uint32_t>(static_cast<unsigned char>(bytes[at])) << 24) |
               (static_cast<uint32_t>(static_cast<unsigned char>(bytes[at + 1])) << 16) |
               (static_cast<uint32_t>(static_cast<unsigned char>(bytes[at + 2])) << 8) |
               static_cast<uint32_t>(static_cast<unsigned char>(bytes[at + 3]));
    };
    while (p + 28 <= bytes.size()) {
        offs.push_back(p);
        p += 28 + be32(p + 20) + be32(p + 24);
    }
    return offs;
}

// The message of the ManifestMismatch a sweep of `r` with the fake run throws ("" when none).
std::string mismatch(const SweepRequest& r, const sil::SweepOptions& o) {
    try {
        sil::run_sweep(r, o, fake_run);
    } catch (const sil::ManifestMismatch& e) {
        return e.what();
    }
    return "";
}

// A string compared with the text it must hold (holds the string: no c_str() of a temporary).
void ck_assert_text(const std::string& got, const std::string& want) {
    ck_assert_msg(got == want, "got '%s', want '%s'", got.c_str(), want.c_str());
}

int run_cli(std::vector<std::string> args, const sil::RunFunction& run = fake_run) {
    std::vector<char*> argv;
    static std::string prog = "dock-sweep";
    argv.push_back(prog.data());
    for (std::string& a : args)
        argv.push_back(a.data());
    argv.push_back(nullptr);
    return sil::sweep_main(static_cast<int>(args.size() + 1), argv.data(), run);
}

}  // namespace

// ---- names and keys -------------------------------------------------------------------------

START_TEST(test_method_names) {
    // design.md: ids 1..7 in the order below.
    const char* names[] = {"pure-pursuit", "pgcc", "cross-track", "fuzzy", "touchdown", "sideslip", "sliding-path"};
    for (int id = 1; id <= 7; ++id) {
        const std::string name = sil::method_name(id);
        ck_assert_str_eq(name.c_str(), names[id - 1]);
        ck_assert_int_eq(sil::method_id(names[id - 1]), id);
    }
    for (int bad : {0, 8, -1}) {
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
    const char* bad[] = {"3:pgcc:40",   "4:pgcc:0:0", "0:pgcc:0:0", "1:nope:0:0",
                         "1:pgcc:-1:0", "1:pgcc:0:x", "",           "1:8:0:0"};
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
    // 9 x 9 currents x 50 trials x 7 methods x 3 levels = 81 * 50 * 7 * 3 = 4050 * 21 = 85,050.
    ck_assert_int_eq(p.grid_size(), 81);
    ck_assert_int_eq(p.run_count(), 85050);
    ck_assert_int_eq(sil::WorkList(p).size(), 85050);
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
    // the run count cap: the default request with 1,000,000 trials is 3 * 7 * 81 * 1e6 runs
    r = sil::protocol_request();
    r.trials = 1000000;
    std::string msg;
    try {
        sil::WorkList w(r);
    } catch (const std::invalid_argument& e) {
        msg = e.what();
    }
    ck_assert_msg(msg.find("1701000000 runs; a sweep holds at most 2000000") != std::string::npos, "%s", msg.c_str());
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
    ck_assert(sil::request_differences(sil::parse_manifest(just_ok), small_request()).empty());  // 16 levels: read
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
    const sil::LawSetting a = sil::parse_law_setting("pure-pursuit.lookahead_m=20");
    ck_assert_int_eq(a.method_id, 1);
    ck_assert_int_eq(a.index, 1);
    ck_assert(a.value == 20.0f);
    ck_assert_text(sil::law_setting_text(a), "pure-pursuit.lookahead_m=20");
    // normalised: the last setting of a parameter wins, defaults dropped, method then table order
    std::vector<sil::LawSetting> in = {
        sil::parse_law_setting("sliding-path.sigma=0.25"), sil::parse_law_setting("pure-pursuit.lookahead_m=3"),
        sil::parse_law_setting("sliding-path.lookahead_m=7.5"), sil::parse_law_setting("pure-pursuit.lookahead_m=20"),
        sil::parse_law_setting("sliding-path.srg_max_ratio=0.5")};  // its default
    const std::vector<sil::LawSetting> n = sil::normalise_law_settings(in);
    ck_assert_text(sil::law_settings_text(n),
                   "pure-pursuit.lookahead_m=20;sliding-path.lookahead_m=7.5;sliding-path.sigma=0.25");
    // values print so that they parse back to the same float: 0.1f is 0.100000001490116...
    const sil::LawSetting f = sil::parse_law_setting("sliding-path.sigma=0.1");
    ck_assert_text(sil::law_setting_text(f), "sliding-path.sigma=0.1");
    ck_assert(sil::parse_law_setting(sil::law_setting_text(f)).value == f.value);
    // the manifest keeps the list; a resume with other settings is another sweep
    SweepRequest r = small_request();
    r.method_ids = {1, 7};
    r.law_settings = n;
    SweepRequest back = sil::parse_manifest(sil::manifest_json(r));
    ck_assert_text(sil::law_settings_text(back.law_settings), sil::law_settings_text(n).c_str());
    ck_assert(sil::manifest_json(r).find("\"pure-pursuit.lookahead_m=20\",") != std::string::npos);
    SweepRequest other = r;
    other.law_settings = {sil::parse_law_setting("pure-pursuit.lookahead_m=21")};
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
        {"method id 9", docked, [](dock::run_result_t& x) { x.method_id = 9; }, "method id 9 is not 1..7"},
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

START_TEST(test_foreign_run_in_log) {
    // Defect 1: a results log that is not one of this sweep's (its first event another sweep's
    // run, or on another channel, or the file a link) is refused with nothing touched
    TmpDir tmp;
    const std::string dir = tmp.sub("s");
    SweepRequest r = small_request();
    sil::run_sweep(r, quiet_options(dir), fake_run);
    SweepRequest elsewhere = r;
    elsewhere.start_x_m = -50.0;
    sil::run_sweep(elsewhere, quiet_options(tmp.sub("other")), fake_run);
    const std::string foreign = read_file(tmp.sub("other") + "/results.lcmlog");
    write_file(dir + "/results.lcmlog", foreign);
    std::string msg = mismatch(r, quiet_options(dir));
    ck_assert_msg(msg.find("not at the manifest's start at byte 0") != std::string::npos, "message: %s", msg.c_str());
    ck_assert(read_file(dir + "/results.lcmlog") == foreign);

    // a run log of one run (first event on PLANT_TRUTH), as a file and through a link
    const std::string run_log = tmp.sub("run.lcmlog");
    {
        lcm_eventlog_t* l = lcm_eventlog_create(run_log.c_str(), "w");
        std::string channel = "PLANT_TRUTH", data(120, 'x');
        lcm_eventlog_event_t ev{};
        ev.channellen = static_cast<int32_t>(channel.size());
        ev.datalen = static_cast<int32_t>(data.size());
        ev.channel = channel.data();
        ev.data = data.data();
        lcm_eventlog_write_event(l, &ev);
        lcm_eventlog_destroy(l);
    }
    const std::string run_bytes = read_file(run_log);
    fs::copy_file(run_log, dir + "/results.lcmlog", fs::copy_options::overwrite_existing);
    msg = mismatch(r, quiet_options(dir));
    ck_assert_msg(msg.find("event on channel 'PLANT_TRUTH', not RUN_RESULT at byte 0") != std::string::npos, "%s",
                  msg.c_str());
    ck_assert(read_file(dir + "/results.lcmlog") == run_bytes);
    fs::remove(dir + "/results.lcmlog");
    fs::create_symlink(run_log, dir + "/results.lcmlog");
    msg = mismatch(r, quiet_options(dir));
    ck_assert_msg(msg.find("is a symbolic link") != std::string::npos, "%s", msg.c_str());
    ck_assert(read_file(run_log) == run_bytes);
    ck_assert(fs::is_symlink(dir + "/results.lcmlog"));
    // --force-new does not follow or move the link either
    sil::SweepOptions o = quiet_options(dir);
    o.force_new = true;
    bool refused = false;
    try {
        sil::run_sweep(r, o, fake_run);
    } catch (const sil::ManifestMismatch&) {
        refused = true;
    }
    ck_assert(refused && fs::is_symlink(dir + "/results.lcmlog") && read_file(run_log) == run_bytes);
    // a link as manifest.json is refused the same way
    fs::remove(dir + "/results.lcmlog");
    fs::rename(dir + "/manifest.json", tmp.sub("m.json"));
    fs::create_symlink(tmp.sub("m.json"), dir + "/manifest.json");
    refused = false;
    try {
        sil::run_sweep(r, quiet_options(dir), fake_run);
    } catch (const sil::ManifestMismatch& e) {
        refused = std::string(e.what()).find("symbolic link") != std::string::npos;
    }
    ck_assert(refused);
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

START_TEST(test_directory_lock) {
    // a second sweep on a directory that one is working in is refused
    TmpDir tmp;
    const std::string dir = tmp.sub("s");
    SweepRequest r = small_request();
    std::atomic<int> refused{0};
    std::atomic<bool> tried{false};
    auto nested = [&](const sil::RunSpec& s) {
        if (!tried.exchange(true)) {
            try {
                sil::run_sweep(r, quiet_options(dir), fake_run);
            } catch (const std::runtime_error& e) {
                if (std::string(e.what()).find("another dock-sweep") != std::string::npos) ++refused;
            }
        }
        return fake_run(s);
    };
    sil::SweepSummary s = sil::run_sweep(r, quiet_options(dir, 1), nested);
    ck_assert_int_eq(refused.load(), 1);
    ck_assert_int_eq(s.remaining, 0);
}
END_TEST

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

static Suite* sweep_suite() {
    Suite* s = suite_create("sweep");
    struct {
        const char* name;
        const TTest* test;
    } cases[] = {
        {"method_names", test_method_names},
        {"run_key_parse", test_run_key_parse},
        {"axis_range", test_axis_range},
        {"axis_list", test_axis_list},
        {"protocol_count", test_protocol_count},
        {"work_list_keys", test_work_list_keys},
        {"request_validation", test_request_validation},
        {"manifest_roundtrip", test_manifest_roundtrip},
        {"manifest_deep_nesting", test_manifest_deep_nesting},
        {"manifest_mismatch_error", test_manifest_mismatch_error},
        {"law_settings", test_law_settings},
        {"full_sweep_and_rerun", test_full_sweep_and_rerun},
        {"jobs_give_same_results", test_jobs_give_same_results},
        {"stop_and_resume", test_stop_and_resume},
        {"torn_tail_mid_payload", test_torn_tail_mid_payload},
        {"torn_tail_mid_header", test_torn_tail_mid_header},
        {"clean_cut_between_events", test_clean_cut_between_events},
        {"corrupt_event_in_the_middle", test_corrupt_event_in_the_middle},
        {"out_of_range_fields", test_out_of_range_fields},
        {"reader_contract_fixtures", test_reader_contract_fixtures},
        {"foreign_run_in_log", test_foreign_run_in_log},
        {"schema1_log_refused", test_schema1_log_refused},
        {"run_error_stops_and_resumes", test_run_error_stops_and_resumes},
        {"thread_init_failure", test_thread_init_failure},
        {"progress_and_messages", test_progress_and_messages},
        {"per_run_logs", test_per_run_logs},
        {"directory_lock", test_directory_lock},
        {"cli_errors", test_cli_errors},
        {"cli_sweep_resume_mismatch", test_cli_sweep_resume_mismatch},
    };
    for (const auto& c : cases) {
        TCase* tc = tcase_create(c.name);
        tcase_set_timeout(tc, 60);
        tcase_add_test(tc, c.test);
        suite_add_tcase(s, tc);
    }
    return s;
}

int main() {
    SRunner* sr = srunner_create(sweep_suite());
    srunner_run_all(sr, CK_NORMAL);
    int failed = srunner_ntests_failed(sr);
    srunner_free(sr);
    return failed == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
