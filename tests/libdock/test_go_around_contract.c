/**
 * Check suite "go_around_contract": the contract of every law (test_law_contract.c, with the same
 * probes and checks of law_contract_util.h) kept by the go-around supervisor (go_around.h) wrapping
 * each law of DOCK_LAWS (every method id of the table, law_method). One TCase per behaviour, each
 * a loop over the laws but table and bad_params (the supervisor's own rows):
 *  - table: the supervisor's rows describe its params struct (dt_s first, every float a row, finite
 *    bounds, defaults inside them, names unique and found) and the defaults come from them;
 *  - nulls: every NULL argument of every entry point: the status, the safe output (the measured
 *    heading without a trusted state, else the last output held), both states untouched, outputs
 *    untouched; init(state, NULL) clears only the marker;
 *  - never_initialised: a supervisor state of zeros or 0xA5, a law state not initialised (untagged,
 *    or tagged with nothing behind) under an initialised supervisor: DOCK_E_STATE, the safe output,
 *    both states untouched; reset makes any bytes usable;
 *  - corrupted_state: in every phase of a run that goes around (marker, phase, attempts, turn side,
 *    non-finite fields; the law's marker where the law drives): refused, both states untouched;
 *  - failed_init: a used state after a refused init is unmarked (nothing else written) and refused;
 *  - bad_input: along two supervised runs (one that commits at its first gate, one that goes around
 *    once: every phase), at the first step, at every phase or mode change and the step after it,
 *    every 500th step and the last, every input field x NaN / +Inf / -Inf / just outside its
 *    range, every row of the supervisor and every row of the law made invalid: the status, the safe
 *    output holding the last output, both states' bytes unchanged, every later output bit-identical
 *    to the undisturbed run's; the limits themselves accepted;
 *  - bad_params: every row of the supervisor x the probes: check (status and row), validate, set
 *    and init refuse, params untouched; each bound accepted by its row; the two rules;
 *  - extremes: extreme but valid inputs stepped in sequence: DOCK_OK and valid outputs;
 *  - reset: a used supervisor reset equals a fresh init, and with the law reset the run replays;
 *  - pass_through: with max_attempts 1 the supervised law gives the law's own recorded runs.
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
#include "libdock/go_around.h"

#define LAW_CONTRACT_NO_LAW_INJECTION /* this suite injects through the supervisor (inject_supervised) */
#include "law_contract_util.h"

/* ---- the supervisor's rows and the supervised runs ---------------------------------------------- */

static void ga_rows(const dock_param_desc_t **rows, uint32_t *count)
{
    ck_assert_int_eq(dock_go_around_param_table(rows, count), DOCK_OK);
    ck_assert_uint_gt(*count, 1u);
}

/* Writes value into row's float of the supervisor's params, past the row check (every row REAL). */
static void ga_row_write(dock_go_around_params_t *p, const dock_param_desc_t *row, float value)
{
    ck_assert_int_eq(row->kind, DOCK_PARAM_REAL);
    memcpy((unsigned char *)p + row->offset, &value, sizeof value);
}

/* A supervisor with params gp (NULL: the defaults) and the law m with its defaults, initialised. */
static void sup_setup(dock_method_t m, const dock_go_around_params_t *with, dock_go_around_state_t *gs,
                      dock_go_around_params_t *gp, dock_law_state_t *ls, dock_law_params_t *lp)
{
    law_init_default(m, ls, lp);
    if (with != NULL) {
        *gp = *with;
    } else {
        ck_assert_int_eq(dock_go_around_default_params(gp), DOCK_OK);
    }
    memset(gs, 0xA5, sizeof *gs);
    ck_assert_int_eq(dock_go_around_init(gs, gp), DOCK_OK);
}

static int own_phase(int32_t phase)
{
    return (phase == DOCK_GO_AROUND_STOP) || (phase == DOCK_GO_AROUND_TURN) || (phase == DOCK_GO_AROUND_OUTBOUND);
}

static int32_t phase_of(const dock_go_around_state_t *gs)
{
    int32_t phase = -1;
    ck_assert_int_eq(dock_go_around_phase(gs, &phase), DOCK_OK);
    return phase;
}

/* A valid output of an accepted supervised step (go_around.h): in the supervisor's own phases
 * (after the step) a mode 90..92 with DOCK_FLAG_GO_AROUND, surge in [0, u_dock] (never astern);
 * where the law drives the law's checks (law_check_valid_output) and mode, COMMITTED iff committed. */
static void sup_check_output(dock_method_t m, const dock_law_params_t *lp, const dock_input_t *in,
                             const dock_output_t *out, int32_t phase_after, const char *what, int k)
{
    if (own_phase(phase_after) || ((out->flags & DOCK_FLAG_GO_AROUND) != 0u)) {
        ck_assert_msg(core_output_ok(out), "%s %s %d: output", law_name(m), what, k);
        ck_assert_msg(out->mode >= DOCK_MODE_GA_STOP && out->mode <= DOCK_MODE_GA_OUTBOUND, "%s %s %d: mode %d",
                      law_name(m), what, k, (int)out->mode);
        ck_assert_msg(own_phase(phase_after) || (phase_after == DOCK_GO_AROUND_APPROACH), "%s %s %d: phase %d",
                      law_name(m), what, k, (int)phase_after);
        ck_assert_msg(out->surge_ref_mps >= 0.0f && out->surge_ref_mps <= in->dock_speed_mps, "%s %s %d: surge %g",
                      law_name(m), what, k, (double)out->surge_ref_mps);
        ck_assert_msg((out->flags & (DOCK_FLAG_GO_AROUND_COMMITTED | DOCK_FLAG_INPUT_INVALID)) == 0u &&
                          (out->flags & DOCK_FLAG_GO_AROUND) != 0u,
                      "%s %s %d: flags 0x%x", law_name(m), what, k, (unsigned)out->flags);
        ck_assert_msg(((out->flags & DOCK_FLAG_PAST_STATION) != 0u) == (in->x_m >= 0.0f), "%s %s %d: past station",
                      law_name(m), what, k);
    } else {
        law_check_valid_output(lp, in, out, what, k);
        ck_assert_msg(mode_of_law(m, out->mode), "%s %s %d: mode %d is not the law's", law_name(m), what, k,
                      (int)out->mode);
        ck_assert_msg(((out->flags & DOCK_FLAG_GO_AROUND_COMMITTED) != 0u) == (phase_after == DOCK_GO_AROUND_COMMITTED),
                      "%s %s %d: committed flag 0x%x in phase %d", law_name(m), what, k, (unsigned)out->flags,
                      (int)phase_after);
    }
}

