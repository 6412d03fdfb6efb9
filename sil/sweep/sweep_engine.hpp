// The sweep engine: opens a results directory for a request (lock, manifest, results log read
// back and repaired without losing data), runs the missing runs on one thread pool and appends
// each result. Its pieces (SweepDirectory, run_batch) are what a distributed executor needs too:
// write / verify the manifest, list the missing work, run a batch of identities, append results.
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include <dock/run_result_t.hpp>

#include "sil/sweep/results_log.hpp"
#include "sil/sweep/sweep_dir.hpp"
#include "sil/sweep/sweep_manifest.hpp"
#include "sil/sweep/sweep_request.hpp"

namespace sil {

using RunFunction = std::function<dock::run_result_t(const RunSpec&)>;

/// What opening a results directory found and did.
struct DirectoryState {
    std::size_t resumed = 0;              ///< finished runs found in the results log
    std::size_t duplicates = 0;           ///< valid events of runs already seen (ignored)
    std::size_t link_faults = 0;          ///< events of runs a PIL link fault ended (not done: run again)
    std::vector<DamagedRange> damaged;    ///< damaged ranges of the log, as read
    std::vector<std::string> set_aside;   ///< files the damaged bytes (or the old files) were copied / moved to
    std::int64_t cut_bytes = 0;           ///< bytes removed from results.lcmlog (all kept in set_aside)
    std::map<int, std::size_t> outcomes;  ///< outcome code -> count over the resumed runs
};

/// A results directory opened for one request, locked for the life of the object.
class SweepDirectory {
  public:
    /// Creates DIR when missing and locks it; with force_new moves manifest.json and results.lcmlog
    /// to fresh names; checks or writes manifest.json; reads results.lcmlog back (every event
    /// checked against the request) and repairs it: a damaged tail is copied aside
    /// (results.lcmlog.damaged-<n>) and cut, damage before the tail copies the whole file aside
    /// and rewrites the valid events. Throws ManifestMismatch (nothing changed) for a directory of
    /// another sweep, a link, a version 1 manifest, or a results log whose first event is not a
    /// valid result of this request; std::runtime_error for I/O failures. `log` gets one line per
    /// action (may be null).
    SweepDirectory(const std::string& out_dir, const WorkList& work, bool force_new, std::ostream* log);
    ~SweepDirectory();
    SweepDirectory(const SweepDirectory&) = delete;
    SweepDirectory& operator=(const SweepDirectory&) = delete;

    const DirectoryState& state() const { return state_; }
    /// True when work-list position n has a result in the log.
    bool done(std::size_t n) const { return done_[n] != 0; }
    /// The outcome code of position n when its result was in the log as the directory opened,
    /// else -1 (not done, or done since by append()).
    int resumed_outcome(std::size_t n) const { return done_[n] != 0 && done_[n] != kDoneNow ? done_[n] - 1 : -1; }
    /// The positions without a result, in work-list order (at most `limit` of them).
    std::vector<std::size_t> missing(std::size_t limit = static_cast<std::size_t>(-1)) const;
    /// Appends results (each checked like a result read back, and against the work list) and
    /// fsyncs; marks them done. Throws std::invalid_argument for a result that fails a check,
    /// std::runtime_error for I/O errors.
    void append(const std::vector<dock::run_result_t>& results);
    std::string results_path() const;
    std::string run_log_path(const RunKey& key) const;

  private:
    void read_back(std::ostream* log);  // scan, refuse or repair results.lcmlog, fill state_ / done_

    static constexpr unsigned char kDoneNow = 0xFF;  // done_: 0 missing, 1 + outcome when opened, kDoneNow appended

    std::string dir_;
    const WorkList& work_;
    std::unique_ptr<DirLock> lock_;
    std::unique_ptr<ResultsWriter> writer_;
    std::vector<unsigned char> done_;
    DirectoryState state_;
};

/// Runs the given work-list positions with `run` (one after the other) and returns each result's
/// encoded dock.run_result_t bytes. Throws what the run throws, or std::runtime_error when a result
/// is not the run asked for.
std::vector<std::vector<unsigned char>> run_batch(const WorkList& work, const std::vector<std::size_t>& positions,
                                                  const RunFunction& run);

struct SweepOptions {
    std::string out_dir;                      ///< results directory (created when missing)
    unsigned jobs = 0;                        ///< worker threads; 0: std::thread::hardware_concurrency()
    bool force_new = false;                   ///< move an existing manifest/log to fresh names and start over
    bool log_failures = false;                ///< re-run failed runs with a full event log (runs/)
    std::vector<RunKey> log_runs;             ///< runs to execute with a full event log (runs/)
    std::ostream* log = nullptr;              ///< messages and the progress line; nullptr: silent
    bool progress_line = true;                ///< print the progress line (runs done/total, rate, ETA)
    bool progress_tty = false;                ///< rewrite one line with '\r' up to 4x/s (else a line per 10 s)
    std::function<void()> thread_init;        ///< called first by each worker thread, e.g. ODE
    std::function<void()> thread_cleanup;     ///< called last by each worker thread
    const std::atomic<bool>* stop = nullptr;  ///< when it turns true: finish running runs, stop
};

struct SweepSummary {
    std::size_t total = 0;                ///< runs in the request
    std::size_t resumed = 0;              ///< finished runs found in the results log
    std::size_t executed = 0;             ///< runs finished and written by this call
    std::size_t remaining = 0;            ///< runs still missing at the end (0: sweep complete)
    std::int64_t truncated_bytes = 0;     ///< bytes removed from the log (copied aside first)
    std::string truncation_problem;       ///< the first damage found
    double wall_time_s = 0.0;             ///< wall time of this call [s]
    double runs_per_s = 0.0;              ///< executed / wall_time_s
    std::map<int, std::size_t> outcomes;  ///< outcome code -> count over all finished runs
    bool stopped = false;                 ///< stopped early by options.stop
    std::size_t logs_written = 0;         ///< event logs of runs finished before this call (--log-run, --log-failures)
    std::string error;                    ///< first run-function error (the sweep stops on it)
};

/// Runs (or resumes) a sweep: SweepDirectory, then the missing runs on a thread pool, appending
/// results in batches (one writer: the calling thread). Throws ManifestMismatch for a directory of
/// a different sweep, std::invalid_argument for a bad request or option, std::runtime_error for
/// I/O failures. Run-function exceptions stop the sweep and are reported in SweepSummary::error
/// (finished results stay written).
SweepSummary run_sweep(const SweepRequest& request, const SweepOptions& options, const RunFunction& run);

/// The per-run event log path of a run: DIR/runs/L<level>_<method>_c<index>_t<trial>.lcmlog.
std::string run_log_path(const std::string& out_dir, const RunKey& key);

}  // namespace sil
