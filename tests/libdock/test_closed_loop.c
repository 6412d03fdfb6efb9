/**
 * Closed-loop kinematic test of every guidance law through the dispatcher (Check suite
 * "closed_loop"). The vehicle is the kinematic model of kinematic_vehicle.h (first-order heading
 * response, tau 1.0 s, yaw-rate limit 0.3 rad/s, surge over ground as commanded, uniform current),
 * guided at 10 Hz (dt 0.1 s) with each law's default parameters and true (Level 1) inputs.
 *
 * Scenario: start at (-300, 10) m, heading 0, u_dock = 1 m/s, time limit 600 s. The result is
 * where the vehicle's reference point first crosses the funnel mouth plane x_e = -0.70 m
 * (docs/vehicle-and-station-sources.md: mouth plane L = 0.70 m in front of the station centre,
 * mouth radius R = 0.50 m), found by linear interpolation between the two steps that straddle it.
 *
 * Claims checked:
 *  - no current: every law crosses the mouth plane within 0.2 m of the axis;
 *  - cross current of 0.3 m/s (both signs): pure pursuit misses (|y_e| > 0.5 m, outside the
 *    mouth radius) because it has no current compensation; the current-aware laws (pgcc,
 *    cross-track, touchdown, sideslip, sliding-path) enter (|y_e| <= 0.5 m). The fuzzy law does
 *    not use the current by design (libdock/fuzzy.h, survey III-D: it guarantees the docking
 *    speed, not the heading), so its cross-current figure is printed but not bounded; it must
 *    still reach the mouth plane without an error step.
 * Every run also must return DOCK_OK on every step (the inputs are all valid).
 *
 * The vehicle model itself is checked first against hand-computed values.
 */
#include <check.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "kinematic_vehicle.h"
#include "libdock/dock_law.h"

#define CL_DT_S              0.1
#define CL_MAX_STEPS         6000 /* 600 s */
#define CL_START_X_M         (-300.0)
#define CL_START_Y_M         10.0
#define CL_MOUTH_X_M         (-0.70) /* mouth plane x_e */
#define CL_MOUTH_RADIUS_M    0.50    /* mouth inner radius R */
#define CL_NO_CURRENT_TOL_M  0.20    /* |y_e| bound without current */
#define CL_CROSS_CURRENT_MPS 0.3

typedef struct {
    int crossed;      /* 1 when the mouth plane was crossed */
    double y_e_m;     /* y at the crossing */
    double psi_e_rad; /* heading at the crossing */
    double t_s;       /* time of the crossing */
    int n_errors;     /* steps that did not return DOCK_OK */
    int first_error;  /* status of the first such step */
} cl_result_t;

static cl_result_t run_closed_loop(dock_method_t method, double cx, double cy)
{
    cl_result_t res = {0, 0.0, 0.0, 0.0, 0, 0};
    dock_law_params_t params;
    dock_law_state_t state;
    kv_params_t vp = kv_default_params(cx, cy);
    kv_state_t vs;
    int k;
    ck_assert_int_eq(dock_law_default_params(method, (float)CL_DT_S, &params), DOCK_OK);
    ck_assert_int_eq(dock_law_init(&state, &params), DOCK_OK);
    kv_reset(&vs, &vp, CL_START_X_M, CL_START_Y_M, 0.0);
    for (k = 0; (k < CL_MAX_STEPS) && (res.crossed == 0); k++) {
        dock_input_t in = kv_input(&vs, &vp);
        dock_output_t out;
        double x0 = vs.x_m;
        double y0 = vs.y_m;
        double psi0 = vs.psi_rad;
        dock_status_t st = dock_law_step(&state, &params, &in, &out);
        if (st != DOCK_OK) {
            if (res.n_errors == 0) {
                res.first_error = (int)st;
            }
            res.n_errors++;
        }
        ck_assert_msg(isfinite(out.heading_ref_rad) && isfinite(out.surge_ref_mps), "non-finite output at step %d", k);
        kv_step(&vs, &vp, (double)out.heading_ref_rad, (double)out.surge_ref_mps, CL_DT_S);
        if ((x0 < CL_MOUTH_X_M) && (vs.x_m >= CL_MOUTH_X_M)) {
            double f = (CL_MOUTH_X_M - x0) / (vs.x_m - x0);
            res.crossed = 1;
            res.y_e_m = y0 + f * (vs.y_m - y0);
            res.psi_e_rad = kv_wrap(psi0 + f * kv_wrap(vs.psi_rad - psi0));
            res.t_s = ((double)k + f) * CL_DT_S;
        }
    }
    return res;
}

