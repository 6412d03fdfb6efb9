// A run's LCM event log: see sil/messaging/event_log.hpp.
#include "sil/messaging/event_log.hpp"

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <unistd.h>

namespace sil {

EventLogWriter::EventLogWriter(const std::string& path, const std::vector<std::string>& inputs)
    : out_(new OutputFile(path, inputs)), path_(path) {
    const int fd = out_->release_fd();
    file_ = ::fdopen(fd, "wb");
    if (file_ == nullptr) {
        const std::string why = std::strerror(errno);
        ::close(fd);
        throw std::runtime_error("cannot open event log '" + path + "' for writing: " + why);
    }
    log_.f = file_;  // lcm_eventlog_t is public: LCM's writer on a stream of ours (no path reopened)
    log_.eventcount = 0;
}

EventLogWriter::~EventLogWriter() {
    if (file_ != nullptr) std::fclose(file_);  // not finished: out_ removes the temporary
}

void EventLogWriter::on_event(const lcm::ReceiveBuffer* rb, const std::string& channel) {
    lcm_eventlog_event_t ev{};
    ev.eventnum = 0;  // numbered by the writer
    ev.timestamp = utime_;
    ev.channellen = static_cast<int32_t>(channel.size());
    ev.datalen = static_cast<int32_t>(rb->data_size);
    ev.channel = const_cast<char*>(channel.c_str());
    ev.data = rb->data;
    if (lcm_eventlog_write_event(&log_, &ev) != 0) {
        failed_ = true;
    }
}

void EventLogWriter::finish() {
    if (failed_) {
        throw std::runtime_error("writing event log '" + path_ + "' failed");
    }
    std::FILE* f = file_;
    file_ = nullptr;
    const bool flushed = std::fflush(f) == 0 && ::fsync(::fileno(f)) == 0;
    if (std::fclose(f) != 0 || !flushed) {
        throw std::runtime_error("flushing event log '" + path_ + "' failed");
    }
    out_->commit();
}

}  // namespace sil
