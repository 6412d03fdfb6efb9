// Check suite: sil::run_one and sil::Plant are deterministic when several threads of one process
// run them at the same time (docs/plant.md, "Threads"; docs/sweep.md, "Workers").
//
// A set of 9 short runs per method that hit the station (start x = -20 m, currents up to 0.4 m/s,
// every method of libdock's table, starts aimed at the funnel's rim) is run sequentially in one thread; the same runs
// are then run on 2 and on 4 threads at once, several times, and every result must be bit-identical to the sequential
// one (all fields but wall_time_s, compared as encoded LCM bytes). Further cases: two bare plants driven into the
// station from two threads at once (the set-up that aborted inside ODE's shared default step-threading object), ODE's
// global random seed untouched by a run, and runs replayed alone by the dock-sim program (argv[1], optional) give the
// same bytes.
//
// Usage: test_thread_determinism [path-to-dock-sim]
#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <string>
#include <thread>
#include <vector>

#include <lcm/lcm-cpp.hpp>

#include <dock/run_result_t.hpp>

#include "sil/plant/plant.hpp"
#include "sil/run/run.hpp"
#include "sil/vehicle/methods.hpp"

#include <check.h>  // last: its macros clash with some C++ headers when included before them

namespace {

constexpr double kPi = 3.14159265358979323846;
const char* g_dock_sim = nullptr;

// The run set: every method x 9 (start, current) cases, levels cycling 1, 2, 3 (72 runs with the
// eight methods). The starts
// are 20 m or 8 m in front of the station, 0.3 to 1.2 m off its axis (the mouth radius is 0.50 m),
// some turned 10 degrees, with weak cross currents or an along current: most runs arrive at the
// funnel off the axis and meet the cone wall or the rim, slide along it, or bounce off and miss.
struct Case {
    double x_m, y_m, heading_deg, u_mps, v_mps;
};
const Case kCases[9] = {
    {-20.0, 0.6, 10.0, 0.0, 0.1}, {-20.0, -0.6, -10.0, 0.0, -0.1}, {-20.0, 0.4, 0.0, 0.0, 0.1},
    {-20.0, 0.8, 0.0, 0.0, 0.0},  {-20.0, 1.2, 0.0, 0.0, 0.0},     {-20.0, 0.3, 10.0, -0.3, 0.2},
    {-8.0, 0.8, 0.0, 0.0, 0.0},   {-8.0, 1.2, 0.0, 0.0, 0.0},      {-8.0, 0.7, 0.0, 0.3, 0.0},
};

std::vector<sil::RunSpec> contact_run_set() {
    std::vector<sil::RunSpec> out;
    int k = 0;
    for (int m = 1; m <= sil::method_count(); ++m) {
        for (int c = 0; c < 9; ++c, ++k) {
            sil::RunSpec s;
            s.method_id = m;
            s.level = 1 + k % 3;
            s.start_x_m = kCases[c].x_m;
            s.start_y_m = kCases[c].y_m;
            s.start_heading_rad = kCases[c].heading_deg * kPi / 180.0;  // as dock-sim converts --start
            s.current_x_mps = kCases[c].u_mps;
            s.current_y_mps = kCases[c].v_mps;
            s.current_index = c;
            s.trial = k;
            out.push_back(s);
        }
    }
    return out;
}

struct Outcomes {
    std::vector<std::vector<uint8_t>> bytes;  ///< encoded results with wall_time_s cleared: equal <=> bit-identical
    std::vector<dock::run_result_t> results;
    std::string error;
};

// Runs the set on `threads` threads at once (threads == 0: in the calling thread), each thread
// taking the next run from a shared index, as dock-sweep's thread pool does.
Outcomes run_set(const std::vector<sil::RunSpec>& specs, unsigned threads) {
    Outcomes o;
    o.bytes.resize(specs.size());
    o.results.resize(specs.size());
    std::atomic<std::size_t> next{0};
    std::atomic<bool> failed{false};
    std::string first_error;
    std::atomic_flag error_taken = ATOMIC_FLAG_INIT;
    auto worker = [&] {
        try {
            sil::ode_thread_init();
            for (std::size_t i = next++; i < specs.size() && !failed; i = next++) {
                o.results[i] = sil::run_one(specs[i]);
                dock::run_result_t r = o.results[i];
                r.wall_time_s = 0.0;
                o.bytes[i].resize(static_cast<std::size_t>(r.getEncodedSize()));
                r.encode(o.bytes[i].data(), 0, static_cast<int>(o.bytes[i].size()));
            }
        } catch (const std::exception& e) {
            if (!error_taken.test_and_set()) first_error = e.what();
            failed = true;
        }
    };
    if (threads == 0) {
        worker();
    } else {
        std::vector<std::thread> pool;
        for (unsigned t = 0; t < threads; ++t)
            pool.emplace_back(worker);
        for (std::thread& t : pool)
            t.join();
    }
    o.error = first_error;
    return o;
}

std::string describe(const sil::RunSpec& s) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "%s L%d start (%.1f, %.2f, %.0f deg) current (%.1f, %.1f) trial %d",
                  sil::method_name(s.method_id).c_str(), s.level, s.start_x_m, s.start_y_m,
                  s.start_heading_rad * 180.0 / kPi, s.current_x_mps, s.current_y_mps, s.trial);
    return buf;
}

