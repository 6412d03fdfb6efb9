// The results log of a sweep (DIR/results.lcmlog): an LCM event log with one RUN_RESULT event per
// finished run. The reader checks every event (framing, type, every field, and the request of the
// manifest) and finds the damaged byte ranges without giving up at the first one; the writer
// appends events in LCM's event-log format. docs/sweep.md, "Reading back", states the contract
// that the Python tools (tools/src/libdock_tools/logio.py) implement as well; the field limits
// both apply are one table (sil/sweep/result_limits.hpp, formats/run_result_limits.json).
#pragma once

#include <cstdint>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include <dock/run_result_t.hpp>

#include "sil/sweep/result_limits.hpp"  // check_result_fields, check_result_against
#include "sil/sweep/sweep_request.hpp"

namespace sil {

/// The results log's channel.
extern const char* const kResultsChannel;

namespace results_log {
constexpr std::uint32_t kSyncWord = 0xEDA1DA01u;  ///< LCM event-log sync word
constexpr std::size_t kHeaderBytes = 28;          ///< sync, event number, timestamp, channel and data lengths
// The channel and payload length limits and the schema 1 fingerprint: result_limits() (the table).
}  // namespace results_log

/// A byte range of the log that is not a valid event.
struct DamagedRange {
    std::int64_t offset = 0;  ///< first byte
    std::int64_t bytes = 0;   ///< length (to the next sync word, or to the end of the file)
    std::string reason;       ///< "torn event (100 of 301 bytes)", "outcome code 99 is not 0..7", ...
};

/// What reading a results log found.
struct ResultsLogScan {
    std::int64_t file_bytes = 0;        ///< length of the file
    std::int64_t valid_events = 0;      ///< events that passed every check
    std::vector<DamagedRange> damaged;  ///< in file order; a range ending at file_bytes is the tail
    bool first_event_valid = false;     ///< the event at byte 0 passed every check
    bool torn_only = false;             ///< the whole file is one event torn by a stopped writer
    std::string first_event_problem;    ///< why the event at byte 0 failed
    /// True when the last damaged range runs to the end of the file (a torn or damaged tail).
    bool tail_damaged() const { return !damaged.empty() && damaged.back().offset + damaged.back().bytes == file_bytes; }
    /// True when damage lies before the tail (a rewrite is needed, not just a cut).
    bool middle_damaged() const { return damaged.size() > (tail_damaged() ? 1u : 0u); }
};

/// Called for each valid event: the result, its work-list position (0 without a work list) and
/// its byte offset and length in the file.
using ResultVisitor = std::function<void(const dock::run_result_t&, std::size_t, std::int64_t, std::int64_t)>;

/// Reads a results log from bytes. An event is valid when its header is sound (sync word,
/// channel 1..256 bytes, data <= 1 MiB, within the file), its channel is RUN_RESULT, its payload
/// decodes to exactly its length as dock.run_result_t and it passes check_result_fields (and,
/// with a work list, check_result_against). After an invalid event, reading goes on at the next
/// sync word, so the valid events behind a damaged one are found. Throws std::runtime_error for a
/// schema 1 or schema 2 event (the log is refused by name). `name` is used in messages.
ResultsLogScan scan_results(const unsigned char* data, std::size_t size, const std::string& name, const WorkList* work,
                            const ResultVisitor& visit);

/// The same on a file (a missing file reads as empty); throws std::runtime_error when it exists
/// but cannot be read.
ResultsLogScan scan_results_file(const std::string& path, const WorkList* work, const ResultVisitor& visit);

/// The encoded event (28-byte header + channel + payload) of a result, as lcm_eventlog_write_event
/// writes it, with event number and timestamp `event_number`.
std::vector<unsigned char> encode_result_event(const dock::run_result_t& r, std::int64_t event_number);

/// Appends events to a results log opened on a file descriptor the caller checked (see
/// sweep_dir.hpp). Event numbers (and timestamps, a completion sequence number) continue from
/// the events already in the file.
class ResultsWriter {
  public:
    /// Takes ownership of fd (opened O_WRONLY | O_APPEND); next event number `existing_events`.
    ResultsWriter(int fd, const std::string& path, std::int64_t existing_events);
    ~ResultsWriter();
    ResultsWriter(const ResultsWriter&) = delete;
    ResultsWriter& operator=(const ResultsWriter&) = delete;
    /// Buffers one event; throws std::runtime_error on failure.
    void write(const dock::run_result_t& r);
    /// Writes the buffered events and fsyncs: after this, a kill leaves at most a torn next event.
    /// When a write fails (EFBIG, ENOSPC, EIO) the bytes of this batch already written are cut off
    /// again (ftruncate to the size before it: bytes this writer wrote), so the log ends at its last
    /// whole event; then std::runtime_error.
    void sync();
    std::int64_t events() const { return next_; }

  private:
    int fd_ = -1;
    std::string path_;
    std::int64_t next_ = 0;
    std::int64_t pending_events_ = 0;
    std::vector<unsigned char> pending_;
};

}  // namespace sil
