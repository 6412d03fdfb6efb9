/**
 * Check suite "params": the parameter descriptor tables (libdock/dock_params.h).
 *  - the table functions on a table of this suite's own, with REAL rows of every bound form and a
 *    CHOICE row (no law has one yet, so the CHOICE path is exercised here): defaults, the row
 *    check and its order (non-finite before out of range, first offending row), get / set (range
 *    checked, params untouched on error, CHOICE values integral), find, NULL and index errors;
 *  - the calls on a law's table: NULL and unknown-method errors with outputs untouched.
 * The per-law side (every row of every law rejected and named) is the law contract suite.
 */
#include <check.h>
#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "libdock/dock_law.h"
#include "libdock/dock_params.h"

/* The suite's own params struct: a rate > 0, an any-finite offset, a CHOICE of 3 end points, a
 * gain in [0, 2] and a two-element band. */
typedef struct {
    float rate_hz;
    float offset_m;
    int32_t end_point;
    float gain;
    float band_m[2];
} own_params_t;

static const char *const END_POINT_NAMES[3] = {"entrance", "centre", "throat"};

#define OWN_ROW(field, unit, lo, hi, def)                                                                              \
    {                                                                                                                  \
#field, unit, (uint16_t)offsetof(own_params_t, field), (uint8_t)DOCK_PARAM_REAL, lo, hi, def, NULL             \
    }
static const dock_param_desc_t OWN[] = {
    OWN_ROW(rate_hz, "Hz", DOCK_PARAM_MIN_POSITIVE, 100.0f, 10.0f),
    OWN_ROW(offset_m, "m", -DOCK_PARAM_MAX_FINITE, DOCK_PARAM_MAX_FINITE, -0.5f),
    {"end_point", "1", (uint16_t)offsetof(own_params_t, end_point), (uint8_t)DOCK_PARAM_CHOICE, 0.0f, 2.0f, 1.0f,
     END_POINT_NAMES},
    OWN_ROW(gain, "1", 0.0f, 2.0f, 0.5f),
    OWN_ROW(band_m[0], "m", 0.0f, 1.0f, 0.25f),
    OWN_ROW(band_m[1], "m", 0.0f, 1.0f, 0.5f),
};
#define N_OWN         ((uint32_t)(sizeof OWN / sizeof OWN[0]))
#define ROW_END_POINT 2u

static own_params_t own_defaults(void)
{
    own_params_t p;
    memset(&p, 0x5A, sizeof p);
    ck_assert_int_eq(dock_param_table_defaults(OWN, N_OWN, &p), DOCK_OK);
    return p;
}

START_TEST(defaults)
{
    const own_params_t p = own_defaults();
    int32_t bad = 99;
    ck_assert_float_eq(p.rate_hz, 10.0f);
    ck_assert_float_eq(p.offset_m, -0.5f);
    ck_assert_int_eq(p.end_point, 1);
    ck_assert_float_eq(p.gain, 0.5f);
    ck_assert_float_eq(p.band_m[0], 0.25f);
    ck_assert_float_eq(p.band_m[1], 0.5f);
    ck_assert_int_eq(dock_param_table_check(OWN, N_OWN, &p, &bad), DOCK_OK);
    ck_assert_int_eq(bad, -1);
    ck_assert_int_eq(dock_param_table_check(OWN, N_OWN, &p, NULL), DOCK_OK);
    ck_assert_int_eq(OWN[ROW_END_POINT].choice_names[2][0], 't');
}
END_TEST

/* One row changed from the defaults: the status and the row named. */
typedef struct {
    const char *what;
    uint32_t row;
    float value;    /* REAL rows */
    int32_t choice; /* the CHOICE row */
    dock_status_t expect;
} check_case_t;

