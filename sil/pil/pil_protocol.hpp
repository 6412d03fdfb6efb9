// The host side of the processor-in-the-loop wire contract (docs/pil.md, constants in
// firmware/include/dock_pil/pil_wire.h): CRC-32, frames, a strict frame reader and the messages'
// payloads. No I/O: sil/pil/pil_link.cpp moves the bytes. The firmware implements the same
// contract in C (firmware/src/pil_frame.c, pil_server.c); both are tested against the frames of
// tests/pil/vectors.txt.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "dock_pil/pil_wire.h"

namespace sil {

/// Why a PIL link failed. Fault and Config end the run as guidance_fault (the law on the target
/// failed); every other kind as link_fault (the link or the emulator failed; pil_failure_is_link).
enum class PilFailure {
    Startup,   ///< QEMU could not be started, or no HELLO reply within the start-up time
    Timeout,   ///< no reply within the reply timeout
    Closed,    ///< QEMU exited or closed the serial link
    Framing,   ///< a byte outside a frame, a bad length, flags or an unexpected reply type
    Crc,       ///< a reply whose CRC is wrong
    Sequence,  ///< a reply whose sequence number is not the request's
    Refused,   ///< the firmware answered with PIL_MSG_ERROR
    Fault,     ///< the firmware reported a processor fault (PIL_MSG_FAULT)
    Config,    ///< the firmware's law refused the parameters
    Io         ///< a system call on the link failed
};

/// Name of a failure kind ("timeout", "crc", ...).
const char* pil_failure_name(PilFailure f);

/// True for a failure of the link or the emulator (start-up, timeout, closed, framing, CRC,
/// sequence, an ERROR frame, I/O), false for one of the law on the target (a processor fault,
/// parameters its law refused). A reply timeout counts as the link's: a QEMU held up by the
/// machine's load is told from a law that hangs by running the run again (docs/pil.md).
bool pil_failure_is_link(PilFailure f);

/// A PIL link or firmware failure: what() is one line naming it.
class PilError : public std::runtime_error {
  public:
    PilError(PilFailure failure, const std::string& what);
    PilFailure failure() const { return failure_; }

  private:
    PilFailure failure_;
};

namespace pil {

/// CRC-32 (ISO-HDLC, as zlib's crc32) of n bytes.
std::uint32_t crc32(const std::uint8_t* data, std::size_t n);

/// Name of a PIL_MSG_* type ("HELLO", "STEP reply", ...; "type 0xNN" otherwise).
std::string message_name(std::uint8_t type);

/// Text of a PIL_ERR_* code ("bad CRC", ...; "error N" otherwise).
std::string error_text(std::uint16_t code);

/// One frame: header fields and payload.
struct Frame {
    std::uint8_t type = 0;
    std::uint8_t flags = 0;
    std::uint16_t seq = 0;
    std::vector<std::uint8_t> payload;
};

/// The bytes of a frame (sync, header, payload, CRC). Throws std::invalid_argument for a payload
/// over PIL_MAX_PAYLOAD.
std::vector<std::uint8_t> encode_frame(std::uint8_t type, std::uint16_t seq, const std::vector<std::uint8_t>& payload);

/// Strict frame reader of the host: a frame must start at the first byte after the previous one
/// (the firmware sends nothing between frames), so any other byte is an error.
class FrameReader {
  public:
    /// Appends received bytes.
    void feed(const std::uint8_t* data, std::size_t n);
    /// Takes the next complete frame out of the bytes received. Returns false when more bytes are
    /// needed; throws PilError (Framing: not a sync pair, length over the maximum, flags != 0;
    /// Crc: bad CRC).
    bool next(Frame& out);
    /// Bytes received and not yet taken.
    std::size_t pending() const { return buf_.size(); }

