// The Monte Carlo sweep engine behind dock-sweep: the work list of a sweep request, its manifest,
// the resumable results log (one RUN_RESULT event per finished run) and the thread pool.
// The engine takes the run function as a parameter: dock-sweep passes sil::run_one, the tests a
// fast deterministic fake. docs/sweep.md describes the files and the resume rules.
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

#include <dock/run_result_t.hpp>

#include "sil/run.hpp"

namespace sil {

/// Number of guidance methods (dock_method_t ids 1..kSweepMethodCount).
constexpr int kSweepMethodCount = 7;

/// CLI / log name of a method id 1..7 (design.md order); throws std::invalid_argument otherwise.
std::string sweep_method_name(int method_id);
/// Method id of a CLI / log name; throws std::invalid_argument with the list of valid names.
int sweep_method_id(const std::string& name);

/// The identity of one run inside a sweep: what its seed derives from.
struct RunKey {
    int level = 0;
    int method_id = 0;
    int current_index = 0;
    int trial = 0;
    bool operator<(const RunKey& o) const;
    bool operator==(const RunKey& o) const;
    bool operator!=(const RunKey& o) const { return !(*this == o); }
};
/// "level:method-name:current_index:trial", e.g. "3:pgcc:40:7" (the --log-run syntax).
std::string to_string(const RunKey& key);
/// Parses "level:method:current_index:trial" (method by name or id); throws std::invalid_argument.
RunKey parse_run_key(const std::string& text);

/// What a sweep asks for. The current grid is the product of the two axes:
/// current_index = i_u * currents_v_mps.size() + i_v, u_c = currents_u_mps[i_u], v_c = currents_v_mps[i_v].
struct SweepRequest {
    std::vector<int> levels;            ///< benchmark levels, each 1..3, no repeats
    std::vector<int> method_ids;        ///< dock_method_t ids, each 1..7, no repeats
    std::vector<double> currents_u_mps; ///< grid axis u_c (in {D}, x), ascending [m/s]
    std::vector<double> currents_v_mps; ///< grid axis v_c (in {D}, y), ascending [m/s]
    int trials = 0;                     ///< trials per (level, method, current), >= 1
    double start_x_m = -300.0;          ///< nominal start position in {D}, x [m]
    double start_y_m = 0.0;             ///< nominal start position in {D}, y [m]
    double start_heading_rad = 0.0;     ///< nominal start heading [rad]

