// The checks of one result read back from a results log, from the format's one definition: the
// fields of lcmtypes/run_result_t.lcm and the limits table formats/run_result_limits.json (both
// compiled in; the tools read the same two files: tools/src/libdock_tools/logio.py). The table
// gives the event size limits, the identity and value ranges, the section prefixes, the station
// estimate names and the tolerances against the manifest; the type's structural rules (method and
// outcome names, crossing flags, finite doubles) are applied in the table's documented order.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include <dock/run_result_t.hpp>

#include "sil/sweep/sweep_request.hpp"

namespace sil {

/// What the limits table fixes beyond the per-field rows.
struct ResultLimits {
    std::int32_t max_channel_bytes = 0;     ///< a longer channel length is a damaged header
    std::int32_t max_data_bytes = 0;        ///< a longer payload is a damaged header
    std::uint64_t schema1_fingerprint = 0;  ///< LCM fingerprint of the schema 1 layout (refused by name)
    std::uint64_t schema2_fingerprint = 0;  ///< and of the schema 2 layout
    int schema_version = 0;                 ///< the schema the table describes (run_result_t::schema_version)
    double current_tolerance_mps = 0.0;     ///< a result's current vs the manifest's grid
    double start_tolerance_m = 0.0;         ///< a result's start vs the manifest's (Levels 2/3)
    double heading_tolerance_rad = 0.0;
    double level1_start_m = 0.0;          ///< Level 1: the start perturbation, x and y [m]
    double level1_heading_rad = 0.0;      ///< and heading [rad]
    int attempts_without_supervisor = 0;  ///< a manifest without a supervisor: a run's attempts
    int supervisor_default_attempts = 0;  ///< the go-around row's max_attempts default (the table's copy)
};

/// The table, parsed once from the compiled-in text. Throws std::logic_error when the table is
/// not one this build can apply (a row naming a field that dock.run_result_t does not have, a
/// bound that is not a number, ...): a build error, reported before any log is read.
const ResultLimits& result_limits();

/// The checks every result read back must pass by itself, in the table's order: identity rows
/// (schema_version 3, level 1..3); method id 1..7 with its libdock name; outcome code with its
/// name (sil/run/outcome.hpp); crossing flags 0 or 1, docked => both crossed, throat crossed =>
/// mouth crossed; every double finite; a section not crossed has all its fields 0; value rows
/// (trial, current index, contact steps, thruster effort >= 0, attempts 1..9, currents, start,
/// u_dock, time limit, sim time, mass, wall time); station estimate one of the table's names,
/// "truth" at Level 1 only. Returns "" when it passes, else the first failed rule ("outcome code
/// 99 is not 0..7").
std::string check_result_fields(const dock::run_result_t& r);

/// The checks against a sweep's request: the identity is a run of the work list (*position set),
/// its current is the grid's, its start is the request's (Level 1: within the start
/// perturbation), its station estimate the request's, its attempts 1 without a supervisor and at most
/// the supervisor's max_attempts with it (libdock's go-around row), its law_settings the request's
/// for its method; tolerances and the attempts message from the table. Returns "" when it passes, else the reason.
std::string check_result_against(const dock::run_result_t& r, const WorkList& work, std::size_t* position);

}  // namespace sil
