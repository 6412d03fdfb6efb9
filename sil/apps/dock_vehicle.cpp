// dock-vehicle: the vehicle computer of a split run as a process of its own (docs/sil-loop.md,
// "Split processes"): navigation, the libdock law (or the Cortex-M4F firmware with --pil) and the
// low-level controller, in lock-step with `dock-sim --vehicle external` over a real LCM.
//
//   dock-vehicle --lcm-url udpm://239.255.76.67:7667?ttl=0 --method cross-track
//   dock-sim --lcm-url udpm://239.255.76.67:7667?ttl=0 --vehicle external --method cross-track --level 2
//
// Serves one run, then prints one summary line. Exit codes: 0 the plant ended the run (whatever its
// outcome), 2 usage error, 3 the run could not be served (LCM refused the URL, the run asked for
// another law or settings, the link broke or lost messages), 4 no plant came or the plant was lost
// (no SIM_START within --connect-timeout, no tick within --peer-timeout).
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "cli_common.hpp"
#include "sil/plant/vehicle_params.hpp"
#include "sil/run/scenario.hpp"
#include "sil/run/settings.hpp"
#include "sil/vehicle/methods.hpp"
#include "sil/vehicle/vehicle_server.hpp"

namespace {

const char* const kProgram = "dock-vehicle";

struct Line {
    std::string method, lcm_url, pil;
    std::vector<std::string> sets;
    double connect_timeout_s = 60.0;
    int peer_timeout_ms = 2000;
};

void build(CLI::App& app, Line* l) {
    app.option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
    app.add_option("--method", l->method,
                   "the law this vehicle runs: pure-pursuit pgcc cross-track fuzzy touchdown sideslip sliding-path "
                   "(required; the run must ask for the same)")
        ->type_name("NAME");
    app.add_option("--set", l->sets,
                   "set a law parameter, METHOD.PARAM=VALUE (repeatable; the run must ask for the same settings)")
        ->type_name("METHOD.PARAM=VALUE")
        ->allow_extra_args(false)
        ->take_all();
    sil::cli::add_pil_option(app, &l->pil);
    sil::cli::add_wire_options(app, &l->lcm_url, &l->connect_timeout_s, &l->peer_timeout_ms,
                               "the LCM the plant process (dock-sim --vehicle external) is on (required)");
}

sil::VehicleServerConfig config_of(const CLI::App& app, const Line& l) {
    if (l.method.empty()) throw sil::cli::UsageError("--method is required");
    if (l.lcm_url.empty()) throw sil::cli::UsageError("--lcm-url is required");
    sil::VehicleServerConfig c;
    try {
        c.method_id = sil::method_id(l.method);
    } catch (const std::invalid_argument& e) {
        throw sil::cli::UsageError(std::string("--method: ") + e.what());
    }
    c.settings = sil::cli::resolve_sets(l.sets);
    for (const sil::Setting& x : c.settings) {
        if (sil::is_law_table(x.table_id) && x.table_id != c.method_id) {
            throw sil::cli::UsageError("--set " + sil::setting_text(x) + ": not a parameter of --method " + l.method);
        }
    }
    c.settings_text = sil::settings_text(c.settings);
    c.pil = sil::cli::pil_endpoint_of(app, l.pil);
    // The vehicle's controller, tuned on its own model of the vehicle (as run_one tunes it).
    c.control = sil::controller_params_for(sil::sparus2_params(), sil::loop_rates::kControlPeriodS);
    c.connect_timeout_ms = sil::cli::connect_timeout_ms(l.connect_timeout_s);
    c.peer_timeout_ms = l.peer_timeout_ms;
    return c;
}

// The firmware's figures of a PIL run (docs/pil.md), as dock-sim prints them.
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
    CLI::App app("Runs the vehicle computer (navigation, guidance law, low-level control) of one split run, in "
                 "lock-step with dock-sim --vehicle external over LCM, and prints a one-line summary.\n"
                 "Exit status: 0 run served, 2 usage error, 3 run refused or link failed, 4 no plant or plant lost.",
                 kProgram);
    Line l;
    build(app, &l);
    const int parsed = sil::cli::parse(app, argc, argv, kProgram);
    if (parsed >= 0) return parsed;
    sil::VehicleServerConfig config;
    try {
        config = config_of(app, l);
    } catch (const std::invalid_argument& e) {
        return sil::cli::usage_error(kProgram, e.what());
    }
    sil::VehicleServerResult r;
    try {
        r = sil::serve_vehicle_run(l.lcm_url, config);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "dock-vehicle: %s\n", e.what());
        return 3;
    }
    const std::string method = sil::method_name(config.method_id);
    if (r.end == sil::VehicleServerEnd::Finished) {
        std::printf("method=%s level=%d current=%.3f,%.3f current_index=%d trial=%d guidance=%s ticks=%lld "
                    "sim_time=%.2f s outcome=%s sent=%lld received=%lld messages\n",
                    method.c_str(), r.level, r.current_x_mps, r.current_y_mps, r.current_index, r.trial,
                    sil::guidance_kind(config.pil).c_str(), static_cast<long long>(r.ticks),
                    static_cast<double>(r.last_utime) * 1e-6, r.outcome_name.c_str(),
                    static_cast<long long>(r.messages_sent), static_cast<long long>(r.messages_received));
        if (!r.guidance_fault.empty()) {
            std::printf("%s: %s\n", r.guidance_fault_is_link ? "link_fault" : "guidance_fault",
                        r.guidance_fault.c_str());
        }
        if (config.pil.report) print_pil(*config.pil.report);
        return 0;
    }
    if (config.pil.report && config.pil.report->steps > 0) print_pil(*config.pil.report);
    const bool lost = r.end == sil::VehicleServerEnd::NoPlant || r.end == sil::VehicleServerEnd::PlantLost;
    std::fprintf(stderr, "dock-vehicle: %s%s (%lld ticks served)\n",
                 r.end == sil::VehicleServerEnd::Refused ? "refused the run: " : "", r.text.c_str(),
                 static_cast<long long>(r.ticks));
    return lost ? 4 : 3;
}
