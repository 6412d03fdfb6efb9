/**
 * @file dock_pid.c
 * @brief PID with clamped, conditionally integrated integrator and output saturation.
 */
#include "libdock/dock_pid.h"

#include <math.h>
#include <stddef.h>

#include "libdock/dock_common.h"

static float pid_clamp(float v, float lim)
{
    float r = v;
    if (r > lim) {
        r = lim;
    } else if (r < -lim) {
        r = -lim;
    } else {
        /* inside */
    }
    return r;
}

dock_status_t dock_pid_validate(const dock_pid_params_t *params)
{
    dock_status_t status = DOCK_OK;
    if (params == NULL) {
        status = DOCK_E_NULL;
    } else if (!isfinite(params->kp) || !isfinite(params->ki) || !isfinite(params->kd) ||
               !isfinite(params->integral_limit) || !isfinite(params->output_limit)) {
        status = DOCK_E_PARAM_NONFINITE;
    } else if ((params->kp < 0.0f) || (params->ki < 0.0f) || (params->kd < 0.0f) ||
               (params->integral_limit < 0.0f) || (params->output_limit <= 0.0f)) {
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
        state->prev_error = 0.0f;
        state->has_prev = 0u;
    }
    return status;
}

dock_status_t dock_pid_step(dock_pid_state_t *state, const dock_pid_params_t *params, float error,
                            float dt_s, float *output, uint32_t *flags)
{
    dock_status_t status = DOCK_OK;
    if (output == NULL) {
        status = DOCK_E_NULL;
    } else if ((state == NULL) || (params == NULL)) {
        *output = 0.0f;
        status = DOCK_E_NULL;
    } else if (!isfinite(error) || !isfinite(dt_s)) {
        *output = 0.0f;
        status = DOCK_E_INPUT_NONFINITE;
    } else if ((fabsf(error) > DOCK_PID_MAX_ABS_ERROR) || (dt_s <= 0.0f) || (dt_s > DOCK_MAX_DT_S)) {
        *output = 0.0f;
        status = DOCK_E_INPUT_RANGE;
    } else {
        uint32_t f = 0u;
        const float lim = params->output_limit;
        float p_term = pid_clamp(params->kp * error, DOCK_PID_TERM_LIMIT);
        float d_term = 0.0f;
        float i_new = state->integral + (error * dt_s);
        float i_term;
        float u;

        if ((state->has_prev != 0u) && (params->kd > 0.0f)) {
            d_term = pid_clamp(params->kd * ((error - state->prev_error) / dt_s),
                               DOCK_PID_TERM_LIMIT);
        }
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
        if ((params->ki > 0.0f) && (fabsf(u) > lim) && (((u > 0.0f) && (error > 0.0f)) ||
                                                        ((u < 0.0f) && (error < 0.0f)))) {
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
        state->prev_error = error;
        state->has_prev = 1u;
        *output = u;
        if (flags != NULL) {
            *flags |= f;
        }
    }
    return status;
}