// Number of runs whose bytes differ from the reference; prints the first few.
int count_differences(const std::vector<sil::RunSpec>& specs, const Outcomes& ref, const Outcomes& got,
                      const char* what) {
    int diff = 0;
    for (std::size_t i = 0; i < specs.size(); ++i) {
        if (got.bytes[i] != ref.bytes[i]) {
            if (diff < 5) {
                std::fprintf(stderr,
                             "%s: run %zu (%s) differs: final (%.17g, %.17g) vs (%.17g, %.17g), peak contact %.17g vs "
                             "%.17g N, contact steps %d vs %d\n",
                             what, i, describe(specs[i]).c_str(), got.results[i].final_x_m, got.results[i].final_y_m,
                             ref.results[i].final_x_m, ref.results[i].final_y_m, got.results[i].peak_contact_force_n,
                             ref.results[i].peak_contact_force_n, got.results[i].contact_steps,
                             ref.results[i].contact_steps);
            }
            ++diff;
        }
    }
    return diff;
}

const std::vector<sil::RunSpec>& specs() {
    static const std::vector<sil::RunSpec> s = contact_run_set();
    return s;
}

// The sequential reference, computed once per test process (each Check test forks its own).
const Outcomes& reference() {
    static const Outcomes ref = run_set(specs(), 0);
    return ref;
}

// ---- the run set touches the station (otherwise the comparison below would prove little) ----

START_TEST(test_run_set_has_contacts) {
    const Outcomes& ref = reference();
    ck_assert_msg(ref.error.empty(), "sequential run failed: %s", ref.error.c_str());
    ck_assert_uint_eq(specs().size(), 9u * static_cast<unsigned>(sil::method_count()));
    int with_contact = 0, docked = 0, not_docked = 0;
    for (const dock::run_result_t& r : ref.results) {
        if (r.contact_steps > 0) ++with_contact;
        (r.outcome == 0 ? docked : not_docked) += 1;
    }
    std::fprintf(stderr, "run set: %d of %zu runs with station contact, %d docked, %d not docked\n", with_contact,
                 ref.results.size(), docked, not_docked);
    // Most of the set must touch the station: the cases were chosen to press the hull against the
    // cone, the rim and the tube (and every docked run slides along the tube's wall).
    ck_assert_int_ge(with_contact, 35);
    ck_assert_int_ge(docked, 1);
    // Runs in the sequential set are independent of each other: running them in reverse order in
    // one thread gives the same bytes (no state carried from one run to the next).
    std::vector<sil::RunSpec> rev(specs().rbegin(), specs().rend());
    const Outcomes back = run_set(rev, 0);
    ck_assert_msg(back.error.empty(), "%s", back.error.c_str());
    for (std::size_t i = 0; i < rev.size(); ++i) {
        ck_assert_msg(back.bytes[i] == ref.bytes[specs().size() - 1 - i], "reverse order changed run %s",
                      describe(rev[i]).c_str());
    }
}
END_TEST

// ---- 2 and 4 threads at once, repeated ---------------------------------------------------------

