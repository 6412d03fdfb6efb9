// Check suite of the PIL wire contract without QEMU (docs/pil.md):
//  - the host link's code (sil/pil/pil_protocol.cpp) and the firmware's framing
//    (firmware/src/pil_frame.c, compiled for the host) against the same vectors
//    (tests/pil/vectors.txt, computed by make_vectors.py with zlib and struct);
//  - the two sides talking to each other: the host's requests fed byte by byte into the firmware's
//    request handler (firmware/src/pil_server.c, compiled for the host with the host libdock and a
//    fake board), its replies read back with the host's strict frame reader: every law's steps
//    bit-identical to dock_law_step on the host (same compiler and libm), and every refusal.
// usage: test_pil_protocol VECTORS_FILE
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "libdock/dock_law.h"
#include "libdock/dock_params.h"
#include "libdock/go_around.h"
#include "pil_frame.h"
#include "pil_server.h"
#include "pil_test_support.hpp"
#include "sil/pil/pil_protocol.hpp"

#include <check.h>

using pil_test::all_rows;
using pil_test::dock_input_of;
using pil_test::input_at;
using pil_test::same_bits;

namespace
{

using Bytes = std::vector<std::uint8_t>;

const char* g_vectors_path = nullptr;

Bytes unhex(const std::string& h)
{
    Bytes b;
    if (h == "-") {
        return b;
    }
    for (std::size_t i = 0; i + 1 < h.size(); i += 2) {
        b.push_back(static_cast<std::uint8_t>(std::strtoul(h.substr(i, 2).c_str(), nullptr, 16)));
    }
    return b;
}

std::vector<std::string> split(const std::string& s, char sep)
{
    std::vector<std::string> out;
    std::stringstream ss(s);
    std::string item;
    while (std::getline(ss, item, sep)) {
        out.push_back(item);
    }
    return out;
}

// The vectors file, one vector of words per line, by kind.
std::multimap<std::string, std::vector<std::string>> load_vectors()
{
    std::multimap<std::string, std::vector<std::string>> v;
    std::ifstream in(g_vectors_path);
    ck_assert_msg(in.good(), "cannot open %s", g_vectors_path);
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') {
            continue;
        }
        const std::vector<std::string> w = split(line, ' ');
        v.emplace(w[0], w);
    }
    return v;
}

std::size_t count_kind(const std::multimap<std::string, std::vector<std::string>>& v, const char* kind)
{
    return v.count(kind);
}

// ---- the fake board of the host-compiled request handler

std::uint32_t g_counter = 0;
std::uint32_t g_counter_step = 100; // counts per read
std::uint32_t fake_counter_read()
{
    return g_counter += g_counter_step;
}
std::uint32_t fake_counter_elapsed(std::uint32_t start, std::uint32_t end)
{
    return end - start;
} // up-counter
int g_paints = 0;
void fake_stack_paint()
{
    ++g_paints;
}
std::uint32_t fake_stack_depth_now()
{
    return 96;
}
std::uint32_t fake_stack_used()
{
    return 96 + 200;
}
void fake_never()
{
    ck_abort_msg("a hang or hard fault was committed in the host-compiled handler");
}

const pil_board_t kFakeBoard = {
    1234567u,         PIL_COUNTER_SYSTICK_TICKS, fake_counter_read, fake_counter_elapsed, 2048u,
    fake_stack_paint, fake_stack_depth_now,      fake_stack_used,   fake_never,           fake_never};

// The firmware's handler behind the host's frame reader.
struct Loopback {
    pil_server_t srv;
    sil::pil::FrameReader reader;
    Loopback()
    {
        g_counter_step = 100;
        pil_server_init(&srv, &kFakeBoard);
        g_counter_step = 350; // each step then measures 350 counts, 250 after the overhead of 100
    }
    // Feeds bytes; returns the frames the handler answered with.
    std::vector<sil::pil::Frame> push(const Bytes& bytes)
    {
        std::vector<sil::pil::Frame> out;
        for (std::uint8_t b : bytes) {
            const std::uint32_t n = pil_server_push(&srv, b);
            if (n > 0) {
                reader.feed(srv.tx, n);
                sil::pil::Frame f;
                while (reader.next(f)) {
                    out.push_back(f);
                }
            }
        }
        return out;
    }
    sil::pil::Frame one(std::uint8_t type, std::uint16_t seq, const Bytes& payload)
    {
        const std::vector<sil::pil::Frame> r = push(sil::pil::encode_frame(type, seq, payload));
        ck_assert_int_eq(static_cast<int>(r.size()), 1);
        return r[0];
    }
};

void expect_error(const sil::pil::Frame& f, std::uint16_t code, const char* what)
{
    ck_assert_msg(f.type == PIL_MSG_ERROR, "%s: reply type 0x%02X, expected ERROR", what, f.type);
    const sil::pil::ErrorReply e = sil::pil::decode_error(f.payload);
    ck_assert_msg(e.code == code, "%s: error code %u, expected %u", what, e.code, code);
}

// One side's CRC-32 against the check value ("123456789") and every crc vector.
template <typename Crc> void check_crc_vectors(Crc crc)
{
    const auto v = load_vectors();
    ck_assert_uint_ge(count_kind(v, "crc"), 5);
    const std::string check = "123456789";
    ck_assert_uint_eq(crc(Bytes(check.begin(), check.end())), PIL_CRC32_CHECK);
    for (auto it = v.lower_bound("crc"); it != v.upper_bound("crc"); ++it) {
        const std::uint32_t want = static_cast<std::uint32_t>(std::strtoul(it->second[2].c_str(), nullptr, 16));
        ck_assert_uint_eq(crc(unhex(it->second[1])), want);
    }
}

} // namespace

