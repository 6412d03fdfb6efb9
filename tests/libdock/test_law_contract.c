/**
 * Check suite "law_contract": the contract every guidance law keeps (dock_common.h, dock_law.h,
 * dock_params.h and each law's header), run over all seven method ids through dock_law_* and,
 * where the law's own function is the one under test, through its direct call (generated from
 * DOCK_LAWS, law_test_util.h). One TCase per behaviour, each a loop over the seven laws:
 *  - table: the law's parameter table describes its params struct (rows cover it, dt_s first,
 *    finite bounds, defaults inside them, names unique and found) and the defaults come from it;
 *  - nulls_dispatcher, nulls_law: every NULL argument of default_params / validate / init /
 *    reset / step, at the dispatcher and at the law: the status, the safe output, the state
 *    untouched or untagged;
 *  - never_initialised, init_sets_core, corrupted_state, failed_init: never-initialised states
 *    (zeros, 0xA5), the core after init and after the first step, a corrupted marker, another
 *    law's mode, a failed init: DOCK_E_STATE with the safe output and the state untouched;
 *  - bad_input: along two recorded docking runs, at the first step, at every phase change and the
 *    step after it, every 500th step and the last, every input field x NaN / +Inf / -Inf / just
 *    outside its range: the status, the safe output (held heading and mode), the state's bytes
 *    unchanged, and every later output bit-identical to the undisturbed run's; the limits
 *    themselves accepted; every parameter row made invalid at the same steps: refused likewise;
 *  - bad_params: every row x (just below min, far below, just above max, far above, NaN, +Inf,
 *    -Inf): check / validate / set / init refuse with the row's status and index, leaving params
 *    and state untouched; the bounds themselves accepted by the row;
 *  - extremes: extreme but valid inputs stepped in sequence: DOCK_OK and valid outputs;
 *  - reset: reset of a used state equals a fresh init byte for byte;
 *  - docs: every row of every law is listed in docs/parameters.md with its range.
 */
#include <check.h>
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core_test_util.h"
#include "kinematic_vehicle.h"
#include "law_test_util.h"
#include "libdock/dock_angle.h"
#include "libdock/dock_common.h"
#include "libdock/dock_law.h"
#include "libdock/dock_params.h"

#include "law_contract_util.h"

/* The phases a recorded docking run (law_contract_util.h: record_run, a cross current, from 300 m
 * and 60 m) must pass through, in order, from each law's design (dock_types.h, the laws' headers):
 * pure pursuit and PGCC one phase (PURSUIT), cross-track one (CROSS_TRACK); touchdown its
 * cross-track phase, then the final alignment of eq. (10); sideslip cross-track, slide-out, and the
 * final blend last (the parallel phase between them is left out when the run starts past its change
 * point: the 60 m run); sliding path its approach path, then a sliding phase (ILOS or SRG) last;
 * the fuzzy law at least two sections, a section last. A switch that never fires (the run stuck in
 * its first phase) fails here: the check asked only for one change, the first step's. */
static void check_phases(dock_method_t m, int which, const int32_t *modes, int n)
{
    int i, at = 0;
    static const int32_t td[] = {DOCK_MODE_TD_CROSS_TRACK, DOCK_MODE_TD_FINAL_ALIGN};
    static const int32_t ss[] = {DOCK_MODE_SS_CROSS_TRACK, DOCK_MODE_SS_SLIDE_OUT, DOCK_MODE_SS_FINAL};
    const int32_t *need = NULL;
    int n_need = 0;
    ck_assert_int_ge(n, 1);
    switch (m) {
    case DOCK_METHOD_PURE_PURSUIT:
    case DOCK_METHOD_PGCC:
        ck_assert_msg(n == 1 && modes[0] == DOCK_MODE_PURSUIT, "%s run %d: %d phases", law_name(m), which, n);
        break;
    case DOCK_METHOD_CROSS_TRACK:
        ck_assert_msg(n == 1 && modes[0] == DOCK_MODE_CROSS_TRACK, "%s run %d: %d phases", law_name(m), which, n);
        break;
    case DOCK_METHOD_TOUCHDOWN:
        need = td;
        n_need = 2;
        ck_assert_int_eq(n, 2);
        break;
    case DOCK_METHOD_SIDESLIP:
        need = ss;
        n_need = 3;
        ck_assert_int_eq(modes[n - 1], DOCK_MODE_SS_FINAL);
        break;
    case DOCK_METHOD_SLIDING_PATH:
        ck_assert_msg(n == 2 && modes[0] == DOCK_MODE_SP_APPROACH &&
                          (modes[1] == DOCK_MODE_SP_SLIDE_ILOS || modes[1] == DOCK_MODE_SP_SLIDE_SRG),
                      "%s run %d: %d phases", law_name(m), which, n);
        break;
    default: /* fuzzy: sections 40 + k */
        ck_assert_int_ge(n, 2);
        ck_assert_int_gt(modes[n - 1], DOCK_MODE_FUZZY_SECTION_BASE);
        break;
    }
    for (i = 0; (i < n) && (at < n_need); ++i) { /* need[] is a subsequence of the modes, in order */
        at += (modes[i] == need[at]) ? 1 : 0;
    }
    ck_assert_msg(at == n_need, "%s run %d: the phases do not include the law's sequence", law_name(m), which);
}

