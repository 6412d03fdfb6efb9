// Shared fixtures of the sweep's Check suites (test_sweep_request.cpp, test_sweep_manifest.cpp,
// test_results_log.cpp, test_sweep_dir.cpp, test_sweep_engine.cpp, test_sweep_cli.cpp): a
// temporary directory, the small 72-run request, quiet options, result sets read with LCM's own
// reader and computed without the engine, file helpers, and the suites' common main. Runs use the
// deterministic fake of sweep_fake_run.hpp.
#pragma once

#include <sys/stat.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <map>
#include <string>
#include <vector>

#include <lcm/eventlog.h>

#include "sil/sweep/sweep_engine.hpp"
#include "sil/sweep/sweep_request.hpp"
#include "sweep_cli.hpp"
#include "sweep_fake_run.hpp"
#include "tmp_dir.hpp"

#include <check.h>  // last: it defines a macro named fail

namespace sweep_test {

namespace fs = std::filesystem;
using sil::RunKey;
using sil::SweepRequest;

using sil_test::make_tmpdir;
using sil_test::TmpDir;

// 2 levels x 2 methods x (2 x 3) grid x 3 trials = 72 runs.
inline SweepRequest small_request() {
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

inline sil::SweepOptions quiet_options(const std::string& dir, unsigned jobs = 2) {
    sil::SweepOptions o;
    o.out_dir = dir;
    o.jobs = jobs;
    o.log = nullptr;
    return o;
}

// Encoded bytes of a result with the wall time cleared: what must agree between two sweeps.
inline std::vector<unsigned char> canonical(const dock::run_result_t& r) {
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
inline std::vector<LogEvent> read_with_lcm(const std::string& path) {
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

inline std::map<RunKey, std::vector<unsigned char>> result_set(const std::string& path) {
    std::map<RunKey, std::vector<unsigned char>> set;
    for (const LogEvent& e : read_with_lcm(path)) {
        bool inserted = set.emplace(sil::key_of(e.result), canonical(e.result)).second;
        ck_assert_msg(inserted, "duplicate run %s in %s", sil::to_string(sil::key_of(e.result)).c_str(), path.c_str());
    }
    return set;
}

// The expected result set of a request: fake_run over every work item, computed without the engine.
inline std::map<RunKey, std::vector<unsigned char>> expected_set(const SweepRequest& r) {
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

inline std::string read_file(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

inline void write_file(const std::string& path, const std::string& bytes) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out << bytes;
}

// Byte offsets where each event of a results log starts (header: 4 sync + 8 + 8 + 4 + 4 bytes).
inline std::vector<std::size_t> event_offsets(const std::string& bytes) {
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
inline std::string mismatch(const SweepRequest& r, const sil::SweepOptions& o) {
    try {
        sil::run_sweep(r, o, fake_run);
    } catch (const sil::ManifestMismatch& e) {
        return e.what();
    }
    return "";
}

// A string compared with the text it must hold (holds the string: no c_str() of a temporary).
inline void ck_assert_text(const std::string& got, const std::string& want) {
    ck_assert_msg(got == want, "got '%s', want '%s'", got.c_str(), want.c_str());
}

inline int run_cli(std::vector<std::string> args, const sil::RunFunction& run = fake_run) {
    std::vector<char*> argv;
    static std::string prog = "dock-sweep";
    argv.push_back(prog.data());
    for (std::string& a : args)
        argv.push_back(a.data());
    argv.push_back(nullptr);
    return sil::sweep_main(static_cast<int>(args.size() + 1), argv.data(), run);
}

/// One Check case of a suite: its name and its test.
struct Case {
    const char* name;
    const TTest* test;
};

/// Runs a suite of one TCase per case (60 s each); the exit status of main.
inline int run_suite(const char* suite_name, std::initializer_list<Case> cases) {
    Suite* s = suite_create(suite_name);
    for (const Case& c : cases) {
        TCase* tc = tcase_create(c.name);
        tcase_set_timeout(tc, 60);
        tcase_add_test(tc, c.test);
        suite_add_tcase(s, tc);
    }
    SRunner* sr = srunner_create(s);
    srunner_run_all(sr, CK_NORMAL);
    const int failed = srunner_ntests_failed(sr);
    srunner_free(sr);
    return failed == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}

}  // namespace sweep_test