static const check_case_t CHECKS[] = {
    {"rate 0 (the inclusive form of > 0)", 0u, 0.0f, 1, DOCK_E_PARAM_RANGE},
    {"rate -0", 0u, -0.0f, 1, DOCK_E_PARAM_RANGE},
    {"rate at the smallest positive float", 0u, DOCK_PARAM_MIN_POSITIVE, 1, DOCK_OK},
    {"rate at its maximum", 0u, 100.0f, 1, DOCK_OK},
    {"rate just above", 0u, 100.00001f, 1, DOCK_E_PARAM_RANGE},
    {"rate NaN", 0u, NAN, 1, DOCK_E_PARAM_NONFINITE},
    {"offset any finite value", 1u, -3.0e38f, 1, DOCK_OK},
    {"offset +Inf", 1u, INFINITY, 1, DOCK_E_PARAM_NONFINITE},
    {"offset -Inf", 1u, -INFINITY, 1, DOCK_E_PARAM_NONFINITE},
    {"choice 0", ROW_END_POINT, 0.0f, 0, DOCK_OK},
    {"choice 2 (the last)", ROW_END_POINT, 0.0f, 2, DOCK_OK},
    {"choice 3", ROW_END_POINT, 0.0f, 3, DOCK_E_PARAM_RANGE},
    {"choice -1", ROW_END_POINT, 0.0f, -1, DOCK_E_PARAM_RANGE},
    {"choice INT32_MIN", ROW_END_POINT, 0.0f, INT32_MIN, DOCK_E_PARAM_RANGE},
    {"gain -1e-30", 3u, -1.0e-30f, 1, DOCK_E_PARAM_RANGE},
    {"band end 1.5", 5u, 1.5f, 1, DOCK_E_PARAM_RANGE},
};

START_TEST(check_rows)
{
    const check_case_t *c = &CHECKS[_i];
    own_params_t p = own_defaults();
    int32_t bad = 99;
    if (c->row == ROW_END_POINT) {
        p.end_point = c->choice;
    } else {
        *(float *)(void *)((unsigned char *)&p + OWN[c->row].offset) = c->value;
    }
    ck_assert_msg(dock_param_table_check(OWN, N_OWN, &p, &bad) == c->expect, "%s", c->what);
    ck_assert_msg(bad == ((c->expect == DOCK_OK) ? -1 : (int32_t)c->row), "%s: index %d", c->what, (int)bad);
}
END_TEST

START_TEST(check_order)
{
    own_params_t p = own_defaults();
    int32_t bad = 99;
    /* two rows out of range: the first is named */
    p.gain = 3.0f;
    p.band_m[1] = -1.0f;
    ck_assert_int_eq(dock_param_table_check(OWN, N_OWN, &p, &bad), DOCK_E_PARAM_RANGE);
    ck_assert_int_eq(bad, 3);
    /* an out-of-range CHOICE before a NaN: non-finite first, at its row */
    p = own_defaults();
    p.end_point = 7;
    p.band_m[0] = NAN;
    ck_assert_int_eq(dock_param_table_check(OWN, N_OWN, &p, &bad), DOCK_E_PARAM_NONFINITE);
    ck_assert_int_eq(bad, 4);
    /* a NaN before an out-of-range row */
    p = own_defaults();
    p.rate_hz = NAN;
    p.gain = 9.0f;
    ck_assert_int_eq(dock_param_table_check(OWN, N_OWN, &p, &bad), DOCK_E_PARAM_NONFINITE);
    ck_assert_int_eq(bad, 0);
    /* an empty table: nothing to check */
    ck_assert_int_eq(dock_param_table_check(OWN, 0u, &p, &bad), DOCK_OK);
    ck_assert_int_eq(bad, -1);
}
END_TEST

