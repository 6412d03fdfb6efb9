/* Check suite of dock_pid's terms (dock_pid.h): validation, reset, the P, I and D terms by hand on
 * both variants (D from the error difference, dock_pid_step, or from a measured rate,
 * dock_pid_step_rate; the first-order filter of the derivative), restarting the derivative. The
 * limits (anti-windup, saturation, invalid input): test_pid_limits.c. */
#include <check.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "libdock/dock_pid.h"
#include "pid_test_util.h"

/* ---- validate -------------------------------------------------------------------------------- */

typedef struct {
    const char *what;
    dock_pid_params_t p;
    dock_status_t expect;
} validate_case_t;

static const validate_case_t VALIDATE_CASES[] = {
    {"valid", {1.0f, 0.1f, 0.5f, 0.3f, 1.0f, 0.0f}, DOCK_OK},
    {"all gains and integral limit zero", {0.0f, 0.0f, 0.0f, 0.0f, 1.0f, 0.0f}, DOCK_OK},
    {"kp NaN", {NAN, 0.1f, 0.5f, 0.3f, 1.0f, 0.0f}, DOCK_E_PARAM_NONFINITE},
    {"ki Inf", {1.0f, INFINITY, 0.5f, 0.3f, 1.0f, 0.0f}, DOCK_E_PARAM_NONFINITE},
    {"kd NaN", {1.0f, 0.1f, NAN, 0.3f, 1.0f, 0.0f}, DOCK_E_PARAM_NONFINITE},
    {"integral limit -Inf", {1.0f, 0.1f, 0.5f, -INFINITY, 1.0f, 0.0f}, DOCK_E_PARAM_NONFINITE},
    {"output limit NaN", {1.0f, 0.1f, 0.5f, 0.3f, NAN, 0.0f}, DOCK_E_PARAM_NONFINITE},
    {"kp negative", {-1.0f, 0.1f, 0.5f, 0.3f, 1.0f, 0.0f}, DOCK_E_PARAM_RANGE},
    {"ki negative", {1.0f, -0.1f, 0.5f, 0.3f, 1.0f, 0.0f}, DOCK_E_PARAM_RANGE},
    {"kd negative", {1.0f, 0.1f, -0.5f, 0.3f, 1.0f, 0.0f}, DOCK_E_PARAM_RANGE},
    {"integral limit negative", {1.0f, 0.1f, 0.5f, -0.3f, 1.0f, 0.0f}, DOCK_E_PARAM_RANGE},
    {"output limit zero", {1.0f, 0.1f, 0.5f, 0.3f, 0.0f, 0.0f}, DOCK_E_PARAM_RANGE},
    {"output limit negative", {1.0f, 0.1f, 0.5f, 0.3f, -1.0f, 0.0f}, DOCK_E_PARAM_RANGE},
    {"derivative filter 1e4 s (the largest)", {1.0f, 0.1f, 0.5f, 0.3f, 1.0f, 1.0e4f}, DOCK_OK},
    {"derivative filter NaN", {1.0f, 0.1f, 0.5f, 0.3f, 1.0f, NAN}, DOCK_E_PARAM_NONFINITE},
    {"derivative filter +Inf", {1.0f, 0.1f, 0.5f, 0.3f, 1.0f, INFINITY}, DOCK_E_PARAM_NONFINITE},
    {"derivative filter negative", {1.0f, 0.1f, 0.5f, 0.3f, 1.0f, -0.1f}, DOCK_E_PARAM_RANGE},
    {"derivative filter above 1e4 s", {1.0f, 0.1f, 0.5f, 0.3f, 1.0f, 1.1e4f}, DOCK_E_PARAM_RANGE},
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
    s.d_rate = 3.0f;
    s.has_prev = 1u;
    ck_assert_int_eq(dock_pid_reset(&s), DOCK_OK);
    ck_assert_float_eq(s.integral, 0.0f);
    ck_assert_float_eq(s.prev_error, 0.0f);
    ck_assert_float_eq(s.d_rate, 0.0f);
    ck_assert_uint_eq(s.has_prev, 0u);
    ck_assert_int_eq(dock_pid_reset(NULL), DOCK_E_NULL);
}
END_TEST

/* ---- P, I, D terms by hand: step scripts run against both variants ----------------------- */

#define SAME(x)                                                                                                        \
    {                                                                                                                  \
        (x), (x)                                                                                                       \
    }                               /* the same expected output for both variants */
#define FLAGS_UNCHECKED 0xFFFFFFFFu /* flags not checked: the step is given flags = NULL */
#define PID_MAX_STEPS   3

