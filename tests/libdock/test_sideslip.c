/* Check suite of the sideslip docking law (sideslip.h, survey eqs. 13-21) up to its final manoeuvre:
 * the cross-track phase and change point 1 (the planned and fixed offsets), the slide-out, change
 * point 2 and the parallel phase. Golden values derived by hand from the default parameters
 * (arithmetic in the comments). The final manoeuvre and the closed loops: test_sideslip_final.c.
 * What every law keeps (NULLs, init marker, bad input and parameters, reset) is the law contract
 * suite (test_law_contract.c). */
#include <check.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core_test_util.h"
#include "law_test_util.h"
#include "libdock/dock_common.h"
#include "libdock/sideslip.h"
#include "sideslip_test_util.h"

/* ---- cross-track phase and change point 1 ------------------------------------------------ */

START_TEST(cross_track_values)
{
    dock_sideslip_params_t p;
    dock_sideslip_state_t s;
    dock_input_t in = mk(-200.0f, 2.0f);
    dock_output_t out;
    init_default(&s, &p);
    /* e = 2: P = 0.18*2 = 0.36; I = 2*0.1 = 0.2, ki*I = 0.004*0.2 = 0.0008; D = kd v_y = 0;
     * psi_d = -(0.36 + 0.0008) = -0.3608 */
    ck_assert_int_eq(dock_sideslip_step(&s, &p, &in, &out), DOCK_OK);
    ck_assert_float_eq_tol(out.heading_ref_rad, -0.3608f, 1e-6f);
    ck_assert_float_eq(out.surge_ref_mps, 1.0f);
    ck_assert_int_eq(out.mode, DOCK_MODE_SS_CROSS_TRACK);
    ck_assert_uint_eq(out.flags, DOCK_FLAG_MODE_CHANGED);
    /* same e, v_y = 0: I = 0.4 -> 0.0016, D = 0.3*0 = 0: psi_d = -0.3616, no mode change */
    ck_assert_int_eq(dock_sideslip_step(&s, &p, &in, &out), DOCK_OK);
    ck_assert_float_eq_tol(out.heading_ref_rad, -0.3616f, 1e-6f);
    ck_assert_uint_eq(out.flags, 0u);
}
END_TEST

typedef struct {
    const char *what;
    float y;
    float vel_y;
    float y_step;              /* y ramps by this per step (heading-rate condition) */
    int settles;               /* 1: change point 1 within 110 steps */
    float jitter;              /* y alternates by +-jitter from step to step (a noisy estimate) */
    int32_t derivative_source; /* dock_pid_derivative_source_t of the run */
} settle_case_t;

/* On the line with the crab steady: the timer runs from step 2 (step 1 has no previous beta) and
 * reaches 10 s after 100 increments of 0.1 s: the change at step 101 (one later with float
 * rounding; the D term is constant here in both forms, so it never resets the timer). */