START_TEST(get_set)
{
    own_params_t p = own_defaults();
    own_params_t before;
    float v = 42.0f;
    /* REAL */
    ck_assert_int_eq(dock_param_table_set(OWN, N_OWN, &p, 3u, 2.0f), DOCK_OK);
    ck_assert_int_eq(dock_param_table_get(OWN, N_OWN, &p, 3u, &v), DOCK_OK);
    ck_assert_float_eq(v, 2.0f);
    ck_assert_float_eq(p.gain, 2.0f);
    /* CHOICE: integral values in 0..n-1, stored as int32_t */
    ck_assert_int_eq(dock_param_table_set(OWN, N_OWN, &p, ROW_END_POINT, 2.0f), DOCK_OK);
    ck_assert_int_eq(p.end_point, 2);
    ck_assert_int_eq(dock_param_table_get(OWN, N_OWN, &p, ROW_END_POINT, &v), DOCK_OK);
    ck_assert_float_eq(v, 2.0f);
    ck_assert_int_eq(dock_param_table_set(OWN, N_OWN, &p, ROW_END_POINT, -0.0f), DOCK_OK); /* -0 is 0 */
    ck_assert_int_eq(p.end_point, 0);
    /* refused values leave the params as they were */
    memcpy(&before, &p, sizeof p);
    ck_assert_int_eq(dock_param_table_set(OWN, N_OWN, &p, ROW_END_POINT, 1.5f), DOCK_E_PARAM_RANGE);
    ck_assert_int_eq(dock_param_table_set(OWN, N_OWN, &p, ROW_END_POINT, 3.0f), DOCK_E_PARAM_RANGE);
    ck_assert_int_eq(dock_param_table_set(OWN, N_OWN, &p, ROW_END_POINT, -1.0f), DOCK_E_PARAM_RANGE);
    ck_assert_int_eq(dock_param_table_set(OWN, N_OWN, &p, ROW_END_POINT, NAN), DOCK_E_PARAM_NONFINITE);
    ck_assert_int_eq(dock_param_table_set(OWN, N_OWN, &p, 0u, 0.0f), DOCK_E_PARAM_RANGE);
    ck_assert_int_eq(dock_param_table_set(OWN, N_OWN, &p, 0u, -INFINITY), DOCK_E_PARAM_NONFINITE);
    ck_assert_int_eq(dock_param_table_set(OWN, N_OWN, &p, 1u, INFINITY), DOCK_E_PARAM_NONFINITE);
    ck_assert_int_eq(dock_param_table_set(OWN, N_OWN, &p, 3u, 2.0000002f), DOCK_E_PARAM_RANGE);
    ck_assert_int_eq(dock_param_table_set(OWN, N_OWN, &p, N_OWN, 1.0f), DOCK_E_PARAM_RANGE);
    ck_assert_int_eq(dock_param_table_set(OWN, N_OWN, NULL, 3u, 1.0f), DOCK_E_NULL);
    ck_assert_int_eq(dock_param_table_set(NULL, N_OWN, &p, 3u, 1.0f), DOCK_E_NULL);
    ck_assert(memcmp(&before, &p, sizeof p) == 0);
    /* get errors leave the value as it was */
    v = 42.0f;
    ck_assert_int_eq(dock_param_table_get(OWN, N_OWN, &p, N_OWN, &v), DOCK_E_PARAM_RANGE);
    ck_assert_int_eq(dock_param_table_get(OWN, N_OWN, NULL, 0u, &v), DOCK_E_NULL);
    ck_assert_int_eq(dock_param_table_get(NULL, N_OWN, &p, 0u, &v), DOCK_E_NULL);
    ck_assert_float_eq(v, 42.0f);
    ck_assert_int_eq(dock_param_table_get(OWN, N_OWN, &p, 0u, NULL), DOCK_E_NULL);
}
END_TEST

START_TEST(find_and_nulls)
{
    own_params_t p;
    uint32_t i = 77u;
    int32_t bad = 99;
    ck_assert_int_eq(dock_param_table_find(OWN, N_OWN, "band_m[1]", &i), DOCK_OK);
    ck_assert_uint_eq(i, 5u);
    ck_assert_int_eq(dock_param_table_find(OWN, N_OWN, "end_point", &i), DOCK_OK);
    ck_assert_uint_eq(i, ROW_END_POINT);
    i = 77u;
    ck_assert_int_eq(dock_param_table_find(OWN, N_OWN, "band_m", &i), DOCK_E_PARAM_RANGE); /* a prefix */
    ck_assert_int_eq(dock_param_table_find(OWN, N_OWN, "gain2", &i), DOCK_E_PARAM_RANGE);  /* longer */
    ck_assert_int_eq(dock_param_table_find(OWN, N_OWN, "GAIN", &i), DOCK_E_PARAM_RANGE);   /* case */
    ck_assert_int_eq(dock_param_table_find(OWN, 3u, "gain", &i), DOCK_E_PARAM_RANGE);      /* past count */
    ck_assert_int_eq(dock_param_table_find(OWN, N_OWN, NULL, &i), DOCK_E_NULL);
    ck_assert_int_eq(dock_param_table_find(OWN, N_OWN, "gain", NULL), DOCK_E_NULL);
    ck_assert_int_eq(dock_param_table_find(NULL, N_OWN, "gain", &i), DOCK_E_NULL);
    ck_assert_uint_eq(i, 77u);
    memset(&p, 0x5A, sizeof p);
    ck_assert_int_eq(dock_param_table_defaults(NULL, N_OWN, &p), DOCK_E_NULL);
    ck_assert_int_eq(dock_param_table_defaults(OWN, N_OWN, NULL), DOCK_E_NULL);
    {
        own_params_t q;
        memset(&q, 0x5A, sizeof q);
        ck_assert(memcmp(&p, &q, sizeof p) == 0); /* untouched */
    }
    ck_assert_int_eq(dock_param_table_check(NULL, N_OWN, &p, &bad), DOCK_E_NULL);
    ck_assert_int_eq(bad, -1);
    bad = 99;
    ck_assert_int_eq(dock_param_table_check(OWN, N_OWN, NULL, &bad), DOCK_E_NULL);
    ck_assert_int_eq(bad, -1);
}
END_TEST