/* The phase each step of g_run began in, and the supervisor's params of the recording. */
static int32_t g_phase[RUN_MAX];
static dock_go_around_params_t g_run_params;

/* Two supervised runs of the kinematic vehicle (kinematic_vehicle.h), the law and the supervisor
 * with their defaults but where said, inputs, outputs and phases recorded: (a) the law contract's
 * run (b), from (-60, -4) m through a (-0.2, -0.25) m/s current at u_dock 0.5 m/s; (b) from
 * (-60, 5) m through a (-0.1, 0.3) m/s cross current at u_dock 1 m/s with accept_g_min 1 (no
 * prediction passes: the first gate aborts) and max_attempts 2: one go-around through every phase,
 * then the committed last approach. Until the mouth plane or RUN_MAX steps. */
static void record_supervised(dock_method_t m, int which, run_t *run)
{
    dock_go_around_state_t gs;
    dock_law_state_t ls;
    dock_law_params_t lp;
    kv_params_t vp = (which == 0) ? kv_default_params(-0.2, -0.25) : kv_default_params(-0.1, 0.3);
    kv_state_t v;
    int crossed = 0;
    int32_t prev_mode = DOCK_MODE_UNINIT;
    ck_assert_int_eq(dock_go_around_default_params(&g_run_params), DOCK_OK);
    if (which == 1) {
        g_run_params.accept_g_min = 1.0f;
        g_run_params.max_attempts = 2.0f;
    }
    sup_setup(m, &g_run_params, &gs, &g_run_params, &ls, &lp);
    vp.dock_speed_mps = (which == 0) ? 0.5 : 1.0;
    kv_reset(&v, &vp, -60.0, (which == 0) ? -4.0 : 5.0, 0.0);
    run->n = 0;
    while ((run->n < RUN_MAX) && !crossed) {
        const double x0 = v.x_m;
        dock_output_t *out = &run->out[run->n];
        g_phase[run->n] = phase_of(&gs);
        run->in[run->n] = kv_input(&v, &vp);
        ck_assert_int_eq(dock_go_around_step(&gs, &g_run_params, &ls, &lp, &run->in[run->n], out), DOCK_OK);
        sup_check_output(m, &lp, &run->in[run->n], out, phase_of(&gs), "recorded run", run->n);
        ck_assert_msg(((out->flags & DOCK_FLAG_MODE_CHANGED) != 0u) == (out->mode != prev_mode),
                      "%s run %d step %d: mode-changed flag", law_name(m), which, run->n);
        prev_mode = out->mode;
        kv_step(&v, &vp, (double)out->heading_ref_rad, (double)out->surge_ref_mps, 0.1);
        crossed = (x0 < -0.7) && (v.x_m >= -0.7);
        run->n++;
    }
    ck_assert_msg(crossed, "%s run %d: no crossing of the mouth plane in %d steps", law_name(m), which, run->n);
    ck_assert_int_eq(phase_of(&gs), DOCK_GO_AROUND_COMMITTED);
    if (which == 1) {
        /* every phase in its order: APPROACH, STOP, TURN, OUTBOUND, APPROACH, COMMITTED */
        static const int32_t order[] = {DOCK_GO_AROUND_APPROACH, DOCK_GO_AROUND_STOP,     DOCK_GO_AROUND_TURN,
                                        DOCK_GO_AROUND_OUTBOUND, DOCK_GO_AROUND_APPROACH, DOCK_GO_AROUND_COMMITTED};
        size_t at = 0u;
        int k;
        uint32_t attempts = 0u;
        for (k = 0; k < run->n; ++k) {
            if ((at < sizeof order / sizeof order[0]) && (g_phase[k] == order[at])) {
                ++at;
            }
            ck_assert_msg((at == 0u) || (g_phase[k] == order[at - 1u]) || (g_phase[k] == order[at]),
                          "%s run 1 step %d: phase %d out of order", law_name(m), k, (int)g_phase[k]);
        }
        ck_assert_msg(at == sizeof order / sizeof order[0], "%s run 1: %u of the 6 phases", law_name(m), (unsigned)at);
        ck_assert_int_eq(dock_go_around_attempts(&gs, &attempts), DOCK_OK);
        ck_assert_uint_eq(attempts, 2u);
    }
}

/* 1 when bad steps are injected before step k: the law contract's points (inject_at) and the first
 * two steps of every phase. */
static int inject_supervised_at(const run_t *run, int k)
{
    return inject_at(run, k) || ((k > 0) && (g_phase[k] != g_phase[k - 1])) ||
           ((k > 1) && (g_phase[k - 1] != g_phase[k - 2]));
}