// ---- vectors, host side

START_TEST(test_host_crc)
{
    check_crc_vectors([](const Bytes& d) { return sil::pil::crc32(d.data(), d.size()); });
}
END_TEST

START_TEST(test_host_frames)
{
    const auto v = load_vectors();
    ck_assert_uint_ge(count_kind(v, "frame"), 12);
    for (auto it = v.lower_bound("frame"); it != v.upper_bound("frame"); ++it) {
        const std::vector<std::string>& w = it->second;
        const auto type = static_cast<std::uint8_t>(std::strtoul(w[2].c_str(), nullptr, 16));
        const auto seq = static_cast<std::uint16_t>(std::strtoul(w[3].c_str(), nullptr, 10));
        const Bytes payload = unhex(w[4]);
        const Bytes bytes = unhex(w[5]);
        ck_assert_msg(sil::pil::encode_frame(type, seq, payload) == bytes, "encode %s", w[1].c_str());
        // decoded whole, and fed one byte at a time
        for (int split_bytes = 0; split_bytes < 2; ++split_bytes) {
            sil::pil::FrameReader r;
            sil::pil::Frame f;
            if (split_bytes) {
                for (std::size_t i = 0; i + 1 < bytes.size(); ++i) {
                    r.feed(&bytes[i], 1);
                    ck_assert_msg(!r.next(f), "%s: frame before its last byte", w[1].c_str());
                }
                r.feed(&bytes.back(), 1);
            } else {
                r.feed(bytes.data(), bytes.size());
            }
            ck_assert(r.next(f));
            ck_assert_uint_eq(f.type, type);
            ck_assert_uint_eq(f.seq, seq);
            ck_assert(f.payload == payload);
            ck_assert_uint_eq(r.pending(), 0);
        }
    }
}
END_TEST

START_TEST(test_host_bad_frames)
{
    const auto v = load_vectors();
    ck_assert_uint_ge(count_kind(v, "bad"), 6);
    const std::map<std::string, sil::PilFailure> want = {{"crc", sil::PilFailure::Crc},
                                                         {"length", sil::PilFailure::Framing},
                                                         {"sync", sil::PilFailure::Framing},
                                                         {"flags", sil::PilFailure::Framing}};
    for (auto it = v.lower_bound("bad"); it != v.upper_bound("bad"); ++it) {
        const std::vector<std::string>& w = it->second;
        const Bytes bytes = unhex(w[3]);
        sil::pil::FrameReader r;
        r.feed(bytes.data(), bytes.size());
        bool threw = false;
        try {
            sil::pil::Frame f;
            (void)r.next(f);
        } catch (const sil::PilError& e) {
            threw = e.failure() == want.at(w[2]);
        }
        ck_assert_msg(threw, "bad frame %s not refused as %s", w[1].c_str(), w[2].c_str());
    }
    // an oversized payload is refused when encoding too
    bool threw = false;
    try {
        (void)sil::pil::encode_frame(PIL_MSG_STEP, 1, Bytes(PIL_MAX_PAYLOAD + 1, 0));
    } catch (const std::invalid_argument&) {
        threw = true;
    }
    ck_assert(threw);
}
END_TEST

START_TEST(test_host_payloads)
{
    const auto v = load_vectors();
    const std::vector<std::string>& step = v.find("step")->second;
    const std::vector<std::string> f = split(step[1], ',');
    ck_assert_uint_eq(f.size(), 9);
    sil::pil::StepInput in;
    float* fields[] = {&in.x_m,           &in.y_m,           &in.heading_rad,
                       &in.vel_x_mps,     &in.vel_y_mps,     &in.yaw_rate_radps,
                       &in.current_x_mps, &in.current_y_mps, &in.dock_speed_mps};
    for (int i = 0; i < 9; ++i) {
        *fields[i] = std::strtof(f[static_cast<std::size_t>(i)].c_str(), nullptr);
    }
    ck_assert(sil::pil::step_payload(in) == unhex(step[2]));

    const std::vector<std::string>& config = v.find("config")->second;
    std::vector<sil::pil::ParamValue> pairs;
    for (const std::string& pv : split(config[2], ',')) {
        const std::vector<std::string> iv = split(pv, ':');
        pairs.push_back({static_cast<std::uint16_t>(std::stoi(iv[0])), std::strtof(iv[1].c_str(), nullptr)});
    }
    ck_assert(sil::pil::config_payload(static_cast<std::uint8_t>(std::stoi(config[1])), pairs) == unhex(config[3]));
    const std::vector<std::string>& sup = v.find("supervisor")->second;
    std::vector<sil::pil::ParamValue> sup_pairs;
    for (const std::string& pv : split(sup[2], ',')) {
        const std::vector<std::string> iv = split(pv, ':');
        sup_pairs.push_back({static_cast<std::uint16_t>(std::stoi(iv[0])), std::strtof(iv[1].c_str(), nullptr)});
    }
    ck_assert(sil::pil::supervisor_payload(static_cast<std::uint8_t>(std::stoi(sup[1])), sup_pairs) == unhex(sup[3]));
    Bytes supr_payload;
    for (auto it = v.lower_bound("frame"); it != v.upper_bound("frame"); ++it) {
        if (it->second[1] == "supervisor_reply")
            supr_payload = unhex(it->second[4]);
    }
    const sil::pil::ConfigReply supr = sil::pil::decode_supervisor_reply(supr_payload); // (-2, 6, 13)
    ck_assert_int_eq(supr.status, -2);
    ck_assert_int_eq(supr.bad_index, 6);
    ck_assert_uint_eq(supr.table_count, 13);

    const std::vector<std::string>& sr = v.find("stepreply")->second;
    const std::vector<std::string> s = split(sr[1], ',');
    const sil::pil::StepReply r = sil::pil::decode_step_reply(unhex(sr[2]));
    ck_assert_int_eq(r.status, std::stoi(s[0]));
    ck_assert(same_bits(r.heading_ref_rad, std::strtof(s[2].c_str(), nullptr)));
    ck_assert(same_bits(r.surge_ref_mps, std::strtof(s[3].c_str(), nullptr)));
    ck_assert_int_eq(r.mode, std::stoi(s[4]));
    ck_assert_uint_eq(r.flags, std::stoul(s[5]));
    ck_assert_uint_eq(r.counter, std::stoul(s[6]));
    ck_assert_uint_eq(r.stack_step_bytes, std::stoul(s[7]));
    ck_assert_uint_eq(r.stack_max_used, std::stoul(s[8]));
    // a reply payload of the wrong length is a framing failure
    bool threw = false;
    try {
        (void)sil::pil::decode_step_reply(Bytes(31, 0));
    } catch (const sil::PilError& e) {
        threw = e.failure() == sil::PilFailure::Framing;
    }
    ck_assert(threw);
}
END_TEST

