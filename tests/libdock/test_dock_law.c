/**
 * Check suite "dock_law": the dispatcher (libdock/dock_law.h).
 *  - names: every id <-> name, unknown names and ids, NULL pointers;
 *  - default_params: equal to the law's own defaults with dt_s replaced, bad dt_s, unknown method;
 *  - validate / init: forwarding of the law's verdict, state tag, refused step after a failed init;
 *  - step: bit-identical to calling the law directly over a sequence of inputs (including invalid
 *    ones), refused when the state belongs to another method (state untouched, safe output);
 *  - reset: back to the state of a fresh init.
 */
#include <check.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "libdock/dock_common.h"
#include "libdock/dock_law.h"

/* ---- names ---- */

static const char *const k_names[DOCK_METHOD_COUNT] = {"pure-pursuit", "pgcc",     "cross-track", "fuzzy",
                                                         "touchdown",    "sideslip", "sliding-path"};

START_TEST(test_ids_are_stable)
{
    /* docs/design.md: ids 1..7 in this order (they appear in logs and seeds). */
    ck_assert_int_eq(DOCK_METHOD_PURE_PURSUIT, 1);
    ck_assert_int_eq(DOCK_METHOD_PGCC, 2);
    ck_assert_int_eq(DOCK_METHOD_CROSS_TRACK, 3);
    ck_assert_int_eq(DOCK_METHOD_FUZZY, 4);
    ck_assert_int_eq(DOCK_METHOD_TOUCHDOWN, 5);
    ck_assert_int_eq(DOCK_METHOD_SIDESLIP, 6);
    ck_assert_int_eq(DOCK_METHOD_SLIDING_PATH, 7);
    ck_assert_int_eq(DOCK_METHOD_COUNT, 7);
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
    static const int bad[] = {0, 8, -1, 100};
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

/* ---- per-law direct calls, to compare with the dispatcher ---- */

/* Fills ref with the law's own defaults (dt_s replaced) in the same union layout. */
static dock_status_t direct_defaults(dock_method_t m, float dt_s, dock_law_params_t *ref)
{
    dock_status_t st = DOCK_E_UNKNOWN_METHOD;
    switch (m) {
    case DOCK_METHOD_PURE_PURSUIT:
        st = dock_pure_pursuit_default_params(&ref->u.pure_pursuit);
        ref->u.pure_pursuit.dt_s = dt_s;
        break;
    case DOCK_METHOD_PGCC:
        st = dock_pgcc_default_params(&ref->u.pgcc);
        ref->u.pgcc.dt_s = dt_s;
        break;
    case DOCK_METHOD_CROSS_TRACK:
        st = dock_cross_track_default_params(&ref->u.cross_track);
        ref->u.cross_track.dt_s = dt_s;
        break;
    case DOCK_METHOD_FUZZY:
        st = dock_fuzzy_default_params(&ref->u.fuzzy);
        ref->u.fuzzy.dt_s = dt_s;
        break;
    case DOCK_METHOD_TOUCHDOWN:
        st = dock_touchdown_default_params(&ref->u.touchdown);
        ref->u.touchdown.dt_s = dt_s;
        break;
    case DOCK_METHOD_SIDESLIP:
        st = dock_sideslip_default_params(&ref->u.sideslip);
        ref->u.sideslip.dt_s = dt_s;
        break;
    case DOCK_METHOD_SLIDING_PATH:
        st = dock_sliding_path_default_params(&ref->u.sliding_path);
        ref->u.sliding_path.dt_s = dt_s;
        break;
    default:
        break;
    }
    ref->method = m;
    return st;
}

static size_t params_size(dock_method_t m)
{
    size_t n = 0;
    switch (m) {
    case DOCK_METHOD_PURE_PURSUIT: n = sizeof(dock_pure_pursuit_params_t); break;
    case DOCK_METHOD_PGCC: n = sizeof(dock_pgcc_params_t); break;
    case DOCK_METHOD_CROSS_TRACK: n = sizeof(dock_cross_track_params_t); break;
    case DOCK_METHOD_FUZZY: n = sizeof(dock_fuzzy_params_t); break;
    case DOCK_METHOD_TOUCHDOWN: n = sizeof(dock_touchdown_params_t); break;
    case DOCK_METHOD_SIDESLIP: n = sizeof(dock_sideslip_params_t); break;
    case DOCK_METHOD_SLIDING_PATH: n = sizeof(dock_sliding_path_params_t); break;
    default: break;
    }
    return n;
}

/* Pointer to the dt_s member of the selected law. */
static float *params_dt(dock_law_params_t *p)
{
    float *dt = NULL;
    switch (p->method) {
    case DOCK_METHOD_PURE_PURSUIT: dt = &p->u.pure_pursuit.dt_s; break;
    case DOCK_METHOD_PGCC: dt = &p->u.pgcc.dt_s; break;
    case DOCK_METHOD_CROSS_TRACK: dt = &p->u.cross_track.dt_s; break;
    case DOCK_METHOD_FUZZY: dt = &p->u.fuzzy.dt_s; break;
    case DOCK_METHOD_TOUCHDOWN: dt = &p->u.touchdown.dt_s; break;
    case DOCK_METHOD_SIDESLIP: dt = &p->u.sideslip.dt_s; break;
    case DOCK_METHOD_SLIDING_PATH: dt = &p->u.sliding_path.dt_s; break;
    default: break;
    }
    return dt;
}

static dock_status_t direct_init(dock_law_state_t *s, const dock_law_params_t *p)
{
    dock_status_t st = DOCK_E_UNKNOWN_METHOD;
    switch (p->method) {
    case DOCK_METHOD_PURE_PURSUIT: st = dock_pure_pursuit_init(&s->u.pure_pursuit, &p->u.pure_pursuit); break;
    case DOCK_METHOD_PGCC: st = dock_pgcc_init(&s->u.pgcc, &p->u.pgcc); break;
    case DOCK_METHOD_CROSS_TRACK: st = dock_cross_track_init(&s->u.cross_track, &p->u.cross_track); break;
    case DOCK_METHOD_FUZZY: st = dock_fuzzy_init(&s->u.fuzzy, &p->u.fuzzy); break;
    case DOCK_METHOD_TOUCHDOWN: st = dock_touchdown_init(&s->u.touchdown, &p->u.touchdown); break;
    case DOCK_METHOD_SIDESLIP: st = dock_sideslip_init(&s->u.sideslip, &p->u.sideslip); break;
    case DOCK_METHOD_SLIDING_PATH: st = dock_sliding_path_init(&s->u.sliding_path, &p->u.sliding_path); break;
    default: break;
    }
    return st;
}

static dock_status_t direct_step(dock_law_state_t *s, const dock_law_params_t *p, const dock_input_t *in,
                                 dock_output_t *out)
{
    dock_status_t st = DOCK_E_UNKNOWN_METHOD;
    switch (p->method) {
    case DOCK_METHOD_PURE_PURSUIT:
        st = dock_pure_pursuit_step(&s->u.pure_pursuit, &p->u.pure_pursuit, in, out);
        break;
    case DOCK_METHOD_PGCC: st = dock_pgcc_step(&s->u.pgcc, &p->u.pgcc, in, out); break;
    case DOCK_METHOD_CROSS_TRACK: st = dock_cross_track_step(&s->u.cross_track, &p->u.cross_track, in, out); break;
    case DOCK_METHOD_FUZZY: st = dock_fuzzy_step(&s->u.fuzzy, &p->u.fuzzy, in, out); break;
    case DOCK_METHOD_TOUCHDOWN: st = dock_touchdown_step(&s->u.touchdown, &p->u.touchdown, in, out); break;
    case DOCK_METHOD_SIDESLIP: st = dock_sideslip_step(&s->u.sideslip, &p->u.sideslip, in, out); break;
    case DOCK_METHOD_SLIDING_PATH:
        st = dock_sliding_path_step(&s->u.sliding_path, &p->u.sliding_path, in, out);
        break;
    default: break;
    }
    return st;
}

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
    ck_assert_int_eq(direct_defaults(m, 0.05f, &ref), DOCK_OK);
    ck_assert_int_eq(p.method, m);
    ck_assert_float_eq(*params_dt(&p), 0.05f);
    ck_assert_msg(memcmp(&p.u, &ref.u, params_size(m)) == 0, "defaults differ from the law's own");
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
    ck_assert_int_eq(dock_law_default_params((dock_method_t)8, 0.1f, &p), DOCK_E_UNKNOWN_METHOD);
    ck_assert_int_eq(dock_law_default_params(DOCK_METHOD_FUZZY, 0.1f, NULL), DOCK_E_NULL);
    /* The largest step is accepted. */
    ck_assert_int_eq(dock_law_default_params(DOCK_METHOD_FUZZY, DOCK_MAX_DT_S, &p), DOCK_OK);
}
END_TEST

