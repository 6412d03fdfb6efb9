// The manifest's one definition, formats/sweep_manifest.schema.json (JSON Schema draft 7, compiled
// in), applied with valijson, the JSON Schema validator for nlohmann-json (Debian libvalijson-dev).
// The tools apply the same file with Python's jsonschema (tools/src/libdock_tools/sweep.py) in the
// same order, so both give the same first reason: required keys, unknown keys (sorted), each
// property in the schema's order (its "description" is the message), each allOf rule (the law
// settings' methods). The size and nesting limits come from the schema's "x-libdock-limits".
#pragma once

#include <cstddef>
#include <string>

namespace sil {

/// The manifest's size limit [bytes] and deepest nesting, from the schema.
std::size_t manifest_max_bytes();
int manifest_max_depth();

/// Checks a manifest's JSON text (already parsed once by the caller: it is valid JSON of at most
/// manifest_max_depth() levels) against the schema. Returns "" when it conforms, else the first
/// rule broken, e.g. "\"trials\" is not an integer 1..2147483647 (trials per level, method and
/// current)", "missing \"start\"", "unknown key \"extra\"".
std::string manifest_schema_problem(const std::string& json_text);

}  // namespace sil
