// The dock-sweep command line: see sil/apps/sweep_cli.hpp and docs/sweep.md.
#include "sweep_cli.hpp"

#include <csignal>
#include <cstdio>
#include <iostream>
#include <memory>
#include <thread>
#include <unistd.h>

#include "cli_common.hpp"
#include "sil/base/angle.hpp"
#include "sil/base/text.hpp"
#include "sil/run/outcome.hpp"
#include "sil/vehicle/methods.hpp"

namespace sil {

namespace {

const char* const kProgram = "dock-sweep";

const char* const kDescription =
    "Runs (or resumes) a Monte Carlo sweep of SIL docking runs. Results: DIR/manifest.json (the\n"
    "request) and DIR/results.lcmlog (one RUN_RESULT event per finished run). Re-running the same\n"
    "command resumes: finished runs are skipped. See docs/sweep.md.\n"
    "Exit: 0 all runs finished; 1 a run failed or the sweep was interrupted; 2 usage error;\n"
    "3 results directory refused (nothing changed) or I/O error.";

std::atomic<bool> g_stop{false};

extern "C" void on_stop_signal(int sig) {
    g_stop.store(true);
    std::signal(sig, SIG_DFL);  // a second signal ends the process at once
}

struct Line {
    std::string out, levels, methods, grid, grid_u, grid_v, start, station_estimate = "fixes";
    int trials = 0;
    unsigned jobs = 0;
    long long throttle_ms = 0;
    bool full = false, log_failures = false, force_new = false, quiet = false;
    std::vector<std::string> log_runs, sets;
    std::string pil, supervisor;
    std::string kind, start_distance, start_distances, start_offsets, start_headings;  // the region studies
};

void build(CLI::App& app, Line* l) {
    app.option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);  // a repeated option: the last wins
    cli::add_version_flag(app, kProgram);
    app.add_option("--out", l->out, "results directory (created when missing)")->required()->type_name("DIR");
    auto* full = app.add_flag("--full", l->full,
                              "the survey's protocol: levels 1,2,3, all " + std::to_string(method_count()) +
                                  " methods, 9x9 grid -0.4..0.4 step 0.1 m/s, 50 trials, start -300,0,0 (" +
                                  std::to_string(protocol_request().run_count()) + " runs)");
    std::vector<CLI::Option*> request;
    request.push_back(app.add_option("--trials", l->trials,
                                     "trials per (level, method, current); a region study: per start state (default 1)")
                          ->check(CLI::Range(1, 2147483647)));
    request.push_back(
        app.add_option("--levels", l->levels, "benchmark levels, e.g. 1,2,3 (default 1,2,3)")->type_name("LIST"));
    request.push_back(app.add_option("--methods", l->methods,
                                     "method names, e.g. pure-pursuit,pgcc, or 'all' (default): " + method_names())
                          ->type_name("LIST|all"));
    request.push_back(app.add_option("--grid,--currents", l->grid,
                                     "both axes of the current grid: LO:HI:STEP, a list a,b,c, or 'protocol' "
                                     "(default -0.4:0.4:0.1) [m/s]")
                          ->type_name("SPEC"));
    request.push_back(app.add_option("--grid-u", l->grid_u, "the u_c axis only")->type_name("SPEC"));
    request.push_back(app.add_option("--grid-v", l->grid_v, "the v_c axis only")->type_name("SPEC"));
    request.push_back(
        app.add_option("--start", l->start, "start pose in {D}: x [m], y [m], heading [deg] (default -300,0,0)")
            ->type_name("X,Y,HDG"));
    request.push_back(app.add_option("--kind", l->kind,
                                     "protocol (default), entrance-region (method hold, no law, from a start "
                                     "--start-distance before the mouth) or region-of-attraction (the laws from "
                                     "a grid of start states): docs/regions.md")
                          ->type_name("KIND"));
    request.push_back(app.add_option("--start-distance", l->start_distance,
                                     "entrance-region: the nose's distance in front of the mouth plane "
                                     "(x = -0.7 m) [m] (default 3)")
                          ->type_name("M"));
    request.push_back(app.add_option("--start-distances", l->start_distances,
                                     "region-of-attraction: {B}'s distance behind the station centre, x = -d, "
                                     "LO:HI:STEP or a list [m] (default 20:60:10)")
                          ->type_name("SPEC"));
    request.push_back(app.add_option("--start-offsets", l->start_offsets,
                                     "region kinds: lateral offset y, LO:HI:STEP or a list [m] (the nose's in "
                                     "entrance-region; default -1:1:0.1, region-of-attraction -10:10:2.5)")
                          ->type_name("SPEC"));
    request.push_back(app.add_option("--start-headings", l->start_headings,
                                     "region kinds: start heading, LO:HI:STEP or a list [deg] (default -30:30:3, "
                                     "region-of-attraction -45:45:15)")
                          ->type_name("SPEC"));
    cli::add_law_options(app, &l->sets, &l->station_estimate);
    request.push_back(app.get_option("--set"));
    request.push_back(app.get_option("--station-estimate"));
    for (CLI::Option* o : request)
        full->excludes(o);
    cli::add_supervisor_option(app, &l->supervisor);
    app.add_option("--jobs,-j", l->jobs, "worker threads (default: the machine's cores)")->check(CLI::Range(1, 1024));
    app.add_flag("--log-failures", l->log_failures,
                 "write a full event log DIR/runs/<run>.lcmlog of every run that does not dock (the run is repeated "
                 "with the log)");
    app.add_option("--log-run", l->log_runs,
                   "write a full event log of run level:method:current_index:trial (repeatable)")
        ->type_name("KEY")
        ->allow_extra_args(false)
        ->take_all();
    app.add_flag("--force-new", l->force_new,
                 "move an existing manifest.json / results.lcmlog to fresh names (*.old-<n>) and start over");
    app.add_flag("--quiet", l->quiet, "no progress line (the summary is still printed)");
    app.add_option("--throttle-ms", l->throttle_ms, "(testing) sleep N ms before each run")
        ->check(CLI::Range(0, 600000));
    cli::add_pil_option(app, &l->pil);
}

// Attempts of a PIL run whose link or emulator fails (a QEMU held up by the machine's load, a
// frame lost): the run is done again; after the last, its link_fault result is written and the
// sweep stops (the engine), the same command running it again.
constexpr int kPilAttempts = 3;

// PIL (docs/pil.md): every run's law on the firmware, one QEMU per run, each with its own report;
// a run that ends in a fault of the law or of the link is named on stderr.
RunFunction pil_run(const RunFunction& run, const PilEndpoint& pil) {
    return [run, pil](const RunSpec& spec) {
        for (int attempt = 1;; ++attempt) {
            RunSpec s = spec;
            s.pil = pil;
            s.pil.report = std::make_shared<PilReport>();
            const dock::run_result_t r = run(s);
            const bool link = r.outcome == static_cast<int8_t>(Outcome::LinkFault);
            if (!s.pil.report->fault.empty()) {
                std::fprintf(stderr, "%s: run %d:%s:%d:%d: %s: %s%s\n", kProgram, spec.level, r.method.c_str(),
                             spec.current_index, spec.trial,
                             link ? ("PIL link failure (attempt " + std::to_string(attempt) + " of " +
                                     std::to_string(kPilAttempts) + ")")
                                        .c_str()
                                  : "guidance fault",
                             s.pil.report->fault.c_str(), link && attempt < kPilAttempts ? "; running it again" : "");
            }
            if (!link || attempt == kPilAttempts) return r;
        }
    };
}

// Options given with an empty value (--levels ""): refused by name, not read as the default.
void refuse_empty_values(const CLI::App& app, const Line& l) {
    const std::pair<const char*, const std::string*> values[] = {{"--levels", &l.levels},
                                                                 {"--methods", &l.methods},
                                                                 {"--grid", &l.grid},
                                                                 {"--grid-u", &l.grid_u},
                                                                 {"--grid-v", &l.grid_v},
                                                                 {"--start", &l.start},
                                                                 {"--out", &l.out},
                                                                 {"--kind", &l.kind},
                                                                 {"--start-distance", &l.start_distance},
                                                                 {"--start-distances", &l.start_distances},
                                                                 {"--start-offsets", &l.start_offsets},
                                                                 {"--start-headings", &l.start_headings}};
    for (const auto& [name, value] : values) {
        if (app.count(name) > 0 && trim(*value).empty()) {
            throw cli::UsageError(std::string(name) + ": an empty value (leave the option out for its default)");
        }
    }
}

// The region kinds (docs/regions.md): the kind, its start axes (defaults: set_region_defaults),
// one trial per start state, the current (0, 0) and for entrance-region the method hold, unless
// the line says otherwise; the protocol's start options are refused with a region kind and the
// start axes without one.
template <class Wrap> void region_of(const Line& l, SweepRequest* r, const Wrap& wrap) {
    const std::string kind = trim(l.kind);
    if (kind.empty() || kind == sweep_kind::kProtocol) {
        for (const auto& [name, value] :
             {std::pair<const char*, const std::string*>{"--start-distance", &l.start_distance},
              {"--start-distances", &l.start_distances},
              {"--start-offsets", &l.start_offsets},
              {"--start-headings", &l.start_headings}}) {
            if (!value->empty()) {
                throw cli::UsageError(std::string(name) +
                                      ": start axes belong to a region study (--kind entrance-region or "
                                      "region-of-attraction)");
            }
        }
        return;
    }
    if (kind != sweep_kind::kEntranceRegion && kind != sweep_kind::kRegionOfAttraction) {
        throw cli::UsageError("--kind: unknown kind '" + printable(kind) +
                              "' (valid: protocol, entrance-region, region-of-attraction)");
    }
    const bool entrance = kind == sweep_kind::kEntranceRegion;
    if (!l.start.empty()) {
        throw cli::UsageError("--start: a region study starts from its grid of start states (--start-distance" +
                              std::string(entrance ? "" : "s") + ", --start-offsets, --start-headings), not one pose");
    }
    if (entrance && !l.start_distances.empty()) {
        throw cli::UsageError("--start-distances: an entrance-region study has one distance (--start-distance M)");
    }
    if (!entrance && !l.start_distance.empty()) {
        throw cli::UsageError("--start-distance: a region-of-attraction study takes a distance axis "
                              "(--start-distances SPEC)");
    }
    if (entrance && !l.supervisor.empty()) {
        throw cli::UsageError("--supervisor: an entrance-region study runs no law for the supervisor to wrap");
    }
    r->kind = kind;
    set_region_defaults(r);
    r->trials = 1;
    r->currents_u_mps = r->currents_v_mps = {0.0};
    if (entrance) r->method_ids = {kHoldMethodId};
    if (!l.start_distance.empty()) {
        wrap("--start-distance", [&] {
            r->start_distances_m = parse_start_axis(l.start_distance, "start distance", 5000.0);
            if (r->start_distances_m.size() != 1) throw std::invalid_argument("one distance [m], e.g. 3");
        });
    }
    if (!l.start_distances.empty()) {
        wrap("--start-distances",
             [&] { r->start_distances_m = parse_start_axis(l.start_distances, "start distances", 5000.0); });
    }
    if (!l.start_offsets.empty()) {
        wrap("--start-offsets",
             [&] { r->start_offsets_m = parse_start_axis(l.start_offsets, "start offsets", 5000.0); });
    }
    if (!l.start_headings.empty()) {
        wrap("--start-headings",
             [&] { r->start_headings_deg = parse_start_axis(l.start_headings, "start headings", 180.0); });
    }
}

// The request of a parsed line; throws std::invalid_argument (a usage error).
SweepRequest request_of(const Line& l) {
    SweepRequest r = protocol_request();
    r.supervisor = l.supervisor;
    r.supervisor_settings = cli::resolve_supervisor_sets(l.sets, l.supervisor);
    if (l.full) return r;
    const auto wrap = [](const std::string& option, auto&& f) {
        try {
            f();
        } catch (const cli::UsageError&) {
            throw;
        } catch (const std::invalid_argument& e) {
            throw cli::UsageError(option + ": " + e.what());
        }
    };
    region_of(l, &r, wrap);
    if (l.trials == 0 && !r.is_region())
        throw cli::UsageError("say how many trials (--trials N) or ask for the survey's protocol (--full)");
    if (l.trials != 0) r.trials = l.trials;
    if (!l.levels.empty()) {
        r.levels.clear();
        for (const std::string& s : split(l.levels, ',')) {
            long long v = 0;
            if (!parse_int(s, 1, 3, &v)) throw cli::UsageError("--levels: '" + s + "' is not 1, 2 or 3");
            r.levels.push_back(static_cast<int>(v));
        }
    }
    if (!l.methods.empty() && trim(l.methods) == "all" && r.kind == sweep_kind::kEntranceRegion) {
        throw cli::UsageError("--methods: an entrance-region study runs method hold only (no law)");
    }
    if (!l.methods.empty() && trim(l.methods) != "all") {
        r.method_ids.clear();
        wrap("--methods", [&] {
            for (const std::string& s : split(l.methods, ','))
                r.method_ids.push_back(method_id(s));
        });
    }
    if (!l.grid.empty()) wrap("--grid", [&] { r.currents_u_mps = r.currents_v_mps = parse_current_axis(l.grid); });
    if (!l.grid_u.empty()) wrap("--grid-u", [&] { r.currents_u_mps = parse_current_axis(l.grid_u); });
    if (!l.grid_v.empty()) wrap("--grid-v", [&] { r.currents_v_mps = parse_current_axis(l.grid_v); });
    if (!l.start.empty()) {
        const std::vector<double> p = cli::parse_numbers("--start", l.start, 3);
        if (std::fabs(p[2]) > 180.0) throw cli::UsageError("--start: heading must be within +-180 deg");
        r.start_x_m = p[0];
        r.start_y_m = p[1];
        r.start_heading_rad = p[2] * kPi / 180.0;
    }
    r.law_settings = cli::resolve_sets(l.sets);
    r.station_estimate = l.station_estimate;
    return r;
}

// The checked line of parsed options (`pil`: --pil was given); throws std::invalid_argument (a
// usage error).
SweepLine line_of(const Line& l, bool pil) {
    SweepLine s;
    s.request = request_of(l);
    s.request.guidance = pil ? "pil" : "host";
    validate_request(s.request);
    for (const std::string& k : l.log_runs) {
        try {
            s.log_runs.push_back(parse_run_key(k));
        } catch (const std::invalid_argument& e) {
            throw cli::UsageError(std::string("--log-run: ") + e.what());
        }
    }
    if (l.out.empty()) throw cli::UsageError("--out: empty directory name");
    s.out_dir = l.out;
    s.jobs = l.jobs;
    s.force_new = l.force_new;
    s.log_failures = l.log_failures;
    s.quiet = l.quiet;
    s.throttle_ms = l.throttle_ms;
    return s;
}

void print_summary(const SweepSummary& s, unsigned jobs) {
    std::string outcomes;
    for (const auto& [code, count] : s.outcomes) {
        outcomes += (outcomes.empty() ? "" : ", ") + outcome_code_name(code) + " " + std::to_string(count);
    }
    char line[400];
    std::snprintf(
        line, sizeof line,
        "dock-sweep: %zu/%zu runs finished (%zu resumed, %zu run now) in %.1f s wall, %.2f runs/s, %u threads",
        s.resumed + s.executed, s.total, s.resumed, s.executed, s.wall_time_s, s.runs_per_s, jobs);
    std::cerr << line << (outcomes.empty() ? "" : "; " + outcomes)
              << (s.logs_written > 0 ? "; " + std::to_string(s.logs_written) + " event logs of finished runs written"
                                     : "")
              << "\n";
}

}  // namespace