  private:
    std::vector<std::uint8_t> buf_;
};

/// A (descriptor-table row, value) pair of a CONFIG request.
struct ParamValue {
    std::uint16_t index = 0;
    float value = 0.0f;
};

/// dock_input_t's fields in their order on the wire.
struct StepInput {
    float x_m = 0.0f;
    float y_m = 0.0f;
    float heading_rad = 0.0f;
    float vel_x_mps = 0.0f;
    float vel_y_mps = 0.0f;
    float yaw_rate_radps = 0.0f;
    float current_x_mps = 0.0f;
    float current_y_mps = 0.0f;
    float dock_speed_mps = 0.0f;
};

struct HelloReply {
    std::uint16_t version = 0;
    std::uint16_t max_payload = 0;
    std::uint32_t core_clock_hz = 0;
    std::uint8_t counter_kind = 0;  ///< PIL_COUNTER_*
    std::uint8_t method_count = 0;
    std::uint32_t counter_overhead = 0;  ///< counts of an empty measurement (subtracted by the firmware)
    std::uint32_t stack_bytes = 0;       ///< the firmware's stack region
    std::uint32_t stack_max_used = 0;    ///< deepest stack use so far [bytes]
};

struct ConfigReply {
    std::int16_t status = 0;      ///< dock_status_t of the firmware's param set / check / init
    std::int16_t bad_index = -1;  ///< the refused row, -1 none
    std::uint16_t table_count = 0;
};

struct StepReply {
    std::int16_t status = 0;  ///< dock_law_step's dock_status_t
    float heading_ref_rad = 0.0f;
    float surge_ref_mps = 0.0f;
    std::int32_t mode = 0;
    std::uint32_t flags = 0;
    std::uint32_t counter = 0;           ///< counts of the step (PIL_COUNTER_* of the HELLO reply)
    std::uint32_t stack_step_bytes = 0;  ///< stack the step used below its caller [bytes]
    std::uint32_t stack_max_used = 0;    ///< deepest stack use since boot [bytes]
};

struct ErrorReply {
    std::uint16_t code = 0;          ///< PIL_ERR_*
    std::uint16_t expected_seq = 0;  ///< the sequence number the firmware expected
    std::uint8_t type = 0;           ///< the refused request's type
};

struct FaultReport {
    std::uint32_t exception = 0;  ///< IPSR exception number (3 HardFault, 4 MemManage, 5 BusFault, 6 UsageFault)
    std::uint32_t cfsr = 0;
    std::uint32_t hfsr = 0;
    std::uint32_t mmfar = 0;
    std::uint32_t bfar = 0;
    std::uint32_t pc = 0;
    std::uint32_t lr = 0;
    std::uint32_t xpsr = 0;
};

std::vector<std::uint8_t> hello_payload();
std::vector<std::uint8_t> config_payload(std::uint8_t method, const std::vector<ParamValue>& params);
/// SUPERVISOR: PIL_SUPERVISOR_NONE with no rows, or PIL_SUPERVISOR_GO_AROUND with every row of
/// the supervisor's table (the CONFIG layout).
std::vector<std::uint8_t> supervisor_payload(std::uint8_t supervisor, const std::vector<ParamValue>& params);
std::vector<std::uint8_t> step_payload(const StepInput& in);
std::vector<std::uint8_t> inject_payload(std::uint8_t fault);

// Decoders of reply payloads; they throw PilError(Framing) for a wrong length.
HelloReply decode_hello_reply(const std::vector<std::uint8_t>& p);
ConfigReply decode_config_reply(const std::vector<std::uint8_t>& p);
ConfigReply decode_supervisor_reply(const std::vector<std::uint8_t>& p);  ///< the CONFIG reply's layout
StepReply decode_step_reply(const std::vector<std::uint8_t>& p);
std::int16_t decode_reset_reply(const std::vector<std::uint8_t>& p);
std::uint8_t decode_inject_reply(const std::vector<std::uint8_t>& p);
ErrorReply decode_error(const std::vector<std::uint8_t>& p);
FaultReport decode_fault(const std::vector<std::uint8_t>& p);

/// One line: "HardFault (exception 3), CFSR 0x00010000 (UNDEFINSTR), HFSR 0x40000000 (FORCED), PC 0x..., LR 0x...".
std::string describe(const FaultReport& f);

}  // namespace pil
}  // namespace sil
