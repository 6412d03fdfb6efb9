/**
 * @file dock_law_core.h
 * @brief Internal to libdock (not installed, not part of the API): what every guidance law shares,
 *        so that a law's file holds its parameter rows, its state check and its equations.
 *
 *  - the rows: a law's X-macro list of parameters gives its dock_param_desc_t table and its
 *    step-time check (DOCK_PARAM_TABLE, DOCK_PARAM_ROWS_OK); each law exports the table as
 *    dock_<law>_param_rows and its check (rows, then its cross-parameter rule) as
 *    dock_<law>_check;
 *  - the step: dock_law_step_begin() (NULL pointers, the law's state check, its params check,
 *    dock_input_check; safe output on a failure), the law's phases writing a dock_law_work_t, and
 *    dock_law_step_end() (finite output or safe output, the flags every law sets, the output and
 *    the state's core);
 *  - the |current| >= u_dock flag; the one clamp is dock_clamp.h.
 * init / reset / default_params / validate are the same for every law: dock_law_core.c.
 */
#ifndef LIBDOCK_SRC_DOCK_LAW_CORE_H
#define LIBDOCK_SRC_DOCK_LAW_CORE_H

#include <math.h>
#include <stdbool.h>
#include <stddef.h>

#include "dock_clamp.h"
#include "libdock/dock_common.h"
#include "libdock/dock_law.h"
#include "libdock/dock_params.h"
#include "libdock/dock_pid.h"
#include "libdock/dock_types.h"

/* ---- parameter rows ------------------------------------------------------------------------ */

#ifndef DOCK_PARAM_NAMES
#define DOCK_PARAM_NAMES 1 /* names and units compiled in unless the build says otherwise */
#endif
#if DOCK_PARAM_NAMES
#define DOCK_PARAM_TEXT(text) (text)
#else
#define DOCK_PARAM_TEXT(text) NULL
#endif

/*
 * A law lists its parameters once, as an X-macro ROWS(REAL, CHOICE) of rows
 *   REAL(field, unit, min, max, default)    a float field, inclusive range [min, max]
 *   CHOICE(field, names, n, default)        an int32_t field, one of 0..n-1; names: a
 *                                           const char *const[n] (defined under DOCK_PARAM_NAMES)
 * starting with DOCK_PARAM_DT_ROW(REAL), and defines DOCK_PARAM_STRUCT as its params type. From
 * that one list come its const table (DOCK_PARAM_TABLE: defaults, get / set / find, the first
 * offending row) and the check its step makes every step (DOCK_PARAM_ROWS_OK: one comparison
 * pair per row against constants; only when it fails does the table name the row and the status).
 */

/** The dt_s row every law has first: guidance step [s] in (0, DOCK_MAX_DT_S], default 0.1 s. */
#define DOCK_PARAM_DT_ROW(REAL) REAL(dt_s, "s", DOCK_PARAM_MIN_POSITIVE, DOCK_MAX_DT_S, DOCK_DEFAULT_DT_S)

