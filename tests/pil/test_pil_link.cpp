// Check suite of the PIL link with QEMU (sil/pil/pil_link.hpp, docs/pil.md):
//  - start, HELLO, stop: the process is reaped, nothing is left;
//  - every law on the emulated Cortex-M4F against dock_law_step on the host over the same 400
//    inputs (status, mode and flags equal, references within 1e-5; bit-identical steps counted);
//  - every law wrapped in the go-around supervisor on the target against dock_go_around_step on the
//    host (the same checks), and the supervisor's cost on top of the law: the same 400 inputs run
//    by the law alone after a new CONFIG, step by step while the law's state is the same on both;
//  - faults, each in bounded time and with QEMU gone afterwards: a corrupted reply, a firmware
//    that stops answering, a hard fault, a wrong sequence number, a corrupted request, QEMU killed
//    from outside, a garbage image, a QEMU that refuses to start, a firmware that never answers
//    HELLO, no QEMU;
//  - QEMU dies with the process that started it (PR_SET_PDEATHSIG), checked as a subreaper.
// The faults are injected with the protocol's INJECT request (PIL_FAULT_*), the silent firmware
// is the test image dock-pil-mute.elf.
// usage: test_pil_link FIRMWARE MUTE_FIRMWARE QEMU
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include "libdock/dock_law.h"
#include "libdock/dock_params.h"
#include "libdock/go_around.h"
#include "pil_test_support.hpp"
#include "sil/pil/pil_link.hpp"

#include <check.h>

namespace
{

const char* g_firmware = nullptr;
const char* g_mute = nullptr;
const char* g_qemu = nullptr;

sil::PilEndpoint endpoint()
{
    sil::PilEndpoint ep;
    ep.firmware_path = g_firmware;
    ep.qemu_path = g_qemu;
    return ep;
}

double seconds_since(std::chrono::steady_clock::time_point t0)
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// The process is gone and reaped: no such process, and not a child of ours any more.
void expect_gone(pid_t pid)
{
    ck_assert_int_gt(pid, 0);
    int status = 0;
    errno = 0;
    ck_assert_int_eq(waitpid(pid, &status, WNOHANG), -1);
    ck_assert_int_eq(errno, ECHILD);
    errno = 0;
    ck_assert_int_eq(kill(pid, 0), -1);
    ck_assert_int_eq(errno, ESRCH);
}

// No child process of ours at all (running or zombie).
void expect_no_children()
{
    int status = 0;
    errno = 0;
    ck_assert_int_eq(waitpid(-1, &status, WNOHANG), -1);
    ck_assert_int_eq(errno, ECHILD);
}

// A link running cross-track, ready to step.
struct Running {
    sil::PilLink link;
    dock_law_params_t params{};
    explicit Running(const sil::PilEndpoint& ep) : link(ep)
    {
        ck_assert_int_eq(dock_law_default_params(DOCK_METHOD_CROSS_TRACK, 0.1f, &params), DOCK_OK);
        (void)link.configure(DOCK_METHOD_CROSS_TRACK, pil_test::all_rows(params));
        for (int k = 0; k < 3; ++k) {
            ck_assert_int_eq(link.step(pil_test::input_at(k)).status, DOCK_OK);
        }
    }
};

// Runs f, which must throw PilError of kind `want` within `limit_s`; returns its message.
template <typename F> std::string expect_failure(F&& f, sil::PilFailure want, double limit_s)
{
    const auto t0 = std::chrono::steady_clock::now();
    std::string what;
    bool threw = false;
    try {
        f();
    } catch (const sil::PilError& e) {
        threw = true;
        what = e.what();
        ck_assert_msg(e.failure() == want, "failure '%s' (%s), expected %s", e.what(),
                      sil::pil_failure_name(e.failure()), sil::pil_failure_name(want));
    }
    const double dt = seconds_since(t0);
    ck_assert_msg(threw, "no PilError");
    ck_assert_msg(dt < limit_s, "took %.3f s (limit %.3f s): %s", dt, limit_s, what.c_str());
    std::printf("  %-9s after %.3f s: %s\n", sil::pil_failure_name(want), dt, what.c_str());
    return what;
}

// An image that never answers HELLO: a start-up failure after the start-up time, nothing left.
void expect_no_hello(const char* image)
{
    sil::PilEndpoint ep = endpoint();
    ep.firmware_path = image;
    ep.startup_timeout_ms = 500;
    const std::string what = expect_failure([&] { sil::PilLink link(ep); }, sil::PilFailure::Startup, 0.5 + 1.5);
    ck_assert(what.find("no reply to HELLO") != std::string::npos);
    expect_no_children();
}

} // namespace