typedef struct {
    float error;
    float error_rate; /* read by dock_pid_step_rate only */
    float dt_s;
    float u[PID_N_VARIANTS]; /* expected output per variant (NAN where the case does not run) */
    float u_tol;             /* 0: exact */
    uint32_t flags;          /* expected flags of this step alone, or FLAGS_UNCHECKED */
    float integral;          /* expected I after the step; NAN: not checked */
    float i_tol;             /* 0: exact */
} pid_step_row_t;

typedef struct {
    const char *what;
    unsigned variants;
    dock_pid_params_t p; /* kp, ki, kd, integral_limit, output_limit */
    int n_steps;
    pid_step_row_t step[PID_MAX_STEPS];
} pid_script_t;

static const pid_script_t SCRIPTS[] = {
    /* kp = 2: u = 2 * 0.3 = 0.6, then 2 * -1.25 = -2.5; ki = 0: I held at 0. */
    {"proportional",
     RUN_BOTH,
     {2.0f, 0.0f, 0.0f, 0.0f, 10.0f, 0.0f},
     2,
     {{0.3f, 0.0f, 0.1f, SAME(0.6f), 1e-6f, 0u, NAN, 0.0f},
      {-1.25f, 0.0f, 0.1f, SAME(-2.5f), 1e-6f, FLAGS_UNCHECKED, 0.0f, 0.0f}}},
    /* ki = 0.5, e = 1, dt = 0.1: I = 0.1, 0.2, 0.3 -> u = 0.05, 0.10, 0.15 */
    {"integral",
     RUN_BOTH,
     {0.0f, 0.5f, 0.0f, 10.0f, 10.0f, 0.0f},
     3,
     {{1.0f, 0.0f, 0.1f, SAME(0.05f), 1e-6f, FLAGS_UNCHECKED, NAN, 0.0f},
      {1.0f, 0.0f, 0.1f, SAME(0.10f), 1e-6f, FLAGS_UNCHECKED, NAN, 0.0f},
      {1.0f, 0.0f, 0.1f, SAME(0.15f), 1e-6f, FLAGS_UNCHECKED, 0.3f, 1e-6f}}},
    /* kd = 1, dt = 0.1, errors 1, 1.5, 1.5. dock_pid_step: first step D = 0 (no previous error);
     * then (1.5 - 1)/0.1 = 5; then 0. dock_pid_step_rate: D = 1 * rate from the first step on,
     * rates 0.8, -2, 0: u = 0.8, -2, 0. */
    {"derivative",
     RUN_BOTH,
     {0.0f, 0.0f, 1.0f, 0.0f, 10.0f, 0.0f},
     3,
     {{1.0f, 0.8f, 0.1f, {0.0f, 0.8f}, 0.0f, FLAGS_UNCHECKED, NAN, 0.0f},
      {1.5f, -2.0f, 0.1f, {5.0f, -2.0f}, 1e-5f, FLAGS_UNCHECKED, NAN, 0.0f},
      {1.5f, 0.0f, 0.1f, {0.0f, 0.0f}, 1e-6f, FLAGS_UNCHECKED, NAN, 0.0f}}},
    /* kp = 1, ki = 0.2, kd = 0.5, dt = 0.5.
     * Step 1, e = 2, rate = -1: P = 2, I = 2*0.5 = 1 -> 0.2*1 = 0.2.
     *   dock_pid_step: D = 0 (first step): u = 2.2.
     *   dock_pid_step_rate: D = 0.5*(-1) = -0.5: u = 2 + 0.2 - 0.5 = 1.7.
     * Step 2, e = 1, rate = 3: P = 1, I = 1 + 0.5 = 1.5 -> 0.3.
     *   dock_pid_step: D = 0.5 * (1 - 2) / 0.5 = -1: u = 0.3.
     *   dock_pid_step_rate: D = 0.5*3 = 1.5: u = 2.8.
     * No step saturates: flags 0. */
    {"P + I + D",
     RUN_BOTH,
     {1.0f, 0.2f, 0.5f, 5.0f, 10.0f, 0.0f},
     2,
     {{2.0f, -1.0f, 0.5f, {2.2f, 1.7f}, 1e-6f, 0u, 1.0f, 1e-6f},
      {1.0f, 3.0f, 0.5f, {0.3f, 2.8f}, 1e-6f, 0u, 1.5f, 1e-6f}}},
    /* The first-order filter of the derivative, kd = 1 only, tau = 0.3, dt = 0.1:
     * a = 0.3 / (0.3 + 0.1) = 0.75, D_k = 0.75 D_{k-1} + 0.25 r_k, D_0 = 0.
     * dock_pid_step, errors 0, 0.4, 0.4: r = 0 (first step), 4, 0: D = 0, 1.0, 0.75.
     * dock_pid_step_rate, rates 2, 2, 0: D = 0.5, 0.375 + 0.5 = 0.875, 0.65625. u = kd D. */
    {"derivative filter",
     RUN_BOTH,
     {0.0f, 0.0f, 1.0f, 0.0f, 10.0f, 0.3f},
     3,
     {{0.0f, 2.0f, 0.1f, {0.0f, 0.5f}, 1e-6f, FLAGS_UNCHECKED, NAN, 0.0f},
      {0.4f, 2.0f, 0.1f, {1.0f, 0.875f}, 1e-5f, FLAGS_UNCHECKED, NAN, 0.0f},
      {0.4f, 0.0f, 0.1f, {0.75f, 0.65625f}, 1e-5f, FLAGS_UNCHECKED, NAN, 0.0f}}},
    /* kp = 10, |u| <= 0.5: 10 * 1 -> 0.5, 10 * -1 -> -0.5 (saturated); 10 * 0.05 = 0.5: at the
     * limit, not saturated. */
    {"output saturation",
     RUN_BOTH,
     {10.0f, 0.0f, 0.0f, 0.0f, 0.5f, 0.0f},
     3,
     {{1.0f, 0.0f, 0.1f, SAME(0.5f), 0.0f, DOCK_FLAG_OUTPUT_SATURATED, NAN, 0.0f},
      {-1.0f, 0.0f, 0.1f, SAME(-0.5f), 0.0f, DOCK_FLAG_OUTPUT_SATURATED, NAN, 0.0f},
      {0.05f, 0.0f, 0.1f, SAME(0.5f), 1e-6f, 0u, NAN, 0.0f}}},
    /* The measured D term drives the conditional integration. kp = 1, ki = 1, kd = 1, |u| <= 1,
     * dt = 0.1.
     * e = 0.5, rate = 2: u = 0.5 + 0.05 + 2 = 2.55 > 1 with e > 0: I stays 0, u = 2.5 -> 1,
     *   both flags.
     * e = 0.5, rate = -5: u = 0.5 + 0.05 - 5 = -4.45: saturated, but against e: I = 0.05 is
     *   integrated, u = -1, only OUTPUT_SATURATED.
     * e = 0.5, rate = 0: I = 0.1: u = 0.5 + 0.1 = 0.6, no flag. */
    {"conditional integration on the measured rate",
     RUN_RATE,
     {1.0f, 1.0f, 1.0f, 10.0f, 1.0f, 0.0f},
     3,
     {{0.5f, 2.0f, 0.1f, {NAN, 1.0f}, 0.0f, DOCK_FLAG_INTEGRATOR_LIMITED | DOCK_FLAG_OUTPUT_SATURATED, 0.0f, 0.0f},
      {0.5f, -5.0f, 0.1f, {NAN, -1.0f}, 0.0f, DOCK_FLAG_OUTPUT_SATURATED, 0.05f, 1e-7f},
      {0.5f, 0.0f, 0.1f, {NAN, 0.6f}, 1e-6f, 0u, NAN, 0.0f}}},
};

