/**
 * @file touchdown.c
 * @brief Touchdown alignment docking guidance (survey eqs. 9-12).
 */
#include "libdock/touchdown.h"

#include <math.h>
#include <stddef.h>

#include "libdock/dock_angle.h"
#include "libdock/dock_common.h"
#include "dock_law_common.h"

dock_status_t dock_touchdown_default_params(dock_touchdown_params_t *params)
{
    dock_status_t status = DOCK_OK;
    if (params == NULL) {
        status = DOCK_E_NULL;
    } else {
        params->dt_s = DOCK_TOUCHDOWN_DEFAULT_DT_S;
        params->kp_rad_per_m = DOCK_TOUCHDOWN_DEFAULT_KP_RAD_PER_M;
        params->ki_rad_per_m_s = DOCK_TOUCHDOWN_DEFAULT_KI_RAD_PER_M_S;
        params->kd_rad_s_per_m = DOCK_TOUCHDOWN_DEFAULT_KD_RAD_S_PER_M;
        params->integral_limit_rad = DOCK_TOUCHDOWN_DEFAULT_INTEGRAL_LIMIT_RAD;
        params->heading_limit_rad = DOCK_TOUCHDOWN_DEFAULT_HEADING_LIMIT_RAD;
        params->yaw_rate_max_radps = DOCK_TOUCHDOWN_DEFAULT_YAW_RATE_MAX_RADPS;
        params->margin_k = DOCK_TOUCHDOWN_DEFAULT_MARGIN_K;
    }
    return status;
}

static void td_pid_params(const dock_touchdown_params_t *params, dock_pid_params_t *pid)
{
    pid->kp = params->kp_rad_per_m;
    pid->ki = params->ki_rad_per_m_s;
    pid->kd = params->kd_rad_s_per_m;
    pid->integral_limit = params->integral_limit_rad;
    pid->output_limit = params->heading_limit_rad;
}

dock_status_t dock_touchdown_validate(const dock_touchdown_params_t *params)
{
    dock_status_t status = DOCK_OK;
    if (params == NULL) {
        status = DOCK_E_NULL;
    } else if (!isfinite(params->dt_s) || !isfinite(params->heading_limit_rad) ||
               !isfinite(params->yaw_rate_max_radps) || !isfinite(params->margin_k)) {
        status = DOCK_E_PARAM_NONFINITE;
    } else {
        dock_pid_params_t pid;
        td_pid_params(params, &pid);
        status = dock_pid_validate(&pid);
        if ((status == DOCK_OK) &&
            ((params->heading_limit_rad > DOCK_TOUCHDOWN_MAX_HEADING_LIMIT_RAD) ||
             (params->yaw_rate_max_radps < DOCK_TOUCHDOWN_MIN_YAW_RATE_MAX_RADPS) ||
             (params->yaw_rate_max_radps > DOCK_MAX_ABS_YAW_RATE_RADPS) ||
             (params->margin_k < 1.0f) || (params->margin_k > DOCK_TOUCHDOWN_MAX_MARGIN_K))) {
            status = DOCK_E_PARAM_RANGE;
        }
        if (status == DOCK_OK) {
            status = dock_dt_check(params->dt_s);
        }
    }
    return status;
}

dock_status_t dock_touchdown_reset(dock_touchdown_state_t *state)
{
    dock_status_t status = DOCK_OK;
    if (state == NULL) {
        status = DOCK_E_NULL;
    } else {
        state->init_marker = DOCK_TOUCHDOWN_INIT_MARKER;
        state->mode = (int32_t)DOCK_MODE_UNINIT;
        (void)dock_pid_reset(&state->pid);
        state->beta_rad = 0.0f;
        state->d_f_m = 0.0f;
        state->last_heading_ref_rad = 0.0f;
        state->has_output = 0u;
    }
    return status;
}

dock_status_t dock_touchdown_init(dock_touchdown_state_t *state,
                                  const dock_touchdown_params_t *params)
{
    dock_status_t status = (state == NULL) ? DOCK_E_NULL : dock_touchdown_validate(params);
    if (status == DOCK_OK) {
        status = dock_touchdown_reset(state);
    } else if (state != NULL) {
        state->init_marker = 0u; /* an init that failed leaves an unusable state */
    }
    return status;
}

/* 1 when the state is initialised, in one of this law's modes and its fields finite (0 for
 * NULL). */