START_TEST(test_host_fault_text)
{
    // The fault vector: HardFault, CFSR = UNDEFINSTR (bit 16), HFSR = FORCED (bit 30).
    const auto v = load_vectors();
    for (auto it = v.lower_bound("frame"); it != v.upper_bound("frame"); ++it) {
        if (it->second[1] == "fault") {
            const std::string d = sil::pil::describe(sil::pil::decode_fault(unhex(it->second[4])));
            ck_assert_msg(d.find("HardFault") != std::string::npos && d.find("UNDEFINSTR") != std::string::npos &&
                              d.find("FORCED") != std::string::npos && d.find("PC 0x00000160") != std::string::npos,
                          "%s", d.c_str());
        }
    }
    ck_assert_str_eq(sil::pil::error_text(PIL_ERR_CRC).c_str(), "bad CRC");
    ck_assert_str_eq(sil::pil::message_name(PIL_MSG_STEP | PIL_MSG_REPLY).c_str(), "STEP reply");
}
END_TEST

// ---- vectors, firmware side (firmware/src/pil_frame.c compiled for the host)

START_TEST(test_firmware_crc)
{
    check_crc_vectors([](const Bytes& d) { return pil_crc32(d.data(), static_cast<std::uint32_t>(d.size())); });
}
END_TEST

START_TEST(test_firmware_frames)
{
    const auto v = load_vectors();
    for (auto it = v.lower_bound("frame"); it != v.upper_bound("frame"); ++it) {
        const std::vector<std::string>& w = it->second;
        const auto type = static_cast<std::uint8_t>(std::strtoul(w[2].c_str(), nullptr, 16));
        const auto seq = static_cast<std::uint16_t>(std::strtoul(w[3].c_str(), nullptr, 10));
        const Bytes payload = unhex(w[4]);
        const Bytes bytes = unhex(w[5]);
        std::uint8_t out[PIL_MAX_FRAME];
        const std::uint32_t n =
            pil_frame_encode(type, seq, payload.data(), static_cast<std::uint32_t>(payload.size()), out, sizeof out);
        ck_assert_msg(Bytes(out, out + n) == bytes, "encode %s", w[1].c_str());
        ck_assert_uint_eq(pil_frame_encode(type, seq, payload.data(), static_cast<std::uint32_t>(payload.size()), out,
                                           static_cast<std::uint32_t>(bytes.size() - 1)),
                          0); // one byte short of room
        pil_parser_t p;
        pil_parser_reset(&p);
        pil_frame_t f{};
        for (std::size_t i = 0; i < bytes.size(); ++i) {
            const pil_parse_result_t r = pil_parser_push(&p, bytes[i], &f);
            ck_assert_int_eq(r, (i + 1 == bytes.size()) ? PIL_PARSE_FRAME : PIL_PARSE_MORE);
        }
        ck_assert_uint_eq(f.type, type);
        ck_assert_uint_eq(f.seq, seq);
        ck_assert_uint_eq(f.len, payload.size());
        ck_assert(Bytes(f.payload, f.payload + f.len) == payload);
        ck_assert_uint_eq(p.skipped, 0);
    }
    std::uint8_t big[PIL_MAX_FRAME + 8];
    const std::uint8_t payload[PIL_MAX_PAYLOAD + 1] = {0};
    ck_assert_uint_eq(pil_frame_encode(PIL_MSG_STEP, 1, payload, PIL_MAX_PAYLOAD + 1, big, sizeof big), 0);
    ck_assert_uint_eq(pil_frame_encode(PIL_MSG_STEP, 1, nullptr, 4, big, sizeof big), 0);
}
END_TEST

