// Shared fixtures of the loop's Check suites (test_run.cpp, test_run_log.cpp, test_run_rules.cpp):
// pi, a temporary log path, a file's bytes, an event log read with lcm::LogFile and its messages
// decoded, and a protocol run's spec by method and level.
#pragma once

#include <unistd.h>

#include <cstdint>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <lcm/lcm-cpp.hpp>

#include "sil/run/run.hpp"

#include <check.h>  // last: its macros clash with <fstream> when included before it

namespace run_test {

constexpr double kPi = 3.14159265358979323846;

inline std::string temp_path(const std::string& tag) {
    return "test_run_" + tag + "_" + std::to_string(static_cast<long>(getpid())) + ".lcmlog";
}

inline std::vector<char> file_bytes(const std::string& path) {
    std::ifstream f(path, std::ios::binary);
    return std::vector<char>((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
}

struct Event {
    int64_t timestamp;
    std::string channel;
    std::vector<uint8_t> data;
};

inline std::vector<Event> read_log(const std::string& path) {
    lcm::LogFile log(path, "r");
    ck_assert_msg(log.good(), "cannot open %s", path.c_str());
    std::vector<Event> out;
    for (const lcm::LogEvent* e = log.readNextEvent(); e != nullptr; e = log.readNextEvent()) {
        const auto* p = static_cast<const uint8_t*>(e->data);
        out.push_back(Event{e->timestamp, e->channel, std::vector<uint8_t>(p, p + e->datalen)});
    }
    return out;
}

template <class Msg> Msg decode(const Event& e) {
    Msg m;
    const int n = m.decode(e.data.data(), 0, static_cast<int>(e.data.size()));
    ck_assert_int_eq(n, static_cast<int>(e.data.size()));
    return m;
}

inline sil::RunSpec spec_of(int method, int level, double x0 = -300.0) {
    sil::RunSpec s;
    s.method_id = method;
    s.level = level;
    s.start_x_m = x0;
    s.current_index = 40;  // the protocol grid's (0, 0)
    return s;
}

}  // namespace run_test