START_TEST(test_validate_forwards)
{
    dock_method_t m = (dock_method_t)(DOCK_METHOD_FIRST + _i);
    dock_law_params_t p;
    ck_assert_int_eq(dock_law_default_params(m, 0.1f, &p), DOCK_OK);
    *params_dt(&p) = NAN;
    ck_assert_int_eq(dock_law_validate(&p), DOCK_E_PARAM_NONFINITE);
    *params_dt(&p) = -1.0f;
    ck_assert_int_eq(dock_law_validate(&p), DOCK_E_PARAM_RANGE);
    p.method = (dock_method_t)0;
    ck_assert_int_eq(dock_law_validate(&p), DOCK_E_UNKNOWN_METHOD);
    ck_assert_int_eq(dock_law_validate(NULL), DOCK_E_NULL);
}
END_TEST

START_TEST(test_init_tags_state)
{
    dock_method_t m = (dock_method_t)(DOCK_METHOD_FIRST + _i);
    dock_law_params_t p;
    dock_law_state_t s;
    dock_input_t in = seq_input(0);
    dock_output_t out;
    memset(&s, 0, sizeof s);
    ck_assert_int_eq(dock_law_default_params(m, 0.1f, &p), DOCK_OK);
    ck_assert_int_eq(dock_law_init(&s, &p), DOCK_OK);
    ck_assert_int_eq(s.method, m);
    /* A failed init leaves the state untagged, so the next step is refused with the safe output:
     * held heading = measured heading (-0.2 rad), surge DOCK_SAFE_SURGE_MPS, INPUT_INVALID. */
    *params_dt(&p) = 0.0f;
    ck_assert_int_eq(dock_law_init(&s, &p), DOCK_E_PARAM_RANGE);
    ck_assert_int_eq(s.method, 0);
    *params_dt(&p) = 0.1f;
    ck_assert_int_eq(dock_law_step(&s, &p, &in, &out), DOCK_E_STATE);
    ck_assert_float_eq(out.heading_ref_rad, -0.2f);
    ck_assert_float_eq(out.surge_ref_mps, DOCK_SAFE_SURGE_MPS);
    ck_assert_uint_ne(out.flags & DOCK_FLAG_INPUT_INVALID, 0u);
    /* Unknown method and NULL pointers. */
    p.method = (dock_method_t)9;
    ck_assert_int_eq(dock_law_init(&s, &p), DOCK_E_UNKNOWN_METHOD);
    ck_assert_int_eq(s.method, 0);
    ck_assert_int_eq(dock_law_init(NULL, &p), DOCK_E_NULL);
    ck_assert_int_eq(dock_law_init(&s, NULL), DOCK_E_NULL);
}
END_TEST