static const settle_case_t SETTLE[] = {
    {"on the line, steady", 0.0f, 0.0f, 0.0f, 1, 0.0f, DOCK_PID_D_ERROR_DIFFERENCE},
    {"|e| = 0.45 <= 0.5 (beta drifts by ki*e*dt/dt = 0.0018 rad/s < 0.005)", 0.45f, 0.0f, 0.0f, 1, 0.0f,
     DOCK_PID_D_ERROR_DIFFERENCE},
    {"|e| = 0.55 > 0.5", 0.55f, 0.0f, 0.0f, 0, 0.0f, DOCK_PID_D_ERROR_DIFFERENCE},
    {"lateral speed 0.019 <= 0.02", 0.0f, 0.019f, 0.0f, 1, 0.0f, DOCK_PID_D_ERROR_DIFFERENCE},
    {"lateral speed -0.021 > 0.02", 0.0f, -0.021f, 0.0f, 0, 0.0f, DOCK_PID_D_ERROR_DIFFERENCE},
    /* y ramps 0.001 m/step: d beta/dt = kp*0.001/0.1 + ki*|y| <= 0.0018 + 0.0004 < 0.005 */
    {"beta rate 0.0022 rad/s", -0.05f, 0.0f, 0.001f, 1, 0.0f, DOCK_PID_D_ERROR_DIFFERENCE},
    /* y ramps 0.004 m/step: d beta/dt >= kp*0.004/0.1 = 0.0072 > 0.005: beta leaves the
     * 0.05 rad band after about 0.05 / 0.0072 = 7 s, so no 10 s window completes */
    {"beta rate 0.0072 rad/s", -0.2f, 0.0f, 0.004f, 0, 0.0f, DOCK_PID_D_ERROR_DIFFERENCE},
    /* measured_rate: a noisy estimate: e alternates +-0.1 m, so beta = -(kp e + ki I) alternates by
     * kp * 0.2 = 0.18 * 0.2 = 0.036 rad each step (0.36 rad/s as a per-step rate) but stays inside
     * the band settle_rate * settle_time = 0.005 * 10 = 0.05 rad (I adds < 1e-4 rad): settles. */
    {"estimate jitter +-0.10 m inside the 0.05 rad band", 0.0f, 0.0f, 0.0f, 1, 0.10f, DOCK_PID_D_MEASURED_RATE},
    /* +-0.15 m: beta swings by 0.18 * 0.3 = 0.054 rad > 0.05: every window is cut short. */
    {"estimate jitter +-0.15 m beyond the band", 0.0f, 0.0f, 0.0f, 0, 0.15f, DOCK_PID_D_MEASURED_RATE},
    /* error_difference (the default): e alternating +-j is also differenced, D = -+2j / dt, so beta
     * swings by 2 (kp j + kd 2j / dt) = 2j (0.18 + 0.3*2/0.1) = 12.36 j: inside the 0.05 rad band for
     * j = 0.004 (0.0494; I adds < 1e-5 rad), beyond it for j = 0.005 (0.0618) and j = 0.10 (1.24). */
    {"differenced jitter +-0.004 m inside the band", 0.0f, 0.0f, 0.0f, 1, 0.004f, DOCK_PID_D_ERROR_DIFFERENCE},
    {"differenced jitter +-0.005 m beyond the band", 0.0f, 0.0f, 0.0f, 0, 0.005f, DOCK_PID_D_ERROR_DIFFERENCE},
    {"differenced jitter +-0.10 m beyond the band", 0.0f, 0.0f, 0.0f, 0, 0.10f, DOCK_PID_D_ERROR_DIFFERENCE},
};

START_TEST(change_point_1)
{
    const settle_case_t *c = &SETTLE[_i];
    dock_sideslip_params_t p;
    dock_sideslip_state_t s;
    dock_output_t out;
    int k;
    int changed_at = -1;
    init_default(&s, &p);
    p.derivative_source = c->derivative_source;
    for (k = 1; (k <= 110) && (changed_at < 0); ++k) {
        dock_input_t in = mk(-250.0f, c->y + c->y_step * (float)k + (((k % 2) != 0) ? c->jitter : -c->jitter));
        in.vel_y_mps = c->vel_y;
        ck_assert_int_eq(dock_sideslip_step(&s, &p, &in, &out), DOCK_OK);
        if ((k > 1) && ((out.flags & DOCK_FLAG_MODE_CHANGED) != 0u)) {
            changed_at = k;
        }
    }
    if (c->settles) {
        ck_assert_msg(changed_at >= 101 && changed_at <= 103, "%s: changed at %d", c->what, changed_at);
        /* no current: y_off = 0, the slide-out is skipped */
        ck_assert_int_eq(out.mode, DOCK_MODE_SS_PARALLEL);
        ck_assert_float_eq(s.offset_y_m, 0.0f);
    } else {
        ck_assert_msg(changed_at < 0, "%s: changed at %d", c->what, changed_at);
        ck_assert_int_eq(s.core.mode, DOCK_MODE_SS_CROSS_TRACK);
    }
}
END_TEST

typedef struct {
    const char *what;
    float u_c;
    float v_c;
    float u_dock;
    float offset;
    int32_t mode;
} offset_case_t;

/* The planned offset (offset_mode = planned):
 * y_off = -sgn(v_c) min(25, 0.8 |v_c| 20 / u_t), u_t = max(u_dock + 0.15 u_c, 0.1 u_dock) */
