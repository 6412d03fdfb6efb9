// What the two command lines (dock-sim, dock-sweep) share: CLI11 parsing with the project's
// error convention (one line "PROGRAM: message", exit 2), the law-setting options, the
// processor-in-the-loop option and the comma-separated number lists.
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "sil/pil/pil_config.hpp"
#include "sil/run/run_spec.hpp"

namespace sil::cli {

/// Exit code of a usage error (unknown option, malformed or out-of-range value).
constexpr int kUsageExit = 2;

/// A usage error found after CLI11 parsed the line (a value that does not parse, a bad --set).
struct UsageError : std::invalid_argument {
    using std::invalid_argument::invalid_argument;
};

/// Parses argv with app. Returns -1 when the program should go on, else the exit code: 0 after
/// --help (printed to stdout), kUsageExit after a parse error (one line on stderr).
int parse(CLI::App& app, int argc, char** argv, const std::string& program);

/// Adds --set (repeatable) and --station-estimate fixes|filtered.
void add_law_options(CLI::App& app, std::vector<std::string>* sets, std::string* station_estimate);

/// Resolves the --set texts through the settings catalog (sil/run/settings.hpp: the laws' and the
/// bench's tables) and normalises them; the supervisor's (go-around.NAME=VALUE) are left to
/// resolve_supervisor_sets. Throws UsageError naming the option.
std::vector<Setting> resolve_sets(const std::vector<std::string>& sets);

/// Adds --supervisor go-around (docs/go-around.md).
void add_supervisor_option(CLI::App& app, std::string* supervisor);

/// Resolves the --set texts of the go-around supervisor (normalise_supervisor_settings); they need
/// --supervisor go-around. Throws UsageError naming the option.
std::vector<SupervisorSetting> resolve_supervisor_sets(const std::vector<std::string>& sets,
                                                       const std::string& supervisor);

/// Adds --pil [FIRMWARE]: the law runs on the Cortex-M4F firmware in QEMU (docs/pil.md).
CLI::Option* add_pil_option(CLI::App& app, std::string* firmware);

/// The endpoint of a parsed --pil (this build's firmware and QEMU, or the FIRMWARE given), with a
/// report of its own; not enabled when --pil was not given. Throws UsageError for a missing
/// image or QEMU.
PilEndpoint pil_endpoint_of(const CLI::App& app, const std::string& firmware);

/// Adds --lcm-url URL, --connect-timeout S and --peer-timeout MS (docs/sil-loop.md, "Three ways a
/// run's messages travel"); `connect_s` and `peer_ms` keep their values as defaults.
void add_wire_options(CLI::App& app, std::string* url, double* connect_s, int* peer_ms, const std::string& url_help);

/// Milliseconds of a --connect-timeout in seconds (UsageError above run_caps::kMaxWireTimeoutMs).
int connect_timeout_ms(double seconds);

/// The firmware image's identity for a PIL sweep's manifest: its SHA-256 (hex). Throws UsageError.
std::string firmware_identity(const PilEndpoint& endpoint);

/// Adds --version: "PROGRAM VERSION (result schema 3, manifest version 2)" on stdout, exit 0.
void add_version_flag(CLI::App& app, const std::string& program);

/// Parses exactly n comma-separated finite numbers; throws UsageError naming the option.
std::vector<double> parse_numbers(const std::string& option, const std::string& text, std::size_t n);

/// A CLI11 check: a finite number > 0.
CLI::Validator positive_number();

/// Prints "PROGRAM: message" and the help hint on stderr; returns kUsageExit.
int usage_error(const std::string& program, const std::string& message);

}  // namespace sil::cli
