/* Check suite of the touchdown alignment law (survey III-E, eqs. 9-12): its defaults, phases,
 * equations and its own state check. What every law keeps (NULLs, init marker, bad input and
 * parameters, reset) is the law contract suite (test_law_contract.c). */
#include <check.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core_test_util.h"
#include "libdock/touchdown.h"

#define SIXTY_DEG_F 1.0471976f

static dock_touchdown_params_t g_params; /* the defaults (set_defaults) */

static void set_defaults(void)
{
    ck_assert_int_eq(dock_touchdown_default_params(&g_params), DOCK_OK);
}

/* P-only cross-track (kp = 0.18 rad/m) so that beta is easy to derive by hand. */
static dock_touchdown_params_t p_only(float r_max, float k)
{
    dock_touchdown_params_t p;
    (void)dock_touchdown_default_params(&p);
    p.ki_rad_per_m_s = 0.0f;
    p.kd_rad_s_per_m = 0.0f;
    p.yaw_rate_max_radps = r_max;
    p.margin_k = k;
    return p;
}

/* ---- params ---------------------------------------------------------------------------------- */

START_TEST(defaults)
{
    dock_touchdown_params_t p;
    memset(&p, 0, sizeof p);
    ck_assert_int_eq(dock_touchdown_default_params(&p), DOCK_OK);
    ck_assert_float_eq(p.dt_s, 0.1f);
    ck_assert_float_eq(p.kp_rad_per_m, 0.18f);
    ck_assert_float_eq(p.ki_rad_per_m_s, 0.004f);
    ck_assert_float_eq(p.kd_rad_s_per_m, 0.2f);
    ck_assert_float_eq(p.integral_limit_rad, 1.0f);
    ck_assert_float_eq_tol(p.heading_limit_rad, SIXTY_DEG_F, 1e-6f);
    ck_assert_float_eq(p.yaw_rate_max_radps, 0.3f);
    ck_assert_float_eq(p.margin_k, 1.5f);
    ck_assert_int_eq(p.derivative_source, DOCK_PID_D_ERROR_DIFFERENCE); /* the printed PID */
    ck_assert_float_eq(p.derivative_filter_tau_s, 0.0f);
    ck_assert_int_eq(dock_touchdown_validate(&p), DOCK_OK);
}
END_TEST

START_TEST(corrupt_state_refused)
{
    /* The law's own part of its state check: a negative frozen distance or a non-finite crab
     * angle is refused. */
    dock_touchdown_state_t s;
    dock_output_t out;
    const dock_input_t in = core_input(-50.0f, 1.0f, 0.2f, 0.0f, 0.0f, 1.0f);
    set_defaults();
    ck_assert_int_eq(dock_touchdown_init(&s, &g_params), DOCK_OK);
    s.d_f_m = -1.0f; /* corrupt frozen distance */
    ck_assert_int_eq(dock_touchdown_step(&s, &g_params, &in, &out), DOCK_E_STATE);
    ck_assert_int_eq(dock_touchdown_init(&s, &g_params), DOCK_OK);
    s.beta_rad = INFINITY;
    ck_assert_int_eq(dock_touchdown_step(&s, &g_params, &in, &out), DOCK_E_STATE);
    ck_assert(core_output_ok(&out));
}
END_TEST

/* ---- the two phases by hand ------------------------------------------------------------------ */

/* kp = 0.18, y = 1: beta = -0.18 rad. u_dock = 1, r_max = 0.3, k = 1.5:
 * d_f = 1.5 * |(-0.18) * pi * 1 / (2 * 0.3)| = 1.5 * 0.9424778 = 1.4137167 m. */
