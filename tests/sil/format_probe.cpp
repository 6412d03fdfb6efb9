// format-probe: dock-sweep's readers of the two formats on a given file, for the agreement test
// (tests/corruption/format_agreement.py), which feeds the same files to the tools' readers.
//   format-probe manifest FILE             {"refused": null} or {"refused": "<reason>"}
//   format-probe results LOG MANIFEST      what sil::scan_results finds with the manifest's work
//                                          list: {"refused": null|"<schema 1 message>",
//                                          "first_event_valid", "torn_only", "first_event_problem",
//                                          "accepted": [[level, method, current, trial], ...],
//                                          "damaged": [[offset, bytes, reason], ...]}
// Exit 0 when it printed a verdict, 2 on a usage error.
#include <cstdio>
#include <fstream>
#include <iostream>
#include <iterator>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "sil/sweep/results_log.hpp"
#include "sil/sweep/sweep_manifest.hpp"

namespace {

std::string read_all(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::runtime_error(path + ": cannot read");
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// The reason without the parser's own wording of a JSON error and without the "manifest: " prefix.
std::string reason_of(const std::string& what) {
    const std::string prefix = "manifest: ";
    return what.rfind(prefix, 0) == 0 ? what.substr(prefix.size()) : what;
}

}  // namespace

int main(int argc, char** argv) {
    const std::string mode = argc > 1 ? argv[1] : "";
    nlohmann::json out;
    try {
        if (mode == "manifest" && argc == 3) {
            try {
                sil::parse_manifest(read_all(argv[2]));
                out["refused"] = nullptr;
            } catch (const std::invalid_argument& e) {
                out["refused"] = reason_of(e.what());
            }
        } else if (mode == "results" && argc == 4) {
            const sil::WorkList work(sil::parse_manifest(read_all(argv[3])));
            out["accepted"] = nlohmann::json::array();
            out["damaged"] = nlohmann::json::array();
            try {
                const sil::ResultsLogScan scan = sil::scan_results_file(
                    argv[2], &work, [&](const dock::run_result_t& r, std::size_t, int64_t, int64_t) {
                        out["accepted"].push_back({r.level, r.method_id, r.current_index, r.trial});
                    });
                out["refused"] = nullptr;
                out["first_event_valid"] = scan.first_event_valid;
                out["torn_only"] = scan.torn_only;
                out["first_event_problem"] = scan.first_event_problem;
                for (const sil::DamagedRange& d : scan.damaged)
                    out["damaged"].push_back({d.offset, d.bytes, d.reason});
            } catch (const std::runtime_error& e) {  // a schema 1 event: the log is refused by name
                out["refused"] = e.what();
            }
        } else {
            std::fprintf(stderr, "usage: format-probe manifest FILE | format-probe results LOG MANIFEST\n");
            return 2;
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "format-probe: %s\n", e.what());
        return 2;
    }
    std::cout << out.dump() << "\n";
    return 0;
}