void check_threads(unsigned threads, int repeats) {
    const Outcomes& ref = reference();
    ck_assert_msg(ref.error.empty(), "sequential run failed: %s", ref.error.c_str());
    int total = 0;
    for (int rep = 0; rep < repeats; ++rep) {
        const Outcomes got = run_set(specs(), threads);
        ck_assert_msg(got.error.empty(), "%u threads: %s", threads, got.error.c_str());
        char what[64];
        std::snprintf(what, sizeof what, "%u threads, repeat %d", threads, rep);
        const int d = count_differences(specs(), ref, got, what);
        if (d != 0)
            std::fprintf(stderr, "%s: %d of %zu runs differ from the sequential set\n", what, d, specs().size());
        total += d;
    }
    ck_assert_msg(total == 0, "%d run results differ between %u threads and one thread (see stderr)", total, threads);
}

START_TEST(test_two_threads_bit_identical) { check_threads(2, 4); }
END_TEST

START_TEST(test_four_threads_bit_identical) { check_threads(4, 3); }
END_TEST

// ---- two bare plants in the station at once ------------------------------------------------------

// Drives a plant at full thrust from 2 m in front of the mouth (nose at x = -2.7 m) into the funnel
// with a cross current, so that it meets the cone wall at speed and slides into the tube; returns
// the per-step pose and contact force and, last, the number of steps with contact.
std::vector<double> push_into_station(int steps, int variant) {
    sil::Plant p;
    // variant 0: 0.3 m off the axis, heading along it; variant 1: on the axis, turned 0.1 rad.
    p.reset(-3.5, variant == 0 ? 0.3 : 0.0, variant == 0 ? 0.0 : 0.1, 0.1, 0.2);
    std::vector<double> trace;
    int contact_steps = 0;
    for (int k = 0; k < steps; ++k) {
        p.step(sil::kPlantStepS, {1.0, 1.0, 0.0});
        const sil::PlantTruth& t = p.truth();
        if (t.contact_count > 0) ++contact_steps;
        trace.insert(trace.end(), {t.pos_m[0], t.pos_m[1], t.pos_m[2], t.rpy_rad[2], t.contact_force_n});
    }
    trace.push_back(contact_steps);
    return trace;
}

START_TEST(test_two_plants_in_the_station_at_once) {
    // Sequential references first, then two threads each stepping its own plant (its own world)
    // with contacts at the same moment, 20 times over; each trace must equal its reference.
    sil::ode_thread_init();
    const int steps = 600;  // 6 s: about 2.5 s to the wall at full thrust, then sliding contact
    const std::vector<double> ref0 = push_into_station(steps, 0);
    const std::vector<double> ref1 = push_into_station(steps, 1);
    ck_assert_msg(ref0.back() >= 50 && ref1.back() >= 50, "the plants must touch the station (%g, %g contact steps)",
                  ref0.back(), ref1.back());
    ck_assert(ref0 != ref1);
    for (int rep = 0; rep < 20; ++rep) {
        std::vector<double> got0, got1;
        std::thread a([&] {
            sil::ode_thread_init();
            got0 = push_into_station(steps, 0);
        });
        std::thread b([&] {
            sil::ode_thread_init();
            got1 = push_into_station(steps, 1);
        });
        a.join();
        b.join();
        ck_assert_msg(got0 == ref0 && got1 == ref1, "repeat %d: a plant's trace changed when two threads ran", rep);
    }
}
END_TEST

// ---- ODE's process-wide random generator is not used ---------------------------------------------

START_TEST(test_ode_random_seed_untouched) {
    // dWorldQuickStep reorders constraints with ODE's one global generator (dRandInt); the plant
    // steps with joints only through dWorldStep, so a run must leave that generator's seed as it
    // found it (otherwise results would depend on what ran before in the process).
    sil::ode_thread_init();
    dRandSetSeed(12345);
    const Outcomes one = run_set(std::vector<sil::RunSpec>(specs().begin(), specs().begin() + 9), 0);
    ck_assert_msg(one.error.empty(), "%s", one.error.c_str());
    ck_assert_uint_eq(dRandGetSeed(), 12345);
}
END_TEST

// ---- replayed alone by dock-sim ------------------------------------------------------------------

