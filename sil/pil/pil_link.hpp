// The processor-in-the-loop link (docs/pil.md): one QEMU process running the firmware image,
// its UART0 on one end of a Unix socket pair, the PIL protocol on the other. The link starts QEMU
// (bounded start-up), says HELLO, and exchanges one request and its reply at a time, each within a
// timeout. Every failure throws sil::PilError and kills QEMU first; the destructor stops it
// (SIGTERM, bounded wait, SIGKILL) and reaps it, so no process outlives the link. QEMU also gets
// SIGKILL if the thread that started it dies (PR_SET_PDEATHSIG).
#pragma once

#include <sys/types.h>

#include <cstdint>
#include <string>
#include <vector>

#include "sil/pil/pil_config.hpp"
#include "sil/pil/pil_protocol.hpp"

namespace sil {

/// The endpoint of this build: its firmware image (build/firmware/dock-pil.elf) and the QEMU that
/// CMake found.
PilEndpoint default_pil_endpoint();

/// Checks an endpoint before a run: the firmware image is a readable ARM ELF executable (not a
/// directory, not another file: firmware_image_problem), QEMU is an executable (in
/// PATH when the name has no '/'), the time bounds and the icount shift are in range. Throws
/// std::invalid_argument naming what is wrong.
void check_pil_endpoint(const PilEndpoint& endpoint);

/// Why `path` cannot be a firmware image: missing, not a regular file (a directory), not an ELF
/// file, not 32-bit little-endian, not an executable, not for ARM; "" when it can be.
std::string firmware_image_problem(const std::string& path);

class PilLink {
  public:
    /// Starts QEMU with the endpoint's firmware and waits for the HELLO reply. Throws PilError
    /// (Startup for a QEMU that cannot run or does not answer in startup_timeout_ms).
    explicit PilLink(const PilEndpoint& endpoint);
    ~PilLink();
    PilLink(const PilLink&) = delete;
    PilLink& operator=(const PilLink&) = delete;

    /// Sends a law's method and every row of its parameter table. Returns the firmware's reply;
    /// throws PilError (Config when the firmware's law refuses them, naming the row).
    pil::ConfigReply configure(std::uint8_t method, const std::vector<pil::ParamValue>& params);
    /// After configure: the supervisor around the law (PIL_SUPERVISOR_NONE with no rows, or
    /// PIL_SUPERVISOR_GO_AROUND with every row of its table). Throws PilError (Config when the
    /// firmware's supervisor refuses them, naming the row).
    pil::ConfigReply supervise(std::uint8_t supervisor, const std::vector<pil::ParamValue>& params);
    /// One law step on the firmware (supervised after supervise(PIL_SUPERVISOR_GO_AROUND, ...)).
    pil::StepReply step(const pil::StepInput& in);
    /// dock_law_reset (and the supervisor's reset) on the firmware; returns its status.
    std::int16_t reset();
    /// Arms a PIL_FAULT_* for the next STEP (tests).
    void inject(std::uint8_t fault);

    /// Sends raw bytes as if they were a request and returns the reply frame (tests of the
    /// firmware's refusals). Throws PilError like any exchange.
    pil::Frame exchange_raw(const std::vector<std::uint8_t>& bytes);

    /// Stops QEMU (idempotent): SIGTERM, up to stop_timeout_ms, then SIGKILL; reaps it.
    void stop();

    const pil::HelloReply& hello() const { return hello_; }
    /// QEMU's process id while it runs, -1 after stop or a failure.
    pid_t pid() const { return pid_; }
    /// Guest instructions per counter count: 1e9 / (core clock * 2^icount_shift) for SysTick
    /// ticks under -icount; 0 for a counter that counts cycles.
    double instructions_per_count() const;
    /// Sequence number the next request will carry.
    std::uint16_t next_seq() const { return seq_; }

  private:
    void start();
    void kill_now();
    [[noreturn]] void fail(PilFailure f, const std::string& what);
    void send(const std::vector<std::uint8_t>& bytes, int timeout_ms);
    pil::Frame receive(int timeout_ms, const std::string& waiting_for);
    pil::Frame request(std::uint8_t type, const std::vector<std::uint8_t>& payload, std::size_t reply_len,
                       int timeout_ms);
    std::string qemu_stderr();

    PilEndpoint ep_;
    pid_t pid_ = -1;
    int sock_ = -1;
    int err_fd_ = -1;
    std::uint16_t seq_ = 1;
    pil::FrameReader reader_;
    pil::HelloReply hello_{};
};

}  // namespace sil
