// Check suite of processor-in-the-loop runs (docs/pil.md): sil::run_one with the law on the
// emulated Cortex-M4F against the same identity on the host.
//   level1  every law at Level 1 with no current and with a 0.3 m/s cross current
//   level2  every law at Level 2 with a (0.2, -0.2) m/s current, trial 0 and 1 for two laws
//   faults  a firmware that stops answering, hard-faults or corrupts a reply mid-run: the run ends
//           within the reply timeout, with its result filled and no QEMU left, as the law's
//           guidance_fault for the hard fault and as link_fault for the silent or corrupted link
// Starts are short (-60, 0, 0) to keep the set at about a minute per group on CI's 2 cores.
// PIL and host must agree on the outcome and on whether each section was crossed; the entrance
// values (section crossing positions, headings, courses, crab angles, speeds, times) within
// 1e-6 (m, rad, m/s, s). The firmware's libm (newlib) and the host's (glibc) differ by one ulp on
// some sinf/cosf/atan2f arguments, so a few guidance steps differ in their last bit
// (docs/pil.md, "Agreement"); the results of most runs are bit-identical, and the test counts them.
// What is asserted of the bits: a PIL run is deterministic (QEMU's -icount makes the guest's
// instruction count its clock, and the firmware reads no other input), so the first case of each
// set run again in PIL gives the same result bit for bit; a host / PIL difference can therefore
// only come from the two libms, never from the link or the emulation.
// usage: test_pil_runs FIRMWARE QEMU level1|level2|supervised|faults
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include <dock/run_result_t.hpp>

#include "dock_pil/pil_wire.h"
#include "sil/run/outcome.hpp"
#include "sil/run/run.hpp"
#include "sil/vehicle/guidance_adapter.hpp"
#include "sil/vehicle/methods.hpp"

#include <check.h>

