// Check suite of the sweep's request beyond the protocol's kind (docs/sweep.md): the go-around
// supervisor in a request (manifest keys only when asked for, round trip, differences, the runs'
// specs, resume refused across it). With the engine's fake run function (sweep_fake_run.hpp).
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

#include "sil/sweep/sweep_engine.hpp"
#include "sil/sweep/sweep_manifest.hpp"
#include "sil/sweep/sweep_request.hpp"
#include "sil/vehicle/law_settings.hpp"
#include "sweep_fake_run.hpp"
#include "sweep_fixtures.hpp"
#include "throws.hpp"

#include <check.h>  // last: its macros clash with some standard headers when included before them

namespace fs = std::filesystem;
using sil::SweepRequest;

namespace {

using sweep_test::read_file;
using sweep_test::TmpDir;

// 1 level x 2 methods x 2 currents x 2 trials = 8 runs.
SweepRequest small_request() {
    SweepRequest r;
    r.levels = {1};
    r.method_ids = {1, 3};
    r.currents_u_mps = {0.0};
    r.currents_v_mps = {-0.2, 0.2};
    r.trials = 2;
    r.start_x_m = -40.0;
    return r;
}

sil::SweepOptions quiet(const std::string& dir) {
    sil::SweepOptions o;
    o.out_dir = dir;
    o.jobs = 1;
    return o;
}

}  // namespace

START_TEST(test_supervisor_in_the_manifest) {
    SweepRequest plain = small_request();
    const std::string plain_json = sil::manifest_json(plain);
    ck_assert(plain_json.find("supervisor") == std::string::npos);  // the protocol's layout as before
    SweepRequest r = plain;
    r.supervisor = sil::kGoAroundName;
    r.supervisor_settings =
        sil::normalise_supervisor_settings({sil::parse_supervisor_setting("go-around.max_attempts=2"),
                                            sil::parse_supervisor_setting("go-around.standoff_m=40")});
    const std::string json = sil::manifest_json(r);
    ck_assert(json.find("\"supervisor\": \"go-around\",") != std::string::npos);
    ck_assert(
        json.find(
            "\"supervisor_settings\": [\n    \"go-around.max_attempts=2\",\n    \"go-around.standoff_m=40\"\n  ]") !=
        std::string::npos);
    const SweepRequest back = sil::parse_manifest(json);
    ck_assert(sil::request_differences(back, r).empty());
    ck_assert_str_eq(back.supervisor.c_str(), "go-around");
    ck_assert_int_eq(back.supervisor_settings.size(), 2);
    // another request: with the supervisor or not, other settings
    std::vector<std::string> d = sil::request_differences(back, plain);
    ck_assert_int_eq(d.size(), 1);
    ck_assert_str_eq(d[0].c_str(),
                     "supervisor: manifest go-around (go-around.max_attempts=2;go-around.standoff_m=40), request none");
    SweepRequest other = r;
    other.supervisor_settings.pop_back();
    d = sil::request_differences(r, other);
    ck_assert_int_eq(d.size(), 1);
    // manifests the reader refuses: another supervisor, settings without one, settings out of range
    // or not canonical
    const struct {
        const char* from;
        const char* to;
    } edits[] = {{"\"supervisor\": \"go-around\"", "\"supervisor\": \"loop\""},
                 {"\"supervisor\": \"go-around\",", ""},
                 {"\"go-around.max_attempts=2\"", "\"go-around.max_attempts=12\""},
                 {"\"go-around.max_attempts=2\"", "\"go-around.max_attempts=3\""},  // the default
                 {"\"go-around.max_attempts=2\"", "7"}};
    for (const auto& e : edits) {
        std::string m = json;
        ck_assert(m.find(e.from) != std::string::npos);
        m.replace(m.find(e.from), std::string(e.from).size(), e.to);
        ck_assert_msg(sil_test::throws<std::invalid_argument>([&] { (void)sil::parse_manifest(m); }),
                      "manifest with %s accepted", e.to);
    }
    // a request with settings but no supervisor is refused
    other = plain;
    other.supervisor_settings = r.supervisor_settings;
    ck_assert(sil_test::throws<std::invalid_argument>([&] { sil::validate_request(other); }));
    // the supervisor also runs on the PIL firmware (docs/go-around.md): a supervised "pil" request
    other = r;
    other.guidance = "pil";
    other.pil_firmware_sha256 = std::string(64, 'a');
    sil::validate_request(other);
}
END_TEST

// The runs of a supervised sweep get the supervisor in their spec; a resume without it is another
// sweep (the directory is left as it is).
START_TEST(test_supervisor_reaches_the_runs) {
    TmpDir tmp;
    SweepRequest r = small_request();
    r.supervisor = sil::kGoAroundName;
    r.supervisor_settings = {sil::parse_supervisor_setting("go-around.max_attempts=2")};
    int seen = 0;
    const sil::RunFunction run = [&seen](const sil::RunSpec& s) {
        ck_assert_str_eq(s.supervisor.c_str(), "go-around");
        ck_assert_int_eq(s.supervisor_settings.size(), 1);
        ++seen;
        return sweep_test::fake_run(s);
    };
    const sil::SweepSummary s = sil::run_sweep(r, quiet(tmp.path), run);
    ck_assert_int_eq(s.executed, 8);
    ck_assert_int_eq(seen, 8);
    const std::string log = read_file(tmp.path + "/results.lcmlog");
    bool refused = false;
    try {
        (void)sil::run_sweep(small_request(), quiet(tmp.path), sweep_test::fake_run);
    } catch (const sil::ManifestMismatch& e) {
        refused = std::string(e.what()).find("supervisor: manifest go-around") != std::string::npos;
    }
    ck_assert(refused);
    ck_assert(read_file(tmp.path + "/results.lcmlog") == log);
}
END_TEST

int main() {
    Suite* s = suite_create("sweep_kinds");
    TCase* tc = tcase_create("supervisor");
    tcase_add_test(tc, test_supervisor_in_the_manifest);
    tcase_add_test(tc, test_supervisor_reaches_the_runs);
    suite_add_tcase(s, tc);
    SRunner* sr = srunner_create(s);
    srunner_run_all(sr, CK_NORMAL);
    const int failed = srunner_ntests_failed(sr);
    srunner_free(sr);
    return failed == 0 ? 0 : 1;
}
