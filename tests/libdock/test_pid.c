/* Check suite of dock_pid (PID with clamped / conditional integrator and output saturation; D term
 * from the error difference, dock_pid_step, or from a measured rate, dock_pid_step_rate). */
#include <check.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "libdock/dock_pid.h"

static dock_pid_params_t pid_params(float kp, float ki, float kd, float ilim, float olim)
{
    dock_pid_params_t p;
    p.kp = kp;
    p.ki = ki;
    p.kd = kd;
    p.integral_limit = ilim;
    p.output_limit = olim;
    return p;
}

/* ---- validate -------------------------------------------------------------------------------- */

typedef struct {
    const char *what;
    dock_pid_params_t p;
    dock_status_t expect;
} validate_case_t;

static const validate_case_t VALIDATE_CASES[] = {
    {"valid", {1.0f, 0.1f, 0.5f, 0.3f, 1.0f}, DOCK_OK},
    {"all gains and integral limit zero", {0.0f, 0.0f, 0.0f, 0.0f, 1.0f}, DOCK_OK},
    {"kp NaN", {NAN, 0.1f, 0.5f, 0.3f, 1.0f}, DOCK_E_PARAM_NONFINITE},
    {"ki Inf", {1.0f, INFINITY, 0.5f, 0.3f, 1.0f}, DOCK_E_PARAM_NONFINITE},
    {"kd NaN", {1.0f, 0.1f, NAN, 0.3f, 1.0f}, DOCK_E_PARAM_NONFINITE},
    {"integral limit -Inf", {1.0f, 0.1f, 0.5f, -INFINITY, 1.0f}, DOCK_E_PARAM_NONFINITE},
    {"output limit NaN", {1.0f, 0.1f, 0.5f, 0.3f, NAN}, DOCK_E_PARAM_NONFINITE},
    {"kp negative", {-1.0f, 0.1f, 0.5f, 0.3f, 1.0f}, DOCK_E_PARAM_RANGE},
    {"ki negative", {1.0f, -0.1f, 0.5f, 0.3f, 1.0f}, DOCK_E_PARAM_RANGE},
    {"kd negative", {1.0f, 0.1f, -0.5f, 0.3f, 1.0f}, DOCK_E_PARAM_RANGE},
    {"integral limit negative", {1.0f, 0.1f, 0.5f, -0.3f, 1.0f}, DOCK_E_PARAM_RANGE},
    {"output limit zero", {1.0f, 0.1f, 0.5f, 0.3f, 0.0f}, DOCK_E_PARAM_RANGE},
    {"output limit negative", {1.0f, 0.1f, 0.5f, 0.3f, -1.0f}, DOCK_E_PARAM_RANGE},
};

START_TEST(validate_table)
{
    const validate_case_t *c = &VALIDATE_CASES[_i];
    ck_assert_msg(dock_pid_validate(&c->p) == c->expect, "%s", c->what);
}
END_TEST

START_TEST(validate_null)
{
    ck_assert_int_eq(dock_pid_validate(NULL), DOCK_E_NULL);
}
END_TEST

/* ---- reset ----------------------------------------------------------------------------------- */

START_TEST(reset_zeroes)
{
    dock_pid_state_t s;
    s.integral = 5.0f;
    s.prev_error = -2.0f;
    s.has_prev = 1u;
    ck_assert_int_eq(dock_pid_reset(&s), DOCK_OK);
    ck_assert_float_eq(s.integral, 0.0f);
    ck_assert_float_eq(s.prev_error, 0.0f);
    ck_assert_uint_eq(s.has_prev, 0u);
    ck_assert_int_eq(dock_pid_reset(NULL), DOCK_E_NULL);
}
END_TEST

/* ---- P, I, D terms by hand (tolerance 1e-6 unless stated) ------------------------------------ */

START_TEST(proportional)
{
    const dock_pid_params_t p = pid_params(2.0f, 0.0f, 0.0f, 0.0f, 10.0f);
    dock_pid_state_t s;
    float u = 0.0f;
    uint32_t f = 0u;
    (void)dock_pid_reset(&s);
    ck_assert_int_eq(dock_pid_step(&s, &p, 0.3f, 0.1f, &u, &f), DOCK_OK);
    ck_assert_float_eq_tol(u, 0.6f, 1e-6f); /* 2 * 0.3 */
    ck_assert_uint_eq(f, 0u);
    ck_assert_int_eq(dock_pid_step(&s, &p, -1.25f, 0.1f, &u, &f), DOCK_OK);
    ck_assert_float_eq_tol(u, -2.5f, 1e-6f); /* 2 * -1.25 */
    ck_assert_float_eq(s.integral, 0.0f); /* ki = 0: I held at 0 */
}
END_TEST