START_TEST(test_firmware_bad_frames)
{
    const auto v = load_vectors();
    for (auto it = v.lower_bound("bad"); it != v.upper_bound("bad"); ++it) {
        const std::vector<std::string>& w = it->second;
        const Bytes bytes = unhex(w[3]);
        pil_parser_t p;
        pil_parser_reset(&p);
        pil_frame_t f{};
        int frames = 0, bad_crc = 0, bad_len = 0;
        for (std::uint8_t b : bytes) {
            const pil_parse_result_t r = pil_parser_push(&p, b, &f);
            frames += (r == PIL_PARSE_FRAME);
            bad_crc += (r == PIL_PARSE_BAD_CRC);
            bad_len += (r == PIL_PARSE_BAD_LENGTH);
        }
        if (w[2] == "crc") {
            ck_assert_msg(frames == 0 && bad_crc == 1, "%s", w[1].c_str());
        } else if (w[2] == "length") {
            ck_assert_msg(frames == 0 && bad_len == 1 && f.len == 241, "%s", w[1].c_str());
        } else if (w[2] == "flags") {
            // the parser passes the flags on; the request handler refuses them (test_loopback_refusals)
            ck_assert_msg(frames == 1 && f.flags == 1, "%s", w[1].c_str());
        } else if (w[1] == "no_sync") {
            // the firmware hunts for the sync pair: one byte skipped, then the frame
            ck_assert_msg(frames == 1 && p.skipped == 1, "%s", w[1].c_str());
        } else {
            ck_assert_msg(w[1] == "half_sync" && frames == 0 && p.skipped >= 2, "%s", w[1].c_str());
        }
    }
}
END_TEST

START_TEST(test_firmware_payloads)
{
    const auto v = load_vectors();
    const std::vector<std::string>& step = v.find("step")->second;
    const std::vector<std::string> f = split(step[1], ',');
    const Bytes p = unhex(step[2]);
    for (std::size_t i = 0; i < 9; ++i) {
        ck_assert(same_bits(pil_get_f32(&p[4 * i]), std::strtof(f[i].c_str(), nullptr)));
    }
    // the STEP reply written with the firmware's field writers, in its layout
    const std::vector<std::string>& sr = v.find("stepreply")->second;
    const std::vector<std::string> s = split(sr[1], ',');
    std::uint8_t q[PIL_LEN_STEP_REPLY];
    pil_put_u16(&q[0], static_cast<std::uint16_t>(static_cast<std::int16_t>(std::stoi(s[0]))));
    pil_put_u16(&q[2], static_cast<std::uint16_t>(std::stoi(s[1])));
    pil_put_f32(&q[4], std::strtof(s[2].c_str(), nullptr));
    pil_put_f32(&q[8], std::strtof(s[3].c_str(), nullptr));
    pil_put_u32(&q[12], static_cast<std::uint32_t>(std::stoi(s[4])));
    for (std::size_t i = 0; i < 4; ++i) {
        pil_put_u32(&q[16 + 4 * i], static_cast<std::uint32_t>(std::stoul(s[5 + i])));
    }
    ck_assert(Bytes(q, q + sizeof q) == unhex(sr[2]));
    ck_assert_uint_eq(pil_get_u16(&q[0]), 0);
    ck_assert_uint_eq(pil_get_u32(&q[20]), 1110);
}
END_TEST

// ---- the two sides together

START_TEST(test_loopback_hello)
{
    Loopback lb;
    const sil::pil::Frame f = lb.one(PIL_MSG_HELLO, 1, sil::pil::hello_payload());
    ck_assert_uint_eq(f.type, PIL_MSG_HELLO | PIL_MSG_REPLY);
    ck_assert_uint_eq(f.seq, 1);
    const sil::pil::HelloReply h = sil::pil::decode_hello_reply(f.payload);
    ck_assert_uint_eq(h.version, PIL_PROTOCOL_VERSION);
    ck_assert_uint_eq(h.max_payload, PIL_MAX_PAYLOAD);
    ck_assert_uint_eq(h.core_clock_hz, 1234567u);
    ck_assert_uint_eq(h.counter_kind, PIL_COUNTER_SYSTICK_TICKS);
    ck_assert_uint_eq(h.method_count, DOCK_METHOD_COUNT);
    ck_assert_uint_eq(h.counter_overhead, 100); // two reads 100 counts apart at init
    ck_assert_uint_eq(h.stack_bytes, 2048);
    ck_assert_uint_eq(h.stack_max_used, 296);
}
END_TEST

