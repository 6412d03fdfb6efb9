// A run's LCM event log (docs/sil-loop.md, "Event log and determinism"): every event on the bus,
// stamped with the simulated time, written with the event-log API (not the file:// provider, which
// would stamp wall-clock time).
#pragma once

#include <cstdint>
#include <string>

#include <lcm/lcm-cpp.hpp>

namespace sil {

class EventLogWriter {
  public:
    /// Opens (truncates) path; throws std::runtime_error when it cannot.
    explicit EventLogWriter(const std::string& path);
    /// The stamp of the events written from now on [us of simulated time].
    void set_time(std::int64_t utime) { utime_ = utime; }
    /// Raw subscriber for lcm::LCM::subscribe(".*", &EventLogWriter::on_event, this).
    void on_event(const lcm::ReceiveBuffer* rb, const std::string& channel);
    /// Flushes; throws std::runtime_error if any write or the flush failed.
    void finish();

  private:
    lcm::LogFile log_;
    std::string path_;
    std::int64_t utime_ = 0;
    bool failed_ = false;
};

}  // namespace sil