START_TEST(integral)
{
    /* ki = 0.5, e = 1, dt = 0.1: I = 0.1, 0.2, 0.3 -> u = 0.05, 0.10, 0.15 */
    const dock_pid_params_t p = pid_params(0.0f, 0.5f, 0.0f, 10.0f, 10.0f);
    const float expect[3] = {0.05f, 0.10f, 0.15f};
    dock_pid_state_t s;
    int k;
    (void)dock_pid_reset(&s);
    for (k = 0; k < 3; ++k) {
        float u = 0.0f;
        ck_assert_int_eq(dock_pid_step(&s, &p, 1.0f, 0.1f, &u, NULL), DOCK_OK);
        ck_assert_float_eq_tol(u, expect[k], 1e-6f);
    }
    ck_assert_float_eq_tol(s.integral, 0.3f, 1e-6f);
}
END_TEST

START_TEST(derivative)
{
    /* kd = 1, dt = 0.1: first step D = 0 (no previous error); then (1.5 - 1)/0.1 = 5. */
    const dock_pid_params_t p = pid_params(0.0f, 0.0f, 1.0f, 0.0f, 10.0f);
    dock_pid_state_t s;
    float u = 99.0f;
    (void)dock_pid_reset(&s);
    ck_assert_int_eq(dock_pid_step(&s, &p, 1.0f, 0.1f, &u, NULL), DOCK_OK);
    ck_assert_float_eq(u, 0.0f);
    ck_assert_int_eq(dock_pid_step(&s, &p, 1.5f, 0.1f, &u, NULL), DOCK_OK);
    ck_assert_float_eq_tol(u, 5.0f, 1e-5f);
    ck_assert_int_eq(dock_pid_step(&s, &p, 1.5f, 0.1f, &u, NULL), DOCK_OK);
    ck_assert_float_eq_tol(u, 0.0f, 1e-6f);
}
END_TEST

START_TEST(pid_sum)
{
    /* kp = 1, ki = 0.2, kd = 0.5, dt = 0.5. Step 1, e = 2: P = 2, I = 1 -> 0.2, D = 0: u = 2.2.
     * Step 2, e = 1: P = 1, I = 1.5 -> 0.3, D = 0.5 * (1 - 2) / 0.5 = -1: u = 0.3. */
    const dock_pid_params_t p = pid_params(1.0f, 0.2f, 0.5f, 5.0f, 10.0f);
    dock_pid_state_t s;
    float u = 0.0f;
    (void)dock_pid_reset(&s);
    ck_assert_int_eq(dock_pid_step(&s, &p, 2.0f, 0.5f, &u, NULL), DOCK_OK);
    ck_assert_float_eq_tol(u, 2.2f, 1e-6f);
    ck_assert_int_eq(dock_pid_step(&s, &p, 1.0f, 0.5f, &u, NULL), DOCK_OK);
    ck_assert_float_eq_tol(u, 0.3f, 1e-6f);
}
END_TEST

/* ---- dock_pid_step_rate: D = kd * error_rate (tolerance 1e-6 unless stated) -------------------- */

START_TEST(rate_terms_by_hand)
{
    /* kp = 1, ki = 0.2, kd = 0.5, dt = 0.5 (pid_sum's gains).
     * Step 1, e = 2, rate = -1: P = 2, I = 2*0.5 = 1 -> 0.2*1 = 0.2, D = 0.5*(-1) = -0.5:
     *   u = 2 + 0.2 - 0.5 = 1.7 (the differencing step gives D = 0 on its first step: 2.2).
     * Step 2, e = 1, rate = 3: P = 1, I = 1 + 0.5 = 1.5 -> 0.3, D = 0.5*3 = 1.5: u = 2.8
     *   (differencing: 0.5*(1 - 2)/0.5 = -1, u = 0.3). */
    const dock_pid_params_t p = pid_params(1.0f, 0.2f, 0.5f, 5.0f, 10.0f);
    dock_pid_state_t s;
    float u = 0.0f;
    uint32_t f = 0u;
    (void)dock_pid_reset(&s);
    ck_assert_int_eq(dock_pid_step_rate(&s, &p, 2.0f, -1.0f, 0.5f, &u, &f), DOCK_OK);
    ck_assert_float_eq_tol(u, 1.7f, 1e-6f);
    ck_assert_float_eq_tol(s.integral, 1.0f, 1e-6f);
    ck_assert_int_eq(dock_pid_step_rate(&s, &p, 1.0f, 3.0f, 0.5f, &u, &f), DOCK_OK);
    ck_assert_float_eq_tol(u, 2.8f, 1e-6f);
    ck_assert_float_eq_tol(s.integral, 1.5f, 1e-6f);
    ck_assert_uint_eq(f, 0u);
}
END_TEST