START_TEST(phase_sequence_by_hand)
{
    const dock_touchdown_params_t p = p_only(0.3f, 1.5f);
    dock_touchdown_state_t s;
    dock_output_t out;
    dock_input_t in = core_input(-100.0f, 1.0f, 0.0f, 0.0f, 0.2f, 1.0f);
    float pid_prev;
    ck_assert_int_eq(dock_touchdown_init(&s, &p), DOCK_OK);

    /* far out: cross-track, psi_d = beta */
    ck_assert_int_eq(dock_touchdown_step(&s, &p, &in, &out), DOCK_OK);
    ck_assert_int_eq(out.mode, DOCK_MODE_TD_CROSS_TRACK);
    ck_assert_uint_eq(out.flags, DOCK_FLAG_MODE_CHANGED);
    ck_assert_float_eq_tol(out.heading_ref_rad, -0.18f, 1e-6f);
    ck_assert_float_eq_tol(s.d_f_m, 1.4137167f, 1e-5f);
    ck_assert_float_eq(out.surge_ref_mps, 1.0f);

    /* d = 1.5 > d_f: still cross-track, no mode change */
    in.x_m = -1.5f;
    ck_assert_int_eq(dock_touchdown_step(&s, &p, &in, &out), DOCK_OK);
    ck_assert_int_eq(out.mode, DOCK_MODE_TD_CROSS_TRACK);
    ck_assert_uint_eq(out.flags, 0u);
    ck_assert_float_eq_tol(out.heading_ref_rad, -0.18f, 1e-6f);

    /* d = 1.4 <= d_f: switch. s = 1.4 / 1.4137167 = 0.9902974; cos(pi s) = -0.9995354;
     * psi_d = -(-0.09)(-0.9995354) + (-0.09) = -0.1799582 (about beta: continuous) */
    in.x_m = -1.4f;
    ck_assert_int_eq(dock_touchdown_step(&s, &p, &in, &out), DOCK_OK);
    ck_assert_int_eq(out.mode, DOCK_MODE_TD_FINAL_ALIGN);
    ck_assert_uint_eq(out.flags, DOCK_FLAG_MODE_CHANGED);
    ck_assert_float_eq_tol(out.heading_ref_rad, -0.1799582f, 1e-5f);
    pid_prev = s.pid.prev_error;

    /* d = d_f / 2 = 0.7068583: cos(pi/2) = 0 -> psi_d = beta/2 = -0.09. y jumps to 5 m, which
     * would give beta = -0.9 in cross-track: beta is frozen and the PID not stepped. */
    in.x_m = -0.70685835f;
    in.y_m = 5.0f;
    ck_assert_int_eq(dock_touchdown_step(&s, &p, &in, &out), DOCK_OK);
    ck_assert_int_eq(out.mode, DOCK_MODE_TD_FINAL_ALIGN);
    ck_assert_uint_eq(out.flags, 0u);
    ck_assert_float_eq_tol(out.heading_ref_rad, -0.09f, 1e-5f);
    ck_assert_float_eq(s.pid.prev_error, pid_prev);
    ck_assert_float_eq_tol(s.beta_rad, -0.18f, 1e-6f);
    ck_assert_float_eq_tol(s.d_f_m, 1.4137167f, 1e-5f);

    /* d = 0: psi_d = -(beta/2) cos 0 + beta/2 = 0, past the station */
    in.x_m = 0.0f;
    ck_assert_int_eq(dock_touchdown_step(&s, &p, &in, &out), DOCK_OK);
    ck_assert_float_eq_tol(out.heading_ref_rad, 0.0f, 1e-7f);
    ck_assert_uint_eq(out.flags, DOCK_FLAG_PAST_STATION);

    /* d < 0: s clamped to 0: still 0 */
    in.x_m = 1.0f;
    ck_assert_int_eq(dock_touchdown_step(&s, &p, &in, &out), DOCK_OK);
    ck_assert_float_eq_tol(out.heading_ref_rad, 0.0f, 1e-7f);

    /* latched: pushed back to d = 5 > d_f, the law stays in final alignment and holds the frozen
     * beta (s clamped to 1: -(beta/2) cos(pi) + beta/2 = beta) */
    in.x_m = -5.0f;
    ck_assert_int_eq(dock_touchdown_step(&s, &p, &in, &out), DOCK_OK);
    ck_assert_int_eq(out.mode, DOCK_MODE_TD_FINAL_ALIGN);
    ck_assert_uint_eq(out.flags, 0u);
    ck_assert_float_eq_tol(out.heading_ref_rad, -0.18f, 1e-6f);

    /* reset returns to the cross-track phase on the next step */
    ck_assert_int_eq(dock_touchdown_reset(&s), DOCK_OK);
    ck_assert_int_eq(s.core.mode, DOCK_MODE_UNINIT);
    in.x_m = -100.0f;
    in.y_m = 1.0f;
    ck_assert_int_eq(dock_touchdown_step(&s, &p, &in, &out), DOCK_OK);
    ck_assert_int_eq(out.mode, DOCK_MODE_TD_CROSS_TRACK);
    ck_assert_uint_eq(out.flags, DOCK_FLAG_MODE_CHANGED);
}
END_TEST

