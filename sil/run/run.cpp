// sil::run_one: one docking run (docs/sil-loop.md). The scenario's set-up (start state, seed,
// rates, time limit, navigation prior, law and controller configuration), then the lock-step loop
// over one bus in one thread: the plant side (plant, sensors, what they publish), the vehicle side
// (navigation, guidance, control) and the run recorder (crossings, impulse, contacts, outcome).
// With a wire (RunSpec::wire) the bus is also linked to a real LCM: the live tap publishes every
// message on it; a split run's vehicle side is another process on it (sil::RemoteVehicle).
#include "sil/run/run.hpp"

#include <chrono>
#include <cmath>
#include <cstdint>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <thread>

#include <dock/section_crossing_t.hpp>
#include <dock/sim_start_t.hpp>

#include "sil/base/angle.hpp"
#include "sil/base/sim_time.hpp"
#include "sil/messaging/bus.hpp"
#include "sil/messaging/event_log.hpp"
#include "sil/messaging/lcm_link.hpp"
#include "sil/plant/station_settings.hpp"
#include "sil/run/plant_side.hpp"
#include "sil/run/remote_vehicle.hpp"
#include "sil/run/run_recorder.hpp"
#include "sil/run/run_spec_check.hpp"
#include "sil/run/scenario.hpp"
#include "sil/run/settings.hpp"
#include "sil/sensing/rng.hpp"
#include "sil/sensing/seed.hpp"
#include "sil/sensing/sensing_settings.hpp"
#include "sil/vehicle/law_settings.hpp"
#include "sil/vehicle/methods.hpp"
#include "sil/vehicle/vehicle_side.hpp"

