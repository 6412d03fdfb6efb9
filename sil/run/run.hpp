// One docking run of the SIL bench: the interface shared by dock-sim, dock-sweep and the tests.
#pragma once

#include <dock/run_result_t.hpp>

#include "sil/run/run_spec.hpp"

namespace sil {

/// The layout version of dock::run_result_t this build writes and reads (lcmtypes/run_result_t.lcm).
constexpr int kRunResultSchemaVersion = 3;

/// Runs one docking attempt to its end and returns its result (also the log's last event).
/// Throws std::invalid_argument for an invalid spec, std::runtime_error for I/O failures.
dock::run_result_t run_one(const RunSpec& spec);

}  // namespace sil
