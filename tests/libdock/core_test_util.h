/**
 * @file core_test_util.h
 * @brief Helpers shared by the Check suites of libdock's shared modules and the pure-pursuit,
 *        PGCC, cross-track and touchdown laws (owner: L1). Header-only, test code only.
 */
#ifndef LIBDOCK_TESTS_CORE_TEST_UTIL_H
#define LIBDOCK_TESTS_CORE_TEST_UTIL_H

#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "libdock/dock_common.h"
#include "libdock/dock_types.h"

/** One float field of dock_input_t, by name and offset (for the bad-input tables). */
typedef struct {
    const char *name;
    size_t offset;
    float out_of_range; /**< a finite value that dock_input_check rejects, or NAN if none */
} core_input_field_t;

/* Heading has no range (any finite value is wrapped), hence NAN there. */
static const core_input_field_t CORE_INPUT_FIELDS[] = {
    {"x_m", offsetof(dock_input_t, x_m), 2.0e5f},
    {"y_m", offsetof(dock_input_t, y_m), -2.0e5f},
    {"heading_rad", offsetof(dock_input_t, heading_rad), NAN},
    {"vel_x_mps", offsetof(dock_input_t, vel_x_mps), 60.0f},
    {"vel_y_mps", offsetof(dock_input_t, vel_y_mps), -60.0f},
    {"yaw_rate_radps", offsetof(dock_input_t, yaw_rate_radps), 20.0f},
    {"current_x_mps", offsetof(dock_input_t, current_x_mps), 51.0f},
    {"current_y_mps", offsetof(dock_input_t, current_y_mps), -51.0f},
    {"dock_speed_mps", offsetof(dock_input_t, dock_speed_mps), 0.0f},
};
#define CORE_N_INPUT_FIELDS ((int)(sizeof(CORE_INPUT_FIELDS) / sizeof(CORE_INPUT_FIELDS[0])))

static inline float *core_input_field(dock_input_t *in, int i)
{
    return (float *)(void *)((char *)in + CORE_INPUT_FIELDS[i].offset);
}

/** A valid input: position (x, y), heading psi, a current, docking speed u. */
static inline dock_input_t core_input(float x, float y, float psi, float cx, float cy, float u)
{
    dock_input_t in;
    memset(&in, 0, sizeof in);
    in.x_m = x;
    in.y_m = y;
    in.heading_rad = psi;
    in.vel_x_mps = u * cosf(psi) + cx;
    in.vel_y_mps = u * sinf(psi) + cy;
    in.yaw_rate_radps = 0.01f;
    in.current_x_mps = cx;
    in.current_y_mps = cy;
    in.dock_speed_mps = u;
    return in;
}

/* Extreme but valid inputs: every combination of positions up to the 1e5 m input limit, currents
 * up to the 50 m/s limit and u_dock from 1e-6 to 50 m/s (7 x, 5 y, 5 current, 4 u_dock values),
 * case n = ((a * 5 + b) * 5 + c) * 4 + d for x = xs[a], y = ys[b], current cs[c], u_dock us[d].
 * Stepped in sequence through one state, the phases change in between. */
#define CORE_N_EXTREME_INPUTS (7 * 5 * 5 * 4)

static inline dock_input_t core_extreme_input(int n)
{
    static const float xs[] = {-1.0e5f, -300.0f, -20.5f, -0.7f, 0.0f, 5.0f, 1.0e5f};
    static const float ys[] = {-1.0e5f, -10.0f, 0.0f, 0.3f, 1.0e5f};
    static const float cs[] = {-50.0f, -0.57f, 0.0f, 0.4f, 50.0f};
    static const float us[] = {1.0e-6f, 0.3f, 1.0f, 50.0f};
    const size_t a = (size_t)(n / 100);
    const size_t b = (size_t)((n / 20) % 5);
    const size_t c = (size_t)((n / 4) % 5);
    const size_t d = (size_t)(n % 4);
    dock_input_t in;
    in.x_m = xs[a];
    in.y_m = ys[b];
    in.heading_rad = (float)n * 0.37f;
    in.vel_x_mps = cs[c];
    in.vel_y_mps = -cs[c];
    in.yaw_rate_radps = 0.1f;
    in.current_x_mps = cs[(c + d) % 5u];
    in.current_y_mps = cs[c];
    in.dock_speed_mps = us[d];
    return in;
}