/* One rejected step on (gs, ls): the status, both states' bytes, the safe output. */
static void expect_refused(dock_go_around_state_t *gs, const dock_go_around_params_t *gp, dock_law_state_t *ls,
                           const dock_law_params_t *lp, const dock_input_t *in, dock_status_t expect,
                           const dock_output_t *held, const char *what)
{
    dock_go_around_state_t gs0;
    dock_law_state_t ls0;
    dock_output_t out;
    dock_status_t st;
    memcpy(&gs0, gs, sizeof gs0);
    memcpy(&ls0, ls, sizeof ls0);
    memset(&out, 0x5A, sizeof out);
    st = dock_go_around_step(gs, gp, ls, lp, in, &out);
    ck_assert_msg(st == expect, "%s: status %d, expected %d", what, (int)st, (int)expect);
    ck_assert_msg(same_bytes(&gs0, gs, sizeof gs0), "%s: supervisor state changed", what);
    ck_assert_msg(same_bytes(&ls0, ls, sizeof ls0), "%s: law state changed", what);
    check_safe(&out, held, in, what);
}

/* At step k of a supervised run: every input field x every probe, every row of the supervisor and
 * every row of the law x every probe. A limit is stepped on copies of the states. */
static int inject_supervised(dock_method_t m, dock_go_around_state_t *gs, dock_law_state_t *ls,
                             const dock_law_params_t *lp, const run_t *run, int k)
{
    const dock_output_t *held = (k > 0) ? &run->out[k - 1] : NULL;
    const dock_param_desc_t *rows = NULL;
    uint32_t count = 0u;
    uint32_t r;
    int field;
    int n_bad = 0;
    char what[192];
    for (field = 0; field < CORE_N_INPUT_FIELDS; ++field) {
        probe_t probes[12];
        const int np = field_probes(field, probes);
        int j;
        for (j = 0; j < np; ++j) {
            dock_input_t in = run->in[k];
            *core_input_field(&in, field) = probes[j].value;
            (void)snprintf(what, sizeof what, "%s supervised, phase %d, step %d: %s = %g", law_name(m), (int)g_phase[k],
                           k, CORE_INPUT_FIELDS[field].name, (double)probes[j].value);
            if (probes[j].expect == DOCK_OK) {
                dock_go_around_state_t gc = *gs;
                dock_law_state_t lc = *ls;
                dock_output_t out;
                ck_assert_msg(dock_go_around_step(&gc, &g_run_params, &lc, lp, &in, &out) == DOCK_OK,
                              "%s: limit refused", what);
                sup_check_output(m, lp, &in, &out, phase_of(&gc), what, k);
            } else {
                expect_refused(gs, &g_run_params, ls, lp, &in, probes[j].expect, held, what);
                n_bad++;
            }
        }
    }
    ga_rows(&rows, &count);
    for (r = 0u; r < count; ++r) {
        probe_t probes[8];
        const int np = row_probes(&rows[r], probes);
        int j;
        for (j = 0; j < np; ++j) {
            dock_go_around_params_t bad = g_run_params;
            ga_row_write(&bad, &rows[r], probes[j].value);
            (void)snprintf(what, sizeof what, "%s supervised, phase %d, step %d: go-around.%s = %g", law_name(m),
                           (int)g_phase[k], k, rows[r].name, (double)probes[j].value);
            expect_refused(gs, &bad, ls, lp, &run->in[k], probes[j].expect, held, what);
            n_bad++;
        }
    }
    law_table(m, &rows, &count);
    for (r = 0u; r < count; ++r) {
        probe_t probes[8];
        const int np = row_probes(&rows[r], probes);
        int j;
        for (j = 0; j < np; ++j) {
            dock_law_params_t bad = *lp;
            row_write(&bad, &rows[r], probes[j].value);
            (void)snprintf(what, sizeof what, "%s supervised, phase %d, step %d: %s = %g", law_name(m), (int)g_phase[k],
                           k, rows[r].name, (double)probes[j].value);
            expect_refused(gs, &g_run_params, ls, &bad, &run->in[k], probes[j].expect, held, what);
            n_bad++;
        }
    }
    return n_bad;
}

/* Replays the first k steps of g_run on fresh states (g_run_params, the law's defaults). */
static void replay_to(dock_method_t m, int k, dock_go_around_state_t *gs, dock_law_state_t *ls, dock_law_params_t *lp)
{
    dock_go_around_params_t gp;
    int i;
    sup_setup(m, &g_run_params, gs, &gp, ls, lp);
    for (i = 0; i < k; ++i) {
        dock_output_t out;
        ck_assert_int_eq(dock_go_around_step(gs, &g_run_params, ls, lp, &g_run.in[i], &out), DOCK_OK);
        ck_assert(core_output_same(&out, &g_run.out[i]));
    }
}

/* The first step (> 0) of g_run that begins in phase, or -1. */
static int first_step_in(int32_t phase)
{
    int k;
    int at = -1;
    for (k = 1; (k < g_run.n) && (at < 0); ++k) {
        at = (g_phase[k] == phase) ? k : -1;
    }
    return at;
}

/* ---- the behaviours --------------------------------------------------------------------------- */

