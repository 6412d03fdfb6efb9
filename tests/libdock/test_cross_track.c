/* Check suite of the cross-track law (survey III-C, eq. 8, PID with anti-windup): its defaults,
 * equations, limits and flags, and its own state check. What every law keeps (NULLs, init marker,
 * bad input and parameters, reset) is the law contract suite (test_law_contract.c). */
#include <check.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core_test_util.h"
#include "libdock/cross_track.h"

#define SIXTY_DEG_F 1.0471976f

static dock_cross_track_params_t g_params; /* the defaults (set_defaults) */

static void set_defaults(void)
{
    ck_assert_int_eq(dock_cross_track_default_params(&g_params), DOCK_OK);
}

static dock_cross_track_params_t xt_params(float kp, float ki, float kd, float ilim, float hlim)
{
    dock_cross_track_params_t p;
    p.dt_s = 0.1f;
    p.kp_rad_per_m = kp;
    p.ki_rad_per_m_s = ki;
    p.kd_rad_s_per_m = kd;
    p.integral_limit_rad = ilim;
    p.heading_limit_rad = hlim;
    p.derivative_source = DOCK_PID_D_ERROR_DIFFERENCE;
    p.derivative_filter_tau_s = 0.0f;
    return p;
}

/* The defaults with the measured-rate option (derivative_source = measured_rate). */
static void set_measured_rate(void)
{
    set_defaults();
    g_params.derivative_source = DOCK_PID_D_MEASURED_RATE;
}

/* ---- params ---------------------------------------------------------------------------------- */

START_TEST(defaults)
{
    dock_cross_track_params_t p;
    memset(&p, 0, sizeof p);
    ck_assert_int_eq(dock_cross_track_default_params(&p), DOCK_OK);
    ck_assert_float_eq(p.dt_s, 0.1f);
    ck_assert_float_eq(p.kp_rad_per_m, 0.18f);
    ck_assert_float_eq(p.ki_rad_per_m_s, 0.004f);
    ck_assert_float_eq(p.kd_rad_s_per_m, 0.2f);
    ck_assert_float_eq(p.integral_limit_rad, 1.0f);
    ck_assert_float_eq_tol(p.heading_limit_rad, SIXTY_DEG_F, 1e-6f);
    ck_assert_int_eq(p.derivative_source, DOCK_PID_D_ERROR_DIFFERENCE); /* the printed PID */
    ck_assert_float_eq(p.derivative_filter_tau_s, 0.0f);
    ck_assert_int_eq(dock_cross_track_validate(&p), DOCK_OK);
}
END_TEST

START_TEST(corrupt_pid_refused)
{
    /* The law's own part of its state check: a non-finite PID state is refused. */
    dock_cross_track_state_t s;
    dock_output_t out;
    const dock_input_t in = core_input(-50.0f, 1.0f, 0.2f, 0.0f, 0.0f, 1.0f);
    set_defaults();
    ck_assert_int_eq(dock_cross_track_init(&s, &g_params), DOCK_OK);
    s.pid.integral = NAN; /* corrupt integrator */
    ck_assert_int_eq(dock_cross_track_step(&s, &g_params, &in, &out), DOCK_E_STATE);
    ck_assert(core_output_ok(&out));
    ck_assert_int_eq(dock_cross_track_init(&s, &g_params), DOCK_OK);
    s.pid.prev_error = INFINITY;
    ck_assert_int_eq(dock_cross_track_step(&s, &g_params, &in, &out), DOCK_E_STATE);
    ck_assert_uint_eq(out.flags, DOCK_FLAG_INPUT_INVALID);
    ck_assert_int_eq(dock_cross_track_init(&s, &g_params), DOCK_OK);
    s.pid.d_rate = NAN; /* corrupt (filtered) derivative */
    ck_assert_int_eq(dock_cross_track_step(&s, &g_params, &in, &out), DOCK_E_STATE);
}
END_TEST

/* ---- eq. 8 + PID by hand (defaults, dt = 0.1 s; tolerance 1e-6 rad) -------------------------- */

