/**
 * Check suite "api_errors": every public function's NULL / invalid arguments, and what its header
 * promises about its outputs and state afterwards (written, zeroed or untouched), checked against
 * outputs and states filled with a sentinel first. This suite walks the shared modules and the
 * dispatcher's default_params; the rest is walked where its own behaviour is tested:
 *   dock_common.h, dock_angle.h, dock_pid.h, dock_ilos.h, dock_hysteresis.h,
 *   dock_fuzzy_tables.h, dock_law_default_params                          here
 *   dock_<law>_default_params / validate / init / reset / step (all seven),
 *   dock_law_validate / init / reset / step                               test_law_contract.c
 *   dock_param_table_*, dock_law_param_*                                  test_params.c,
 *                                                                         test_law_contract.c
 *   dock_method_from_name, dock_method_name                               test_dock_law.c
 *   dock_fuzzy_firing                                                     test_fuzzy.c
 */
#include <check.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "core_test_util.h"
#include "libdock/dock_angle.h"
#include "libdock/dock_common.h"
#include "libdock/dock_fuzzy_tables.h"
#include "libdock/dock_hysteresis.h"
#include "libdock/dock_ilos.h"
#include "libdock/dock_law.h"
#include "libdock/dock_pid.h"

#define SENTINEL_F 1234.5f
#define SENTINEL_U 0xC0FFEEu

/* ---- dock_common.h ------------------------------------------------------------------------------ */

START_TEST(common)
{
    dock_output_t out;
    const dock_input_t in = core_input(-10.0f, 1.0f, 0.3f, 0.0f, 0.0f, 1.0f);
    ck_assert_int_eq(dock_input_check(NULL), DOCK_E_NULL);
    ck_assert_int_eq(dock_safe_output(0.5f, 1u, &in, 3, NULL), DOCK_E_NULL);
    /* no input and nothing held: heading 0 (dock_common.h) */
    memset(&out, 0x5A, sizeof out);
    ck_assert_int_eq(dock_safe_output(0.5f, 0u, NULL, 3, &out), DOCK_OK);
    ck_assert_float_eq(out.heading_ref_rad, 0.0f);
    ck_assert_float_eq(out.surge_ref_mps, DOCK_SAFE_SURGE_MPS);
    ck_assert_int_eq(out.mode, 3);
    ck_assert_uint_eq(out.flags, DOCK_FLAG_INPUT_INVALID);
    /* a held heading that is not finite is not held: the measured one */
    ck_assert_int_eq(dock_safe_output(NAN, 1u, &in, 3, &out), DOCK_OK);
    ck_assert_float_eq(out.heading_ref_rad, 0.3f);
    ck_assert_int_eq(dock_dt_check(NAN), DOCK_E_PARAM_NONFINITE);
    ck_assert_int_eq(dock_dt_check(-INFINITY), DOCK_E_PARAM_NONFINITE);
    ck_assert_int_eq(dock_dt_check(0.0f), DOCK_E_PARAM_RANGE);
    ck_assert_int_eq(dock_dt_check(nextafterf(DOCK_MAX_DT_S, INFINITY)), DOCK_E_PARAM_RANGE);
    ck_assert_int_eq(dock_dt_check(DOCK_MAX_DT_S), DOCK_OK);
}
END_TEST

/* ---- dock_angle.h: DOCK_E_NULL; DOCK_E_INPUT_NONFINITE (out set to 0) --------------------------- */

START_TEST(angle)
{
    float out = SENTINEL_F;
    ck_assert_int_eq(dock_angle_wrap(1.0f, NULL), DOCK_E_NULL);
    ck_assert_int_eq(dock_angle_wrap(NAN, &out), DOCK_E_INPUT_NONFINITE);
    ck_assert_float_eq(out, 0.0f);
    out = SENTINEL_F;
    ck_assert_int_eq(dock_angle_wrap(-INFINITY, &out), DOCK_E_INPUT_NONFINITE);
    ck_assert_float_eq(out, 0.0f);
    ck_assert_int_eq(dock_angle_diff(1.0f, 2.0f, NULL), DOCK_E_NULL);
    out = SENTINEL_F;
    ck_assert_int_eq(dock_angle_diff(1.0f, NAN, &out), DOCK_E_INPUT_NONFINITE);
    ck_assert_float_eq(out, 0.0f);
    out = SENTINEL_F;
    ck_assert_int_eq(dock_angle_diff(INFINITY, 1.0f, &out), DOCK_E_INPUT_NONFINITE);
    ck_assert_float_eq(out, 0.0f);
}
END_TEST

