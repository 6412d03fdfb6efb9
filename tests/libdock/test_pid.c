/* Check suite of dock_pid (PID with clamped / conditional integrator and output saturation). */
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
