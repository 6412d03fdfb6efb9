// dock-sim: one docking run of the SIL bench from the command line (docs/sil-loop.md).
//
//   dock-sim --method cross-track --level 2 --current 0.2,-0.3 --trial 7 --log run.lcmlog
//   dock-sim --method cross-track --lcm-url udpm://239.255.76.67:7667?ttl=0 --realtime     # live tap
//   dock-sim --method cross-track --vehicle external --lcm-url URL     # split run (with dock-vehicle)
//
// Prints one summary line. Exit codes: 0 the run finished (whatever its outcome), 2 usage error
// (unknown or malformed option, a law setting libdock refuses), 3 the run could not be carried out
// (invalid scenario, I/O error).
#include <cstdio>
#include <exception>
#include <filesystem>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "cli_common.hpp"
#include "sil/base/angle.hpp"
#include "sil/base/safe_write.hpp"
#include "sil/base/text.hpp"
#include "sil/run/outcome.hpp"
#include "sil/run/run.hpp"
#include "sil/run/run_spec_check.hpp"
#include "sil/run/scenario.hpp"
#include "sil/run/settings.hpp"
#include "sil/sweep/sweep_dir.hpp"
#include "sil/sweep/sweep_request.hpp"
#include "sil/vehicle/methods.hpp"

namespace {

const char* const kProgram = "dock-sim";

struct Line {
    std::string method, current = "0,0", start = "-300,0,0", log, list_params, station_estimate = "fixes";
    int level = 1, current_index = -2, trial = 0;
    double dock_speed = 0.0, time_limit = 0.0;
    bool zero_wall_time = false;
    std::vector<std::string> sets;
    std::string pil, supervisor;
    std::string lcm_url, vehicle = "internal";
    double realtime = 1.0, connect_timeout_s = 10.0;
    int peer_timeout_ms = 2000;
};

void build(CLI::App& app, Line* l) {
    app.option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);  // a repeated option: the last wins
    sil::cli::add_version_flag(app, kProgram);
    app.add_option("--method", l->method, "guidance law: " + sil::method_names() + " (required)")->type_name("NAME");
    app.add_option("--level", l->level, "benchmark level 1, 2 or 3")->check(CLI::Range(1, 3))->capture_default_str();
    app.add_option("--current", l->current, "ocean current in the station frame, m/s")
        ->type_name("U,V")
        ->capture_default_str();
    app.add_option("--current-index", l->current_index,
                   "grid index for the seed (default: the protocol grid's index of the current if it lies on the "
                   "9x9 grid, else -1)")
        ->check(CLI::Range(-1, 32767));
    app.add_option("--trial", l->trial, "trial number")->check(CLI::Range(0, 2147483647))->capture_default_str();
    app.add_option("--start", l->start, "nominal start: metres, metres, degrees")
        ->type_name("X,Y,HEADING")
        ->capture_default_str();
    app.add_option("--dock-speed", l->dock_speed, "docking speed u_dock, m/s (default: the level's 1.0, 1.0, 0.3)")
        ->check(sil::cli::positive_number());
    app.add_option("--time-limit", l->time_limit,
                   "simulated time limit, s (default: distance / u_dock * 1.5 + 60; at most 36000)")
        ->check(sil::cli::positive_number());
    app.add_option("--log", l->log,
                   "write the run's LCM event log (simulated-time stamps); it appears at PATH when the run ends "
                   "(temporary + rename); never through a link, over an input or into a sweep's results directory")
        ->type_name("PATH");
    app.add_flag("--zero-wall-time", l->zero_wall_time, "write wall_time_s = 0 (byte-comparable logs)");
    sil::cli::add_law_options(app, &l->sets, &l->station_estimate);
    sil::cli::add_pil_option(app, &l->pil);
    sil::cli::add_supervisor_option(app, &l->supervisor);
    sil::cli::add_wire_options(app, &l->lcm_url, &l->connect_timeout_s, &l->peer_timeout_ms,
                               "also publish every message of the run on a real LCM at URL (udpm://..., tcpq://...): "
                               "lcm-spy and lcm-logger see it live; with --vehicle external, the link to dock-vehicle");
    app.add_option("--realtime", l->realtime,
                   "pace simulated time against the wall clock, FACTOR simulated seconds per second (default 1; "
                   "without the option: as fast as it goes)")
        ->expected(0, 1)
        ->default_str("1")
        ->type_name("[FACTOR]")
        ->check(sil::cli::positive_number());
    app.add_option("--vehicle", l->vehicle,
                   "where the vehicle computer runs: 'internal' (this process) or 'external' (dock-vehicle on "
                   "--lcm-url, in lock-step)")
        ->check(CLI::IsMember({"internal", "external"}))
        ->capture_default_str();
    app.add_option("--list-params", l->list_params,
                   "print the parameter table of a method, of usbl, dvl, ahrs, depth, navigation, station or of "
                   "the go-around supervisor (units, ranges, defaults, sources)")
        ->type_name("TABLE|go-around");
}

