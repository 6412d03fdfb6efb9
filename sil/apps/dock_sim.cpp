// dock-sim: one docking run of the SIL bench from the command line (docs/sil-loop.md).
//
//   dock-sim --method cross-track --level 2 --current 0.2,-0.3 --trial 7 --log run.lcmlog
//
// Prints one summary line. Exit codes: 0 the run finished (whatever its outcome), 2 usage error
// (unknown or malformed option, a law setting libdock refuses), 3 the run could not be carried out
// (invalid scenario, I/O error).
#include <cstdio>
#include <exception>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "cli_common.hpp"
#include "sil/base/angle.hpp"
#include "sil/run/run.hpp"
#include "sil/run/run_spec_check.hpp"
#include "sil/run/scenario.hpp"
#include "sil/sweep/sweep_request.hpp"
#include "sil/vehicle/law_settings.hpp"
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
};

void build(CLI::App& app, Line* l) {
    app.option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);  // a repeated option: the last wins
    app.add_option("--method", l->method,
                   "guidance law: pure-pursuit pgcc cross-track fuzzy touchdown sideslip sliding-path (required)")
        ->type_name("NAME");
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
    app.add_option("--log", l->log, "write the run's LCM event log (simulated-time stamps)")->type_name("PATH");
    app.add_flag("--zero-wall-time", l->zero_wall_time, "write wall_time_s = 0 (byte-comparable logs)");
    sil::cli::add_law_options(app, &l->sets, &l->station_estimate);
    sil::cli::add_pil_option(app, &l->pil);
    sil::cli::add_supervisor_option(app, &l->supervisor);
    app.add_option("--list-params", l->list_params,
                   "print the parameter table of a method, or of the go-around supervisor (units, ranges, defaults)")
        ->type_name("METHOD|go-around");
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
    for (const sil::LawSetting& x : spec.law_settings) {
        if (x.method_id != spec.method_id) {
            throw sil::cli::UsageError("--set " + sil::law_setting_text(x) + ": not a parameter of --method " +
                                       l.method);
        }
    }
    spec.station_estimate = l.station_estimate;
    spec.supervisor = l.supervisor;
    spec.supervisor_settings = sil::cli::resolve_supervisor_sets(l.sets, l.supervisor);
    return spec;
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
        if (l.list_params == sil::kGoAroundName) {
            std::fputs(sil::supervisor_param_table_text().c_str(), stdout);
            return 0;
        }
        if (!l.list_params.empty()) {
            int id = 0;
            try {
                id = sil::method_id(l.list_params);
            } catch (const std::invalid_argument& e) {
                throw sil::cli::UsageError(std::string("--list-params: ") + e.what());
            }
            std::fputs(sil::law_param_table_text(id).c_str(), stdout);
            return 0;
        }
        if (l.method.empty()) throw sil::cli::UsageError("--method is required");
        if (app.count("--log") > 0 && l.log.empty()) throw sil::cli::UsageError("--log: empty path");
        spec = spec_of(l);
        spec.pil = sil::cli::pil_endpoint_of(app, l.pil);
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
    } catch (const std::invalid_argument& e) {
        std::fprintf(stderr, "dock-sim: invalid scenario: %s\n", e.what());
        return 3;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "dock-sim: run failed: %s\n", e.what());
        return 3;
    }
    return 0;
}