START_TEST(bad_input)
{
    const dock_method_t m = law_method(_i);
    int which;
    for (which = 0; which < 2; ++which) {
        dock_go_around_state_t gs;
        dock_go_around_params_t gp;
        dock_law_state_t ls;
        dock_law_params_t lp;
        int k;
        int injected = 0;
        int points = 0;
        record_supervised(m, which, &g_run);
        sup_setup(m, &g_run_params, &gs, &gp, &ls, &lp);
        for (k = 0; k < g_run.n; ++k) {
            dock_output_t out;
            if (inject_supervised_at(&g_run, k)) {
                injected += inject_supervised(m, &gs, &ls, &lp, &g_run, k);
                points++;
            }
            ck_assert_int_eq(dock_go_around_step(&gs, &g_run_params, &ls, &lp, &g_run.in[k], &out), DOCK_OK);
            ck_assert_msg(core_output_same(&out, &g_run.out[k]),
                          "%s supervised run %d: output %d differs from the undisturbed run", law_name(m), which, k);
        }
        ck_assert_int_gt(injected, 0);
        printf("go_around_contract: %-12s run %d: %d steps, %d points, %d rejected steps checked\n", law_name(m), which,
               g_run.n, points, injected);
    }
}
END_TEST

START_TEST(table_describes_params)
{
    const dock_param_desc_t *rows = NULL;
    uint32_t count = 0u;
    uint32_t r;
    size_t covered = 0u;
    dock_go_around_params_t p;
    ga_rows(&rows, &count);
    ck_assert_str_eq(rows[0].name, "dt_s");
    ck_assert_str_eq(rows[0].unit, "s");
    ck_assert_uint_eq(rows[0].offset, 0u);
    ck_assert_float_eq(rows[0].min_value, DOCK_PARAM_MIN_POSITIVE);
    ck_assert_float_eq(rows[0].max_value, DOCK_MAX_DT_S);
    ck_assert_float_eq(rows[0].default_value, DOCK_DEFAULT_DT_S);
    memset(&p, 0x5A, sizeof p);
    ck_assert_int_eq(dock_go_around_default_params(&p), DOCK_OK);
    for (r = 0u; r < count; ++r) {
        const dock_param_desc_t *row = &rows[r];
        uint32_t found = 99u;
        uint32_t q;
        float v = NAN;
        ck_assert_msg(row->name != NULL && row->unit != NULL && row->unit[0] != '\0', "row %u named", (unsigned)r);
        ck_assert_msg(row->kind == DOCK_PARAM_REAL && row->choice_names == NULL, "%s: kind", row->name);
        ck_assert_msg(isfinite(row->min_value) && isfinite(row->max_value) && row->min_value <= row->max_value,
                      "%s: bounds", row->name);
        ck_assert_msg(row->default_value >= row->min_value && row->default_value <= row->max_value,
                      "%s: default outside its range", row->name);
        ck_assert_msg(r == 0u || row->offset == rows[r - 1].offset + sizeof(float), "%s: offset", row->name);
        ck_assert_int_eq(dock_param_table_find(rows, count, row->name, &found), DOCK_OK);
        ck_assert_uint_eq(found, r);
        for (q = 0u; q < r; ++q) {
            ck_assert_msg(strcmp(rows[q].name, row->name) != 0, "%s: name twice", row->name);
        }
        ck_assert_int_eq(dock_param_table_get(rows, count, &p, r, &v), DOCK_OK);
        ck_assert_msg(core_float_same(v, row->default_value), "%s: default %g, params %g", row->name,
                      (double)row->default_value, (double)v);
        covered += sizeof(float);
    }
    ck_assert_uint_eq(covered, sizeof(dock_go_around_params_t)); /* every field is a row */
    ck_assert_int_eq(dock_go_around_validate(&p), DOCK_OK);
    {
        int32_t bad = 7;
        ck_assert_int_eq(dock_go_around_param_check(&p, &bad), DOCK_OK);
        ck_assert_int_eq(bad, -1);
    }
    ck_assert_int_eq(dock_param_table_find(rows, count, "no_such_parameter", &r), DOCK_E_PARAM_RANGE);
}
END_TEST

#define SUP_TEST_INPUT core_input(-50.0f, 3.0f, 0.4f, 0.0f, 0.0f, 1.0f)