typedef struct {
    const char *what;
    float u_dock, r_max, k, x;
    int32_t mode;
} df_case_t;

/* d_f with other numbers: y = 1 -> beta = -0.18; u_dock = 0.3, r_max = 0.15, k = 2:
 * d_f = 2 * 0.18 * pi * 0.3 / (2 * 0.15) = 2 * 0.5654867 = 1.1309734 m. Both sides of it. */
static const df_case_t DF_CASES[] = {
    {"d = 1.14 > d_f", 0.3f, 0.15f, 2.0f, -1.14f, DOCK_MODE_TD_CROSS_TRACK},
    {"d = 1.12 < d_f", 0.3f, 0.15f, 2.0f, -1.12f, DOCK_MODE_TD_FINAL_ALIGN},
    /* k = 1, u_dock = 1, r_max = 0.3: d_f = 0.9424778 */
    {"k = 1: d = 0.95 > d_f", 1.0f, 0.3f, 1.0f, -0.95f, DOCK_MODE_TD_CROSS_TRACK},
    {"k = 1: d = 0.94 < d_f", 1.0f, 0.3f, 1.0f, -0.94f, DOCK_MODE_TD_FINAL_ALIGN},
    /* behind the station at the first step: d < 0 <= d_f: straight to final alignment */
    {"first step past the station", 1.0f, 0.3f, 1.5f, 0.3f, DOCK_MODE_TD_FINAL_ALIGN},
};

START_TEST(switch_distance)
{
    const df_case_t *c = &DF_CASES[_i];
    const dock_touchdown_params_t p = p_only(c->r_max, c->k);
    dock_touchdown_state_t s;
    dock_output_t out;
    const dock_input_t in = core_input(c->x, 1.0f, 0.0f, 0.0f, 0.0f, c->u_dock);
    ck_assert_int_eq(dock_touchdown_init(&s, &p), DOCK_OK);
    ck_assert_int_eq(dock_touchdown_step(&s, &p, &in, &out), DOCK_OK);
    ck_assert_msg(out.mode == c->mode, "%s: mode %d (d_f %g)", c->what, (int)out.mode, (double)s.d_f_m);
    ck_assert_uint_eq(out.flags & DOCK_FLAG_MODE_CHANGED, DOCK_FLAG_MODE_CHANGED);
    ck_assert(core_output_ok(&out));
}
END_TEST

START_TEST(zero_crab_angle)
{
    /* on the centre line, beta = 0 -> d_f = 0: cross-track until d <= 0, then psi_d = 0 (d_f
     * below DOCK_TOUCHDOWN_MIN_DF_M: nothing to align, no division by zero) */
    const dock_touchdown_params_t p = p_only(0.3f, 1.5f);
    dock_touchdown_state_t s;
    dock_output_t out;
    dock_input_t in = core_input(-0.0005f, 0.0f, 0.0f, 0.0f, 0.0f, 1.0f);
    ck_assert_int_eq(dock_touchdown_init(&s, &p), DOCK_OK);
    ck_assert_int_eq(dock_touchdown_step(&s, &p, &in, &out), DOCK_OK);
    ck_assert_int_eq(out.mode, DOCK_MODE_TD_CROSS_TRACK);
    ck_assert_float_eq(out.heading_ref_rad, 0.0f);
    in.x_m = 0.0f;
    ck_assert_int_eq(dock_touchdown_step(&s, &p, &in, &out), DOCK_OK);
    ck_assert_int_eq(out.mode, DOCK_MODE_TD_FINAL_ALIGN);
    ck_assert_uint_eq(out.flags, DOCK_FLAG_MODE_CHANGED | DOCK_FLAG_PAST_STATION);
    ck_assert_float_eq(out.heading_ref_rad, 0.0f);
    ck_assert_float_eq(s.d_f_m, 0.0f);
}
END_TEST

