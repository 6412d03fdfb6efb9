/* Check suite of the sideslip docking law's final manoeuvre (sideslip.h, survey eqs. 17-21): change
 * point 3, the printed and the endpoints blends, and the law in closed loop. Golden values derived by
 * hand from the default parameters (arithmetic in the comments). The phases before it:
 * test_sideslip.c. */
#include <check.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core_test_util.h"
#include "law_test_util.h"
#include "libdock/dock_common.h"
#include "libdock/sideslip.h"
#include "sideslip_test_util.h"

/* ---- final manoeuvre --------------------------------------------------------------------- */

/* The endpoints blend (final_blend = endpoints). */
START_TEST(final_end_points_and_midpoint)
{
    dock_sideslip_params_t p;
    dock_sideslip_state_t s;
    dock_input_t in = mk(-200.0f, 2.0f);
    dock_output_t out;
    init_options(&s, &p);
    ck_assert_int_eq(dock_sideslip_step(&s, &p, &in, &out), DOCK_OK); /* psi_d = -0.3608 */
    /* change point 3 at d = 20 <= 20: beta_0 = -0.3608, psi_d = beta_0 (w1 = w2 = w3 = 1) */
    in = mk(-20.0f, -3.0f);
    ck_assert_int_eq(dock_sideslip_step(&s, &p, &in, &out), DOCK_OK);
    ck_assert_int_eq(out.mode, DOCK_MODE_SS_FINAL);
    ck_assert_uint_eq(out.flags & DOCK_FLAG_MODE_CHANGED, DOCK_FLAG_MODE_CHANGED);
    ck_assert_float_eq_tol(out.heading_ref_rad, -0.3608f, 1e-6f);
    ck_assert_float_eq(out.surge_ref_mps, 1.0f);
    /* half way, (-10, -1.5): e_x = 10, e_y = 1.5, rho = rho0/2, so w1 = w2 = w3 = 0.5;
     * chi_s = atan2(1.5, 10) = 0.148890; alpha = 0.5*0.148890 = 0.074445;
     * gamma = 0.5*(-0.3608) = -0.1804; psi_d = 0.5*0.074445 + 0.5*(-0.1804) = -0.052978 */
    in = mk(-10.0f, -1.5f);
    ck_assert_int_eq(dock_sideslip_step(&s, &p, &in, &out), DOCK_OK);
    ck_assert_float_eq_tol(out.heading_ref_rad, -0.052978f, 1e-5f);
    ck_assert_uint_eq(out.flags & DOCK_FLAG_MODE_CHANGED, 0u);
    /* rho -> 0: psi_d -> psi_D = 0 */
    in = mk(-0.001f, 0.0002f);
    ck_assert_int_eq(dock_sideslip_step(&s, &p, &in, &out), DOCK_OK);
    ck_assert_msg(fabsf(out.heading_ref_rad) < 1e-4f, "psi_d %f near the station", (double)out.heading_ref_rad);
    in = mk(0.0f, 0.0f);
    ck_assert_int_eq(dock_sideslip_step(&s, &p, &in, &out), DOCK_OK);
    ck_assert_float_eq(out.heading_ref_rad, 0.0f);
    ck_assert_uint_eq(out.flags & DOCK_FLAG_PAST_STATION, DOCK_FLAG_PAST_STATION);
    ck_assert_int_eq(out.mode, DOCK_MODE_SS_FINAL); /* the phase does not go back */
}
END_TEST

/* The printed blend (final_blend = printed, the default), eqs. (19)-(21) with the magnitudes of
 * e_y, e_y0 in (17). The first step at (-200, 2): P = 0.18 * 2 = 0.36, I = 2 * 0.1 = 0.2 ->
 * ki I = 0.0008, D = 0 (v_y = 0): beta = -0.3608. Change point 3 at (-20, -3): e_x0 = 20,
 * |e_y0| = 3, rho0 = sqrt(409) = 20.223748, beta_0 = -0.3608; w1 = w2 = w3 = 1:
 * alpha = chi_s, gamma = beta_0, psi_d = beta_0.
 * Half way, (-10, -1.5): w1 = w2 = w3 = 0.5, chi_s = atan2(1.5, 10) = 0.148890;
 * alpha = 0.5 beta_0 + 0.5 chi_s = -0.1804 + 0.074445 = -0.105955; gamma = 0.5 * 0 + 0.5 beta_0 =
 * -0.1804; psi_d = 0.5 alpha + 0.5 gamma = -0.143178.
 * Near the station (-0.001, 0.0002): w1 = 5e-5, w2 = 6.7e-5, w3 = 5.0e-5, so alpha ~ beta_0 and
 * gamma ~ 0: psi_d -> beta_0 (the printed weights end at the crab angle, not at psi_D = 0);
 * at the station itself w1 = w2 = w3 = 0: psi_d = alpha = beta_0 exactly. */