START_TEST(test_loopback_laws)
{
    // Every law: CONFIG with every row of its table, then 400 steps; the firmware's handler and
    // the host's dock_law_step see the same floats and must give the same bits.
    for (int m = DOCK_METHOD_FIRST; m <= DOCK_METHOD_LAST; ++m) {
        Loopback lb;
        std::uint16_t seq = 1;
        (void)lb.one(PIL_MSG_HELLO, seq++, sil::pil::hello_payload());
        dock_law_params_t params{};
        ck_assert_int_eq(dock_law_default_params(static_cast<dock_method_t>(m), 0.1f, &params), DOCK_OK);
        dock_law_state_t state{};
        ck_assert_int_eq(dock_law_init(&state, &params), DOCK_OK);
        const std::vector<sil::pil::ParamValue> rows = all_rows(params);
        const sil::pil::Frame c =
            lb.one(PIL_MSG_CONFIG, seq++, sil::pil::config_payload(static_cast<std::uint8_t>(m), rows));
        ck_assert_uint_eq(c.type, PIL_MSG_CONFIG | PIL_MSG_REPLY);
        const sil::pil::ConfigReply cr = sil::pil::decode_config_reply(c.payload);
        ck_assert_int_eq(cr.status, DOCK_OK);
        ck_assert_int_eq(cr.bad_index, -1);
        ck_assert_uint_eq(cr.table_count, rows.size());
        // the handler's params are the host's, byte for byte (every field is a table row)
        ck_assert_int_eq(std::memcmp(&lb.srv.params, &params, sizeof params), 0);
        for (int k = 0; k < 400; ++k) {
            const sil::pil::StepInput in = input_at(k);
            const sil::pil::Frame s = lb.one(PIL_MSG_STEP, seq, sil::pil::step_payload(in));
            ck_assert_uint_eq(s.type, PIL_MSG_STEP | PIL_MSG_REPLY);
            ck_assert_uint_eq(s.seq, seq);
            ++seq;
            const sil::pil::StepReply r = sil::pil::decode_step_reply(s.payload);
            const dock_input_t din = dock_input_of(in);
            dock_output_t out{};
            const dock_status_t st = dock_law_step(&state, &params, &din, &out);
            ck_assert_int_eq(r.status, st);
            ck_assert_msg(same_bits(r.heading_ref_rad, out.heading_ref_rad) &&
                              same_bits(r.surge_ref_mps, out.surge_ref_mps),
                          "method %d step %d: %.9g/%.9g vs %.9g/%.9g", m, k, r.heading_ref_rad, r.surge_ref_mps,
                          out.heading_ref_rad, out.surge_ref_mps);
            ck_assert_int_eq(r.mode, out.mode);
            ck_assert_uint_eq(r.flags, out.flags);
            ck_assert_uint_eq(r.counter, 250);          // 350 counts per read minus the overhead of 100
            ck_assert_uint_eq(r.stack_step_bytes, 200); // used 296 - depth 96
            ck_assert_uint_eq(r.stack_max_used, 296);
        }
        // RESET: the law starts over; the next step equals a fresh law's first step
        const sil::pil::Frame rs = lb.one(PIL_MSG_RESET, seq++, {});
        ck_assert_int_eq(sil::pil::decode_reset_reply(rs.payload), DOCK_OK);
        dock_law_state_t fresh{};
        ck_assert_int_eq(dock_law_init(&fresh, &params), DOCK_OK);
        const sil::pil::StepInput in0 = input_at(0);
        const dock_input_t d0 = dock_input_of(in0);
        dock_output_t o0{};
        ck_assert_int_eq(dock_law_step(&fresh, &params, &d0, &o0), DOCK_OK);
        const sil::pil::StepReply r0 =
            sil::pil::decode_step_reply(lb.one(PIL_MSG_STEP, seq++, sil::pil::step_payload(in0)).payload);
        ck_assert(same_bits(r0.heading_ref_rad, o0.heading_ref_rad));
        ck_assert_int_eq(r0.mode, o0.mode);
    }
}
END_TEST

// Every row of the supervisor's table, in table order.
std::vector<sil::pil::ParamValue> supervisor_rows(const dock_go_around_params_t& p)
{
    const dock_param_desc_t* table = nullptr;
    std::uint32_t count = 0;
    std::vector<sil::pil::ParamValue> rows;
    ck_assert_int_eq(dock_go_around_param_table(&table, &count), DOCK_OK);
    for (std::uint32_t i = 0; i < count; ++i) {
        float v = 0.0f;
        ck_assert_int_eq(dock_param_table_get(table, count, &p, i, &v), DOCK_OK);
        rows.push_back({static_cast<std::uint16_t>(i), v});
    }
    return rows;
}