START_TEST(three_steps_by_hand)
{
    /* The default, derivative_source = error_difference: D = (y_k - y_{k-1}) / dt, 0 on the first
     * step; the measured v_y plays no part.
     * Step 1, y = 1: P = 0.18; I = 0.1 -> 0.004*0.1 = 0.0004; D = 0: u = 0.1804 -> psi_d = -0.1804.
     * Step 2, y = 1.5 (a jump of the estimate): P = 0.27; D = 0.2 * (1.5 - 1) / 0.1 = 1.0; with
     *   I = 0.25 (0.001) u = 1.271 > 60 deg and e > 0: conditional integration keeps I = 0.1,
     *   u = 0.27 + 0.0004 + 1.0 = 1.2704 -> clamped: psi_d = -1.0471976, both flags.
     * Step 3, y = 1.5: D = 0; I = 0.1 + 0.15 = 0.25 -> 0.001: u = 0.271 -> psi_d = -0.271.
     * Step 4, y = 1.5, v_y = 5 m/s (not read): D = 0, I = 0.4 -> 0.0016: u = 0.2716. */
    dock_cross_track_state_t s;
    dock_output_t out;
    dock_input_t in = core_input(-200.0f, 1.0f, 0.0f, 0.0f, 0.0f, 1.0f);
    set_defaults();
    ck_assert_int_eq(dock_cross_track_init(&s, &g_params), DOCK_OK);
    ck_assert_int_eq(dock_cross_track_step(&s, &g_params, &in, &out), DOCK_OK);
    ck_assert_float_eq_tol(out.heading_ref_rad, -0.1804f, 1e-6f);
    ck_assert_uint_eq(out.flags, DOCK_FLAG_MODE_CHANGED);
    in.y_m = 1.5f;
    ck_assert_int_eq(dock_cross_track_step(&s, &g_params, &in, &out), DOCK_OK);
    ck_assert_float_eq_tol(out.heading_ref_rad, -SIXTY_DEG_F, 1e-6f);
    ck_assert_uint_eq(out.flags, DOCK_FLAG_OUTPUT_SATURATED | DOCK_FLAG_INTEGRATOR_LIMITED);
    ck_assert_float_eq_tol(s.pid.integral, 0.1f, 1e-7f);
    ck_assert_int_eq(dock_cross_track_step(&s, &g_params, &in, &out), DOCK_OK);
    ck_assert_float_eq_tol(out.heading_ref_rad, -0.271f, 1e-6f);
    ck_assert_uint_eq(out.flags, 0u);
    in.vel_y_mps = 5.0f;
    ck_assert_int_eq(dock_cross_track_step(&s, &g_params, &in, &out), DOCK_OK);
    ck_assert_float_eq_tol(out.heading_ref_rad, -0.2716f, 1e-6f);
}
END_TEST

