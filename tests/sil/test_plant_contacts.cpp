// Check suite of the plant's collisions with the funnel (sil/plant/plant.hpp): a rim hit, contacts
// that see the added mass, a straight entry resting in the tube, far steps without collision search.
// Golden values are derived by hand in the comments from docs/parameters.md.
#include <array>
#include <cmath>
#include <cstdlib>

#include "plant_fixtures.hpp"
#include "sil/plant/plant.hpp"

// check.h last: it defines a macro named fail that clashes with std::basic_ios::fail.
#include <check.h>

namespace {

using plant_test::depth_hold;
using plant_test::ground_speed;
using plant_test::hull_clearance;
using plant_test::kDt;
using plant_test::kHullR;
using plant_test::kPi;

// ---------------------------------------------------------------------------------- station

START_TEST(test_rim_hit) {
    // Aimed at the rim: 4 m out, 0.45 m off the axis (hull spans y 0.335..0.565, rim r = 0.50),
    // full thrust. The hull hits the funnel, loses speed, and never overlaps a wall.
    sil::Plant p;
    p.reset(-4.0, 0.45, 0.0, 0.0, 0.0);
    double speed_before = 0.0;
    double first_contact_t = -1.0;
    double min_speed_after = 1e9;
    double worst_clearance = 1e9;
    int contact_steps = 0;
    double peak_force = 0.0;
    for (int i = 0; i < 1000; ++i) {
        p.step(kDt, {1.0, 1.0, depth_hold(p.truth())});
        const sil::PlantTruth& t = p.truth();
        worst_clearance = std::fmin(worst_clearance, hull_clearance(t));
        if (t.contact_count > 0) {
            ++contact_steps;
            peak_force = std::fmax(peak_force, t.contact_force_n);
            if (first_contact_t < 0.0) {
                first_contact_t = t.time_s;
            }
        }
        if (first_contact_t < 0.0) {
            speed_before = ground_speed(t);
        } else if (t.time_s <= first_contact_t + 1.0) {
            min_speed_after = std::fmin(min_speed_after, ground_speed(t));
        }
    }
    ck_assert_double_gt(first_contact_t, 0.0);
    ck_assert_int_gt(contact_steps, 0);
    ck_assert_double_gt(peak_force, 10.0);
    ck_assert_double_gt(speed_before, 1.4);
    ck_assert_double_lt(min_speed_after, 0.7 * speed_before);
    ck_assert_double_ge(worst_clearance, -0.02);  // 2 cm: contact softness plus 48-facet chords
}
END_TEST

// World-frame velocity over ground from the truth (body velocity and roll, pitch, heading).
std::array<double, 3> world_velocity(const sil::PlantTruth& t) {
    const double cr = std::cos(t.rpy_rad[0]), sr = std::sin(t.rpy_rad[0]);
    const double cp = std::cos(t.rpy_rad[1]), sp = std::sin(t.rpy_rad[1]);
    const double cy = std::cos(t.rpy_rad[2]), sy = std::sin(t.rpy_rad[2]);
    const double* v = t.nu_ground.data();
    return {cy * cp * v[0] + (cy * sp * sr - sy * cr) * v[1] + (cy * sp * cr + sy * sr) * v[2],
            sy * cp * v[0] + (sy * sp * sr + cy * cr) * v[1] + (sy * sp * cr - cy * sr) * v[2],
            -sp * v[0] + cp * sr * v[1] + cp * cr * v[2]};
}

START_TEST(test_contact_sees_added_mass) {
    // The contact solver must see M_RB + M_A. A frictionless, non-bouncing flat face (the rim
    // annulus of a station with a 0.30 m wall: x = -0.70, r 0.50..0.80, normal -x) is hit by the
    // nose cap of a hull on heading psi = 60 deg drifting at 0.3 m/s along +x, thrusters off. The
    // impulse J on the hull is along -x: in the body frame J_b = J (-cos psi, sin psi, 0), at the
    // cap's point furthest along +x, r_b = (L/2 - r + r cos psi, -r sin psi, 0) = (0.7425, -0.0996, 0).
    // Momentum balance about the CG, body frame (diagonal mass matrix):
    //   du = -J cos psi / (m + X_udot),  dv = J sin psi / (m + Y_vdot),
    //   dr = (r_b x J_b)_z / (Izz + N_rdot) = (r_x sin psi + r_y cos psi) J / (Izz + N_rdot)
    //      = (0.7425 * 0.8660 - 0.0996 * 0.5) J / (Izz + N_rdot) = 0.5932 J / (Izz + N_rdot).
    // Ratios, independent of J (so of the contact's softness and duration):
    //   dv / du = -tan psi (m + X_udot) / (m + Y_vdot) = -1.7321 * 53.902 / 120.138 = -0.7771
    //   dr / du = -0.5932 (m + X_udot) / ((Izz + N_rdot) cos psi) = -0.5932 * 53.902 / (20.636 * 0.5) = -3.099
    // (with the rigid body alone: -1.732 and -0.5932 * 52 / (6.1 * 0.5) = -10.11). The contact's
    // effect is the difference from a twin plant without collisions (one sub-step per step in both,
    // so they integrate alike away from the contact) after the first step in contact, which holds
    // about 99 % of the impulse (bounce 0); over later steps the twins' damping differs (dr decays).
    const sil::VehicleParams vp = sil::sparus2_params();
    sil::StationParams sp;
    sp.wall_thickness_m = 0.30;
    sp.friction_mu = 0.0;
    sp.bounce = 0.0;
    sil::PlantOptions on;
    on.near_substeps = 1;
    sil::PlantOptions off = on;
    off.collisions = false;
    sil::Plant hit(vp, sp, on);
    sil::Plant free_run(vp, sp, off);
    const double psi = 60.0 * kPi / 180.0;
    const double r = vp.hull_radius_m, h = 0.5 * vp.length_m - r;
    // Cap's +x point 2 cm before the face, at y = 0.65 (mid-annulus), z = 0.
    sil::PlantInitialState st;
    st.pos_m = {-0.72 - r - h * std::cos(psi), 0.65 - h * std::sin(psi), 0.0};
    st.rpy_rad = {0.0, 0.0, psi};
    st.nu_ground = {0.3 * std::cos(psi), -0.3 * std::sin(psi), 0.0, 0.0, 0.0, 0.0};
    hit.reset(st);
    free_run.reset(st);
    int contact_steps = 0;
    std::array<double, 3> impulse{0.0, 0.0, 0.0};
    for (int i = 0; i < 300 && contact_steps < 1; ++i) {
        hit.step(kDt, {0.0, 0.0, 0.0});
        free_run.step(kDt, {0.0, 0.0, 0.0});
        if (hit.truth().contact_count > 0 || contact_steps > 0) {
            ++contact_steps;
            for (int k = 0; k < 3; ++k) {
                impulse[k] += hit.truth().contact_force_d_n[k] * kDt;
            }
        }
    }
    ck_assert_int_eq(contact_steps, 1);
    const std::array<double, 3> va = world_velocity(hit.truth()), vb = world_velocity(free_run.truth());
    // The velocity change in the body frame of the heading at contact (it turns by 0.2 deg here).
    const double dvx = va[0] - vb[0], dvy = va[1] - vb[1];
    const double du = std::cos(psi) * dvx + std::sin(psi) * dvy;
    const double dv = -std::sin(psi) * dvx + std::cos(psi) * dvy;
    const double dr = hit.truth().nu_ground[5] - free_run.truth().nu_ground[5];
    const double mx = vp.mass_kg + vp.added_mass[0], my = vp.mass_kg + vp.added_mass[1];
    const double izz = vp.inertia_kgm2[2] + vp.added_mass[5];
    const double rx = h + r * std::cos(psi), ry = -r * std::sin(psi);
    const double want_vu = -std::tan(psi) * mx / my;
    const double want_ru = -(rx * std::sin(psi) + ry * std::cos(psi)) * mx / (izz * std::cos(psi));
    ck_assert_double_eq_tol(want_vu, -0.7771, 5e-4);
    ck_assert_double_eq_tol(want_ru, -3.099, 2e-3);
    ck_assert_double_eq_tol(dv / du, want_vu, 0.01 * std::fabs(want_vu));
    ck_assert_double_eq_tol(dr / du, want_ru, 0.01 * std::fabs(want_ru));
    ck_assert_double_lt(du, -0.05);  // a real knock (about -0.09 m/s)
    // The reported contact impulse: along the face normal, and it explains du.
    ck_assert_double_lt(impulse[0], 0.0);
    ck_assert_double_le(std::fabs(impulse[1]), 0.01 * std::fabs(impulse[0]));
    ck_assert_double_eq_tol(du, impulse[0] * std::cos(psi) / mx, 0.01 * std::fabs(du));
}
END_TEST

START_TEST(test_straight_entry_rests_in_tube) {
    // Down the axis at 0.6 setpoint for 9 s, then thrusters off (heave too) for 6 s. The hull slides
    // in, stops at the end plate, and rests floating against the tube's top: CG z = -(0.16 - 0.115)
    // = -0.045 m, the contact carrying the 5.5 N of net buoyancy.
    sil::Plant p;
    p.reset(-4.0, 0.0, 0.0, 0.0, 0.0);
    double worst_clearance = 1e9;
    for (int i = 0; i < 1500; ++i) {
        const bool driving = i < 900;
        const double s = driving ? 0.6 : 0.0;
        p.step(kDt, {s, s, driving ? depth_hold(p.truth()) : 0.0});
        worst_clearance = std::fmin(worst_clearance, hull_clearance(p.truth()));
    }
    const sil::PlantTruth& t = p.truth();
    ck_assert_double_ge(worst_clearance, -0.02);
    ck_assert_double_ge(t.pos_m[0], 0.6);  // CG inside the tube (tube x 0..1.6, hull half-length 0.8)
    ck_assert_double_le(t.nose_m[0], 1.62);
    ck_assert_double_le(std::hypot(t.pos_m[1], t.pos_m[2]), 0.16 - kHullR + 0.01);
    ck_assert_double_eq_tol(t.pos_m[2], -0.045, 0.01);
    ck_assert_double_le(ground_speed(t), 0.01);
    ck_assert_int_gt(t.contact_count, 0);
    ck_assert_double_eq_tol(t.contact_force_n, 5.5, 1.0);
    ck_assert(t.near_station);
}
END_TEST

START_TEST(test_far_steps_skip_collision) {
    sil::Plant p;
    p.reset(-50.0, 0.0, 0.0, 0.0, 0.0);
    p.step(kDt, {1.0, 1.0, 0.0});
    ck_assert(!p.truth().near_station);
    ck_assert_int_eq(p.truth().contact_count, 0);
    ck_assert_double_eq(p.truth().contact_force_n, 0.0);
    p.reset(-1.5, 0.0, 0.0, 0.0, 0.0);
    p.step(kDt, {0.0, 0.0, 0.0});
    ck_assert(p.truth().near_station);
}
END_TEST

Suite* plant_suite() {
    Suite* s = suite_create("plant");
    TCase* tc = tcase_create("station");
    tcase_add_test(tc, test_rim_hit);
    tcase_add_test(tc, test_contact_sees_added_mass);
    tcase_add_test(tc, test_straight_entry_rests_in_tube);
    tcase_add_test(tc, test_far_steps_skip_collision);
    suite_add_tcase(s, tc);
    return s;
}

}  // namespace

int main() {
    SRunner* sr = srunner_create(plant_suite());
    srunner_run_all(sr, CK_NORMAL);
    const int failed = srunner_ntests_failed(sr);
    srunner_free(sr);
    return failed == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
