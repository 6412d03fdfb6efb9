// The sweep manifest (DIR/manifest.json): the request of a sweep, written once when the directory
// is new and compared with the request on every resume. Read and written with nlohmann-json; the
// text is checked for size and nesting depth before it is parsed, so no input can exhaust the
// parser. Format "libdock-sweep-manifest", manifest_version 2 (docs/sweep.md, "Files"), defined
// once by formats/sweep_manifest.schema.json (sil/sweep/manifest_schema.hpp), which the tools
// read too.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include "sil/run/run.hpp"
#include "sil/sweep/sweep_request.hpp"

namespace sil {

constexpr int kManifestVersion = 2;                            ///< this layout
constexpr int kResultSchemaVersion = kRunResultSchemaVersion;  ///< run_result_t schema of the results log

/// The software's version (the project's, from CMake), as the manifest's "software_version".
const char* software_version();

/// manifest.json text of a request (deterministic: no clock, so equal requests give equal text).
std::string manifest_json(const SweepRequest& request);

/// Parses a manifest: checks size and nesting depth first (the schema's limits), then the format
/// name and the version (version 1 is refused by name), then the schema (every key, type and
/// range), the schema's x-libdock-rules (names and ids agree, axes ascend, grid_size, run_count),
/// the law settings through libdock's table (exactly as settings_text writes them), and that
/// the request it describes is valid. Throws std::invalid_argument naming the problem.
SweepRequest parse_manifest(const std::string& json_text);

/// Human-readable differences between two requests ("trials: manifest 50, request 2", ...);
/// empty when they describe the same sweep (currents compared within 1e-9 m/s).
std::vector<std::string> request_differences(const SweepRequest& manifest, const SweepRequest& request);

/// The deepest nesting of '[' / '{' outside strings (a linear scan, no recursion).
int json_nesting_depth(const std::string& text);

}  // namespace sil