START_TEST(test_start_stop)
{
    const auto t0 = std::chrono::steady_clock::now();
    sil::PilLink link(endpoint());
    const double startup = seconds_since(t0);
    const sil::pil::HelloReply& h = link.hello();
    ck_assert_uint_eq(h.version, PIL_PROTOCOL_VERSION);
    ck_assert_uint_eq(h.max_payload, PIL_MAX_PAYLOAD);
    ck_assert_uint_eq(h.core_clock_hz, 25000000u);
    ck_assert_uint_eq(h.counter_kind, PIL_COUNTER_SYSTICK_TICKS);
    ck_assert_uint_eq(h.method_count, DOCK_METHOD_COUNT);
    ck_assert_uint_eq(h.stack_bytes, 4096u);
    ck_assert_uint_gt(h.stack_max_used, 0u);
    ck_assert_uint_lt(h.stack_max_used, 1024u);
    // -icount shift=7: 128 ns per instruction at 25 MHz = 3.2 ticks, 1 / 3.2 = 0.3125 instructions per tick
    ck_assert_double_eq_tol(link.instructions_per_count(), 0.3125, 1e-12);
    const pid_t pid = link.pid();
    ck_assert_int_gt(pid, 0);
    ck_assert_int_eq(kill(pid, 0), 0);
    const auto t1 = std::chrono::steady_clock::now();
    link.stop();
    const double stop = seconds_since(t1);
    ck_assert_int_eq(link.pid(), -1);
    expect_gone(pid);
    link.stop(); // idempotent
    expect_no_children();
    std::printf("  start-up (QEMU to HELLO reply) %.3f s, stop %.3f s\n", startup, stop);
    ck_assert_double_lt(stop, 1.5);
}
END_TEST