namespace
{

const char* g_firmware = nullptr;
const char* g_qemu = nullptr;

constexpr double kEntranceTolerance = 1e-6;

struct Case {
    int method;
    int level;
    double cx, cy;
    int trial;
    int min_attempts = 1; ///< with the supervisor: attempts at least (and at most max_attempts_expected)
    int max_attempts = 1;
    bool supervised = false; ///< wrapped in the go-around supervisor (its defaults)
};

sil::RunSpec spec_of(const Case& c)
{
    sil::RunSpec s;
    s.method_id = c.method;
    s.level = c.level;
    s.current_x_mps = c.cx;
    s.current_y_mps = c.cy;
    s.current_index = -1;
    s.trial = c.trial;
    s.start_x_m = -60.0;
    s.zero_wall_time = false;
    if (c.supervised) {
        s.supervisor = sil::kGoAroundName;
    }
    return s;
}

sil::PilEndpoint endpoint()
{
    sil::PilEndpoint ep;
    ep.firmware_path = g_firmware;
    ep.qemu_path = g_qemu;
    ep.report = std::make_shared<sil::PilReport>();
    return ep;
}

// The result's fields that describe the entrance: (name, value) pairs.
std::vector<std::pair<const char*, double>> entrance_fields(const dock::run_result_t& r)
{
    return {{"mouth_time_s", r.mouth_time_s},           {"mouth_nose_x_m", r.mouth_nose_x_m},
            {"mouth_nose_y_m", r.mouth_nose_y_m},       {"mouth_nose_z_m", r.mouth_nose_z_m},
            {"mouth_cg_x_m", r.mouth_cg_x_m},           {"mouth_cg_y_m", r.mouth_cg_y_m},
            {"mouth_heading_rad", r.mouth_heading_rad}, {"mouth_course_rad", r.mouth_course_rad},
            {"mouth_crab_rad", r.mouth_crab_rad},       {"mouth_speed_mps", r.mouth_speed_mps},
            {"throat_time_s", r.throat_time_s},         {"throat_nose_y_m", r.throat_nose_y_m},
            {"throat_cg_y_m", r.throat_cg_y_m},         {"throat_heading_rad", r.throat_heading_rad},
            {"throat_course_rad", r.throat_course_rad}, {"throat_crab_rad", r.throat_crab_rad},
            {"throat_speed_mps", r.throat_speed_mps}};
}

// Every field but wall_time_s, byte for byte (the LCM encoding).
bool same_result(dock::run_result_t a, dock::run_result_t b)
{
    a.wall_time_s = 0.0;
    b.wall_time_s = 0.0;
    std::vector<std::uint8_t> ea(static_cast<std::size_t>(a.getEncodedSize()));
    std::vector<std::uint8_t> eb(static_cast<std::size_t>(b.getEncodedSize()));
    a.encode(ea.data(), 0, static_cast<int>(ea.size()));
    b.encode(eb.data(), 0, static_cast<int>(eb.size()));
    return ea == eb;
}

void run_cases(const std::vector<Case>& cases)
{
    int identical = 0;
    double worst = 0.0;
    const char* worst_field = "-";
    double host_wall = 0.0, pil_wall = 0.0;
    for (const Case& c : cases) {
        const sil::RunSpec host_spec = spec_of(c);
        sil::RunSpec pil_spec = host_spec;
        pil_spec.pil = endpoint();
        const dock::run_result_t h = sil::run_one(host_spec);
        const dock::run_result_t p = sil::run_one(pil_spec);
        const sil::PilReport& rep = *pil_spec.pil.report;
        char idbuf[96];
        std::snprintf(idbuf, sizeof idbuf, "%s L%d current %.1f,%.1f trial %d", h.method.c_str(), c.level, c.cx, c.cy,
                      c.trial);
        const std::string id = idbuf;
        ck_assert_msg(rep.fault.empty(), "%s: %s", id.c_str(), rep.fault.c_str());
        ck_assert_msg(h.outcome == p.outcome, "%s: outcome %s on the host, %s in PIL", id.c_str(),
                      h.outcome_name.c_str(), p.outcome_name.c_str());
        ck_assert_int_eq(h.mouth_crossed, p.mouth_crossed);
        ck_assert_int_eq(h.attempts, p.attempts);
        ck_assert_msg(h.attempts >= c.min_attempts && h.attempts <= c.max_attempts, "%s: %d attempts", id.c_str(),
                      static_cast<int>(h.attempts));
        ck_assert_int_eq(h.throat_crossed, p.throat_crossed);
        double run_worst = 0.0;
        const char* run_field = "-";
        const auto fh = entrance_fields(h);
        const auto fp = entrance_fields(p);
        for (std::size_t i = 0; i < fh.size(); ++i) {
            const double d = std::fabs(fh[i].second - fp[i].second);
            ck_assert_msg(d <= kEntranceTolerance, "%s: %s %.12g on the host, %.12g in PIL", id.c_str(), fh[i].first,
                          fh[i].second, fp[i].second);
            if (d > run_worst) {
                run_worst = d;
                run_field = fh[i].first;
            }
        }
        const bool same = same_result(h, p);
        identical += same;
        if (run_worst > worst) {
            worst = run_worst;
            worst_field = run_field;
        }
        ck_assert_uint_gt(rep.steps, 0);
        ck_assert_uint_lt(rep.stack_max_used, rep.stack_bytes / 2);
        host_wall += h.wall_time_s;
        pil_wall += p.wall_time_s;
        const double per = rep.instructions_per_count;
        std::printf("  %-40s %-7s %s  max entrance diff %.2g (%s); wall %.4f s host, %.3f s PIL (start-up %.3f s); "
                    "%llu steps, instructions/step mean %.0f max %.0f; stack step %u B, high-water %u B\n",
                    id.c_str(), p.outcome_name.c_str(), same ? "bit-identical" : "differs      ", run_worst, run_field,
                    h.wall_time_s, p.wall_time_s, rep.startup_s, static_cast<unsigned long long>(rep.steps),
                    per * static_cast<double>(rep.counts_sum) / static_cast<double>(rep.steps), per * rep.counts_max,
                    rep.stack_step_max, rep.stack_max_used);
    }
    std::printf("  %d runs: same outcome in all, %d bit-identical results, largest entrance difference %.3g (%s); "
                "wall time %.3f s host, %.2f s PIL\n",
                static_cast<int>(cases.size()), identical, worst, worst_field, host_wall, pil_wall);
    // determinism of PIL itself: the first case again, bit for bit (wall time aside)
    sil::RunSpec again = spec_of(cases.front());
    again.pil = endpoint();
    sil::RunSpec first = again;
    first.pil = endpoint();
    const dock::run_result_t a = sil::run_one(first);
    const dock::run_result_t b = sil::run_one(again);
    ck_assert_msg(same_result(a, b), "a PIL run repeated gave another result (the emulation is not deterministic)");
    ck_assert_uint_eq(first.pil.report->steps, again.pil.report->steps);
    // (the SysTick totals of the two are not always equal: 665,709 and 665,707 ticks of a Level 1
    // run here, a few ticks of the timer's reads; docs/pil.md)
    std::printf("  repeated in PIL: bit-identical; SysTick totals %llu and %llu\n",
                static_cast<unsigned long long>(first.pil.report->counts_sum),
                static_cast<unsigned long long>(again.pil.report->counts_sum));
    int status = 0;
    errno = 0;
    ck_assert_int_eq(waitpid(-1, &status, WNOHANG), -1); // no QEMU left
    ck_assert_int_eq(errno, ECHILD);
}

const char* g_group = nullptr;

} // namespace