static const offset_case_t OFFSETS[] = {
    {"v_c 0.3, u 1: -0.8*0.3*20 = -4.8", 0.0f, 0.3f, 1.0f, -4.8f, DOCK_MODE_SS_SLIDE_OUT},
    {"v_c -0.3, u 1: +4.8", 0.0f, -0.3f, 1.0f, 4.8f, DOCK_MODE_SS_SLIDE_OUT},
    {"v_c 0.1, u 0.3: -0.8*0.1*20/0.3 = -5.333333", 0.0f, 0.1f, 0.3f, -5.333333f, DOCK_MODE_SS_SLIDE_OUT},
    {"v_c 0.57, u 0.3: 30.4 capped at 25", 0.0f, 0.57f, 0.3f, -25.0f, DOCK_MODE_SS_SLIDE_OUT},
    {"v_c 0.001, u 1: -0.016 (continuous at 0)", 0.0f, 0.001f, 1.0f, -0.016f, DOCK_MODE_SS_SLIDE_OUT},
    {"v_c 0: no offset, straight to the parallel phase", 0.0f, 0.0f, 1.0f, 0.0f, DOCK_MODE_SS_PARALLEL},
    {"u_c 0.2, v_c 0.3, u 1: -4.8/(1 + 0.15*0.2) = -4.660194", 0.2f, 0.3f, 1.0f, -4.660194f, DOCK_MODE_SS_SLIDE_OUT},
    {"u_c -0.4, v_c 0.2, u 0.3: -3.2/(0.3 - 0.06) = -13.333333", -0.4f, 0.2f, 0.3f, -13.333333f,
     DOCK_MODE_SS_SLIDE_OUT},
    {"u_c -10, v_c 0.3, u 1: u_t floored at 0.1: -48 capped at -25", -10.0f, 0.3f, 1.0f, -25.0f,
     DOCK_MODE_SS_SLIDE_OUT},
};

/* Runs one offset case to change point 1 from a state set up by init; the planned y_off within
 * tol of the case's (0: exactly), and the phase after change point 1. Returns the params used. */
static dock_sideslip_params_t
check_offset_case(const offset_case_t *c, void (*init)(dock_sideslip_state_t *, dock_sideslip_params_t *), float tol)
{
    dock_sideslip_params_t p;
    dock_sideslip_state_t s;
    dock_input_t in = mk(-250.0f, 0.0f);
    dock_output_t out;
    int k;
    init(&s, &p);
    in.current_x_mps = c->u_c;
    in.current_y_mps = c->v_c;
    in.dock_speed_mps = c->u_dock;
    k = steps_until_mode_change(&s, &p, &in, 200, &out);
    ck_assert_msg(k > 0, "%s: no change point 1", c->what);
    ck_assert_msg(fabsf(s.offset_y_m - c->offset) <= tol, "%s: y_off %f", c->what, (double)s.offset_y_m);
    ck_assert_int_eq(out.mode, c->mode);
    return p;
}

START_TEST(offset_plan)
{
    (void)check_offset_case(&OFFSETS[_i], init_options, 1e-4f);
}
END_TEST

/* The fixed offset (offset_mode = fixed, the default): |y_off| = offset_m = 3 m on the side the
 * current comes from, whatever the current's strength; none below 0.05 m/s of cross current. */
static const offset_case_t FIXED_OFFSETS[] = {
    {"v_c 0.3: -3", 0.0f, 0.3f, 1.0f, -3.0f, DOCK_MODE_SS_SLIDE_OUT},
    {"v_c -0.3: +3", 0.0f, -0.3f, 1.0f, 3.0f, DOCK_MODE_SS_SLIDE_OUT},
    {"v_c 0.57, u 0.3: still -3", 0.0f, 0.57f, 0.3f, -3.0f, DOCK_MODE_SS_SLIDE_OUT},
    {"v_c 0.05: at the threshold, -3", 0.0f, 0.05f, 1.0f, -3.0f, DOCK_MODE_SS_SLIDE_OUT},
    {"v_c 0.049: below it, no side", 0.0f, 0.049f, 1.0f, 0.0f, DOCK_MODE_SS_PARALLEL},
    {"v_c 0: no offset", 0.0f, 0.0f, 1.0f, 0.0f, DOCK_MODE_SS_PARALLEL},
    {"u_c -0.4, v_c -0.2, u 0.3: +3", -0.4f, -0.2f, 0.3f, 3.0f, DOCK_MODE_SS_SLIDE_OUT},
};

START_TEST(offset_fixed)
{
    const dock_sideslip_params_t p = check_offset_case(&FIXED_OFFSETS[_i], init_default, 0.0f);
    ck_assert_int_eq(p.offset_mode, DOCK_SIDESLIP_OFFSET_FIXED);
    ck_assert_float_eq(p.offset_m, 3.0f);
}
END_TEST