sil::RunSpec spec_of(const Line& l) {
    sil::RunSpec spec;
    try {
        spec.method_id = sil::method_id(l.method);
    } catch (const std::invalid_argument& e) {
        throw sil::cli::UsageError(std::string("--method: ") + e.what());
    }
    spec.level = l.level;
    const std::vector<double> c = sil::cli::parse_numbers("--current", l.current, 2);
    spec.current_x_mps = c[0];
    spec.current_y_mps = c[1];
    spec.current_index = l.current_index >= -1 ? l.current_index : sil::protocol_current_index(c[0], c[1]);
    spec.trial = l.trial;
    const std::vector<double> s = sil::cli::parse_numbers("--start", l.start, 3);
    spec.start_x_m = s[0];
    spec.start_y_m = s[1];
    spec.start_heading_rad = s[2] * sil::kPi / 180.0;
    spec.dock_speed_mps = l.dock_speed;
    spec.time_limit_s = l.time_limit;
    if (!l.log.empty()) spec.log_path = l.log;
    spec.zero_wall_time = l.zero_wall_time;
    spec.law_settings = sil::cli::resolve_sets(l.sets);
    for (const sil::Setting& x : spec.law_settings) {
        if (sil::is_law_table(x.table_id) && x.table_id != spec.method_id) {
            throw sil::cli::UsageError("--set " + sil::setting_text(x) + ": not a parameter of --method " + l.method);
        }
    }
    spec.station_estimate = l.station_estimate;
    spec.supervisor = l.supervisor;
    spec.supervisor_settings = sil::cli::resolve_supervisor_sets(l.sets, l.supervisor);
    spec.wire.lcm_url = l.lcm_url;
    spec.wire.external_vehicle = l.vehicle == "external";
    if (spec.wire.external_vehicle && l.lcm_url.empty()) {
        throw sil::cli::UsageError("--vehicle external: needs --lcm-url (where dock-vehicle listens)");
    }
    spec.wire.connect_timeout_ms = sil::cli::connect_timeout_ms(l.connect_timeout_s);
    spec.wire.reply_timeout_ms = l.peer_timeout_ms;
    if (spec.wire.enabled()) spec.wire.report = std::make_shared<sil::WireReport>();
    return spec;
}

// The run's traffic on the wire (docs/sil-loop.md, "Three ways a run's messages travel").
void print_wire(const sil::RunSpec& spec) {
    const sil::WireReport& w = *spec.wire.report;
    const double rate = w.loop_wall_s > 0.0 ? static_cast<double>(w.messages_sent) / w.loop_wall_s : 0.0;
    std::printf("wire: url=%s sent=%lld messages (%lld bytes) rate=%.0f messages/s loop_wall_time=%.3f s",
                spec.wire.lcm_url.c_str(), static_cast<long long>(w.messages_sent),
                static_cast<long long>(w.bytes_sent), rate, w.loop_wall_s);
    if (spec.wire.external_vehicle) {
        std::printf(" vehicle=%s ticks=%lld received=%lld messages wait=%.3f s", w.vehicle_guidance.c_str(),
                    static_cast<long long>(w.ticks), static_cast<long long>(w.messages_received), w.wait_wall_s);
    }
    std::printf("\n");
}

// --log PATH under the write rule, checked before the run (sil/base/safe_write.hpp): not a link,
// not a file of another kind, not the firmware image (an input), and not in a sweep's results
// directory, which only the dock-sweep holding its lock writes (dock-sweep --log-run writes a run's
// log into DIR/runs/). Throws UsageError.
void check_log_path(const std::string& path, const std::vector<std::string>& inputs) {
    const std::string dir = std::filesystem::path(path).parent_path().string();
    if (sil::is_results_directory(dir.empty() ? "." : dir)) {
        throw sil::cli::UsageError("--log " + sil::quoted_for_message(path, 4096) +
                                   ": in a sweep's results directory (" + (dir.empty() ? "." : dir) +
                                   " holds manifest.json or .dock-sweep.lock): only that sweep writes there; "
                                   "dock-sweep --out DIR --log-run KEY writes a run's log into DIR/runs/");
    }
    try {
        sil::check_output_path(path, inputs);
    } catch (const sil::OutputRefused& e) {
        throw sil::cli::UsageError(std::string("--log: ") + e.what());
    }
}

