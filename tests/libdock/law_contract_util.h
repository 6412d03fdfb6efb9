/**
 * @file law_contract_util.h
 * @brief The pieces of the law contract suite (test_law_contract.c): what the headers say about
 *        each law (markers, modes, input limits), the probes of input fields and parameter rows,
 *        the safe-output check, two recorded docking runs per law and the injection of rejected
 *        steps along them. Header-only, test code only; included by the law contract suite and by
 *        the supervisor's (test_go_around_contract.c, which defines LAW_CONTRACT_NO_LAW_INJECTION:
 *        it injects through dock_go_around_step).
 */
#ifndef LIBDOCK_TESTS_LAW_CONTRACT_UTIL_H
#define LIBDOCK_TESTS_LAW_CONTRACT_UTIL_H

#include <check.h>
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "core_test_util.h"
#include "kinematic_vehicle.h"
#include "law_test_util.h"
#include "libdock/dock_angle.h"
#include "libdock/dock_common.h"
#include "libdock/dock_law.h"
#include "libdock/dock_params.h"

/* ---- what the headers say about each law ------------------------------------------------------ */

/* The law's init marker (its header) and its modes (dock_types.h: the law's own range of
 * dock_mode_t besides DOCK_MODE_UNINIT), indexed by method id. */
#define MARKER_ROW_(id, tag, prefix, name) DOCK_##tag##_INIT_MARKER,
static const uint32_t MARKERS[DOCK_METHOD_COUNT + 1] = {0u, DOCK_LAWS(MARKER_ROW_)};

static const struct {
    int32_t first, last;
} MODES[DOCK_METHOD_COUNT + 1] = {
    {0, 0},
    {DOCK_MODE_PURSUIT, DOCK_MODE_PURSUIT},                                /* pure pursuit */
    {DOCK_MODE_PURSUIT, DOCK_MODE_PURSUIT},                                /* PGCC */
    {DOCK_MODE_CROSS_TRACK, DOCK_MODE_CROSS_TRACK},                        /* cross-track */
    {DOCK_MODE_FUZZY_SECTION_BASE + 1, DOCK_MODE_FUZZY_SECTION_BASE + 15}, /* fuzzy: 41..55 */
    {DOCK_MODE_TD_CROSS_TRACK, DOCK_MODE_TD_FINAL_ALIGN},                  /* touchdown */
    {DOCK_MODE_SS_CROSS_TRACK, DOCK_MODE_SS_FINAL},                        /* sideslip */
    {DOCK_MODE_SP_APPROACH, DOCK_MODE_SP_SLIDE_SRG},                       /* sliding path */
    {DOCK_MODE_AE_APPROACH, DOCK_MODE_AE_INSIDE},                          /* ALOS entry */
};

/* Every dock_mode_t value besides UNINIT (dock_types.h). */
static const int32_t ALL_MODES[] = {1,  2,  10, 11, 20, 21, 22, 23, 30, 31, 32, 41, 42, 43, 44,
                                    45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 60, 61, 999};

static int mode_of_law(dock_method_t m, int32_t mode)
{
    return (mode >= MODES[m].first) && (mode <= MODES[m].last);
}

/* The limits of dock_input_check (dock_common.h) per input field of CORE_INPUT_FIELDS: |v| <=
 * limit; 0: any finite value (the heading); the docking speed is in (0, DOCK_MAX_ABS_SPEED_MPS]. */
static const float FIELD_LIMIT[] = {DOCK_MAX_ABS_POSITION_M, DOCK_MAX_ABS_POSITION_M, 0.0f,
                                    DOCK_MAX_ABS_SPEED_MPS,  DOCK_MAX_ABS_SPEED_MPS,  DOCK_MAX_ABS_YAW_RATE_RADPS,
                                    DOCK_MAX_ABS_SPEED_MPS,  DOCK_MAX_ABS_SPEED_MPS,  DOCK_MAX_ABS_SPEED_MPS};
#define FIELD_DOCK_SPEED 8

typedef struct {
    float value;
    dock_status_t expect; /* DOCK_OK: a limit, accepted */
} probe_t;

