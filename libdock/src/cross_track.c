/**
 * @file cross_track.c
 * @brief Cross-track docking guidance (survey eq. 8) with a PID and integral anti-windup.
 */
#include "libdock/cross_track.h"

#include <math.h>
#include <stddef.h>

#include "libdock/dock_angle.h"
#include "libdock/dock_common.h"
#include "dock_law_common.h"

dock_status_t dock_cross_track_default_params(dock_cross_track_params_t *params)
{
    dock_status_t status = DOCK_OK;
    if (params == NULL) {
        status = DOCK_E_NULL;
    } else {
        params->dt_s = DOCK_CROSS_TRACK_DEFAULT_DT_S;
        params->kp_rad_per_m = DOCK_CROSS_TRACK_DEFAULT_KP_RAD_PER_M;
        params->ki_rad_per_m_s = DOCK_CROSS_TRACK_DEFAULT_KI_RAD_PER_M_S;
        params->kd_rad_s_per_m = DOCK_CROSS_TRACK_DEFAULT_KD_RAD_S_PER_M;
        params->integral_limit_rad = DOCK_CROSS_TRACK_DEFAULT_INTEGRAL_LIMIT_RAD;
        params->heading_limit_rad = DOCK_CROSS_TRACK_DEFAULT_HEADING_LIMIT_RAD;
    }
    return status;
}

static void xt_pid_params(const dock_cross_track_params_t *params, dock_pid_params_t *pid)
{
    pid->kp = params->kp_rad_per_m;
    pid->ki = params->ki_rad_per_m_s;
    pid->kd = params->kd_rad_s_per_m;
    pid->integral_limit = params->integral_limit_rad;
    pid->output_limit = params->heading_limit_rad;
}

dock_status_t dock_cross_track_validate(const dock_cross_track_params_t *params)
{
    dock_status_t status = DOCK_OK;
    if (params == NULL) {
        status = DOCK_E_NULL;
    } else if (!isfinite(params->dt_s) || !isfinite(params->heading_limit_rad)) {
        status = DOCK_E_PARAM_NONFINITE;
    } else {
        dock_pid_params_t pid;
        xt_pid_params(params, &pid);
        status = dock_pid_validate(&pid); /* gains, integral limit, heading limit > 0 */
        if ((status == DOCK_OK) &&
            (params->heading_limit_rad > DOCK_CROSS_TRACK_MAX_HEADING_LIMIT_RAD)) {
            status = DOCK_E_PARAM_RANGE;
        }
        if (status == DOCK_OK) {
            status = dock_dt_check(params->dt_s);
        }
    }
    return status;
}

dock_status_t dock_cross_track_reset(dock_cross_track_state_t *state)
{
    dock_status_t status = DOCK_OK;
    if (state == NULL) {
        status = DOCK_E_NULL;
    } else {
        state->init_marker = DOCK_CROSS_TRACK_INIT_MARKER;
        state->mode = (int32_t)DOCK_MODE_UNINIT;
        (void)dock_pid_reset(&state->pid);
        state->last_heading_ref_rad = 0.0f;
        state->has_output = 0u;
    }
    return status;
}

dock_status_t dock_cross_track_init(dock_cross_track_state_t *state,
                                    const dock_cross_track_params_t *params)
{
    dock_status_t status = (state == NULL) ? DOCK_E_NULL : dock_cross_track_validate(params);
    if (status == DOCK_OK) {
        status = dock_cross_track_reset(state);
    } else if (state != NULL) {
        state->init_marker = 0u; /* an init that failed leaves an unusable state */
    }
    return status;
}

/* 1 when the state is initialised, in one of this law's modes and its PID finite (0 for NULL). */
static uint8_t xt_state_ok(const dock_cross_track_state_t *state)
{
    return ((state != NULL) && (state->init_marker == DOCK_CROSS_TRACK_INIT_MARKER) &&
            ((state->mode == (int32_t)DOCK_MODE_UNINIT) ||
             (state->mode == (int32_t)DOCK_MODE_CROSS_TRACK)) &&
            isfinite(state->pid.integral) && isfinite(state->pid.prev_error))
               ? 1u
               : 0u;
}

dock_status_t dock_cross_track_step(dock_cross_track_state_t *state,
                                    const dock_cross_track_params_t *params,
                                    const dock_input_t *input, dock_output_t *output)
{
    const uint8_t args_ok =
        ((state != NULL) && (params != NULL) && (input != NULL) && (output != NULL)) ? 1u : 0u;
    const uint8_t state_ok = xt_state_ok(state);
    dock_status_t status =
        dock_law_step_check(args_ok, state_ok, dock_cross_track_validate(params), input);
    if (status != DOCK_OK) {
        /* The last output is held only when every argument is given and the state is trusted. */
        (void)dock_law_reject(DOCK_LAW_HOLD_IF((args_ok != 0u) && (state_ok != 0u), state), input,
                              output, status);
    } else {
        uint32_t flags = 0u;
        float u = 0.0f;
        float psi_d = 0.0f;
        dock_pid_params_t pid;
        dock_pid_state_t pid_next = state->pid;
        xt_pid_params(params, &pid);
        /* eq. 8: e = y_B, and de/dt = v_y over ground exactly (the path is the x axis), so the D
         * term takes the measured v_y instead of differencing the position estimate.
         * |y_B| <= DOCK_MAX_ABS_POSITION_M < DOCK_PID_MAX_ABS_ERROR, |v_y| <= DOCK_MAX_ABS_SPEED_MPS
         * < DOCK_PID_MAX_ABS_ERROR_RATE and dt_s was validated, so the PID step cannot fail here;
         * its status is still honoured. */
        status = dock_pid_step_rate(&pid_next, &pid, input->y_m, input->vel_y_mps, params->dt_s,
                                    &u, &flags);
        if (status != DOCK_OK) {
            (void)dock_law_reject(DOCK_LAW_HOLD_OF(state), input, output, status);
        } else {
            (void)dock_angle_wrap(-u, &psi_d); /* e > 0 -> psi_d < 0: back to the line */
            status = dock_law_output(state->mode, (int32_t)DOCK_MODE_CROSS_TRACK, psi_d,
                                     input->dock_speed_mps, flags, input, output);
            state->pid = pid_next;
            state->mode = (int32_t)DOCK_MODE_CROSS_TRACK;
            state->last_heading_ref_rad = psi_d;
            state->has_output = 1u;
        }
    }
    return status;
}