std::vector<uint8_t> dock_sim_result(const sil::RunSpec& s, const std::string& log) {
    char start[96], current[96], trial[16], index[16];
    // The heading in degrees as the case gives it (dock-sim converts it with the same deg * pi / 180).
    std::snprintf(start, sizeof start, "%.17g,%.17g,%.17g", s.start_x_m, s.start_y_m,
                  kCases[s.current_index].heading_deg);
    std::snprintf(current, sizeof current, "%.17g,%.17g", s.current_x_mps, s.current_y_mps);
    std::snprintf(trial, sizeof trial, "%d", s.trial);
    std::snprintf(index, sizeof index, "%d", s.current_index);
    const std::string level = std::to_string(s.level);
    const std::string method = sil::method_name(s.method_id);  // before the fork: no allocation in the child
    const pid_t pid = fork();
    ck_assert_int_ge(pid, 0);
    if (pid == 0) {
        const int null_fd = open("/dev/null", O_WRONLY);
        if (null_fd >= 0) dup2(null_fd, 1);
        execl(g_dock_sim, g_dock_sim, "--method", method.c_str(), "--level", level.c_str(), "--current", current,
              "--current-index", index, "--trial", trial, "--start", start, "--log", log.c_str(), "--zero-wall-time",
              static_cast<char*>(nullptr));
        _exit(127);
    }
    int status = 0;
    ck_assert_int_eq(waitpid(pid, &status, 0), pid);
    ck_assert_msg(WIFEXITED(status) && WEXITSTATUS(status) <= 1, "dock-sim failed (status %d)", status);
    lcm::LogFile f(log, "r");
    ck_assert_msg(f.good(), "cannot read %s", log.c_str());
    std::vector<uint8_t> last;
    for (const lcm::LogEvent* e = f.readNextEvent(); e != nullptr; e = f.readNextEvent()) {
        if (std::strcmp(e->channel.c_str(), "RUN_RESULT") == 0) {
            const auto* p = static_cast<const uint8_t*>(e->data);
            last.assign(p, p + e->datalen);
        }
    }
    std::remove(log.c_str());
    ck_assert_msg(!last.empty(), "no RUN_RESULT in dock-sim's log");
    return last;
}

START_TEST(test_replay_alone_with_dock_sim) {
    if (g_dock_sim == nullptr) {
        std::fprintf(stderr, "test_replay_alone_with_dock_sim: no dock-sim path given, skipped\n");
        return;
    }
    // The 4-thread results of runs with contact, replayed one by one by dock-sim (a fresh process
    // that runs nothing else), must be the same bytes.
    const Outcomes got = run_set(specs(), 4);
    ck_assert_msg(got.error.empty(), "%s", got.error.c_str());
    int replayed = 0;
    for (std::size_t i = 0; i < specs().size() && replayed < 8; i += 4) {
        if (got.results[i].contact_steps == 0) continue;
        const std::string log =
            "test_thread_determinism_" + std::to_string(getpid()) + "_" + std::to_string(i) + ".lcmlog";
        const std::vector<uint8_t> alone = dock_sim_result(specs()[i], log);
        ck_assert_msg(alone == got.bytes[i], "dock-sim alone differs from the 4-thread result of run %s",
                      describe(specs()[i]).c_str());
        ++replayed;
    }
    ck_assert_int_ge(replayed, 5);
}
END_TEST

}  // namespace

int main(int argc, char** argv) {
    if (argc > 1) g_dock_sim = argv[1];
    Suite* s = suite_create("thread_determinism");
    TCase* tc = tcase_create("threads");
    tcase_set_timeout(tc, 600);
    tcase_add_test(tc, test_run_set_has_contacts);
    tcase_add_test(tc, test_ode_random_seed_untouched);
    tcase_add_test(tc, test_two_plants_in_the_station_at_once);
    tcase_add_test(tc, test_two_threads_bit_identical);
    tcase_add_test(tc, test_four_threads_bit_identical);
    tcase_add_test(tc, test_replay_alone_with_dock_sim);
    suite_add_tcase(s, tc);
    SRunner* sr = srunner_create(s);
    srunner_run_all(sr, CK_NORMAL);
    const int failed = srunner_ntests_failed(sr);
    srunner_free(sr);
    return failed == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