/* ---- dock_pid.h ---------------------------------------------------------------------------------- */

typedef dock_status_t (*pid_step_fn)(dock_pid_state_t *, const dock_pid_params_t *, float, float, float *, uint32_t *);

static dock_status_t pid_step_d(dock_pid_state_t *s, const dock_pid_params_t *p, float e, float dt, float *u,
                                uint32_t *f)
{
    return dock_pid_step(s, p, e, dt, u, f);
}

static dock_status_t pid_step_r(dock_pid_state_t *s, const dock_pid_params_t *p, float e, float dt, float *u,
                                uint32_t *f)
{
    return dock_pid_step_rate(s, p, e, 0.25f, dt, u, f);
}

/* Both steps: DOCK_E_NULL (output 0 when given); non-finite / out-of-range error or dt_s: state
 * untouched, output 0; flags untouched on every error. */
START_TEST(pid)
{
    static const pid_step_fn steps[2] = {pid_step_d, pid_step_r};
    const dock_pid_params_t p = {0.5f, 0.1f, 0.2f, 1.0f, 2.0f, 0.0f};
    dock_pid_params_t bad = p;
    int k;
    ck_assert_int_eq(dock_pid_validate(NULL), DOCK_E_NULL);
    ck_assert_int_eq(dock_pid_reset(NULL), DOCK_E_NULL);
    bad.output_limit = 0.0f;
    ck_assert_int_eq(dock_pid_validate(&bad), DOCK_E_PARAM_RANGE);
    bad.kd = NAN;
    ck_assert_int_eq(dock_pid_validate(&bad), DOCK_E_PARAM_NONFINITE);
    for (k = 0; k < 2; ++k) {
        static const struct {
            float e, dt;
            dock_status_t expect;
        } bad_in[] = {
            {NAN, 0.1f, DOCK_E_INPUT_NONFINITE}, {INFINITY, 0.1f, DOCK_E_INPUT_NONFINITE},
            {1.0f, NAN, DOCK_E_INPUT_NONFINITE}, {2.0e6f, 0.1f, DOCK_E_INPUT_RANGE},
            {1.0f, 0.0f, DOCK_E_INPUT_RANGE},    {1.0f, 11.0f, DOCK_E_INPUT_RANGE},
        };
        dock_pid_state_t s;
        dock_pid_state_t before;
        float u = SENTINEL_F;
        uint32_t flags = SENTINEL_U;
        size_t j;
        ck_assert_int_eq(dock_pid_reset(&s), DOCK_OK);
        ck_assert_int_eq(steps[k](&s, &p, 1.0f, 0.1f, &u, &flags), DOCK_OK);
        flags = SENTINEL_U;
        memcpy(&before, &s, sizeof s);
        u = SENTINEL_F;
        ck_assert_int_eq(steps[k](NULL, &p, 1.0f, 0.1f, &u, &flags), DOCK_E_NULL);
        ck_assert_float_eq(u, 0.0f);
        u = SENTINEL_F;
        ck_assert_int_eq(steps[k](&s, NULL, 1.0f, 0.1f, &u, &flags), DOCK_E_NULL);
        ck_assert_float_eq(u, 0.0f);
        ck_assert_int_eq(steps[k](&s, &p, 1.0f, 0.1f, NULL, &flags), DOCK_E_NULL);
        for (j = 0; j < sizeof bad_in / sizeof bad_in[0]; ++j) {
            u = SENTINEL_F;
            ck_assert_int_eq(steps[k](&s, &p, bad_in[j].e, bad_in[j].dt, &u, &flags), bad_in[j].expect);
            ck_assert_float_eq(u, 0.0f);
        }
        ck_assert(memcmp(&before, &s, sizeof s) == 0);
        ck_assert_uint_eq(flags, SENTINEL_U);
    }
    /* dock_pid_step_rate: the rate itself */
    {
        dock_pid_state_t s;
        float u = SENTINEL_F;
        uint32_t flags = SENTINEL_U;
        ck_assert_int_eq(dock_pid_reset(&s), DOCK_OK);
        ck_assert_int_eq(dock_pid_step_rate(&s, &p, 1.0f, NAN, 0.1f, &u, &flags), DOCK_E_INPUT_NONFINITE);
        ck_assert_float_eq(u, 0.0f);
        u = SENTINEL_F;
        ck_assert_int_eq(dock_pid_step_rate(&s, &p, 1.0f, -2.0e6f, 0.1f, &u, &flags), DOCK_E_INPUT_RANGE);
        ck_assert_float_eq(u, 0.0f);
        ck_assert_float_eq(s.integral, 0.0f);
        ck_assert_uint_eq(s.has_prev, 0u);
        ck_assert_uint_eq(flags, SENTINEL_U);
    }
}
END_TEST