/** One row of a table test: what it checks, which change to apply (the suite's own switch) and
 *  the status expected. */
typedef struct {
    const char *what;
    int field;
    dock_status_t expect;
} core_case_t;

/** 1 when every float of the output is finite and the heading is in [-pi, pi). */
static inline int core_output_ok(const dock_output_t *out)
{
    return isfinite(out->heading_ref_rad) && isfinite(out->surge_ref_mps) &&
           (out->heading_ref_rad >= -3.14159274f) && (out->heading_ref_rad < 3.14159274f);
}

/** Bitwise equality of two outputs' fields. */
static inline int core_output_same(const dock_output_t *a, const dock_output_t *b)
{
    return (memcmp(&a->heading_ref_rad, &b->heading_ref_rad, sizeof(float)) == 0) &&
           (memcmp(&a->surge_ref_mps, &b->surge_ref_mps, sizeof(float)) == 0) &&
           (a->mode == b->mode) && (a->flags == b->flags);
}

static inline int core_float_same(float a, float b)
{
    return memcmp(&a, &b, sizeof(float)) == 0;
}


/* ---- generic checks over one law's init / step (each law's suite supplies wrappers) ---------- */
#include <check.h>

/** The checks of one step of the extreme-input sequence (case n): the output is finite, the heading
 * is in [-pi, pi) and 0 <= surge <= surge_max_mps. */
static inline void core_check_extreme_output(const dock_output_t *out, float surge_max_mps, int n)
{
    ck_assert_msg(isfinite(out->heading_ref_rad) && isfinite(out->surge_ref_mps), "case %d", n);
    ck_assert_msg(out->heading_ref_rad >= -3.1415927f && out->heading_ref_rad < 3.1415927f, "case %d", n);
    ck_assert_msg(out->surge_ref_mps >= 0.0f && out->surge_ref_mps <= surge_max_mps, "case %d", n);
}

/** The output and state after a step rejected (case what) once the law had a valid output: the
 *  safe output holding held_heading_rad (within tol) and mode, surge DOCK_SAFE_SURGE_MPS, flags
 *  DOCK_FLAG_INPUT_INVALID only, and the state's bytes as they were before the step. */
static inline void core_check_held_output(const dock_output_t *out, float held_heading_rad,
                                          float tol, int32_t mode, const void *before,
                                          const void *after, size_t state_size, const char *what)
{
    ck_assert_float_eq_tol(out->heading_ref_rad, held_heading_rad, tol);
    ck_assert_float_eq(out->surge_ref_mps, DOCK_SAFE_SURGE_MPS);
    ck_assert_int_eq(out->mode, mode);
    ck_assert_uint_eq(out->flags, DOCK_FLAG_INPUT_INVALID);
    ck_assert_msg(memcmp(before, after, state_size) == 0, "%s: state changed", what);
}

typedef union {
    unsigned char bytes[512];
    double align_d;
    uint64_t align_u;
} core_state_buf_t;

typedef struct {
    const char *name;
    size_t state_size;
    const void *params;
    dock_status_t (*init)(void *state, const void *params);
    dock_status_t (*step)(void *state, const void *params, const dock_input_t *in,
                          dock_output_t *out);
    /** 1 when the two states hold the same values (field by field, padding ignored) */
    int (*state_same)(const void *a, const void *b);
} core_law_t;

static inline void core_law_fresh(const core_law_t *law, core_state_buf_t *buf)
{
    ck_assert(law->state_size <= sizeof buf->bytes);
    memset(buf, 0, sizeof *buf);
    ck_assert_int_eq(law->init(buf->bytes, law->params), DOCK_OK);
}

