// The event logs of runs whose results are in the results log already (docs/sweep.md, "Files":
// --log-run of a finished run, --log-failures of failed runs without a log): each is run again
// with its log on a few threads, and nothing is appended (its result is there). A re-run whose
// outcome differs from the stored one is counted (runs are deterministic: it should be none).
#pragma once

#include <atomic>
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include <dock/run_result_t.hpp>

#include "sil/sweep/sweep_request.hpp"

namespace sil {

/// How to run them again: where each log goes, the outcome stored for a position, the threads.
struct RerunForLogs {
    std::function<std::string(const RunKey&)> log_path;  ///< the run's log (an earlier one moves to .old-<n>)
    std::function<int(std::size_t)> stored_outcome;      ///< the outcome code in the results log
    std::function<void()> thread_init;                   ///< called first by each thread (ODE)
    std::function<void()> thread_cleanup;                ///< called last by each thread
    const std::atomic<bool>* stop = nullptr;             ///< when it turns true: no new run
    unsigned jobs = 1;                                   ///< threads
};

/// What running them again did.
struct LogsOfFinished {
    std::size_t logged = 0;    ///< logs written
    std::size_t differed = 0;  ///< re-runs whose outcome was not the stored one
    std::string error;         ///< the first error (the others are not started)
};

/// Runs the work-list positions again with their event logs (SIGINT / SIGTERM blocked in the
/// threads, as in the sweep's pool).
LogsOfFinished write_logs_of_finished(const WorkList& work, const std::vector<std::size_t>& positions,
                                      const std::function<dock::run_result_t(const RunSpec&)>& run,
                                      const RerunForLogs& how);

}  // namespace sil
