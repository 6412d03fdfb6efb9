/* Check suite of dock_pid's limits (dock_pid.h), on both variants: the anti-windup (clamped and
 * conditional integrator), output saturation and its flags, extreme values kept finite, and invalid
 * input and NULLs leaving the state untouched. The terms themselves: test_pid.c. */
#include <check.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "libdock/dock_pid.h"
#include "pid_test_util.h"

/* ---- anti-windup, both variants (loop index = pid_variant_t; kd = 0, so D = 0 in both) ------- */

START_TEST(integral_clamp)
{
    /* ki = 1, |ki I| <= 0.25, e = 1, dt = 0.1: I = 0.1, 0.2, then 0.3 -> clamped to 0.25
     * (only INTEGRATOR_LIMITED: |u| = 0.25 < 10). */
    const pid_variant_t v = (pid_variant_t)_i;
    const dock_pid_params_t p = pid_params(0.0f, 1.0f, 0.0f, 0.25f, 10.0f);
    dock_pid_state_t s;
    float u = 0.0f;
    uint32_t f = 0u;
    int k;
    (void)dock_pid_reset(&s);
    for (k = 0; k < 2; ++k) {
        f = 0u;
        ck_assert_int_eq(pid_step_v(v, &s, &p, 1.0f, 0.0f, 0.1f, &u, &f), DOCK_OK);
        ck_assert_uint_eq(f & DOCK_FLAG_INTEGRATOR_LIMITED, 0u);
    }
    ck_assert_float_eq_tol(u, 0.2f, 1e-6f);
    for (k = 0; k < 20; ++k) {
        f = 0u;
        ck_assert_int_eq(pid_step_v(v, &s, &p, 1.0f, 0.0f, 0.1f, &u, &f), DOCK_OK);
        ck_assert_uint_eq(f, DOCK_FLAG_INTEGRATOR_LIMITED);
        ck_assert_float_eq_tol(u, 0.25f, 1e-6f);
    }
    /* the other side: e = -1 drives I to -0.25 */
    for (k = 0; k < 10; ++k) {
        ck_assert_int_eq(pid_step_v(v, &s, &p, -1.0f, 0.0f, 0.1f, &u, NULL), DOCK_OK);
    }
    ck_assert_float_eq_tol(u, -0.25f, 1e-6f);
    ck_assert_float_eq_tol(s.integral, -0.25f, 1e-6f);
}
END_TEST

START_TEST(conditional_integration)
{
    /* kp = 1, ki = 1, |u| <= 1, dt = 0.1. e = 2: unsaturated 2 + 0.2 > 1 with e > 0, so I stays 0
     * and u = clamp(2) = 1 (both flags). */
    const pid_variant_t v = (pid_variant_t)_i;
    const dock_pid_params_t p = pid_params(1.0f, 1.0f, 0.0f, 10.0f, 1.0f);
    dock_pid_state_t s;
    float u = 0.0f;
    uint32_t f = 0u;
    int k;
    (void)dock_pid_reset(&s);
    for (k = 0; k < 50; ++k) {
        f = 0u;
        ck_assert_int_eq(pid_step_v(v, &s, &p, 2.0f, 0.0f, 0.1f, &u, &f), DOCK_OK);
        ck_assert_float_eq(u, 1.0f);
        ck_assert_uint_eq(f, DOCK_FLAG_INTEGRATOR_LIMITED | DOCK_FLAG_OUTPUT_SATURATED);
    }
    ck_assert_float_eq(s.integral, 0.0f); /* no windup */
    /* Back inside: e = 0.5: P = 0.5, I = 0.05: u = 0.55 at once (no wound-up integral). */
    f = 0u;
    ck_assert_int_eq(pid_step_v(v, &s, &p, 0.5f, 0.0f, 0.1f, &u, &f), DOCK_OK);
    ck_assert_float_eq_tol(u, 0.55f, 1e-6f);
    ck_assert_uint_eq(f, 0u);
}
END_TEST

START_TEST(conditional_integration_unwinds)
{
    /* I = 0.5 built first; then e = -3 saturates negative: integrating reduces |I|, so it is
     * allowed: I = 0.5 - 0.3 = 0.2. kp = 1, ki = 1, |u| <= 1, dt = 0.1. */
    const pid_variant_t v = (pid_variant_t)_i;
    const dock_pid_params_t p = pid_params(1.0f, 1.0f, 0.0f, 10.0f, 1.0f);
    dock_pid_state_t s;
    float u = 0.0f;
    (void)dock_pid_reset(&s);
    s.integral = 0.5f;
    ck_assert_int_eq(pid_step_v(v, &s, &p, -3.0f, 0.0f, 0.1f, &u, NULL), DOCK_OK);
    ck_assert_float_eq(u, -1.0f);
    ck_assert_float_eq_tol(s.integral, 0.2f, 1e-6f);
}
END_TEST

