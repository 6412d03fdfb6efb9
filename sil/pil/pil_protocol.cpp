// The host side of the PIL wire contract: see sil/pil/pil_protocol.hpp and docs/pil.md.
#include "sil/pil/pil_protocol.hpp"

#include <cstdio>
#include <cstring>

namespace sil {

const char* pil_failure_name(PilFailure f) {
    switch (f) {
    case PilFailure::Startup: return "startup";
    case PilFailure::Timeout: return "timeout";
    case PilFailure::Closed: return "closed";
    case PilFailure::Framing: return "framing";
    case PilFailure::Crc: return "crc";
    case PilFailure::Sequence: return "sequence";
    case PilFailure::Refused: return "refused";
    case PilFailure::Fault: return "fault";
    case PilFailure::Config: return "config";
    case PilFailure::Io: return "io";
    }
    return "unknown";
}

bool pil_failure_is_link(PilFailure f) { return f != PilFailure::Fault && f != PilFailure::Config; }

PilError::PilError(PilFailure failure, const std::string& what) : std::runtime_error(what), failure_(failure) {}

namespace pil {

namespace {

// The byte-wise table of the reflected polynomial 0xEDB88320 (the firmware uses nibbles: the two
// implementations meet only in the test vectors).
struct CrcTable {
    std::array<std::uint32_t, 256> t{};
    CrcTable() {
        for (std::uint32_t i = 0; i < 256; ++i) {
            std::uint32_t c = i;
            for (int k = 0; k < 8; ++k) {
                c = (c & 1u) ? (c >> 1) ^ 0xEDB88320u : (c >> 1);
            }
            t[i] = c;
        }
    }
};

const CrcTable& crc_table() {
    static const CrcTable table;
    return table;
}

void put_u16(std::vector<std::uint8_t>& b, std::uint16_t v) {
    b.push_back(static_cast<std::uint8_t>(v & 0xFFu));
    b.push_back(static_cast<std::uint8_t>(v >> 8));
}

void put_u32(std::vector<std::uint8_t>& b, std::uint32_t v) {
    for (int k = 0; k < 4; ++k) {
        b.push_back(static_cast<std::uint8_t>((v >> (8 * k)) & 0xFFu));
    }
}

void put_f32(std::vector<std::uint8_t>& b, float v) {
    std::uint32_t bits = 0;
    std::memcpy(&bits, &v, sizeof bits);
    put_u32(b, bits);
}

std::uint16_t get_u16(const std::uint8_t* p) {
    return static_cast<std::uint16_t>(p[0] | (static_cast<unsigned>(p[1]) << 8));
}

std::uint32_t get_u32(const std::uint8_t* p) {
    return static_cast<std::uint32_t>(p[0]) | (static_cast<std::uint32_t>(p[1]) << 8) |
           (static_cast<std::uint32_t>(p[2]) << 16) | (static_cast<std::uint32_t>(p[3]) << 24);
}

float get_f32(const std::uint8_t* p) {
    const std::uint32_t bits = get_u32(p);
    float v = 0.0f;
    std::memcpy(&v, &bits, sizeof v);
    return v;
}

std::string hex32(std::uint32_t v) {
    char buf[16];
    std::snprintf(buf, sizeof buf, "0x%08X", v);
    return buf;
}

void need_length(const std::vector<std::uint8_t>& p, std::size_t n, const char* what) {
    if (p.size() != n) {
        throw PilError(PilFailure::Framing, std::string("PIL: ") + what + " payload has " + std::to_string(p.size()) +
                                                " bytes, expected " + std::to_string(n));
    }
}

// Names of the set bits of a fault status register, from a table of (bit, name).
struct BitName {
    std::uint32_t bit;
    const char* name;
};

std::string bit_names(std::uint32_t v, const BitName* names, std::size_t n) {
    std::string out;
    for (std::size_t i = 0; i < n; ++i) {
        if (v & names[i].bit) {
            out += (out.empty() ? "" : " ") + std::string(names[i].name);
        }
    }
    return out;
}

}  // namespace

std::uint32_t crc32(const std::uint8_t* data, std::size_t n) {
    const CrcTable& tab = crc_table();
    std::uint32_t c = 0xFFFFFFFFu;
    for (std::size_t i = 0; i < n; ++i) {
        c = tab.t[(c ^ data[i]) & 0xFFu] ^ (c >> 8);
    }
    return c ^ 0xFFFFFFFFu;
}

std::string message_name(std::uint8_t type) {
    const bool is_reply = (type & PIL_MSG_REPLY) != 0;
    const char* base = nullptr;
    switch (type & 0x7Fu) {
    case PIL_MSG_HELLO: base = "HELLO"; break;
    case PIL_MSG_CONFIG: base = "CONFIG"; break;
    case PIL_MSG_STEP: base = "STEP"; break;
    case PIL_MSG_RESET: base = "RESET"; break;
    case PIL_MSG_INJECT: base = "INJECT"; break;
    case PIL_MSG_SUPERVISOR: base = "SUPERVISOR"; break;
    case PIL_MSG_FAULT: base = is_reply ? nullptr : "FAULT"; break;
    case PIL_MSG_ERROR: base = is_reply ? nullptr : "ERROR"; break;
    default: break;
    }
    if (base == nullptr) {
        char buf[16];
        std::snprintf(buf, sizeof buf, "type 0x%02X", type);
        return buf;
    }
    return std::string(base) + (is_reply ? " reply" : "");
}

std::string error_text(std::uint16_t code) {
#define PIL_ERROR_TEXT_ROW(name, value, text)                                                                          \
    case value: return text;
    switch (code) {
        PIL_ERROR_CODES(PIL_ERROR_TEXT_ROW)
    default: break;
    }
#undef PIL_ERROR_TEXT_ROW
    return "error " + std::to_string(code);
}

std::vector<std::uint8_t> encode_frame(std::uint8_t type, std::uint16_t seq, const std::vector<std::uint8_t>& payload) {
    if (payload.size() > PIL_MAX_PAYLOAD) {
        throw std::invalid_argument("PIL: payload of " + std::to_string(payload.size()) +
                                    " bytes is over the maximum " + std::to_string(PIL_MAX_PAYLOAD));
    }
    std::vector<std::uint8_t> f;
    f.reserve(PIL_HEADER_BYTES + payload.size() + PIL_CRC_BYTES);
    f.push_back(PIL_SYNC0);
    f.push_back(PIL_SYNC1);
    f.push_back(type);
    f.push_back(0);
    put_u16(f, seq);
    put_u16(f, static_cast<std::uint16_t>(payload.size()));
    f.insert(f.end(), payload.begin(), payload.end());
    put_u32(f, crc32(f.data() + 2, f.size() - 2));
    return f;
}

void FrameReader::feed(const std::uint8_t* data, std::size_t n) { buf_.insert(buf_.end(), data, data + n); }

bool FrameReader::next(Frame& out) {
    if (!buf_.empty() && buf_[0] != PIL_SYNC0) {
        char b[8];
        std::snprintf(b, sizeof b, "0x%02X", buf_[0]);
        throw PilError(PilFailure::Framing, std::string("PIL: byte ") + b + " where a frame should start");
    }
    if (buf_.size() >= 2 && buf_[1] != PIL_SYNC1) {
        char b[8];
        std::snprintf(b, sizeof b, "0x%02X", buf_[1]);
        throw PilError(PilFailure::Framing, std::string("PIL: second sync byte is ") + b + ", not 0x5A");
    }
    if (buf_.size() < PIL_HEADER_BYTES) {
        return false;
    }
    const std::uint16_t len = get_u16(&buf_[6]);
    if (len > PIL_MAX_PAYLOAD) {
        throw PilError(PilFailure::Framing, "PIL: frame length " + std::to_string(len) + " is over the maximum " +
                                                std::to_string(PIL_MAX_PAYLOAD));
    }
    const std::size_t total = PIL_HEADER_BYTES + len + PIL_CRC_BYTES;
    if (buf_.size() < total) {
        return false;
    }
    const std::uint32_t got = get_u32(&buf_[PIL_HEADER_BYTES + len]);
    const std::uint32_t want = crc32(&buf_[2], PIL_HEADER_BYTES - 2 + len);
    if (got != want) {
        throw PilError(PilFailure::Crc, "PIL: bad CRC on a " + message_name(buf_[2]) + " frame (sequence " +
                                            std::to_string(get_u16(&buf_[4])) + "): " + hex32(got) + ", computed " +
                                            hex32(want));
    }
    if (buf_[3] != 0) {
        throw PilError(PilFailure::Framing, "PIL: frame flags " + std::to_string(buf_[3]) + " (must be 0)");
    }
    out.type = buf_[2];
    out.flags = buf_[3];
    out.seq = get_u16(&buf_[4]);
    out.payload.assign(buf_.begin() + PIL_HEADER_BYTES, buf_.begin() + PIL_HEADER_BYTES + len);
    buf_.erase(buf_.begin(), buf_.begin() + static_cast<std::ptrdiff_t>(total));
    return true;
}

std::vector<std::uint8_t> hello_payload() {
    std::vector<std::uint8_t> p;
    put_u16(p, PIL_PROTOCOL_VERSION);
    return p;
}

std::vector<std::uint8_t> config_payload(std::uint8_t method, const std::vector<ParamValue>& params) {
    if (params.size() > PIL_MAX_CONFIG_PAIRS) {
        throw std::invalid_argument("PIL: " + std::to_string(params.size()) +
                                    " parameters do not fit a CONFIG frame (at most " +
                                    std::to_string(PIL_MAX_CONFIG_PAIRS) + ")");
    }
    std::vector<std::uint8_t> p;
    p.push_back(method);
    p.push_back(static_cast<std::uint8_t>(params.size()));
    for (const ParamValue& pv : params) {
        put_u16(p, pv.index);
        put_f32(p, pv.value);
    }
    return p;
}

std::vector<std::uint8_t> step_payload(const StepInput& in) {
    std::vector<std::uint8_t> p;
    p.reserve(PIL_LEN_STEP);
    for (float v : {in.x_m, in.y_m, in.heading_rad, in.vel_x_mps, in.vel_y_mps, in.yaw_rate_radps, in.current_x_mps,
                    in.current_y_mps, in.dock_speed_mps}) {
        put_f32(p, v);
    }
    return p;
}

std::vector<std::uint8_t> inject_payload(std::uint8_t fault) { return {fault}; }

HelloReply decode_hello_reply(const std::vector<std::uint8_t>& p) {
    need_length(p, PIL_LEN_HELLO_REPLY, "HELLO reply");
    HelloReply r;
    r.version = get_u16(&p[0]);
    r.max_payload = get_u16(&p[2]);
    r.core_clock_hz = get_u32(&p[4]);
    r.counter_kind = p[8];
    r.method_count = p[9];
    r.counter_overhead = get_u32(&p[12]);
    r.stack_bytes = get_u32(&p[16]);
    r.stack_max_used = get_u32(&p[20]);
    return r;
}

std::vector<std::uint8_t> supervisor_payload(std::uint8_t supervisor, const std::vector<ParamValue>& params) {
    if (params.size() > PIL_MAX_CONFIG_PAIRS) {
        throw std::invalid_argument("PIL: " + std::to_string(params.size()) +
                                    " parameters do not fit a SUPERVISOR frame (at most " +
                                    std::to_string(PIL_MAX_CONFIG_PAIRS) + ")");
    }
    return config_payload(supervisor, params);  // the same layout: u8 id, u8 n, n pairs
}

ConfigReply decode_supervisor_reply(const std::vector<std::uint8_t>& p) {
    need_length(p, PIL_LEN_SUPERVISOR_REPLY, "SUPERVISOR reply");
    ConfigReply r;
    r.status = static_cast<std::int16_t>(get_u16(&p[0]));
    r.bad_index = static_cast<std::int16_t>(get_u16(&p[2]));
    r.table_count = get_u16(&p[4]);
    return r;
}

ConfigReply decode_config_reply(const std::vector<std::uint8_t>& p) {
    need_length(p, PIL_LEN_CONFIG_REPLY, "CONFIG reply");
    ConfigReply r;
    r.status = static_cast<std::int16_t>(get_u16(&p[0]));
    r.bad_index = static_cast<std::int16_t>(get_u16(&p[2]));
    r.table_count = get_u16(&p[4]);
    return r;
}

StepReply decode_step_reply(const std::vector<std::uint8_t>& p) {
    need_length(p, PIL_LEN_STEP_REPLY, "STEP reply");
    StepReply r;
    r.status = static_cast<std::int16_t>(get_u16(&p[0]));
    r.heading_ref_rad = get_f32(&p[4]);
    r.surge_ref_mps = get_f32(&p[8]);
    r.mode = static_cast<std::int32_t>(get_u32(&p[12]));
    r.flags = get_u32(&p[16]);
    r.counter = get_u32(&p[20]);
    r.stack_step_bytes = get_u32(&p[24]);
    r.stack_max_used = get_u32(&p[28]);
    return r;
}

std::int16_t decode_reset_reply(const std::vector<std::uint8_t>& p) {
    need_length(p, PIL_LEN_RESET_REPLY, "RESET reply");
    return static_cast<std::int16_t>(get_u16(&p[0]));
}

std::uint8_t decode_inject_reply(const std::vector<std::uint8_t>& p) {
    need_length(p, PIL_LEN_INJECT_REPLY, "INJECT reply");
    return p[0];
}

ErrorReply decode_error(const std::vector<std::uint8_t>& p) {
    need_length(p, PIL_LEN_ERROR, "ERROR");
    ErrorReply r;
    r.code = get_u16(&p[0]);
    r.expected_seq = get_u16(&p[2]);
    r.type = p[4];
    return r;
}

FaultReport decode_fault(const std::vector<std::uint8_t>& p) {
    need_length(p, PIL_LEN_FAULT, "FAULT");
    FaultReport r;
    r.exception = get_u32(&p[0]);
    r.cfsr = get_u32(&p[4]);
    r.hfsr = get_u32(&p[8]);
    r.mmfar = get_u32(&p[12]);
    r.bfar = get_u32(&p[16]);
    r.pc = get_u32(&p[20]);
    r.lr = get_u32(&p[24]);
    r.xpsr = get_u32(&p[28]);
    return r;
}

std::string describe(const FaultReport& f) {
    // Armv7-M ARM (DDI0403E) B3.2.15 (CFSR: MMFSR, BFSR, UFSR) and B3.2.16 (HFSR).
    static const BitName kCfsr[] = {
        {1u << 0, "IACCVIOL"},     {1u << 1, "DACCVIOL"},    {1u << 3, "MUNSTKERR"}, {1u << 4, "MSTKERR"},
        {1u << 5, "MLSPERR"},      {1u << 7, "MMARVALID"},   {1u << 8, "IBUSERR"},   {1u << 9, "PRECISERR"},
        {1u << 10, "IMPRECISERR"}, {1u << 11, "UNSTKERR"},   {1u << 12, "STKERR"},   {1u << 13, "LSPERR"},
        {1u << 15, "BFARVALID"},   {1u << 16, "UNDEFINSTR"}, {1u << 17, "INVSTATE"}, {1u << 18, "INVPC"},
        {1u << 19, "NOCP"},        {1u << 24, "UNALIGNED"},  {1u << 25, "DIVBYZERO"}};
    static const BitName kHfsr[] = {{1u << 1, "VECTTBL"}, {1u << 30, "FORCED"}, {1u << 31, "DEBUGEVT"}};
    static const char* const kExc[] = {"thread", "reset", "NMI", "HardFault", "MemManage", "BusFault", "UsageFault"};
    const std::string name = (f.exception < 7) ? kExc[f.exception] : "exception";
    std::string s = name + " (exception " + std::to_string(f.exception) + "), CFSR " + hex32(f.cfsr);
    const std::string cfsr = bit_names(f.cfsr, kCfsr, sizeof kCfsr / sizeof kCfsr[0]);
    if (!cfsr.empty()) {
        s += " (" + cfsr + ")";
    }
    s += ", HFSR " + hex32(f.hfsr);
    const std::string hfsr = bit_names(f.hfsr, kHfsr, sizeof kHfsr / sizeof kHfsr[0]);
    if (!hfsr.empty()) {
        s += " (" + hfsr + ")";
    }
    if (f.cfsr & (1u << 7)) {
        s += ", MMFAR " + hex32(f.mmfar);
    }
    if (f.cfsr & (1u << 15)) {
        s += ", BFAR " + hex32(f.bfar);
    }
    s += ", PC " + hex32(f.pc) + ", LR " + hex32(f.lr) + ", xPSR " + hex32(f.xpsr);
    return s;
}

}  // namespace pil
}  // namespace sil
