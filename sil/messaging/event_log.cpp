// A run's LCM event log: see sil/messaging/event_log.hpp.
#include "sil/messaging/event_log.hpp"

#include <cstdio>
#include <stdexcept>

namespace sil {

EventLogWriter::EventLogWriter(const std::string& path) : log_(path, "w"), path_(path) {
    if (!log_.good()) {
        throw std::runtime_error("cannot open event log '" + path + "' for writing");
    }
}

void EventLogWriter::on_event(const lcm::ReceiveBuffer* rb, const std::string& channel) {
    lcm::LogEvent ev;
    ev.eventnum = 0;  // numbered by the writer
    ev.timestamp = utime_;
    ev.channel = channel;
    ev.datalen = static_cast<int32_t>(rb->data_size);
    ev.data = rb->data;
    if (log_.writeEvent(&ev) != 0) {
        failed_ = true;
    }
}

void EventLogWriter::finish() {
    if (failed_) {
        throw std::runtime_error("writing event log '" + path_ + "' failed");
    }
    if (std::fflush(log_.getFilePtr()) != 0) {
        throw std::runtime_error("flushing event log '" + path_ + "' failed");
    }
}

}  // namespace sil