/* The probes of one input field: NaN, +-Inf; just outside the range; the limits themselves. */
static int field_probes(int field, probe_t p[12])
{
    const float lim = FIELD_LIMIT[field];
    int n = 0;
    p[n++] = (probe_t){NAN, DOCK_E_INPUT_NONFINITE};
    p[n++] = (probe_t){INFINITY, DOCK_E_INPUT_NONFINITE};
    p[n++] = (probe_t){-INFINITY, DOCK_E_INPUT_NONFINITE};
    if (field == FIELD_DOCK_SPEED) {
        p[n++] = (probe_t){0.0f, DOCK_E_INPUT_RANGE};
        p[n++] = (probe_t){-0.0f, DOCK_E_INPUT_RANGE};
        p[n++] = (probe_t){-1.0f, DOCK_E_INPUT_RANGE};
        p[n++] = (probe_t){nextafterf(lim, INFINITY), DOCK_E_INPUT_RANGE};
        p[n++] = (probe_t){lim, DOCK_OK};
        p[n++] = (probe_t){1.0e-6f, DOCK_OK};
    } else if (lim > 0.0f) {
        p[n++] = (probe_t){nextafterf(lim, INFINITY), DOCK_E_INPUT_RANGE};
        p[n++] = (probe_t){-nextafterf(lim, INFINITY), DOCK_E_INPUT_RANGE};
        p[n++] = (probe_t){FLT_MAX, DOCK_E_INPUT_RANGE};
        p[n++] = (probe_t){lim, DOCK_OK};
        p[n++] = (probe_t){-lim, DOCK_OK};
    } else {
        p[n++] = (probe_t){FLT_MAX, DOCK_OK}; /* any finite heading is wrapped */
        p[n++] = (probe_t){-1.0e30f, DOCK_OK};
    }
    return n;
}

/* The probes of one parameter row. REAL: NaN, +-Inf; just and far outside each finite bound.
 * CHOICE (an int32_t of 0..n-1): -1 and n, and far outside both ends. */
static int row_probes(const dock_param_desc_t *row, probe_t p[8])
{
    int n = 0;
    if (row->kind == (uint8_t)DOCK_PARAM_CHOICE) {
        p[n++] = (probe_t){-1.0f, DOCK_E_PARAM_RANGE};
        p[n++] = (probe_t){row->max_value + 1.0f, DOCK_E_PARAM_RANGE};
        p[n++] = (probe_t){-1.0e6f, DOCK_E_PARAM_RANGE};
        p[n++] = (probe_t){1.0e6f, DOCK_E_PARAM_RANGE};
        return n;
    }
    p[n++] = (probe_t){NAN, DOCK_E_PARAM_NONFINITE};
    p[n++] = (probe_t){INFINITY, DOCK_E_PARAM_NONFINITE};
    p[n++] = (probe_t){-INFINITY, DOCK_E_PARAM_NONFINITE};
    if (row->min_value > -DOCK_PARAM_MAX_FINITE) {
        p[n++] = (probe_t){nextafterf(row->min_value, -INFINITY), DOCK_E_PARAM_RANGE};
        p[n++] = (probe_t){-DOCK_PARAM_MAX_FINITE, DOCK_E_PARAM_RANGE};
    }
    if (row->max_value < DOCK_PARAM_MAX_FINITE) {
        p[n++] = (probe_t){nextafterf(row->max_value, INFINITY), DOCK_E_PARAM_RANGE};
        p[n++] = (probe_t){DOCK_PARAM_MAX_FINITE, DOCK_E_PARAM_RANGE};
    }
    return n;
}

/* Writes value into row's field of the params struct, bypassing dock_param_table_set's check: a
 * REAL row's float, a CHOICE row's int32_t (value integral). */
static void row_write(dock_law_params_t *p, const dock_param_desc_t *row, float value)
{
    unsigned char *field = (unsigned char *)&p->u + row->offset;
    if (row->kind == (uint8_t)DOCK_PARAM_CHOICE) {
        const int32_t v = (int32_t)value;
        memcpy(field, &v, sizeof v);
    } else {
        memcpy(field, &value, sizeof value);
    }
}

