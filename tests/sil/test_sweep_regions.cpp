// Check suite of the region studies on the sweep engine (docs/regions.md): the work list of each
// kind (counts, position <-> identity both ways, start poses derived by hand), the manifest's round
// trip and a resume with other axes refused, the requests the checks refuse, and the method hold
// run for real (docks from a start on the axis, misses from 1 m aside).
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <mutex>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "sil/base/angle.hpp"
#include "sil/run/outcome.hpp"
#include "sil/run/run.hpp"
#include "sil/sweep/sweep_engine.hpp"
#include "sil/sweep/sweep_manifest.hpp"
#include "sil/sweep/sweep_request.hpp"
#include "sil/vehicle/methods.hpp"
#include "sweep_fake_run.hpp"
#include "sweep_fixtures.hpp"
#include "throws.hpp"

#include <check.h>  // last: its macros clash with some standard headers when included before them

namespace fs = std::filesystem;
using sil::SweepRequest;

namespace {

using sweep_test::read_file;
using sweep_test::TmpDir;

// Entrance: 1 level, hold, 1 current, 3 offsets x 3 headings at 3 m, `trials` per start state.
SweepRequest entrance_request(int trials) {
    SweepRequest r;
    r.kind = sil::sweep_kind::kEntranceRegion;
    r.levels = {1};
    r.method_ids = {sil::kHoldMethodId};
    r.currents_u_mps = {0.0};
    r.currents_v_mps = {0.0};
    r.trials = trials;
    r.start_distances_m = {3.0};
    r.start_offsets_m = {-0.5, 0.0, 0.5};
    r.start_headings_deg = {-10.0, 0.0, 10.0};
    return r;
}

// Attraction: levels 1, 2 x methods pure-pursuit, cross-track x 2 currents x 2 x 2 x 2 start states.
SweepRequest attraction_request() {
    SweepRequest r;
    r.kind = sil::sweep_kind::kRegionOfAttraction;
    r.levels = {1, 2};
    r.method_ids = {1, 3};
    r.currents_u_mps = {0.0};
    r.currents_v_mps = {0.0, 0.3};
    r.trials = 1;
    r.start_distances_m = {20.0, 40.0};
    r.start_offsets_m = {-5.0, 5.0};
    r.start_headings_deg = {0.0, 45.0};
    return r;
}

sil::SweepOptions quiet(const std::string& dir) {
    sil::SweepOptions o;
    o.out_dir = dir;
    o.jobs = 2;
    return o;
}

bool near(double a, double b, double tol) { return std::fabs(a - b) <= tol; }

}  // namespace

// Counts: levels x methods x currents x start states x trials, and the defaults' run counts.
START_TEST(test_counts) {
    ck_assert_int_eq(entrance_request(1).run_count(), 9);
    ck_assert_int_eq(entrance_request(2).run_count(), 18);
    ck_assert_int_eq(attraction_request().run_count(), 2 * 2 * 2 * 8);
    ck_assert_int_eq(sil::WorkList(attraction_request()).size(), 64);
    SweepRequest d;  // the defaults: 21 offsets x 21 headings; 5 distances x 9 offsets x 7 headings
    d.kind = sil::sweep_kind::kEntranceRegion;
    sil::set_region_defaults(&d);
    ck_assert_int_eq(d.start_state_count(), 441);
    ck_assert(d.start_offsets_m.front() == -1.0 && d.start_offsets_m.back() == 1.0);
    ck_assert(d.start_headings_deg.front() == -30.0 && d.start_headings_deg.back() == 30.0);
    ck_assert(d.start_distances_m == std::vector<double>{3.0});
    d.kind = sil::sweep_kind::kRegionOfAttraction;
    sil::set_region_defaults(&d);
    ck_assert_int_eq(d.start_state_count(), 315);
    SweepRequest p = sil::protocol_request();  // the protocol's count as before (one start state)
    ck_assert_int_eq(p.start_state_count(), 1);
    ck_assert_int_eq(p.run_count(), 81u * 50u * 3u * static_cast<unsigned>(sil::method_count()));
}
END_TEST

// Position n <-> identity both ways over whole lists; every identity once.
START_TEST(test_positions_both_ways) {
    for (const SweepRequest& r : {entrance_request(2), attraction_request()}) {
        const sil::WorkList w(r);
        std::set<sil::RunKey> keys;
        for (std::size_t n = 0; n < w.size(); ++n) {
            const sil::WorkItem item = w.at(n);
            std::size_t back = 0;
            ck_assert(w.position_of(item.key, &back));
            ck_assert_int_eq(back, n);
            ck_assert(keys.insert(item.key).second);
            ck_assert_int_eq(item.key.trial, item.start_trial * static_cast<int>(r.start_state_count()) +
                                                 static_cast<int>(item.start_index));
        }
        sil::RunKey beyond = w.at(0).key;
        beyond.trial = static_cast<int>(r.start_state_count()) * r.trials;  // one past the last
        std::size_t n = 0;
        ck_assert(!w.position_of(beyond, &n));
    }
}
END_TEST