START_TEST(bad_input)
{
    const dock_method_t m = law_method(_i);
    int which;
    for (which = 0; which < 2; ++which) {
        dock_law_params_t p;
        dock_law_state_t s;
        int k;
        int injected = 0;
        int changes = 0;
        int32_t modes[64];
        record_run(m, which, &g_run);
        law_init_default(m, &s, &p);
        for (k = 0; k < g_run.n; ++k) {
            dock_output_t out;
            if (inject_at(&g_run, k)) {
                injected += inject_bad_steps(m, &s, &p, &g_run, k);
            }
            ck_assert_int_eq(dock_law_step(&s, &p, &g_run.in[k], &out), DOCK_OK);
            ck_assert_msg(core_output_same(&out, &g_run.out[k]),
                          "%s run %d: output %d differs from the undisturbed run", law_name(m), which, k);
            if (((out.flags & DOCK_FLAG_MODE_CHANGED) != 0u) && (changes < 64)) {
                modes[changes++] = out.mode;
            }
        }
        ck_assert_int_gt(injected, 0);
        check_phases(m, which, modes, changes);
        printf("law_contract: %-12s run %d: %d steps, %d phase changes, %d rejected steps checked\n", law_name(m),
               which, g_run.n, changes, injected);
    }
}
END_TEST

/* ---- the parameter table ------------------------------------------------------------------------ */

START_TEST(table_describes_params)
{
    const dock_method_t m = law_method(_i);
    const dock_param_desc_t *rows = NULL;
    uint32_t count = 0u;
    uint32_t r;
    size_t covered = 0u;
    dock_law_params_t p;
    dock_law_params_t direct;
    law_table(m, &rows, &count);
    /* row 0: the shared dt_s row */
    ck_assert_str_eq(rows[0].name, "dt_s");
    ck_assert_str_eq(rows[0].unit, "s");
    ck_assert_uint_eq(rows[0].offset, 0u);
    ck_assert_float_eq(rows[0].min_value, DOCK_PARAM_MIN_POSITIVE);
    ck_assert_float_eq(rows[0].max_value, DOCK_MAX_DT_S);
    ck_assert_float_eq(rows[0].default_value, DOCK_DEFAULT_DT_S);
    memset(&p, 0, sizeof p);
    ck_assert_int_eq(dock_law_default_params(m, DOCK_DEFAULT_DT_S, &p), DOCK_OK);
    for (r = 0u; r < count; ++r) {
        const dock_param_desc_t *row = &rows[r];
        uint32_t found = 99u;
        uint32_t q;
        float v = NAN;
        ck_assert_msg(row->name != NULL && row->unit != NULL && row->unit[0] != '\0', "row %u named", (unsigned)r);
        if (row->kind == DOCK_PARAM_CHOICE) {
            /* an int32_t enum: 0..n-1, integral default, one name per value */
            int32_t c;
            ck_assert_msg(row->min_value == 0.0f && row->max_value >= 1.0f &&
                              row->max_value == floorf(row->max_value) &&
                              row->default_value == floorf(row->default_value),
                          "%s: choice bounds", row->name);
            ck_assert_msg(row->choice_names != NULL && strcmp(row->unit, "1") == 0, "%s: choice names", row->name);
            for (c = 0; c <= (int32_t)row->max_value; ++c) {
                ck_assert_msg(row->choice_names[c] != NULL && row->choice_names[c][0] != '\0', "%s: choice %d named",
                              row->name, (int)c);
            }
        } else {
            ck_assert_msg(row->kind == DOCK_PARAM_REAL, "%s: kind", row->name);
            ck_assert_msg(row->choice_names == NULL, "%s", row->name);
        }
        ck_assert_msg(isfinite(row->min_value) && isfinite(row->max_value) && row->min_value <= row->max_value,
                      "%s: bounds", row->name);
        ck_assert_msg(row->default_value >= row->min_value && row->default_value <= row->max_value,
                      "%s: default outside its range", row->name);
        ck_assert_msg(r == 0u || row->offset == rows[r - 1].offset + sizeof(float), "%s: offset", row->name);
        ck_assert_int_eq(dock_law_param_find(m, row->name, &found), DOCK_OK);
        ck_assert_uint_eq(found, r);
        for (q = 0u; q < r; ++q) {
            ck_assert_msg(strcmp(rows[q].name, row->name) != 0, "%s: name twice", row->name);
        }
        ck_assert_int_eq(dock_law_param_get(&p, r, &v), DOCK_OK);
        ck_assert_msg(core_float_same(v, row->default_value), "%s: default %g, params %g", row->name,
                      (double)row->default_value, (double)v);
        covered += sizeof(float);
    }
    /* the rows cover the struct: every field of the law is a parameter with a row */
    ck_assert_uint_eq(covered, LAW_SIZES[m].params);
    /* the law's own default_params gives the same bytes */
    memset(&direct, 0, sizeof direct);
    direct.method = m;
    ck_assert_int_eq(law_direct_defaults(m, &direct), DOCK_OK);
    ck_assert(same_bytes(&p.u, &direct.u, LAW_SIZES[m].params));
    ck_assert_int_eq(dock_law_validate(&p), DOCK_OK);
    ck_assert_int_eq(law_direct_validate(m, &p), DOCK_OK);
    {
        int32_t bad = 7;
        ck_assert_int_eq(dock_law_param_check(&p, &bad), DOCK_OK);
        ck_assert_int_eq(bad, -1);
    }
    ck_assert_int_eq(dock_law_param_find(m, "no_such_parameter", &r), DOCK_E_PARAM_RANGE);
    ck_assert_int_eq(dock_law_param_find(m, "", &r), DOCK_E_PARAM_RANGE);
}
END_TEST