/* ---- dock_ilos.h: DOCK_E_NULL (heading NULL: nothing written; state or params NULL: heading =
 * wrapped path angle); non-finite / out-of-range inputs: state untouched, heading = wrapped path
 * angle (0 when that is not finite); flags untouched on every error ----------------------------- */

START_TEST(ilos)
{
    const dock_ilos_params_t p = {5.5f, 0.5f, 25.0f};
    dock_ilos_params_t bad = p;
    dock_ilos_state_t s;
    dock_ilos_state_t before;
    float h = SENTINEL_F;
    uint32_t flags = SENTINEL_U;
    static const struct {
        float y, path, dt;
        dock_status_t expect;
        float heading;
    } bad_in[] = {
        {NAN, 0.5f, 0.1f, DOCK_E_INPUT_NONFINITE, 0.5f}, {1.0f, 7.0f, NAN, DOCK_E_INPUT_NONFINITE, 7.0f - 6.2831853f},
        {1.0f, NAN, 0.1f, DOCK_E_INPUT_NONFINITE, 0.0f}, {2.0e5f, -0.5f, 0.1f, DOCK_E_INPUT_RANGE, -0.5f},
        {1.0f, 0.5f, 0.0f, DOCK_E_INPUT_RANGE, 0.5f},    {1.0f, 0.5f, 10.5f, DOCK_E_INPUT_RANGE, 0.5f},
    };
    size_t j;
    ck_assert_int_eq(dock_ilos_validate(NULL), DOCK_E_NULL);
    ck_assert_int_eq(dock_ilos_reset(NULL), DOCK_E_NULL);
    bad.lookahead_m = 1.0e-4f;
    ck_assert_int_eq(dock_ilos_validate(&bad), DOCK_E_PARAM_RANGE);
    bad.sigma = INFINITY;
    ck_assert_int_eq(dock_ilos_validate(&bad), DOCK_E_PARAM_NONFINITE);
    ck_assert_int_eq(dock_ilos_reset(&s), DOCK_OK);
    ck_assert_int_eq(dock_ilos_step(&s, &p, 3.0f, 0.0f, 0.1f, &h, &flags), DOCK_OK);
    flags = SENTINEL_U;
    memcpy(&before, &s, sizeof s);
    ck_assert_int_eq(dock_ilos_step(&s, &p, 1.0f, 0.5f, 0.1f, NULL, &flags), DOCK_E_NULL);
    h = SENTINEL_F;
    ck_assert_int_eq(dock_ilos_step(NULL, &p, 1.0f, 0.5f, 0.1f, &h, &flags), DOCK_E_NULL);
    ck_assert_float_eq(h, 0.5f);
    h = SENTINEL_F;
    ck_assert_int_eq(dock_ilos_step(&s, NULL, 1.0f, -0.5f, 0.1f, &h, &flags), DOCK_E_NULL);
    ck_assert_float_eq(h, -0.5f);
    for (j = 0; j < sizeof bad_in / sizeof bad_in[0]; ++j) {
        h = SENTINEL_F;
        ck_assert_int_eq(dock_ilos_step(&s, &p, bad_in[j].y, bad_in[j].path, bad_in[j].dt, &h, &flags),
                         bad_in[j].expect);
        ck_assert_float_eq_tol(h, bad_in[j].heading, 1e-6f);
    }
    ck_assert(memcmp(&before, &s, sizeof s) == 0);
    ck_assert_uint_eq(flags, SENTINEL_U);
}
END_TEST