/* ---- slide-out and change point 2 ---------------------------------------------------------- */

START_TEST(slide_out_holds_beta_and_speeds_up)
{
    dock_sideslip_params_t p;
    dock_sideslip_state_t s;
    dock_input_t in = mk(-240.0f, -1.0f);
    dock_output_t out;
    to_slide_out(&s, &p);
    in.current_y_mps = 0.3f;
    /* a cross-track PID would give +0.18 here; the slide-out holds beta_1 = 0 */
    ck_assert_int_eq(dock_sideslip_step(&s, &p, &in, &out), DOCK_OK);
    ck_assert_float_eq(out.heading_ref_rad, 0.0f);
    ck_assert_float_eq_tol(out.surge_ref_mps, 1.5f, 1e-6f); /* 1.5 * 1.0 = 1.5 = max */
    ck_assert_uint_eq(out.flags & DOCK_FLAG_OUTPUT_SATURATED, 0u);
    ck_assert_int_eq(out.mode, DOCK_MODE_SS_SLIDE_OUT);
    in.dock_speed_mps = 0.3f;
    ck_assert_int_eq(dock_sideslip_step(&s, &p, &in, &out), DOCK_OK);
    ck_assert_float_eq_tol(out.surge_ref_mps, 0.45f, 1e-6f); /* 1.5 * 0.3 */
    in.dock_speed_mps = 1.2f;
    ck_assert_int_eq(dock_sideslip_step(&s, &p, &in, &out), DOCK_OK);
    ck_assert_float_eq(out.surge_ref_mps, 1.5f); /* 1.8 clamped */
    ck_assert_uint_eq(out.flags & DOCK_FLAG_OUTPUT_SATURATED, DOCK_FLAG_OUTPUT_SATURATED);
}
END_TEST

typedef struct {
    const char *what;
    float y;
    int32_t mode;
} cp2_case_t;

static const cp2_case_t CP2[] = {
    {"y -4.79: not yet at y_off -4.8", -4.79f, DOCK_MODE_SS_SLIDE_OUT},
    {"y -4.81: past y_off", -4.81f, DOCK_MODE_SS_PARALLEL},
    {"y +0.49: wrong way, inside the settle band", 0.49f, DOCK_MODE_SS_SLIDE_OUT},
    {"y +0.51: wrong way beyond 0.5 m: abort", 0.51f, DOCK_MODE_SS_PARALLEL},
};

START_TEST(change_point_2)
{
    const cp2_case_t *c = &CP2[_i];
    dock_sideslip_params_t p;
    dock_sideslip_state_t s;
    dock_input_t in = mk(-240.0f, c->y);
    dock_output_t out;
    to_slide_out(&s, &p);
    in.current_y_mps = 0.3f;
    ck_assert_int_eq(dock_sideslip_step(&s, &p, &in, &out), DOCK_OK);
    ck_assert_msg(out.mode == c->mode, "%s: mode %d", c->what, (int)out.mode);
    if (c->mode == DOCK_MODE_SS_PARALLEL) {
        ck_assert_uint_eq(out.flags & DOCK_FLAG_MODE_CHANGED, DOCK_FLAG_MODE_CHANGED);
        ck_assert_float_eq(out.surge_ref_mps, 1.0f);
    }
}
END_TEST

/* The default (error_difference): at change point 2 the PID continues with its integral (0 here)
 * and its derivative restarted, so e jumping from y_B to y_B - y_off gives no kick. Sliding out,
 * e = -4.81 - (-4.8) = -0.01: P = -0.0018, I = -0.001 -> -4e-6, D = 0 (restarted): psi_d = +0.001804.
 * Then the estimate jumps by dy = +0.5 (e = 0.49): D = 0.3 * 0.5 / 0.1 = 1.5, P = 0.0882: above the
 * 70 deg limit with e > 0 (I kept at -0.001): psi_d = -1.2217305. Then e = 0.49 again: D = 0,
 * I = -0.001 + 0.049 = 0.048 -> 0.000192: u = 0.088392, psi_d = -0.088392. */