/* One row made invalid (probe): check names it, validate (dispatcher and law) agrees, set refuses
 * it with the params untouched, init refuses it leaving only tag and marker cleared, and a step on
 * that state is refused. */
static void check_row_refused(dock_method_t m, const dock_law_params_t *good, const dock_param_desc_t *row, uint32_t r,
                              const probe_t *probe)
{
    const dock_input_t in = core_input(-50.0f, 1.0f, 0.2f, 0.0f, 0.0f, 1.0f);
    dock_law_params_t bad = *good;
    dock_law_params_t before = *good;
    dock_law_state_t s;
    dock_law_state_t s_before;
    dock_output_t out;
    int32_t index = 99;
    char what[160];
    row_write(&bad, row, probe->value);
    (void)snprintf(what, sizeof what, "%s %s = %g", law_name(m), row->name, (double)probe->value);
    ck_assert_msg(dock_law_param_check(&bad, &index) == probe->expect, "%s: check", what);
    ck_assert_msg(index == (int32_t)r, "%s: bad_index %d", what, (int)index);
    ck_assert_msg(dock_law_validate(&bad) == probe->expect, "%s: validate", what);
    ck_assert_msg(law_direct_validate(m, &bad) == probe->expect, "%s: law validate", what);
    ck_assert_msg(dock_law_param_set(&before, r, probe->value) == probe->expect, "%s: set", what);
    ck_assert_msg(same_bytes(&before, good, sizeof before), "%s: set wrote the params", what);
    memset(&s, 0xA5, sizeof s);
    s.method = m;
    s.u.core.init_marker = MARKERS[m];
    memcpy(&s_before, &s, sizeof s);
    ck_assert_msg(dock_law_init(&s, &bad) == probe->expect, "%s: init", what);
    s_before.method = (dock_method_t)0;
    s_before.u.core.init_marker = 0u;
    ck_assert_msg(same_bytes(&s, &s_before, sizeof s), "%s: init wrote more than tag and marker", what);
    ck_assert_int_eq(dock_law_step(&s, good, &in, &out), DOCK_E_STATE);
    ck_assert_int_eq(law_direct_step(m, &s, good, &in, &out), DOCK_E_STATE);
    check_safe(&out, NULL, &in, what);
    memset(&s, 0xA5, sizeof s); /* the law's own init likewise */
    s.u.core.init_marker = MARKERS[m];
    ck_assert_msg(law_direct_init(m, &s, &bad) == probe->expect, "%s: law init", what);
    ck_assert_uint_eq(s.u.core.init_marker, 0u);
}

/* A row at one of its bounds: accepted by the row (the law's cross-parameter rule may still object
 * with other parameters at their defaults), set and read back. */
static void check_row_bound(dock_method_t m, const dock_law_params_t *good, uint32_t r, float bound)
{
    const dock_param_desc_t *rows = NULL;
    uint32_t count = 0u;
    dock_law_params_t at = *good;
    float back = NAN;
    int32_t index = 99;
    law_table(m, &rows, &count);
    ck_assert_msg(dock_law_param_set(&at, r, bound) == DOCK_OK, "%s %s = %g: set", law_name(m), rows[r].name,
                  (double)bound);
    ck_assert_int_eq(dock_law_param_get(&at, r, &back), DOCK_OK);
    ck_assert_msg(core_float_same(back, bound), "%s %s: read back %g", law_name(m), rows[r].name, (double)back);
    ck_assert_msg(dock_param_table_check(rows, count, &at.u, &index) == DOCK_OK, "%s %s = %g: row check", law_name(m),
                  rows[r].name, (double)bound);
    ck_assert_int_eq(index, -1);
}

