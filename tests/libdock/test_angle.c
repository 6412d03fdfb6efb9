/* Check suite of dock_angle (wrap to [-pi, pi), signed difference). */
#include <check.h>
#include <math.h>
#include <stdlib.h>

#include "libdock/dock_angle.h"

#define PI_F DOCK_PI_F

typedef struct {
    const char *what;
    float in;
    float expect;
    float tol;
} wrap_case_t;

/* Expected values by hand (2 pi = 6.2831853): tolerances cover float rounding of the inputs. */
static const wrap_case_t WRAP_CASES[] = {
    {"zero", 0.0f, 0.0f, 0.0f},
    {"inside, positive", 1.0f, 1.0f, 0.0f},
    {"inside, negative", -3.0f, -3.0f, 0.0f},
    {"-pi stays -pi", -PI_F, -PI_F, 0.0f},
    {"+pi maps to -pi (half-open)", PI_F, -PI_F, 0.0f},
    {"3.5 -> 3.5 - 2pi = -2.7831853", 3.5f, -2.7831853f, 2e-6f},
    {"-10 -> -10 + 4pi = 2.5663706", -10.0f, 2.5663706f, 4e-6f},
    {"100 -> 100 - 32pi = -0.5309649", 100.0f, -0.5309649f, 2e-5f},
    {"2pi -> 0", 2.0f * PI_F, 0.0f, 2e-6f},
    {"-2pi - 0.1 -> -0.1", -2.0f * PI_F - 0.1f, -0.1f, 4e-6f},
    {"3pi -> -pi", 3.0f * PI_F, -PI_F, 4e-6f},
};

START_TEST(wrap_table)
{
    const wrap_case_t *c = &WRAP_CASES[_i];
    float out = 99.0f;
    ck_assert_int_eq(dock_angle_wrap(c->in, &out), DOCK_OK);
    ck_assert_msg(fabsf(out - c->expect) <= c->tol, "%s: got %.9g", c->what, (double)out);
    ck_assert_msg((out >= -PI_F) && (out < PI_F), "%s: out of range", c->what);
}
END_TEST

/* Over a fine grid the result is in [-pi, pi) and differs from the input by k * 2pi. */
START_TEST(wrap_range_property)
{
    int i;
    for (i = -5000; i <= 5000; ++i) {
        const float a = (float)i * 0.0137f;
        float w = 0.0f;
        float k;
        ck_assert_int_eq(dock_angle_wrap(a, &w), DOCK_OK);
        ck_assert_msg((w >= -PI_F) && (w < PI_F), "a=%g w=%g", (double)a, (double)w);
        k = (a - w) / (2.0f * PI_F);
        ck_assert_msg(fabsf(k - roundf(k)) < 1e-4f, "a=%g w=%g", (double)a, (double)w);
    }
}
END_TEST

START_TEST(wrap_huge_finite)
{
    const float huge[4] = {1.0e30f, -1.0e30f, 3.4e38f, -3.4e38f};
    int i;
    for (i = 0; i < 4; ++i) {
        float w = 99.0f;
        ck_assert_int_eq(dock_angle_wrap(huge[i], &w), DOCK_OK);
        ck_assert(isfinite(w));
        ck_assert((w >= -PI_F) && (w < PI_F));
    }
}
END_TEST

/* Just below -pi: fmodf gives a tiny negative value, + 2pi rounds to 2pi, and the result would be
 * +pi (outside the half-open range) without the fold-back. Exact answer pi - 2.4e-7 rounds in
 * float to either 3.1415925 or (folded) -pi; both are in range and within 5e-7 of the exact angle
 * modulo 2 pi. */
START_TEST(wrap_rounding_at_pi)
{
    float a = nextafterf(-PI_F, -INFINITY);
    int k;
    for (k = 0; k < 8; ++k) {
        float w = 99.0f;
        ck_assert_int_eq(dock_angle_wrap(a, &w), DOCK_OK);
        ck_assert_msg((w >= -PI_F) && (w < PI_F), "a=%.9g w=%.9g", (double)a, (double)w);
        a = nextafterf(a, -INFINITY);
    }
}
END_TEST

