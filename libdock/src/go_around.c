/**
 * @file go_around.c
 * @brief Go-around supervisor around any law of the dispatcher (go_around.h, docs/go-around.md).
 */
#include "libdock/go_around.h"

#include <math.h>
#include <stddef.h>
#include <string.h>

#include "dock_law_core.h"
#include "go_around_phases.h"
#include "libdock/dock_angle.h"
#include "libdock/dock_common.h"

/* Parameter rows (docs/parameters.md): REAL(field, unit, min, max, default), ranges inclusive. */
#define GA_ROWS(REAL, CHOICE)                                                                                          \
    DOCK_PARAM_DT_ROW(REAL)                                                                                            \
    REAL(gate_margin_m, "m", 0.0f, DOCK_MAX_ABS_POSITION_M, 1.5f)                                                      \
    REAL(stop_decel_mps2, "m/s^2", 1.0e-3f, 100.0f, 0.15f)                                                             \
    REAL(mouth_x_m, "m", -DOCK_MAX_ABS_POSITION_M, 0.0f, -0.70f)                                                       \
    REAL(nose_offset_m, "m", 0.0f, 10.0f, 0.80f)                                                                       \
    REAL(accept_g_min, "1", -100.0f, 1.0f, 0.0f)                                                                       \
    REAL(max_attempts, "1", 1.0f, (float)DOCK_GO_AROUND_MAX_ATTEMPTS, 3.0f)                                            \
    REAL(standoff_m, "m", DOCK_PARAM_MIN_POSITIVE, DOCK_MAX_ABS_POSITION_M, 30.0f)                                     \
    REAL(stop_speed_mps, "m/s", DOCK_PARAM_MIN_POSITIVE, DOCK_MAX_ABS_SPEED_MPS, 0.05f)                                \
    REAL(turn_rate_radps, "rad/s", 1.0e-3f, DOCK_MAX_ABS_YAW_RATE_RADPS, 0.2f)                                         \
    REAL(out_lookahead_m, "m", DOCK_ILOS_MIN_LOOKAHEAD_M, DOCK_ILOS_MAX_LOOKAHEAD_M, 5.5f)                             \
    REAL(out_sigma, "1", 0.0f, DOCK_ILOS_MAX_SIGMA, 0.5f)                                                              \
    REAL(out_integral_limit_m, "m", 0.0f, DOCK_MAX_ABS_POSITION_M, 25.0f)

#define DOCK_PARAM_STRUCT dock_go_around_params_t
static const dock_param_desc_t k_go_around_rows[] = DOCK_PARAM_TABLE(GA_ROWS);
#define GA_ROW_MAX_ATTEMPTS 6 /* k_go_around_rows index of max_attempts */

dock_status_t dock_go_around_param_table(const dock_param_desc_t **table, uint32_t *count)
{
    dock_status_t status = DOCK_OK;
    if ((table == NULL) || (count == NULL)) {
        status = DOCK_E_NULL;
    } else {
        *table = k_go_around_rows;
        *count = DOCK_PARAM_ROW_COUNT(k_go_around_rows);
    }
    return status;
}

dock_status_t dock_go_around_default_params(dock_go_around_params_t *params)
{
    return dock_param_table_defaults(k_go_around_rows, DOCK_PARAM_ROW_COUNT(k_go_around_rows), params);
}

/* Rules between parameters: max_attempts an integer (its row); the stand-off point farther out
 * than the gate (no single row). */
static dock_status_t ga_rule(const dock_go_around_params_t *params, int32_t *bad_index)
{
    dock_status_t status = DOCK_OK;
    if ((float)(int32_t)params->max_attempts < params->max_attempts) { /* >= 1 here: truncation is floor */
        status = DOCK_E_PARAM_RANGE;
        if (bad_index != NULL) {
            *bad_index = GA_ROW_MAX_ATTEMPTS;
        }
    } else if (!(params->standoff_m > ((params->gate_margin_m + params->nose_offset_m) - params->mouth_x_m))) {
        status = DOCK_E_PARAM_ORDER;
    } else {
        status = DOCK_OK;
    }
    return status;
}

dock_status_t dock_go_around_param_check(const dock_go_around_params_t *params, int32_t *bad_index)
{
    dock_status_t status = dock_param_rows_status(DOCK_PARAM_ROWS_OK(GA_ROWS), k_go_around_rows,
                                                  DOCK_PARAM_ROW_COUNT(k_go_around_rows), params, bad_index);
    if (status == DOCK_OK) {
        status = ga_rule(params, bad_index);
    }
    return status;
}

dock_status_t dock_go_around_validate(const dock_go_around_params_t *params)
{
    return dock_go_around_param_check(params, NULL);
}

dock_status_t dock_go_around_reset(dock_go_around_state_t *state)
{
    dock_status_t status = DOCK_E_NULL;
    if (state != NULL) {
        (void)memset(state, 0, sizeof(*state));
        state->core.init_marker = DOCK_GO_AROUND_INIT_MARKER;
        state->phase = (int32_t)DOCK_GO_AROUND_APPROACH;
        state->attempts = 1u;
        status = DOCK_OK;
    }
    return status;
}

dock_status_t dock_go_around_init(dock_go_around_state_t *state, const dock_go_around_params_t *params)
{
    dock_status_t status = DOCK_E_NULL;
    if (state != NULL) {
        status = dock_go_around_validate(params);
        if (status == DOCK_OK) {
            status = dock_go_around_reset(state);
        } else {
            state->core.init_marker = 0u;
        }
    }
    return status;
}