// Start poses derived by hand from the rules of docs/regions.md.
START_TEST(test_poses_by_hand) {
    // Entrance, position 14 of entrance_request(2) (9 start states): k = 14 / 9 = 1, start index
    // 5 = (0 * 3 + 1) * 3 + 2: offset 0, heading +10 deg; trial field 1 * 9 + 5 = 14. The nose at
    // (-0.7 - 3, 0) = (-3.7, 0); {B} 0.8 m behind it: x = -3.7 - 0.8 cos 10 deg = -3.7 - 0.787846
    // = -4.487846, y = 0 - 0.8 sin 10 deg = -0.138919.
    const sil::WorkList e(entrance_request(2));
    sil::WorkItem w = e.at(14);
    ck_assert_int_eq(w.key.trial, 14);
    ck_assert_int_eq(w.start_index, 5);
    ck_assert_int_eq(w.start_trial, 1);
    ck_assert_int_eq(w.key.method_id, 0);
    ck_assert(near(w.start.x_m, -4.487846, 1e-6));
    ck_assert(near(w.start.y_m, -0.138919, 1e-6));
    ck_assert(near(w.start.heading_rad, 0.174533, 1e-6));
    // start index 0: offset -0.5, heading -10 deg: {B} = (-3.7 - 0.787846, -0.5 + 0.138919)
    w = e.at(0);
    ck_assert(near(w.start.x_m, -4.487846, 1e-6) && near(w.start.y_m, -0.361081, 1e-6));
    // Attraction: levels run descending (2, then 1), then methods as asked (1, 3), then the currents,
    // then the start states. Level 1, cross-track, current 1 (0, 0.3), trial 0, start index 6 =
    // (1 * 2 + 1) * 2 + 0: d = 40, y = +5, heading 0: {B} at (-40, 5). Per method 2 currents x 8 =
    // 16, per level 32: n = 1 * 32 + 1 * 16 + 1 * 8 + 6 = 62.
    const sil::WorkList a(attraction_request());
    sil::RunKey k;
    k.level = 1;
    k.method_id = 3;
    k.current_index = 1;
    k.trial = 6;
    std::size_t n = 0;
    ck_assert(a.position_of(k, &n));
    ck_assert_int_eq(n, 62);
    w = a.at(62);
    ck_assert(w.key == k);
    ck_assert(w.start.x_m == -40.0 && w.start.y_m == 5.0 && w.start.heading_rad == 0.0);
    ck_assert(w.current_y_mps == 0.3);
    // position 7: level 2, pure-pursuit, current 0, start index 7 = (1 * 2 + 1) * 2 + 1: (-40, 5, 45 deg)
    w = a.at(7);
    ck_assert_int_eq(w.key.level, 2);
    ck_assert_int_eq(w.key.method_id, 1);
    ck_assert(w.start.x_m == -40.0 && w.start.y_m == 5.0 && near(w.start.heading_rad, sil::kPi / 4.0, 1e-15));
    // the run's spec: that pose, not perturbed
    const sil::RunSpec s = sil::make_run_spec(a.request(), w);
    ck_assert(!s.perturb_start);
    ck_assert(s.start_x_m == -40.0 && s.start_y_m == 5.0);
    const sil::RunSpec p = sil::make_run_spec(sil::protocol_request(), sil::WorkList(sil::protocol_request()).at(0));
    ck_assert(p.perturb_start && p.start_x_m == -300.0);
}
END_TEST

