// What a processor-in-the-loop run needs to know (docs/pil.md): where the firmware image and QEMU
// are, the emulation settings and the link's time bounds; and what it reports back. Plain data,
// carried by sil::RunSpec and sil::GuidanceConfig; sil/pil/pil_link.hpp does the work.
#pragma once

#include <cstdint>
#include <memory>
#include <mutex>
#include <string>

namespace sil {

/// Figures of one PIL run, filled by the guidance adapter as the run goes (thread-safe).
struct PilReport {
    std::uint64_t steps = 0;              ///< STEP requests answered
    std::uint64_t counts_sum = 0;         ///< sum of the steps' counter values
    std::uint32_t counts_min = 0;         ///< smallest step counter value (0 before a step)
    std::uint32_t counts_max = 0;         ///< largest step counter value
    double instructions_per_count = 0.0;  ///< guest instructions per counter count (QEMU -icount); 0 unknown
    std::uint32_t stack_step_max = 0;     ///< most stack one dock_law_step used below its caller [bytes]
    std::uint32_t stack_max_used = 0;     ///< the firmware's stack high-water mark since boot [bytes]
    std::uint32_t stack_bytes = 0;        ///< the firmware's stack region [bytes]
    double startup_s = 0.0;               ///< wall time from starting QEMU to the CONFIG reply [s]
    double link_s = 0.0;                  ///< wall time inside STEP exchanges [s]
    std::string fault;                    ///< the failure that ended the run; empty when none
    std::mutex mutex;                     ///< guards the fields when a report is shared
};

/// Where and how to run the firmware. A default-constructed endpoint has no firmware: not PIL.
struct PilEndpoint {
    std::string firmware_path;                  ///< the firmware ELF (build/firmware/dock-pil.elf)
    std::string qemu_path = "qemu-system-arm";  ///< QEMU's system emulator (searched in PATH without a '/')
    std::string machine = "mps2-an386";         ///< QEMU machine: the Cortex-M4 with its FPU
    int icount_shift = 7;                       ///< QEMU -icount shift: one instruction = 2^shift ns of virtual time
    int startup_timeout_ms = 5000;              ///< QEMU start to HELLO reply
    int reply_timeout_ms = 1000;                ///< request to reply
    int stop_timeout_ms = 1000;                 ///< SIGTERM to exit before SIGKILL
    std::uint8_t inject_fault = 0;              ///< tests: PIL_FAULT_* armed after `inject_after_steps` steps, 0 none
    std::uint64_t inject_after_steps = 0;       ///< tests: steps before the fault is armed
    std::shared_ptr<PilReport> report;          ///< optional: figures of the run

    bool enabled() const { return !firmware_path.empty(); }
};

}  // namespace sil