/* The index of the last REAL row of a table (every table has dt_s, a REAL row, first). */
static uint32_t last_real_row(const dock_param_desc_t *rows, uint32_t count)
{
    uint32_t r = count - 1u;
    while ((r > 0u) && (rows[r].kind != (uint8_t)DOCK_PARAM_REAL)) {
        --r;
    }
    return r;
}

static int same_bytes(const void *a, const void *b, size_t n)
{
    return memcmp(a, b, n) == 0;
}

/* The safe output of a rejected step: held (heading bits, mode) or, with no held output, the
 * measured heading wrapped (0 if not finite) and DOCK_MODE_UNINIT; surge DOCK_SAFE_SURGE_MPS,
 * flags DOCK_FLAG_INPUT_INVALID only. */
static void check_safe(const dock_output_t *out, const dock_output_t *held, const dock_input_t *in, const char *what)
{
    if (held != NULL) {
        ck_assert_msg(core_float_same(out->heading_ref_rad, held->heading_ref_rad), "%s: held heading %g, output %g",
                      what, (double)held->heading_ref_rad, (double)out->heading_ref_rad);
        ck_assert_msg(out->mode == held->mode, "%s: mode %d, held %d", what, (int)out->mode, (int)held->mode);
    } else {
        float measured = 0.0f;
        if ((in != NULL) && isfinite(in->heading_rad)) {
            ck_assert_int_eq(dock_angle_wrap(in->heading_rad, &measured), DOCK_OK);
            ck_assert(measured >= -3.1415927f && measured < 3.1415927f);
        }
        ck_assert_msg(core_float_same(out->heading_ref_rad, measured), "%s: heading %g, measured %g", what,
                      (double)out->heading_ref_rad, (double)measured);
        ck_assert_msg(out->mode == DOCK_MODE_UNINIT, "%s: mode %d", what, (int)out->mode);
    }
    ck_assert_msg(core_float_same(out->surge_ref_mps, DOCK_SAFE_SURGE_MPS), "%s: surge %g", what,
                  (double)out->surge_ref_mps);
    ck_assert_msg(out->flags == DOCK_FLAG_INPUT_INVALID, "%s: flags 0x%x", what, (unsigned)out->flags);
}

/* ---- recorded docking runs --------------------------------------------------------------------- */

#define RUN_MAX 4500

typedef struct {
    int n;
    dock_input_t in[RUN_MAX];
    dock_output_t out[RUN_MAX];
} run_t;

static run_t g_run; /* static: too large for the stack of a test */

/* Two runs of the kinematic vehicle (kinematic_vehicle.h) under the law with its defaults, the
 * inputs and outputs recorded: (a) from (-300, 10) m through a (0.1, 0.3) m/s current at
 * u_dock 1 m/s (every law's phases, as in the step bench); (b) from (-60, -4) m through a
 * (-0.2, -0.25) m/s current at u_dock 0.5 m/s. Until the mouth plane or RUN_MAX steps. */
static void record_run(dock_method_t m, int which, run_t *run)
{
    dock_law_params_t p;
    dock_law_state_t s;
    kv_params_t vp = (which == 0) ? kv_default_params(0.1, 0.3) : kv_default_params(-0.2, -0.25);
    kv_state_t v;
    int crossed = 0;
    law_init_default(m, &s, &p);
    vp.dock_speed_mps = (which == 0) ? 1.0 : 0.5;
    kv_reset(&v, &vp, -300.0 + ((which == 0) ? 0.0 : 240.0), (which == 0) ? 10.0 : -4.0, 0.0);
    run->n = 0;
    while ((run->n < RUN_MAX) && !crossed) {
        const double x0 = v.x_m;
        run->in[run->n] = kv_input(&v, &vp);
        ck_assert_int_eq(dock_law_step(&s, &p, &run->in[run->n], &run->out[run->n]), DOCK_OK);
        law_check_valid_output(&p, &run->in[run->n], &run->out[run->n], "recorded run", run->n);
        ck_assert_msg(mode_of_law(m, run->out[run->n].mode), "%s: mode %d is not the law's", law_name(m),
                      (int)run->out[run->n].mode);
        kv_step(&v, &vp, (double)run->out[run->n].heading_ref_rad, (double)run->out[run->n].surge_ref_mps, 0.1);
        crossed = (x0 < -0.7) && (v.x_m >= -0.7);
        run->n++;
    }
    ck_assert_int_gt(run->n, 10);
}