// The manifest: kind and start_grid instead of start, read back as the same request; other axes
// are another request; a protocol manifest has neither key.
START_TEST(test_manifest_round_trip) {
    for (const SweepRequest& r : {entrance_request(2), attraction_request()}) {
        const std::string json = sil::manifest_json(r);
        ck_assert(json.find("\"kind\": \"" + r.kind + "\"") != std::string::npos);
        ck_assert(json.find("\"start_grid\"") != std::string::npos);
        ck_assert(json.find("\"start\":") == std::string::npos);
        const SweepRequest back = sil::parse_manifest(json);
        ck_assert(sil::request_differences(back, r).empty());
        ck_assert(back.kind == r.kind && back.start_offsets_m == r.start_offsets_m &&
                  back.start_headings_deg == r.start_headings_deg && back.start_distances_m == r.start_distances_m);
        ck_assert_int_eq(back.run_count(), r.run_count());
    }
    const std::string proto = sil::manifest_json(sil::protocol_request());
    ck_assert(proto.find("\"kind\"") == std::string::npos && proto.find("start_grid") == std::string::npos);
    SweepRequest other = entrance_request(2);
    other.start_offsets_m = {-0.5, 0.5};
    const std::vector<std::string> d = sil::request_differences(entrance_request(2), other);
    ck_assert_int_eq(d.size(), 1);
    ck_assert_str_eq(d[0].c_str(), "start offsets: manifest [-0.5, 0, 0.5], request [-0.5, 0.5]");
    other = entrance_request(2);
    other.kind = sil::sweep_kind::kRegionOfAttraction;
    ck_assert(sil::request_differences(entrance_request(2), other).front().rfind("kind: manifest entrance-region", 0) ==
              0);
    // a manifest whose start_states is not its axes' product, or whose trial rule is another
    std::string m = sil::manifest_json(entrance_request(2));
    m.replace(m.find("\"start_states\": 9"), 17, "\"start_states\": 8");
    ck_assert(sil_test::throws<std::invalid_argument>([&] { (void)sil::parse_manifest(m); }));
    m = sil::manifest_json(entrance_request(2));
    m.replace(m.find("trial = k"), 9, "trial = j");
    ck_assert(sil_test::throws<std::invalid_argument>([&] { (void)sil::parse_manifest(m); }));
}
END_TEST

// A finished region sweep resumed with other axes is refused, its log untouched; with the same
// request nothing runs again; the runs got their start states.
START_TEST(test_resume_with_other_axes_refused) {
    TmpDir tmp;
    std::vector<sil::RunSpec> specs;
    std::mutex m;
    const sil::RunFunction run = [&](const sil::RunSpec& s) {
        {
            std::lock_guard<std::mutex> lock(m);
            specs.push_back(s);
        }
        return sweep_test::fake_run(s);
    };
    const sil::SweepSummary s = sil::run_sweep(entrance_request(1), quiet(tmp.path), run);
    ck_assert_int_eq(s.executed, 9);
    for (const sil::RunSpec& x : specs) {
        ck_assert(!x.perturb_start);
        ck_assert_int_eq(x.method_id, 0);
        const sil::StartPose p = sil::region_start_pose(entrance_request(1), static_cast<std::size_t>(x.trial));
        ck_assert(x.start_x_m == p.x_m && x.start_y_m == p.y_m && x.start_heading_rad == p.heading_rad);
    }
    const std::string log = read_file(tmp.path + "/results.lcmlog");
    SweepRequest other = entrance_request(1);
    other.start_headings_deg = {-10.0, 10.0};
    bool refused = false;
    try {
        (void)sil::run_sweep(other, quiet(tmp.path), sweep_test::fake_run);
    } catch (const sil::ManifestMismatch& e) {
        refused = std::string(e.what()).find("start headings [deg]: manifest [-10, 0, 10], request [-10, 10]") !=
                  std::string::npos;
    }
    ck_assert(refused);
    ck_assert(read_file(tmp.path + "/results.lcmlog") == log);
    const sil::SweepSummary again = sil::run_sweep(entrance_request(1), quiet(tmp.path), sweep_test::fake_run);
    ck_assert_int_eq(again.executed, 0);
    ck_assert_int_eq(again.resumed, 9);
    ck_assert(read_file(tmp.path + "/results.lcmlog") == log);
}
END_TEST

// What the checks refuse, each with its reason.
START_TEST(test_bad_requests) {
    const struct {
        const char* what;
        void (*edit)(SweepRequest&);
        const char* says;
    } cases[] = {
        {"entrance with a law", [](SweepRequest& r) { r.method_ids = {2}; }, "runs method hold only"},
        {"attraction with hold",
         [](SweepRequest& r) {
             r.kind = sil::sweep_kind::kRegionOfAttraction;
             r.start_distances_m = {20.0};
         },
         "hold runs in an entrance-region study only"},
        {"unknown kind", [](SweepRequest& r) { r.kind = "regions"; }, "unknown kind 'regions'"},
        {"two distances",
         [](SweepRequest& r) {
             r.start_distances_m = {3.0, 4.0};
         },
         "one start distance"},
        {"nose too close", [](SweepRequest& r) { r.start_distances_m = {0.4}; }, "start distance value 0.4"},
        {"empty offsets", [](SweepRequest& r) { r.start_offsets_m.clear(); }, "empty start offsets axis"},
        {"heading 181", [](SweepRequest& r) { r.start_headings_deg = {181.0}; }, "start headings value 181"},
        {"offsets descend",
         [](SweepRequest& r) {
             r.start_offsets_m = {0.5, -0.5};
         },
         "not strictly ascending"},
        {"supervisor", [](SweepRequest& r) { r.supervisor = sil::kGoAroundName; },
         "no law for the go-around supervisor"},
        {"protocol with axes", [](SweepRequest& r) { r.kind = sil::sweep_kind::kProtocol; }, "start axes belong"},
    };
    for (const auto& c : cases) {
        SweepRequest r = entrance_request(1);
        c.edit(r);
        std::string why;
        try {
            sil::validate_request(r);
        } catch (const std::invalid_argument& e) {
            why = e.what();
        }
        ck_assert_msg(why.find(c.says) != std::string::npos, "%s: got '%s'", c.what, why.c_str());
    }
    SweepRequest p = sil::protocol_request();  // hold is not a method of the protocol
    p.method_ids = {sil::kHoldMethodId};
    ck_assert(sil_test::throws<std::invalid_argument>([&] { sil::validate_request(p); }));
    // axes: parse_current_axis's rules
    ck_assert(sil::parse_start_axis("-1:1:0.5", "start offsets", 5000.0) ==
              (std::vector<double>{-1.0, -0.5, 0.0, 0.5, 1.0}));
    ck_assert(sil::parse_start_axis("3,-3", "start headings", 180.0) == (std::vector<double>{-3.0, 3.0}));
    for (const char* bad : {"1:0:0.5", "0:1:0.3", "a,b", "0:1:0", "1,1", "200"}) {
        ck_assert_msg(
            sil_test::throws<std::invalid_argument>([&] { (void)sil::parse_start_axis(bad, "start headings", 180.0); }),
            "axis '%s' accepted", bad);
    }
}
END_TEST