/* ---- saturation ------------------------------------------------------------------------------ */

START_TEST(flags_are_ored)
{
    const pid_variant_t v = (pid_variant_t)_i;
    const dock_pid_params_t p = pid_params(10.0f, 0.0f, 0.0f, 0.0f, 0.5f);
    dock_pid_state_t s;
    float u = 0.0f;
    uint32_t f = DOCK_FLAG_MODE_CHANGED;
    (void)dock_pid_reset(&s);
    ck_assert_int_eq(pid_step_v(v, &s, &p, 1.0f, 0.0f, 0.1f, &u, &f), DOCK_OK);
    ck_assert_uint_eq(f, DOCK_FLAG_MODE_CHANGED | DOCK_FLAG_OUTPUT_SATURATED);
}
END_TEST

/* Products that overflow float are clamped per term, never NaN: two steps, the first must give
 * u == 1 exactly, the second |u| <= 1; I stays finite. kp = ki = kd = |ki I| = 3e38, |u| <= 1. */
typedef struct {
    const char *what;
    unsigned variants;
    float error[2];
    float error_rate[2];
    float dt_s[2];
} extreme_case_t;

static const extreme_case_t EXTREME_CASES[] = {
    /* kp * e = 3e38 * 1e6 and, for dock_pid_step's second step, kd * 2e6 / 1e-30 overflow */
    {"e = +-1e6 over dt = 1e-30", RUN_BOTH, {1.0e6f, -1.0e6f}, {0.0f, 0.0f}, {1.0e-30f, 1.0e-30f}},
    /* kd * rate = 3e38 * 1e6 overflows: the D term is clamped to 1e30, u to 1 */
    {"kd * rate = 3e38 * 1e6", RUN_RATE, {0.0f, 1.0e6f}, {1.0e6f, -1.0e6f}, {0.1f, 1.0e-30f}},
};

START_TEST(extreme_values_stay_finite)
{
    pid_variant_t v = PID_DIFF;
    const extreme_case_t *c = PICK(EXTREME_CASES, _i, &v);
    const dock_pid_params_t p = pid_params(3.0e38f, 3.0e38f, 3.0e38f, 3.0e38f, 1.0f);
    dock_pid_state_t s;
    float u = 0.0f;
    (void)dock_pid_reset(&s);
    ck_assert_int_eq(pid_step_v(v, &s, &p, c->error[0], c->error_rate[0], c->dt_s[0], &u, NULL), DOCK_OK);
    ck_assert_msg(isfinite(u) && (u == 1.0f), "%s, %s: u %g", c->what, VARIANT_NAME[v], (double)u);
    ck_assert_int_eq(pid_step_v(v, &s, &p, c->error[1], c->error_rate[1], c->dt_s[1], &u, NULL), DOCK_OK);
    ck_assert_msg(isfinite(u) && (fabsf(u) <= 1.0f), "%s, %s: u %g", c->what, VARIANT_NAME[v], (double)u);
    ck_assert(isfinite(s.integral));
}
END_TEST

/* ---- invalid input leaves the state untouched -------------------------------------------------- */

typedef struct {
    const char *what;
    unsigned variants;
    float error;
    float error_rate; /* read by dock_pid_step_rate only */
    float dt_s;
    dock_status_t expect;
} bad_input_case_t;