START_TEST(cosine_profile)
{
    /* Over the final alignment psi_d runs monotonically from beta to 0 and matches eq. 10 at
     * quarter points: s = 0.75: -(b/2)cos(3pi/4) + b/2 = b (1 + 0.7071068)/2 = 0.8535534 b;
     * s = 0.25: b (1 - 0.7071068)/2 = 0.1464466 b (b = -0.18, tolerance 1e-5 rad). */
    const dock_touchdown_params_t p = p_only(0.3f, 1.5f);
    const float d_f = 1.4137167f;
    dock_touchdown_state_t s;
    dock_output_t out;
    dock_input_t in = core_input(-1.4f, 1.0f, 0.0f, 0.0f, 0.0f, 1.0f);
    float prev = -1.0f;
    int k;
    ck_assert_int_eq(dock_touchdown_init(&s, &p), DOCK_OK);
    ck_assert_int_eq(dock_touchdown_step(&s, &p, &in, &out), DOCK_OK);
    ck_assert_int_eq(out.mode, DOCK_MODE_TD_FINAL_ALIGN);
    in.x_m = -0.75f * d_f;
    ck_assert_int_eq(dock_touchdown_step(&s, &p, &in, &out), DOCK_OK);
    ck_assert_float_eq_tol(out.heading_ref_rad, -0.18f * 0.8535534f, 1e-5f);
    in.x_m = -0.25f * d_f;
    ck_assert_int_eq(dock_touchdown_step(&s, &p, &in, &out), DOCK_OK);
    ck_assert_float_eq_tol(out.heading_ref_rad, -0.18f * 0.1464466f, 1e-5f);
    for (k = 140; k >= 0; --k) {
        in.x_m = -0.01f * (float)k;
        ck_assert_int_eq(dock_touchdown_step(&s, &p, &in, &out), DOCK_OK);
        ck_assert(out.heading_ref_rad >= prev - 1e-7f);
        ck_assert(out.heading_ref_rad <= 0.0f);
        prev = out.heading_ref_rad;
    }
}
END_TEST

START_TEST(pid_anti_windup_in_cross_track)
{
    /* defaults: 100 steps at y = 50 m saturate beta at -60 deg without integrating */
    dock_touchdown_state_t s;
    dock_output_t out;
    const dock_input_t in = core_input(-250.0f, 50.0f, 0.0f, 0.0f, 0.0f, 1.0f);
    int k;
    set_defaults();
    ck_assert_int_eq(dock_touchdown_init(&s, &g_params), DOCK_OK);
    for (k = 0; k < 100; ++k) {
        ck_assert_int_eq(dock_touchdown_step(&s, &g_params, &in, &out), DOCK_OK);
        ck_assert_float_eq_tol(out.heading_ref_rad, -SIXTY_DEG_F, 1e-6f);
    }
    ck_assert_uint_eq(out.flags & (DOCK_FLAG_OUTPUT_SATURATED | DOCK_FLAG_INTEGRATOR_LIMITED),
                      DOCK_FLAG_OUTPUT_SATURATED | DOCK_FLAG_INTEGRATOR_LIMITED);
    ck_assert_float_eq(s.pid.integral, 0.0f);
}
END_TEST

/* The latch (eqs. 10-12) on a hand-made noisy input. P and D only (kp = 0.18, ki = 0, kd = 0.2,
 * r_max = 0.3, k = 1.5, u_dock = 1, dt = 0.1), v_y = 0, the true offset 0.3 m held:
 * Step 1, x = -10, y = 0.3: D = 0 (first step): beta = -0.054, d_f = 1.5 |0.054 pi / 0.6|
 *   = 0.424115 m < d = 10: cross-track, psi_d = -0.054.
 * Step 2, x = -2, y = 0.3: D = 0: the same beta and d_f, d = 2: cross-track.
 * Step 3, x = -1, y = 0.4 (one fix 0.1 m off): P = 0.072, D = 0.2 * 0.1 / 0.1 = 0.2: beta = -0.272,
 *   d_f = 1.5 * 0.272 pi / 0.6 = 2.136283 m >= d = 1: the law switches on this sample and
 *   freezes beta = -0.272 (five times the -0.054 the true offset asks) and d_f = 2.136283 (without
 *   the error d_f = 0.424 m: the switch would come 1.7 m later).
 *   psi_d = -(beta/2) cos(pi s) + beta/2, s = 1 / 2.136283 = 0.468103: psi_d = -0.122394.
 * Step 4, x = -0.5, y = 0.3 (the error gone): the PID is not stepped, beta stays -0.272:
 *   s = 0.234051, psi_d = -0.035138.
 * With derivative_source = measured_rate the same fix gives beta = -0.072 (P only: v_y = 0), so
 *   d_f = 0.565487 < 1: no switch at step 3. */