START_TEST(rate_ignores_error_history)
{
    /* kd only, kd = 2.5, rate = 0.4 at every step: D = 2.5*0.4 = 1.0 whatever the errors are,
     * from the first step on (errors 1, 5, -3, 1e5, 1e5: their differences / 0.1 s would be
     * 40, -80, 1e6, 0). */
    const dock_pid_params_t p = pid_params(0.0f, 0.0f, 2.5f, 0.0f, 10.0f);
    const float errors[5] = {1.0f, 5.0f, -3.0f, 1.0e5f, 1.0e5f};
    dock_pid_state_t s;
    int k;
    (void)dock_pid_reset(&s);
    for (k = 0; k < 5; ++k) {
        float u = 99.0f;
        ck_assert_int_eq(dock_pid_step_rate(&s, &p, errors[k], 0.4f, 0.1f, &u, NULL), DOCK_OK);
        ck_assert_float_eq_tol(u, 1.0f, 1e-6f);
        /* the previous error is still kept, for a later dock_pid_step */
        ck_assert(s.prev_error == errors[k]);
        ck_assert_uint_eq(s.has_prev, 1u);
    }
    /* zero rate: D = 0 even right after the errors jumped (from 1e5 to 0) */
    {
        float u = 99.0f;
        ck_assert_int_eq(dock_pid_step_rate(&s, &p, 0.0f, 0.0f, 0.1f, &u, NULL), DOCK_OK);
        ck_assert_float_eq(u, 0.0f);
    }
    /* a later dock_pid_step differences from the last error (0): 2.5*(0.3 - 0)/0.1 = 7.5 */
    {
        float u = 0.0f;
        ck_assert_int_eq(dock_pid_step(&s, &p, 0.3f, 0.1f, &u, NULL), DOCK_OK);
        ck_assert_float_eq_tol(u, 7.5f, 1e-5f);
    }
}
END_TEST

START_TEST(rate_same_history_free_output)
{
    /* Two states, one fresh and one after 30 steps of other errors (ki = 0, so only P and D are
     * left): the same (e, rate) gives the same u. kp = 0.18, kd = 0.2: e = 1.1, rate = 0.1:
     * u = 0.198 + 0.02 = 0.218. */
    const dock_pid_params_t p = pid_params(0.18f, 0.0f, 0.2f, 0.0f, 1.0f);
    dock_pid_state_t fresh;
    dock_pid_state_t used;
    float u1 = 0.0f;
    float u2 = 0.0f;
    int k;
    (void)dock_pid_reset(&fresh);
    (void)dock_pid_reset(&used);
    for (k = 0; k < 30; ++k) {
        float u = 0.0f;
        ck_assert_int_eq(dock_pid_step_rate(&used, &p, (float)(k % 7) - 3.0f, -0.2f, 0.1f, &u,
                                            NULL),
                         DOCK_OK);
    }
    ck_assert_int_eq(dock_pid_step_rate(&fresh, &p, 1.1f, 0.1f, 0.1f, &u1, NULL), DOCK_OK);
    ck_assert_int_eq(dock_pid_step_rate(&used, &p, 1.1f, 0.1f, 0.1f, &u2, NULL), DOCK_OK);
    ck_assert_float_eq_tol(u1, 0.218f, 1e-6f);
    ck_assert(u1 == u2);
}
END_TEST