/**
 * Parameters `params` that validate to `expect` (case what): init on a zeroed state returns
 * `expect`. When that is an error, step refuses the state init left (DOCK_E_STATE), and a state
 * initialised with the law's own params refuses `params` at step time with status `expect` and
 * the safe output's DOCK_FLAG_INPUT_INVALID. The state and output are left in *st and *out for
 * the suite's own checks of its state.
 */
static inline void core_check_init_params(const core_law_t *law, const void *params,
                                          dock_status_t expect, const char *what,
                                          core_state_buf_t *st, dock_output_t *out)
{
    const dock_input_t in = core_input(-50.0f, 1.0f, 0.2f, 0.0f, 0.0f, 1.0f);
    ck_assert(law->state_size <= sizeof st->bytes);
    memset(st, 0, sizeof *st);
    ck_assert_msg(law->init(st->bytes, params) == expect, "%s: init", what);
    if (expect != DOCK_OK) {
        ck_assert_int_eq(law->step(st->bytes, params, &in, out), DOCK_E_STATE);
        ck_assert_int_eq(law->init(st->bytes, law->params), DOCK_OK);
        ck_assert_msg(law->step(st->bytes, params, &in, out) == expect, "%s: step", what);
        ck_assert_uint_eq(out->flags, DOCK_FLAG_INPUT_INVALID);
    }
}

/** One step of a flag check: the input's x, the flag bits looked at and their expected value. */
typedef struct {
    float x_m;
    uint32_t mask;   /**< bits of out.flags compared; 0xFFFFFFFFu: all of them */
    uint32_t expect; /**< expected (out.flags & mask) */
} core_flag_step_t;

/** From a fresh state, step core_input(steps[k].x_m, y_m, 0, 0, 0, 1) for k = 0 .. n-1: every
 *  step DOCK_OK and (out.flags & mask) == expect. */
static inline void core_check_flag_steps(const core_law_t *law, float y_m,
                                         const core_flag_step_t *steps, int n)
{
    core_state_buf_t st;
    int k;
    core_law_fresh(law, &st);
    for (k = 0; k < n; ++k) {
        const dock_input_t in = core_input(steps[k].x_m, y_m, 0.0f, 0.0f, 0.0f, 1.0f);
        dock_output_t out;
        ck_assert_int_eq(law->step(st.bytes, law->params, &in, &out), DOCK_OK);
        ck_assert_msg((out.flags & steps[k].mask) == steps[k].expect,
                      "%s: x %g: flags 0x%x, mask 0x%x, expected 0x%x", law->name,
                      (double)steps[k].x_m, (unsigned)out.flags, (unsigned)steps[k].mask,
                      (unsigned)steps[k].expect);
    }
}

/**
 * Safe-output path: run seq[0..n) on a reference state; run seq[0..at), then `bad` (expected
 * status `expect`), then seq[at..n) on a second state. The bad step must return `expect`, write
 * the safe output (held heading of the previous step, surge DOCK_SAFE_SURGE_MPS, mode kept, only
 * DOCK_FLAG_INPUT_INVALID) and leave the state as it was; every later output and the final state
 * must equal the reference run's bit for bit.
 */