START_TEST(test_level1)
{
    std::vector<Case> cases;
    for (int m = 1; m <= sil::method_count(); ++m) {
        cases.push_back({m, 1, 0.0, 0.0, 0});
        cases.push_back({m, 1, 0.0, 0.3, 0});
    }
    run_cases(cases);
}
END_TEST

// The go-around supervisor on the firmware (docs/go-around.md): pure pursuit at Level 1 in the
// (0.3, 0.4) m/s current of tests/sil/test_go_around_runs.cpp goes around twice, then takes its
// third approach; PGCC without current commits at its first gate; touchdown at Level 2 in
// (0.2, -0.2) m/s.
START_TEST(test_supervised)
{
    std::vector<Case> cases;
    cases.push_back({1, 1, 0.3, 0.4, 0, 3, 3, true});
    cases.push_back({2, 1, 0.0, 0.0, 0, 1, 1, true});
    cases.push_back({5, 2, 0.2, -0.2, 0, 1, 3, true});
    run_cases(cases);
}
END_TEST

START_TEST(test_level2)
{
    std::vector<Case> cases;
    for (int m = 1; m <= sil::method_count(); ++m) {
        cases.push_back({m, 2, 0.2, -0.2, 0});
    }
    cases.push_back({3, 2, -0.1, 0.3, 1});
    cases.push_back({7, 2, -0.1, 0.3, 1});
    run_cases(cases);
}
END_TEST

// A run whose firmware fails after 20 guidance steps (2 s of simulated time).
void fault_run(std::uint8_t fault, const char* expect_text, sil::Outcome want)
{
    sil::RunSpec spec = spec_of({3, 1, 0.0, 0.3, 0});
    spec.pil = endpoint();
    spec.pil.reply_timeout_ms = 400;
    spec.pil.inject_fault = fault;
    spec.pil.inject_after_steps = 20;
    const auto t0 = std::chrono::steady_clock::now();
    const dock::run_result_t r = sil::run_one(spec);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const sil::PilReport& rep = *spec.pil.report;
    ck_assert_int_eq(r.outcome, static_cast<int>(want));
    ck_assert_str_eq(r.outcome_name.c_str(), sil::outcome_name(want).c_str());
    ck_assert_uint_eq(rep.steps, 20);
    // 20 answered steps at 10 Hz: the 21st guidance tick, at t = 2.0 s, fails
    ck_assert_double_eq_tol(r.sim_time_s, 2.0, 1e-9);
    ck_assert(std::isfinite(r.final_x_m) && r.final_x_m < -50.0);
    ck_assert_msg(rep.fault.find(expect_text) != std::string::npos, "fault text '%s' lacks '%s'", rep.fault.c_str(),
                  expect_text);
    ck_assert_double_lt(wall, 0.4 + 3.0);
    std::printf("  injected fault %u: %s at t = %.1f s after %.3f s wall: %s\n", fault, r.outcome_name.c_str(),
                r.sim_time_s, wall, rep.fault.c_str());
    int status = 0;
    errno = 0;
    ck_assert_int_eq(waitpid(-1, &status, WNOHANG), -1);
    ck_assert_int_eq(errno, ECHILD);
}