START_TEST(nulls)
{
    const dock_method_t m = law_method(_i);
    const dock_input_t in = SUP_TEST_INPUT;
    dock_go_around_state_t gs;
    dock_go_around_state_t gs0;
    dock_go_around_params_t gp;
    dock_law_state_t ls;
    dock_law_params_t lp;
    dock_output_t first;
    const dock_param_desc_t *rows = NULL;
    uint32_t count = 77u;
    char what[128];
    /* the functions without a state */
    ck_assert_int_eq(dock_go_around_param_table(NULL, &count), DOCK_E_NULL);
    ck_assert_uint_eq(count, 77u);
    ck_assert_int_eq(dock_go_around_param_table(&rows, NULL), DOCK_E_NULL);
    ck_assert(rows == NULL);
    ck_assert_int_eq(dock_go_around_default_params(NULL), DOCK_E_NULL);
    ck_assert_int_eq(dock_go_around_validate(NULL), DOCK_E_NULL);
    {
        int32_t bad = 7;
        ck_assert_int_eq(dock_go_around_param_check(NULL, &bad), DOCK_E_NULL);
        ck_assert_int_eq(bad, -1);
        ck_assert_int_eq(dock_go_around_param_check(NULL, NULL), DOCK_E_NULL);
    }
    ck_assert_int_eq(dock_go_around_reset(NULL), DOCK_E_NULL);
    sup_setup(m, NULL, &gs, &gp, &ls, &lp);
    ck_assert_int_eq(dock_go_around_init(NULL, &gp), DOCK_E_NULL);
    {
        float g = 5.0f;
        dock_input_t nan_in = in;
        ck_assert_int_eq(dock_go_around_predict(NULL, &in, &g), DOCK_E_NULL);
        ck_assert_int_eq(dock_go_around_predict(&gp, NULL, &g), DOCK_E_NULL);
        ck_assert_int_eq(dock_go_around_predict(&gp, &in, NULL), DOCK_E_NULL);
        nan_in.vel_x_mps = NAN;
        ck_assert_int_eq(dock_go_around_predict(&gp, &nan_in, &g), DOCK_E_INPUT_NONFINITE);
        ck_assert_float_eq(g, 5.0f);
    }
    /* the step: a fresh supervisor holds nothing (measured heading); a trusted one its last output */
    (void)snprintf(what, sizeof what, "%s: step(fresh, ..., NULL input)", law_name(m));
    expect_refused(&gs, &gp, &ls, &lp, NULL, DOCK_E_NULL, NULL, what);
    ck_assert_int_eq(dock_go_around_step(&gs, &gp, &ls, &lp, &in, &first), DOCK_OK);
    (void)snprintf(what, sizeof what, "%s: step(NULL, ...)", law_name(m));
    {
        dock_output_t out;
        dock_law_state_t ls0 = ls;
        ck_assert_int_eq(dock_go_around_step(NULL, &gp, &ls, &lp, &in, &out), DOCK_E_NULL);
        check_safe(&out, NULL, &in, what);
        ck_assert(same_bytes(&ls0, &ls, sizeof ls));
    }
    (void)snprintf(what, sizeof what, "%s: step(s, NULL, ...)", law_name(m));
    expect_refused(&gs, NULL, &ls, &lp, &in, DOCK_E_NULL, &first, what);
    (void)snprintf(what, sizeof what, "%s: step(s, p, NULL law state, ...)", law_name(m));
    {
        dock_output_t out;
        gs0 = gs;
        ck_assert_int_eq(dock_go_around_step(&gs, &gp, NULL, &lp, &in, &out), DOCK_E_NULL);
        check_safe(&out, &first, &in, what);
        ck_assert(same_bytes(&gs0, &gs, sizeof gs));
    }
    (void)snprintf(what, sizeof what, "%s: step(s, p, ls, NULL law params, ...)", law_name(m));
    expect_refused(&gs, &gp, &ls, NULL, &in, DOCK_E_NULL, &first, what);
    (void)snprintf(what, sizeof what, "%s: step(s, p, ls, lp, NULL, out)", law_name(m));
    expect_refused(&gs, &gp, &ls, &lp, NULL, DOCK_E_NULL, &first, what);
    {
        dock_law_state_t ls0 = ls;
        gs0 = gs;
        ck_assert_int_eq(dock_go_around_step(&gs, &gp, &ls, &lp, &in, NULL), DOCK_E_NULL);
        ck_assert(same_bytes(&gs0, &gs, sizeof gs));
        ck_assert(same_bytes(&ls0, &ls, sizeof ls));
    }
    /* the queries */
    {
        uint32_t a = 9u;
        int32_t ph = 9;
        ck_assert_int_eq(dock_go_around_attempts(NULL, &a), DOCK_E_NULL);
        ck_assert_int_eq(dock_go_around_attempts(&gs, NULL), DOCK_E_NULL);
        ck_assert_int_eq(dock_go_around_phase(NULL, &ph), DOCK_E_NULL);
        ck_assert_int_eq(dock_go_around_phase(&gs, NULL), DOCK_E_NULL);
        ck_assert_uint_eq(a, 9u);
        ck_assert_int_eq(ph, 9);
    }
    /* init(state, NULL): only the marker cleared; refused afterwards, holding nothing */
    gs0 = gs;
    gs0.core.init_marker = 0u;
    ck_assert_int_eq(dock_go_around_init(&gs, NULL), DOCK_E_NULL);
    ck_assert(same_bytes(&gs0, &gs, sizeof gs));
    (void)snprintf(what, sizeof what, "%s: step after init(state, NULL)", law_name(m));
    expect_refused(&gs, &gp, &ls, &lp, &in, DOCK_E_STATE, NULL, what);
}
END_TEST

/* heading 7 rad: the safe output gives it wrapped, 7 - 2 pi = 0.7168 rad */
#define MARKER_TEST_INPUT core_input(-50.0f, 3.0f, 7.0f, 0.0f, 0.0f, 1.0f)

START_TEST(never_initialised)
{
    const dock_method_t m = law_method(_i);
    const unsigned char fill[2] = {0x00u, 0xA5u};
    const dock_input_t in = MARKER_TEST_INPUT;
    dock_go_around_state_t gs;
    dock_go_around_params_t gp;
    dock_law_state_t ls;
    dock_law_params_t lp;
    dock_output_t out;
    size_t k;
    char what[128];
    for (k = 0; k < 2; ++k) {
        uint32_t a = 0u;
        int32_t ph = 0;
        /* the supervisor never initialised, the law initialised */
        sup_setup(m, NULL, &gs, &gp, &ls, &lp);
        memset(&gs, fill[k], sizeof gs);
        (void)snprintf(what, sizeof what, "%s: supervisor state of 0x%02x", law_name(m), (unsigned)fill[k]);
        expect_refused(&gs, &gp, &ls, &lp, &in, DOCK_E_STATE, NULL, what);
        memset(&out, 0, sizeof out);
        ck_assert_int_eq(dock_go_around_step(&gs, &gp, &ls, &lp, &in, &out), DOCK_E_STATE);
        ck_assert_float_eq_tol(out.heading_ref_rad, 7.0f - 6.2831853f, 1e-5f);
        ck_assert_int_eq(dock_go_around_attempts(&gs, &a), DOCK_E_STATE);
        ck_assert_int_eq(dock_go_around_phase(&gs, &ph), DOCK_E_STATE);
        /* reset makes any bytes usable */
        ck_assert_int_eq(dock_go_around_reset(&gs), DOCK_OK);
        ck_assert_int_eq(dock_go_around_step(&gs, &gp, &ls, &lp, &in, &out), DOCK_OK);
        sup_check_output(m, &lp, &in, &out, phase_of(&gs), "after reset of garbage", 0);
        /* the supervisor initialised, the law not: untagged, then tagged with nothing behind */
        sup_setup(m, NULL, &gs, &gp, &ls, &lp);
        memset(&ls, fill[k], sizeof ls);
        ls.method = (dock_method_t)0;
        (void)snprintf(what, sizeof what, "%s: untagged law state of 0x%02x", law_name(m), (unsigned)fill[k]);
        expect_refused(&gs, &gp, &ls, &lp, &in, DOCK_E_STATE, NULL, what);
        ls.method = m;
        (void)snprintf(what, sizeof what, "%s: tagged law state of 0x%02x", law_name(m), (unsigned)fill[k]);
        expect_refused(&gs, &gp, &ls, &lp, &in, DOCK_E_STATE, NULL, what);
    }
}
END_TEST