START_TEST(bad_params)
{
    const dock_method_t m = law_method(_i);
    const dock_param_desc_t *rows = NULL;
    uint32_t count = 0u;
    uint32_t r;
    dock_law_params_t good;
    law_table(m, &rows, &count);
    ck_assert_int_eq(dock_law_default_params(m, 0.1f, &good), DOCK_OK);
    for (r = 0u; r < count; ++r) {
        probe_t probes[8];
        const int np = row_probes(&rows[r], probes);
        int j;
        for (j = 0; j < np; ++j) {
            check_row_refused(m, &good, &rows[r], r, &probes[j]);
        }
        check_row_bound(m, &good, r, rows[r].min_value);
        check_row_bound(m, &good, r, rows[r].max_value);
    }
    /* A NaN after an out-of-range row: non-finite is reported first, at its row. */
    {
        dock_law_params_t bad = good;
        int32_t index = 99;
        const uint32_t last = last_real_row(rows, count);
        row_write(&bad, &rows[0], 0.0f);   /* dt_s out of range */
        row_write(&bad, &rows[last], NAN); /* the last REAL row */
        ck_assert_int_eq(dock_law_param_check(&bad, &index), DOCK_E_PARAM_NONFINITE);
        ck_assert_int_eq(index, (int32_t)last);
        ck_assert_int_eq(dock_law_validate(&bad), DOCK_E_PARAM_NONFINITE);
    }
    /* an index past the table */
    {
        dock_law_params_t p = good;
        float v = 5.0f;
        ck_assert_int_eq(dock_law_param_get(&p, count, &v), DOCK_E_PARAM_RANGE);
        ck_assert_float_eq(v, 5.0f);
        ck_assert_int_eq(dock_law_param_set(&p, count, 1.0f), DOCK_E_PARAM_RANGE);
        ck_assert(same_bytes(&p, &good, sizeof p));
    }
}
END_TEST

/* ---- NULL arguments -------------------------------------------------------------------------- */

#define NULLS_TEST_INPUT core_input(-50.0f, 3.0f, 0.4f, 0.0f, 0.0f, 1.0f)

/* The dispatcher's NULL arguments: DOCK_E_NULL, the safe output with the measured heading (0
 * without input) and mode UNINIT, the state untouched. */
START_TEST(nulls_dispatcher)
{
    const dock_method_t m = law_method(_i);
    const dock_input_t in = NULLS_TEST_INPUT;
    dock_law_params_t p;
    dock_law_state_t s;
    dock_law_state_t before;
    dock_output_t out;
    char what[96];
    ck_assert_int_eq(dock_law_default_params(m, 0.1f, NULL), DOCK_E_NULL);
    ck_assert_int_eq(dock_law_validate(NULL), DOCK_E_NULL);
    ck_assert_int_eq(dock_law_reset(NULL), DOCK_E_NULL);
    law_init_default(m, &s, &p);
    ck_assert_int_eq(dock_law_init(NULL, &p), DOCK_E_NULL);
    ck_assert_int_eq(dock_law_step(&s, &p, &in, &out), DOCK_OK);
    memcpy(&before, &s, sizeof s);
    (void)snprintf(what, sizeof what, "%s: dock_law_step(NULL, ...)", law_name(m));
    ck_assert_int_eq(dock_law_step(NULL, &p, &in, &out), DOCK_E_NULL);
    check_safe(&out, NULL, &in, what);
    (void)snprintf(what, sizeof what, "%s: dock_law_step(s, NULL, ...)", law_name(m));
    ck_assert_int_eq(dock_law_step(&s, NULL, &in, &out), DOCK_E_NULL);
    check_safe(&out, NULL, &in, what);
    (void)snprintf(what, sizeof what, "%s: dock_law_step(s, p, NULL, out)", law_name(m));
    ck_assert_int_eq(dock_law_step(&s, &p, NULL, &out), DOCK_E_NULL);
    check_safe(&out, NULL, NULL, what);
    ck_assert_int_eq(dock_law_step(&s, &p, &in, NULL), DOCK_E_NULL);
    ck_assert(same_bytes(&before, &s, sizeof s));
    /* init(state, NULL): untagged and unmarked (dock_law.h), nothing else written; refused later */
    before.method = (dock_method_t)0;
    before.u.core.init_marker = 0u;
    ck_assert_int_eq(dock_law_init(&s, NULL), DOCK_E_NULL);
    ck_assert_int_eq(s.method, 0);
    ck_assert(same_bytes(&before, &s, sizeof s));
    (void)snprintf(what, sizeof what, "%s: step after init(state, NULL)", law_name(m));
    ck_assert_int_eq(dock_law_step(&s, &p, &in, &out), DOCK_E_STATE);
    check_safe(&out, NULL, &in, what);
    ck_assert_int_eq(law_direct_step(m, &s, &p, &in, &out), DOCK_E_STATE);
    check_safe(&out, NULL, &in, what);
}
END_TEST