/* ---- the calls on a law's table ----------------------------------------------------------------- */

START_TEST(law_calls_errors)
{
    dock_law_params_t p;
    dock_law_params_t before;
    const dock_param_desc_t *table = (const dock_param_desc_t *)&p; /* sentinels */
    uint32_t count = 77u;
    uint32_t index = 77u;
    int32_t bad = 99;
    float v = 42.0f;
    ck_assert_int_eq(dock_law_default_params(DOCK_METHOD_PGCC, 0.1f, &p), DOCK_OK);
    ck_assert_int_eq(dock_law_param_table((dock_method_t)0, &table, &count), DOCK_E_UNKNOWN_METHOD);
    ck_assert_int_eq(dock_law_param_table((dock_method_t)(DOCK_METHOD_COUNT + 1), &table, &count),
                     DOCK_E_UNKNOWN_METHOD);
    ck_assert_int_eq(dock_law_param_table(DOCK_METHOD_PGCC, NULL, &count), DOCK_E_NULL);
    ck_assert_int_eq(dock_law_param_table(DOCK_METHOD_PGCC, &table, NULL), DOCK_E_NULL);
    ck_assert(table == (const dock_param_desc_t *)&p);
    ck_assert_uint_eq(count, 77u);
    ck_assert_int_eq(dock_law_param_find((dock_method_t)0, "dt_s", &index), DOCK_E_UNKNOWN_METHOD);
    ck_assert_int_eq(dock_law_param_find(DOCK_METHOD_PGCC, NULL, &index), DOCK_E_NULL);
    ck_assert_int_eq(dock_law_param_find(DOCK_METHOD_PGCC, "dt_s", NULL), DOCK_E_NULL);
    ck_assert_uint_eq(index, 77u);
    ck_assert_int_eq(dock_law_param_find(DOCK_METHOD_PGCC, "crab_limit_rad", &index), DOCK_OK);
    ck_assert_uint_eq(index, 2u);
    ck_assert_int_eq(dock_law_param_get(NULL, 0u, &v), DOCK_E_NULL);
    ck_assert_int_eq(dock_law_param_get(&p, 0u, NULL), DOCK_E_NULL);
    ck_assert_int_eq(dock_law_param_set(NULL, 0u, 0.2f), DOCK_E_NULL);
    ck_assert_int_eq(dock_law_param_check(NULL, &bad), DOCK_E_NULL);
    ck_assert_int_eq(bad, -1);
    ck_assert_int_eq(dock_law_param_check(NULL, NULL), DOCK_E_NULL);
    before = p;
    p.method = (dock_method_t)9;
    before.method = (dock_method_t)9;
    ck_assert_int_eq(dock_law_param_get(&p, 0u, &v), DOCK_E_UNKNOWN_METHOD);
    ck_assert_float_eq(v, 42.0f);
    ck_assert_int_eq(dock_law_param_set(&p, 0u, 0.2f), DOCK_E_UNKNOWN_METHOD);
    ck_assert(memcmp(&p, &before, sizeof p) == 0);
    bad = 99;
    ck_assert_int_eq(dock_law_param_check(&p, &bad), DOCK_E_UNKNOWN_METHOD);
    ck_assert_int_eq(bad, -1);
    ck_assert_int_eq(dock_law_validate(&p), DOCK_E_UNKNOWN_METHOD);
}
END_TEST

static Suite *params_suite(void)
{
    Suite *s = suite_create("params");
    TCase *tc = tcase_create("own_table");
    tcase_add_test(tc, defaults);
    tcase_add_loop_test(tc, check_rows, 0, (int)(sizeof CHECKS / sizeof CHECKS[0]));
    tcase_add_test(tc, check_order);
    tcase_add_test(tc, get_set);
    tcase_add_test(tc, find_and_nulls);
    suite_add_tcase(s, tc);
    tc = tcase_create("law_tables");
    tcase_add_test(tc, law_calls_errors);
    suite_add_tcase(s, tc);
    return s;
}

int main(void)
{
    SRunner *sr = srunner_create(params_suite());
    int failed;
    srunner_run_all(sr, CK_NORMAL);
    failed = srunner_ntests_failed(sr);
    srunner_free(sr);
    return (failed == 0) ? EXIT_SUCCESS : EXIT_FAILURE;
}