START_TEST(latch_freezes_a_noisy_sample)
{
    static const float xs[4] = {-10.0f, -2.0f, -1.0f, -0.5f};
    static const float ys[4] = {0.3f, 0.3f, 0.4f, 0.3f};
    static const float psi[4] = {-0.054f, -0.054f, -0.122394f, -0.035138f};
    dock_touchdown_params_t p = p_only(0.3f, 1.5f);
    dock_touchdown_state_t s;
    dock_output_t out;
    int k;
    p.kd_rad_s_per_m = 0.2f;
    ck_assert_int_eq(dock_touchdown_init(&s, &p), DOCK_OK);
    for (k = 0; k < 4; ++k) {
        const dock_input_t in = core_input(xs[k], ys[k], 0.0f, 0.0f, 0.0f, 1.0f);
        ck_assert_int_eq(dock_touchdown_step(&s, &p, &in, &out), DOCK_OK);
        ck_assert_msg(fabsf(out.heading_ref_rad - psi[k]) < 1e-5f, "step %d: psi_d %.7f, expected %.7f", k + 1,
                      (double)out.heading_ref_rad, (double)psi[k]);
        ck_assert_int_eq(out.mode, (k < 2) ? DOCK_MODE_TD_CROSS_TRACK : DOCK_MODE_TD_FINAL_ALIGN);
        if (k >= 2) {
            ck_assert_float_eq_tol(s.beta_rad, -0.272f, 1e-6f);
            ck_assert_float_eq_tol(s.d_f_m, 2.136283f, 1e-5f);
        }
    }
    /* measured_rate: the same fix does not switch */
    p.derivative_source = DOCK_PID_D_MEASURED_RATE;
    ck_assert_int_eq(dock_touchdown_init(&s, &p), DOCK_OK);
    for (k = 0; k < 3; ++k) {
        const dock_input_t in = core_input(xs[k], ys[k], 0.0f, 0.0f, 0.0f, 1.0f);
        ck_assert_int_eq(dock_touchdown_step(&s, &p, &in, &out), DOCK_OK);
        ck_assert_int_eq(out.mode, DOCK_MODE_TD_CROSS_TRACK);
    }
    ck_assert_float_eq_tol(s.beta_rad, -0.072f, 1e-6f);
    ck_assert_float_eq_tol(s.d_f_m, 0.565487f, 1e-5f);
}
END_TEST

/* measured_rate: in the cross-track phase the D term is kd * v_y (measured), so a jump of the y estimate with v_y
 * unchanged moves beta by -(kp dy + ki (y + dy) dt) only. Defaults kp = 0.18, ki = 0.004,
 * kd = 0.2, dt = 0.1, far from the station (x = -150: d = 150 >> d_f).
 * Step 1, y = 0.3, v_y = 0.1: P = 0.054, I = 0.03 -> 0.00012, D = 0.02: beta = -0.07412.
 * Step 2, y = 1.1 (dy = 0.8), v_y = 0.1: P = 0.198, I = 0.14 -> 0.00056, D = 0.02:
 *   beta = -0.21856 (change -0.14444 = -(0.18*0.8 + 0.004*0.11); a differenced D would have added
 *   0.2*0.8/0.1 = 1.6 rad and saturated at -60 deg). d_f = 1.5*0.21856*pi*1/(2*0.3) = 1.716573 m.
 * Step 3, y = 1.1, v_y = -0.4: P = 0.198, I = 0.25 -> 0.001, D = -0.08: beta = -0.119. */