START_TEST(three_steps_measured_rate)
{
    /* derivative_source = measured_rate: D = kd * v_y (measured), never a difference of y. core_input(psi = 0, no
     * current) gives v_y = 0 unless set. Step 1, y = 1, v_y = 0: P = 0.18*1 = 0.18; I = 1*0.1 = 0.1 -> 0.004*0.1 =
     * 0.0004; D = 0 u = 0.1804 -> psi_d = -0.1804 (e > 0 turns back: psi_d < 0). Step 2, y = 1.5 (a jump of the
     * estimate), v_y = 0: P = 0.27; I = 0.1 + 0.15 = 0.25 -> 0.001; D = 0.2*0 = 0: u = 0.271 -> psi_d = -0.271. (The
     * differencing PID added 0.2*(1.5 - 1)/0.1 = 1.0 rad here and saturated at -60 deg.) Step 3, y = 1.5, v_y = 5 m/s:
     * P = 0.27; D = 0.2*5 = 1.0; I would be 0.4 (0.0016): u = 1.2716 > 60 deg with e > 0: conditional integration keeps
     * I = 0.25, u = 0.27 + 0.001 + 1.0 = 1.271 -> clamped to 1.0471976 -> psi_d = -1.0471976. Step 4, y = 1.5, v_y = 0:
     * P = 0.27, D = 0, I = 0.25 + 0.15 = 0.4 -> 0.0016: u = 0.2716. */
    dock_cross_track_state_t s;
    dock_output_t out;
    dock_input_t in = core_input(-200.0f, 1.0f, 0.0f, 0.0f, 0.0f, 1.0f);
    set_measured_rate();
    ck_assert_int_eq(dock_cross_track_init(&s, &g_params), DOCK_OK);
    ck_assert_int_eq(dock_cross_track_step(&s, &g_params, &in, &out), DOCK_OK);
    ck_assert_float_eq_tol(out.heading_ref_rad, -0.1804f, 1e-6f);
    ck_assert_uint_eq(out.flags, DOCK_FLAG_MODE_CHANGED);
    ck_assert_int_eq(out.mode, DOCK_MODE_CROSS_TRACK);
    ck_assert_float_eq(out.surge_ref_mps, 1.0f);
    in.y_m = 1.5f;
    ck_assert_int_eq(dock_cross_track_step(&s, &g_params, &in, &out), DOCK_OK);
    ck_assert_float_eq_tol(out.heading_ref_rad, -0.271f, 1e-6f);
    ck_assert_uint_eq(out.flags, 0u);
    in.vel_y_mps = 5.0f;
    ck_assert_int_eq(dock_cross_track_step(&s, &g_params, &in, &out), DOCK_OK);
    ck_assert_float_eq_tol(out.heading_ref_rad, -SIXTY_DEG_F, 1e-6f);
    ck_assert_uint_eq(out.flags, DOCK_FLAG_OUTPUT_SATURATED | DOCK_FLAG_INTEGRATOR_LIMITED);
    ck_assert_float_eq_tol(s.pid.integral, 0.25f, 1e-7f);
    in.vel_y_mps = 0.0f;
    ck_assert_int_eq(dock_cross_track_step(&s, &g_params, &in, &out), DOCK_OK);
    ck_assert_float_eq_tol(out.heading_ref_rad, -0.2716f, 1e-6f);
    ck_assert_uint_eq(out.flags, 0u);
}
END_TEST

/* The default form differences the estimate: a USBL-corrected jump of y enters as kd dy / dt.
 * Step 1, y = 0.3 (v_y = 0.1, not read): P = 0.054, I = 0.03 -> 0.00012, D = 0: u = 0.05412.
 * Step 2, y = 1.1 (dy = 0.8): P = 0.198, D = 0.2*0.8/0.1 = 1.6: u > 60 deg with e > 0, I kept at
 *   0.03: psi_d = -1.0471976 (saturated by the jump alone).
 * Step 3, y = 1.1: D = 0, I = 0.03 + 0.11 = 0.14 -> 0.00056: u = 0.19856 -> psi_d = -0.19856. */
START_TEST(position_jump_differenced)
{
    dock_cross_track_state_t s;
    dock_output_t out;
    dock_input_t in = core_input(-150.0f, 0.3f, 0.0f, 0.0f, 0.0f, 1.0f);
    set_defaults();
    in.vel_y_mps = 0.1f;
    ck_assert_int_eq(dock_cross_track_init(&s, &g_params), DOCK_OK);
    ck_assert_int_eq(dock_cross_track_step(&s, &g_params, &in, &out), DOCK_OK);
    ck_assert_float_eq_tol(out.heading_ref_rad, -0.05412f, 1e-6f);
    in.y_m = 1.1f;
    ck_assert_int_eq(dock_cross_track_step(&s, &g_params, &in, &out), DOCK_OK);
    ck_assert_float_eq_tol(out.heading_ref_rad, -SIXTY_DEG_F, 1e-6f);
    ck_assert_uint_eq(out.flags, DOCK_FLAG_OUTPUT_SATURATED | DOCK_FLAG_INTEGRATOR_LIMITED);
    ck_assert_int_eq(dock_cross_track_step(&s, &g_params, &in, &out), DOCK_OK);
    ck_assert_float_eq_tol(out.heading_ref_rad, -0.19856f, 1e-6f);
}
END_TEST