START_TEST(test_fault_hang)
{
    fault_run(PIL_FAULT_HANG, "no reply to STEP #24 within 400 ms", sil::Outcome::LinkFault);
}
END_TEST

START_TEST(test_fault_hardfault)
{
    fault_run(PIL_FAULT_HARDFAULT, "UNDEFINSTR", sil::Outcome::GuidanceFault); // the law's: the target faulted
}
END_TEST

START_TEST(test_fault_corrupt)
{
    fault_run(PIL_FAULT_CORRUPT_REPLY, "bad CRC", sil::Outcome::LinkFault);
}
END_TEST

START_TEST(test_bad_endpoint_before_the_run)
{
    // A missing image is refused before the run starts (a usage error, not a run outcome).
    sil::RunSpec spec = spec_of({1, 1, 0.0, 0.0, 0});
    spec.pil = endpoint();
    spec.pil.firmware_path = "/nonexistent/dock-pil.elf";
    bool refused = false;
    try {
        (void)sil::run_one(spec);
    } catch (const std::invalid_argument& e) {
        refused = std::string(e.what()).find("/nonexistent/dock-pil.elf") != std::string::npos;
    }
    ck_assert(refused);
    // a directory, a file that is not ELF, an ELF object for another machine: refused before the
    // run too (--pil=notelf.elf ran every run and recorded each as guidance_fault)
    char tmpl[] = "/tmp/pil_images.XXXXXX";
    ck_assert_ptr_nonnull(mkdtemp(tmpl));
    const std::string d = tmpl;
    const std::string text = d + "/notelf.elf";
    std::FILE* f = std::fopen(text.c_str(), "w");
    std::fputs("not an ELF file at all\n", f);
    std::fclose(f);
    // this test program itself: an ELF executable, 64-bit, for x86-64
    const std::string self = "/proc/self/exe";
    for (const auto& [path, why] : std::vector<std::pair<std::string, std::string>>{
             {d, "is a directory"}, {text, "is not an ELF file"}, {self, "is not a 32-bit little-endian ELF file"}}) {
        spec.pil.firmware_path = path;
        std::string msg;
        try {
            (void)sil::run_one(spec);
        } catch (const std::invalid_argument& e) {
            msg = e.what();
        }
        ck_assert_msg(msg.find(why) != std::string::npos, "%s: '%s'", path.c_str(), msg.c_str());
    }
    std::remove(text.c_str());
    ::rmdir(d.c_str());
}
END_TEST

static Suite* pil_runs_suite(const std::string& group)
{
    Suite* s = suite_create("pil_runs");
    TCase* tc = tcase_create(group.c_str());
    if (group == "level1") {
        tcase_add_test(tc, test_level1);
    } else if (group == "level2") {
        tcase_add_test(tc, test_level2);
    } else if (group == "supervised") {
        tcase_add_test(tc, test_supervised);
    } else {
        tcase_add_test(tc, test_fault_hang);
        tcase_add_test(tc, test_fault_hardfault);
        tcase_add_test(tc, test_fault_corrupt);
        tcase_add_test(tc, test_bad_endpoint_before_the_run);
    }
    tcase_set_timeout(tc, 600);
    suite_add_tcase(s, tc);
    return s;
}

int main(int argc, char** argv)
{
    if (argc != 4 || (std::strcmp(argv[3], "level1") != 0 && std::strcmp(argv[3], "level2") != 0 &&
                      std::strcmp(argv[3], "supervised") != 0 && std::strcmp(argv[3], "faults") != 0)) {
        std::fprintf(stderr, "usage: test_pil_runs FIRMWARE QEMU level1|level2|faults\n");
        return 2;
    }
    g_firmware = argv[1];
    g_qemu = argv[2];
    g_group = argv[3];
    std::setvbuf(stdout, nullptr, _IOLBF, 0);
    SRunner* r = srunner_create(pil_runs_suite(g_group));
    srunner_run_all(r, CK_NORMAL);
    const int failed = srunner_ntests_failed(r);
    srunner_free(r);
    return failed == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