/* 1 when a bad step is injected before step k of the run (0-based). */
static int inject_at(const run_t *run, int k)
{
    return (k == 0) || (k == 1) || (k == run->n - 1) || ((k % 500) == 0) ||
           ((run->out[k].flags & DOCK_FLAG_MODE_CHANGED) != 0u) ||
           ((run->out[k - 1].flags & DOCK_FLAG_MODE_CHANGED) != 0u);
}

#ifndef LAW_CONTRACT_NO_LAW_INJECTION /* a suite that injects through another entry point leaves it out */
/* At one step of a run: every input field x every probe, and every parameter row x every probe.
 * Each rejected step must leave the state's bytes as they were; each accepted limit is stepped on
 * a copy of the state. */
static int inject_bad_steps(dock_method_t m, dock_law_state_t *s, const dock_law_params_t *p, const run_t *run, int k)
{
    const dock_output_t *held = (k > 0) ? &run->out[k - 1] : NULL;
    const dock_param_desc_t *rows = NULL;
    uint32_t count = 0u;
    uint32_t r;
    int field;
    int n_bad = 0;
    char what[160];
    law_table(m, &rows, &count);
    for (field = 0; field < CORE_N_INPUT_FIELDS; ++field) {
        probe_t probes[12];
        const int np = field_probes(field, probes);
        int j;
        for (j = 0; j < np; ++j) {
            dock_input_t in = run->in[k];
            dock_law_state_t before;
            dock_output_t out;
            dock_status_t st;
            *core_input_field(&in, field) = probes[j].value;
            (void)snprintf(what, sizeof what, "%s run step %d: %s = %g", law_name(m), k, CORE_INPUT_FIELDS[field].name,
                           (double)probes[j].value);
            memcpy(&before, s, sizeof before);
            memset(&out, 0x5A, sizeof out);
            if (probes[j].expect == DOCK_OK) {
                dock_law_state_t copy = *s;
                ck_assert_msg(dock_law_step(&copy, p, &in, &out) == DOCK_OK, "%s: limit refused", what);
                law_check_valid_output(p, &in, &out, what, k);
            } else {
                st = dock_law_step(s, p, &in, &out);
                ck_assert_msg(st == probes[j].expect, "%s: status %d, expected %d", what, (int)st,
                              (int)probes[j].expect);
                ck_assert_msg(same_bytes(&before, s, sizeof before), "%s: state changed", what);
                check_safe(&out, held, &in, what);
                n_bad++;
            }
        }
    }
    for (r = 0u; r < count; ++r) {
        probe_t probes[8];
        const int np = row_probes(&rows[r], probes);
        int j;
        for (j = 0; j < np; ++j) {
            dock_law_params_t bad = *p;
            dock_law_state_t before;
            dock_output_t out;
            dock_status_t st;
            row_write(&bad, &rows[r], probes[j].value);
            (void)snprintf(what, sizeof what, "%s run step %d: %s = %g", law_name(m), k, rows[r].name,
                           (double)probes[j].value);
            memcpy(&before, s, sizeof before);
            st = dock_law_step(s, &bad, &run->in[k], &out);
            ck_assert_msg(st == probes[j].expect, "%s: status %d", what, (int)st);
            ck_assert_msg(same_bytes(&before, s, sizeof before), "%s: state changed", what);
            check_safe(&out, held, &run->in[k], what);
            n_bad++;
        }
    }
    return n_bad;
}
#endif /* LAW_CONTRACT_NO_LAW_INJECTION */

#endif /* LIBDOCK_TESTS_LAW_CONTRACT_UTIL_H */
