// Check suite of the guidance adapter (sil/vehicle/guidance_adapter.hpp): names and ids,
// configuration errors, the estimate -> dock_input_t -> guidance_ref_t path (a pure-pursuit
// heading worked out by hand), the rejected-input path, and r_max reaching the touchdown law.
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include <dock/guidance_ref_t.hpp>
#include <dock/nav_estimate_t.hpp>

#include "sil/vehicle/guidance_adapter.hpp"
#include "sil/vehicle/methods.hpp"
#include "throws.hpp"

#include <check.h>

namespace {

dock::nav_estimate_t estimate(double x, double y, double heading) {
    dock::nav_estimate_t e{};
    e.utime = 123456789;
    e.level = 1;
    e.x_m = x;
    e.y_m = y;
    e.heading_rad = heading;
    e.vel_x_mps = std::cos(heading);
    e.vel_y_mps = std::sin(heading);
    e.surge_mps = 1.0;
    return e;
}

bool throws_invalid(const sil::GuidanceConfig& c) {
    return sil_test::throws<std::invalid_argument>([&] { sil::GuidanceAdapter g(c); });
}

}  // namespace

START_TEST(test_names) {
    // the stable names and ids (docs/design.md), written out here as the reference
    const char* names[] = {"pure-pursuit", "pgcc",     "cross-track",  "fuzzy",
                           "touchdown",    "sideslip", "sliding-path", "alos-entry"};
    ck_assert_int_eq(sil::method_count(), 8);
    const std::string all = sil::method_names();
    const std::string range = sil::method_id_range();
    ck_assert_str_eq(all.c_str(), "pure-pursuit pgcc cross-track fuzzy touchdown sideslip sliding-path alos-entry");
    ck_assert_str_eq(range.c_str(), "1..8");
    const std::string listed = sil::method_names(",");
    ck_assert_str_eq(listed.c_str(), "pure-pursuit,pgcc,cross-track,fuzzy,touchdown,sideslip,sliding-path,alos-entry");
    for (int id = 1; id <= 8; ++id) {
        const std::string name = sil::method_name(id);
        ck_assert_str_eq(name.c_str(), names[id - 1]);
        ck_assert_int_eq(sil::method_id(names[id - 1]), id);
    }
    bool threw = false;
    try {
        sil::method_id("Cross-Track");  // exact, case-sensitive
    } catch (const std::invalid_argument& e) {
        threw = std::string(e.what()).find("sliding-path") != std::string::npos;  // lists the valid names
    }
    ck_assert(threw);
    threw = false;
    try {
        sil::method_name(sil::method_count() + 1);
    } catch (const std::invalid_argument&) {
        threw = true;
    }
    ck_assert(threw);
}
END_TEST

// hold (docs/regions.md): no law; the configured heading and u_dock every step, mode 0, status 0;
// nothing a law would take (PIL, the supervisor) and no non-finite heading.
START_TEST(test_hold) {
    sil::GuidanceConfig c;
    c.method_id = sil::kHoldMethodId;
    c.dock_speed_mps = 0.3;
    c.hold_heading_rad = -0.25;
    sil::GuidanceAdapter a(c);
    dock::nav_estimate_t nav{};
    for (int k = 0; k < 3; ++k) {
        nav.utime = 100000 * k;
        nav.x_m = -4.0 + 0.1 * k;  // whatever the estimate says, the references do not move
        nav.y_m = 2.0 * k;
        nav.heading_rad = 1.0;
        const dock::guidance_ref_t r = a.step(nav);
        ck_assert_int_eq(r.method, 0);
        ck_assert(r.heading_ref_rad == -0.25);
        ck_assert(r.surge_ref_mps == 0.3);
        ck_assert_int_eq(r.mode, 0);
        ck_assert_int_eq(r.status, 0);
        ck_assert_int_eq(r.utime, nav.utime);
    }
    ck_assert_int_eq(a.attempts(), 1);
    sil::GuidanceConfig b = c;
    b.hold_heading_rad = NAN;
    ck_assert(throws_invalid(b));
    b = c;
    b.go_around = true;
    ck_assert(throws_invalid(b));
    b = c;
    b.pil.firmware_path = "/nonexistent.elf";
    ck_assert(throws_invalid(b));  // refused before any QEMU is started
}
END_TEST

START_TEST(test_bad_config) {
    sil::GuidanceConfig c;
    c.method_id = 3;
    ck_assert(!throws_invalid(c));
    sil::GuidanceConfig b = c;
    b.method_id = -1;
    ck_assert(throws_invalid(b));
    b = c;
    b.method_id = sil::method_count() + 1;
    ck_assert(throws_invalid(b));
    b = c;
    b.dt_s = 0.0;
    ck_assert(throws_invalid(b));
    b = c;
    b.dt_s = 20.0;  // libdock refuses steps above DOCK_MAX_DT_S (10 s)
    ck_assert(throws_invalid(b));
    b = c;
    b.dock_speed_mps = 0.0;
    ck_assert(throws_invalid(b));
    b = c;
    b.yaw_rate_max_radps = NAN;
    ck_assert(throws_invalid(b));
}
END_TEST