static void print_result(dock_method_t method, double cx, double cy, const cl_result_t *r)
{
    const char *name = "?";
    (void)dock_method_name(method, &name);
    if (r->crossed) {
        printf("closed_loop: %-13s current (%+.1f, %+.1f) m/s: y_e %+.3f m, heading %+6.2f deg, t %.1f s, "
               "%d error step(s)\n",
               name, cx, cy, r->y_e_m, r->psi_e_rad * 180.0 / KV_PI, r->t_s, r->n_errors);
    } else {
        printf("closed_loop: %-13s current (%+.1f, %+.1f) m/s: did not cross the mouth plane in %d s\n", name, cx, cy,
               (int)(CL_MAX_STEPS * CL_DT_S));
    }
    fflush(stdout);
}

/* ---- vehicle model (hand-computed golden values) ---- */

START_TEST(test_vehicle_drift)
{
    /* Heading 0 held, u_dock 1 m/s, current (0.2, 0.3): u_c^B = 0.2, so u_w = 1 - 0.2 = 0.8 and
     * the ground velocity is (0.8 + 0.2, 0 + 0.3) = (1.0, 0.3) m/s. After 100 steps of 0.1 s
     * (10 s): x = -300 + 10 = -290 m, y = 0 + 3 = 3 m. */
    kv_params_t p = kv_default_params(0.2, 0.3);
    kv_state_t s;
    int k;
    kv_reset(&s, &p, -300.0, 0.0, 0.0);
    for (k = 0; k < 100; k++) {
        kv_step(&s, &p, 0.0, 1.0, 0.1);
    }
    ck_assert_double_eq_tol(s.x_m, -290.0, 1e-9);
    ck_assert_double_eq_tol(s.y_m, 3.0, 1e-9);
    ck_assert_double_eq_tol(s.psi_rad, 0.0, 1e-12);
}
END_TEST

START_TEST(test_vehicle_yaw_rate_limit)
{
    /* Reference pi/2 from heading 0: err/tau = 1.571 rad/s > 0.3, so the rate is limited to
     * 0.3 rad/s while err > 0.3 rad (tau 1 s). After 10 steps of 0.1 s: psi = 10 * 0.03 = 0.3 rad. */
    kv_params_t p = kv_default_params(0.0, 0.0);
    kv_state_t s;
    int k;
    kv_reset(&s, &p, 0.0, 0.0, 0.0);
    for (k = 0; k < 10; k++) {
        kv_step(&s, &p, KV_PI / 2.0, 1.0, 0.1);
    }
    ck_assert_double_eq_tol(s.psi_rad, 0.3, 1e-12);
    ck_assert_double_eq_tol(s.r_radps, 0.3, 1e-12);
    /* Inside 0.3 rad of the reference the response is first order: from err = 0.1 rad one step
     * turns by 0.1 / 1.0 * 0.1 = 0.01 rad. */
    kv_reset(&s, &p, 0.0, 0.0, 0.0);
    kv_step(&s, &p, 0.1, 1.0, 0.1);
    ck_assert_double_eq_tol(s.psi_rad, 0.01, 1e-12);
}
END_TEST

START_TEST(test_vehicle_surge_limits)
{
    /* Surge reference 3 m/s, no current: u_w is limited to 1.54 m/s; 10 steps -> x = 1.54 m.
     * Surge reference 0 with a head current u_c = -0.3: u_w = clamp(0 + 0.3) = 0.3 m/s through
     * the water, ground speed 0.3 - 0.3 = 0 (the vehicle holds its position over ground). */
    kv_params_t p = kv_default_params(0.0, 0.0);
    kv_state_t s;
    int k;
    kv_reset(&s, &p, 0.0, 0.0, 0.0);
    for (k = 0; k < 10; k++) {
        kv_step(&s, &p, 0.0, 3.0, 0.1);
    }
    ck_assert_double_eq_tol(s.x_m, 1.54, 1e-9);
    p = kv_default_params(-0.3, 0.0);
    kv_reset(&s, &p, 0.0, 0.0, 0.0);
    for (k = 0; k < 10; k++) {
        kv_step(&s, &p, 0.0, 0.0, 0.1);
    }
    ck_assert_double_eq_tol(s.x_m, 0.0, 1e-12);
}
END_TEST

