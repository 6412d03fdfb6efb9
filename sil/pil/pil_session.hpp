// One law's processor-in-the-loop session (docs/pil.md): the firmware started at the first step
// (QEMU, HELLO, CONFIG with every parameter row, and with the go-around supervisor SUPERVISOR
// with every row of its table), then one STEP per guidance step, the figures
// kept in the endpoint's report, a fault armed for tests when the endpoint asks for one. The
// guidance adapter owns one per PIL run and gives it the law's parameter rows; the session knows
// nothing of libdock. Every failure throws sil::PilError after the link has killed QEMU.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "sil/pil/pil_config.hpp"
#include "sil/pil/pil_protocol.hpp"

namespace sil {

class PilLink;

class PilSession {
  public:
    /// Nothing starts yet; throws std::invalid_argument for an endpoint check_pil_endpoint refuses.
    /// supervisor: PIL_SUPERVISOR_NONE (the law alone) or PIL_SUPERVISOR_GO_AROUND with
    /// supervisor_rows, every row of the supervisor's table.
    PilSession(const PilEndpoint& endpoint, std::uint8_t method, std::vector<pil::ParamValue> rows,
               std::uint8_t supervisor = PIL_SUPERVISOR_NONE, std::vector<pil::ParamValue> supervisor_rows = {});
    ~PilSession();
    PilSession(const PilSession&) = delete;
    PilSession& operator=(const PilSession&) = delete;

    /// One law step on the firmware (the first one starts it).
    pil::StepReply step(const pil::StepInput& in);
    /// dock_law_reset on the firmware, if it has started; returns its status (0 when not started).
    std::int16_t reset();

  private:
    void start();
    [[noreturn]] void failed(const PilError& e);

    PilEndpoint ep_;
    std::uint8_t method_;
    std::vector<pil::ParamValue> rows_;
    std::uint8_t supervisor_ = PIL_SUPERVISOR_NONE;
    std::vector<pil::ParamValue> supervisor_rows_;
    std::unique_ptr<PilLink> link_;
    std::uint64_t steps_ = 0;
};

}  // namespace sil