// r_max reaches the touchdown law: libdock refuses r_max < 1e-3 rad/s (d_f would be huge) or
// above 10 rad/s for touchdown only; the other laws ignore it.
START_TEST(test_touchdown_gets_r_max) {
    sil::GuidanceConfig c;
    c.yaw_rate_max_radps = 1.0e-4;
    c.method_id = 5;
    ck_assert(throws_invalid(c));
    c.yaw_rate_max_radps = 50.0;
    ck_assert(throws_invalid(c));
    c.method_id = 3;
    ck_assert(!throws_invalid(c));
    c.method_id = 5;
    c.yaw_rate_max_radps = 0.2;
    ck_assert(!throws_invalid(c));
}
END_TEST

// Pure pursuit (survey eqs. 1-3 as read in docs/conventions.md): psi_d = atan2(0 - y, dx) with
// libdock's default look-ahead dx = 5.5 m. At y = 2 m: atan2(-2, 5.5) = -0.348771 rad.
START_TEST(test_pure_pursuit_path) {
    sil::GuidanceConfig c;
    c.method_id = 1;
    c.dock_speed_mps = 0.7;
    sil::GuidanceAdapter g(c);
    const dock::guidance_ref_t r = g.step(estimate(-100.0, 2.0, 0.0));
    ck_assert_int_eq(r.status, 0);
    ck_assert_int_eq(r.method, 1);
    ck_assert_int_eq(r.utime, 123456789);
    ck_assert_double_eq_tol(r.heading_ref_rad, -0.348771, 1e-5);
    ck_assert_double_eq_tol(r.dock_speed_mps, 0.7, 1e-12);
    ck_assert_double_eq_tol(r.surge_ref_mps, 0.7, 1e-6);
    ck_assert_int_eq(r.flags & 1, 0);  // DOCK_FLAG_INPUT_INVALID clear
    // every law steers straight on the axis with no current
    for (int m = 1; m <= sil::method_count(); ++m) {
        sil::GuidanceConfig cm;
        cm.method_id = m;
        sil::GuidanceAdapter gm(cm);
        const dock::guidance_ref_t rm = gm.step(estimate(-200.0, 0.0, 0.0));
        ck_assert_msg(rm.status == 0, "method %d status %d", m, rm.status);
        ck_assert_msg(std::fabs(rm.heading_ref_rad) < 1e-6, "method %d heading %g", m, rm.heading_ref_rad);
        ck_assert_msg(rm.surge_ref_mps > 0.0, "method %d surge %g", m, rm.surge_ref_mps);
        ck_assert_int_eq(rm.method, m);
    }
}
END_TEST

// A non-finite estimate: libdock's status (DOCK_E_INPUT_NONFINITE = -5), its safe output (held
// heading, surge 0) and DOCK_FLAG_INPUT_INVALID reach the reference.
START_TEST(test_rejected_input) {
    sil::GuidanceConfig c;
    c.method_id = 3;
    sil::GuidanceAdapter g(c);
    const dock::guidance_ref_t ok = g.step(estimate(-100.0, 0.0, 0.1));
    ck_assert_int_eq(ok.status, 0);
    dock::nav_estimate_t bad = estimate(-100.0, 0.0, 0.1);
    bad.y_m = NAN;
    const dock::guidance_ref_t r = g.step(bad);
    ck_assert_int_eq(r.status, -5);
    ck_assert_int_eq(r.flags & 1, 1);
    ck_assert_double_eq(r.surge_ref_mps, 0.0);
    ck_assert_double_eq_tol(r.heading_ref_rad, ok.heading_ref_rad, 1e-7);
    ck_assert(std::isfinite(r.heading_ref_rad));
}
END_TEST

int main() {
    Suite* s = suite_create("guidance_adapter");
    TCase* tc = tcase_create("adapter");
    tcase_add_test(tc, test_names);
    tcase_add_test(tc, test_bad_config);
    tcase_add_test(tc, test_hold);
    tcase_add_test(tc, test_touchdown_gets_r_max);
    tcase_add_test(tc, test_pure_pursuit_path);
    tcase_add_test(tc, test_rejected_input);
    suite_add_tcase(s, tc);
    SRunner* sr = srunner_create(s);
    srunner_run_all(sr, CK_NORMAL);
    const int failed = srunner_ntests_failed(sr);
    srunner_free(sr);
    return failed == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