START_TEST(corrupted_state)
{
    const dock_method_t m = law_method(_i);
    int32_t phase;
    record_supervised(m, 1, &g_run);
    for (phase = DOCK_GO_AROUND_APPROACH; phase <= DOCK_GO_AROUND_OUTBOUND; ++phase) {
        const int k = first_step_in(phase);
        dock_go_around_state_t gs;
        dock_law_state_t ls;
        dock_law_params_t lp;
        int c;
        char what[128];
        ck_assert_msg(k > 0, "%s: the run has no phase %d", law_name(m), (int)phase);
        replay_to(m, k, &gs, &ls, &lp);
        for (c = 0; c < 10; ++c) {
            dock_go_around_state_t bad = gs;
            switch (c) {
            case 0:
                bad.core.init_marker ^= 1u;
                break;
            case 1:
                bad.phase = -1;
                break;
            case 2:
                bad.phase = DOCK_GO_AROUND_OUTBOUND + 1;
                break;
            case 3:
                bad.attempts = 0u;
                break;
            case 4:
                bad.attempts = DOCK_GO_AROUND_MAX_ATTEMPTS + 1u;
                break;
            case 5:
                bad.turn_sign = 2;
                break;
            case 6:
                bad.hold_heading_rad = NAN;
                break;
            case 7:
                bad.predicted_g = INFINITY;
                break;
            case 8:
                bad.ilos.y_int_m = NAN;
                break;
            default:
                bad.core.last_heading_ref_rad = -INFINITY;
                break;
            }
            (void)snprintf(what, sizeof what, "%s phase %d step %d: corruption %d", law_name(m), (int)phase, k, c);
            expect_refused(&bad, &g_run_params, &ls, &lp, &g_run.in[k], DOCK_E_STATE, NULL, what);
        }
        if (!own_phase(phase)) {
            /* where the law drives: its own state check, the supervisor's last output held */
            dock_law_state_t bad = ls;
            bad.u.core.init_marker ^= 1u;
            (void)snprintf(what, sizeof what, "%s phase %d step %d: the law's marker", law_name(m), (int)phase, k);
            expect_refused(&gs, &g_run_params, &bad, &lp, &g_run.in[k], DOCK_E_STATE, &g_run.out[k - 1], what);
        }
    }
}
END_TEST

START_TEST(failed_init)
{
    const dock_method_t m = law_method(_i);
    dock_go_around_state_t gs;
    dock_go_around_state_t before;
    dock_go_around_params_t bad;
    dock_law_state_t ls;
    dock_law_params_t lp;
    const dock_param_desc_t *rows = NULL;
    uint32_t count = 0u;
    int k;
    record_supervised(m, 1, &g_run);
    k = first_step_in(DOCK_GO_AROUND_OUTBOUND) + 3;
    replay_to(m, k, &gs, &ls, &lp);
    ga_rows(&rows, &count);
    bad = g_run_params;
    ga_row_write(&bad, &rows[0], 0.0f); /* dt_s */
    before = gs;
    before.core.init_marker = 0u;
    ck_assert_int_eq(dock_go_around_init(&gs, &bad), DOCK_E_PARAM_RANGE);
    ck_assert_msg(same_bytes(&before, &gs, sizeof gs), "%s: a failed init wrote more than the marker", law_name(m));
    expect_refused(&gs, &g_run_params, &ls, &lp, &g_run.in[k], DOCK_E_STATE, NULL, "after a failed init");
}
END_TEST

/* One supervisor row made invalid (probe): check names it, validate agrees, set refuses it with
 * the params untouched, init refuses it clearing only the marker. */
static void check_row_refused(const dock_go_around_params_t *good, const dock_param_desc_t *rows, uint32_t count,
                              uint32_t r, const probe_t *probe)
{
    dock_go_around_params_t bad = *good;
    dock_go_around_params_t before = *good;
    dock_go_around_state_t s;
    dock_go_around_state_t s_before;
    int32_t index = 99;
    char what[128];
    ga_row_write(&bad, &rows[r], probe->value);
    (void)snprintf(what, sizeof what, "go-around.%s = %g", rows[r].name, (double)probe->value);
    ck_assert_msg(dock_go_around_param_check(&bad, &index) == probe->expect, "%s: check", what);
    ck_assert_msg(index == (int32_t)r, "%s: bad_index %d", what, (int)index);
    ck_assert_msg(dock_go_around_validate(&bad) == probe->expect, "%s: validate", what);
    ck_assert_msg(dock_param_table_set(rows, count, &before, r, probe->value) == probe->expect, "%s: set", what);
    ck_assert_msg(same_bytes(&before, good, sizeof before), "%s: set wrote the params", what);
    memset(&s, 0xA5, sizeof s);
    s.core.init_marker = DOCK_GO_AROUND_INIT_MARKER;
    s_before = s;
    s_before.core.init_marker = 0u;
    ck_assert_msg(dock_go_around_init(&s, &bad) == probe->expect, "%s: init", what);
    ck_assert_msg(same_bytes(&s, &s_before, sizeof s), "%s: init wrote more than the marker", what);
}

