/**
 * @file pure_pursuit.c
 * @brief Pure-pursuit docking guidance (survey eqs. 1-3).
 */
#include "libdock/pure_pursuit.h"

#include <math.h>
#include <stddef.h>

#include "libdock/dock_angle.h"
#include "libdock/dock_common.h"

dock_status_t dock_pure_pursuit_default_params(dock_pure_pursuit_params_t *params)
{
    dock_status_t status = DOCK_OK;
    if (params == NULL) {
        status = DOCK_E_NULL;
    } else {
        params->dt_s = DOCK_PURE_PURSUIT_DEFAULT_DT_S;
        params->lookahead_m = DOCK_PURE_PURSUIT_DEFAULT_LOOKAHEAD_M;
    }
    return status;
}

dock_status_t dock_pure_pursuit_validate(const dock_pure_pursuit_params_t *params)
{
    dock_status_t status = DOCK_OK;
    if (params == NULL) {
        status = DOCK_E_NULL;
    } else if (!isfinite(params->dt_s) || !isfinite(params->lookahead_m)) {
        status = DOCK_E_PARAM_NONFINITE;
    } else if ((params->lookahead_m <= 0.0f) || (params->lookahead_m > DOCK_MAX_ABS_POSITION_M)) {
        status = DOCK_E_PARAM_RANGE;
    } else {
        status = dock_dt_check(params->dt_s);
    }
    return status;
}

dock_status_t dock_pure_pursuit_reset(dock_pure_pursuit_state_t *state)
{
    dock_status_t status = DOCK_OK;
    if (state == NULL) {
        status = DOCK_E_NULL;
    } else {
        state->init_marker = DOCK_PURE_PURSUIT_INIT_MARKER;
        state->mode = (int32_t)DOCK_MODE_UNINIT;
        state->last_heading_ref_rad = 0.0f;
        state->has_output = 0u;
    }
    return status;
}

dock_status_t dock_pure_pursuit_init(dock_pure_pursuit_state_t *state,
                                     const dock_pure_pursuit_params_t *params)
{
    dock_status_t status = DOCK_OK;
    if (state == NULL) {
        status = DOCK_E_NULL;
    } else {
        status = dock_pure_pursuit_validate(params);
        if (status == DOCK_OK) {
            status = dock_pure_pursuit_reset(state);
        } else {
            state->init_marker = 0u;
        }
    }
    return status;
}

static uint8_t pp_state_ok(const dock_pure_pursuit_state_t *state)
{
    return ((state->init_marker == DOCK_PURE_PURSUIT_INIT_MARKER) &&
            ((state->mode == (int32_t)DOCK_MODE_UNINIT) ||
             (state->mode == (int32_t)DOCK_MODE_PURSUIT)))
               ? 1u
               : 0u;
}

dock_status_t dock_pure_pursuit_step(dock_pure_pursuit_state_t *state,
                                     const dock_pure_pursuit_params_t *params,
                                     const dock_input_t *input, dock_output_t *output)
{
    dock_status_t status = DOCK_OK;
    if (output == NULL) {
        status = DOCK_E_NULL;
    } else if ((state == NULL) || (params == NULL) || (input == NULL)) {
        (void)dock_safe_output(0.0f, 0u, input, (int32_t)DOCK_MODE_UNINIT, output);
        status = DOCK_E_NULL;
    } else if (pp_state_ok(state) == 0u) {
        (void)dock_safe_output(0.0f, 0u, input, (int32_t)DOCK_MODE_UNINIT, output);
        status = DOCK_E_STATE;
    } else {
        status = dock_pure_pursuit_validate(params);
        if (status == DOCK_OK) {
            status = dock_input_check(input);
        }
        if (status != DOCK_OK) {
            (void)dock_safe_output(state->last_heading_ref_rad, state->has_output, input,
                                   state->mode, output);
        } else {
            uint32_t flags = 0u;
            float psi_d = 0.0f;
            /* eqs. 1-3: P_p = (x_B + dx, 0); psi_d = atan2(0 - y_B, dx) in (-pi/2, pi/2). */
            (void)dock_angle_wrap(atan2f(-input->y_m, params->lookahead_m), &psi_d);
            if (state->mode != (int32_t)DOCK_MODE_PURSUIT) {
                flags |= DOCK_FLAG_MODE_CHANGED;
            }
            if (input->x_m >= 0.0f) {
                flags |= DOCK_FLAG_PAST_STATION;
            }
            state->mode = (int32_t)DOCK_MODE_PURSUIT;
            state->last_heading_ref_rad = psi_d;
            state->has_output = 1u;
            output->heading_ref_rad = psi_d;
            output->surge_ref_mps = input->dock_speed_mps;
            output->mode = state->mode;
            output->flags = flags;
        }
    }
    return status;
}