START_TEST(rate_matches_difference_step)
{
    /* Shared code: fed error_rate = (e_k - e_{k-1}) / dt (0 on the first step), dock_pid_step_rate
     * follows dock_pid_step step for step, saturation and anti-windup included (kp = 1, ki = 1,
     * kd = 0.5, |ki I| <= 0.3, |u| <= 1, dt = 0.1). Tolerance: the rate is rounded once more. */
    const dock_pid_params_t p = pid_params(1.0f, 1.0f, 0.5f, 0.3f, 1.0f);
    const float errors[8] = {0.2f, 0.9f, 2.0f, 2.0f, -0.5f, -1.5f, 0.1f, 0.1f};
    dock_pid_state_t a;
    dock_pid_state_t b;
    float prev = 0.0f;
    int k;
    (void)dock_pid_reset(&a);
    (void)dock_pid_reset(&b);
    for (k = 0; k < 8; ++k) {
        float ua = 0.0f;
        float ub = 0.0f;
        uint32_t fa = 0u;
        uint32_t fb = 0u;
        const float rate = (k == 0) ? 0.0f : ((errors[k] - prev) / 0.1f);
        ck_assert_int_eq(dock_pid_step(&a, &p, errors[k], 0.1f, &ua, &fa), DOCK_OK);
        ck_assert_int_eq(dock_pid_step_rate(&b, &p, errors[k], rate, 0.1f, &ub, &fb), DOCK_OK);
        ck_assert_msg(fabsf(ua - ub) <= 1e-6f, "step %d: %g vs %g", k, (double)ua, (double)ub);
        ck_assert_uint_eq(fa, fb);
        ck_assert_float_eq_tol(a.integral, b.integral, 1e-7f);
        prev = errors[k];
    }
}
END_TEST

START_TEST(rate_conditional_integration)
{
    /* kp = 1, ki = 1, kd = 1, |u| <= 1, dt = 0.1.
     * e = 0.5, rate = 2: u = 0.5 + 0.05 + 2 = 2.55 > 1 with e > 0: I stays 0, u = 2.5 -> 1,
     *   both flags.
     * e = 0.5, rate = -5: u = 0.5 + 0.05 - 5 = -4.45: saturated, but against e: I = 0.05 is
     *   integrated, u = -1, only OUTPUT_SATURATED.
     * e = 0.5, rate = 0: I = 0.1: u = 0.5 + 0.1 = 0.6, no flag. */
    const dock_pid_params_t p = pid_params(1.0f, 1.0f, 1.0f, 10.0f, 1.0f);
    dock_pid_state_t s;
    float u = 0.0f;
    uint32_t f = 0u;
    (void)dock_pid_reset(&s);
    ck_assert_int_eq(dock_pid_step_rate(&s, &p, 0.5f, 2.0f, 0.1f, &u, &f), DOCK_OK);
    ck_assert_float_eq(u, 1.0f);
    ck_assert_uint_eq(f, DOCK_FLAG_INTEGRATOR_LIMITED | DOCK_FLAG_OUTPUT_SATURATED);
    ck_assert_float_eq(s.integral, 0.0f);
    f = 0u;
    ck_assert_int_eq(dock_pid_step_rate(&s, &p, 0.5f, -5.0f, 0.1f, &u, &f), DOCK_OK);
    ck_assert_float_eq(u, -1.0f);
    ck_assert_uint_eq(f, DOCK_FLAG_OUTPUT_SATURATED);
    ck_assert_float_eq_tol(s.integral, 0.05f, 1e-7f);
    f = 0u;
    ck_assert_int_eq(dock_pid_step_rate(&s, &p, 0.5f, 0.0f, 0.1f, &u, &f), DOCK_OK);
    ck_assert_float_eq_tol(u, 0.6f, 1e-6f);
    ck_assert_uint_eq(f, 0u);
}
END_TEST

START_TEST(rate_integral_clamp)
{
    /* ki = 1, |ki I| <= 0.25, e = 1, rate = 0, dt = 0.1: I = 0.1, 0.2, then clamped at 0.25 */
    const dock_pid_params_t p = pid_params(0.0f, 1.0f, 0.0f, 0.25f, 10.0f);
    dock_pid_state_t s;
    float u = 0.0f;
    uint32_t f = 0u;
    int k;
    (void)dock_pid_reset(&s);
    for (k = 0; k < 3; ++k) {
        f = 0u;
        ck_assert_int_eq(dock_pid_step_rate(&s, &p, 1.0f, 0.0f, 0.1f, &u, &f), DOCK_OK);
    }
    ck_assert_float_eq_tol(u, 0.25f, 1e-6f);
    ck_assert_uint_eq(f, DOCK_FLAG_INTEGRATOR_LIMITED);
}
END_TEST