/* The derivative filter, P and I off (kp = ki = 0, kd = 0.1, limit 1.5 rad): tau = 0.1 s,
 * dt = 0.1 s, a = tau / (tau + dt) = 0.5, D_k = 0.5 D_{k-1} + 0.5 r_k.
 * y = 0, 1, 1, 1: r = 0 (first step), 10, 0, 0; D = 0, 5, 2.5, 1.25; psi_d = -0.1 D = 0, -0.5,
 * -0.25, -0.125. The same with tau = 0: -0, -1.0, 0, 0 (the raw difference). */
START_TEST(derivative_filter)
{
    static const float ys[4] = {0.0f, 1.0f, 1.0f, 1.0f};
    static const float filtered[4] = {0.0f, -0.5f, -0.25f, -0.125f};
    static const float raw[4] = {0.0f, -1.0f, 0.0f, 0.0f};
    dock_cross_track_params_t p = xt_params(0.0f, 0.0f, 0.1f, 0.0f, 1.5f);
    int pass;
    for (pass = 0; pass < 2; ++pass) {
        dock_cross_track_state_t s;
        dock_output_t out;
        dock_input_t in = core_input(-150.0f, 0.0f, 0.0f, 0.0f, 0.0f, 1.0f);
        int k;
        p.derivative_filter_tau_s = (pass == 0) ? 0.1f : 0.0f;
        ck_assert_int_eq(dock_cross_track_init(&s, &p), DOCK_OK);
        for (k = 0; k < 4; ++k) {
            in.y_m = ys[k];
            ck_assert_int_eq(dock_cross_track_step(&s, &p, &in, &out), DOCK_OK);
            ck_assert_float_eq_tol(out.heading_ref_rad, (pass == 0) ? filtered[k] : raw[k], 1e-6f);
        }
    }
}
END_TEST

/* measured_rate: a USBL-corrected estimate jumps in y while the measured v_y stays: psi_d moves by
 * -(kp dy + ki (y + dy) dt) only. Defaults kp = 0.18, ki = 0.004, kd = 0.2, dt = 0.1.
 * Step 1, y = 0.3, v_y = 0.1: P = 0.054, I = 0.03 -> 0.00012, D = 0.2*0.1 = 0.02:
 *   u = 0.07412 -> psi_d = -0.07412.
 * Step 2, y = 1.1 (dy = +0.8), v_y = 0.1: P = 0.198, I = 0.03 + 0.11 = 0.14 -> 0.00056, D = 0.02:
 *   u = 0.21856 -> psi_d = -0.21856; the change -0.14444 = -(0.18*0.8 + 0.004*0.11). A
 *   differenced D would have added 0.2*0.8/0.1 = 1.6 rad (saturated at -60 deg).
 * Step 3, y = 1.1, v_y = -0.4 (only the rate changes): P = 0.198, I = 0.25 -> 0.001,
 *   D = 0.2*(-0.4) = -0.08: u = 0.119 -> psi_d = -0.119. */
START_TEST(position_jump_no_derivative_spike)
{
    dock_cross_track_state_t s;
    dock_output_t out;
    dock_input_t in = core_input(-150.0f, 0.3f, 0.0f, 0.0f, 0.0f, 1.0f);
    float before;
    set_measured_rate();
    in.vel_y_mps = 0.1f;
    ck_assert_int_eq(dock_cross_track_init(&s, &g_params), DOCK_OK);
    ck_assert_int_eq(dock_cross_track_step(&s, &g_params, &in, &out), DOCK_OK);
    ck_assert_float_eq_tol(out.heading_ref_rad, -0.07412f, 1e-6f);
    before = out.heading_ref_rad;
    in.y_m = 1.1f;
    ck_assert_int_eq(dock_cross_track_step(&s, &g_params, &in, &out), DOCK_OK);
    ck_assert_float_eq_tol(out.heading_ref_rad, -0.21856f, 1e-6f);
    ck_assert_float_eq_tol(out.heading_ref_rad - before, -0.14444f, 1e-6f);
    ck_assert_uint_eq(out.flags, 0u);
    in.vel_y_mps = -0.4f;
    ck_assert_int_eq(dock_cross_track_step(&s, &g_params, &in, &out), DOCK_OK);
    ck_assert_float_eq_tol(out.heading_ref_rad, -0.119f, 1e-6f);
}
END_TEST