/* The law's own NULL arguments: DOCK_E_NULL; a fresh or NULL state holds nothing, a trusted one
 * its last heading and mode (also when another argument is NULL); the state untouched; its
 * init(state, NULL) clears the marker. */
START_TEST(nulls_law)
{
    const dock_method_t m = law_method(_i);
    const dock_input_t in = NULLS_TEST_INPUT;
    dock_law_params_t p;
    dock_law_state_t s;
    dock_law_state_t before;
    dock_output_t out;
    dock_output_t first;
    char what[96];
    ck_assert_int_eq(law_direct_defaults(m, NULL), DOCK_E_NULL);
    ck_assert_int_eq(law_direct_validate(m, NULL), DOCK_E_NULL);
    ck_assert_int_eq(law_direct_reset(m, NULL), DOCK_E_NULL);
    law_init_default(m, &s, &p);
    ck_assert_int_eq(law_direct_init(m, NULL, &p), DOCK_E_NULL);
    (void)snprintf(what, sizeof what, "%s: law step(fresh, p, NULL, out)", law_name(m));
    ck_assert_int_eq(law_direct_step(m, &s, &p, NULL, &out), DOCK_E_NULL);
    check_safe(&out, NULL, NULL, what);
    ck_assert_int_eq(dock_law_step(&s, &p, &in, &first), DOCK_OK);
    memcpy(&before, &s, sizeof s);
    (void)snprintf(what, sizeof what, "%s: law step(NULL, ...)", law_name(m));
    ck_assert_int_eq(law_direct_step(m, NULL, &p, &in, &out), DOCK_E_NULL);
    check_safe(&out, NULL, &in, what);
    (void)snprintf(what, sizeof what, "%s: law step(s, NULL, ...)", law_name(m));
    ck_assert_int_eq(law_direct_step(m, &s, NULL, &in, &out), DOCK_E_NULL);
    check_safe(&out, &first, &in, what);
    (void)snprintf(what, sizeof what, "%s: law step(s, p, NULL, out)", law_name(m));
    ck_assert_int_eq(law_direct_step(m, &s, &p, NULL, &out), DOCK_E_NULL);
    check_safe(&out, &first, NULL, what);
    ck_assert_int_eq(law_direct_step(m, &s, &p, &in, NULL), DOCK_E_NULL);
    ck_assert(same_bytes(&before, &s, sizeof s));
    ck_assert_int_eq(law_direct_init(m, &s, NULL), DOCK_E_NULL);
    ck_assert_uint_eq(s.u.core.init_marker, 0u);
    ck_assert_int_eq(dock_law_step(&s, &p, &in, &out), DOCK_E_STATE);
}
END_TEST

/* ---- the init marker and the state check ------------------------------------------------------ */

/* heading 7 rad: the safe output holds it wrapped, 7 - 2 pi = 0.7168 rad */
#define MARKER_TEST_INPUT core_input(-50.0f, 3.0f, 7.0f, 0.0f, 0.0f, 1.0f)

/* Never initialised: untagged (the dispatcher refuses) or tagged with zeros / garbage behind (the
 * law's own check refuses), the state untouched; the law's own reset makes any bytes usable. */
START_TEST(never_initialised)
{
    const dock_method_t m = law_method(_i);
    const unsigned char fill[2] = {0x00u, 0xA5u};
    const dock_input_t in = MARKER_TEST_INPUT;
    dock_law_params_t p;
    dock_law_state_t s;
    dock_law_state_t before;
    dock_output_t out;
    size_t k;
    char what[96];
    ck_assert_int_eq(dock_law_default_params(m, 0.1f, &p), DOCK_OK);
    for (k = 0; k < 2; ++k) {
        memset(&s, fill[k], sizeof s);
        s.method = (dock_method_t)0;
        memcpy(&before, &s, sizeof s);
        (void)snprintf(what, sizeof what, "%s: untagged 0x%02x state", law_name(m), (unsigned)fill[k]);
        ck_assert_int_eq(dock_law_step(&s, &p, &in, &out), DOCK_E_STATE);
        check_safe(&out, NULL, &in, what);
        ck_assert_float_eq_tol(out.heading_ref_rad, 7.0f - 6.2831853f, 1e-5f);
        ck_assert_int_eq(dock_law_reset(&s), DOCK_E_STATE);
        ck_assert(same_bytes(&before, &s, sizeof s));
        s.method = m;
        memcpy(&before, &s, sizeof s);
        (void)snprintf(what, sizeof what, "%s: tagged 0x%02x state", law_name(m), (unsigned)fill[k]);
        ck_assert_int_eq(dock_law_step(&s, &p, &in, &out), DOCK_E_STATE);
        check_safe(&out, NULL, &in, what);
        ck_assert(same_bytes(&before, &s, sizeof s));
    }
    memset(&s, 0xA5, sizeof s);
    ck_assert_int_eq(law_direct_reset(m, &s), DOCK_OK);
    ck_assert_int_eq(law_direct_step(m, &s, &p, &in, &out), DOCK_OK);
    law_check_valid_output(&p, &in, &out, "after reset of garbage", 0);
}
END_TEST