START_TEST(rate_extreme_values_stay_finite)
{
    /* kd * rate = 3e38 * 1e6 overflows float: the D term is clamped to 1e30, u to 1. */
    const dock_pid_params_t p = pid_params(3.0e38f, 3.0e38f, 3.0e38f, 3.0e38f, 1.0f);
    dock_pid_state_t s;
    float u = 0.0f;
    (void)dock_pid_reset(&s);
    ck_assert_int_eq(dock_pid_step_rate(&s, &p, 0.0f, 1.0e6f, 0.1f, &u, NULL), DOCK_OK);
    ck_assert(isfinite(u) && (u == 1.0f));
    ck_assert_int_eq(dock_pid_step_rate(&s, &p, 1.0e6f, -1.0e6f, 1.0e-30f, &u, NULL), DOCK_OK);
    ck_assert(isfinite(u) && (fabsf(u) <= 1.0f));
    ck_assert(isfinite(s.integral));
}
END_TEST

/* ---- anti-windup ----------------------------------------------------------------------------- */

START_TEST(integral_clamp)
{
    /* ki = 1, |ki I| <= 0.25, e = 1, dt = 0.1: I = 0.1, 0.2, then 0.3 -> clamped to 0.25. */
    const dock_pid_params_t p = pid_params(0.0f, 1.0f, 0.0f, 0.25f, 10.0f);
    dock_pid_state_t s;
    float u = 0.0f;
    uint32_t f = 0u;
    int k;
    (void)dock_pid_reset(&s);
    for (k = 0; k < 2; ++k) {
        f = 0u;
        ck_assert_int_eq(dock_pid_step(&s, &p, 1.0f, 0.1f, &u, &f), DOCK_OK);
        ck_assert_uint_eq(f & DOCK_FLAG_INTEGRATOR_LIMITED, 0u);
    }
    ck_assert_float_eq_tol(u, 0.2f, 1e-6f);
    for (k = 0; k < 20; ++k) {
        f = 0u;
        ck_assert_int_eq(dock_pid_step(&s, &p, 1.0f, 0.1f, &u, &f), DOCK_OK);
        ck_assert_uint_eq(f & DOCK_FLAG_INTEGRATOR_LIMITED, DOCK_FLAG_INTEGRATOR_LIMITED);
        ck_assert_float_eq_tol(u, 0.25f, 1e-6f);
    }
    /* the other side: e = -1 drives I to -0.25 */
    for (k = 0; k < 10; ++k) {
        ck_assert_int_eq(dock_pid_step(&s, &p, -1.0f, 0.1f, &u, NULL), DOCK_OK);
    }
    ck_assert_float_eq_tol(u, -0.25f, 1e-6f);
    ck_assert_float_eq_tol(s.integral, -0.25f, 1e-6f);
}
END_TEST

START_TEST(conditional_integration)
{
    /* kp = 1, ki = 1, |u| <= 1, dt = 0.1. e = 2: unsaturated 2 + 0.2 > 1 with e > 0, so I stays 0
     * and u = clamp(2) = 1 (both flags). */
    const dock_pid_params_t p = pid_params(1.0f, 1.0f, 0.0f, 10.0f, 1.0f);
    dock_pid_state_t s;
    float u = 0.0f;
    uint32_t f = 0u;
    int k;
    (void)dock_pid_reset(&s);
    for (k = 0; k < 50; ++k) {
        f = 0u;
        ck_assert_int_eq(dock_pid_step(&s, &p, 2.0f, 0.1f, &u, &f), DOCK_OK);
        ck_assert_float_eq(u, 1.0f);
        ck_assert_uint_eq(f, DOCK_FLAG_INTEGRATOR_LIMITED | DOCK_FLAG_OUTPUT_SATURATED);
    }
    ck_assert_float_eq(s.integral, 0.0f); /* no windup */
    /* Back inside: e = 0.5: P = 0.5, I = 0.05: u = 0.55 at once (no wound-up integral). */
    f = 0u;
    ck_assert_int_eq(dock_pid_step(&s, &p, 0.5f, 0.1f, &u, &f), DOCK_OK);
    ck_assert_float_eq_tol(u, 0.55f, 1e-6f);
    ck_assert_uint_eq(f, 0u);
}
END_TEST

