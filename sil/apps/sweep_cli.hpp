// The dock-sweep command line (CLI11), shared by the real program (sil::run_one) and the test
// program built with a fake run function (tests/sil/sweep_fake_main.cpp).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "sil/sweep/sweep_engine.hpp"

namespace sil {

/// A dock-sweep command line parsed and checked by sweep_main's own code, nothing run or written:
/// the request and the options, for a driver that takes exactly dock-sweep's line (dock-tools
/// sweep, through the Python binding sil/python/sweep_module.cpp).
struct SweepLine {
    SweepRequest request;          ///< checked (validate_request)
    std::string out_dir;           ///< --out
    unsigned jobs = 0;             ///< --jobs; 0 when not given
    bool force_new = false;        ///< --force-new
    bool log_failures = false;     ///< --log-failures
    std::vector<RunKey> log_runs;  ///< --log-run (each a run of the request is checked by the engine)
    bool quiet = false;            ///< --quiet
    long long throttle_ms = 0;     ///< --throttle-ms (testing)
};

/// Parses a dock-sweep command line (the arguments without the program name) exactly as
/// sweep_main does. Throws cli::UsageError (a std::invalid_argument) with the message dock-sweep
/// prints before it exits 2; --help is refused the same way (sweep_help() gives the text).
SweepLine parse_sweep_line(const std::vector<std::string>& args);

/// dock-sweep's --help text (its options and their meaning).
std::string sweep_help();

/// Returns the process exit code: 0 all runs finished, 1 run error or interrupted, 2 usage error
/// (unknown option, malformed value, impossible request), 3 results-directory refusal or I/O error.
int sweep_main(int argc, char** argv, const RunFunction& run, std::function<void()> thread_init = {},
               std::function<void()> thread_cleanup = {});

}  // namespace sil
