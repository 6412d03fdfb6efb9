// A run's LCM event log (docs/sil-loop.md, "Event log and determinism"): every event on the bus,
// stamped with the simulated time, written with the event-log API (not the file:// provider, which
// would stamp wall-clock time) under the write rule (sil/base/safe_write.hpp): into a fresh
// temporary file beside the log's path, renamed into place by finish(). A link at the path, or a
// file one of the run's inputs resolves to, is refused before anything is written; a run that
// ends without finish() (an error) leaves the old file, if any, as it was and no temporary.
#pragma once

#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include <lcm/eventlog.h>
#include <lcm/lcm-cpp.hpp>

#include "sil/base/safe_write.hpp"

namespace sil {

class EventLogWriter {
  public:
    /// Starts the log of `path`; `inputs`: files the log may not replace. Throws OutputRefused
    /// (the rule) or std::runtime_error when it cannot.
    explicit EventLogWriter(const std::string& path, const std::vector<std::string>& inputs = {});
    ~EventLogWriter();
    EventLogWriter(const EventLogWriter&) = delete;
    EventLogWriter& operator=(const EventLogWriter&) = delete;
    /// The stamp of the events written from now on [us of simulated time].
    void set_time(std::int64_t utime) { utime_ = utime; }
    /// Raw subscriber for lcm::LCM::subscribe(".*", &EventLogWriter::on_event, this).
    void on_event(const lcm::ReceiveBuffer* rb, const std::string& channel);
    /// Flushes, fsyncs and renames the log into place; throws std::runtime_error if any write,
    /// the flush or the rename failed.
    void finish();

  private:
    std::unique_ptr<OutputFile> out_;
    std::FILE* file_ = nullptr;
    lcm_eventlog_t log_{};
    std::string path_;
    std::int64_t utime_ = 0;
    bool failed_ = false;
};

}  // namespace sil