static const bad_input_case_t BAD_INPUT_CASES[] = {
    {"error NaN", RUN_BOTH, NAN, 0.1f, 0.1f, DOCK_E_INPUT_NONFINITE},
    {"error +Inf", RUN_BOTH, INFINITY, 0.1f, 0.1f, DOCK_E_INPUT_NONFINITE},
    {"dt NaN", RUN_BOTH, 1.0f, 0.1f, NAN, DOCK_E_INPUT_NONFINITE},
    {"dt -Inf", RUN_BOTH, 1.0f, 0.1f, -INFINITY, DOCK_E_INPUT_NONFINITE},
    {"dt +Inf", RUN_BOTH, 0.5f, 0.1f, INFINITY, DOCK_E_INPUT_NONFINITE},
    {"dt zero", RUN_BOTH, 1.0f, 0.1f, 0.0f, DOCK_E_INPUT_RANGE},
    {"dt negative", RUN_BOTH, 1.0f, 0.1f, -0.1f, DOCK_E_INPUT_RANGE},
    {"dt above 10 s", RUN_BOTH, 1.0f, 0.1f, 10.5f, DOCK_E_INPUT_RANGE},
    {"error below -1e6", RUN_BOTH, -2.0e6f, 0.1f, 0.1f, DOCK_E_INPUT_RANGE},
    {"error above 1e6", RUN_BOTH, 2.0e6f, 0.1f, 0.1f, DOCK_E_INPUT_RANGE},
    {"rate NaN", RUN_RATE, 0.5f, NAN, 0.1f, DOCK_E_INPUT_NONFINITE},
    {"rate +Inf", RUN_RATE, 0.5f, INFINITY, 0.1f, DOCK_E_INPUT_NONFINITE},
    {"rate -Inf", RUN_RATE, 0.5f, -INFINITY, 0.1f, DOCK_E_INPUT_NONFINITE},
    {"rate NaN and dt zero: non-finite first", RUN_RATE, 0.5f, NAN, 0.0f, DOCK_E_INPUT_NONFINITE},
    {"rate Inf and |error| above 1e6: non-finite first", RUN_RATE, 2.0e6f, INFINITY, 0.1f, DOCK_E_INPUT_NONFINITE},
    {"|rate| above 1e6", RUN_RATE, 0.5f, -2.0e6f, 0.1f, DOCK_E_INPUT_RANGE},
};

START_TEST(bad_input_table)
{
    pid_variant_t v = PID_DIFF;
    const bad_input_case_t *c = PICK(BAD_INPUT_CASES, _i, &v);
    const dock_pid_params_t p = pid_params(1.0f, 1.0f, 1.0f, 10.0f, 10.0f);
    dock_pid_state_t s;
    dock_pid_state_t before;
    float u = 0.0f;
    uint32_t f = 0u;
    (void)dock_pid_reset(&s);
    ck_assert_int_eq(pid_step_v(v, &s, &p, 0.7f, 0.2f, 0.1f, &u, NULL), DOCK_OK);
    before = s;
    u = 99.0f;
    ck_assert_msg(pid_step_v(v, &s, &p, c->error, c->error_rate, c->dt_s, &u, &f) == c->expect, "%s, %s", c->what,
                  VARIANT_NAME[v]);
    ck_assert_msg(u == 0.0f, "%s, %s: output %g", c->what, VARIANT_NAME[v], (double)u);
    ck_assert_uint_eq(f, 0u);
    ck_assert(s.integral == before.integral);
    ck_assert(s.prev_error == before.prev_error);
    ck_assert(s.d_rate == before.d_rate);
    ck_assert_uint_eq(s.has_prev, before.has_prev);
}
END_TEST

START_TEST(null_pointers)
{
    const pid_variant_t v = (pid_variant_t)_i;
    const dock_pid_params_t p = pid_params(1.0f, 1.0f, 1.0f, 10.0f, 10.0f);
    dock_pid_state_t s;
    float u = 99.0f;
    (void)dock_pid_reset(&s);
    ck_assert_int_eq(pid_step_v(v, NULL, &p, 1.0f, 0.1f, 0.1f, &u, NULL), DOCK_E_NULL);
    ck_assert_float_eq(u, 0.0f);
    u = 99.0f;
    ck_assert_int_eq(pid_step_v(v, &s, NULL, 1.0f, 0.1f, 0.1f, &u, NULL), DOCK_E_NULL);
    ck_assert_float_eq(u, 0.0f);
    ck_assert_int_eq(pid_step_v(v, &s, &p, 1.0f, 0.1f, 0.1f, NULL, NULL), DOCK_E_NULL);
    ck_assert_uint_eq(s.has_prev, 0u);
    ck_assert_float_eq(s.integral, 0.0f);
}
END_TEST
static Suite *pid_suite(void)
{
    Suite *s = suite_create("dock_pid");
    TCase *tc;

    tc = tcase_create("anti_windup");
    tcase_add_loop_test(tc, integral_clamp, 0, PID_N_VARIANTS);
    tcase_add_loop_test(tc, conditional_integration, 0, PID_N_VARIANTS);
    tcase_add_loop_test(tc, conditional_integration_unwinds, 0, PID_N_VARIANTS);
    suite_add_tcase(s, tc);

    tc = tcase_create("saturation");
    tcase_add_loop_test(tc, flags_are_ored, 0, PID_N_VARIANTS);
    tcase_add_loop_test(tc, extreme_values_stay_finite, 0, RUNS(EXTREME_CASES));
    suite_add_tcase(s, tc);

    tc = tcase_create("invalid_input");
    tcase_add_loop_test(tc, bad_input_table, 0, RUNS(BAD_INPUT_CASES));
    tcase_add_loop_test(tc, null_pointers, 0, PID_N_VARIANTS);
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