// hold, run for real at Level 1 without current from 3 m before the mouth: heading 0 on the axis
// docks (the nose meets the throat straight on); 1 m aside (the rim's radius is 0.5 m, the hull's
// about 0.1 m) it passes the station without touching it (missed, no contact), and g's crossing is
// recorded at the nose's y = 1 m.
START_TEST(test_hold_runs) {
    SweepRequest r = entrance_request(1);
    r.start_offsets_m = {-1.0, 0.0, 1.0};
    r.start_headings_deg = {0.0};
    const sil::WorkList w(r);
    ck_assert_int_eq(w.size(), 3);
    const dock::run_result_t on_axis = sil::run_one(sil::make_run_spec(r, w.at(1)));
    ck_assert_str_eq(on_axis.method.c_str(), "hold");
    ck_assert_int_eq(on_axis.outcome, static_cast<int>(sil::Outcome::Docked));
    ck_assert(on_axis.start_x_m == -4.5 && on_axis.start_y_m == 0.0);
    ck_assert_int_eq(on_axis.mouth_crossed, 1);
    ck_assert(near(on_axis.mouth_nose_y_m, 0.0, 0.01) && near(on_axis.mouth_heading_rad, 0.0, 0.01));
    for (std::size_t n : {0u, 2u}) {
        const dock::run_result_t aside = sil::run_one(sil::make_run_spec(r, w.at(n)));
        ck_assert_int_eq(aside.outcome, static_cast<int>(sil::Outcome::Missed));
        ck_assert_int_eq(aside.contact_steps, 0);
        ck_assert_int_eq(aside.mouth_crossed, 1);
        ck_assert(near(std::fabs(aside.mouth_nose_y_m), 1.0, 0.02));
    }
    // the same run twice: the same bytes but the wall time (its identity fixes its seed)
    dock::run_result_t a = sil::run_one(sil::make_run_spec(r, w.at(1)));
    dock::run_result_t b = on_axis;
    a.wall_time_s = b.wall_time_s = 0.0;
    std::vector<uint8_t> ba(static_cast<std::size_t>(a.getEncodedSize())), bb(ba.size());
    a.encode(ba.data(), 0, static_cast<int>(ba.size()));
    b.encode(bb.data(), 0, static_cast<int>(bb.size()));
    ck_assert(ba == bb);
}
END_TEST

int main() {
    Suite* s = suite_create("sweep_regions");
    TCase* tc = tcase_create("work_list");
    tcase_add_test(tc, test_counts);
    tcase_add_test(tc, test_positions_both_ways);
    tcase_add_test(tc, test_poses_by_hand);
    suite_add_tcase(s, tc);
    tc = tcase_create("manifest");
    tcase_add_test(tc, test_manifest_round_trip);
    tcase_add_test(tc, test_resume_with_other_axes_refused);
    tcase_add_test(tc, test_bad_requests);
    suite_add_tcase(s, tc);
    tc = tcase_create("hold");
    tcase_set_timeout(tc, 120);
    tcase_add_test(tc, test_hold_runs);
    suite_add_tcase(s, tc);
    SRunner* sr = srunner_create(s);
    srunner_run_all(sr, CK_NORMAL);
    const int failed = srunner_ntests_failed(sr);
    srunner_free(sr);
    return failed == 0 ? 0 : 1;
}
