// The outcome of a docking run: the one list of its codes and names (lcmtypes/run_result_t.lcm,
// field `outcome`). The run code, the sweep and its results reader use these and no other list.
#pragma once

#include <cstdint>
#include <string>

namespace sil {

/// Outcome codes, as in dock::run_result_t::outcome.
/// VehicleLost ends a split run (docs/sil-loop.md, "Split processes") whose vehicle process stops
/// answering within the reply timeout, loses messages on the wire or aborts.
/// GuidanceFault: the law failed on the processor-in-the-loop target (a processor fault of the
/// firmware, parameters its law refused). LinkFault: the link to the target or its emulator failed
/// (QEMU did not start, stopped answering, closed the link, a corrupted frame): not the law's
/// doing, left out of its score and run again on resume (docs/pil.md).
enum class Outcome : int8_t {
    Docked = 0,
    Missed = 1,
    Timeout = 2,
    Stuck = 3,
    Diverged = 4,
    GuidanceFault = 5,
    VehicleLost = 6,
    LinkFault = 7
};

/// Number of outcome codes (0 .. kOutcomeCount - 1).
constexpr int kOutcomeCount = 8;

/// Names in code order: run_result_t::outcome_name of each code.
constexpr const char* kOutcomeNames[kOutcomeCount] = {"docked",   "missed",         "timeout",      "stuck",
                                                      "diverged", "guidance_fault", "vehicle_lost", "link_fault"};

/// "docked", "missed", "timeout", "stuck", "diverged", "guidance_fault", "vehicle_lost",
/// "link_fault" (a reference to a string that lives as long as the program).
inline const std::string& outcome_name(Outcome outcome) {
    static const std::string names[kOutcomeCount] = {kOutcomeNames[0], kOutcomeNames[1], kOutcomeNames[2],
                                                     kOutcomeNames[3], kOutcomeNames[4], kOutcomeNames[5],
                                                     kOutcomeNames[6], kOutcomeNames[7]};
    return names[static_cast<int>(outcome)];
}

/// The text of the valid codes' range, for messages ("0..7").
inline std::string outcome_code_range() { return "0.." + std::to_string(kOutcomeCount - 1); }

/// True when `code` is an outcome code (0 .. kOutcomeCount - 1); then *out is its Outcome.
inline bool outcome_from_code(int code, Outcome* out) {
    if (code < 0 || code >= kOutcomeCount) return false;
    *out = static_cast<Outcome>(code);
    return true;
}

/// The name of a code, or "outcome<code>" for a number that is not one.
inline std::string outcome_code_name(int code) {
    Outcome o{};
    return outcome_from_code(code, &o) ? outcome_name(o) : "outcome" + std::to_string(code);
}

}  // namespace sil
