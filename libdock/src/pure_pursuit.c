/**
 * @file pure_pursuit.c
 * @brief Pure-pursuit docking guidance (survey eqs. 1-3).
 */
#include "libdock/pure_pursuit.h"

#include <math.h>
#include <stddef.h>

#include "libdock/dock_angle.h"
#include "libdock/dock_common.h"
#include "dock_law_common.h"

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
    dock_status_t status = (state == NULL) ? DOCK_E_NULL : dock_pure_pursuit_validate(params);
    if (status == DOCK_OK) {
        status = dock_pure_pursuit_reset(state);
    } else if (state != NULL) {
        state->init_marker = 0u; /* an init that failed leaves an unusable state */
    }
    return status;
}

/* 1 when the state is initialised and in one of this law's modes (0 for NULL). */
static uint8_t pp_state_ok(const dock_pure_pursuit_state_t *state)
{
    return ((state != NULL) && (state->init_marker == DOCK_PURE_PURSUIT_INIT_MARKER) &&
            ((state->mode == (int32_t)DOCK_MODE_UNINIT) ||
             (state->mode == (int32_t)DOCK_MODE_PURSUIT)))
               ? 1u
               : 0u;
}

dock_status_t dock_pure_pursuit_step(dock_pure_pursuit_state_t *state,
                                     const dock_pure_pursuit_params_t *params,
                                     const dock_input_t *input, dock_output_t *output)
{
    const uint8_t args_ok =
        ((state != NULL) && (params != NULL) && (input != NULL) && (output != NULL)) ? 1u : 0u;
    const uint8_t state_ok = pp_state_ok(state);
    dock_status_t status =
        dock_law_step_check(args_ok, state_ok, dock_pure_pursuit_validate(params), input);
    if (status != DOCK_OK) {
        /* The last output is held only when every argument is given and the state is trusted. */
        (void)dock_law_reject(DOCK_LAW_HOLD_IF((args_ok != 0u) && (state_ok != 0u), state), input,
                              output, status);
    } else {
        float psi_d = 0.0f;
        /* eqs. 1-3: P_p = (x_B + dx, 0); psi_d = atan2(0 - y_B, dx) in (-pi/2, pi/2). */
        (void)dock_angle_wrap(atan2f(-input->y_m, params->lookahead_m), &psi_d);
        status = dock_law_output(state->mode, (int32_t)DOCK_MODE_PURSUIT, psi_d,
                                 input->dock_speed_mps, 0u, input, output);
        state->mode = (int32_t)DOCK_MODE_PURSUIT;
        state->last_heading_ref_rad = psi_d;
        state->has_output = 1u;
    }
    return status;
}