START_TEST(final_printed)
{
    dock_sideslip_params_t p;
    dock_sideslip_state_t s;
    dock_input_t in = mk(-200.0f, 2.0f);
    dock_output_t out;
    init_default(&s, &p);
    ck_assert_int_eq(p.final_blend, DOCK_SIDESLIP_BLEND_PRINTED);
    ck_assert_int_eq(dock_sideslip_step(&s, &p, &in, &out), DOCK_OK);
    ck_assert_float_eq_tol(out.heading_ref_rad, -0.3608f, 1e-6f);
    in = mk(-20.0f, -3.0f);
    ck_assert_int_eq(dock_sideslip_step(&s, &p, &in, &out), DOCK_OK);
    ck_assert_int_eq(out.mode, DOCK_MODE_SS_FINAL);
    ck_assert_float_eq_tol(out.heading_ref_rad, -0.3608f, 1e-6f);
    in = mk(-10.0f, -1.5f);
    ck_assert_int_eq(dock_sideslip_step(&s, &p, &in, &out), DOCK_OK);
    ck_assert_float_eq_tol(out.heading_ref_rad, -0.143178f, 1e-5f);
    in = mk(-0.001f, 0.0002f);
    ck_assert_int_eq(dock_sideslip_step(&s, &p, &in, &out), DOCK_OK);
    ck_assert_float_eq_tol(out.heading_ref_rad, -0.3608f, 1e-4f);
    in = mk(0.0f, 0.0f);
    ck_assert_int_eq(dock_sideslip_step(&s, &p, &in, &out), DOCK_OK);
    ck_assert_float_eq_tol(out.heading_ref_rad, -0.3608f, 1e-6f);
}
END_TEST

/* The sign reading of eq. (17) on the other side of the axis: the mirror of final_printed
 * (first step at (-200, -2): beta = +0.3608; change point 3 at (-20, +3), e_y0 = -3) gives the
 * mirrored +0.143178 half way. Read with signed e_y / max(e_y, e_y0), w2 would be
 * -1.5 / max(-1.5, -3) = 1 instead of 0.5: alpha = chi_s = -0.148890, gamma = 0.5 * 0 + 1 * 0.3608,
 * psi_d = 0.5 * (-0.148890) + 0.5 * 0.3608 = 0.105955 (and w2 outside [0, 1] further on). */
START_TEST(final_printed_sign_reading)
{
    dock_sideslip_params_t p;
    dock_sideslip_state_t s;
    dock_input_t in = mk(-200.0f, -2.0f);
    dock_output_t out;
    init_default(&s, &p);
    ck_assert_int_eq(dock_sideslip_step(&s, &p, &in, &out), DOCK_OK);
    ck_assert_float_eq_tol(out.heading_ref_rad, 0.3608f, 1e-6f);
    in = mk(-20.0f, 3.0f);
    ck_assert_int_eq(dock_sideslip_step(&s, &p, &in, &out), DOCK_OK);
    ck_assert_float_eq_tol(out.heading_ref_rad, 0.3608f, 1e-6f);
    in = mk(-10.0f, 1.5f);
    ck_assert_int_eq(dock_sideslip_step(&s, &p, &in, &out), DOCK_OK);
    ck_assert_float_eq_tol(out.heading_ref_rad, 0.143178f, 1e-5f);
}
END_TEST

/* Continuous in between: along a curved track from the start point to the station the heading
 * reference never jumps (|change| < 0.01 rad between points 1 cm apart). */
START_TEST(final_continuous)
{
    dock_sideslip_params_t p;
    dock_sideslip_state_t s;
    dock_input_t in = mk(-200.0f, 2.0f);
    dock_output_t out;
    float prev;
    int k;
    init_options(&s, &p);
    ck_assert_int_eq(dock_sideslip_step(&s, &p, &in, &out), DOCK_OK);
    prev = out.heading_ref_rad;
    for (k = 0; k <= 2000; ++k) {
        const float t = (float)k / 2000.0f; /* 0 .. 1 */
        const float x = -20.0f * (1.0f - t);
        const float y = -3.0f * (1.0f - t) * (1.0f - t) + 0.5f * t * (1.0f - t);
        in = mk(x, y);
        ck_assert_int_eq(dock_sideslip_step(&s, &p, &in, &out), DOCK_OK);
        ck_assert(isfinite(out.heading_ref_rad));
        ck_assert_msg(fabsf(out.heading_ref_rad - prev) < 0.01f, "jump at t=%f: %f -> %f", (double)t, (double)prev,
                      (double)out.heading_ref_rad);
        prev = out.heading_ref_rad;
    }
    ck_assert_msg(fabsf(prev) < 1e-3f, "end %f", (double)prev);
}
END_TEST

/* Change point 3 is reached from any phase; starting inside 20 m with no previous output gives
 * beta_0 = psi_D = 0. From the slide-out, beta_0 = beta_1. */