START_TEST(script_table)
{
    pid_variant_t v = PID_DIFF;
    const pid_script_t *c = PICK(SCRIPTS, _i, &v);
    const char *name = VARIANT_NAME[v];
    dock_pid_state_t s;
    int k;
    (void)dock_pid_reset(&s);
    for (k = 0; k < c->n_steps; ++k) {
        const pid_step_row_t *r = &c->step[k];
        const int check_flags = (r->flags != FLAGS_UNCHECKED);
        float u = 99.0f;
        uint32_t f = 0u;
        ck_assert_msg(!isnan(r->u[v]), "%s, %s, step %d: no expected output", c->what, name, k);
        ck_assert_msg(pid_step_v(v, &s, &c->p, r->error, r->error_rate, r->dt_s, &u, check_flags ? &f : NULL) ==
                          DOCK_OK,
                      "%s, %s, step %d: status", c->what, name, k);
        if (r->u_tol > 0.0f) {
            ck_assert_msg(fabsf(u - r->u[v]) < r->u_tol, "%s, %s, step %d: u %.9g, expected %.9g +- %g", c->what, name,
                          k, (double)u, (double)r->u[v], (double)r->u_tol);
        } else {
            ck_assert_msg(u == r->u[v], "%s, %s, step %d: u %.9g, expected exactly %.9g", c->what, name, k, (double)u,
                          (double)r->u[v]);
        }
        if (check_flags) {
            ck_assert_msg(f == r->flags, "%s, %s, step %d: flags 0x%x, expected 0x%x", c->what, name, k, (unsigned)f,
                          (unsigned)r->flags);
        }
        if (!isnan(r->integral)) {
            if (r->i_tol > 0.0f) {
                ck_assert_msg(fabsf(s.integral - r->integral) < r->i_tol,
                              "%s, %s, step %d: I %.9g, expected %.9g +- %g", c->what, name, k, (double)s.integral,
                              (double)r->integral, (double)r->i_tol);
            } else {
                ck_assert_msg(s.integral == r->integral, "%s, %s, step %d: I %.9g, expected %.9g", c->what, name, k,
                              (double)s.integral, (double)r->integral);
            }
        }
    }
}
END_TEST