/* After init: the law's marker (distinct, not 0), mode UNINIT, nothing held; the first step
 * changes the mode to one of the law's and fills the core. */
START_TEST(init_sets_core)
{
    const dock_method_t m = law_method(_i);
    const dock_input_t in = MARKER_TEST_INPUT;
    dock_law_params_t p;
    dock_law_state_t s;
    dock_output_t first;
    size_t k;
    law_init_default(m, &s, &p);
    ck_assert_int_eq(s.method, m);
    ck_assert_uint_eq(s.u.core.init_marker, MARKERS[m]);
    ck_assert_int_eq(s.u.core.mode, DOCK_MODE_UNINIT);
    ck_assert_uint_eq(s.u.core.has_output, 0u);
    ck_assert_float_eq(s.u.core.last_heading_ref_rad, 0.0f);
    ck_assert_int_eq(dock_law_step(&s, &p, &in, &first), DOCK_OK);
    ck_assert_uint_ne(first.flags & DOCK_FLAG_MODE_CHANGED, 0u); /* UNINIT -> the first phase */
    ck_assert(mode_of_law(m, first.mode));
    ck_assert_uint_eq(s.u.core.has_output, 1u);
    ck_assert(core_float_same(s.u.core.last_heading_ref_rad, first.heading_ref_rad));
    ck_assert_int_eq(s.u.core.mode, first.mode);
    for (k = 1; k <= DOCK_METHOD_COUNT; ++k) {
        ck_assert_uint_ne(MARKERS[k], 0u);
        if ((dock_method_t)k != m) {
            ck_assert_uint_ne(MARKERS[k], MARKERS[m]);
        }
    }
}
END_TEST

/* A used state with a corrupted marker, or a mode that is not the law's: refused, nothing held,
 * the state untouched. */
START_TEST(corrupted_state_refused)
{
    const dock_method_t m = law_method(_i);
    const dock_input_t in = MARKER_TEST_INPUT;
    dock_law_params_t p;
    dock_law_state_t s;
    dock_law_state_t before;
    dock_output_t out;
    size_t k;
    char what[96];
    law_init_default(m, &s, &p);
    ck_assert_int_eq(dock_law_step(&s, &p, &in, &out), DOCK_OK);
    s.u.core.init_marker ^= 1u;
    memcpy(&before, &s, sizeof s);
    (void)snprintf(what, sizeof what, "%s: corrupted marker", law_name(m));
    ck_assert_int_eq(dock_law_step(&s, &p, &in, &out), DOCK_E_STATE);
    check_safe(&out, NULL, &in, what);
    ck_assert(same_bytes(&before, &s, sizeof s));
    s.u.core.init_marker ^= 1u;
    for (k = 0; k < sizeof ALL_MODES / sizeof ALL_MODES[0]; ++k) {
        dock_law_state_t c = s;
        if (!mode_of_law(m, ALL_MODES[k])) {
            c.u.core.mode = ALL_MODES[k];
            memcpy(&before, &c, sizeof c);
            (void)snprintf(what, sizeof what, "%s: mode %d", law_name(m), (int)ALL_MODES[k]);
            ck_assert_msg(dock_law_step(&c, &p, &in, &out) == DOCK_E_STATE, "%s", what);
            check_safe(&out, NULL, &in, what);
            ck_assert(same_bytes(&before, &c, sizeof c));
        }
    }
}
END_TEST

/* A failed init (dt_s = 0) of a used state leaves it untagged and unmarked: the next step is
 * refused with the safe output. */
START_TEST(failed_init_refused)
{
    const dock_method_t m = law_method(_i);
    const dock_input_t in = MARKER_TEST_INPUT;
    const dock_param_desc_t *rows = NULL;
    uint32_t count = 0u;
    dock_law_params_t p;
    dock_law_params_t bad;
    dock_law_state_t s;
    dock_output_t out;
    law_init_default(m, &s, &p);
    ck_assert_int_eq(dock_law_step(&s, &p, &in, &out), DOCK_OK);
    law_table(m, &rows, &count);
    bad = p;
    row_write(&bad, &rows[0], 0.0f); /* dt_s */
    ck_assert_int_eq(dock_law_init(&s, &bad), DOCK_E_PARAM_RANGE);
    ck_assert_int_eq(s.method, 0);
    ck_assert_uint_eq(s.u.core.init_marker, 0u);
    ck_assert_int_eq(dock_law_step(&s, &p, &in, &out), DOCK_E_STATE);
    check_safe(&out, NULL, &in, "after a failed init");
}
END_TEST

/* ---- extreme but valid inputs ------------------------------------------------------------------ */