START_TEST(conditional_integration_unwinds)
{
    /* I = 0.5 built first; then e = -3 saturates negative: integrating reduces |I|, so it is
     * allowed: I = 0.5 - 0.3 = 0.2. kp = 1, ki = 1, |u| <= 1, dt = 0.1. */
    const dock_pid_params_t p = pid_params(1.0f, 1.0f, 0.0f, 10.0f, 1.0f);
    dock_pid_state_t s;
    float u = 0.0f;
    (void)dock_pid_reset(&s);
    s.integral = 0.5f;
    ck_assert_int_eq(dock_pid_step(&s, &p, -3.0f, 0.1f, &u, NULL), DOCK_OK);
    ck_assert_float_eq(u, -1.0f);
    ck_assert_float_eq_tol(s.integral, 0.2f, 1e-6f);
}
END_TEST

START_TEST(output_saturation)
{
    const dock_pid_params_t p = pid_params(10.0f, 0.0f, 0.0f, 0.0f, 0.5f);
    dock_pid_state_t s;
    float u = 0.0f;
    uint32_t f = 0u;
    (void)dock_pid_reset(&s);
    ck_assert_int_eq(dock_pid_step(&s, &p, 1.0f, 0.1f, &u, &f), DOCK_OK);
    ck_assert_float_eq(u, 0.5f);
    ck_assert_uint_eq(f, DOCK_FLAG_OUTPUT_SATURATED);
    f = 0u;
    ck_assert_int_eq(dock_pid_step(&s, &p, -1.0f, 0.1f, &u, &f), DOCK_OK);
    ck_assert_float_eq(u, -0.5f);
    ck_assert_uint_eq(f, DOCK_FLAG_OUTPUT_SATURATED);
    f = 0u;
    ck_assert_int_eq(dock_pid_step(&s, &p, 0.05f, 0.1f, &u, &f), DOCK_OK); /* 0.5: at the limit */
    ck_assert_float_eq_tol(u, 0.5f, 1e-6f);
    ck_assert_uint_eq(f, 0u);
}
END_TEST

START_TEST(flags_are_ored)
{
    const dock_pid_params_t p = pid_params(10.0f, 0.0f, 0.0f, 0.0f, 0.5f);
    dock_pid_state_t s;
    float u = 0.0f;
    uint32_t f = DOCK_FLAG_MODE_CHANGED;
    (void)dock_pid_reset(&s);
    ck_assert_int_eq(dock_pid_step(&s, &p, 1.0f, 0.1f, &u, &f), DOCK_OK);
    ck_assert_uint_eq(f, DOCK_FLAG_MODE_CHANGED | DOCK_FLAG_OUTPUT_SATURATED);
}
END_TEST

START_TEST(extreme_values_stay_finite)
{
    /* Products that overflow float (3e38 * 1e6) are clamped per term, never NaN. */
    const dock_pid_params_t p = pid_params(3.0e38f, 3.0e38f, 3.0e38f, 3.0e38f, 1.0f);
    dock_pid_state_t s;
    float u = 0.0f;
    (void)dock_pid_reset(&s);
    ck_assert_int_eq(dock_pid_step(&s, &p, 1.0e6f, 1.0e-30f, &u, NULL), DOCK_OK);
    ck_assert(isfinite(u) && (u == 1.0f));
    ck_assert_int_eq(dock_pid_step(&s, &p, -1.0e6f, 1.0e-30f, &u, NULL), DOCK_OK);
    ck_assert(isfinite(u) && (fabsf(u) <= 1.0f));
    ck_assert(isfinite(s.integral));
}
END_TEST

/* ---- invalid input leaves the state untouched -------------------------------------------------- */

typedef struct {
    const char *what;
    float error;
    float dt_s;
    dock_status_t expect;
} bad_input_case_t;

static const bad_input_case_t BAD_INPUT_CASES[] = {
    {"error NaN", NAN, 0.1f, DOCK_E_INPUT_NONFINITE},
    {"error +Inf", INFINITY, 0.1f, DOCK_E_INPUT_NONFINITE},
    {"dt NaN", 1.0f, NAN, DOCK_E_INPUT_NONFINITE},
    {"dt -Inf", 1.0f, -INFINITY, DOCK_E_INPUT_NONFINITE},
    {"dt zero", 1.0f, 0.0f, DOCK_E_INPUT_RANGE},
    {"dt negative", 1.0f, -0.1f, DOCK_E_INPUT_RANGE},
    {"dt above 10 s", 1.0f, 10.5f, DOCK_E_INPUT_RANGE},
    {"|error| above 1e6", -2.0e6f, 0.1f, DOCK_E_INPUT_RANGE},
};

