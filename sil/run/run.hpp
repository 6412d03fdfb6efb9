// One docking run of the SIL bench: the interface shared by dock-sim, dock-sweep and the tests.
#pragma once

#include <dock/run_result_t.hpp>

#include "sil/run/run_spec.hpp"

namespace sil {

/// Runs one docking attempt to its end and returns its result (also the log's last event).
/// Throws std::invalid_argument for an invalid spec, std::runtime_error for I/O failures.
dock::run_result_t run_one(const RunSpec& spec);

}  // namespace sil