START_TEST(parallel_restarts_derivative)
{
    dock_sideslip_params_t p;
    dock_sideslip_state_t s;
    dock_input_t in = mk(-240.0f, -4.81f);
    dock_output_t out;
    to_slide_out(&s, &p);
    ck_assert_int_eq(p.derivative_source, DOCK_PID_D_ERROR_DIFFERENCE);
    in.current_y_mps = 0.3f;
    in.vel_y_mps = -0.1f;
    ck_assert_int_eq(dock_sideslip_step(&s, &p, &in, &out), DOCK_OK);
    ck_assert_int_eq(out.mode, DOCK_MODE_SS_PARALLEL);
    ck_assert_float_eq_tol(out.heading_ref_rad, 0.001804f, 1e-6f);
    in.y_m = -4.31f;
    ck_assert_int_eq(dock_sideslip_step(&s, &p, &in, &out), DOCK_OK);
    ck_assert_float_eq_tol(out.heading_ref_rad, -1.2217305f, 1e-6f);
    ck_assert_uint_eq(out.flags & DOCK_FLAG_OUTPUT_SATURATED, DOCK_FLAG_OUTPUT_SATURATED);
    ck_assert_int_eq(dock_sideslip_step(&s, &p, &in, &out), DOCK_OK);
    ck_assert_float_eq_tol(out.heading_ref_rad, -0.088392f, 1e-6f);
}
END_TEST

/* Change point 1 latches one sample of the PID output: settle_time_s = 0.25 s and
 * settle_rate_radps = 0.12 (band 0.12 * 0.25 = 0.03 rad), ki = 0, kd = 0.3, error_difference,
 * v_c = 0.2 (fixed offset y_off = -3), v_y = 0.
 * Step 1, y = 0.1: beta = -0.018 (first step: never counts). Steps 2, 3, y = 0.1: beta = -0.018,
 * the window opens (timer 0.1, then 0.2). Step 4, y = 0.105 (a 5 mm error): P = 0.0189,
 * D = 0.3 * 0.005 / 0.1 = 0.015: beta = -0.0339, within the band (0.0159 < 0.03): timer 0.3 >= 0.25:
 * change point 1 latches beta_1 = -0.0339, 88 % more than the -0.018 the true offset gives.
 * Step 5, y = 0.1: the slide-out holds -0.0339. */
START_TEST(change_point_1_latches_a_noisy_sample)
{
    static const float ys[5] = {0.1f, 0.1f, 0.1f, 0.105f, 0.1f};
    static const float psi[5] = {-0.018f, -0.018f, -0.018f, -0.0339f, -0.0339f};
    dock_sideslip_params_t p;
    dock_sideslip_state_t s;
    dock_output_t out;
    int k;
    ck_assert_int_eq(dock_sideslip_default_params(&p), DOCK_OK);
    p.ki_rad_per_m_s = 0.0f;
    p.settle_time_s = 0.25f;
    p.settle_rate_radps = 0.12f;
    ck_assert_int_eq(dock_sideslip_init(&s, &p), DOCK_OK);
    for (k = 0; k < 5; ++k) {
        dock_input_t in = mk(-250.0f, ys[k]);
        in.current_y_mps = 0.2f;
        ck_assert_int_eq(dock_sideslip_step(&s, &p, &in, &out), DOCK_OK);
        ck_assert_msg(fabsf(out.heading_ref_rad - psi[k]) < 1e-6f, "step %d: psi_d %.7f, expected %.7f", k + 1,
                      (double)out.heading_ref_rad, (double)psi[k]);
        ck_assert_int_eq(out.mode, (k < 3) ? DOCK_MODE_SS_CROSS_TRACK : DOCK_MODE_SS_SLIDE_OUT);
    }
    ck_assert_float_eq_tol(s.beta_hold_rad, -0.0339f, 1e-6f);
    ck_assert_float_eq(s.offset_y_m, -3.0f);
}
END_TEST

/* measured_rate: at change point 2 the PID continues with its integral (0 here: the cross-track steps were on the
 * line) and its D term reads the measured v_y: no kick from e jumping from y_B to y_B - y_off.
 * Sliding out at v_y = -0.1 m/s: e = -4.81 - (-4.8) = -0.01: P = 0.18*(-0.01) = -0.0018;
 * I = -0.01*0.1 = -0.001, ki*I = -4e-6; D = 0.3*(-0.1) = -0.03; u = -0.031804; psi_d = +0.031804.
 * Then the estimate jumps by dy = +0.5 (y = -4.31, e = 0.49) with v_y unchanged: P = 0.0882,
 * I = -0.001 + 0.049 = 0.048 -> 0.000192, D = -0.03: u = 0.058392, psi_d = -0.058392; the change
 * -0.090196 = -(0.18*0.5 + 0.004*0.049). */