START_TEST(position_jump_no_derivative_spike)
{
    dock_touchdown_state_t s;
    dock_output_t out;
    dock_input_t in = core_input(-150.0f, 0.3f, 0.0f, 0.0f, 0.0f, 1.0f);
    set_defaults();
    g_params.derivative_source = DOCK_PID_D_MEASURED_RATE;
    in.vel_y_mps = 0.1f;
    ck_assert_int_eq(dock_touchdown_init(&s, &g_params), DOCK_OK);
    ck_assert_int_eq(dock_touchdown_step(&s, &g_params, &in, &out), DOCK_OK);
    ck_assert_int_eq(out.mode, DOCK_MODE_TD_CROSS_TRACK);
    ck_assert_float_eq_tol(out.heading_ref_rad, -0.07412f, 1e-6f);
    in.y_m = 1.1f;
    ck_assert_int_eq(dock_touchdown_step(&s, &g_params, &in, &out), DOCK_OK);
    ck_assert_float_eq_tol(out.heading_ref_rad, -0.21856f, 1e-6f);
    ck_assert_float_eq_tol(s.beta_rad, -0.21856f, 1e-6f);
    ck_assert_float_eq_tol(s.d_f_m, 1.716573f, 1e-5f);
    ck_assert_uint_eq(out.flags, 0u);
    in.vel_y_mps = -0.4f;
    ck_assert_int_eq(dock_touchdown_step(&s, &g_params, &in, &out), DOCK_OK);
    ck_assert_float_eq_tol(out.heading_ref_rad, -0.119f, 1e-6f);
    ck_assert_int_eq(out.mode, DOCK_MODE_TD_CROSS_TRACK);
}
END_TEST

/* Crosses the switch at seq[3] (beta about -0.05 rad with the default PID, d_f about 0.4 m). */
static void sequence(dock_input_t seq[6])
{
    seq[0] = core_input(-100.0f, 0.3f, 0.1f, 0.0f, 0.2f, 1.0f);
    seq[1] = core_input(-99.0f, 0.25f, -0.2f, 0.0f, 0.2f, 1.0f);
    seq[2] = core_input(-3.0f, 0.28f, -0.3f, 0.0f, 0.2f, 1.0f);
    seq[3] = core_input(-0.1f, 0.3f, -0.1f, 0.0f, 0.2f, 1.0f);
    seq[4] = core_input(-0.05f, 0.3f, 0.0f, 0.0f, 0.2f, 1.0f);
    seq[5] = core_input(0.5f, 0.2f, 0.0f, 0.0f, 0.2f, 1.0f);
}

START_TEST(sequence_switches)
{
    dock_touchdown_state_t s;
    dock_input_t seq[6];
    dock_output_t out;
    int k;
    sequence(seq);
    set_defaults();
    ck_assert_int_eq(dock_touchdown_init(&s, &g_params), DOCK_OK);
    for (k = 0; k < 6; ++k) {
        ck_assert_int_eq(dock_touchdown_step(&s, &g_params, &seq[k], &out), DOCK_OK);
        ck_assert_int_eq(out.mode, (k < 3) ? DOCK_MODE_TD_CROSS_TRACK : DOCK_MODE_TD_FINAL_ALIGN);
    }
}
END_TEST

static Suite *touchdown_suite(void)
{
    Suite *s = suite_create("touchdown");
    TCase *tc;

    tc = tcase_create("params");
    tcase_add_test(tc, defaults);
    suite_add_tcase(s, tc);

    tc = tcase_create("state_check");
    tcase_add_test(tc, corrupt_state_refused);
    suite_add_tcase(s, tc);

    tc = tcase_create("phases_eqs_9_12");
    tcase_add_test(tc, phase_sequence_by_hand);
    tcase_add_loop_test(tc, switch_distance, 0, (int)(sizeof(DF_CASES) / sizeof(DF_CASES[0])));
    tcase_add_test(tc, zero_crab_angle);
    tcase_add_test(tc, cosine_profile);
    suite_add_tcase(s, tc);

    tc = tcase_create("anti_windup");
    tcase_add_test(tc, pid_anti_windup_in_cross_track);
    tcase_add_test(tc, position_jump_no_derivative_spike);
    tcase_add_test(tc, latch_freezes_a_noisy_sample);
    suite_add_tcase(s, tc);

    tc = tcase_create("sequence");
    tcase_add_test(tc, sequence_switches);
    suite_add_tcase(s, tc);
    return s;
}

int main(void)
{
    SRunner *sr = srunner_create(touchdown_suite());
    int failed;
    srunner_run_all(sr, CK_NORMAL);
    failed = srunner_ntests_failed(sr);
    srunner_free(sr);
    return (failed == 0) ? EXIT_SUCCESS : EXIT_FAILURE;
}