START_TEST(test_laws_on_target)
{
    // Each law on the emulated Cortex-M4F and on the host, the same 400 inputs.
    int total_identical = 0;
    int total = 0;
    for (int m = DOCK_METHOD_FIRST; m <= DOCK_METHOD_LAST; ++m) {
        const char* name = "?";
        ck_assert_int_eq(dock_method_name(static_cast<dock_method_t>(m), &name), DOCK_OK);
        sil::PilLink link(endpoint());
        dock_law_params_t params{};
        ck_assert_int_eq(dock_law_default_params(static_cast<dock_method_t>(m), 0.1f, &params), DOCK_OK);
        dock_law_state_t state{};
        ck_assert_int_eq(dock_law_init(&state, &params), DOCK_OK);
        const sil::pil::ConfigReply c = link.configure(static_cast<std::uint8_t>(m), pil_test::all_rows(params));
        ck_assert_int_eq(c.status, DOCK_OK);
        int identical = 0;
        double max_dh = 0.0, max_du = 0.0;
        std::int64_t max_ulp = 0;
        double ins_sum = 0.0, ins_max = 0.0, ins_min = 1e30;
        std::uint32_t stack_step = 0, stack_max = 0;
        const int n = 400;
        for (int k = 0; k < n; ++k) {
            const sil::pil::StepInput in = pil_test::input_at(k);
            const sil::pil::StepReply r = link.step(in);
            const dock_input_t din = pil_test::dock_input_of(in);
            dock_output_t out{};
            const dock_status_t st = dock_law_step(&state, &params, &din, &out);
            ck_assert_int_eq(r.status, st);
            ck_assert_msg(r.mode == out.mode && r.flags == out.flags, "%s step %d: mode/flags %d/%u vs %d/%u", name, k,
                          r.mode, r.flags, out.mode, out.flags);
            const double dh = std::fabs(static_cast<double>(r.heading_ref_rad) - out.heading_ref_rad);
            const double du = std::fabs(static_cast<double>(r.surge_ref_mps) - out.surge_ref_mps);
            ck_assert_msg(dh <= 1e-5 && du <= 1e-5, "%s step %d: heading %.9g vs %.9g, surge %.9g vs %.9g", name, k,
                          r.heading_ref_rad, out.heading_ref_rad, r.surge_ref_mps, out.surge_ref_mps);
            max_dh = std::max(max_dh, dh);
            max_du = std::max(max_du, du);
            max_ulp = std::max(max_ulp, pil_test::ulp_distance(r.heading_ref_rad, out.heading_ref_rad));
            identical += pil_test::same_bits(r.heading_ref_rad, out.heading_ref_rad) &&
                         pil_test::same_bits(r.surge_ref_mps, out.surge_ref_mps);
            const double ins = r.counter * link.instructions_per_count();
            ins_sum += ins;
            ins_max = std::max(ins_max, ins);
            ins_min = std::min(ins_min, ins);
            stack_step = std::max(stack_step, r.stack_step_bytes);
            stack_max = std::max(stack_max, r.stack_max_used);
        }
        ck_assert_uint_gt(stack_step, 0u);
        ck_assert_uint_lt(stack_max, 2048u); // half the firmware's 4096-byte stack at most
        ck_assert_double_gt(ins_min, 50.0);
        std::printf("  %-12s %d/%d steps bit-identical, max |d heading| %.3g rad (%lld ulp), max |d surge| %.3g m/s; "
                    "instructions/step mean %.0f min %.0f max %.0f; stack: step %u B, high-water %u B\n",
                    name, identical, n, max_dh, static_cast<long long>(max_ulp), max_du, ins_sum / n, ins_min, ins_max,
                    stack_step, stack_max);
        total_identical += identical;
        total += n;
    }
    std::printf("  all laws: %d/%d steps bit-identical\n", total_identical, total);
    expect_no_children();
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

START_TEST(test_supervised_on_target)
{
    // Each law in the supervisor on the target and on the host, the same 400 inputs, twice: the
    // supervisor's defaults (its gate aborts at step 262: x -7.6 m, y 1.4 m, heading 0.23 rad;
    // STOP from there on, the input's speed never drops), and accept_g_min -100 (every g_p passes:
    // the gate commits and the law drives every step). Then, on the same firmware, CONFIG again (the law alone) and the
    // same inputs: until the supervisor's first own step the law's state is the same in both, so the difference of the
    // step's counts is the supervisor's cost on top of the law.
    for (int forced = 0; forced < 2; ++forced) {
        for (int m = DOCK_METHOD_FIRST; m <= DOCK_METHOD_LAST; ++m) {
            const char* name = "?";
            ck_assert_int_eq(dock_method_name(static_cast<dock_method_t>(m), &name), DOCK_OK);
            sil::PilLink link(endpoint());
            dock_law_params_t params{};
            ck_assert_int_eq(dock_law_default_params(static_cast<dock_method_t>(m), 0.1f, &params), DOCK_OK);
            dock_law_state_t state{};
            ck_assert_int_eq(dock_law_init(&state, &params), DOCK_OK);
            dock_go_around_params_t gp{};
            ck_assert_int_eq(dock_go_around_default_params(&gp), DOCK_OK);
            if (forced) {
                gp.accept_g_min = -100.0f;
            }
            dock_go_around_state_t gs{};
            ck_assert_int_eq(dock_go_around_init(&gs, &gp), DOCK_OK);
            ck_assert_int_eq(link.configure(static_cast<std::uint8_t>(m), pil_test::all_rows(params)).status, DOCK_OK);
            ck_assert_int_eq(link.supervise(PIL_SUPERVISOR_GO_AROUND, supervisor_rows(gp)).status, DOCK_OK);
            const int n = 400;
            std::vector<double> sup_ins(n), bare_ins(n);
            int first_own = n, own = 0, committed = 0;
            double own_sum = 0.0, own_max = 0.0;
            std::uint32_t stack_sup = 0, stack_bare = 0, hwm = 0;
            for (int k = 0; k < n; ++k) {
                const sil::pil::StepInput in = pil_test::input_at(k);
                const sil::pil::StepReply r = link.step(in);
                const dock_input_t din = pil_test::dock_input_of(in);
                dock_output_t out{};
                const dock_status_t st = dock_go_around_step(&gs, &gp, &state, &params, &din, &out);
                ck_assert_int_eq(r.status, st);
                ck_assert_msg(r.mode == out.mode && r.flags == out.flags, "%s step %d: mode/flags %d/%u vs %d/%u", name,
                              k, r.mode, r.flags, out.mode, out.flags);
                ck_assert_msg(std::fabs(static_cast<double>(r.heading_ref_rad) - out.heading_ref_rad) <= 1e-5 &&
                                  std::fabs(static_cast<double>(r.surge_ref_mps) - out.surge_ref_mps) <= 1e-5,
                              "%s supervised step %d: heading %.9g vs %.9g, surge %.9g vs %.9g", name, k,
                              r.heading_ref_rad, out.heading_ref_rad, r.surge_ref_mps, out.surge_ref_mps);
                sup_ins[static_cast<std::size_t>(k)] = r.counter * link.instructions_per_count();
                if ((out.flags & DOCK_FLAG_GO_AROUND) != 0u) {
                    first_own = std::min(first_own, k);
                    ++own;
                    own_sum += sup_ins[static_cast<std::size_t>(k)];
                    own_max = std::max(own_max, sup_ins[static_cast<std::size_t>(k)]);
                }
                committed += (out.flags & DOCK_FLAG_GO_AROUND_COMMITTED) != 0u ? 1 : 0;
                stack_sup = std::max(stack_sup, r.stack_step_bytes);
                hwm = std::max(hwm, r.stack_max_used);
            }
            if (forced) {
                ck_assert_int_eq(own, 0);
                ck_assert_int_gt(committed, 0);
            } else {
                ck_assert_int_gt(own, 0);
            }
            ck_assert_int_eq(link.configure(static_cast<std::uint8_t>(m), pil_test::all_rows(params)).status, DOCK_OK);
            for (int k = 0; k < n; ++k) {
                const sil::pil::StepReply r = link.step(pil_test::input_at(k));
                bare_ins[static_cast<std::size_t>(k)] = r.counter * link.instructions_per_count();
                stack_bare = std::max(stack_bare, r.stack_step_bytes);
                ck_assert_int_eq(r.flags & (DOCK_FLAG_GO_AROUND | DOCK_FLAG_GO_AROUND_COMMITTED), 0u);
            }
            double d_sum = 0.0, d_max = -1e30, d_min = 1e30;
            for (int k = 0; k < first_own; ++k) {
                const double d = sup_ins[static_cast<std::size_t>(k)] - bare_ins[static_cast<std::size_t>(k)];
                d_sum += d;
                d_max = std::max(d_max, d);
                d_min = std::min(d_min, d);
            }
            ck_assert_int_gt(first_own, 10);
            ck_assert_double_gt(d_min, 0.0); // the supervisor's checks cost something every step
            ck_assert_uint_lt(hwm, 2048u);
            std::printf("  %-12s %s: law drives %d steps (%d committed): supervisor +%.0f instructions/step mean, "
                        "+%.0f min, +%.0f max; own steps %d: mean %.0f max %.0f; stack per step %u B (law alone %u B), "
                        "high-water %u B\n",
                        name, forced ? "commits" : "aborts ", first_own, committed, d_sum / first_own, d_min, d_max,
                        own, own > 0 ? own_sum / own : 0.0, own_max, stack_sup, stack_bare, hwm);
        }
    }
    expect_no_children();
}
END_TEST

START_TEST(test_corrupted_reply)
{
    Running r(endpoint());
    const pid_t pid = r.link.pid();
    r.link.inject(PIL_FAULT_CORRUPT_REPLY);
    const std::string what =
        expect_failure([&] { (void)r.link.step(pil_test::input_at(3)); }, sil::PilFailure::Crc, 2.0);
    ck_assert(what.find("bad CRC") != std::string::npos);
    ck_assert_int_eq(r.link.pid(), -1);
    expect_gone(pid);
}
END_TEST

START_TEST(test_firmware_stops_answering)
{
    sil::PilEndpoint ep = endpoint();
    ep.reply_timeout_ms = 300;
    Running r(ep);
    const pid_t pid = r.link.pid();
    r.link.inject(PIL_FAULT_HANG);
    const auto t0 = std::chrono::steady_clock::now();
    const std::string what =
        expect_failure([&] { (void)r.link.step(pil_test::input_at(3)); }, sil::PilFailure::Timeout, 0.3 + 1.5);
    ck_assert_double_ge(seconds_since(t0), 0.3);
    ck_assert(what.find("no reply to STEP") != std::string::npos);
    expect_gone(pid);
}
END_TEST

START_TEST(test_firmware_hard_fault)
{
    Running r(endpoint());
    const pid_t pid = r.link.pid();
    r.link.inject(PIL_FAULT_HARDFAULT);
    const std::string what =
        expect_failure([&] { (void)r.link.step(pil_test::input_at(3)); }, sil::PilFailure::Fault, 2.0);
    ck_assert(what.find("HardFault") != std::string::npos && what.find("UNDEFINSTR") != std::string::npos &&
              what.find("FORCED") != std::string::npos);
    expect_gone(pid);
}
END_TEST

START_TEST(test_wrong_sequence)
{
    Running r(endpoint());
    const pid_t pid = r.link.pid();
    r.link.inject(PIL_FAULT_WRONG_SEQUENCE);
    (void)expect_failure([&] { (void)r.link.step(pil_test::input_at(3)); }, sil::PilFailure::Sequence, 2.0);
    expect_gone(pid);
}
END_TEST

START_TEST(test_corrupted_request)
{
    // A request with one flipped payload bit: the firmware answers ERROR (bad CRC), takes the
    // request's sequence number as not received, and goes on with the next good one.
    Running r(endpoint());
    const std::uint16_t seq = r.link.next_seq();
    std::vector<std::uint8_t> bytes =
        sil::pil::encode_frame(PIL_MSG_STEP, seq, sil::pil::step_payload(pil_test::input_at(3)));
    bytes[PIL_HEADER_BYTES + 1] ^= 0x10u;
    const auto t0 = std::chrono::steady_clock::now();
    const sil::pil::Frame f = r.link.exchange_raw(bytes);
    ck_assert_double_lt(seconds_since(t0), 2.0);
    ck_assert_uint_eq(f.type, PIL_MSG_ERROR);
    const sil::pil::ErrorReply e = sil::pil::decode_error(f.payload);
    ck_assert_uint_eq(e.code, PIL_ERR_CRC);
    ck_assert_uint_eq(e.expected_seq, seq);
    ck_assert_int_eq(r.link.step(pil_test::input_at(3)).status, DOCK_OK);
    // and through the link's own request path a refusal is an error: a sequence gap
    std::vector<std::uint8_t> gap =
        sil::pil::encode_frame(PIL_MSG_RESET, static_cast<std::uint16_t>(r.link.next_seq() + 5), {});
    const sil::pil::Frame g = r.link.exchange_raw(gap);
    ck_assert_uint_eq(g.type, PIL_MSG_ERROR);
    ck_assert_uint_eq(sil::pil::decode_error(g.payload).code, PIL_ERR_SEQUENCE);
}
END_TEST

START_TEST(test_qemu_killed)
{
    Running r(endpoint());
    const pid_t pid = r.link.pid();
    ck_assert_int_eq(kill(pid, SIGKILL), 0);
    const std::string what =
        expect_failure([&] { (void)r.link.step(pil_test::input_at(3)); }, sil::PilFailure::Closed, 2.0);
    ck_assert(what.find("killed by signal 9") != std::string::npos);
    expect_gone(pid);
}
END_TEST

START_TEST(test_garbage_image)
{
    // Not an ELF: refused before QEMU starts (QEMU would load it as a raw image whose "vector
    // table" sends the core nowhere, and the link gave up only after the start-up time; a sweep
    // recorded every run so).
    char path[] = "/tmp/pil_bad_image_XXXXXX";
    const int fd = mkstemp(path);
    ck_assert_int_ge(fd, 0);
    ck_assert_int_eq(write(fd, "not an ELF file\n", 16), 16);
    close(fd);
    sil::PilEndpoint ep = endpoint();
    ep.firmware_path = path;
    const std::string what = expect_failure([&] { sil::PilLink link(ep); }, sil::PilFailure::Startup, 0.5);
    ck_assert_msg(what.find("is not an ELF file") != std::string::npos, "%s", what.c_str());
    expect_no_children();
    unlink(path);
}
END_TEST

START_TEST(test_qemu_refuses)
{
    // QEMU exits at once (an unknown machine): its own message ends up in the error.
    sil::PilEndpoint ep = endpoint();
    ep.machine = "no-such-board";
    const std::string what = expect_failure([&] { sil::PilLink link(ep); }, sil::PilFailure::Startup, 2.0);
    ck_assert_msg(what.find("QEMU exited with status 1") != std::string::npos &&
                      what.find("unsupported machine type") != std::string::npos,
                  "%s", what.c_str());
    expect_no_children();
}
END_TEST

START_TEST(test_silent_firmware)
{
    expect_no_hello(g_mute);
}
END_TEST

START_TEST(test_no_qemu)
{
    sil::PilEndpoint ep = endpoint();
    ep.qemu_path = "/nonexistent/qemu-system-arm";
    bool invalid = false;
    try {
        sil::check_pil_endpoint(ep);
    } catch (const std::invalid_argument& e) {
        invalid = std::string(e.what()).find("/nonexistent/qemu-system-arm") != std::string::npos;
    }
    ck_assert(invalid);
    (void)expect_failure([&] { sil::PilLink link(ep); }, sil::PilFailure::Startup, 1.0);
    ep = endpoint();
    ep.firmware_path = "/nonexistent/dock-pil.elf";
    (void)expect_failure([&] { sil::PilLink link(ep); }, sil::PilFailure::Startup, 1.0);
    ep = endpoint();
    ep.reply_timeout_ms = 0;
    (void)expect_failure([&] { sil::PilLink link(ep); }, sil::PilFailure::Startup, 1.0);
    expect_no_children();
}
END_TEST

START_TEST(test_qemu_dies_with_its_parent)
{
    // This process adopts orphans (subreaper): a child starts a link and is killed with SIGKILL,
    // so it never stops QEMU; QEMU must then die of SIGKILL (its parent-death signal).
    ck_assert_int_eq(prctl(PR_SET_CHILD_SUBREAPER, 1), 0);
    int fds[2];
    ck_assert_int_eq(pipe(fds), 0);
    const pid_t child = fork();
    ck_assert_int_ge(child, 0);
    if (child == 0) {
        close(fds[0]);
        try {
            sil::PilLink link(endpoint());
            const pid_t q = link.pid();
            (void)!write(fds[1], &q, sizeof q);
            for (;;) {
                pause();
            }
        } catch (...) {
            _exit(3);
        }
    }
    close(fds[1]);
    pid_t qemu = -1;
    ck_assert_int_eq(read(fds[0], &qemu, sizeof qemu), static_cast<int>(sizeof qemu));
    close(fds[0]);
    ck_assert_int_gt(qemu, 0);
    ck_assert_int_eq(kill(child, SIGKILL), 0);
    int status = 0;
    ck_assert_int_eq(waitpid(child, &status, 0), child);
    const auto t0 = std::chrono::steady_clock::now();
    pid_t w = 0;
    while ((w = waitpid(qemu, &status, WNOHANG)) == 0 && seconds_since(t0) < 3.0) {
        usleep(5000);
    }
    ck_assert_int_eq(w, qemu);
    ck_assert(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL);
    std::printf("  QEMU gone %.3f s after its parent was killed\n", seconds_since(t0));
    expect_no_children();
}
END_TEST

static Suite* pil_link_suite()
{
    Suite* s = suite_create("pil_link");
    TCase* life = tcase_create("lifecycle");
    tcase_add_test(life, test_start_stop);
    tcase_add_test(life, test_qemu_dies_with_its_parent);
    tcase_set_timeout(life, 60);
    suite_add_tcase(s, life);
    TCase* laws = tcase_create("laws");
    tcase_add_test(laws, test_laws_on_target);
    tcase_add_test(laws, test_supervised_on_target);
    tcase_set_timeout(laws, 600);
    suite_add_tcase(s, laws);
    TCase* faults = tcase_create("faults");
    tcase_add_test(faults, test_corrupted_reply);
    tcase_add_test(faults, test_firmware_stops_answering);
    tcase_add_test(faults, test_firmware_hard_fault);
    tcase_add_test(faults, test_wrong_sequence);
    tcase_add_test(faults, test_corrupted_request);
    tcase_add_test(faults, test_qemu_killed);
    tcase_add_test(faults, test_garbage_image);
    tcase_add_test(faults, test_qemu_refuses);
    tcase_add_test(faults, test_silent_firmware);
    tcase_add_test(faults, test_no_qemu);
    tcase_set_timeout(faults, 60);
    suite_add_tcase(s, faults);
    return s;
}

int main(int argc, char** argv)
{
    if (argc != 4) {
        std::fprintf(stderr, "usage: test_pil_link FIRMWARE MUTE_FIRMWARE QEMU\n");
        return 2;
    }
    g_firmware = argv[1];
    g_mute = argv[2];
    g_qemu = argv[3];
    std::setvbuf(stdout, nullptr, _IOLBF, 0);
    SRunner* r = srunner_create(pil_link_suite());
    srunner_run_all(r, CK_NORMAL);
    const int failed = srunner_ntests_failed(r);
    srunner_free(r);
    return failed == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