/* ---- dock_hysteresis.h: DOCK_E_NULL (*inside = 0, *changed = 0); DOCK_E_INPUT_NONFINITE (state
 * untouched, *inside = the unchanged state, *changed = 0) --------------------------------------- */

START_TEST(hysteresis)
{
    const dock_hysteresis_params_t p = {0.25f, 0.5f};
    dock_hysteresis_params_t bad = {0.5f, 0.5f};
    dock_hysteresis_state_t s;
    uint8_t inside = 7u;
    uint8_t changed = 7u;
    ck_assert_int_eq(dock_hysteresis_validate(NULL), DOCK_E_NULL);
    ck_assert_int_eq(dock_hysteresis_validate(&bad), DOCK_E_PARAM_ORDER);
    bad.enter_half_width_m = 0.0f;
    ck_assert_int_eq(dock_hysteresis_validate(&bad), DOCK_E_PARAM_RANGE);
    bad.leave_half_width_m = NAN;
    ck_assert_int_eq(dock_hysteresis_validate(&bad), DOCK_E_PARAM_NONFINITE);
    ck_assert_int_eq(dock_hysteresis_reset(NULL), DOCK_E_NULL);
    ck_assert_int_eq(dock_hysteresis_reset(&s), DOCK_OK);
    ck_assert_int_eq(dock_hysteresis_update(&s, &p, 0.1f, &inside, &changed), DOCK_OK);
    ck_assert_uint_eq(inside, 1u);
    inside = 7u;
    changed = 7u;
    ck_assert_int_eq(dock_hysteresis_update(NULL, &p, 0.1f, &inside, &changed), DOCK_E_NULL);
    ck_assert_uint_eq(inside, 0u);
    ck_assert_uint_eq(changed, 0u);
    inside = 7u;
    changed = 7u;
    ck_assert_int_eq(dock_hysteresis_update(&s, NULL, 0.1f, &inside, &changed), DOCK_E_NULL);
    ck_assert_uint_eq(inside, 0u);
    ck_assert_uint_eq(changed, 0u);
    ck_assert_uint_eq(s.inside, 1u); /* state untouched */
    inside = 7u;
    changed = 7u;
    ck_assert_int_eq(dock_hysteresis_update(&s, &p, NAN, &inside, &changed), DOCK_E_INPUT_NONFINITE);
    ck_assert_uint_eq(inside, 1u);
    ck_assert_uint_eq(changed, 0u);
    ck_assert_uint_eq(s.inside, 1u);
    ck_assert_int_eq(dock_hysteresis_update(&s, &p, INFINITY, NULL, NULL), DOCK_E_INPUT_NONFINITE);
    ck_assert_uint_eq(s.inside, 1u);
}
END_TEST

/* ---- dock_fuzzy_tables.h: outputs untouched on every error ---------------------------------------- */

