// Shared pieces of the command lines: see sil/apps/cli_common.hpp.
#include "cli_common.hpp"

#include <cmath>
#include <iostream>
#include <memory>

#include "sil/base/sha256.hpp"
#include "sil/base/text.hpp"
#include "sil/pil/pil_link.hpp"
#include "sil/run/run_spec_check.hpp"
#include "sil/run/settings.hpp"
#include "sil/sweep/sweep_manifest.hpp"

namespace sil::cli {

int usage_error(const std::string& program, const std::string& message) {
    std::cerr << program << ": " << message << "\n(" << program << " --help lists the options)\n";
    return kUsageExit;
}

int parse(CLI::App& app, int argc, char** argv, const std::string& program) {
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp&) {
        std::cout << app.help();
        return 0;
    } catch (const CLI::CallForVersion& e) {
        std::cout << e.what() << "\n";
        return 0;
    } catch (const CLI::ParseError& e) {
        return usage_error(program, e.what());
    }
    return -1;
}

void add_law_options(CLI::App& app, std::vector<std::string>* sets, std::string* station_estimate) {
    app.add_option("--set", *sets,
                   "set a parameter of a law or of the bench, TABLE.PARAM=VALUE: TABLE a method, or usbl, dvl, "
                   "ahrs, depth, navigation, station (repeatable; a choice parameter takes its name or number; "
                   "dock-sim --list-params TABLE shows the table; docs/parameters.md), or one of the go-around "
                   "supervisor, go-around.PARAM=VALUE (with --supervisor go-around)")
        ->type_name("TABLE.PARAM=VALUE")
        ->allow_extra_args(false)
        ->take_all();
    app.add_option("--station-estimate", *station_estimate,
                   "Levels 2/3: the guidance's station position: each USBL fix held with dead reckoning ('fixes', "
                   "the survey's vehicle), the same behind a chi-square gate ('fixes-gated'), or the navigation "
                   "filter's estimate ('filtered'); docs/sensing.md")
        ->check(CLI::IsMember({"fixes", "fixes-gated", "filtered"}))
        ->capture_default_str();
}

std::vector<Setting> resolve_sets(const std::vector<std::string>& sets) {
    std::vector<Setting> out;
    try {
        for (const std::string& s : sets) {
            if (!is_supervisor_setting(s)) out.push_back(parse_setting(s));
        }
        return normalise_settings(out);
    } catch (const std::invalid_argument& e) {
        throw UsageError(std::string("--set: ") + e.what());
    }
}

void add_supervisor_option(CLI::App& app, std::string* supervisor) {
    app.add_option("--supervisor", *supervisor,
                   "wrap every law in the go-around supervisor: predict the entrance a few metres before the "
                   "mouth, back off and try again when it predicts a miss (docs/go-around.md; its parameters: "
                   "dock-sim --list-params go-around)")
        ->check(CLI::IsMember({std::string(kGoAroundName)}))
        ->type_name("go-around");
}

std::vector<SupervisorSetting> resolve_supervisor_sets(const std::vector<std::string>& sets,
                                                       const std::string& supervisor) {
    std::vector<SupervisorSetting> out;
    try {
        for (const std::string& s : sets) {
            if (is_supervisor_setting(s)) out.push_back(parse_supervisor_setting(s));
        }
        out = normalise_supervisor_settings(out);
    } catch (const std::invalid_argument& e) {
        throw UsageError(std::string("--set: ") + e.what());
    }
    if (!out.empty() && supervisor.empty()) {
        throw UsageError("--set " + supervisor_setting_text(out.front()) + ": needs --supervisor go-around");
    }
    return out;
}

CLI::Validator positive_number() {
    return CLI::Validator(
        [](std::string& text) {
            double v = 0.0;
            return parse_double(text, &v) && v > 0.0 ? std::string() : "'" + text + "' is not a finite number > 0";
        },
        "NUMBER>0");
}

std::vector<double> parse_numbers(const std::string& option, const std::string& text, std::size_t n) {
    const std::vector<std::string> parts = split(text, ',');
    std::vector<double> out;
    for (const std::string& p : parts) {
        double v = 0.0;
        if (!parse_double(p, &v)) throw UsageError(option + ": '" + p + "' is not a finite number");
        out.push_back(v);
    }
    if (out.size() != n) {
        throw UsageError(option + ": expected " + std::to_string(n) + " comma-separated numbers, got '" + text + "'");
    }
    return out;
}

CLI::Option* add_pil_option(CLI::App& app, std::string* firmware) {
    return app
        .add_option("--pil", *firmware,
                    "processor-in-the-loop: the law runs on the Cortex-M4F firmware in QEMU (default FIRMWARE: this "
                    "build's firmware/dock-pil.elf; docs/pil.md)")
        ->expected(0, 1)
        ->type_name("[FIRMWARE]");
}

std::string firmware_identity(const PilEndpoint& endpoint) {
    try {
        return sha256_file_hex(endpoint.firmware_path);
    } catch (const std::exception& e) {
        throw UsageError(std::string("--pil: ") + e.what());
    }
}

void add_version_flag(CLI::App& app, const std::string& program) {
    app.set_version_flag("--version",
                         program + " " + software_version() + " (result schema " +
                             std::to_string(kResultSchemaVersion) + ", manifest version " +
                             std::to_string(kManifestVersion) + ")",
                         "print the version and exit");
}

PilEndpoint pil_endpoint_of(const CLI::App& app, const std::string& firmware) {
    PilEndpoint ep;
    if (app.count("--pil") > 0) {
        ep = default_pil_endpoint();
        if (!firmware.empty()) ep.firmware_path = firmware;
        try {
            check_pil_endpoint(ep);
        } catch (const std::invalid_argument& e) {
            throw UsageError(std::string("--pil: ") + e.what());
        }
        ep.report = std::make_shared<PilReport>();
    }
    return ep;
}

void add_wire_options(CLI::App& app, std::string* url, double* connect_s, int* peer_ms, const std::string& url_help) {
    app.add_option("--lcm-url", *url, url_help)->type_name("URL");
    app.add_option("--connect-timeout", *connect_s, "split run: how long to wait for the other process, s")
        ->type_name("S")
        ->check(positive_number())
        ->capture_default_str();
    app.add_option("--peer-timeout", *peer_ms,
                   "split run: how long to wait for each message of the other process before the run ends, ms")
        ->type_name("MS")
        ->check(CLI::Range(1, run_caps::kMaxWireTimeoutMs))
        ->capture_default_str();
}

int connect_timeout_ms(double seconds) {
    const double ms = std::ceil(seconds * 1000.0);
    if (!(ms >= 1.0 && ms <= static_cast<double>(run_caps::kMaxWireTimeoutMs))) {
        throw UsageError("--connect-timeout: must be 0.001..600 s");
    }
    return static_cast<int>(ms);
}

}  // namespace sil::cli