START_TEST(bad_input_table)
{
    const bad_input_case_t *c = &BAD_INPUT_CASES[_i];
    const dock_pid_params_t p = pid_params(1.0f, 1.0f, 1.0f, 10.0f, 10.0f);
    dock_pid_state_t s;
    dock_pid_state_t before;
    float u = 0.0f;
    uint32_t f = 0u;
    (void)dock_pid_reset(&s);
    ck_assert_int_eq(dock_pid_step(&s, &p, 0.7f, 0.1f, &u, NULL), DOCK_OK);
    before = s;
    u = 99.0f;
    ck_assert_msg(dock_pid_step(&s, &p, c->error, c->dt_s, &u, &f) == c->expect, "%s", c->what);
    ck_assert_msg(u == 0.0f, "%s: output %g", c->what, (double)u);
    ck_assert_uint_eq(f, 0u);
    ck_assert(s.integral == before.integral);
    ck_assert(s.prev_error == before.prev_error);
    ck_assert_uint_eq(s.has_prev, before.has_prev);
}
END_TEST

typedef struct {
    const char *what;
    float error;
    float error_rate;
    float dt_s;
    dock_status_t expect;
} bad_rate_case_t;

static const bad_rate_case_t BAD_RATE_CASES[] = {
    {"rate NaN", 0.5f, NAN, 0.1f, DOCK_E_INPUT_NONFINITE},
    {"rate +Inf", 0.5f, INFINITY, 0.1f, DOCK_E_INPUT_NONFINITE},
    {"rate -Inf", 0.5f, -INFINITY, 0.1f, DOCK_E_INPUT_NONFINITE},
    {"rate NaN and dt zero: non-finite first", 0.5f, NAN, 0.0f, DOCK_E_INPUT_NONFINITE},
    {"rate Inf and |error| above 1e6: non-finite first", 2.0e6f, INFINITY, 0.1f,
     DOCK_E_INPUT_NONFINITE},
    {"error NaN", NAN, 0.1f, 0.1f, DOCK_E_INPUT_NONFINITE},
    {"dt +Inf", 0.5f, 0.1f, INFINITY, DOCK_E_INPUT_NONFINITE},
    {"|rate| above 1e6", 0.5f, -2.0e6f, 0.1f, DOCK_E_INPUT_RANGE},
    {"|error| above 1e6", 2.0e6f, 0.1f, 0.1f, DOCK_E_INPUT_RANGE},
    {"dt zero", 0.5f, 0.1f, 0.0f, DOCK_E_INPUT_RANGE},
    {"dt above 10 s", 0.5f, 0.1f, 10.5f, DOCK_E_INPUT_RANGE},
};

START_TEST(bad_rate_input_table)
{
    const bad_rate_case_t *c = &BAD_RATE_CASES[_i];
    const dock_pid_params_t p = pid_params(1.0f, 1.0f, 1.0f, 10.0f, 10.0f);
    dock_pid_state_t s;
    dock_pid_state_t before;
    float u = 0.0f;
    uint32_t f = 0u;
    (void)dock_pid_reset(&s);
    ck_assert_int_eq(dock_pid_step_rate(&s, &p, 0.7f, 0.2f, 0.1f, &u, NULL), DOCK_OK);
    before = s;
    u = 99.0f;
    ck_assert_msg(dock_pid_step_rate(&s, &p, c->error, c->error_rate, c->dt_s, &u, &f) ==
                      c->expect,
                  "%s", c->what);
    ck_assert_msg(u == 0.0f, "%s: output %g", c->what, (double)u);
    ck_assert_uint_eq(f, 0u);
    ck_assert(s.integral == before.integral);
    ck_assert(s.prev_error == before.prev_error);
    ck_assert_uint_eq(s.has_prev, before.has_prev);
}
END_TEST