START_TEST(final_from_other_phases)
{
    dock_sideslip_params_t p;
    dock_sideslip_state_t s;
    dock_input_t in = mk(-15.0f, 1.0f);
    dock_output_t out;
    init_default(&s, &p);
    ck_assert_int_eq(dock_sideslip_step(&s, &p, &in, &out), DOCK_OK);
    ck_assert_int_eq(out.mode, DOCK_MODE_SS_FINAL);
    ck_assert_float_eq(out.heading_ref_rad, 0.0f);
    to_slide_out(&s, &p);
    in = mk(-19.0f, -2.0f);
    in.current_y_mps = 0.3f;
    ck_assert_int_eq(dock_sideslip_step(&s, &p, &in, &out), DOCK_OK);
    ck_assert_int_eq(out.mode, DOCK_MODE_SS_FINAL);
    ck_assert_float_eq(s.beta0_rad, 0.0f);
    ck_assert_float_eq(out.surge_ref_mps, 1.0f);
}
END_TEST

/* ---- closed loop (law_closed_loop: quick kinematic check; the official one is test_closed_loop.c) */

typedef struct {
    double u_dock, y0, cx, cy;
} cl_case_t;

/* 10 m lateral offset 300 m out; no current and a 0.3 m/s cross current of both signs. */
static const cl_case_t CL[] = {
    {1.0, 10.0, 0.0, 0.0},
    {1.0, -10.0, 0.0, 0.0},
    {0.3, 10.0, 0.0, 0.0},
    {1.0, 10.0, 0.0, 0.3},
    {1.0, 10.0, 0.0, -0.3},
    {1.0, -10.0, 0.0, 0.3},
    {0.3, 10.0, 0.0, 0.3},
    {0.3, 10.0, 0.0, -0.3},
    /* with an along current as well (offset_along_gain) */
    {1.0, 10.0, 0.3, 0.3},
    {1.0, -10.0, -0.3, 0.3},
    {1.0, 10.0, 0.4, -0.4},
    {0.3, 10.0, 0.2, 0.2},
};

/* With our options (planned offset, endpoints blend): the kinematic check of docs/parameters.md. */
START_TEST(closed_loop_mouth)
{
    const cl_case_t *c = &CL[_i];
    double y_e = 99.0;
    dock_law_params_t lp;
    ck_assert_int_eq(dock_law_default_params(DOCK_METHOD_SIDESLIP, 0.1f, &lp), DOCK_OK);
    lp.u.sideslip.offset_mode = DOCK_SIDESLIP_OFFSET_PLANNED;
    lp.u.sideslip.final_blend = DOCK_SIDESLIP_BLEND_ENDPOINTS;
    ck_assert(law_closed_loop_with(&lp, c->u_dock, c->y0, c->cx, c->cy, &y_e, NULL));
    ck_assert_msg(fabs(y_e) <= 0.2, "u %g y0 %g c (%g, %g): y_e = %f", c->u_dock, c->y0, c->cx, c->cy, y_e);
}
END_TEST

/* Currents faster than the docking speed: finite and clamped outputs (checked in law_closed_loop). */
START_TEST(closed_loop_fast_current_finite)
{
    double y_e = 0.0;
    (void)law_closed_loop(DOCK_METHOD_SIDESLIP, 0.3, 10.0, 0.0, 0.57, &y_e, NULL);
    (void)law_closed_loop(DOCK_METHOD_SIDESLIP, 0.3, -10.0, 0.4, -0.4, &y_e, NULL);
    (void)law_closed_loop(DOCK_METHOD_SIDESLIP, 0.3, 10.0, -0.4, 0.4, &y_e, NULL);
}
END_TEST

static Suite *sideslip_suite(void)
{
    Suite *s = suite_create("sideslip");
    TCase *tc;
    tc = tcase_create("final");
    tcase_add_test(tc, final_end_points_and_midpoint);
    tcase_add_test(tc, final_continuous);
    tcase_add_test(tc, final_printed);
    tcase_add_test(tc, final_printed_sign_reading);
    tcase_add_test(tc, final_from_other_phases);
    suite_add_tcase(s, tc);
    tc = tcase_create("closed_loop");
    tcase_set_timeout(tc, 60);
    tcase_add_loop_test(tc, closed_loop_mouth, 0, (int)(sizeof(CL) / sizeof(CL[0])));
    tcase_add_test(tc, closed_loop_fast_current_finite);
    suite_add_tcase(s, tc);
    return s;
}

int main(void)
{
    SRunner *sr = srunner_create(sideslip_suite());
    int failed;
    srunner_run_all(sr, CK_NORMAL);
    failed = srunner_ntests_failed(sr);
    srunner_free(sr);
    return (failed == 0) ? EXIT_SUCCESS : EXIT_FAILURE;
}