static inline void core_check_bad_step(const core_law_t *law, const dock_input_t *seq, int n,
                                       int at, const dock_input_t *bad, dock_status_t expect,
                                       const char *what)
{
    core_state_buf_t ref;
    core_state_buf_t run;
    core_state_buf_t before;
    dock_output_t out_ref[16];
    dock_output_t out;
    int k;
    ck_assert(n <= 16 && at >= 1 && at <= n);
    core_law_fresh(law, &ref);
    for (k = 0; k < n; ++k) {
        ck_assert_int_eq(law->step(ref.bytes, law->params, &seq[k], &out_ref[k]), DOCK_OK);
    }
    core_law_fresh(law, &run);
    for (k = 0; k < at; ++k) {
        ck_assert_int_eq(law->step(run.bytes, law->params, &seq[k], &out), DOCK_OK);
    }
    memcpy(&before, &run, sizeof before);
    memset(&out, 0x5A, sizeof out);
    ck_assert_msg(law->step(run.bytes, law->params, bad, &out) == expect, "%s %s: status",
                  law->name, what);
    ck_assert_msg(law->state_same(before.bytes, run.bytes), "%s %s: state touched", law->name,
                  what);
    ck_assert_msg(core_float_same(out.heading_ref_rad, out_ref[at - 1].heading_ref_rad),
                  "%s %s: safe heading %g, held %g", law->name, what, (double)out.heading_ref_rad,
                  (double)out_ref[at - 1].heading_ref_rad);
    ck_assert_msg(out.surge_ref_mps == 0.0f, "%s %s: safe surge", law->name, what);
    ck_assert_msg(out.mode == out_ref[at - 1].mode, "%s %s: mode", law->name, what);
    ck_assert_msg(out.flags == DOCK_FLAG_INPUT_INVALID, "%s %s: flags 0x%x", law->name, what,
                  (unsigned)out.flags);
    for (k = at; k < n; ++k) {
        ck_assert_int_eq(law->step(run.bytes, law->params, &seq[k], &out), DOCK_OK);
        ck_assert_msg(core_output_same(&out, &out_ref[k]), "%s %s: output %d differs", law->name,
                      what, k);
    }
    ck_assert_msg(law->state_same(ref.bytes, run.bytes), "%s %s: final state differs", law->name,
                  what);
}

/** NaN, +Inf, -Inf in field `field`, and its out-of-range value, each injected at `at`. */
static inline void core_check_bad_field(const core_law_t *law, const dock_input_t *seq, int n,
                                        int at, int field)
{
    const float bad[3] = {NAN, INFINITY, -INFINITY};
    char what[64];
    int k;
    for (k = 0; k < 3; ++k) {
        dock_input_t in = seq[at];
        *core_input_field(&in, field) = bad[k];
        (void)snprintf(what, sizeof what, "%s = %g", CORE_INPUT_FIELDS[field].name,
                       (double)bad[k]);
        core_check_bad_step(law, seq, n, at, &in, DOCK_E_INPUT_NONFINITE, what);
    }
    if (!isnan(CORE_INPUT_FIELDS[field].out_of_range)) {
        dock_input_t in = seq[at];
        *core_input_field(&in, field) = CORE_INPUT_FIELDS[field].out_of_range;
        (void)snprintf(what, sizeof what, "%s out of range", CORE_INPUT_FIELDS[field].name);
        core_check_bad_step(law, seq, n, at, &in, DOCK_E_INPUT_RANGE, what);
    }
}

/** Bad input before any valid step: safe heading = measured heading, mode UNINIT. */
static inline void core_check_bad_first_step(const core_law_t *law)
{
    core_state_buf_t st;
    core_state_buf_t before;
    dock_input_t in = core_input(-50.0f, 3.0f, 0.4f, 0.0f, 0.0f, 1.0f);
    dock_output_t out;
    in.y_m = NAN;
    core_law_fresh(law, &st);
    memcpy(&before, &st, sizeof before);
    ck_assert_int_eq(law->step(st.bytes, law->params, &in, &out), DOCK_E_INPUT_NONFINITE);
    ck_assert_float_eq(out.heading_ref_rad, 0.4f);
    ck_assert_float_eq(out.surge_ref_mps, 0.0f);
    ck_assert_int_eq(out.mode, DOCK_MODE_UNINIT);
    ck_assert_uint_eq(out.flags, DOCK_FLAG_INPUT_INVALID);
    ck_assert(law->state_same(before.bytes, st.bytes));
    /* heading itself not finite either: 0 */
    in.heading_rad = NAN;
    ck_assert_int_eq(law->step(st.bytes, law->params, &in, &out), DOCK_E_INPUT_NONFINITE);
    ck_assert_float_eq(out.heading_ref_rad, 0.0f);
}