/* ---- dock_pid_step_rate only: what the measured rate changes (tolerance 1e-6 unless stated) -- */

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
        ck_assert_int_eq(dock_pid_step_rate(&used, &p, (float)(k % 7) - 3.0f, -0.2f, 0.1f, &u, NULL), DOCK_OK);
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

/* ---- restarting the derivative -------------------------------------------------------------- */

START_TEST(restart_derivative_keeps_integral)
{
    /* kp = 0, ki = 1, kd = 1, tau = 0.1 (a = 0.5), dt = 0.1. Errors 1, 2: I = 0.1, 0.3; D = 0, then
     * r = 10 -> D = 5: u = 0.3 + 5 = 5.3. Restart: I stays 0.3, D and the previous error go. Error 7:
     * r = 0 (no previous error), D = 0.5*0 + 0.5*0 = 0, I = 1.0: u = 1.0 (a difference from 2 would
     * have given r = 50). Error 8: r = 10, D = 5, I = 1.8: u = 6.8. */
    const dock_pid_params_t p = {0.0f, 1.0f, 1.0f, 100.0f, 100.0f, 0.1f};
    dock_pid_state_t s;
    float u = 0.0f;
    (void)dock_pid_reset(&s);
    ck_assert_int_eq(dock_pid_step(&s, &p, 1.0f, 0.1f, &u, NULL), DOCK_OK);
    ck_assert_int_eq(dock_pid_step(&s, &p, 2.0f, 0.1f, &u, NULL), DOCK_OK);
    ck_assert_float_eq_tol(u, 5.3f, 1e-5f);
    ck_assert_int_eq(dock_pid_restart_derivative(&s), DOCK_OK);
    ck_assert_float_eq_tol(s.integral, 0.3f, 1e-6f);
    ck_assert_uint_eq(s.has_prev, 0u);
    ck_assert_float_eq(s.d_rate, 0.0f);
    ck_assert_int_eq(dock_pid_step(&s, &p, 7.0f, 0.1f, &u, NULL), DOCK_OK);
    ck_assert_float_eq_tol(u, 1.0f, 1e-5f);
    ck_assert_int_eq(dock_pid_step(&s, &p, 8.0f, 0.1f, &u, NULL), DOCK_OK);
    ck_assert_float_eq_tol(u, 6.8f, 1e-5f);
    ck_assert_int_eq(dock_pid_restart_derivative(NULL), DOCK_E_NULL);
}
END_TEST

static Suite *pid_suite(void)
{
    Suite *s = suite_create("dock_pid");
    TCase *tc;

    tc = tcase_create("validate");
    tcase_add_loop_test(tc, validate_table, 0, N_ROWS(VALIDATE_CASES));
    tcase_add_test(tc, validate_null);
    suite_add_tcase(s, tc);

    tc = tcase_create("reset");
    tcase_add_test(tc, reset_zeroes);
    suite_add_tcase(s, tc);

    tc = tcase_create("terms");
    tcase_add_loop_test(tc, script_table, 0, RUNS(SCRIPTS));
    suite_add_tcase(s, tc);

    tc = tcase_create("rate");
    tcase_add_test(tc, rate_ignores_error_history);
    tcase_add_test(tc, rate_same_history_free_output);
    tcase_add_test(tc, rate_matches_difference_step);
    suite_add_tcase(s, tc);

    tc = tcase_create("restart");
    tcase_add_test(tc, restart_derivative_keeps_integral);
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
