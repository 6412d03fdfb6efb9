// A fast, deterministic stand-in for sil::run_one, used by the sweep tests (test_sweep.cpp and the
// dock-sweep-fake program of the kill/resume script). Every field is a function of the spec,
// except wall_time_s (measured, like the real one). With spec.log_path set it writes a one-event
// LCM log there through the run's own log writer (sil::EventLogWriter, under the write rule), so
// that the per-run log options can be checked.
#pragma once

#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include <lcm/eventlog.h>

#include "sil/messaging/event_log.hpp"
#include "sil/run/outcome.hpp"
#include "sil/run/run.hpp"
#include "sil/run/settings.hpp"
#include "sil/sensing/sensing_settings.hpp"
#include "sil/sweep/sweep_request.hpp"
#include "sil/vehicle/methods.hpp"

namespace sweep_test {

inline std::uint64_t splitmix64(std::uint64_t x) {
    x += 0x9E3779B97F4A7C15ull;
    x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
    x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
    return x ^ (x >> 31);
}

inline std::uint64_t bits_of(double v) {
    std::uint64_t b = 0;
    std::memcpy(&b, &v, sizeof b);
    return b;
}

inline dock::run_result_t fake_run(const sil::RunSpec& s) {
    const auto t0 = std::chrono::steady_clock::now();
    if (s.level < 1 || s.level > 3) throw std::invalid_argument("fake_run: bad level");
    dock::run_result_t r{};
    r.schema_version = static_cast<int16_t>(sil::kRunResultSchemaVersion);
    r.attempts = 1;
    r.thruster_effort_ns = 40.0 * std::fabs(s.start_x_m);
    r.method = sil::method_name(s.method_id);
    r.method_id = static_cast<int8_t>(s.method_id);
    r.level = static_cast<int8_t>(s.level);
    r.current_x_mps = s.current_x_mps;
    r.current_y_mps = s.current_y_mps;
    r.current_index = static_cast<int16_t>(s.current_index);
    r.trial = s.trial;
    std::uint64_t h =
        splitmix64(static_cast<std::uint64_t>(s.level) * 1000003u + static_cast<std::uint64_t>(s.method_id));
    h = splitmix64(h ^ static_cast<std::uint64_t>(s.current_index) * 7919u);
    h = splitmix64(h ^ static_cast<std::uint64_t>(s.trial));
    h = splitmix64(h ^ bits_of(s.current_x_mps));
    h = splitmix64(h ^ bits_of(s.current_y_mps));
    h = splitmix64(h ^ bits_of(s.start_x_m) ^ (bits_of(s.start_y_m) << 1) ^ (bits_of(s.start_heading_rad) << 2));
    r.seed = static_cast<int64_t>(h >> 1);
    r.dock_speed_mps = s.level == 3 ? 0.3 : 1.0;
    r.start_x_m = s.start_x_m;
    r.start_y_m = s.start_y_m;
    r.start_heading_rad = s.start_heading_rad;
    r.law_settings = sil::settings_text(s.law_settings);
    r.station_estimate = (s.level == 1 || sil::sensing_config(s.law_settings).information ==
                                              static_cast<int>(sil::NavigationInformation::Truth))
                             ? "truth"
                             : s.station_estimate;
    int outcome = ((h >> 8) % 10u) < 6u ? 0 : 1 + static_cast<int>((h >> 16) % 4u);
    r.outcome = static_cast<int8_t>(outcome);
    r.outcome_name = sil::kOutcomeNames[outcome];
    r.mouth_crossed = outcome == 2 ? 0 : 1;
    r.mouth_time_s = r.mouth_crossed ? std::fabs(s.start_x_m) / r.dock_speed_mps : 0.0;
    if (r.mouth_crossed) {  // a section not crossed keeps all its fields 0 (results_log.hpp)
        r.mouth_nose_x_m = -1.0;
        r.mouth_nose_y_m = static_cast<double>(static_cast<int>((h >> 24) % 2001u) - 1000) * 1e-3;
        r.mouth_heading_rad = static_cast<double>(static_cast<int>((h >> 36) % 2001u) - 1000) * 1e-4;
        r.mouth_speed_mps = r.dock_speed_mps;
    }
    r.throat_crossed = outcome == 0 ? 1 : 0;
    r.throat_time_s = r.throat_crossed ? r.mouth_time_s + 1.0 : 0.0;
    r.vehicle_mass_kg = 52.0;
    r.sim_time_s = r.mouth_time_s + 2.0;
    r.time_limit_s = 2.0 * std::fabs(s.start_x_m) / r.dock_speed_mps;
    r.final_x_m = 0.0;
    r.final_y_m = static_cast<double>(static_cast<int>((h >> 24) % 2001u) - 1000) * 1e-3;
    r.final_heading_rad = static_cast<double>(static_cast<int>((h >> 36) % 2001u) - 1000) * 1e-4;
    if (!s.log_path.empty()) {
        sil::EventLogWriter log(s.log_path, {s.pil.firmware_path});
        std::vector<unsigned char> buf(static_cast<std::size_t>(r.getEncodedSize()));
        r.encode(buf.data(), 0, static_cast<int>(buf.size()));
        lcm::ReceiveBuffer rb{};
        rb.data = buf.data();
        rb.data_size = static_cast<std::uint32_t>(buf.size());
        log.set_time(static_cast<int64_t>(r.sim_time_s * 1e6));
        log.on_event(&rb, "RUN_RESULT");
        log.finish();
    }
    r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() + 1e-9;
    return r;
}

}  // namespace sweep_test