START_TEST(bad_params)
{
    const dock_param_desc_t *rows = NULL;
    uint32_t count = 0u;
    uint32_t r;
    uint32_t max_attempts_row = 99u;
    uint32_t standoff_row = 99u;
    dock_go_around_params_t good;
    int32_t index = 99;
    ga_rows(&rows, &count);
    ck_assert_int_eq(dock_go_around_default_params(&good), DOCK_OK);
    for (r = 0u; r < count; ++r) {
        probe_t probes[8];
        const int np = row_probes(&rows[r], probes);
        int j;
        for (j = 0; j < np; ++j) {
            check_row_refused(&good, rows, count, r, &probes[j]);
        }
        /* each bound accepted by its row (a rule may still object with the others at defaults) */
        for (j = 0; j < 2; ++j) {
            dock_go_around_params_t at = good;
            const float bound = (j == 0) ? rows[r].min_value : rows[r].max_value;
            float back = NAN;
            ck_assert_msg(dock_param_table_set(rows, count, &at, r, bound) == DOCK_OK, "go-around.%s = %g: set",
                          rows[r].name, (double)bound);
            ck_assert_int_eq(dock_param_table_get(rows, count, &at, r, &back), DOCK_OK);
            ck_assert(core_float_same(back, bound));
            ck_assert_int_eq(dock_param_table_check(rows, count, &at, &index), DOCK_OK);
            ck_assert_int_eq(index, -1);
        }
    }
    /* the rules: max_attempts an integer, at its row; the stand-off point beyond the gate's margin:
     * defaults 1.5 + 0.8 - (-0.7) = 3.0 m, so standoff_m 3.0 is refused (no row) and 3.01 accepted */
    ck_assert_int_eq(dock_param_table_find(rows, count, "max_attempts", &max_attempts_row), DOCK_OK);
    ck_assert_int_eq(dock_param_table_find(rows, count, "standoff_m", &standoff_row), DOCK_OK);
    {
        dock_go_around_params_t p = good;
        p.max_attempts = 2.5f;
        ck_assert_int_eq(dock_go_around_param_check(&p, &index), DOCK_E_PARAM_RANGE);
        ck_assert_int_eq(index, (int32_t)max_attempts_row);
        p = good;
        p.standoff_m = 3.0f;
        ck_assert_int_eq(dock_go_around_param_check(&p, &index), DOCK_E_PARAM_ORDER);
        ck_assert_int_eq(index, -1);
        ck_assert_int_eq(dock_go_around_validate(&p), DOCK_E_PARAM_ORDER);
        p.standoff_m = 3.01f;
        ck_assert_int_eq(dock_go_around_param_check(&p, &index), DOCK_OK);
    }
    /* a NaN after an out-of-range row: non-finite reported first, at its row */
    {
        dock_go_around_params_t bad = good;
        const uint32_t last = last_real_row(rows, count); /* every row is REAL: the last */
        ga_row_write(&bad, &rows[0], 0.0f);
        ga_row_write(&bad, &rows[last], NAN);
        ck_assert_int_eq(dock_go_around_param_check(&bad, &index), DOCK_E_PARAM_NONFINITE);
        ck_assert_int_eq(index, (int32_t)last);
    }
    /* an index past the table */
    {
        dock_go_around_params_t p = good;
        float v = 5.0f;
        ck_assert_int_eq(dock_param_table_get(rows, count, &p, count, &v), DOCK_E_PARAM_RANGE);
        ck_assert_float_eq(v, 5.0f);
        ck_assert_int_eq(dock_param_table_set(rows, count, &p, count, 1.0f), DOCK_E_PARAM_RANGE);
        ck_assert(same_bytes(&p, &good, sizeof p));
    }
}
END_TEST

START_TEST(extremes)
{
    const dock_method_t m = law_method(_i);
    static const float xs[5] = {-1.0e5f, -300.0f, -2.5f, 0.0f, 1.0e5f};
    static const float ys[5] = {-1.0e5f, -10.0f, 0.0f, 1.0e-30f, 1.0e5f};
    static const float cs[5] = {-50.0f, -0.4f, 0.0f, 0.3f, 50.0f};
    static const float us[3] = {1.0e-6f, 0.3f, 50.0f};
    static const float hs[4] = {0.0f, 3.14159274f, -1.0e30f, 2.5f};
    dock_go_around_state_t gs;
    dock_go_around_params_t gp;
    dock_law_state_t ls;
    dock_law_params_t lp;
    int n;
    int a, b, c, d, e;
    sup_setup(m, NULL, &gs, &gp, &ls, &lp);
    for (n = 0; n < CORE_N_EXTREME_INPUTS; ++n) {
        const dock_input_t in = core_extreme_input(n);
        dock_output_t out;
        ck_assert_msg(dock_go_around_step(&gs, &gp, &ls, &lp, &in, &out) == DOCK_OK, "%s case %d", law_name(m), n);
        sup_check_output(m, &lp, &in, &out, phase_of(&gs), "extreme input", n);
    }
    sup_setup(m, NULL, &gs, &gp, &ls, &lp);
    n = 0;
    for (a = 0; a < 5; ++a) {
        for (b = 0; b < 5; ++b) {
            for (c = 0; c < 5; ++c) {
                for (d = 0; d < 3; ++d) {
                    for (e = 0; e < 4; ++e) {
                        dock_input_t in = core_input(xs[a], ys[b], hs[e], cs[c], cs[4 - c], us[d]);
                        dock_output_t out;
                        in.vel_x_mps = (e == 3) ? 1.0f : 0.0f; /* some steps closing on the gate */
                        in.vel_y_mps = 0.0f;
                        ck_assert_msg(dock_go_around_step(&gs, &gp, &ls, &lp, &in, &out) == DOCK_OK, "%s grid %d",
                                      law_name(m), n);
                        sup_check_output(m, &lp, &in, &out, phase_of(&gs), "extreme grid", n);
                        n++;
                    }
                }
            }
        }
    }
}
END_TEST