START_TEST(extremes)
{
    const dock_method_t m = law_method(_i);
    static const float xs[5] = {-1.0e5f, -300.0f, -0.7f, 0.0f, 1.0e5f};
    static const float ys[5] = {-1.0e5f, -10.0f, 0.0f, 1.0e-30f, 1.0e5f};
    static const float cs[5] = {-50.0f, -0.4f, 0.0f, 0.3f, 50.0f};
    static const float us[3] = {1.0e-6f, 0.3f, 50.0f};
    static const float hs[4] = {0.0f, 3.14159274f, -1.0e30f, 2.5f};
    dock_law_params_t p;
    dock_law_state_t s;
    int n;
    int a, b, c, d, e;
    /* the grid of core_extreme_input, stepped in sequence through one state (phases change in
     * between) */
    law_init_default(m, &s, &p);
    for (n = 0; n < CORE_N_EXTREME_INPUTS; ++n) {
        const dock_input_t in = core_extreme_input(n);
        dock_output_t out;
        ck_assert_msg(dock_law_step(&s, &p, &in, &out) == DOCK_OK, "%s case %d", law_name(m), n);
        law_check_valid_output(&p, &in, &out, "extreme input", n);
    }
    /* positions, currents, speeds and headings at their extremes, no velocity */
    law_init_default(m, &s, &p);
    n = 0;
    for (a = 0; a < 5; ++a) {
        for (b = 0; b < 5; ++b) {
            for (c = 0; c < 5; ++c) {
                for (d = 0; d < 3; ++d) {
                    for (e = 0; e < 4; ++e) {
                        dock_input_t in = core_input(xs[a], ys[b], hs[e], cs[c], cs[4 - c], us[d]);
                        dock_output_t out;
                        in.vel_x_mps = 0.0f;
                        in.vel_y_mps = 0.0f;
                        ck_assert_msg(dock_law_step(&s, &p, &in, &out) == DOCK_OK, "%s grid %d", law_name(m), n);
                        law_check_valid_output(&p, &in, &out, "extreme grid", n);
                        n++;
                    }
                }
            }
        }
    }
}
END_TEST

/* ---- the past-station flag at its boundary ---------------------------------------------------- */

START_TEST(past_station)
{
    const dock_method_t m = law_method(_i);
    static const float xs[] = {-300.0f, -0.001f, -0.0f, 0.0f, 0.5f, -1.0e-30f};
    size_t k;
    for (k = 0; k < sizeof xs / sizeof xs[0]; ++k) {
        dock_law_params_t p;
        dock_law_state_t s;
        const dock_input_t in = core_input(xs[k], 1.0f, 0.0f, 0.0f, 0.0f, 1.0f);
        dock_output_t out;
        law_init_default(m, &s, &p);
        ck_assert_int_eq(dock_law_step(&s, &p, &in, &out), DOCK_OK);
        law_check_valid_output(&p, &in, &out, "past station", (int)k); /* PAST_STATION iff x >= 0 */
    }
}
END_TEST

/* ---- reset ------------------------------------------------------------------------------------ */

START_TEST(reset_is_fresh_init)
{
    const dock_method_t m = law_method(_i);
    dock_law_params_t p;
    dock_law_state_t s;
    dock_law_state_t fresh;
    dock_output_t out;
    int k;
    record_run(m, 0, &g_run);
    law_init_default(m, &s, &p);
    law_init_default(m, &fresh, &p);
    for (k = 0; k < g_run.n; ++k) {
        ck_assert_int_eq(dock_law_step(&s, &p, &g_run.in[k], &out), DOCK_OK);
    }
    ck_assert(!same_bytes(&s.u, &fresh.u, LAW_SIZES[m].state));
    ck_assert_int_eq(dock_law_reset(&s), DOCK_OK);
    ck_assert_int_eq(s.method, m);
    ck_assert_msg(same_bytes(&s.u, &fresh.u, LAW_SIZES[m].state), "%s: reset state differs from a fresh init",
                  law_name(m));
    ck_assert_int_eq(dock_law_step(&s, &p, &g_run.in[0], &out), DOCK_OK);
    ck_assert(core_output_same(&out, &g_run.out[0]));
    ck_assert_uint_ne(out.flags & DOCK_FLAG_MODE_CHANGED, 0u);
    /* the law's own reset does the same */
    ck_assert_int_eq(law_direct_reset(m, &s), DOCK_OK);
    ck_assert(same_bytes(&s.u, &fresh.u, LAW_SIZES[m].state));
}
END_TEST

/* ---- the rows in docs/parameters.md ----------------------------------------------------------- */

/* The range of a row as docs/parameters.md writes it: "(0, x]" for [DOCK_PARAM_MIN_POSITIVE, x],
 * "> 0", ">= x", "any finite" for an open bound at +-DOCK_PARAM_MAX_FINITE, else "[lo, hi]";
 * numbers as %g. */