/* 1 when the state is initialised and consistent: marker, phase, attempts 1..9, finite fields. */
static uint8_t ga_state_ok(const dock_go_around_state_t *state)
{
    return ((state != NULL) && (state->core.init_marker == DOCK_GO_AROUND_INIT_MARKER) &&
            (state->phase >= (int32_t)DOCK_GO_AROUND_APPROACH) && (state->phase <= (int32_t)DOCK_GO_AROUND_OUTBOUND) &&
            (state->attempts >= 1u) && (state->attempts <= (uint32_t)DOCK_GO_AROUND_MAX_ATTEMPTS) &&
            isfinite(state->core.last_heading_ref_rad) && isfinite(state->hold_heading_rad) &&
            isfinite(state->predicted_g) && isfinite(state->ilos.y_int_m) &&
            ((state->turn_sign == 1) || (state->turn_sign == -1) || (state->turn_sign == 0)))
               ? 1u
               : 0u;
}

dock_status_t dock_go_around_predict(const dock_go_around_params_t *params, const dock_input_t *input,
                                     float *predicted_g)
{
    dock_status_t status = DOCK_OK;
    if ((params == NULL) || (input == NULL) || (predicted_g == NULL)) {
        status = DOCK_E_NULL;
    } else {
        status = dock_input_check(input);
        if (status == DOCK_OK) {
            *predicted_g = dock_go_around_predicted_g_(params, input);
        }
    }
    return status;
}

/* After the law's successful step: its output with the supervisor's flags (MODE_CHANGED against
 * the last output, COMMITTED), the core and the decided state. */
static void ga_after_law(dock_go_around_state_t *state, const ga_next_t *next, dock_output_t *out)
{
    uint32_t flags = out->flags & ~DOCK_FLAG_MODE_CHANGED;
    if (out->mode != state->core.mode) {
        flags |= DOCK_FLAG_MODE_CHANGED;
    }
    if (next->phase == (int32_t)DOCK_GO_AROUND_COMMITTED) {
        flags |= DOCK_FLAG_GO_AROUND_COMMITTED;
    }
    out->flags = flags;
    state->core.mode = out->mode;
    state->core.last_heading_ref_rad = out->heading_ref_rad;
    state->core.has_output = 1u;
    state->phase = next->phase;
    state->attempts = next->attempts;
    state->predicted_g = next->predicted_g;
}

/* The checks before the phases (go_around.h, dock_go_around_step), in their order. The law's own
 * step checks its params and the input when it drives: the supervisor checks the input before its
 * gate and its own phases, the law's params in its own phases and near the gate (where it may stop
 * the law), and for a bad input the law's params first (the order of the law's own checks). */
static dock_status_t ga_checks(const dock_go_around_state_t *state, const dock_go_around_params_t *params,
                               const dock_law_state_t *law_state, const dock_law_params_t *law_params,
                               const dock_input_t *input, const dock_output_t *output)
{
    dock_status_t status = DOCK_OK;
    if ((state == NULL) || (params == NULL) || (law_state == NULL) || (law_params == NULL) || (input == NULL) ||
        (output == NULL)) {
        status = DOCK_E_NULL;
    } else if (ga_state_ok(state) == 0u) {
        status = DOCK_E_STATE;
    } else {
        status = dock_go_around_validate(params);
        if (status == DOCK_OK) {
            if (dock_method_known(law_params->method) == 0u) {
                status = DOCK_E_UNKNOWN_METHOD;
            } else if (law_state->method != law_params->method) {
                status = DOCK_E_STATE;
            } else {
                status = DOCK_OK;
            }
        }
        if ((status == DOCK_OK) && (state->phase != (int32_t)DOCK_GO_AROUND_COMMITTED)) {
            const dock_status_t input_status = dock_input_check(input);
            if ((input_status != DOCK_OK) || (state->phase != (int32_t)DOCK_GO_AROUND_APPROACH) ||
                (dock_go_around_near_gate_(params, input) != 0u)) {
                status = dock_law_validate(law_params);
            }
            if (status == DOCK_OK) {
                status = input_status;
            }
        }
    }
    return status;
}

dock_status_t dock_go_around_step(dock_go_around_state_t *state, const dock_go_around_params_t *params,
                                  dock_law_state_t *law_state, const dock_law_params_t *law_params,
                                  const dock_input_t *input, dock_output_t *output)
{
    dock_status_t status = ga_checks(state, params, law_state, law_params, input, output);
    if (status != DOCK_OK) {
        (void)dock_law_step_reject((ga_state_ok(state) != 0u) ? &state->core : NULL, input, output, status);
    } else {
        ga_next_t next;
        status = dock_go_around_supervise_(state, params, law_state, input, output, &next);
        if (next.law_drives != 0u) {
            status = dock_law_step(law_state, law_params, input, output);
            if (status == DOCK_OK) {
                ga_after_law(state, &next, output);
            } else {
                /* the law refused the step (its state untouched): the supervisor's safe output */
                (void)dock_law_step_reject(&state->core, input, output, status);
            }
        }
    }
    return status;
}

dock_status_t dock_go_around_attempts(const dock_go_around_state_t *state, uint32_t *attempts)
{
    dock_status_t status = DOCK_OK;
    if ((state == NULL) || (attempts == NULL)) {
        status = DOCK_E_NULL;
    } else if (ga_state_ok(state) == 0u) {
        status = DOCK_E_STATE;
    } else {
        *attempts = state->attempts;
    }
    return status;
}

dock_status_t dock_go_around_phase(const dock_go_around_state_t *state, int32_t *phase)
{
    dock_status_t status = DOCK_OK;
    if ((state == NULL) || (phase == NULL)) {
        status = DOCK_E_NULL;
    } else if (ga_state_ok(state) == 0u) {
        status = DOCK_E_STATE;
    } else {
        *phase = state->phase;
    }
    return status;
}