START_TEST(reset_is_fresh_init)
{
    const dock_method_t m = law_method(_i);
    dock_go_around_state_t gs;
    dock_go_around_state_t fresh;
    dock_law_state_t ls;
    dock_law_params_t lp;
    int k;
    record_supervised(m, 1, &g_run);
    replay_to(m, g_run.n, &gs, &ls, &lp);
    memset(&fresh, 0x5A, sizeof fresh);
    ck_assert_int_eq(dock_go_around_init(&fresh, &g_run_params), DOCK_OK);
    ck_assert(!same_bytes(&gs, &fresh, sizeof gs));
    ck_assert_int_eq(dock_go_around_reset(&gs), DOCK_OK);
    ck_assert_msg(same_bytes(&gs, &fresh, sizeof gs), "%s: reset differs from a fresh init", law_name(m));
    ck_assert_int_eq(dock_law_reset(&ls), DOCK_OK);
    for (k = 0; k < g_run.n; ++k) { /* the same run again, bit for bit */
        dock_output_t out;
        ck_assert_int_eq(dock_go_around_step(&gs, &g_run_params, &ls, &lp, &g_run.in[k], &out), DOCK_OK);
        ck_assert_msg(core_output_same(&out, &g_run.out[k]), "%s: step %d after reset", law_name(m), k);
    }
}
END_TEST

/* max_attempts 1: the law's own recorded runs (law_contract_util.h) through the supervisor give the
 * law's outputs, with DOCK_FLAG_GO_AROUND_COMMITTED from the gate on (and from then on only). */
START_TEST(pass_through)
{
    const dock_method_t m = law_method(_i);
    int which;
    for (which = 0; which < 2; ++which) {
        dock_go_around_params_t gp;
        dock_go_around_state_t gs;
        dock_law_state_t ls;
        dock_law_params_t lp;
        int k;
        int committed_at = -1;
        record_run(m, which, &g_run);
        ck_assert_int_eq(dock_go_around_default_params(&gp), DOCK_OK);
        gp.max_attempts = 1.0f;
        sup_setup(m, &gp, &gs, &gp, &ls, &lp);
        for (k = 0; k < g_run.n; ++k) {
            dock_output_t out;
            dock_output_t want = g_run.out[k];
            ck_assert_int_eq(dock_go_around_step(&gs, &gp, &ls, &lp, &g_run.in[k], &out), DOCK_OK);
            if ((committed_at < 0) && ((out.flags & DOCK_FLAG_GO_AROUND_COMMITTED) != 0u)) {
                committed_at = k;
            }
            if (committed_at >= 0) {
                want.flags |= DOCK_FLAG_GO_AROUND_COMMITTED;
            }
            ck_assert_msg(core_output_same(&out, &want), "%s run %d step %d: not the law's output", law_name(m), which,
                          k);
        }
        ck_assert_msg(committed_at > 0, "%s run %d: never committed", law_name(m), which);
    }
}
END_TEST

static Suite *go_around_contract_suite(void)
{
    const struct {
        const char *tcase;
        const TTest *test;
        int per_law;
        int timeout_s;
    } cases[] = {
        {"table", table_describes_params, 0, 0},
        {"nulls", nulls, 1, 0},
        {"never_initialised", never_initialised, 1, 0},
        {"corrupted_state", corrupted_state, 1, 0},
        {"failed_init", failed_init, 1, 0},
        {"bad_input", bad_input, 1, 120},
        {"bad_params", bad_params, 0, 0},
        {"extremes", extremes, 1, 60},
        {"reset", reset_is_fresh_init, 1, 0},
        {"pass_through", pass_through, 1, 0},
    };
    Suite *s = suite_create("go_around_contract");
    size_t k;
    for (k = 0; k < sizeof cases / sizeof cases[0]; ++k) {
        TCase *tc = tcase_create(cases[k].tcase);
        if (cases[k].timeout_s > 0) {
            tcase_set_timeout(tc, cases[k].timeout_s);
        }
        tcase_add_loop_test(tc, cases[k].test, 0, (cases[k].per_law != 0) ? DOCK_METHOD_COUNT : 1);
        suite_add_tcase(s, tc);
    }
    return s;
}

int main(void)
{
    SRunner *sr = srunner_create(go_around_contract_suite());
    int failed;
    srunner_run_all(sr, CK_NORMAL);
    failed = srunner_ntests_failed(sr);
    srunner_free(sr);
    return (failed == 0) ? EXIT_SUCCESS : EXIT_FAILURE;
}