/** A state never initialised (zeroes, or 0xA5 garbage): DOCK_E_STATE with the safe output. */
static inline void core_check_uninitialised(const core_law_t *law)
{
    const unsigned char fill[2] = {0x00u, 0xA5u};
    int k;
    for (k = 0; k < 2; ++k) {
        core_state_buf_t st;
        dock_input_t in = core_input(-50.0f, 3.0f, 0.4f, 0.0f, 0.0f, 1.0f);
        dock_output_t out;
        memset(&st, fill[k], sizeof st);
        ck_assert_int_eq(law->step(st.bytes, law->params, &in, &out), DOCK_E_STATE);
        ck_assert_float_eq(out.heading_ref_rad, 0.4f);
        ck_assert_float_eq(out.surge_ref_mps, 0.0f);
        ck_assert_int_eq(out.mode, DOCK_MODE_UNINIT);
        ck_assert_uint_eq(out.flags, DOCK_FLAG_INPUT_INVALID);
    }
}

/** NULL arguments of step: DOCK_E_NULL, safe output written whenever output is not NULL. */
static inline void core_check_step_nulls(const core_law_t *law)
{
    core_state_buf_t st;
    core_state_buf_t before;
    dock_input_t in = core_input(-50.0f, 3.0f, 0.4f, 0.0f, 0.0f, 1.0f);
    dock_output_t out;
    core_law_fresh(law, &st);
    memcpy(&before, &st, sizeof before);
    ck_assert_int_eq(law->step(NULL, law->params, &in, &out), DOCK_E_NULL);
    ck_assert_float_eq(out.heading_ref_rad, 0.4f);
    ck_assert_uint_eq(out.flags, DOCK_FLAG_INPUT_INVALID);
    ck_assert_int_eq(law->step(st.bytes, NULL, &in, &out), DOCK_E_NULL);
    ck_assert_float_eq(out.surge_ref_mps, 0.0f);
    ck_assert_int_eq(law->step(st.bytes, law->params, NULL, &out), DOCK_E_NULL);
    ck_assert_float_eq(out.heading_ref_rad, 0.0f);
    ck_assert_int_eq(law->step(st.bytes, law->params, &in, NULL), DOCK_E_NULL);
    ck_assert(law->state_same(before.bytes, st.bytes));
    ck_assert_int_eq(law->init(NULL, law->params), DOCK_E_NULL);
    ck_assert_int_eq(law->init(st.bytes, NULL), DOCK_E_NULL);
}

/** Extreme but valid inputs: every step OK, output finite and wrapped, surge = u_dock. */
static inline void core_check_extremes(const core_law_t *law)
{
    const float xs[5] = {-1.0e5f, -300.0f, -0.7f, 0.0f, 1.0e5f};
    const float ys[5] = {-1.0e5f, -10.0f, 0.0f, 1.0e-30f, 1.0e5f};
    const float cs[5] = {-50.0f, -0.4f, 0.0f, 0.3f, 50.0f};
    const float us[3] = {1.0e-6f, 0.3f, 50.0f};
    const float hs[4] = {0.0f, 3.14159274f, -1.0e30f, 2.5f};
    core_state_buf_t st;
    int a, b, c, d, e;
    core_law_fresh(law, &st);
    for (a = 0; a < 5; ++a) {
        for (b = 0; b < 5; ++b) {
            for (c = 0; c < 5; ++c) {
                for (d = 0; d < 3; ++d) {
                    for (e = 0; e < 4; ++e) {
                        dock_input_t in = core_input(xs[a], ys[b], hs[e], cs[c], cs[4 - c], us[d]);
                        dock_output_t out;
                        in.vel_x_mps = 0.0f;
                        in.vel_y_mps = 0.0f;
                        ck_assert_int_eq(law->step(st.bytes, law->params, &in, &out), DOCK_OK);
                        ck_assert_msg(core_output_ok(&out), "%s: x %g y %g c %g u %g h %g -> %g",
                                      law->name, (double)xs[a], (double)ys[b], (double)cs[c],
                                      (double)us[d], (double)hs[e], (double)out.heading_ref_rad);
                        ck_assert(out.surge_ref_mps == us[d]);
                    }
                }
            }
        }
    }
}

#endif /* LIBDOCK_TESTS_CORE_TEST_UTIL_H */