START_TEST(fuzzy_tables)
{
    const dock_fuzzy_rule_t sentinel_rule = {0.0f, 0.0f, 0.0f, 0.0f, 0u, 0u};
    const dock_fuzzy_rule_t *rule = &sentinel_rule;
    float h = SENTINEL_F;
    float f = SENTINEL_F;
    ck_assert_int_eq(dock_fuzzy_table_rule(1, NULL), DOCK_E_NULL);
    ck_assert_int_eq(dock_fuzzy_table_rule(0, &rule), DOCK_E_PARAM_RANGE);
    ck_assert_int_eq(dock_fuzzy_table_rule(DOCK_FUZZY_NUM_SECTIONS + 1, &rule), DOCK_E_PARAM_RANGE);
    ck_assert(rule == &sentinel_rule);
    ck_assert_int_eq(dock_fuzzy_table_rules(NULL), DOCK_E_NULL);
    ck_assert_int_eq(dock_fuzzy_table_eval(1, 0.0f, 0.0f, NULL, &f), DOCK_E_NULL);
    ck_assert_int_eq(dock_fuzzy_table_eval(1, 0.0f, 0.0f, &h, NULL), DOCK_E_NULL);
    ck_assert_int_eq(dock_fuzzy_table_eval(0, 0.0f, 0.0f, &h, &f), DOCK_E_PARAM_RANGE);
    ck_assert_int_eq(dock_fuzzy_table_eval(16, 0.0f, 0.0f, &h, &f), DOCK_E_PARAM_RANGE);
    ck_assert_int_eq(dock_fuzzy_table_eval(1, NAN, 0.0f, &h, &f), DOCK_E_INPUT_NONFINITE);
    ck_assert_int_eq(dock_fuzzy_table_eval(1, 0.0f, -INFINITY, &h, &f), DOCK_E_INPUT_NONFINITE);
    ck_assert_float_eq(h, SENTINEL_F);
    ck_assert_float_eq(f, SENTINEL_F);
}
END_TEST

/* ---- dock_law_default_params: params left untouched on every error -------------------------------- */

START_TEST(law_default_params)
{
    dock_law_params_t p;
    dock_law_params_t before;
    memset(&p, 0xA5, sizeof p);
    memcpy(&before, &p, sizeof p);
    ck_assert_int_eq(dock_law_default_params((dock_method_t)0, 0.1f, &p), DOCK_E_UNKNOWN_METHOD);
    ck_assert_int_eq(dock_law_default_params((dock_method_t)(DOCK_METHOD_LAST + 1), 0.1f, &p), DOCK_E_UNKNOWN_METHOD);
    ck_assert_int_eq(dock_law_default_params((dock_method_t)-1, 0.1f, &p), DOCK_E_UNKNOWN_METHOD);
    /* unknown method and a bad step: the method is reported */
    ck_assert_int_eq(dock_law_default_params((dock_method_t)0, NAN, &p), DOCK_E_UNKNOWN_METHOD);
    ck_assert_int_eq(dock_law_default_params(DOCK_METHOD_FUZZY, NAN, &p), DOCK_E_PARAM_NONFINITE);
    ck_assert_int_eq(dock_law_default_params(DOCK_METHOD_FUZZY, 0.0f, &p), DOCK_E_PARAM_RANGE);
    ck_assert(memcmp(&before, &p, sizeof p) == 0);
    ck_assert_int_eq(dock_law_default_params(DOCK_METHOD_FUZZY, 0.1f, NULL), DOCK_E_NULL);
}
END_TEST

static Suite *api_errors_suite(void)
{
    Suite *s = suite_create("api_errors");
    TCase *tc = tcase_create("shared_modules");
    tcase_add_test(tc, common);
    tcase_add_test(tc, angle);
    tcase_add_test(tc, pid);
    tcase_add_test(tc, ilos);
    tcase_add_test(tc, hysteresis);
    tcase_add_test(tc, fuzzy_tables);
    suite_add_tcase(s, tc);
    tc = tcase_create("dispatcher");
    tcase_add_test(tc, law_default_params);
    suite_add_tcase(s, tc);
    return s;
}

int main(void)
{
    SRunner *sr = srunner_create(api_errors_suite());
    int failed;
    srunner_run_all(sr, CK_NORMAL);
    failed = srunner_ntests_failed(sr);
    srunner_free(sr);
    return (failed == 0) ? EXIT_SUCCESS : EXIT_FAILURE;
}