static uint8_t td_state_ok(const dock_touchdown_state_t *state)
{
    return ((state != NULL) && (state->init_marker == DOCK_TOUCHDOWN_INIT_MARKER) &&
            ((state->mode == (int32_t)DOCK_MODE_UNINIT) ||
             (state->mode == (int32_t)DOCK_MODE_TD_CROSS_TRACK) ||
             (state->mode == (int32_t)DOCK_MODE_TD_FINAL_ALIGN)) &&
            isfinite(state->pid.integral) && isfinite(state->pid.prev_error) &&
            isfinite(state->beta_rad) && isfinite(state->d_f_m) && (state->d_f_m >= 0.0f))
               ? 1u
               : 0u;
}

/** eq. 10 with s = clamp(d / d_f, 0, 1); 0 when d_f is too small to divide by. */
static float td_final_heading(float beta_rad, float d_f_m, float d_m)
{
    float psi = 0.0f;
    if (d_f_m >= DOCK_TOUCHDOWN_MIN_DF_M) {
        float s = d_m / d_f_m;
        if (s > 1.0f) {
            s = 1.0f;
        } else if (s < 0.0f) {
            s = 0.0f;
        } else {
            /* inside */
        }
        psi = (0.5f * beta_rad) - ((0.5f * beta_rad) * cosf(DOCK_PI_F * s));
    }
    return psi;
}

dock_status_t dock_touchdown_step(dock_touchdown_state_t *state,
                                  const dock_touchdown_params_t *params, const dock_input_t *input,
                                  dock_output_t *output)
{
    const uint8_t args_ok =
        ((state != NULL) && (params != NULL) && (input != NULL) && (output != NULL)) ? 1u : 0u;
    const uint8_t state_ok = td_state_ok(state);
    dock_status_t status =
        dock_law_step_check(args_ok, state_ok, dock_touchdown_validate(params), input);
    if (status != DOCK_OK) {
        /* The last output is held only when every argument is given and the state is trusted. */
        (void)dock_law_reject(DOCK_LAW_HOLD_IF((args_ok != 0u) && (state_ok != 0u), state), input,
                              output, status);
    } else {
        uint32_t flags = 0u;
        float psi_d = 0.0f;
        float beta = state->beta_rad;
        float d_f = state->d_f_m;
        int32_t mode = state->mode;
        dock_pid_state_t pid_next = state->pid;
        const float d = -input->x_m; /* eq. 9 */
        if (mode != (int32_t)DOCK_MODE_TD_FINAL_ALIGN) {
            float u = 0.0f;
            dock_pid_params_t pid;
            td_pid_params(params, &pid);
            /* e = y_B, de/dt = v_y over ground (path along the x axis). Cannot fail: |y_B|, |v_y|
             * and dt_s are within the PID's ranges (checked above). */
            status = dock_pid_step_rate(&pid_next, &pid, input->y_m, input->vel_y_mps,
                                        params->dt_s, &u, &flags);
            (void)dock_angle_wrap(-u, &beta); /* cross-track sign: e > 0 -> beta < 0 */
            /* eqs. 11-12: d_f = k |beta pi u_dock / (2 r_max)| */
            d_f = params->margin_k *
                  fabsf((beta * DOCK_PI_F * input->dock_speed_mps) /
                        (2.0f * params->yaw_rate_max_radps));
            if (d <= d_f) {
                mode = (int32_t)DOCK_MODE_TD_FINAL_ALIGN; /* latched; beta, d_f frozen */
                psi_d = td_final_heading(beta, d_f, d);
            } else {
                mode = (int32_t)DOCK_MODE_TD_CROSS_TRACK;
                psi_d = beta;
            }
        } else {
            psi_d = td_final_heading(beta, d_f, d);
        }
        if (status != DOCK_OK) {
            (void)dock_law_reject(DOCK_LAW_HOLD_OF(state), input, output, status);
        } else {
            (void)dock_angle_wrap(psi_d, &psi_d);
            status = dock_law_output(state->mode, mode, psi_d, input->dock_speed_mps, flags, input,
                                     output);
            state->pid = pid_next;
            state->beta_rad = beta;
            state->d_f_m = d_f;
            state->mode = mode;
            state->last_heading_ref_rad = psi_d;
            state->has_output = 1u;
        }
    }
    return status;
}