namespace sil {

namespace {

dock::section_crossing_t crossing_message(int section, const Crossing& c) {
    dock::section_crossing_t m{};
    m.utime = to_utime(c.t_s);
    m.section = static_cast<int8_t>(section);
    m.x_m = c.x_m;
    m.y_m = c.y_m;
    m.heading_rad = c.heading_rad;
    m.speed_mps = c.speed_mps;
    m.vel_x_mps = c.vel_x_mps;
    m.vel_y_mps = c.vel_y_mps;
    return m;
}

// Whole plant steps of a loop period (refused unless whole).
int64_t steps_of(double period_s, double dt_s) {
    const long n = std::lround(period_s / dt_s);
    if (n < 1 || std::fabs(static_cast<double>(n) * dt_s - period_s) > 1e-9) {
        throw std::logic_error("loop period is not a whole number of plant steps");
    }
    return static_cast<int64_t>(n);
}

// The start state of a run: the nominal pose, perturbed at Level 1 (docs/sil-loop.md).
struct StartState {
    double x_m = 0.0;
    double y_m = 0.0;
    double heading_rad = 0.0;
};

StartState start_state(const RunSpec& spec, uint64_t seed) {
    StartState s{spec.start_x_m, spec.start_y_m, spec.start_heading_rad};
    if (spec.level == 1 && spec.perturb_start) {
        Rng rng(seed, stream::start_perturbation);
        s.x_m += rng.uniform(-start_perturbation::kPositionM, start_perturbation::kPositionM);
        s.y_m += rng.uniform(-start_perturbation::kPositionM, start_perturbation::kPositionM);
        s.heading_rad += rng.uniform(-start_perturbation::kHeadingRad, start_perturbation::kHeadingRad);
    }
    s.heading_rad = wrap_pi(s.heading_rad);
    return s;
}

// The nominal start (before the Level 1 perturbation of at most 0.5 m) must put the nose at least
// 0.5 m in front of the mouth plane, so that every trial starts outside the funnel. Without the
// perturbation (the region studies) the nose itself, L/2 ahead of {B} along the heading.
void check_start(const RunSpec& spec, const StationParams& station, const VehicleParams& vehicle) {
    const double nose_limit_x = station.mouth_x_m - 0.5;
    if (!spec.perturb_start) {
        if (spec.start_x_m + 0.5 * vehicle.length_m * std::cos(spec.start_heading_rad) > nose_limit_x + 1e-9) {
            throw std::invalid_argument("RunSpec: the start must put the nose at least 0.5 m in front of the mouth "
                                        "plane (nose x <= " +
                                        std::to_string(nose_limit_x) + " m)");
        }
        return;
    }
    if (spec.start_x_m + 0.5 * vehicle.length_m > nose_limit_x) {
        throw std::invalid_argument(
            "RunSpec: the start must put the nose at least 0.5 m in front of the mouth plane (x <= " +
            std::to_string(nose_limit_x - 0.5 * vehicle.length_m) + " m)");
    }
}

// Navigation prior (Levels 2/3): a surface fix of the start with a drawn error.
NavPrior navigation_prior(int level, const StartState& start, uint64_t seed, double sigma_m) {
    NavPrior prior;
    prior.sigma_m = sigma_m;
    prior.heading_rad = start.heading_rad;
    prior.x_m = start.x_m;
    prior.y_m = start.y_m;
    if (level >= 2) {
        Rng rng(seed, stream::nav_prior);
        prior.x_m += rng.normal(0.0, prior.sigma_m);
        prior.y_m += rng.normal(0.0, prior.sigma_m);
    }
    return prior;
}

GuidanceConfig guidance_config(const RunSpec& spec, double u_dock, const LowLevelControlParams& control) {
    GuidanceConfig g;
    g.method_id = spec.method_id;
    g.dt_s = loop_rates::kGuidancePeriodS;
    g.dock_speed_mps = u_dock;
    g.yaw_rate_max_radps = control.yaw_rate_max_radps;
    g.law_settings = spec.law_settings;
    g.pil = spec.pil;
    g.go_around = !spec.supervisor.empty();
    g.supervisor_settings = spec.supervisor_settings;
    g.hold_heading_rad = wrap_pi(spec.start_heading_rad);  // hold: the start heading (as start_state wraps it)
    return g;
}

// The result's identity and configuration; the recorder and the end of the loop fill the rest.
dock::run_result_t result_skeleton(const RunSpec& spec, uint64_t seed, double u_dock, const StartState& start,
                                   StationEstimate station_mode, bool truth_information, double vehicle_mass_kg,
                                   double time_limit_s) {
    dock::run_result_t r{};
    r.schema_version = static_cast<int16_t>(kRunResultSchemaVersion);
    r.method = method_name(spec.method_id);
    r.method_id = static_cast<int8_t>(spec.method_id);
    r.level = static_cast<int8_t>(spec.level);
    r.current_x_mps = spec.current_x_mps;
    r.current_y_mps = spec.current_y_mps;
    r.current_index = static_cast<int16_t>(spec.current_index);
    r.trial = spec.trial;
    r.seed = static_cast<int64_t>(seed);
    r.dock_speed_mps = u_dock;
    r.start_x_m = start.x_m;
    r.start_y_m = start.y_m;
    r.start_heading_rad = start.heading_rad;
    r.law_settings = settings_text(spec.law_settings);
    r.station_estimate = (spec.level == 1 || truth_information) ? "truth" : station_estimate_name(station_mode);
    r.vehicle_mass_kg = vehicle_mass_kg;
    r.time_limit_s = time_limit_s;
    return r;
}

// The loop's fixed rates in whole plant steps, and its length.
struct LoopSteps {
    double dt_s = 0.0;
    int64_t dt_us = 0;
    int64_t control_every = 0;
    int64_t guidance_every = 0;
    int64_t log_every = 0;
    int64_t max_steps = 0;
};

LoopSteps loop_steps(double dt_s, double time_limit_s) {
    LoopSteps l;
    l.dt_s = dt_s;
    l.dt_us = to_utime(dt_s);
    l.control_every = steps_of(loop_rates::kControlPeriodS, dt_s);
    l.guidance_every = steps_of(loop_rates::kGuidancePeriodS, dt_s);
    l.log_every = steps_of(loop_rates::kLogPeriodS, dt_s);
    if (l.guidance_every % l.control_every != 0 || l.log_every % l.control_every != 0) {
        throw std::logic_error("guidance and log periods must be whole numbers of control periods");
    }
    l.max_steps = static_cast<int64_t>(std::ceil(time_limit_s / dt_s - 1e-9));
    return l;
}

// How the loop ended: the outcome, the step it ended on and the last plant state before it.
struct LoopEnd {
    Outcome outcome = Outcome::Timeout;
    int64_t step = 0;
    PlantTruth prev{};
    std::string why;  // GuidanceFault, VehicleLost: the failure
};

// --realtime: simulated time kept to the wall clock at `factor` simulated seconds per wall second.
class Pacer {
  public:
    explicit Pacer(double factor) : factor_(factor), t0_(std::chrono::steady_clock::now()) {}
    void wait_for(double t_s) const {
        std::this_thread::sleep_until(t0_ + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                std::chrono::duration<double>(t_s / factor_)));
    }