// The firmware's figures of a PIL run (docs/pil.md), and the failure that ended it, if any.
void print_pil(const sil::PilReport& p) {
    const double per = p.instructions_per_count;
    const double mean = p.steps ? per * static_cast<double>(p.counts_sum) / static_cast<double>(p.steps) : 0.0;
    std::printf("pil: steps=%llu instructions/step mean=%.0f min=%.0f max=%.0f stack_step_max=%u B stack_hwm=%u/%u B "
                "startup=%.3f s link=%.3f s%s%s\n",
                static_cast<unsigned long long>(p.steps), mean, per * p.counts_min, per * p.counts_max,
                p.stack_step_max, p.stack_max_used, p.stack_bytes, p.startup_s, p.link_s,
                p.fault.empty() ? "" : " fault: ", p.fault.c_str());
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app("Runs one simulated docking attempt and prints a one-line summary.\n"
                 "Exit status: 0 run finished (any outcome), 2 usage error, 3 run failed.",
                 kProgram);
    Line l;
    build(app, &l);
    const int parsed = sil::cli::parse(app, argc, argv, kProgram);
    if (parsed >= 0) return parsed;
    sil::RunSpec spec;
    try {
        if (app.count("--list-params") > 0 && l.list_params == sil::kGoAroundName) {
            std::fputs(sil::supervisor_param_table_text().c_str(), stdout);
            return 0;
        }
        if (app.count("--list-params") > 0) {
            std::string text;
            try {
                text = sil::setting_table_text(l.list_params);
            } catch (const std::invalid_argument& e) {
                throw sil::cli::UsageError(std::string("--list-params: ") + e.what());
            }
            std::fputs(text.c_str(), stdout);
            return 0;
        }
        if (app.count("--method") > 0 && sil::trim(l.method).empty())
            throw sil::cli::UsageError("--method: an empty name");
        if (l.method.empty()) throw sil::cli::UsageError("--method is required");
        if (app.count("--log") > 0 && l.log.empty()) throw sil::cli::UsageError("--log: empty path");
        if (app.count("--lcm-url") > 0 && l.lcm_url.empty()) throw sil::cli::UsageError("--lcm-url: empty URL");
        spec = spec_of(l);
        spec.pil = sil::cli::pil_endpoint_of(app, l.pil);
        if (spec.pil.enabled() && spec.wire.external_vehicle) {
            throw sil::cli::UsageError(
                "--pil: in a split run the law runs in the vehicle process (dock-vehicle --pil)");
        }
        if (app.count("--realtime") > 0) spec.realtime_factor = l.realtime;
        if (!spec.log_path.empty()) check_log_path(spec.log_path, {spec.pil.firmware_path});
    } catch (const std::invalid_argument& e) {
        return sil::cli::usage_error(kProgram, e.what());
    }
    try {
        sil::check_run_spec(spec);  // before anything is written
        const dock::run_result_t r = sil::run_one(spec);
        std::printf("method=%s level=%d current=%.3f,%.3f current_index=%d trial=%d outcome=%s mouth_crossed=%d "
                    "mouth_y=%.4f m mouth_heading=%.3f deg attempts=%d sim_time=%.2f s wall_time=%.4f s\n",
                    r.method.c_str(), r.level, r.current_x_mps, r.current_y_mps, r.current_index, r.trial,
                    r.outcome_name.c_str(), r.mouth_crossed, r.mouth_nose_y_m, r.mouth_heading_rad * 180.0 / sil::kPi,
                    r.attempts, r.sim_time_s, r.wall_time_s);
        if (!r.law_settings.empty()) std::printf("law_settings=%s\n", r.law_settings.c_str());
        if (spec.pil.report) print_pil(*spec.pil.report);
        if (spec.wire.report) {
            print_wire(spec);
            const std::string& why = spec.wire.report->failure;
            if (r.outcome == static_cast<int>(sil::Outcome::VehicleLost)) {
                std::fprintf(stderr, "dock-sim: vehicle lost at t = %.2f s: %s\n", r.sim_time_s, why.c_str());
            } else if (r.outcome == static_cast<int>(sil::Outcome::GuidanceFault)) {
                std::fprintf(stderr, "dock-sim: guidance fault at t = %.2f s: %s\n", r.sim_time_s, why.c_str());
            } else if (r.outcome == static_cast<int>(sil::Outcome::LinkFault)) {
                std::fprintf(stderr, "dock-sim: link fault at t = %.2f s: %s\n", r.sim_time_s, why.c_str());
            } else if (!why.empty()) {
                std::fprintf(stderr, "dock-sim: the live tap stopped publishing: %s\n", why.c_str());
            }
        }
    } catch (const std::invalid_argument& e) {
        std::fprintf(stderr, "dock-sim: invalid scenario: %s\n", e.what());
        return 3;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "dock-sim: run failed: %s\n", e.what());
        return 3;
    }
    return 0;
}