START_TEST(wrap_invalid)
{
    float w = 99.0f;
    ck_assert_int_eq(dock_angle_wrap(NAN, &w), DOCK_E_INPUT_NONFINITE);
    ck_assert_float_eq(w, 0.0f);
    w = 99.0f;
    ck_assert_int_eq(dock_angle_wrap(INFINITY, &w), DOCK_E_INPUT_NONFINITE);
    ck_assert_float_eq(w, 0.0f);
    w = 99.0f;
    ck_assert_int_eq(dock_angle_wrap(-INFINITY, &w), DOCK_E_INPUT_NONFINITE);
    ck_assert_float_eq(w, 0.0f);
    ck_assert_int_eq(dock_angle_wrap(1.0f, NULL), DOCK_E_NULL);
}
END_TEST

typedef struct {
    const char *what;
    float a;
    float b;
    float expect;
    float tol;
} diff_case_t;

static const diff_case_t DIFF_CASES[] = {
    {"0.1 - (-0.1) = 0.2", 0.1f, -0.1f, 0.2f, 1e-6f},
    {"3 - (-3) = 6 - 2pi = -0.2831853", 3.0f, -3.0f, -0.2831853f, 4e-6f},
    {"-3 - 3 = -6 + 2pi = 0.2831853", -3.0f, 3.0f, 0.2831853f, 4e-6f},
    {"equal angles", 1.234f, 1.234f, 0.0f, 0.0f},
    {"7 - 0.5 = 6.5 - 2pi = 0.2168147", 7.0f, 0.5f, 0.2168147f, 4e-6f},
};

START_TEST(diff_table)
{
    const diff_case_t *c = &DIFF_CASES[_i];
    float d = 99.0f;
    ck_assert_int_eq(dock_angle_diff(c->a, c->b, &d), DOCK_OK);
    ck_assert_msg(fabsf(d - c->expect) <= c->tol, "%s: got %.9g", c->what, (double)d);
}
END_TEST

START_TEST(diff_invalid_and_huge)
{
    float d = 99.0f;
    ck_assert_int_eq(dock_angle_diff(NAN, 0.0f, &d), DOCK_E_INPUT_NONFINITE);
    ck_assert_float_eq(d, 0.0f);
    d = 99.0f;
    ck_assert_int_eq(dock_angle_diff(0.0f, INFINITY, &d), DOCK_E_INPUT_NONFINITE);
    ck_assert_float_eq(d, 0.0f);
    ck_assert_int_eq(dock_angle_diff(0.0f, 0.0f, NULL), DOCK_E_NULL);
    /* a - b would overflow to +Inf without wrapping first */
    ck_assert_int_eq(dock_angle_diff(3.0e38f, -3.0e38f, &d), DOCK_OK);
    ck_assert(isfinite(d) && (d >= -PI_F) && (d < PI_F));
}
END_TEST

static Suite *angle_suite(void)
{
    Suite *s = suite_create("dock_angle");
    TCase *tc;

    tc = tcase_create("wrap_values");
    tcase_add_loop_test(tc, wrap_table, 0, (int)(sizeof(WRAP_CASES) / sizeof(WRAP_CASES[0])));
    suite_add_tcase(s, tc);

    tc = tcase_create("wrap_range");
    tcase_add_test(tc, wrap_range_property);
    tcase_add_test(tc, wrap_huge_finite);
    tcase_add_test(tc, wrap_rounding_at_pi);
    suite_add_tcase(s, tc);

    tc = tcase_create("wrap_invalid");
    tcase_add_test(tc, wrap_invalid);
    suite_add_tcase(s, tc);

    tc = tcase_create("diff");
    tcase_add_loop_test(tc, diff_table, 0, (int)(sizeof(DIFF_CASES) / sizeof(DIFF_CASES[0])));
    tcase_add_test(tc, diff_invalid_and_huge);
    suite_add_tcase(s, tc);
    return s;
}

int main(void)
{
    SRunner *sr = srunner_create(angle_suite());
    int failed;
    srunner_run_all(sr, CK_NORMAL);
    failed = srunner_ntests_failed(sr);
    srunner_free(sr);
    return (failed == 0) ? EXIT_SUCCESS : EXIT_FAILURE;
}