#define DOCK_PARAM_DESC_REAL_(field, unit, lo, hi, def)                                                                \
    {DOCK_PARAM_TEXT(#field),                                                                                          \
     DOCK_PARAM_TEXT(unit),                                                                                            \
     (uint16_t)offsetof(DOCK_PARAM_STRUCT, field),                                                                     \
     (uint8_t)DOCK_PARAM_REAL,                                                                                         \
     (lo),                                                                                                             \
     (hi),                                                                                                             \
     (def),                                                                                                            \
     NULL},
#define DOCK_PARAM_DESC_CHOICE_(field, names, n, def)                                                                  \
    {DOCK_PARAM_TEXT(#field),                                                                                          \
     DOCK_PARAM_TEXT("1"),                                                                                             \
     (uint16_t)offsetof(DOCK_PARAM_STRUCT, field),                                                                     \
     (uint8_t)DOCK_PARAM_CHOICE,                                                                                       \
     0.0f,                                                                                                             \
     ((float)(n)-1.0f),                                                                                                \
     (float)(def),                                                                                                     \
     DOCK_PARAM_TEXT(names)},

/** The initializer of the law's dock_param_desc_t table. */
#define DOCK_PARAM_TABLE(ROWS)                                                                                         \
    {                                                                                                                  \
        ROWS(DOCK_PARAM_DESC_REAL_, DOCK_PARAM_DESC_CHOICE_)                                                           \
    }

#define DOCK_PARAM_OK_REAL_(field, unit, lo, hi, def) (params->field >= (lo)) && (params->field <= (hi)) &&
#define DOCK_PARAM_OK_CHOICE_(field, names, n, def)   (params->field >= 0) && (params->field < (n)) &&

/** true when params (the name of the check's argument) is not NULL and every row is in range
 *  (NaN and +-Inf are not: the bounds are finite). */
#define DOCK_PARAM_ROWS_OK(ROWS) ((params != NULL) && ROWS(DOCK_PARAM_OK_REAL_, DOCK_PARAM_OK_CHOICE_) true)

/** Number of rows of a table defined in the same file. */
#define DOCK_PARAM_ROW_COUNT(rows) ((uint32_t)(sizeof(rows) / sizeof((rows)[0])))

/** Defines the law's table k_<prefix>_rows from its rows and exports it as dock_<prefix>_param_rows. */
#define DOCK_PARAM_LAW_TABLE(prefix, ROWS)                                                                             \
    static const dock_param_desc_t k_##prefix##_rows[] = DOCK_PARAM_TABLE(ROWS);                                       \
    const dock_param_rows_t dock_##prefix##_param_rows = {k_##prefix##_rows, DOCK_PARAM_ROW_COUNT(k_##prefix##_rows)}

/** The row verdict of the law's check on params (its argument): DOCK_PARAM_ROWS_OK, else its table. */
#define DOCK_PARAM_LAW_ROWS_STATUS(prefix, ROWS, bad_index)                                                            \
    dock_param_rows_status(DOCK_PARAM_ROWS_OK(ROWS), dock_##prefix##_param_rows.rows,                                  \
                           dock_##prefix##_param_rows.count, params, (bad_index))

/**
 * The row verdict of a law's check: DOCK_OK (*bad_index = -1) when rows_ok (DOCK_PARAM_ROWS_OK),
 * else the table's answer (dock_param_table_check: DOCK_E_NULL, or the status and first offending
 * row).
 */
static inline dock_status_t dock_param_rows_status(bool rows_ok, const dock_param_desc_t *rows, uint32_t count,
                                                   const void *params, int32_t *bad_index)
{
    dock_status_t status = DOCK_OK;
    if (rows_ok) {
        if (bad_index != NULL) {
            *bad_index = -1;
        }
    } else {
        status = dock_param_table_check(rows, count, params, bad_index);
    }
    return status;
}

/** A law's table as the rest of the library sees it. */
typedef struct {
    const dock_param_desc_t *rows;
    uint32_t count;
} dock_param_rows_t;

/* What each law's file exports to the library (generated from DOCK_LAWS). */
#define DOCK_LAW_INTERNAL_DECL_(id, tag, prefix, name)                                                                 \
    extern const dock_param_rows_t dock_##prefix##_param_rows;                                                         \
    dock_status_t dock_##prefix##_check(const dock_##prefix##_params_t *params, int32_t *bad_index);
DOCK_LAWS(DOCK_LAW_INTERNAL_DECL_)

/** 1 when method is one of the ids of DOCK_LAWS. */
static inline uint8_t dock_method_known(dock_method_t method)
{
    return (((int32_t)method >= DOCK_METHOD_FIRST) && ((int32_t)method <= DOCK_METHOD_LAST)) ? 1u : 0u;
}

/** 1 when the two NUL-terminated strings are equal (no libc string function in libdock). */
static inline uint8_t dock_text_equal(const char *a, const char *b)
{
    uint32_t i = 0u;
    while ((a[i] != '\0') && (a[i] == b[i])) {
        i++;
    }
    return (a[i] == b[i]) ? 1u : 0u;
}

/* ---- the step ------------------------------------------------------------------------------ */

/** The core of a law state, or NULL for a NULL state (never dereferences a NULL state). */
#define DOCK_LAW_CORE_OF(state) (((state) != NULL) ? &(state)->core : NULL)

/** The PID of the cross-track laws from their params (the same six fields in each). */
#define DOCK_LAW_PID_OF(p)                                                                                             \
    dock_law_pid_params((p)->kp_rad_per_m, (p)->ki_rad_per_m_s, (p)->kd_rad_s_per_m, (p)->integral_limit_rad,          \
                        (p)->heading_limit_rad, (p)->derivative_filter_tau_s)

static inline dock_pid_params_t dock_law_pid_params(float kp, float ki, float kd, float integral_limit,
                                                    float output_limit, float d_filter_tau_s)
{
    dock_pid_params_t pid;
    pid.kp = kp;
    pid.ki = ki;
    pid.kd = kd;
    pid.integral_limit = integral_limit;
    pid.output_limit = output_limit;
    pid.d_filter_tau_s = d_filter_tau_s;
    return pid;
}

/** The names of dock_pid_derivative_source_t for the laws' derivative_source row (dock_law_core.c). */
extern const char *const dock_law_derivative_source_names[2];

/**
 * The two rows every law with the cross-track PID lists after its own (cross-track, touchdown,
 * sideslip; docs/parameters.md): where the D term's derivative comes from, and its filter.
 *   derivative_source: error_difference (default: the survey's "PID control law, acting over e",
 *   the backward difference of e over the guidance step) or measured_rate (de/dt = v_y over
 *   ground, dock_input_t.vel_y_mps: our option);
 *   derivative_filter_tau_s: first-order filter of the derivative [s], 0 (default) = none.
 */
#define DOCK_PARAM_PID_DERIVATIVE_ROWS(REAL, CHOICE)                                                                   \
    CHOICE(derivative_source, dock_law_derivative_source_names, 2, DOCK_PID_D_ERROR_DIFFERENCE)                        \
    REAL(derivative_filter_tau_s, "s", 0.0f, DOCK_PID_MAX_D_FILTER_TAU_S, 0.0f)

/**
 * One step of a cross-track law's PID on the error e, its derivative from the law's
 * derivative_source: the backward difference of e (dock_pid_step) or the measured rate
 * e_rate (dock_pid_step_rate).
 */
static inline dock_status_t dock_law_pid_step(dock_pid_state_t *state, const dock_pid_params_t *pid,
                                              int32_t derivative_source, float e, float e_rate, float dt_s, float *u,
                                              uint32_t *flags)
{
    dock_status_t status;
    if (derivative_source == (int32_t)DOCK_PID_D_MEASURED_RATE) {
        status = dock_pid_step_rate(state, pid, e, e_rate, dt_s, u, flags);
    } else {
        status = dock_pid_step(state, pid, e, dt_s, u, flags);
    }
    return status;
}

/**
 * 1 when core carries marker and its mode is DOCK_MODE_UNINIT or in [first_mode, last_mode]
 * (the law's own modes); 0 for NULL.
 */
static inline uint8_t dock_law_core_ok(const dock_law_core_t *core, uint32_t marker, int32_t first_mode,
                                       int32_t last_mode)
{
    return ((core != NULL) && (core->init_marker == marker) &&
            ((core->mode == (int32_t)DOCK_MODE_UNINIT) || ((core->mode >= first_mode) && (core->mode <= last_mode))))
               ? 1u
               : 0u;
}

/**
 * Writes the safe output of a rejected step (dock_common.h) when output is not NULL: holding the
 * last heading and mode of held, or, with held NULL (no trusted state), the measured heading and
 * mode DOCK_MODE_UNINIT.
 * @return why (the caller's error status)
 */
static inline dock_status_t dock_law_step_reject(const dock_law_core_t *held, const dock_input_t *input,
                                                 dock_output_t *output, dock_status_t why)
{
    if (output != NULL) {
        if (held != NULL) {
            (void)dock_safe_output(held->last_heading_ref_rad, held->has_output, input, held->mode, output);
        } else {
            (void)dock_safe_output(0.0f, 0u, input, (int32_t)DOCK_MODE_UNINIT, output);
        }
    }
    return why;
}

/**
 * The checks a law's step makes before its equations, in this order; the first that fails
 * decides the status and writes the safe output:
 *   1. core, params, input or output NULL: DOCK_E_NULL;
 *   2. state_ok == 0 (the law's check of its state: marker, mode, finite fields): DOCK_E_STATE;
 *   3. params_status (the law's check of its params, every step) when not DOCK_OK;
 *   4. dock_input_check(input) when not DOCK_OK.
 * A trusted state (state_ok) holds its last output, also when another argument is NULL.
 * @return DOCK_OK when the law may run its equations.
 */
static inline dock_status_t dock_law_step_begin(const dock_law_core_t *core, uint8_t state_ok, const void *params,
                                                dock_status_t params_status, const dock_input_t *input,
                                                dock_output_t *output)
{
    dock_status_t status = DOCK_OK;
    if ((core == NULL) || (params == NULL) || (input == NULL) || (output == NULL)) {
        status = DOCK_E_NULL;
    } else if (state_ok == 0u) {
        status = DOCK_E_STATE;
    } else if (params_status != DOCK_OK) {
        status = params_status;
    } else {
        status = dock_input_check(input);
    }
    if (status != DOCK_OK) {
        (void)dock_law_step_reject((state_ok != 0u) ? core : NULL, input, output, status);
    }
    return status;
}

/** What a law's phases compute in one step. */
typedef struct {
    float heading_ref_rad; /**< heading reference [rad] */
    float surge_ref_mps;   /**< surge reference [m/s] */
    uint32_t flags;        /**< DOCK_FLAG_* of the law (the common ones are added at the end) */
    dock_status_t status;  /**< DOCK_OK, or the error of a helper the law called */
} dock_law_work_t;

/** A step's work before the phases: heading 0, surge u_dock, no flags, DOCK_OK. */
static inline dock_law_work_t dock_law_work_start(const dock_input_t *input)
{
    dock_law_work_t w;
    w.heading_ref_rad = 0.0f;
    w.surge_ref_mps = input->dock_speed_mps;
    w.flags = 0u;
    w.status = DOCK_OK;
    return w;
}

/** Adds DOCK_FLAG_CURRENT_EXCEEDS_SPEED to *flags when |current| >= u_dock (compared squared). */
static inline void dock_law_current_flag(const dock_input_t *input, uint32_t *flags)
{
    const float uc = input->current_x_mps;
    const float vc = input->current_y_mps;
    const float u_dock = input->dock_speed_mps;
    if (((uc * uc) + (vc * vc)) >= (u_dock * u_dock)) {
        *flags |= DOCK_FLAG_CURRENT_EXCEEDS_SPEED;
    }
}

/**
 * Ends a step whose checks passed. When w->status is an error, or the heading or surge is not
 * finite (an input range error: cannot happen with checked inputs and params, kept as a guard),
 * writes the safe output holding *core and returns the error, core untouched. Otherwise adds the
 * flags every law sets (DOCK_FLAG_MODE_CHANGED when mode differs from core->mode, the mode before
 * this step; DOCK_FLAG_PAST_STATION when input->x_m >= 0), writes the output and sets the core:
 * mode, last heading, has_output. The law stores the rest of its state.
 * @return DOCK_OK; or the error.
 */
static inline dock_status_t dock_law_step_end(dock_law_core_t *core, int32_t mode, const dock_law_work_t *w,
                                              const dock_input_t *input, dock_output_t *output)
{
    dock_status_t status = w->status;
    if ((status == DOCK_OK) && (!isfinite(w->heading_ref_rad) || !isfinite(w->surge_ref_mps))) {
        status = DOCK_E_INPUT_RANGE;
    }
    if (status != DOCK_OK) {
        (void)dock_law_step_reject(core, input, output, status);
    } else {
        uint32_t flags = w->flags;
        if (mode != core->mode) {
            flags |= DOCK_FLAG_MODE_CHANGED;
        }
        if (input->x_m >= 0.0f) {
            flags |= DOCK_FLAG_PAST_STATION;
        }
        output->heading_ref_rad = w->heading_ref_rad;
        output->surge_ref_mps = w->surge_ref_mps;
        output->mode = mode;
        output->flags = flags;
        core->mode = mode;
        core->last_heading_ref_rad = w->heading_ref_rad;
        core->has_output = 1u;
    }
    return status;
}

#endif /* LIBDOCK_SRC_DOCK_LAW_CORE_H */