  private:
    double factor_;
    std::chrono::steady_clock::time_point t0_;
};

// The lock-step loop (docs/sil-loop.md, "Step k"): plant side, then vehicle side, then the outcome
// rules, every plant step until a rule ends the run. `log` is null without an event log;
// `recording` (a log or a wire) adds the log-only messages; `pacer` is null without --realtime.
// Vehicle: VehicleSide (in this thread) or RemoteVehicle (a split run's vehicle process).
template <class Vehicle>
LoopEnd run_loop(const LoopSteps& l, Bus& bus, EventLogWriter* log, bool recording, const Pacer* pacer,
                 PlantSide& plant_side, Vehicle& vehicle_side, RunRecorder& recorder) {
    LoopEnd end;
    end.prev = plant_side.truth();
    for (int64_t k = 0;; ++k) {
        end.step = k;
        const int64_t utime = k * l.dt_us;
        const double t = static_cast<double>(k) * l.dt_s;
        if (log != nullptr) {
            log->set_time(utime);
        }
        if (pacer != nullptr) {
            pacer->wait_for(t);
        }
        // plant side: advance with the held setpoints, record, publish
        if (k > 0) {
            try {
                plant_side.step(l.dt_s);
            } catch (const std::runtime_error&) {
                end.outcome = Outcome::Diverged;  // the plant's state became non-finite
                return end;
            }
        }
        const PlantTruth& truth = plant_side.truth();
        const StepCrossings& crossed = recorder.on_plant_step(end.prev, truth, k > 0);
        if (crossed.mouth) {
            bus.publish(channel::kSectionCrossing, crossing_message(1, crossed.mouth_crossing));
        }
        if (crossed.throat) {
            bus.publish(channel::kSectionCrossing, crossing_message(2, crossed.throat_crossing));
        }
        const bool ctl_tick = (k % l.control_every) == 0;
        plant_side.publish(utime, t, ctl_tick, recording && (k % l.log_every) == 0);
        bus.drain();
        // vehicle side: navigation, guidance, control; the command holds until the next tick
        if (ctl_tick) {
            try {
                vehicle_side.tick(utime, (k % l.guidance_every) == 0);
            } catch (const GuidanceFault& e) {
                // the law on the PIL target failed, or the link to it (docs/pil.md)
                end.outcome = e.link() ? Outcome::LinkFault : Outcome::GuidanceFault;
                end.why = e.what();
                bus.drain();
                return end;
            } catch (const VehicleLost& e) {
                end.outcome = Outcome::VehicleLost;  // split run: the vehicle process is gone
                end.why = e.what();
                bus.drain();
                return end;
            }
            bus.drain();
        }
        if (recorder.check(t, truth, k >= l.max_steps, &end.outcome)) {
            return end;
        }
        end.prev = truth;
    }
}

// A nonzero id for a split run's handshake (not part of the run's identity or its log).
int64_t new_run_id() {
    std::random_device rd;
    const uint64_t a = (static_cast<uint64_t>(rd()) << 32) ^ static_cast<uint64_t>(rd());
    const uint64_t b = static_cast<uint64_t>(std::chrono::steady_clock::now().time_since_epoch().count());
    const int64_t id = static_cast<int64_t>((a ^ b) & 0x7fffffffffffffffULL);
    return id == 0 ? 1 : id;
}

// A split run's SIM_START: the run's identity and what the vehicle computer is set up with.
dock::sim_start_t start_message(const RunSpec& spec, const dock::run_result_t& r, const NavPrior& prior) {
    dock::sim_start_t m{};
    m.protocol_version = dock::sim_start_t::PROTOCOL_VERSION;
    m.run_id = new_run_id();
    m.method_id = r.method_id;
    m.method = r.method;
    m.level = r.level;
    m.current_x_mps = r.current_x_mps;
    m.current_y_mps = r.current_y_mps;
    m.current_index = r.current_index;
    m.trial = r.trial;
    m.seed = r.seed;
    m.law_settings = r.law_settings;
    m.station_estimate = spec.station_estimate;
    m.dock_speed_mps = r.dock_speed_mps;
    m.prior_x_m = prior.x_m;
    m.prior_y_m = prior.y_m;
    m.prior_sigma_m = prior.sigma_m;
    m.prior_z_m = prior.z_m;
    m.prior_heading_rad = prior.heading_rad;
    m.control_period_s = loop_rates::kControlPeriodS;
    m.guidance_period_s = loop_rates::kGuidancePeriodS;
    m.realtime_factor = spec.realtime_factor;
    m.reply_timeout_ms = spec.wire.reply_timeout_ms;
    return m;
}

// The result's end: the recorder's part, the outcome and the end state (after a divergence the
// last finite one), the simulated and wall times.
void finish_result(dock::run_result_t& r, const RunRecorder& recorder, const LoopEnd& end, const PlantTruth& last,
                   double dt_s, bool zero_wall_time, std::chrono::steady_clock::time_point wall_start) {
    const bool last_finite =
        std::isfinite(last.pos_m[0]) && std::isfinite(last.pos_m[1]) && std::isfinite(last.rpy_rad[2]);
    const PlantTruth& state = last_finite ? last : end.prev;
    recorder.fill(r);
    r.outcome = static_cast<int8_t>(end.outcome);
    r.outcome_name = outcome_name(end.outcome);
    r.final_x_m = state.pos_m[0];
    r.final_y_m = state.pos_m[1];
    r.final_heading_rad = state.rpy_rad[2];
    r.sim_time_s = static_cast<double>(end.step) * dt_s;
    r.wall_time_s =
        zero_wall_time ? 0.0 : std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
}

}  // namespace

