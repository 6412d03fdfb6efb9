// The results log's reader and writer: see sil/sweep/results_log.hpp.
#include "sil/sweep/results_log.hpp"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <stdexcept>
#include <sys/stat.h>
#include <unistd.h>

#include "sil/base/text.hpp"
#include "sil/sweep/sweep_dir.hpp"

namespace sil {

const char* const kResultsChannel = "RUN_RESULT";

namespace {

using namespace results_log;

std::uint64_t be(const unsigned char* p, int n) {
    std::uint64_t v = 0;
    for (int i = 0; i < n; ++i)
        v = (v << 8) | p[i];
    return v;
}

void put_be(std::vector<unsigned char>* out, std::uint64_t v, int n) {
    for (int i = n - 1; i >= 0; --i)
        out->push_back(static_cast<unsigned char>(v >> (8 * i)));
}

// The position of the next sync word at or after `from`, or size.
std::size_t next_sync(const unsigned char* d, std::size_t size, std::size_t from) {
    const unsigned char s[4] = {0xED, 0xA1, 0xDA, 0x01};
    for (std::size_t i = from; i + 4 <= size; ++i) {
        if (d[i] == s[0] && std::memcmp(d + i, s, 4) == 0) return i;
    }
    return size;
}

}  // namespace

ResultsLogScan scan_results(const unsigned char* d, std::size_t size, const std::string& name, const WorkList* work,
                            const ResultVisitor& visit) {
    const ResultLimits& limits = result_limits();
    ResultsLogScan scan;
    scan.file_bytes = static_cast<std::int64_t>(size);
    std::size_t pos = 0;
    while (pos < size) {
        std::string problem;
        bool torn = false;
        std::size_t total = 0;
        const unsigned char* h = d + pos;
        const std::size_t left = size - pos;
        if (left < kHeaderBytes) {
            const unsigned char sync[4] = {0xED, 0xA1, 0xDA, 0x01};
            torn = next_sync(d, size, pos + 1) == size && std::memcmp(h, sync, std::min<std::size_t>(left, 4)) == 0;
            problem = "torn event header (" + std::to_string(left) + " of " + std::to_string(kHeaderBytes) + " bytes)";
        } else if (be(h, 4) != kSyncWord) {
            problem = "bad sync word";
        } else {
            const auto chan_len = static_cast<std::int32_t>(be(h + 20, 4));
            const auto data_len = static_cast<std::int32_t>(be(h + 24, 4));
            if (chan_len <= 0 || chan_len > limits.max_channel_bytes || data_len < 0 ||
                data_len > limits.max_data_bytes) {
                problem = "implausible event lengths (channel " + std::to_string(chan_len) + ", data " +
                          std::to_string(data_len) + ")";
            } else {
                total = kHeaderBytes + static_cast<std::size_t>(chan_len) + static_cast<std::size_t>(data_len);
                const unsigned char* payload = h + kHeaderBytes + chan_len;
                const std::string channel(
                    reinterpret_cast<const char*>(h + kHeaderBytes),
                    std::min<std::size_t>(static_cast<std::size_t>(chan_len), left - kHeaderBytes));
                if (left < total) {
                    torn = next_sync(d, size, pos + 1) == size &&
                           std::string(kResultsChannel).compare(0, channel.size(), channel) == 0;
                    problem = "torn event (" + std::to_string(left) + " of " + std::to_string(total) + " bytes)";
                } else if (channel != kResultsChannel) {
                    problem = "event on channel '" + printable(channel) + "', not " + kResultsChannel;
                } else if (data_len >= 8 && be(payload, 8) == limits.schema1_fingerprint) {
                    throw std::runtime_error(name +
                                             ": a schema 1 results log (written by an older dock-sweep, before the "
                                             "entrance recorded the vehicle's {B} pose); this build reads schema " +
                                             std::to_string(limits.schema_version) +
                                             ": use another --out directory (the file is left as it is)");
                } else if (data_len >= 8 && be(payload, 8) == limits.schema2_fingerprint) {
                    throw std::runtime_error(name +
                                             ": a schema 2 results log (written by an older dock-sweep, before the "
                                             "run result recorded its attempts and thruster effort); this build reads "
                                             "schema " +
                                             std::to_string(limits.schema_version) +
                                             ": use another --out directory (the file is left as it is)");
                } else {
                    dock::run_result_t r;
                    int used = -1;
                    try {  // the generated decoder throws on some damaged string lengths (0: assign(p, -1))
                        used = r.decode(payload, 0, data_len);
                    } catch (const std::exception&) {
                        used = -1;
                    }
                    if (used != data_len) {
                        problem = "event does not decode as dock.run_result_t";
                    } else {
                        problem = check_result_fields(r);
                        std::size_t position = 0;
                        if (problem.empty() && work != nullptr) problem = check_result_against(r, *work, &position);
                        if (problem.empty()) {
                            if (pos == 0) scan.first_event_valid = true;
                            ++scan.valid_events;
                            if (visit)
                                visit(r, position, static_cast<std::int64_t>(pos), static_cast<std::int64_t>(total));
                            pos += total;
                            continue;
                        }
                    }
                }
            }
        }
        // An invalid event: the damaged range runs to the next sync word (or the end).
        const std::size_t next = next_sync(d, size, pos + 1);
        DamagedRange range;
        range.offset = static_cast<std::int64_t>(pos);
        range.bytes = static_cast<std::int64_t>(next - pos);
        range.reason = problem;
        if (pos == 0) {
            scan.first_event_problem = problem;
            scan.torn_only = torn;
        }
        scan.damaged.push_back(range);
        pos = next;
    }
    return scan;
}

ResultsLogScan scan_results_file(const std::string& path, const WorkList* work, const ResultVisitor& visit) {
    if (check_plain_file(path) == PathKind::Missing) return ResultsLogScan{};
    const MappedFile file(path);
    const std::string name = path.substr(path.find_last_of('/') == std::string::npos ? 0 : path.find_last_of('/') + 1);
    return scan_results(file.data(), file.size(), name, work, visit);
}

std::vector<unsigned char> encode_result_event(const dock::run_result_t& r, std::int64_t event_number) {
    const int size = r.getEncodedSize();
    const std::string channel = kResultsChannel;
    std::vector<unsigned char> out;
    out.reserve(kHeaderBytes + channel.size() + static_cast<std::size_t>(size));
    put_be(&out, kSyncWord, 4);
    put_be(&out, static_cast<std::uint64_t>(event_number), 8);
    put_be(&out, static_cast<std::uint64_t>(event_number), 8);  // timestamp: completion sequence number
    put_be(&out, channel.size(), 4);
    put_be(&out, static_cast<std::uint64_t>(size), 4);
    out.insert(out.end(), channel.begin(), channel.end());
    const std::size_t at = out.size();
    out.resize(at + static_cast<std::size_t>(size));
    if (r.encode(out.data() + at, 0, size) != size) throw std::runtime_error("cannot encode a run_result_t");
    return out;
}

ResultsWriter::ResultsWriter(int fd, const std::string& path, std::int64_t existing_events)
    : fd_(fd), path_(path), next_(existing_events) {}

ResultsWriter::~ResultsWriter() {
    if (fd_ >= 0) ::close(fd_);
}

void ResultsWriter::write(const dock::run_result_t& r) {
    const std::vector<unsigned char> ev = encode_result_event(r, next_);
    pending_.insert(pending_.end(), ev.begin(), ev.end());
    ++next_;
    ++pending_events_;
}

void ResultsWriter::sync() {
    struct stat st {};
    if (::fstat(fd_, &st) != 0) throw std::runtime_error(path_ + ": cannot stat: " + std::strerror(errno));
    const off_t start = st.st_size;  // O_APPEND: the batch goes here
    std::size_t done = 0;
    while (done < pending_.size()) {
        const ssize_t k = ::write(fd_, pending_.data() + done, pending_.size() - done);
        if (k < 0 && errno == EINTR) continue;
        if (k <= 0) {
            const std::string why = k < 0 ? std::strerror(errno) : "nothing written";
            // Our own partly written batch: cut it at once, so that no torn event of ours stays.
            const bool cut = ::ftruncate(fd_, start) == 0 && ::fsync(fd_) == 0;
            const std::size_t events = static_cast<std::size_t>(pending_events_);
            next_ -= pending_events_;
            pending_events_ = 0;
            pending_.clear();
            throw std::runtime_error(path_ + ": write error: " + why + " (" + std::to_string(events) +
                                     " results not written; " +
                                     (cut ? "the " + std::to_string(done) +
                                                " bytes of them already written were cut, "
                                                "the log ends at its last whole event"
                                          : "the partly written bytes could not be cut: the next run cuts them") +
                                     ")");
        }
        done += static_cast<std::size_t>(k);
    }
    pending_.clear();
    pending_events_ = 0;
    if (::fsync(fd_) != 0) throw std::runtime_error(path_ + ": fsync error: " + std::strerror(errno));
}

}  // namespace sil