START_TEST(rate_null_pointers)
{
    const dock_pid_params_t p = pid_params(1.0f, 1.0f, 1.0f, 10.0f, 10.0f);
    dock_pid_state_t s;
    float u = 99.0f;
    (void)dock_pid_reset(&s);
    ck_assert_int_eq(dock_pid_step_rate(NULL, &p, 1.0f, 0.1f, 0.1f, &u, NULL), DOCK_E_NULL);
    ck_assert_float_eq(u, 0.0f);
    u = 99.0f;
    ck_assert_int_eq(dock_pid_step_rate(&s, NULL, 1.0f, 0.1f, 0.1f, &u, NULL), DOCK_E_NULL);
    ck_assert_float_eq(u, 0.0f);
    ck_assert_int_eq(dock_pid_step_rate(&s, &p, 1.0f, 0.1f, 0.1f, NULL, NULL), DOCK_E_NULL);
    ck_assert_uint_eq(s.has_prev, 0u);
    ck_assert_float_eq(s.integral, 0.0f);
}
END_TEST

START_TEST(null_pointers)
{
    const dock_pid_params_t p = pid_params(1.0f, 1.0f, 1.0f, 10.0f, 10.0f);
    dock_pid_state_t s;
    float u = 99.0f;
    (void)dock_pid_reset(&s);
    ck_assert_int_eq(dock_pid_step(NULL, &p, 1.0f, 0.1f, &u, NULL), DOCK_E_NULL);
    ck_assert_float_eq(u, 0.0f);
    u = 99.0f;
    ck_assert_int_eq(dock_pid_step(&s, NULL, 1.0f, 0.1f, &u, NULL), DOCK_E_NULL);
    ck_assert_float_eq(u, 0.0f);
    ck_assert_int_eq(dock_pid_step(&s, &p, 1.0f, 0.1f, NULL, NULL), DOCK_E_NULL);
    ck_assert_uint_eq(s.has_prev, 0u);
}
END_TEST

static Suite *pid_suite(void)
{
    Suite *s = suite_create("dock_pid");
    TCase *tc;

    tc = tcase_create("validate");
    tcase_add_loop_test(tc, validate_table, 0,
                        (int)(sizeof(VALIDATE_CASES) / sizeof(VALIDATE_CASES[0])));
    tcase_add_test(tc, validate_null);
    suite_add_tcase(s, tc);

    tc = tcase_create("reset");
    tcase_add_test(tc, reset_zeroes);
    suite_add_tcase(s, tc);

    tc = tcase_create("terms");
    tcase_add_test(tc, proportional);
    tcase_add_test(tc, integral);
    tcase_add_test(tc, derivative);
    tcase_add_test(tc, pid_sum);
    suite_add_tcase(s, tc);

    tc = tcase_create("rate");
    tcase_add_test(tc, rate_terms_by_hand);
    tcase_add_test(tc, rate_ignores_error_history);
    tcase_add_test(tc, rate_same_history_free_output);
    tcase_add_test(tc, rate_matches_difference_step);
    tcase_add_test(tc, rate_conditional_integration);
    tcase_add_test(tc, rate_integral_clamp);
    tcase_add_test(tc, rate_extreme_values_stay_finite);
    suite_add_tcase(s, tc);

    tc = tcase_create("anti_windup");
    tcase_add_test(tc, integral_clamp);
    tcase_add_test(tc, conditional_integration);
    tcase_add_test(tc, conditional_integration_unwinds);
    suite_add_tcase(s, tc);

    tc = tcase_create("saturation");
    tcase_add_test(tc, output_saturation);
    tcase_add_test(tc, flags_are_ored);
    tcase_add_test(tc, extreme_values_stay_finite);
    suite_add_tcase(s, tc);

    tc = tcase_create("invalid_input");
    tcase_add_loop_test(tc, bad_input_table, 0,
                        (int)(sizeof(BAD_INPUT_CASES) / sizeof(BAD_INPUT_CASES[0])));
    tcase_add_test(tc, null_pointers);
    tcase_add_loop_test(tc, bad_rate_input_table, 0,
                        (int)(sizeof(BAD_RATE_CASES) / sizeof(BAD_RATE_CASES[0])));
    tcase_add_test(tc, rate_null_pointers);
    suite_add_tcase(s, tc);
    return s;
}

int main(void)
{
    SRunner *sr = srunner_create(pid_suite());
    int failed;
    srunner_run_all(sr, CK_NORMAL);
    failed = srunner_ntests_failed(sr);
    srunner_free(sr);
    return (failed == 0) ? EXIT_SUCCESS : EXIT_FAILURE;
}