    std::size_t grid_size() const { return currents_u_mps.size() * currents_v_mps.size(); }
    /// levels x methods x grid x trials.
    std::size_t run_count() const;
};

/// The survey's protocol (docs/conventions.md): 9 x 9 grid -0.4..0.4 step 0.1 on both axes,
/// 50 trials, all 7 methods, levels 1, 2, 3, start (-300, 0, 0): 85,050 runs.
SweepRequest protocol_request();
/// The protocol's grid axis: -0.4, -0.3, ..., 0.4 [m/s].
std::vector<double> protocol_current_axis();

/// Parses a grid axis: "LO:HI:STEP" (inclusive, HI must be reached within 1e-9) or a list
/// "a,b,c"; "protocol" is the survey's axis. Values are rounded to 1e-9 m/s, sorted ascending,
/// must be finite, distinct and within +-5 m/s. Throws std::invalid_argument with the reason.
std::vector<double> parse_current_axis(const std::string& text);

/// Checks a request (levels, methods, axes, trials, start); throws std::invalid_argument.
void validate_request(const SweepRequest& request);

/// One entry of the work list.
struct WorkItem {
    RunKey key;
    double current_x_mps = 0.0;
    double current_y_mps = 0.0;
};

/// The work list in execution order: trial-major (every (level, method, current) gets trial 0
/// before any gets trial 1, so a partial sweep is an evenly thinned full one), and within a trial
/// the levels in descending order (Level 3, the slowest, first; short Level 1 runs fill the end),
/// then methods as requested, then the current grid by index. Validates the request.
std::vector<WorkItem> make_work_list(const SweepRequest& request);

/// The RunSpec of a work item (dock speed and time limit left at the level's defaults).
RunSpec make_run_spec(const SweepRequest& request, const WorkItem& item);

/// The identity of a result message.
RunKey key_of(const dock::run_result_t& result);

// ---- manifest -------------------------------------------------------------------------------

/// manifest.json text of a request (deterministic: no clock, so equal requests give equal text).
std::string manifest_json(const SweepRequest& request);
/// Parses a manifest written by manifest_json; throws std::invalid_argument naming the problem.
SweepRequest parse_manifest(const std::string& json_text);
/// Human-readable differences between two requests ("trials: manifest 50, request 2", ...);
/// empty when they describe the same sweep (currents compared within 1e-9 m/s).
std::vector<std::string> request_differences(const SweepRequest& manifest, const SweepRequest& request);

/// A sweep directory whose manifest does not match the request (or cannot be read).
class ManifestMismatch : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// ---- results log ----------------------------------------------------------------------------

/// The results log's channel.
extern const char* const kResultsChannel;

/// What reading an existing results log found.
struct ResultsLogScan {
    std::vector<dock::run_result_t> results; ///< valid events, in file order
    std::int64_t valid_bytes = 0;            ///< length of the valid prefix [bytes]
    std::int64_t file_bytes = 0;             ///< length of the file [bytes]
    std::int64_t valid_events = 0;           ///< events in the valid prefix
    std::string problem;                     ///< why reading stopped before the end; empty if clean
};

/// Reads a results log event by event and stops at the first event that is torn (shorter than its
/// header says), has a bad magic number or implausible lengths, is not on the RUN_RESULT channel,
/// or whose payload does not decode to exactly its length as a dock::run_result_t. A missing file
/// reads as empty. Throws std::runtime_error when the file exists but cannot be read.
ResultsLogScan scan_results_log(const std::string& path);

/// Cuts a file to `bytes` (and fsyncs it); throws std::runtime_error on failure.
void truncate_file(const std::string& path, std::int64_t bytes);

// ---- the engine -----------------------------------------------------------------------------

using RunFunction = std::function<dock::run_result_t(const RunSpec&)>;

/// How the runs are spread over the cores.
enum class WorkerMode {
    Threads,   ///< a std::thread pool in this process (the run function must be thread-safe, as sil::run_one is)
    Processes, ///< forked worker processes, each with its own copy of every library's global state
};
/// "threads" / "processes"; throws std::invalid_argument otherwise.
WorkerMode parse_worker_mode(const std::string& text);

struct SweepOptions {
    std::string out_dir;                   ///< results directory (created when missing)
    unsigned jobs = 0;                     ///< workers; 0: std::thread::hardware_concurrency()
    WorkerMode workers = WorkerMode::Threads; ///< threads or forked processes
    bool force_new = false;                ///< move an existing manifest/log aside and start over
    bool log_failures = false;             ///< re-run failed runs with a full event log (runs/)
    std::vector<RunKey> log_runs;          ///< runs to execute with a full event log (runs/)
    std::ostream* log = nullptr;           ///< messages and the progress line; nullptr: silent
    bool progress_line = true;             ///< print the progress line (runs done/total, rate, ETA)
    bool progress_tty = false;             ///< rewrite one line with '\r' up to 4x/s (else a line per 10 s)
    std::function<void()> thread_init;     ///< called first by each worker (thread or process), e.g. ODE
    std::function<void()> thread_cleanup;  ///< called last by each worker
    const std::atomic<bool>* stop = nullptr; ///< when it turns true: finish running runs, stop
};

struct SweepSummary {
    std::size_t total = 0;          ///< runs in the request
    std::size_t resumed = 0;        ///< finished runs found in the results log
    std::size_t executed = 0;       ///< runs finished and written by this call
    std::size_t remaining = 0;      ///< runs still missing at the end (0: sweep complete)
    std::int64_t truncated_bytes = 0; ///< bytes cut from a torn / corrupt log tail
    std::string truncation_problem; ///< what was wrong at the cut
    double wall_time_s = 0.0;       ///< wall time of this call [s]
    double runs_per_s = 0.0;        ///< executed / wall_time_s
    std::map<int, std::size_t> outcomes; ///< outcome code -> count over all finished runs
    bool stopped = false;           ///< stopped early by options.stop
    std::string error;              ///< first run-function error (the sweep stops on it)
};

/// Runs (or resumes) a sweep: checks or writes DIR/manifest.json, reads DIR/results.lcmlog
/// (truncating a torn tail), runs the missing work items on a thread pool, appends each result as
/// one RUN_RESULT event (one writer thread, flushed and fsynced per batch) and returns a summary.
/// Throws ManifestMismatch for a directory of a different sweep, std::invalid_argument for a bad
/// request or option, std::runtime_error for I/O failures. Run-function exceptions stop the sweep
/// and are reported in SweepSummary::error (finished results stay written).
SweepSummary run_sweep(const SweepRequest& request, const SweepOptions& options, const RunFunction& run);

/// The per-run event log path of a run: DIR/runs/L<level>_<method>_c<index>_t<trial>.lcmlog.
std::string run_log_path(const std::string& out_dir, const RunKey& key);

/// The dock-sweep command line (shared by the real program and the test program built with a
/// fake run function). Returns the process exit code: 0 all runs finished, 1 run error or
/// interrupted, 2 usage error, 3 manifest mismatch or I/O error.
/// default_workers: the --workers default of the program (threads: sil::run_one is thread-safe and
/// gives the same results on any number of threads, docs/sweep.md "Workers").
int sweep_main(int argc, char** argv, const RunFunction& run, std::function<void()> thread_init = {},
               std::function<void()> thread_cleanup = {}, WorkerMode default_workers = WorkerMode::Threads);

}  // namespace sil