START_TEST(test_loopback_supervised)
{
    // Every law wrapped in the go-around supervisor: CONFIG, then SUPERVISOR with every row of its
    // table (accept_g_min 1 and max_attempts 2: the first gate aborts), 400 steps; the handler and
    // the host's dock_go_around_step must give the same bits. RESET resets both; SUPERVISOR NONE
    // and a new CONFIG leave the law alone.
    for (int m = DOCK_METHOD_FIRST; m <= DOCK_METHOD_LAST; ++m) {
        Loopback lb;
        std::uint16_t seq = 1;
        (void)lb.one(PIL_MSG_HELLO, seq++, sil::pil::hello_payload());
        dock_law_params_t params{};
        ck_assert_int_eq(dock_law_default_params(static_cast<dock_method_t>(m), 0.1f, &params), DOCK_OK);
        dock_law_state_t state{};
        ck_assert_int_eq(dock_law_init(&state, &params), DOCK_OK);
        dock_go_around_params_t gp{};
        ck_assert_int_eq(dock_go_around_default_params(&gp), DOCK_OK);
        gp.accept_g_min = 1.0f;
        gp.max_attempts = 2.0f;
        dock_go_around_state_t gs{};
        ck_assert_int_eq(dock_go_around_init(&gs, &gp), DOCK_OK);
        expect_error(lb.one(PIL_MSG_SUPERVISOR, seq++, sil::pil::supervisor_payload(1, supervisor_rows(gp))),
                     PIL_ERR_NOT_CONFIGURED, "SUPERVISOR before CONFIG");
        (void)lb.one(PIL_MSG_CONFIG, seq++, sil::pil::config_payload(static_cast<std::uint8_t>(m), all_rows(params)));
        const sil::pil::Frame c =
            lb.one(PIL_MSG_SUPERVISOR, seq++, sil::pil::supervisor_payload(1, supervisor_rows(gp)));
        ck_assert_uint_eq(c.type, PIL_MSG_SUPERVISOR | PIL_MSG_REPLY);
        const sil::pil::ConfigReply cr = sil::pil::decode_supervisor_reply(c.payload);
        ck_assert_int_eq(cr.status, DOCK_OK);
        ck_assert_int_eq(cr.bad_index, -1);
        ck_assert_uint_eq(cr.table_count, supervisor_rows(gp).size());
        ck_assert_int_eq(std::memcmp(&lb.srv.ga_params, &gp, sizeof gp), 0); // every field a row
        int own = 0;
        for (int k = 0; k < 400; ++k) {
            const sil::pil::StepInput in = input_at(k);
            const sil::pil::StepReply r =
                sil::pil::decode_step_reply(lb.one(PIL_MSG_STEP, seq++, sil::pil::step_payload(in)).payload);
            const dock_input_t din = dock_input_of(in);
            dock_output_t out{};
            const dock_status_t st = dock_go_around_step(&gs, &gp, &state, &params, &din, &out);
            ck_assert_int_eq(r.status, st);
            ck_assert_msg(same_bits(r.heading_ref_rad, out.heading_ref_rad) &&
                              same_bits(r.surge_ref_mps, out.surge_ref_mps),
                          "method %d step %d: %.9g/%.9g vs %.9g/%.9g", m, k, r.heading_ref_rad, r.surge_ref_mps,
                          out.heading_ref_rad, out.surge_ref_mps);
            ck_assert_int_eq(r.mode, out.mode);
            ck_assert_uint_eq(r.flags, out.flags);
            own += (out.flags & DOCK_FLAG_GO_AROUND) != 0u ? 1 : 0;
        }
        ck_assert_int_eq(std::memcmp(&lb.srv.ga_state, &gs, sizeof gs), 0);
        ck_assert_int_gt(own, 0); // the supervisor drove some steps
        // RESET: both start over
        ck_assert_int_eq(sil::pil::decode_reset_reply(lb.one(PIL_MSG_RESET, seq++, {}).payload), DOCK_OK);
        dock_go_around_state_t fresh{};
        ck_assert_int_eq(dock_go_around_init(&fresh, &gp), DOCK_OK);
        ck_assert_int_eq(std::memcmp(&lb.srv.ga_state, &fresh, sizeof fresh), 0);
        // refusals: an unknown supervisor, rows missing, NONE with rows, a value the supervisor refuses
        std::vector<sil::pil::ParamValue> rows = supervisor_rows(gp);
        expect_error(lb.one(PIL_MSG_SUPERVISOR, seq++, sil::pil::supervisor_payload(2, rows)), PIL_ERR_CONFIG,
                     "supervisor 2");
        expect_error(lb.one(PIL_MSG_SUPERVISOR, seq++, sil::pil::supervisor_payload(1, {rows[0]})), PIL_ERR_CONFIG,
                     "a row missing");
        expect_error(lb.one(PIL_MSG_SUPERVISOR, seq++, sil::pil::supervisor_payload(0, {rows[0]})), PIL_ERR_CONFIG,
                     "none with rows");
        rows[0].value = std::numeric_limits<float>::quiet_NaN();
        const sil::pil::ConfigReply bad = sil::pil::decode_supervisor_reply(
            lb.one(PIL_MSG_SUPERVISOR, seq++, sil::pil::supervisor_payload(1, rows)).payload);
        ck_assert_int_eq(bad.status, DOCK_E_PARAM_NONFINITE);
        ck_assert_int_eq(bad.bad_index, 0);
        ck_assert_int_eq(lb.srv.supervised, 0); // refused: the law alone
        (void)lb.one(PIL_MSG_SUPERVISOR, seq++, sil::pil::supervisor_payload(1, supervisor_rows(gp)));
        ck_assert_int_eq(lb.srv.supervised, 1);
        ck_assert_int_eq(sil::pil::decode_supervisor_reply(
                             lb.one(PIL_MSG_SUPERVISOR, seq++, sil::pil::supervisor_payload(0, {})).payload)
                             .status,
                         DOCK_OK);
        ck_assert_int_eq(lb.srv.supervised, 0);
        (void)lb.one(PIL_MSG_SUPERVISOR, seq++, sil::pil::supervisor_payload(1, supervisor_rows(gp)));
        (void)lb.one(PIL_MSG_CONFIG, seq++, sil::pil::config_payload(static_cast<std::uint8_t>(m), all_rows(params)));
        ck_assert_int_eq(lb.srv.supervised, 0); // a new CONFIG: the law alone
    }
}
END_TEST