START_TEST(parallel_after_change_point_2)
{
    dock_sideslip_params_t p;
    dock_sideslip_state_t s;
    dock_input_t in = mk(-240.0f, -4.81f);
    dock_output_t out;
    to_slide_out(&s, &p);
    p.derivative_source = DOCK_PID_D_MEASURED_RATE;
    ck_assert_float_eq(s.pid.integral, 0.0f);
    in.current_y_mps = 0.3f;
    in.vel_y_mps = -0.1f;
    ck_assert_int_eq(dock_sideslip_step(&s, &p, &in, &out), DOCK_OK);
    ck_assert_int_eq(out.mode, DOCK_MODE_SS_PARALLEL);
    ck_assert_float_eq_tol(out.heading_ref_rad, 0.031804f, 1e-5f);
    in.y_m = -4.31f;
    ck_assert_int_eq(dock_sideslip_step(&s, &p, &in, &out), DOCK_OK);
    ck_assert_int_eq(out.mode, DOCK_MODE_SS_PARALLEL);
    ck_assert_float_eq_tol(out.heading_ref_rad, -0.058392f, 1e-5f);
}
END_TEST

/* The slide-out does not step the PID: its integral (the crab angle) reaches the parallel phase
 * unchanged, whatever y does meanwhile. A crab built in the cross-track phase: 50 steps at
 * y = 0.4, v_y = 0: I = 50*0.04 = 2.0 m s (ki*I = 0.008 rad, below 0.9; no saturation:
 * u <= 0.072 + 0.008). */
START_TEST(slide_out_keeps_integral)
{
    dock_sideslip_params_t p;
    dock_sideslip_state_t s;
    dock_input_t in = mk(-250.0f, 0.4f);
    dock_output_t out;
    int k;
    float i_before;
    init_default(&s, &p);
    for (k = 0; k < 50; ++k) {
        ck_assert_int_eq(dock_sideslip_step(&s, &p, &in, &out), DOCK_OK);
    }
    ck_assert_int_eq(s.core.mode, DOCK_MODE_SS_CROSS_TRACK);
    ck_assert_float_eq_tol(s.pid.integral, 2.0f, 1e-4f);
    /* force the slide-out as change point 1 would leave it (y_off = -4.8) */
    s.core.mode = (int32_t)DOCK_MODE_SS_SLIDE_OUT;
    s.offset_y_m = -4.8f;
    s.beta_hold_rad = 0.1f;
    s.settle_timer_s = 0.0f;
    i_before = s.pid.integral;
    for (k = 0; k < 20; ++k) {
        in = mk(-240.0f, -0.2f * (float)k);
        in.vel_y_mps = -2.0f;
        ck_assert_int_eq(dock_sideslip_step(&s, &p, &in, &out), DOCK_OK);
        ck_assert_int_eq(out.mode, DOCK_MODE_SS_SLIDE_OUT);
        ck_assert_float_eq_tol(out.heading_ref_rad, 0.1f, 1e-7f);
    }
    ck_assert(s.pid.integral == i_before);
}
END_TEST

/* Cross-track phase, error_difference (the default): the jump is differenced. Step 1, y = 0.3:
 * P = 0.054, I = 0.03 -> 0.00012, D = 0: psi_d = -0.05412. Step 2, y = 1.1: D = 0.3 * 0.8 / 0.1 =
 * 2.4: saturated at the 70 deg limit, psi_d = -1.2217305. */
START_TEST(cross_track_position_jump_differenced)
{
    dock_sideslip_params_t p;
    dock_sideslip_state_t s;
    dock_input_t in = mk(-200.0f, 0.3f);
    dock_output_t out;
    init_default(&s, &p);
    in.vel_y_mps = 0.1f;
    ck_assert_int_eq(dock_sideslip_step(&s, &p, &in, &out), DOCK_OK);
    ck_assert_float_eq_tol(out.heading_ref_rad, -0.05412f, 1e-6f);
    in.y_m = 1.1f;
    ck_assert_int_eq(dock_sideslip_step(&s, &p, &in, &out), DOCK_OK);
    ck_assert_float_eq_tol(out.heading_ref_rad, -1.2217305f, 1e-6f);
    ck_assert_uint_eq(out.flags & DOCK_FLAG_OUTPUT_SATURATED, DOCK_FLAG_OUTPUT_SATURATED);
}
END_TEST