static void doc_range(const dock_param_desc_t *r, char *b, size_t n)
{
    const int lo_any = (r->min_value <= -DOCK_PARAM_MAX_FINITE);
    const int lo_pos = core_float_same(r->min_value, DOCK_PARAM_MIN_POSITIVE);
    const int hi_any = (r->max_value >= DOCK_PARAM_MAX_FINITE);
    if (lo_any && hi_any) {
        (void)snprintf(b, n, "any finite");
    } else if (lo_pos && hi_any) {
        (void)snprintf(b, n, "> 0");
    } else if (hi_any) {
        (void)snprintf(b, n, ">= %g", (double)r->min_value);
    } else if (lo_pos) {
        (void)snprintf(b, n, "(0, %g]", (double)r->max_value);
    } else {
        (void)snprintf(b, n, "[%g, %g]", (double)r->min_value, (double)r->max_value);
    }
}

START_TEST(docs_list_every_row)
{
    const dock_method_t m = law_method(_i);
    const dock_param_desc_t *rows = NULL;
    uint32_t count = 0u;
    uint32_t r;
    static char text[65536];
    FILE *f = fopen(LIBDOCK_SOURCE_DIR "/docs/parameters.md", "r");
    size_t n;
    char *part;
    char *end;
    ck_assert_msg(f != NULL, "cannot read docs/parameters.md");
    n = fread(text, 1, sizeof text - 1u, f);
    (void)fclose(f);
    text[n] = '\0';
    part = strstr(text, "\n## libdock");
    ck_assert(part != NULL);
    end = strstr(part, "\n## Plant");
    if (end != NULL) {
        *end = '\0';
    }
    law_table(m, &rows, &count);
    for (r = 0u; r < count; ++r) {
        char base[64];
        char key[80];
        char range[64];
        char want[96];
        const char *line;
        const char *bracket = strchr(rows[r].name, '[');
        int found = 0;
        (void)snprintf(base, sizeof base, "%.*s",
                       (int)((bracket != NULL) ? (size_t)(bracket - rows[r].name) : strlen(rows[r].name)),
                       rows[r].name);
        (void)snprintf(key, sizeof key, "\n| `%s`", base);
        doc_range(&rows[r], range, sizeof range);
        /* an element of an array: "[i]: range", or "each range" when every element has it */
        if (bracket != NULL) {
            (void)snprintf(want, sizeof want, "%s: %s", bracket, range);
        } else {
            (void)snprintf(want, sizeof want, "| %s |", range);
        }
        for (line = strstr(part, key); (line != NULL) && !found; line = strstr(line + 1, key)) {
            const char *eol = strchr(line + 1, '\n');
            const size_t len = (eol != NULL) ? (size_t)(eol - line) : strlen(line);
            char row_text[2048];
            char each[80];
            (void)snprintf(row_text, sizeof row_text, "%.*s", (int)len, line);
            (void)snprintf(each, sizeof each, "| each %s |", range);
            found = (strstr(row_text, want) != NULL) || ((bracket != NULL) && (strstr(row_text, each) != NULL));
        }
        ck_assert_msg(found, "%s: docs/parameters.md has no row `%s` with range %s", law_name(m), rows[r].name, range);
    }
}
END_TEST

/* One TCase per behaviour, each a loop over the seven laws. */
static Suite *law_contract_suite(void)
{
    const struct {
        const char *tcase;
        const TTest *test;
        int timeout_s;
    } cases[] = {
        {"table", table_describes_params, 0},
        {"nulls_dispatcher", nulls_dispatcher, 0},
        {"nulls_law", nulls_law, 0},
        {"never_initialised", never_initialised, 0},
        {"init_sets_core", init_sets_core, 0},
        {"corrupted_state", corrupted_state_refused, 0},
        {"failed_init", failed_init_refused, 0},
        {"bad_input", bad_input, 120},
        {"bad_params", bad_params, 0},
        {"extremes", extremes, 60},
        {"past_station", past_station, 0},
        {"reset", reset_is_fresh_init, 0},
        {"docs", docs_list_every_row, 0},
    };
    Suite *s = suite_create("law_contract");
    size_t k;
    for (k = 0; k < sizeof cases / sizeof cases[0]; ++k) {
        TCase *tc = tcase_create(cases[k].tcase);
        if (cases[k].timeout_s > 0) {
            tcase_set_timeout(tc, cases[k].timeout_s);
        }
        tcase_add_loop_test(tc, cases[k].test, 0, DOCK_METHOD_COUNT);
        suite_add_tcase(s, tc);
    }
    return s;
}

int main(void)
{
    SRunner *sr = srunner_create(law_contract_suite());
    int failed;
    srunner_run_all(sr, CK_NORMAL);
    failed = srunner_ntests_failed(sr);
    srunner_free(sr);
    return (failed == 0) ? EXIT_SUCCESS : EXIT_FAILURE;
}