START_TEST(test_loopback_refusals)
{
    const auto v = load_vectors();
    Loopback lb;
    // STEP and RESET before any CONFIG
    expect_error(lb.one(PIL_MSG_STEP, 10, sil::pil::step_payload(input_at(0))), PIL_ERR_NOT_CONFIGURED, "step first");
    expect_error(lb.one(PIL_MSG_RESET, 11, {}), PIL_ERR_NOT_CONFIGURED, "reset first");
    // HELLO starts the sequence anew; a wrong version is refused
    expect_error(lb.one(PIL_MSG_HELLO, 1, {1, 0}), PIL_ERR_VERSION, "version 1 (before the supervisor)");
    expect_error(lb.one(PIL_MSG_HELLO, 1, {3, 0}), PIL_ERR_VERSION, "version 3");
    expect_error(lb.one(PIL_MSG_HELLO, 2, {1}), PIL_ERR_LENGTH, "short hello");
    (void)lb.one(PIL_MSG_HELLO, 1, sil::pil::hello_payload());
    // sequence: 3 after 1 is refused, naming 2; 2 is then accepted
    const sil::pil::Frame skip = lb.one(PIL_MSG_RESET, 3, {});
    expect_error(skip, PIL_ERR_SEQUENCE, "skip");
    ck_assert_uint_eq(sil::pil::decode_error(skip.payload).expected_seq, 2);
    std::uint16_t seq = 2;
    expect_error(lb.one(0x10, seq++, {}), PIL_ERR_TYPE, "unknown type");
    expect_error(lb.one(PIL_MSG_STEP | PIL_MSG_REPLY, seq++, {}), PIL_ERR_TYPE, "a reply sent to the firmware");
    // CONFIG shapes: length, method, missing / repeated / unknown rows
    dock_law_params_t pp{};
    ck_assert_int_eq(dock_law_default_params(DOCK_METHOD_PURE_PURSUIT, 0.1f, &pp), DOCK_OK);
    std::vector<sil::pil::ParamValue> rows = all_rows(pp); // dt_s, lookahead_m
    ck_assert_uint_eq(rows.size(), 2);
    Bytes cfg = sil::pil::config_payload(DOCK_METHOD_PURE_PURSUIT, rows);
    Bytes bad_len = cfg;
    bad_len[1] = 3; // says 3 pairs, carries 2
    expect_error(lb.one(PIL_MSG_CONFIG, seq++, bad_len), PIL_ERR_LENGTH, "pair count");
    expect_error(lb.one(PIL_MSG_CONFIG, seq++, sil::pil::config_payload(DOCK_METHOD_COUNT + 1, rows)), PIL_ERR_CONFIG,
                 "method past the table");
    expect_error(lb.one(PIL_MSG_CONFIG, seq++, sil::pil::config_payload(DOCK_METHOD_PURE_PURSUIT, {rows[0]})),
                 PIL_ERR_CONFIG, "a row missing");
    expect_error(lb.one(PIL_MSG_CONFIG, seq++, sil::pil::config_payload(DOCK_METHOD_PURE_PURSUIT, {rows[0], rows[0]})),
                 PIL_ERR_CONFIG, "a row twice");
    expect_error(
        lb.one(PIL_MSG_CONFIG, seq++, sil::pil::config_payload(DOCK_METHOD_PURE_PURSUIT, {rows[0], {7, 1.0f}})),
        PIL_ERR_CONFIG, "row 7");
    // CONFIG values the law refuses: the reply names the row and the status
    std::vector<sil::pil::ParamValue> neg = rows;
    neg[1].value = -5.0f; // lookahead_m <= 0
    sil::pil::ConfigReply cr = sil::pil::decode_config_reply(
        lb.one(PIL_MSG_CONFIG, seq++, sil::pil::config_payload(DOCK_METHOD_PURE_PURSUIT, neg)).payload);
    ck_assert_int_eq(cr.status, DOCK_E_PARAM_RANGE);
    ck_assert_int_eq(cr.bad_index, 1);
    std::vector<sil::pil::ParamValue> nan = rows;
    nan[0].value = std::numeric_limits<float>::quiet_NaN();
    cr = sil::pil::decode_config_reply(
        lb.one(PIL_MSG_CONFIG, seq++, sil::pil::config_payload(DOCK_METHOD_PURE_PURSUIT, nan)).payload);
    ck_assert_int_eq(cr.status, DOCK_E_PARAM_NONFINITE);
    ck_assert_int_eq(cr.bad_index, 0);
    // a refused CONFIG leaves the law unconfigured
    expect_error(lb.one(PIL_MSG_STEP, seq++, sil::pil::step_payload(input_at(0))), PIL_ERR_NOT_CONFIGURED,
                 "after refusal");
    // the cross-parameter rule of the sliding path: its table's rows, one out of order
    dock_law_params_t sp{};
    ck_assert_int_eq(dock_law_default_params(DOCK_METHOD_SLIDING_PATH, 0.1f, &sp), DOCK_OK);
    std::vector<sil::pil::ParamValue> sp_rows = all_rows(sp);
    std::uint32_t lo = 0, hi = 0;
    ck_assert_int_eq(dock_law_param_find(DOCK_METHOD_SLIDING_PATH, "srg_enter_half_width_m", &lo), DOCK_OK);
    ck_assert_int_eq(dock_law_param_find(DOCK_METHOD_SLIDING_PATH, "srg_leave_half_width_m", &hi), DOCK_OK);
    std::swap(sp_rows[lo].value, sp_rows[hi].value); // enter band wider than the leave band
    cr = sil::pil::decode_config_reply(
        lb.one(PIL_MSG_CONFIG, seq++, sil::pil::config_payload(DOCK_METHOD_SLIDING_PATH, sp_rows)).payload);
    ck_assert_int_eq(cr.status, DOCK_E_PARAM_ORDER);
    ck_assert_int_eq(cr.bad_index, -1);
    // rows in any order are accepted
    std::vector<sil::pil::ParamValue> rev(rows.rbegin(), rows.rend());
    cr = sil::pil::decode_config_reply(
        lb.one(PIL_MSG_CONFIG, seq++, sil::pil::config_payload(DOCK_METHOD_PURE_PURSUIT, rev)).payload);
    ck_assert_int_eq(cr.status, DOCK_OK);
    expect_error(lb.one(PIL_MSG_STEP, seq++, Bytes(35, 0)), PIL_ERR_LENGTH, "short step");
    expect_error(lb.one(PIL_MSG_INJECT, seq++, {9}), PIL_ERR_INJECT, "fault 9");
    // frames the parser refuses: bad CRC, length over the maximum; flags
    for (auto it = v.lower_bound("bad"); it != v.upper_bound("bad"); ++it) {
        const std::vector<std::string>& w = it->second;
        if (w[2] == "crc" || w[2] == "length" || w[2] == "flags") {
            const std::vector<sil::pil::Frame> r = lb.push(unhex(w[3]));
            ck_assert_msg(r.size() == 1, "%s: %zu replies", w[1].c_str(), r.size());
            expect_error(r[0], w[2] == "crc" ? PIL_ERR_CRC : (w[2] == "length" ? PIL_ERR_LENGTH : PIL_ERR_FLAGS),
                         w[1].c_str());
        }
    }
    // none of those moved the sequence: the next number is still accepted
    ck_assert_uint_eq(lb.one(PIL_MSG_STEP, seq, sil::pil::step_payload(input_at(0))).type,
                      PIL_MSG_STEP | PIL_MSG_REPLY);
}
END_TEST