/* Cross-track phase, measured_rate: a jump of the y estimate with v_y unchanged moves psi_d by
 * -(kp dy + ki (y + dy) dt) only (kp = 0.18, ki = 0.004, kd = 0.3, dt = 0.1).
 * Step 1, y = 0.3, v_y = 0.1: P = 0.054, I = 0.03 -> 0.00012, D = 0.3*0.1 = 0.03:
 *   u = 0.08412 -> psi_d = -0.08412.
 * Step 2, y = 1.1 (dy = 0.8), v_y = 0.1: P = 0.198, I = 0.14 -> 0.00056, D = 0.03:
 *   u = 0.22856 -> psi_d = -0.22856 (change -0.14444; differenced: +0.3*8 = 2.4 rad more).
 * Step 3, y = 1.1, v_y = -0.4: P = 0.198, I = 0.25 -> 0.001, D = -0.12: u = 0.079. */
START_TEST(cross_track_position_jump)
{
    dock_sideslip_params_t p;
    dock_sideslip_state_t s;
    dock_input_t in = mk(-200.0f, 0.3f);
    dock_output_t out;
    init_default(&s, &p);
    p.derivative_source = DOCK_PID_D_MEASURED_RATE;
    in.vel_y_mps = 0.1f;
    ck_assert_int_eq(dock_sideslip_step(&s, &p, &in, &out), DOCK_OK);
    ck_assert_float_eq_tol(out.heading_ref_rad, -0.08412f, 1e-6f);
    in.y_m = 1.1f;
    ck_assert_int_eq(dock_sideslip_step(&s, &p, &in, &out), DOCK_OK);
    ck_assert_float_eq_tol(out.heading_ref_rad, -0.22856f, 1e-6f);
    ck_assert_uint_eq(out.flags, 0u);
    in.vel_y_mps = -0.4f;
    ck_assert_int_eq(dock_sideslip_step(&s, &p, &in, &out), DOCK_OK);
    ck_assert_float_eq_tol(out.heading_ref_rad, -0.079f, 1e-6f);
    ck_assert_int_eq(out.mode, DOCK_MODE_SS_CROSS_TRACK);
}
END_TEST

START_TEST(slide_out_timeout)
{
    dock_sideslip_params_t p;
    dock_sideslip_state_t s;
    dock_input_t in = mk(-240.0f, -1.0f);
    dock_output_t out;
    int k;
    to_slide_out(&s, &p);
    in.current_y_mps = 0.3f;
    k = steps_until_mode_change(&s, &p, &in, 1300, &out);
    /* 120 s / 0.1 s = 1200 slide-out steps; the timer must exceed 120 s: step 1201 (+-1 for float
     * accumulation) */
    ck_assert_msg(k >= 1200 && k <= 1202, "changed at %d", k);
    ck_assert_int_eq(out.mode, DOCK_MODE_SS_PARALLEL);
}
END_TEST

static Suite *sideslip_suite(void)
{
    Suite *s = suite_create("sideslip");
    TCase *tc;
    tc = tcase_create("cross_track");
    tcase_add_test(tc, cross_track_values);
    tcase_add_test(tc, cross_track_position_jump);
    tcase_add_test(tc, cross_track_position_jump_differenced);
    tcase_add_test(tc, change_point_1_latches_a_noisy_sample);
    tcase_add_loop_test(tc, change_point_1, 0, (int)(sizeof(SETTLE) / sizeof(SETTLE[0])));
    tcase_add_loop_test(tc, offset_plan, 0, (int)(sizeof(OFFSETS) / sizeof(OFFSETS[0])));
    tcase_add_loop_test(tc, offset_fixed, 0, (int)(sizeof(FIXED_OFFSETS) / sizeof(FIXED_OFFSETS[0])));
    suite_add_tcase(s, tc);
    tc = tcase_create("slide_out");
    tcase_add_test(tc, slide_out_holds_beta_and_speeds_up);
    tcase_add_loop_test(tc, change_point_2, 0, (int)(sizeof(CP2) / sizeof(CP2[0])));
    tcase_add_test(tc, parallel_after_change_point_2);
    tcase_add_test(tc, parallel_restarts_derivative);
    tcase_add_test(tc, slide_out_keeps_integral);
    tcase_add_test(tc, slide_out_timeout);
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
