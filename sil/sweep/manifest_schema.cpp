// The manifest schema with valijson: see sil/sweep/manifest_schema.hpp.
#include "sil/sweep/manifest_schema.hpp"

#include <algorithm>
#include <memory>
#include <stdexcept>
#include <vector>

#include <libdock_formats/sweep_manifest_schema.hpp>
#include <nlohmann/json.hpp>
#include <valijson/adapters/nlohmann_json_adapter.hpp>
#include <valijson/schema.hpp>
#include <valijson/schema_parser.hpp>
#include <valijson/validator.hpp>

namespace sil {

namespace {

using json = nlohmann::json;

// One rule of the walk: a (sub)schema and the message when a value breaks it.
struct Rule {
    std::string key;  // the property ("" for a rule on the whole manifest)
    std::string message;
    std::unique_ptr<valijson::Schema> schema;
};

std::unique_ptr<valijson::Schema> compile(const json& node) {
    auto schema = std::make_unique<valijson::Schema>();
    valijson::SchemaParser parser(valijson::SchemaParser::kDraft7);
    const valijson::adapters::NlohmannJsonAdapter adapter(node);
    parser.populateSchema(adapter, *schema);
    return schema;
}

struct Compiled {
    json doc;
    std::vector<std::string> required;
    std::vector<Rule> properties;  // in the schema's order
    std::vector<Rule> all_of;
    std::unique_ptr<valijson::Schema> whole;
    std::size_t max_bytes = 0;
    int max_depth = 0;
};

Compiled load() {
    Compiled c;
    try {
        c.doc = json::parse(libdock_formats::kSweepManifestSchema);
        c.required = c.doc.at("required").get<std::vector<std::string>>();
        // nlohmann::json keeps object members sorted: take the schema's property order from the
        // text itself (an ordered parse), as the tools take it from theirs.
        const nlohmann::ordered_json ordered = nlohmann::ordered_json::parse(libdock_formats::kSweepManifestSchema);
        for (const auto& [key, sub] : ordered.at("properties").items()) {
            const json& node = c.doc.at("properties").at(key);
            c.properties.push_back(
                Rule{key, "\"" + key + "\" is not " + sub.at("description").get<std::string>(), compile(node)});
        }
        for (const json& rule : c.doc.at("allOf"))
            c.all_of.push_back(Rule{"", rule.at("description").get<std::string>(), compile(rule)});
        c.whole = compile(c.doc);
        c.max_bytes = c.doc.at("x-libdock-limits").at("max_bytes").get<std::size_t>();
        c.max_depth = c.doc.at("x-libdock-limits").at("max_depth").get<int>();
    } catch (const std::exception& e) {
        throw std::logic_error(std::string("formats/sweep_manifest.schema.json cannot be used: ") + e.what());
    }
    return c;
}

const Compiled& compiled() {
    static const Compiled c = load();
    return c;
}

bool conforms(const valijson::Schema& schema, const json& value) {
    valijson::Validator validator;  // strong types: "2" is no integer, 2.0 is no integer
    const valijson::adapters::NlohmannJsonAdapter adapter(value);
    return validator.validate(schema, adapter, nullptr);
}

}  // namespace

std::size_t manifest_max_bytes() { return compiled().max_bytes; }

int manifest_max_depth() { return compiled().max_depth; }

std::string manifest_schema_problem(const std::string& text) {
    const Compiled& c = compiled();
    const json doc = json::parse(text);
    if (!doc.is_object()) return "not a JSON object";
    for (const std::string& key : c.required) {
        if (!doc.contains(key)) return "missing \"" + key + "\"";
    }
    for (const auto& [key, value] : doc.items()) {  // sorted by key
        if (!c.doc.at("properties").contains(key)) return "unknown key \"" + key + "\"";
    }
    for (const Rule& r : c.properties) {
        const auto it = doc.find(r.key);
        if (it != doc.end() && !conforms(*r.schema, *it)) return r.message;
    }
    for (const Rule& r : c.all_of) {
        if (!conforms(*r.schema, doc)) return r.message;
    }
    if (!conforms(*c.whole, doc)) return "does not conform to formats/sweep_manifest.schema.json";
    return "";
}

}  // namespace sil