START_TEST(sign_convention)
{
    /* y = -2: u = 0.18*(-2) + 0.004*(-0.2) = -0.3608 -> psi_d = +0.3608 (turn to starboard) */
    dock_cross_track_state_t s;
    dock_output_t out;
    const dock_input_t in = core_input(-200.0f, -2.0f, 0.0f, 0.0f, 0.0f, 0.3f);
    set_defaults();
    ck_assert_int_eq(dock_cross_track_init(&s, &g_params), DOCK_OK);
    ck_assert_int_eq(dock_cross_track_step(&s, &g_params, &in, &out), DOCK_OK);
    ck_assert_float_eq_tol(out.heading_ref_rad, 0.3608f, 1e-6f);
    ck_assert_float_eq(out.surge_ref_mps, 0.3f);
}
END_TEST

/* ---- anti-windup and limits ------------------------------------------------------------------ */

START_TEST(no_windup_while_saturated)
{
    /* 100 steps at y = 100 m saturate (P = 18 rad): the integral must stay 0. Then y = 0.5:
     * step A: the drop differences into D = 0.2 * (0.5 - 100) / 0.1 = -199: u = 0.09 + 0.0002 - 199
     *   saturates the other way (psi_d = +60 deg, against e: I = 0.05 is integrated).
     * step B: P = 0.09, D = 0, I = 0.1 -> 0.0004: u = 0.0904 -> psi_d = -0.0904.
     * (A wound-up integrator, 100 * 10 = 1000 m s -> 4 rad, clamped to 1 rad, would give -60 deg.) */
    dock_cross_track_state_t s;
    dock_output_t out;
    dock_input_t in = core_input(-250.0f, 100.0f, 0.0f, 0.0f, 0.0f, 1.0f);
    int k;
    set_defaults();
    ck_assert_int_eq(dock_cross_track_init(&s, &g_params), DOCK_OK);
    for (k = 0; k < 100; ++k) {
        ck_assert_int_eq(dock_cross_track_step(&s, &g_params, &in, &out), DOCK_OK);
        ck_assert_float_eq_tol(out.heading_ref_rad, -SIXTY_DEG_F, 1e-6f);
        ck_assert_uint_eq(out.flags & DOCK_FLAG_OUTPUT_SATURATED, DOCK_FLAG_OUTPUT_SATURATED);
    }
    ck_assert_float_eq(s.pid.integral, 0.0f);
    in.y_m = 0.5f;
    ck_assert_int_eq(dock_cross_track_step(&s, &g_params, &in, &out), DOCK_OK);
    ck_assert_float_eq_tol(out.heading_ref_rad, SIXTY_DEG_F, 1e-6f);
    ck_assert_uint_eq(out.flags, DOCK_FLAG_OUTPUT_SATURATED);
    ck_assert_float_eq_tol(s.pid.integral, 0.05f, 1e-6f);
    ck_assert_int_eq(dock_cross_track_step(&s, &g_params, &in, &out), DOCK_OK);
    ck_assert_float_eq_tol(out.heading_ref_rad, -0.0904f, 1e-6f);
}
END_TEST

START_TEST(integral_limit)
{
    /* I only, ki = 1, |ki I| <= 0.05: y = 1, dt = 0.1 -> I = 0.1 -> clamped to 0.05: psi_d = -0.05 */
    const dock_cross_track_params_t p = xt_params(0.0f, 1.0f, 0.0f, 0.05f, 1.0f);
    dock_cross_track_state_t s;
    dock_output_t out;
    const dock_input_t in = core_input(-200.0f, 1.0f, 0.0f, 0.0f, 0.0f, 1.0f);
    int k;
    ck_assert_int_eq(dock_cross_track_init(&s, &p), DOCK_OK);
    for (k = 0; k < 5; ++k) {
        ck_assert_int_eq(dock_cross_track_step(&s, &p, &in, &out), DOCK_OK);
        ck_assert_float_eq_tol(out.heading_ref_rad, -0.05f, 1e-6f);
        ck_assert_uint_eq(out.flags & DOCK_FLAG_INTEGRATOR_LIMITED, DOCK_FLAG_INTEGRATOR_LIMITED);
    }
}
END_TEST

