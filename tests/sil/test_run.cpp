// Check suite of the lock-step loop sil::run_one (docs/sil-loop.md): straight docking, every law
// docks, the event log (readable, complete, ends with RUN_RESULT, byte-identical re-runs), seeds
// and noise per trial, the outcome rules (missed, timeout), the crossing records and the
// thrusters' impulse against the drag balance, the plant's yaw rate within r_max, bad specs.
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <lcm/lcm-cpp.hpp>

#include <dock/plant_truth_t.hpp>
#include <dock/run_result_t.hpp>
#include <dock/thrusters_t.hpp>
#include <dock/usbl_fix_t.hpp>

#include "sil/plant/plant.hpp"
#include "sil/plant/vehicle_params.hpp"
#include "sil/run/run.hpp"
#include "sil/run/run_recorder.hpp"
#include "sil/run/scenario.hpp"
#include "sil/sensing/seed.hpp"
#include "sil/vehicle/methods.hpp"

#include <check.h>  // last: its macros clash with <fstream> when included before it

namespace {

constexpr double kPi = 3.14159265358979323846;

std::string temp_path(const std::string& tag) {
    return "test_run_" + tag + "_" + std::to_string(static_cast<long>(getpid())) + ".lcmlog";
}

std::vector<char> file_bytes(const std::string& path) {
    std::ifstream f(path, std::ios::binary);
    return std::vector<char>((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
}

struct Event {
    int64_t timestamp;
    std::string channel;
    std::vector<uint8_t> data;
};

std::vector<Event> read_log(const std::string& path) {
    lcm::LogFile log(path, "r");
    ck_assert_msg(log.good(), "cannot open %s", path.c_str());
    std::vector<Event> out;
    for (const lcm::LogEvent* e = log.readNextEvent(); e != nullptr; e = log.readNextEvent()) {
        const auto* p = static_cast<const uint8_t*>(e->data);
        out.push_back(Event{e->timestamp, e->channel, std::vector<uint8_t>(p, p + e->datalen)});
    }
    return out;
}

template <class Msg> Msg decode(const Event& e) {
    Msg m;
    const int n = m.decode(e.data.data(), 0, static_cast<int>(e.data.size()));
    ck_assert_int_eq(n, static_cast<int>(e.data.size()));
    return m;
}

sil::RunSpec spec_of(int method, int level, double x0 = -300.0) {
    sil::RunSpec s;
    s.method_id = method;
    s.level = level;
    s.start_x_m = x0;
    s.current_index = 40;  // the protocol grid's (0, 0)
    return s;
}

}  // namespace

// No current, straight start at the protocol's -300 m: the nose crosses the mouth within 0.05 m
// of the axis, nearly straight, and the vehicle docks. The crossing speed is close to u_dock.
START_TEST(test_straight_docks) {
    sil::RunSpec s = spec_of(3, 1);
    const dock::run_result_t r = sil::run_one(s);
    ck_assert_str_eq(r.outcome_name.c_str(), "docked");
    ck_assert_int_eq(r.outcome, 0);
    ck_assert_int_eq(r.mouth_crossed, 1);
    ck_assert_int_eq(r.throat_crossed, 1);
    ck_assert_double_eq_tol(r.mouth_nose_x_m, -0.70, 1e-12);
    ck_assert_double_lt(std::fabs(r.mouth_nose_y_m), 0.05);
    ck_assert_double_lt(std::fabs(r.mouth_heading_rad), 2.0 * kPi / 180.0);
    ck_assert_double_eq_tol(r.mouth_speed_mps, 1.0, 0.05);
    ck_assert_double_eq_tol(r.throat_nose_x_m, 0.0, 1e-12);
    // Schema 2: {B} (the CG) is half the hull length (0.8 m) behind the nose along the heading,
    // which is within 2 deg of 0: x_B = -0.70 - 0.8 cos(psi) in [-1.5, -1.4995], |y_B - y_nose|
    // <= 0.8 sin(2 deg) = 0.028 m. Without current the course over ground is the heading within
    // the small sway of the straight run, so the crab angle is small; the speed is the same.
    ck_assert_int_eq(r.schema_version, 3);
    ck_assert_int_eq(r.attempts, 1);  // no supervisor: one approach
    ck_assert_str_eq(r.station_estimate.c_str(), "truth");
    ck_assert_str_eq(r.law_settings.c_str(), "");
    ck_assert_double_eq_tol(r.mouth_cg_x_m, -1.5, 5e-4);
    ck_assert_double_lt(std::fabs(r.mouth_cg_y_m - r.mouth_nose_y_m), 0.028);
    ck_assert_double_lt(std::fabs(r.mouth_crab_rad), 1.0 * kPi / 180.0);
    ck_assert_double_lt(std::fabs(sil::wrap_pi(r.mouth_heading_rad - r.mouth_course_rad - r.mouth_crab_rad)), 1e-12);
    ck_assert_double_eq_tol(r.throat_cg_x_m, -0.8, 5e-4);
    // 300 m at about 1 m/s plus the settle time, well inside the automatic limit 300*1.5+60 = 510 s
    ck_assert_double_gt(r.sim_time_s, 290.0);
    ck_assert_double_lt(r.sim_time_s, 330.0);
    ck_assert_double_eq_tol(r.time_limit_s, std::hypot(r.start_x_m, r.start_y_m) * 1.5 + 60.0, 1e-9);
    // docked: the end state is in the tube (CG within the tube radius of the axis)
    ck_assert_double_lt(std::fabs(r.final_y_m), 0.16);
}
END_TEST

// Every law docks at least one Level 1 run with no current (trials 0..2).
START_TEST(test_every_law_docks) {
    for (int m = 1; m <= sil::method_count(); ++m) {
        bool docked = false;
        std::string seen;
        for (int trial = 0; trial < 3 && !docked; ++trial) {
            sil::RunSpec s = spec_of(m, 1);
            s.trial = trial;
            const dock::run_result_t r = sil::run_one(s);
            docked = r.outcome == 0;
            seen += r.outcome_name + " ";
        }
        ck_assert_msg(docked, "method %d never docked: %s", m, seen.c_str());
    }
}
END_TEST

// The crossing records and the thrusters' surge impulse m_T of a straight entry. Without
// contact, from the mouth (x = -0.70) to the throat (x = 0) the surge balance is
// M_tot du/dt = T - X_u u - X_|u|u u|u|; over 0.7 m at a nearly constant u the impulse is
// m_T = (M_tot * (u2 - u1) + drag(u) * (t2 - t1)), with drag from the plant's parameters
// (independent of the loop's integration). Tolerance 3 %.
START_TEST(test_crossings_and_impulse) {
    const std::string path = temp_path("impulse");
    sil::RunSpec s = spec_of(3, 1, -40.0);
    s.log_path = path;
    const dock::run_result_t r = sil::run_one(s);
    ck_assert_int_eq(r.outcome, 0);
    // Hull radius 0.115 m < throat 0.16 m: a centred entry touches nothing before the throat
    // (PLANT_TRUTH at 10 Hz; a later touch of the tube's end stop would not matter here).
    int contacts_before = 0;
    int truth_events = 0;
    double effort_10hz = 0.0;  // the surge thrusters' |T| summed over the log's 10 Hz THRUSTERS samples x 0.1 s
    for (const Event& e : read_log(path)) {
        if (e.channel == "THRUSTERS" && e.timestamp < static_cast<int64_t>(std::llround(r.sim_time_s * 1e6))) {
            const dock::thrusters_t t = decode<dock::thrusters_t>(e);
            effort_10hz += (std::fabs(t.thrust_n[0]) + std::fabs(t.thrust_n[1])) * 0.1;
        }
        if (e.channel == "PLANT_TRUTH") {
            const dock::plant_truth_t t = decode<dock::plant_truth_t>(e);
            ++truth_events;
            if (static_cast<double>(t.utime) * 1e-6 < r.throat_time_s && t.contact_count > 0) {
                ++contacts_before;
            }
        }
    }
    std::remove(path.c_str());
    ck_assert_int_gt(truth_events, 300);
    ck_assert_int_eq(contacts_before, 0);
    const double t12 = r.throat_time_s - r.mouth_time_s;
    ck_assert_double_eq_tol(t12, 0.70 / r.mouth_speed_mps, 0.05);
    const sil::VehicleParams vp = sil::sparus2_params();
    const double u = 0.5 * (r.mouth_speed_mps + r.throat_speed_mps);
    const double drag = vp.linear_damping[0] * u + vp.surge_quadratic_damping * u * u;
    const double m_tot = vp.mass_kg + vp.added_mass[0];
    const double expect = m_tot * (r.throat_speed_mps - r.mouth_speed_mps) + drag * t12;
    ck_assert_double_gt(expect, 10.0);
    ck_assert_double_eq_tol(r.thruster_impulse_ns, expect, 0.03 * expect);
    ck_assert_double_eq_tol(r.vehicle_mass_kg, vp.mass_kg, 1e-12);
    // schema 3: the effort over the run (trapezoid per plant step) against the 10 Hz samples of the
    // log (rectangle rule; the thrust varies slowly once the rotors are up), and above the impulse
    ck_assert_double_gt(effort_10hz, 1000.0);
    ck_assert_double_eq_tol(r.thruster_effort_ns, effort_10hz, 0.02 * effort_10hz);
    ck_assert_double_gt(r.thruster_effort_ns, r.thruster_impulse_ns);
}
END_TEST

// The event log: readable with lcm::LogFile, simulated-time stamps (non-decreasing, starting at
// 0), every channel present at Level 2, RUN_RESULT last and equal to the returned result.
START_TEST(test_log_readable) {
    const std::string path = temp_path("readable");
    sil::RunSpec s = spec_of(3, 2, -40.0);
    s.log_path = path;
    s.zero_wall_time = true;
    const dock::run_result_t r = sil::run_one(s);
    const std::vector<Event> ev = read_log(path);
    std::remove(path.c_str());
    ck_assert_uint_gt(ev.size(), 100);
    ck_assert_int_eq(ev.front().timestamp, 0);
    std::map<std::string, int> count;
    for (std::size_t i = 0; i < ev.size(); ++i) {
        if (i > 0) {
            ck_assert_int_ge(ev[i].timestamp, ev[i - 1].timestamp);
        }
        ++count[ev[i].channel];
    }
    for (const char* c : {"NAV_ESTIMATE", "PLANT_TRUTH", "USBL_FIX", "DVL", "AHRS_DEPTH", "GUIDANCE_REF",
                          "THRUSTER_CMD", "THRUSTERS", "SECTION_CROSSING", "RUN_RESULT"}) {
        ck_assert_msg(count[c] > 0, "no %s event", c);
    }
    ck_assert_int_eq(count["RUN_RESULT"], 1);
    ck_assert_int_eq(count["SECTION_CROSSING"], 2);
    ck_assert_str_eq(ev.back().channel.c_str(), "RUN_RESULT");
    ck_assert_int_eq(ev.back().timestamp, static_cast<int64_t>(std::llround(r.sim_time_s * 1e6)));
    const dock::run_result_t back = decode<dock::run_result_t>(ev.back());
    ck_assert_str_eq(back.outcome_name.c_str(), r.outcome_name.c_str());
    ck_assert_double_eq(back.mouth_nose_y_m, r.mouth_nose_y_m);
    ck_assert_double_eq(back.wall_time_s, 0.0);
    // rates: 10 Hz guidance and control over the run's simulated time
    const double n_expect = r.sim_time_s * 10.0;
    ck_assert_double_eq_tol(count["GUIDANCE_REF"], n_expect, 2.0);
    ck_assert_double_eq_tol(count["THRUSTER_CMD"], n_expect, 2.0);
    // PLANT_TRUTH timestamps are the messages' utime (simulated time, not wall clock)
    for (const Event& e : ev) {
        if (e.channel == "PLANT_TRUTH") {
            ck_assert_int_eq(decode<dock::plant_truth_t>(e).utime, e.timestamp);
        }
    }
}
END_TEST

// Same identity twice: byte-identical logs with zero_wall_time; without it, the logs differ only
// in RUN_RESULT's wall_time_s.
START_TEST(test_logs_deterministic) {
    const std::string a = temp_path("det_a");
    const std::string b = temp_path("det_b");
    sil::RunSpec s = spec_of(6, 2, -40.0);
    s.current_x_mps = 0.1;
    s.current_y_mps = -0.2;
    s.current_index = 48;
    s.trial = 3;
    s.zero_wall_time = true;
    s.log_path = a;
    sil::run_one(s);
    s.log_path = b;
    sil::run_one(s);
    const std::vector<char> fa = file_bytes(a);
    const std::vector<char> fb = file_bytes(b);
    ck_assert_uint_gt(fa.size(), 10000);
    ck_assert_msg(fa == fb, "logs of the same identity differ");

    s.zero_wall_time = false;
    s.log_path = a;
    const dock::run_result_t ra = sil::run_one(s);
    s.log_path = b;
    const dock::run_result_t rb = sil::run_one(s);
    ck_assert_double_gt(ra.wall_time_s, 0.0);
    const std::vector<Event> ea = read_log(a);
    const std::vector<Event> eb = read_log(b);
    std::remove(a.c_str());
    std::remove(b.c_str());
    ck_assert_uint_eq(ea.size(), eb.size());
    for (std::size_t i = 0; i + 1 < ea.size(); ++i) {
        ck_assert(ea[i].channel == eb[i].channel && ea[i].timestamp == eb[i].timestamp && ea[i].data == eb[i].data);
    }
    dock::run_result_t xa = decode<dock::run_result_t>(ea.back());
    dock::run_result_t xb = decode<dock::run_result_t>(eb.back());
    xa.wall_time_s = 0.0;
    xb.wall_time_s = 0.0;
    std::vector<uint8_t> ba(static_cast<std::size_t>(xa.getEncodedSize()));
    std::vector<uint8_t> bb(static_cast<std::size_t>(xb.getEncodedSize()));
    xa.encode(ba.data(), 0, static_cast<int>(ba.size()));
    xb.encode(bb.data(), 0, static_cast<int>(bb.size()));
    ck_assert(ba == bb);
    (void)rb;
}
END_TEST

// Seeds: result.seed = derive_seed(level, method, current_index, trial); two trials at Level 2
// draw different sensor noise (the USBL fixes differ), the same trial the same.
START_TEST(test_trials_differ) {
    const std::string a = temp_path("trial_a");
    const std::string b = temp_path("trial_b");
    sil::RunSpec s = spec_of(2, 2, -40.0);
    s.time_limit_s = 10.0;
    s.log_path = a;
    s.trial = 0;
    const dock::run_result_t ra = sil::run_one(s);
    s.log_path = b;
    s.trial = 1;
    const dock::run_result_t rb = sil::run_one(s);
    ck_assert_int_eq(ra.seed, static_cast<int64_t>(sil::derive_seed(2, 2, 40, 0)));
    ck_assert_int_eq(rb.seed, static_cast<int64_t>(sil::derive_seed(2, 2, 40, 1)));
    ck_assert_int_ne(ra.seed, rb.seed);
    std::vector<double> ua;
    std::vector<double> ub;
    for (const Event& e : read_log(a)) {
        if (e.channel == "USBL_FIX") {
            ua.push_back(decode<dock::usbl_fix_t>(e).range_m);
        }
    }
    for (const Event& e : read_log(b)) {
        if (e.channel == "USBL_FIX") {
            ub.push_back(decode<dock::usbl_fix_t>(e).range_m);
        }
    }
    std::remove(a.c_str());
    std::remove(b.c_str());
    ck_assert_uint_ge(ua.size(), 5);
    ck_assert_uint_ge(ub.size(), 5);
    ck_assert_double_ne(ua[0], ub[0]);
    // Level 1 trials differ by the start perturbation only: within +-0.5 m, +-1 deg
    sil::RunSpec l1 = spec_of(3, 1, -40.0);
    l1.time_limit_s = 1.0;
    std::set<double> ys;
    for (int trial = 0; trial < 5; ++trial) {
        l1.trial = trial;
        const dock::run_result_t r = sil::run_one(l1);
        ck_assert_double_le(std::fabs(r.start_x_m + 40.0), 0.5);
        ck_assert_double_le(std::fabs(r.start_y_m), 0.5);
        ck_assert_double_le(std::fabs(r.start_heading_rad), kPi / 180.0);
        ys.insert(r.start_y_m);
    }
    ck_assert_uint_eq(ys.size(), 5);
}
END_TEST

// Outcome rules: a start 3 m beside the axis, 4 m in front of the station, cannot turn in:
// the nose reaches the mouth plane outside the rim -> missed at once. A short limit -> timeout.
START_TEST(test_outcomes) {
    sil::RunSpec s = spec_of(1, 1, -4.5);
    s.start_y_m = 3.0;
    const dock::run_result_t m = sil::run_one(s);
    ck_assert_str_eq(m.outcome_name.c_str(), "missed");
    ck_assert_int_eq(m.outcome, 1);
    ck_assert_int_eq(m.mouth_crossed, 1);
    ck_assert_double_gt(std::fabs(m.mouth_nose_y_m), 0.5);
    ck_assert_int_eq(m.throat_crossed, 0);
    ck_assert_double_lt(m.sim_time_s, 20.0);

    sil::RunSpec t = spec_of(3, 3, -100.0);
    t.time_limit_s = 5.0;
    const dock::run_result_t to = sil::run_one(t);
    ck_assert_str_eq(to.outcome_name.c_str(), "timeout");
    ck_assert_int_eq(to.outcome, 2);
    ck_assert_int_eq(to.mouth_crossed, 0);
    ck_assert_double_eq_tol(to.sim_time_s, 5.0, 1e-9);
    ck_assert_double_eq_tol(to.dock_speed_mps, 0.3, 1e-12);  // Level 3 default
    ck_assert_double_gt(to.final_x_m, -100.0);               // it did start moving
}
END_TEST

// A 90 deg heading error at the start (Level 1, seen in the log's PLANT_TRUTH at 10 Hz): the
// plant's yaw rate stays within r_max (3 % for the rate loop's residual overshoot) and reaches it.
START_TEST(test_plant_yaw_rate_limit) {
    const std::string path = temp_path("yaw");
    sil::RunSpec s = spec_of(3, 1, -60.0);
    s.start_heading_rad = kPi / 2.0;
    s.time_limit_s = 40.0;
    s.log_path = path;
    sil::run_one(s);
    const double r_max =
        sil::controller_params_for(sil::sparus2_params(), sil::loop_rates::kControlPeriodS).yaw_rate_max_radps;
    double peak = 0.0;
    int n = 0;
    for (const Event& e : read_log(path)) {
        if (e.channel == "PLANT_TRUTH") {
            peak = std::fmax(peak, std::fabs(decode<dock::plant_truth_t>(e).nu_ground[5]));
            ++n;
        }
    }
    std::remove(path.c_str());
    ck_assert_int_ge(n, 300);
    ck_assert_double_le(peak, 1.03 * r_max);
    ck_assert_double_ge(peak, 0.9 * r_max);
}
END_TEST

START_TEST(test_bad_specs) {
    const struct {
        const char* what;
        void (*edit)(sil::RunSpec&);
    } cases[] = {
        {"method 0", [](sil::RunSpec& s) { s.method_id = 0; }},
        {"method past the table", [](sil::RunSpec& s) { s.method_id = sil::method_count() + 1; }},
        {"level 4", [](sil::RunSpec& s) { s.level = 4; }},
        {"NaN current", [](sil::RunSpec& s) { s.current_x_mps = NAN; }},
        {"negative trial", [](sil::RunSpec& s) { s.trial = -1; }},
        {"start inside the funnel", [](sil::RunSpec& s) { s.start_x_m = -1.0; }},
        {"negative dock speed", [](sil::RunSpec& s) { s.dock_speed_mps = -1.0; }},
        {"infinite time limit", [](sil::RunSpec& s) { s.time_limit_s = INFINITY; }},
        {"current index -2", [](sil::RunSpec& s) { s.current_index = -2; }},
    };
    for (const auto& c : cases) {
        sil::RunSpec s = spec_of(3, 1, -40.0);
        c.edit(s);
        bool threw = false;
        try {
            sil::run_one(s);
        } catch (const std::invalid_argument&) {
            threw = true;
        }
        ck_assert_msg(threw, "no std::invalid_argument for %s", c.what);
    }
    sil::RunSpec s = spec_of(3, 1, -40.0);
    s.log_path =
        "/tmp/sil_test_run_absent_" + std::to_string(::getpid()) + "/x.lcmlog";  // a directory that is not there
    bool threw = false;
    try {
        sil::run_one(s);
    } catch (const std::runtime_error&) {
        threw = true;
    }
    ck_assert_msg(threw, "no std::runtime_error for an unwritable log path");
}
END_TEST

START_TEST(test_helpers) {
    ck_assert_double_eq(sil::level_dock_speed_mps(1), 1.0);
    ck_assert_double_eq(sil::level_dock_speed_mps(3), 0.3);
    // 300 m at 0.3 m/s: 1000 s * 1.5 + 60 = 1560 s
    ck_assert_double_eq_tol(sil::automatic_time_limit_s(300.0, 0.3), 1560.0, 1e-9);
    ck_assert_int_eq(sil::protocol_current_index(-0.4, -0.4), 0);
    ck_assert_int_eq(sil::protocol_current_index(0.0, 0.0), 40);   // 4 * 9 + 4
    ck_assert_int_eq(sil::protocol_current_index(0.2, -0.3), 55);  // 6 * 9 + 1
    ck_assert_int_eq(sil::protocol_current_index(0.4, 0.4), 80);
    ck_assert_int_eq(sil::protocol_current_index(0.25, 0.0), -1);
    ck_assert_int_eq(sil::protocol_current_index(0.5, 0.0), -1);
    ck_assert_str_eq(sil::outcome_name(sil::Outcome::Stuck).c_str(), "stuck");
    // crossing interpolation: x from -1.0 to -0.5 over [10, 10.01] s, plane -0.7 -> f = 0.6
    sil::NoseSample a;
    sil::NoseSample b;
    a.t_s = 10.0;
    b.t_s = 10.01;
    a.nose_m[0] = -1.0;
    b.nose_m[0] = -0.5;
    a.nose_m[1] = 0.1;
    b.nose_m[1] = 0.2;
    a.heading_rad = kPi - 0.1;  // across the wrap: +179.9 -> -179.9 deg goes the short way
    b.heading_rad = -kPi + 0.1;
    a.vel_d_mps[0] = 1.0;
    b.vel_d_mps[0] = 1.0;
    sil::Crossing c;
    ck_assert(sil::find_crossing(-0.7, a, b, &c));
    ck_assert_double_eq_tol(c.fraction, 0.6, 1e-12);
    ck_assert_double_eq_tol(c.t_s, 10.006, 1e-12);
    ck_assert_double_eq_tol(c.y_m, 0.16, 1e-12);
    ck_assert_double_eq_tol(c.heading_rad, -kPi + 0.02, 1e-12);  // pi - 0.1 + 0.6 * 0.2, wrapped
    ck_assert_double_eq_tol(c.speed_mps, 1.0, 1e-12);
    // course over ground atan2(0, 1) = 0; crab = heading - course = -pi + 0.02
    ck_assert_double_eq_tol(c.course_rad, 0.0, 1e-12);
    ck_assert_double_eq_tol(c.crab_rad, -kPi + 0.02, 1e-12);
    // the centre of gravity is interpolated at the same fraction: x -1.8 -> -1.3 gives -1.5,
    // y 0.3 -> -0.2 gives 0.3 + 0.6 * (-0.5) = 0.0; a velocity (0.6, -0.6) gives course -45 deg
    // and crab = heading - course = (-pi + 0.02) + pi/4
    a.cg_m[0] = -1.8;
    b.cg_m[0] = -1.3;
    a.cg_m[1] = 0.3;
    b.cg_m[1] = -0.2;
    a.vel_d_mps[0] = 0.6;
    b.vel_d_mps[0] = 0.6;
    a.vel_d_mps[1] = -0.6;
    b.vel_d_mps[1] = -0.6;
    ck_assert(sil::find_crossing(-0.7, a, b, &c));
    ck_assert_double_eq_tol(c.cg_x_m, -1.5, 1e-12);
    ck_assert_double_eq_tol(c.cg_y_m, 0.0, 1e-12);
    ck_assert_double_eq_tol(c.course_rad, -kPi / 4.0, 1e-12);
    ck_assert_double_eq_tol(c.crab_rad, -kPi + 0.02 + kPi / 4.0, 1e-12);
    // at rest the course is undefined: reported as the heading, crab 0
    for (int i = 0; i < 3; ++i) {
        a.vel_d_mps[i] = 0.0;
        b.vel_d_mps[i] = 0.0;
    }
    ck_assert(sil::find_crossing(-0.7, a, b, &c));
    ck_assert_double_eq_tol(c.course_rad, c.heading_rad, 1e-15);
    ck_assert_double_eq(c.crab_rad, 0.0);
    ck_assert(!sil::find_crossing(-0.7, b, a, &c));  // backwards is not a crossing
    ck_assert(!sil::find_crossing(-0.2, a, b, &c));  // not reached
}
END_TEST

// The outcome rules on synthetic samples (station: mouth -0.70 m, R 0.50 m, throat 0.16 m).
START_TEST(test_outcome_rules) {
    sil::Outcome o = sil::Outcome::Timeout;
    const double centre[3] = {-5.0, 0.0, 0.0};
    // stuck: in contact with the nose held at -0.9 m: ends exactly 10 s after the last progress
    {
        sil::OutcomeRules rules{sil::OutcomeLimits{}};
        const double nose[3] = {-0.9, 0.0, 0.0};
        bool ended = false;
        double t_end = -1.0;
        for (int k = 0; k <= 1200 && !ended; ++k) {
            const double t = 0.01 * k;
            ended = rules.check(t, centre, nose, 1, false, &o);
            t_end = t;
        }
        ck_assert(ended);
        ck_assert(o == sil::Outcome::Stuck);
        ck_assert_double_eq_tol(t_end, 10.0, 1e-9);
    }
    // the same without contact never ends before the limit, then times out
    {
        sil::OutcomeRules rules{sil::OutcomeLimits{}};
        const double nose[3] = {-0.9, 0.0, 0.0};
        for (int k = 0; k < 2000; ++k) {
            ck_assert(!rules.check(0.01 * k, centre, nose, 0, false, &o));
        }
        ck_assert(rules.check(20.0, centre, nose, 0, true, &o));
        ck_assert(o == sil::Outcome::Timeout);
    }
    // progress of more than 5 cm every few seconds in contact is not stuck
    {
        sil::OutcomeRules rules{sil::OutcomeLimits{}};
        for (int k = 0; k < 3000; ++k) {
            const double nose[3] = {-30.0 + 0.0003 * k, 0.0, 0.0};  // 3 cm/s
            ck_assert(!rules.check(0.01 * k, centre, nose, 1, false, &o));
        }
    }
    // a first mouth crossing outside the radius (0.6 m) does not end the run (the hull may still
    // meet the rim or the cone and slide in); a later inside one is ignored
    {
        sil::OutcomeRules rules{sil::OutcomeLimits{}};
        rules.on_mouth_crossing(0.6, 0.0);
        rules.on_mouth_crossing(0.1, 0.0);
        ck_assert(rules.mouth_crossed() && !rules.crossed_inside_rim());
        const double nose[3] = {-0.69, 0.6, 0.0};
        ck_assert(!rules.check(1.0, centre, nose, 0, false, &o));
        // ... but backing 2 m away from the mouth plane after it is a miss (x < -2.70)
        const double away[3] = {-2.71, 0.9, 0.0};
        ck_assert(rules.check(2.0, centre, away, 0, false, &o));
        ck_assert(o == sil::Outcome::Missed);
        // radius in 3-D: y 0.4, z 0.4 -> 0.566 m > 0.5 m
        sil::OutcomeRules r3{sil::OutcomeLimits{}};
        r3.on_mouth_crossing(0.4, 0.4);
        ck_assert(!r3.crossed_inside_rim());
        // the tube at the throat plane: 0.16 + 0.05 m
        ck_assert(r3.in_tube(0.21, 0.0) && !r3.in_tube(0.15, 0.15));
    }
    // missed beside the station: the CG at x >= 0, 0.8 m off the axis
    {
        sil::OutcomeRules rules{sil::OutcomeLimits{}};
        const double cg[3] = {0.05, 0.8, 0.0};
        const double nose[3] = {0.85, 0.8, 0.0};
        ck_assert(rules.check(1.0, cg, nose, 0, false, &o));
        ck_assert(o == sil::Outcome::Missed);
    }
    // missed after backing out: crossed inside the rim, then the nose 2 m in front of the mouth (x < -2.70)
    {
        sil::OutcomeRules rules{sil::OutcomeLimits{}};
        rules.on_mouth_crossing(0.1, 0.0);
        const double in[3] = {-0.5, 0.1, 0.0};
        ck_assert(!rules.check(1.0, centre, in, 1, false, &o));
        const double out1[3] = {-2.69, 0.1, 0.0};
        ck_assert(!rules.check(2.0, centre, out1, 0, false, &o));
        const double out2[3] = {-2.71, 0.1, 0.0};
        ck_assert(rules.check(3.0, centre, out2, 0, false, &o));
        ck_assert(o == sil::Outcome::Missed);
    }
    // docked: 1 s past the throat inside throat radius + 0.05 m; leaving the tube restarts the clock
    {
        sil::OutcomeRules rules{sil::OutcomeLimits{}};
        rules.on_mouth_crossing(0.1, 0.0);
        rules.on_throat_crossing();
        const double cg[3] = {-0.7, 0.0, 0.0};
        const double in[3] = {0.1, 0.2, 0.0};     // 0.20 <= 0.16 + 0.05
        const double wide[3] = {0.1, 0.22, 0.0};  // 0.22 > 0.21: not in the tube
        ck_assert(!rules.check(5.00, cg, in, 0, false, &o));
        ck_assert(!rules.check(5.50, cg, wide, 0, false, &o));
        ck_assert(!rules.check(5.60, cg, in, 0, false, &o));
        ck_assert(!rules.check(6.59, cg, in, 0, false, &o));
        ck_assert(rules.check(6.60, cg, in, 0, false, &o));
        ck_assert(o == sil::Outcome::Docked);
    }
    // diverged: non-finite, or 10 km away
    {
        sil::OutcomeRules rules{sil::OutcomeLimits{}};
        const double nan_cg[3] = {NAN, 0.0, 0.0};
        const double nose[3] = {-5.0, 0.0, 0.0};
        ck_assert(rules.check(1.0, nan_cg, nose, 0, false, &o));
        ck_assert(o == sil::Outcome::Diverged);
        const double far[3] = {-2.0e4, 0.0, 0.0};
        ck_assert(rules.check(1.0, far, nose, 0, false, &o));
        ck_assert(o == sil::Outcome::Diverged);
    }
}
END_TEST

int main() {
    Suite* s = suite_create("run");
    TCase* quick = tcase_create("helpers_and_specs");
    tcase_add_test(quick, test_helpers);
    tcase_add_test(quick, test_bad_specs);
    tcase_add_test(quick, test_outcome_rules);
    suite_add_tcase(s, quick);
    TCase* runs = tcase_create("runs");
    tcase_set_timeout(runs, 300);
    tcase_add_test(runs, test_straight_docks);
    tcase_add_test(runs, test_every_law_docks);
    tcase_add_test(runs, test_crossings_and_impulse);
    tcase_add_test(runs, test_outcomes);
    tcase_add_test(runs, test_plant_yaw_rate_limit);
    suite_add_tcase(s, runs);
    TCase* logs = tcase_create("logs");
    tcase_set_timeout(logs, 300);
    tcase_add_test(logs, test_log_readable);
    tcase_add_test(logs, test_logs_deterministic);
    tcase_add_test(logs, test_trials_differ);
    suite_add_tcase(s, logs);
    SRunner* sr = srunner_create(s);
    srunner_run_all(sr, CK_NORMAL);
    const int failed = srunner_ntests_failed(sr);
    srunner_free(sr);
    return failed == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
