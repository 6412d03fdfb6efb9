/**
 * Check suite "dock_law": the dispatcher (libdock/dock_law.h) as a forwarder. What every law keeps
 * through it (NULLs, init marker and tag, bad input and parameters, reset) is the law contract
 * suite (test_law_contract.c).
 *  - names: every id <-> name (the stable names, written out here as the reference), unknown
 *    names and ids, NULL pointers;
 *  - default_params: equal to the law's own defaults with dt_s replaced, bad dt_s, unknown method;
 *  - init: an unknown method in the params leaves the state untagged and unmarked;
 *  - step: bit-identical to calling the law directly over a sequence of inputs (including invalid
 *    ones), refused when the state belongs to another method (state untouched, safe output).
 */
#include <check.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "law_test_util.h"
#include "libdock/dock_common.h"
#include "libdock/dock_law.h"

/* ---- names ---- */

static const char *const k_names[DOCK_METHOD_COUNT] = {"pure-pursuit", "pgcc",     "cross-track",  "fuzzy",
                                                       "touchdown",    "sideslip", "sliding-path", "alos-entry"};

START_TEST(test_ids_are_stable)
{
    /* docs/design.md: ids 1..8 in this order (they appear in logs and seeds): the survey's seven,
     * then ours. */
    ck_assert_int_eq(DOCK_METHOD_PURE_PURSUIT, 1);
    ck_assert_int_eq(DOCK_METHOD_PGCC, 2);
    ck_assert_int_eq(DOCK_METHOD_CROSS_TRACK, 3);
    ck_assert_int_eq(DOCK_METHOD_FUZZY, 4);
    ck_assert_int_eq(DOCK_METHOD_TOUCHDOWN, 5);
    ck_assert_int_eq(DOCK_METHOD_SIDESLIP, 6);
    ck_assert_int_eq(DOCK_METHOD_SLIDING_PATH, 7);
    ck_assert_int_eq(DOCK_METHOD_ALOS_ENTRY, 8);
    ck_assert_int_eq(DOCK_METHOD_COUNT, 8);
}
END_TEST

START_TEST(test_name_round_trip)
{
    dock_method_t m = (dock_method_t)(DOCK_METHOD_FIRST + _i);
    dock_method_t back = (dock_method_t)0;
    const char *name = NULL;
    ck_assert_int_eq(dock_method_name(m, &name), DOCK_OK);
    ck_assert_str_eq(name, k_names[_i]);
    ck_assert_int_eq(dock_method_from_name(k_names[_i], &back), DOCK_OK);
    ck_assert_int_eq(back, m);
}
END_TEST

START_TEST(test_unknown_names)
{
    static const struct {
        const char *desc;
        const char *name;
    } cases[] = {
        {"empty", ""},
        {"underscore spelling", "pure_pursuit"},
        {"upper case", "PGCC"},
        {"trailing space", "pgcc "},
        {"prefix of a name", "cross"},
        {"name plus suffix", "fuzzy2"},
        {"leading space", " fuzzy"},
    };
    size_t i;
    for (i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        dock_method_t out = (dock_method_t)99;
        ck_assert_msg(dock_method_from_name(cases[i].name, &out) == DOCK_E_UNKNOWN_METHOD, "%s", cases[i].desc);
        ck_assert_msg((int)out == 99, "%s: out written", cases[i].desc);
    }
}
END_TEST

START_TEST(test_unknown_ids_and_null)
{
    static const int bad[] = {0, DOCK_METHOD_COUNT + 1, -1, 100};
    size_t i;
    const char *name = "untouched";
    dock_method_t out;
    for (i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        ck_assert_int_eq(dock_method_name((dock_method_t)bad[i], &name), DOCK_E_UNKNOWN_METHOD);
        ck_assert_str_eq(name, "untouched");
    }
    ck_assert_int_eq(dock_method_name(DOCK_METHOD_PGCC, NULL), DOCK_E_NULL);
    ck_assert_int_eq(dock_method_from_name(NULL, &out), DOCK_E_NULL);
    ck_assert_int_eq(dock_method_from_name("pgcc", NULL), DOCK_E_NULL);
}
END_TEST

static int outputs_identical(const dock_output_t *a, const dock_output_t *b)
{
    return (memcmp(&a->heading_ref_rad, &b->heading_ref_rad, sizeof(float)) == 0) &&
           (memcmp(&a->surge_ref_mps, &b->surge_ref_mps, sizeof(float)) == 0) && (a->mode == b->mode) &&
           (a->flags == b->flags);
}

/* A short approach: valid inputs from 60 m out with a cross current, then one NaN, one out of
 * range docking speed, then valid again. */