dock::run_result_t run_one(const RunSpec& spec) {
    const auto wall_start = std::chrono::steady_clock::now();
    check_run_spec(spec);  // the same checks dock-sim and dock-sweep make before anything is written
    const StationEstimate station_mode = parse_station_estimate(spec.station_estimate);

    // ---- scenario set-up
    const double u_dock = (spec.dock_speed_mps > 0.0) ? spec.dock_speed_mps : level_dock_speed_mps(spec.level);
    const uint64_t seed = derive_seed(spec.level, spec.method_id, spec.current_index, spec.trial);
    const StartState start = start_state(spec, seed);
    Bus bus;
    std::unique_ptr<EventLogWriter> log;
    if (!spec.log_path.empty()) {
        log.reset(new EventLogWriter(spec.log_path, {spec.pil.firmware_path}));  // never over the firmware
        bus.subscribe(".*", &EventLogWriter::on_event, log.get());
        bus.listen_all();
    }
    std::unique_ptr<LcmLink> wire;  // the live tap or the split run's link
    if (spec.wire.enabled()) {
        wire.reset(new LcmLink(spec.wire.lcm_url));
    }
    const bool recording = log || wire;  // the log-only messages are published too
    // What the run's settings make of the sensors, the navigation and the station (the laws'
    // rows go to the guidance adapter).
    const SensingConfig sensing = sensing_config(spec.law_settings);
    const bool truth_information =
        spec.level >= 2 && sensing.information == static_cast<int>(NavigationInformation::Truth);
    PlantSideConfig plant_config;
    plant_config.sensors = sensing.sensors;
    plant_config.station = station_params(spec.law_settings);
    plant_config.publish_truth = truth_information;
    PlantSide plant_side(bus, spec.level, seed, kPlantStepS, plant_config);
    const StationParams& station = plant_side.plant().station().params();
    const VehicleParams& vehicle = plant_side.plant().vehicle_params();
    check_start(spec, station, vehicle);
    const double time_limit = (spec.time_limit_s > 0.0)
                                  ? spec.time_limit_s
                                  : spec_automatic_time_limit_s(spec, std::hypot(start.x_m, start.y_m), u_dock);
    const LoopSteps steps = loop_steps(kPlantStepS, time_limit);
    const LowLevelControlParams cparams = controller_params_for(vehicle, loop_rates::kControlPeriodS);
    const NavPrior prior = navigation_prior(spec.level, start, seed, sensing.prior_sigma_m);
    dock::run_result_t r =
        result_skeleton(spec, seed, u_dock, start, station_mode, truth_information, vehicle.mass_kg, time_limit);
    std::unique_ptr<Pacer> pacer;

    // ---- the loop, then the result (the event log's last event)
    LoopEnd end;
    if (spec.wire.external_vehicle) {
        RemoteVehicle remote(bus, *wire, start_message(spec, r, prior), spec.wire.connect_timeout_ms);
        wire->forward_from(bus);
        plant_side.plant().reset(start.x_m, start.y_m, start.heading_rad, spec.current_x_mps, spec.current_y_mps);
        RunRecorder recorder(station, steps.dt_s);
        remote.connect();  // before the loop: no vehicle, no run
        const auto loop_start = std::chrono::steady_clock::now();
        if (spec.realtime_factor > 0.0) pacer.reset(new Pacer(spec.realtime_factor));
        end = run_loop(steps, bus, log.get(), true, pacer.get(), plant_side, remote, recorder);
        finish_result(r, recorder, end, plant_side.truth(), steps.dt_s, spec.zero_wall_time, wall_start);
        r.attempts = 1;  // dock-vehicle runs the law alone (--supervisor is refused with --vehicle external)
        if (spec.wire.report) {
            WireReport& rep = *spec.wire.report;
            rep.loop_wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - loop_start).count();
            rep.ticks = remote.ticks();
            rep.wait_wall_s = remote.wait_s();
            rep.vehicle_guidance = remote.guidance();
        }
        if (log) log->set_time(end.step * steps.dt_us);
        bus.publish(channel::kRunResult, r);
        bus.drain();
        remote.finish(r.outcome, r.outcome_name);
    } else {
        VehicleSide vehicle_side(bus, spec.level, prior, station_mode, guidance_config(spec, u_dock, cparams), cparams,
                                 recording, sensing.navigation, truth_information);
        if (wire) wire->forward_from(bus);
        plant_side.plant().reset(start.x_m, start.y_m, start.heading_rad, spec.current_x_mps, spec.current_y_mps);
        RunRecorder recorder(station, steps.dt_s);
        const auto loop_start = std::chrono::steady_clock::now();
        if (spec.realtime_factor > 0.0) pacer.reset(new Pacer(spec.realtime_factor));
        end = run_loop(steps, bus, log.get(), recording, pacer.get(), plant_side, vehicle_side, recorder);
        finish_result(r, recorder, end, plant_side.truth(), steps.dt_s, spec.zero_wall_time, wall_start);
        r.attempts = static_cast<int8_t>(vehicle_side.attempts());
        if (wire && spec.wire.report) {
            spec.wire.report->loop_wall_s =
                std::chrono::duration<double>(std::chrono::steady_clock::now() - loop_start).count();
        }
        if (recording) {
            if (log) log->set_time(end.step * steps.dt_us);
            bus.publish(channel::kRunResult, r);
            bus.drain();
        }
    }
    if (wire && spec.wire.report) {
        WireReport& rep = *spec.wire.report;
        rep.messages_sent = wire->messages_sent();
        rep.bytes_sent = wire->bytes_sent();
        rep.messages_received = wire->messages_received();
        rep.failure = !end.why.empty() ? end.why : wire->failure();
    }
    if (log) {
        log->finish();
    }
    if (!bus.empty()) {
        throw std::logic_error("message bus not empty at the end of the run");
    }
    return r;
}

}  // namespace sil