START_TEST(test_loopback_injected_reply_faults)
{
    Loopback lb;
    std::uint16_t seq = 1;
    (void)lb.one(PIL_MSG_HELLO, seq++, sil::pil::hello_payload());
    dock_law_params_t pp{};
    ck_assert_int_eq(dock_law_default_params(DOCK_METHOD_CROSS_TRACK, 0.1f, &pp), DOCK_OK);
    (void)lb.one(PIL_MSG_CONFIG, seq++, sil::pil::config_payload(DOCK_METHOD_CROSS_TRACK, all_rows(pp)));
    // wrong sequence number on the next STEP reply only
    ck_assert_uint_eq(sil::pil::decode_inject_reply(lb.one(PIL_MSG_INJECT, seq++, {PIL_FAULT_WRONG_SEQUENCE}).payload),
                      PIL_FAULT_WRONG_SEQUENCE);
    ck_assert_uint_eq(lb.one(PIL_MSG_STEP, seq, sil::pil::step_payload(input_at(0))).seq, seq + 1);
    ++seq;
    ck_assert_uint_eq(lb.one(PIL_MSG_STEP, seq, sil::pil::step_payload(input_at(1))).seq, seq);
    ++seq;
    // corrupted CRC on the next STEP reply: the host's reader refuses it
    (void)lb.one(PIL_MSG_INJECT, seq++, {PIL_FAULT_CORRUPT_REPLY});
    bool crc = false;
    try {
        (void)lb.push(sil::pil::encode_frame(PIL_MSG_STEP, seq++, sil::pil::step_payload(input_at(2))));
    } catch (const sil::PilError& e) {
        crc = e.failure() == sil::PilFailure::Crc;
    }
    ck_assert(crc);
}
END_TEST

START_TEST(test_params_fully_described)
{
    // Sending every table row reproduces the params only if every field of every law's params
    // struct is a row of its table (4-byte float or int32 fields): size = 4 * rows.
#define PIL_CHECK_LAW_SIZE(id, TAG, prefix, name)                                                                      \
    do {                                                                                                               \
        const dock_param_desc_t* t = nullptr;                                                                          \
        std::uint32_t n = 0;                                                                                           \
        ck_assert_int_eq(dock_law_param_table(static_cast<dock_method_t>(id), &t, &n), DOCK_OK);                       \
        ck_assert_msg(sizeof(dock_##prefix##_params_t) == 4u * n, "%s: %zu bytes, %u rows", name,                      \
                      sizeof(dock_##prefix##_params_t), n);                                                            \
        ck_assert_uint_le(n, PIL_MAX_CONFIG_PAIRS);                                                                    \
    } while (0);
    DOCK_LAWS(PIL_CHECK_LAW_SIZE)
#undef PIL_CHECK_LAW_SIZE
}
END_TEST

static Suite* pil_protocol_suite()
{
    Suite* s = suite_create("pil_protocol");
    TCase* host = tcase_create("host");
    tcase_add_test(host, test_host_crc);
    tcase_add_test(host, test_host_frames);
    tcase_add_test(host, test_host_bad_frames);
    tcase_add_test(host, test_host_payloads);
    tcase_add_test(host, test_host_fault_text);
    suite_add_tcase(s, host);
    TCase* fw = tcase_create("firmware");
    tcase_add_test(fw, test_firmware_crc);
    tcase_add_test(fw, test_firmware_frames);
    tcase_add_test(fw, test_firmware_bad_frames);
    tcase_add_test(fw, test_firmware_payloads);
    suite_add_tcase(s, fw);
    TCase* lb = tcase_create("loopback");
    tcase_add_test(lb, test_loopback_hello);
    tcase_add_test(lb, test_loopback_laws);
    tcase_add_test(lb, test_loopback_supervised);
    tcase_add_test(lb, test_loopback_refusals);
    tcase_add_test(lb, test_loopback_injected_reply_faults);
    tcase_add_test(lb, test_params_fully_described);
    tcase_set_timeout(lb, 60);
    suite_add_tcase(s, lb);
    return s;
}

int main(int argc, char** argv)
{
    if (argc != 2) {
        std::fprintf(stderr, "usage: test_pil_protocol VECTORS_FILE\n");
        return 2;
    }
    g_vectors_path = argv[1];
    SRunner* r = srunner_create(pil_protocol_suite());
    srunner_run_all(r, CK_NORMAL);
    const int failed = srunner_ntests_failed(r);
    srunner_free(r);
    return failed == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
