/**
 * @file dock_pid.c
 * @brief PID with clamped, conditionally integrated integrator and output saturation.
 */
#include "libdock/dock_pid.h"

#include <math.h>
#include <stddef.h>

#include "dock_clamp.h"
#include "libdock/dock_common.h"

/* v clamped to [-lim, lim] (lim >= 0). */
static float pid_clamp(float v, float lim)
{
    return dock_clamp(v, -lim, lim);
}

dock_status_t dock_pid_validate(const dock_pid_params_t *params)
{
    dock_status_t status = DOCK_OK;
    if (params == NULL) {
        status = DOCK_E_NULL;
    } else if (!isfinite(params->kp) || !isfinite(params->ki) || !isfinite(params->kd) ||
               !isfinite(params->integral_limit) || !isfinite(params->output_limit) ||
               !isfinite(params->d_filter_tau_s)) {
        status = DOCK_E_PARAM_NONFINITE;
    } else if ((params->kp < 0.0f) || (params->ki < 0.0f) || (params->kd < 0.0f) || (params->integral_limit < 0.0f) ||
               (params->output_limit <= 0.0f) || (params->d_filter_tau_s < 0.0f) ||
               (params->d_filter_tau_s > DOCK_PID_MAX_D_FILTER_TAU_S)) {
        status = DOCK_E_PARAM_RANGE;
    } else {
        status = DOCK_OK;
    }
    return status;
}

dock_status_t dock_pid_reset(dock_pid_state_t *state)
{
    dock_status_t status = DOCK_OK;
    if (state == NULL) {
        status = DOCK_E_NULL;
    } else {
        state->integral = 0.0f;
        (void)dock_pid_restart_derivative(state);
    }
    return status;
}

dock_status_t dock_pid_restart_derivative(dock_pid_state_t *state)
{
    dock_status_t status = DOCK_OK;
    if (state == NULL) {
        status = DOCK_E_NULL;
    } else {
        state->prev_error = 0.0f;
        state->d_rate = 0.0f;
        state->has_prev = 0u;
    }
    return status;
}

/* The input checks shared by both steps, in one order: NULL, then non-finite (error, error_rate,
 * dt_s), then range. error_rate is 0 for dock_pid_step. On a failure *output is 0 (when given). */
static dock_status_t pid_check(const dock_pid_state_t *state, const dock_pid_params_t *params, float error,
                               float error_rate, float dt_s, float *output)
{
    dock_status_t status = DOCK_OK;
    if (output == NULL) {
        status = DOCK_E_NULL;
    } else if ((state == NULL) || (params == NULL)) {
        status = DOCK_E_NULL;
    } else if (!isfinite(error) || !isfinite(error_rate) || !isfinite(dt_s)) {
        status = DOCK_E_INPUT_NONFINITE;
    } else if ((fabsf(error) > DOCK_PID_MAX_ABS_ERROR) || (fabsf(error_rate) > DOCK_PID_MAX_ABS_ERROR_RATE) ||
               (dt_s <= 0.0f) || (dt_s > DOCK_MAX_DT_S)) {
        status = DOCK_E_INPUT_RANGE;
    } else {
        status = DOCK_OK;
    }
    if ((status != DOCK_OK) && (output != NULL)) {
        *output = 0.0f;
    }
    return status;
}

/* The derivative D of this step from the raw rate r (clamped to +-DOCK_PID_TERM_LIMIT, so that an
 * overflowing difference stays finite): D = a D_prev + (1 - a) r with a = tau / (tau + dt); a = 0
 * for tau = 0, so D = r exactly. */
static float pid_filtered_rate(const dock_pid_state_t *state, const dock_pid_params_t *params, float raw_rate,
                               float dt_s)
{
    const float r = pid_clamp(raw_rate, DOCK_PID_TERM_LIMIT);
    float d = r;
    if (params->d_filter_tau_s > 0.0f) {
        const float a = params->d_filter_tau_s / (params->d_filter_tau_s + dt_s);
        d = (a * state->d_rate) + ((1.0f - a) * r);
    }
    return d;
}

/* The rest of a step once the inputs are checked: P, I with anti-windup, the D term kd * D, the
 * saturation, the state update (I, D, the error as the previous error) and the flags. */
static void pid_update(dock_pid_state_t *state, const dock_pid_params_t *params, float error, float d_rate, float dt_s,
                       float *output, uint32_t *flags)
{
    uint32_t f = 0u;
    const float lim = params->output_limit;
    const float p_term = pid_clamp(params->kp * error, DOCK_PID_TERM_LIMIT);
    const float d_term = pid_clamp(params->kd * d_rate, DOCK_PID_TERM_LIMIT);
    float i_new = state->integral + (error * dt_s);
    float i_term;
    float u;

    if (params->ki > 0.0f) {
        /* |ki * I| <= integral_limit  <=>  |I| <= integral_limit / ki */
        const float i_lim = params->integral_limit / params->ki;
        if (fabsf(i_new) > i_lim) {
            i_new = pid_clamp(i_new, i_lim);
            f |= DOCK_FLAG_INTEGRATOR_LIMITED;
        }
        i_term = pid_clamp(params->ki * i_new, params->integral_limit);
    } else {
        i_new = 0.0f; /* no integral action: keep I at 0 so it can never grow unbounded */
        i_term = 0.0f;
    }
    u = p_term + i_term + d_term;
    /* Conditional integration: while the output saturates and the error pushes further
     * into the saturation, the integrator keeps its old value. */
    if ((params->ki > 0.0f) && (fabsf(u) > lim) && (((u > 0.0f) && (error > 0.0f)) || ((u < 0.0f) && (error < 0.0f)))) {
        if (fabsf(i_new) > fabsf(state->integral)) {
            i_new = state->integral;
            i_term = pid_clamp(params->ki * i_new, params->integral_limit);
            u = p_term + i_term + d_term;
            f |= DOCK_FLAG_INTEGRATOR_LIMITED;
        }
    }
    if (fabsf(u) > lim) {
        u = pid_clamp(u, lim);
        f |= DOCK_FLAG_OUTPUT_SATURATED;
    }
    state->integral = i_new;
    state->d_rate = d_rate;
    state->prev_error = error;
    state->has_prev = 1u;
    *output = u;
    if (flags != NULL) {
        *flags |= f;
    }
}

dock_status_t dock_pid_step(dock_pid_state_t *state, const dock_pid_params_t *params, float error, float dt_s,
                            float *output, uint32_t *flags)
{
    const dock_status_t status = pid_check(state, params, error, 0.0f, dt_s, output);
    if (status == DOCK_OK) {
        /* r = (e - e_prev) / dt, 0 without a previous error */
        const float raw = (state->has_prev != 0u) ? ((error - state->prev_error) / dt_s) : 0.0f;
        pid_update(state, params, error, pid_filtered_rate(state, params, raw, dt_s), dt_s, output, flags);
    }
    return status;
}

dock_status_t dock_pid_step_rate(dock_pid_state_t *state, const dock_pid_params_t *params, float error,
                                 float error_rate, float dt_s, float *output, uint32_t *flags)
{
    const dock_status_t status = pid_check(state, params, error, error_rate, dt_s, output);
    if (status == DOCK_OK) {
        /* r = de/dt as measured: the error history plays no part. */
        pid_update(state, params, error, pid_filtered_rate(state, params, error_rate, dt_s), dt_s, output, flags);
    }
    return status;
}