#define SEQ_LEN 40
static dock_input_t seq_input(int k)
{
    dock_input_t in;
    in.x_m = -60.0f + 1.5f * (float)k;
    in.y_m = 4.0f - 0.1f * (float)k;
    in.heading_rad = -0.2f + 0.01f * (float)k;
    in.vel_x_mps = 1.0f;
    in.vel_y_mps = 0.1f;
    in.yaw_rate_radps = 0.01f;
    in.current_x_mps = 0.1f;
    in.current_y_mps = 0.25f;
    in.dock_speed_mps = 1.0f;
    if (k == 12) {
        in.y_m = NAN;
    }
    if (k == 13) {
        in.dock_speed_mps = -1.0f;
    }
    return in;
}

/* ---- default_params / validate / init ---- */

START_TEST(test_defaults_match_law)
{
    dock_method_t m = (dock_method_t)(DOCK_METHOD_FIRST + _i);
    dock_law_params_t p;
    dock_law_params_t ref;
    memset(&p, 0, sizeof p);
    memset(&ref, 0, sizeof ref);
    ck_assert_int_eq(dock_law_default_params(m, 0.05f, &p), DOCK_OK);
    ck_assert_int_eq(law_direct_defaults(m, &ref), DOCK_OK);
    ref.u.pure_pursuit.dt_s = 0.05f; /* dt_s: the first member of every law's params (row 0) */
    ck_assert_int_eq(p.method, m);
    ck_assert_float_eq(p.u.pure_pursuit.dt_s, 0.05f);
    ck_assert_msg(memcmp(&p.u, &ref.u, LAW_SIZES[m].params) == 0, "defaults differ from the law's own");
    ck_assert_int_eq(dock_law_validate(&p), DOCK_OK);
}
END_TEST

START_TEST(test_defaults_bad_arguments)
{
    static const struct {
        const char *desc;
        float dt_s;
        dock_status_t want;
    } cases[] = {
        {"zero step", 0.0f, DOCK_E_PARAM_RANGE},
        {"negative step", -0.1f, DOCK_E_PARAM_RANGE},
        {"step above DOCK_MAX_DT_S", DOCK_MAX_DT_S * 1.5f, DOCK_E_PARAM_RANGE},
        {"NaN step", NAN, DOCK_E_PARAM_NONFINITE},
        {"infinite step", INFINITY, DOCK_E_PARAM_NONFINITE},
    };
    size_t i;
    dock_law_params_t p;
    memset(&p, 0xA5, sizeof p);
    for (i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        dock_law_params_t before = p;
        ck_assert_msg(dock_law_default_params(DOCK_METHOD_PGCC, cases[i].dt_s, &p) == cases[i].want, "%s",
                      cases[i].desc);
        ck_assert_msg(memcmp(&before, &p, sizeof p) == 0, "%s: params written", cases[i].desc);
    }
    ck_assert_int_eq(dock_law_default_params((dock_method_t)0, 0.1f, &p), DOCK_E_UNKNOWN_METHOD);
    ck_assert_int_eq(dock_law_default_params((dock_method_t)(DOCK_METHOD_COUNT + 1), 0.1f, &p), DOCK_E_UNKNOWN_METHOD);
    ck_assert_int_eq(dock_law_default_params(DOCK_METHOD_FUZZY, 0.1f, NULL), DOCK_E_NULL);
    /* The largest step is accepted. */
    ck_assert_int_eq(dock_law_default_params(DOCK_METHOD_FUZZY, DOCK_MAX_DT_S, &p), DOCK_OK);
}
END_TEST

START_TEST(test_init_unknown_method)
{
    dock_law_params_t p;
    dock_law_state_t s;
    dock_input_t in = seq_input(0);
    dock_output_t out;
    memset(&s, 0, sizeof s);
    ck_assert_int_eq(dock_law_default_params(DOCK_METHOD_PGCC, 0.1f, &p), DOCK_OK);
    ck_assert_int_eq(dock_law_init(&s, &p), DOCK_OK);
    p.method = (dock_method_t)9;
    ck_assert_int_eq(dock_law_init(&s, &p), DOCK_E_UNKNOWN_METHOD);
    ck_assert_int_eq(s.method, 0);
    ck_assert_uint_eq(s.u.core.init_marker, 0u);
    p.method = DOCK_METHOD_PGCC;
    ck_assert_int_eq(dock_law_step(&s, &p, &in, &out), DOCK_E_STATE);
    ck_assert_float_eq(out.heading_ref_rad, -0.2f); /* the measured heading */
    ck_assert_uint_eq(out.flags, DOCK_FLAG_INPUT_INVALID);
    /* the law's own step on the member: its marker is cleared too */
    ck_assert_int_eq(dock_pgcc_step(&s.u.pgcc, &p.u.pgcc, &in, &out), DOCK_E_STATE);
}
END_TEST

/* ---- step ---- */