SweepLine parse_sweep_line(const std::vector<std::string>& args) {
    CLI::App app(kDescription, kProgram);
    Line l;
    build(app, &l);
    std::vector<std::string> reversed(args.rbegin(), args.rend());  // CLI11 takes the list from its end
    try {
        app.parse(reversed);
    } catch (const CLI::CallForHelp&) {
        throw cli::UsageError("--help: not a sweep option here (the help text is separate)");
    } catch (const CLI::CallForVersion&) {
        throw cli::UsageError("--version: not a sweep option here (dock-sweep --version prints it)");
    } catch (const CLI::ParseError& e) {
        throw cli::UsageError(e.what());
    }
    if (app.count("--pil") > 0) {
        throw cli::UsageError("--pil: the laws on the firmware run one QEMU per run on this machine: use dock-sweep "
                              "--pil for such a sweep");
    }
    refuse_empty_values(app, l);
    try {
        return line_of(l, false);
    } catch (const cli::UsageError&) {
        throw;
    } catch (const std::invalid_argument& e) {  // a request the checks refuse
        throw cli::UsageError(e.what());
    }
}

std::string sweep_help() {
    CLI::App app(kDescription, kProgram);
    Line l;
    build(app, &l);
    return app.help();
}

int sweep_main(int argc, char** argv, const RunFunction& run_function, std::function<void()> thread_init,
               std::function<void()> thread_cleanup) {
    CLI::App app(kDescription, kProgram);
    Line l;
    build(app, &l);
    const int parsed = cli::parse(app, argc, argv, kProgram);
    if (parsed >= 0) return parsed;
    SweepLine line;
    PilEndpoint pil;
    try {
        refuse_empty_values(app, l);
        pil = cli::pil_endpoint_of(app, l.pil);
        line = line_of(l, pil.enabled());
        if (pil.enabled()) line.request.pil_firmware_sha256 = cli::firmware_identity(pil);
    } catch (const std::invalid_argument& e) {
        return cli::usage_error(kProgram, e.what());
    }
    const SweepRequest& request = line.request;
    SweepOptions options;
    options.log_runs = line.log_runs;
    options.out_dir = line.out_dir;
    options.jobs = line.jobs;
    options.force_new = line.force_new;
    options.log_failures = line.log_failures;
    options.log = &std::cerr;
    options.progress_line = !line.quiet;
    options.progress_tty = ::isatty(STDERR_FILENO) == 1;
    options.thread_init = std::move(thread_init);
    options.thread_cleanup = std::move(thread_cleanup);
    options.stop = &g_stop;
    RunFunction run = pil.enabled() ? pil_run(run_function, pil) : run_function;
    if (line.throttle_ms > 0) {
        const long long ms = line.throttle_ms;
        run = [inner = run, ms](const RunSpec& spec) {
            std::this_thread::sleep_for(std::chrono::milliseconds(ms));
            return inner(spec);
        };
    }
    g_stop.store(false);
    std::signal(SIGINT, on_stop_signal);
    std::signal(SIGTERM, on_stop_signal);
    SweepSummary s;
    try {
        s = run_sweep(request, options, run);
    } catch (const std::invalid_argument& e) {
        std::cerr << kProgram << ": " << e.what() << "\n";
        return cli::kUsageExit;
    } catch (const std::exception& e) {
        std::cerr << kProgram << ": " << e.what() << "\n";
        return 3;
    }
    std::signal(SIGINT, SIG_DFL);
    std::signal(SIGTERM, SIG_DFL);
    print_summary(s, options.jobs != 0 ? options.jobs : std::max(1u, std::thread::hardware_concurrency()));
    if (!s.error.empty()) {
        std::cerr << kProgram << ": stopped on an error: " << s.error << "\n";
        return 1;
    }
    if (s.remaining > 0) {
        std::cerr << kProgram << ": " << s.remaining << " runs not done" << (s.stopped ? " (interrupted)" : "")
                  << "; run the same command again to resume\n";
        return 1;
    }
    return 0;
}

}  // namespace sil