START_TEST(test_vehicle_wrap)
{
    /* Crossing +-pi: from psi = 3.1 with reference -3.1, the short way is +0.0832 rad
     * (2 pi - 6.2 = 0.08319), so one step of the first-order response turns by 0.008319 and the
     * heading is 3.108319 (still below pi). */
    kv_params_t p = kv_default_params(0.0, 0.0);
    kv_state_t s;
    kv_reset(&s, &p, 0.0, 0.0, 3.1);
    kv_step(&s, &p, -3.1, 1.0, 0.1);
    ck_assert_double_eq_tol(s.psi_rad, 3.1 + 0.1 * (2.0 * KV_PI - 6.2), 1e-12);
}
END_TEST

/* ---- closed loop ---- */

START_TEST(test_no_current)
{
    dock_method_t m = (dock_method_t)(DOCK_METHOD_FIRST + _i);
    cl_result_t r = run_closed_loop(m, 0.0, 0.0);
    print_result(m, 0.0, 0.0, &r);
    ck_assert_msg(r.crossed, "law %d did not reach the mouth plane", (int)m);
    ck_assert_int_eq(r.n_errors, 0);
    ck_assert_msg(fabs(r.y_e_m) <= CL_NO_CURRENT_TOL_M, "law %d: |y_e| = %.3f m > %.2f m", (int)m, fabs(r.y_e_m),
                  CL_NO_CURRENT_TOL_M);
}
END_TEST

/* _i = 2 * (method - 1) + sign index: v_c = +0.3 then -0.3 m/s. */
START_TEST(test_cross_current)
{
    dock_method_t m = (dock_method_t)(DOCK_METHOD_FIRST + _i / 2);
    double cy = ((_i % 2) == 0) ? CL_CROSS_CURRENT_MPS : -CL_CROSS_CURRENT_MPS;
    cl_result_t r = run_closed_loop(m, 0.0, cy);
    print_result(m, 0.0, cy, &r);
    ck_assert_msg(r.crossed, "law %d did not reach the mouth plane", (int)m);
    ck_assert_int_eq(r.n_errors, 0);
    if (m == DOCK_METHOD_PURE_PURSUIT) {
        ck_assert_msg(fabs(r.y_e_m) > CL_MOUTH_RADIUS_M,
                      "pure pursuit has no current compensation and should miss: |y_e| = %.3f m", fabs(r.y_e_m));
    } else if (m == DOCK_METHOD_FUZZY) {
        printf("closed_loop: fuzzy does not use the current: |y_e| = %.3f m reported, not bounded\n", fabs(r.y_e_m));
    } else {
        ck_assert_msg(fabs(r.y_e_m) <= CL_MOUTH_RADIUS_M, "law %d misses the mouth: |y_e| = %.3f m > %.2f m", (int)m,
                      fabs(r.y_e_m), CL_MOUTH_RADIUS_M);
    }
}
END_TEST

/* Touchdown's final alignment against its own equation (eq. 10), in the kinematic loop with a
 * 0.3 m/s cross current. From the switch (d = d_f, beta and d_f frozen) the reference turns from
 * beta to 0 at the station, psi_ref(d) = beta/2 (1 - cos(pi d / d_f)), while the current keeps
 * pushing: the vehicle drifts by dy/dd = -v_y / v_x per metre of d, with (kinematic_vehicle.h, no
 * along-axis current) u_w = u - v_c sin(psi), v_x = u_w cos(psi), v_y = u_w sin(psi) + v_c. v_y grows
 * monotonically with psi over (-pi/2, pi/2) (dv_y/dpsi = cos(psi) (u - 2 v_c sin(psi)) > 0) and v_y = 0
 * at beta (the crab that holds the line); the heading lags the reference (first order, tau 1 s)
 * but stays between beta and psi_ref, which moves one way only, so the drift from the switch to the
 * mouth plane (d = 0.70 m) is at most D = integral over d in [0.70, d_f] of |v_y / v_x| at psi_ref(d).
 * With eq. (10)'s sign flipped (psi_ref jumps to 0 at the switch and returns to beta) the drift
 * comes out at 0.166-0.182 m against D = 0.137 m (and the right sign at 0.042 m), all inside the
 * 0.5 m mouth bound of test_cross_current. */