START_TEST(test_step_matches_law)
{
    dock_method_t m = (dock_method_t)(DOCK_METHOD_FIRST + _i);
    dock_law_params_t p;
    dock_law_state_t sd; /* through the dispatcher */
    dock_law_state_t sl; /* direct */
    int k;
    memset(&sd, 0, sizeof sd);
    memset(&sl, 0, sizeof sl);
    ck_assert_int_eq(dock_law_default_params(m, 0.1f, &p), DOCK_OK);
    ck_assert_int_eq(dock_law_init(&sd, &p), DOCK_OK);
    ck_assert_int_eq(law_direct_init(m, &sl, &p), DOCK_OK);
    for (k = 0; k < SEQ_LEN; k++) {
        dock_input_t in = seq_input(k);
        dock_output_t od;
        dock_output_t ol;
        dock_status_t std = dock_law_step(&sd, &p, &in, &od);
        dock_status_t stl = law_direct_step(m, &sl, &p, &in, &ol);
        ck_assert_msg(std == stl, "step %d: status %d vs %d", k, (int)std, (int)stl);
        ck_assert_msg(outputs_identical(&od, &ol), "step %d: outputs differ", k);
        ck_assert(isfinite(od.heading_ref_rad) && isfinite(od.surge_ref_mps));
        if ((k == 12) || (k == 13)) {
            ck_assert_int_ne(std, DOCK_OK);
            ck_assert_uint_ne(od.flags & DOCK_FLAG_INPUT_INVALID, 0u);
        } else {
            ck_assert_int_eq(std, DOCK_OK);
        }
    }
}
END_TEST

START_TEST(test_step_refuses_other_method)
{
    /* State initialised for law _i, params of the next law: refused, state untouched. */
    dock_method_t m = (dock_method_t)(DOCK_METHOD_FIRST + _i);
    dock_method_t other = (dock_method_t)(DOCK_METHOD_FIRST + (_i + 1) % DOCK_METHOD_COUNT);
    dock_law_params_t p;
    dock_law_params_t q;
    dock_law_state_t s;
    dock_law_state_t before;
    dock_input_t in = seq_input(0);
    dock_output_t out;
    memset(&s, 0, sizeof s);
    ck_assert_int_eq(dock_law_default_params(m, 0.1f, &p), DOCK_OK);
    ck_assert_int_eq(dock_law_default_params(other, 0.1f, &q), DOCK_OK);
    ck_assert_int_eq(dock_law_init(&s, &p), DOCK_OK);
    ck_assert_int_eq(dock_law_step(&s, &p, &in, &out), DOCK_OK);
    before = s;
    ck_assert_int_eq(dock_law_step(&s, &q, &in, &out), DOCK_E_STATE);
    ck_assert(memcmp(&before, &s, sizeof s) == 0);
    ck_assert_float_eq(out.heading_ref_rad, -0.2f);
    ck_assert_float_eq(out.surge_ref_mps, DOCK_SAFE_SURGE_MPS);
    ck_assert_uint_ne(out.flags & DOCK_FLAG_INPUT_INVALID, 0u);
    /* Unknown method in the params. */
    q.method = (dock_method_t)0;
    ck_assert_int_eq(dock_law_step(&s, &q, &in, &out), DOCK_E_UNKNOWN_METHOD);
    ck_assert(memcmp(&before, &s, sizeof s) == 0);
    ck_assert_uint_ne(out.flags & DOCK_FLAG_INPUT_INVALID, 0u);
}
END_TEST

static Suite *dock_law_suite(void)
{
    Suite *s = suite_create("dock_law");
    TCase *tc_names = tcase_create("names");
    TCase *tc_params = tcase_create("params_init");
    TCase *tc_step = tcase_create("step");
    tcase_add_test(tc_names, test_ids_are_stable);
    tcase_add_loop_test(tc_names, test_name_round_trip, 0, DOCK_METHOD_COUNT);
    tcase_add_test(tc_names, test_unknown_names);
    tcase_add_test(tc_names, test_unknown_ids_and_null);
    tcase_add_loop_test(tc_params, test_defaults_match_law, 0, DOCK_METHOD_COUNT);
    tcase_add_test(tc_params, test_defaults_bad_arguments);
    tcase_add_test(tc_params, test_init_unknown_method);
    tcase_add_loop_test(tc_step, test_step_matches_law, 0, DOCK_METHOD_COUNT);
    tcase_add_loop_test(tc_step, test_step_refuses_other_method, 0, DOCK_METHOD_COUNT);
    suite_add_tcase(s, tc_names);
    suite_add_tcase(s, tc_params);
    suite_add_tcase(s, tc_step);
    return s;
}

int main(void)
{
    SRunner *sr = srunner_create(dock_law_suite());
    int failed;
    srunner_run_all(sr, CK_NORMAL);
    failed = srunner_ntests_failed(sr);
    srunner_free(sr);
    return (failed == 0) ? EXIT_SUCCESS : EXIT_FAILURE;
}