typedef struct {
    float y;
    float expect;
    uint32_t sat;
} limit_case_t;

/* P only kp = 0.5, limit 0.4 rad: both sides of the heading limit (tolerance 1e-6). */
static const limit_case_t LIMIT_CASES[] = {
    {0.7f, -0.35f, 0u},
    {0.8f, -0.4f, 0u}, /* exactly at the limit: not clamped */
    {0.9f, -0.4f, DOCK_FLAG_OUTPUT_SATURATED},
    {-0.7f, 0.35f, 0u},
    {-5.0f, 0.4f, DOCK_FLAG_OUTPUT_SATURATED},
};

START_TEST(heading_limit)
{
    const limit_case_t *c = &LIMIT_CASES[_i];
    const dock_cross_track_params_t p = xt_params(0.5f, 0.0f, 0.0f, 0.0f, 0.4f);
    dock_cross_track_state_t s;
    dock_output_t out;
    const dock_input_t in = core_input(-200.0f, c->y, 0.0f, 0.0f, 0.0f, 1.0f);
    ck_assert_int_eq(dock_cross_track_init(&s, &p), DOCK_OK);
    ck_assert_int_eq(dock_cross_track_step(&s, &p, &in, &out), DOCK_OK);
    ck_assert_float_eq_tol(out.heading_ref_rad, c->expect, 1e-6f);
    ck_assert_uint_eq(out.flags & DOCK_FLAG_OUTPUT_SATURATED, c->sat);
}
END_TEST

START_TEST(past_station_no_other_flag)
{
    /* On the line without current, after the first step, x = 0: DOCK_FLAG_PAST_STATION and no
     * other flag (the boundary x >= 0 itself: test_law_contract.c). */
    dock_cross_track_state_t s;
    dock_output_t out;
    dock_input_t in = core_input(-0.001f, 0.0f, 0.0f, 0.0f, 0.0f, 1.0f);
    set_defaults();
    ck_assert_int_eq(dock_cross_track_init(&s, &g_params), DOCK_OK);
    ck_assert_int_eq(dock_cross_track_step(&s, &g_params, &in, &out), DOCK_OK);
    ck_assert_uint_eq(out.flags, DOCK_FLAG_MODE_CHANGED);
    in.x_m = 0.0f;
    ck_assert_int_eq(dock_cross_track_step(&s, &g_params, &in, &out), DOCK_OK);
    ck_assert_uint_eq(out.flags, DOCK_FLAG_PAST_STATION);
}
END_TEST

static Suite *cross_track_suite(void)
{
    Suite *s = suite_create("cross_track");
    TCase *tc;

    tc = tcase_create("params");
    tcase_add_test(tc, defaults);
    suite_add_tcase(s, tc);

    tc = tcase_create("state_check");
    tcase_add_test(tc, corrupt_pid_refused);
    suite_add_tcase(s, tc);

    tc = tcase_create("heading_eq_8");
    tcase_add_test(tc, three_steps_by_hand);
    tcase_add_test(tc, three_steps_measured_rate);
    tcase_add_test(tc, position_jump_differenced);
    tcase_add_test(tc, position_jump_no_derivative_spike);
    tcase_add_test(tc, derivative_filter);
    tcase_add_test(tc, sign_convention);
    suite_add_tcase(s, tc);

    tc = tcase_create("anti_windup");
    tcase_add_test(tc, no_windup_while_saturated);
    tcase_add_test(tc, integral_limit);
    suite_add_tcase(s, tc);

    tc = tcase_create("heading_limit");
    tcase_add_loop_test(tc, heading_limit, 0, (int)(sizeof(LIMIT_CASES) / sizeof(LIMIT_CASES[0])));
    suite_add_tcase(s, tc);

    tc = tcase_create("flags");
    tcase_add_test(tc, past_station_no_other_flag);
    suite_add_tcase(s, tc);
    return s;
}

int main(void)
{
    SRunner *sr = srunner_create(cross_track_suite());
    int failed;
    srunner_run_all(sr, CK_NORMAL);
    failed = srunner_ntests_failed(sr);
    srunner_free(sr);
    return (failed == 0) ? EXIT_SUCCESS : EXIT_FAILURE;
}