/* ---- step / reset ---- */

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
    ck_assert_int_eq(direct_init(&sl, &p), DOCK_OK);
    for (k = 0; k < SEQ_LEN; k++) {
        dock_input_t in = seq_input(k);
        dock_output_t od;
        dock_output_t ol;
        dock_status_t std = dock_law_step(&sd, &p, &in, &od);
        dock_status_t stl = direct_step(&sl, &p, &in, &ol);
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

START_TEST(test_step_null)
{
    dock_law_params_t p;
    dock_law_state_t s;
    dock_input_t in = seq_input(0);
    dock_output_t out;
    ck_assert_int_eq(dock_law_default_params(DOCK_METHOD_CROSS_TRACK, 0.1f, &p), DOCK_OK);
    ck_assert_int_eq(dock_law_init(&s, &p), DOCK_OK);
    out.flags = 0u;
    ck_assert_int_eq(dock_law_step(NULL, &p, &in, &out), DOCK_E_NULL);
    ck_assert_uint_ne(out.flags & DOCK_FLAG_INPUT_INVALID, 0u);
    ck_assert_float_eq(out.heading_ref_rad, -0.2f);
    out.flags = 0u;
    ck_assert_int_eq(dock_law_step(&s, NULL, &in, &out), DOCK_E_NULL);
    ck_assert_uint_ne(out.flags & DOCK_FLAG_INPUT_INVALID, 0u);
    /* No input: the safe output has no measured heading to hold, so it holds 0. */
    out.flags = 0u;
    ck_assert_int_eq(dock_law_step(&s, &p, NULL, &out), DOCK_E_NULL);
    ck_assert_uint_ne(out.flags & DOCK_FLAG_INPUT_INVALID, 0u);
    ck_assert_float_eq(out.heading_ref_rad, 0.0f);
    ck_assert_int_eq(dock_law_step(&s, &p, &in, NULL), DOCK_E_NULL);
}
END_TEST

START_TEST(test_reset)
{
    dock_method_t m = (dock_method_t)(DOCK_METHOD_FIRST + _i);
    dock_law_params_t p;
    dock_law_state_t s;
    dock_law_state_t fresh;
    int k;
    memset(&s, 0, sizeof s);
    memset(&fresh, 0, sizeof fresh);
    ck_assert_int_eq(dock_law_default_params(m, 0.1f, &p), DOCK_OK);
    ck_assert_int_eq(dock_law_init(&s, &p), DOCK_OK);
    ck_assert_int_eq(dock_law_init(&fresh, &p), DOCK_OK);
    for (k = 0; k < SEQ_LEN; k++) {
        dock_input_t in = seq_input(k);
        dock_output_t out;
        (void)dock_law_step(&s, &p, &in, &out);
    }
    ck_assert_int_eq(dock_law_reset(&s), DOCK_OK);
    ck_assert_int_eq(s.method, m);
    /* After reset the law behaves as after a fresh init. */
    for (k = 0; k < SEQ_LEN; k++) {
        dock_input_t in = seq_input(k);
        dock_output_t o1;
        dock_output_t o2;
        dock_status_t s1 = dock_law_step(&s, &p, &in, &o1);
        dock_status_t s2 = dock_law_step(&fresh, &p, &in, &o2);
        ck_assert_int_eq(s1, s2);
        ck_assert_msg(outputs_identical(&o1, &o2), "step %d after reset differs from a fresh init", k);
    }
    ck_assert_int_eq(dock_law_reset(NULL), DOCK_E_NULL);
    memset(&s, 0, sizeof s);
    ck_assert_int_eq(dock_law_reset(&s), DOCK_E_STATE);
}
END_TEST

static Suite *dock_law_suite(void)
{
    Suite *s = suite_create("dock_law");
    TCase *tc_names = tcase_create("names");
    TCase *tc_params = tcase_create("params_init");
    TCase *tc_step = tcase_create("step_reset");
    tcase_add_test(tc_names, test_ids_are_stable);
    tcase_add_loop_test(tc_names, test_name_round_trip, 0, DOCK_METHOD_COUNT);
    tcase_add_test(tc_names, test_unknown_names);
    tcase_add_test(tc_names, test_unknown_ids_and_null);
    tcase_add_loop_test(tc_params, test_defaults_match_law, 0, DOCK_METHOD_COUNT);
    tcase_add_test(tc_params, test_defaults_bad_arguments);
    tcase_add_loop_test(tc_params, test_validate_forwards, 0, DOCK_METHOD_COUNT);
    tcase_add_loop_test(tc_params, test_init_tags_state, 0, DOCK_METHOD_COUNT);
    tcase_add_loop_test(tc_step, test_step_matches_law, 0, DOCK_METHOD_COUNT);
    tcase_add_loop_test(tc_step, test_step_refuses_other_method, 0, DOCK_METHOD_COUNT);
    tcase_add_test(tc_step, test_step_null);
    tcase_add_loop_test(tc_step, test_reset, 0, DOCK_METHOD_COUNT);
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