START_TEST(test_touchdown_final_alignment_drift)
{
    const double cy = ((_i % 2) == 0) ? CL_CROSS_CURRENT_MPS : -CL_CROSS_CURRENT_MPS;
    dock_law_params_t params;
    dock_law_state_t state;
    kv_params_t vp = kv_default_params(0.0, cy);
    kv_state_t vs;
    double y_switch = 0.0, y_e = 0.0, d_integral = 0.0;
    float beta = 0.0f, d_f = 0.0f;
    int switched = 0, crossed = 0, k, i;
    const int n = 2000;
    ck_assert_int_eq(dock_law_default_params(DOCK_METHOD_TOUCHDOWN, (float)CL_DT_S, &params), DOCK_OK);
    ck_assert_int_eq(dock_law_init(&state, &params), DOCK_OK);
    kv_reset(&vs, &vp, CL_START_X_M, CL_START_Y_M, 0.0);
    for (k = 0; (k < CL_MAX_STEPS) && !crossed; k++) {
        dock_input_t in = kv_input(&vs, &vp);
        dock_output_t out;
        const double x0 = vs.x_m, y0 = vs.y_m;
        ck_assert_int_eq(dock_law_step(&state, &params, &in, &out), DOCK_OK);
        if (!switched && (out.mode == DOCK_MODE_TD_FINAL_ALIGN)) {
            switched = 1;
            y_switch = vs.y_m;
            beta = state.u.touchdown.beta_rad;
            d_f = state.u.touchdown.d_f_m;
        }
        kv_step(&vs, &vp, (double)out.heading_ref_rad, (double)out.surge_ref_mps, CL_DT_S);
        if ((x0 < CL_MOUTH_X_M) && (vs.x_m >= CL_MOUTH_X_M)) {
            crossed = 1;
            y_e = y0 + (CL_MOUTH_X_M - x0) / (vs.x_m - x0) * (vs.y_m - y0);
        }
    }
    ck_assert(switched && crossed);
    ck_assert_msg((double)d_f > -CL_MOUTH_X_M, "d_f %.3f m inside the mouth plane", (double)d_f);
    for (i = 0; i < n; i++) { /* midpoint rule over d in [0.70, d_f] */
        const double d = -CL_MOUTH_X_M + ((double)d_f + CL_MOUTH_X_M) * ((double)i + 0.5) / (double)n;
        const double psi = 0.5 * (double)beta * (1.0 - cos(KV_PI * d / (double)d_f));
        const double uw = vp.dock_speed_mps - cy * sin(psi);
        d_integral += fabs((uw * sin(psi) + cy) / (uw * cos(psi))) * ((double)d_f + CL_MOUTH_X_M) / (double)n;
    }
    printf(
        "closed_loop: touchdown current (0, %+.1f): beta %+.4f rad, d_f %.3f m, y at the switch %+.4f m, drift to the "
        "mouth %+.4f m, eq. (10) bound %.4f m\n",
        cy, (double)beta, (double)d_f, y_switch, y_e - y_switch, d_integral);
    ck_assert_msg(fabs(y_e - y_switch) <= d_integral + 0.002, "drift %.4f m beyond eq. (10)'s %.4f m",
                  fabs(y_e - y_switch), d_integral);
}
END_TEST

static Suite *closed_loop_suite(void)
{
    Suite *s = suite_create("closed_loop");
    TCase *tc_model = tcase_create("vehicle_model");
    TCase *tc_none = tcase_create("no_current");
    TCase *tc_cross = tcase_create("cross_current");
    tcase_add_test(tc_model, test_vehicle_drift);
    tcase_add_test(tc_model, test_vehicle_yaw_rate_limit);
    tcase_add_test(tc_model, test_vehicle_surge_limits);
    tcase_add_test(tc_model, test_vehicle_wrap);
    tcase_add_loop_test(tc_none, test_no_current, 0, DOCK_METHOD_COUNT);
    tcase_add_loop_test(tc_cross, test_cross_current, 0, 2 * DOCK_METHOD_COUNT);
    tcase_add_loop_test(tc_cross, test_touchdown_final_alignment_drift, 0, 2);
    tcase_set_timeout(tc_none, 60.0);
    tcase_set_timeout(tc_cross, 60.0);
    suite_add_tcase(s, tc_model);
    suite_add_tcase(s, tc_none);
    suite_add_tcase(s, tc_cross);
    return s;
}

int main(void)
{
    SRunner *sr = srunner_create(closed_loop_suite());
    int failed;
    srunner_run_all(sr, CK_NORMAL);
    failed = srunner_ntests_failed(sr);
    srunner_free(sr);
    return (failed == 0) ? EXIT_SUCCESS : EXIT_FAILURE;
}
