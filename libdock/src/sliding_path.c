/**
 * @file sliding_path.c
 * @brief Sliding-path docking guidance (survey eqs. 22-38, Sans-Muntadas et al. [34]); see
 *        sliding_path.h.
 */
#include "libdock/sliding_path.h"

#include <math.h>
#include <stddef.h>

#include "libdock/dock_angle.h"
#include "libdock/dock_common.h"
#include "dock_law_common.h"

#define SP_TWO_OVER_PI 0.636619772367581343f

static void sp_ilos_params(const dock_sliding_path_params_t *p, dock_ilos_params_t *ilos)
{
    ilos->lookahead_m = p->lookahead_m;
    ilos->sigma = p->sigma;
    ilos->integral_limit_m = p->integral_limit_m;
}

static void sp_band_params(const dock_sliding_path_params_t *p, dock_hysteresis_params_t *band)
{
    band->enter_half_width_m = p->srg_enter_half_width_m;
    band->leave_half_width_m = p->srg_leave_half_width_m;
}

dock_status_t dock_sliding_path_default_params(dock_sliding_path_params_t *params)
{
    dock_status_t st = DOCK_OK;
    if (params == NULL) {
        st = DOCK_E_NULL;
    } else {
        params->dt_s = 0.1f;
        params->lookahead_m = 5.5f;
        params->sigma = 0.5f;
        params->integral_limit_m = 25.0f;
        params->slide_length_m = 20.0f;
        params->slide_target_x_m = -0.7f;
        params->srg_enter_half_width_m = 0.25f;
        params->srg_leave_half_width_m = 0.5f;
        params->srg_gain_per_m = 2.0f;
        params->srg_max_ratio = 0.5f;
        params->current_sign_ref_mps = 0.05f;
        params->surge_max_mps = 1.5f;
    }
    return st;
}

dock_status_t dock_sliding_path_validate(const dock_sliding_path_params_t *params)
{
    dock_status_t st = DOCK_OK;
    if (params == NULL) {
        st = DOCK_E_NULL;
    } else if (!isfinite(params->dt_s) || !isfinite(params->lookahead_m) || !isfinite(params->sigma) ||
               !isfinite(params->integral_limit_m) || !isfinite(params->slide_length_m) ||
               !isfinite(params->slide_target_x_m) || !isfinite(params->srg_enter_half_width_m) ||
               !isfinite(params->srg_leave_half_width_m) || !isfinite(params->srg_gain_per_m) ||
               !isfinite(params->srg_max_ratio) || !isfinite(params->current_sign_ref_mps) ||
               !isfinite(params->surge_max_mps)) {
        st = DOCK_E_PARAM_NONFINITE;
    } else if ((dock_dt_check(params->dt_s) != DOCK_OK) || !(params->slide_length_m > 0.0f) ||
               (params->slide_length_m > DOCK_MAX_ABS_POSITION_M) ||
               (params->slide_target_x_m > 0.0f) ||
               !(params->slide_target_x_m > -params->slide_length_m) ||
               !(params->srg_enter_half_width_m > 0.0f) || !(params->srg_leave_half_width_m > 0.0f) ||
               (params->srg_leave_half_width_m > DOCK_MAX_ABS_POSITION_M) ||
               (params->srg_gain_per_m < 0.0f) || (params->srg_gain_per_m > 1.0e3f) ||
               (params->srg_max_ratio < 0.0f) || (params->srg_max_ratio > 1.0f) ||
               !(params->current_sign_ref_mps > 0.0f) ||
               (params->current_sign_ref_mps > DOCK_MAX_ABS_SPEED_MPS) ||
               !(params->surge_max_mps > 0.0f) || (params->surge_max_mps > DOCK_MAX_ABS_SPEED_MPS)) {
        st = DOCK_E_PARAM_RANGE;
    } else {
        dock_ilos_params_t ilos;
        dock_hysteresis_params_t band;
        sp_ilos_params(params, &ilos);
        sp_band_params(params, &band);
        st = dock_ilos_validate(&ilos);
        if (st == DOCK_OK) {
            st = dock_hysteresis_validate(&band); /* DOCK_E_PARAM_ORDER when enter >= leave */
        }
    }
    return st;
}

dock_status_t dock_sliding_path_reset(dock_sliding_path_state_t *state)
{
    dock_status_t st = DOCK_OK;
    if (state == NULL) {
        st = DOCK_E_NULL;
    } else {
        (void)dock_ilos_reset(&state->ilos);
        (void)dock_hysteresis_reset(&state->zone);
        state->mode = (int32_t)DOCK_MODE_UNINIT;
        state->last_heading_ref_rad = 0.0f;
        state->has_output = 0u;
        state->line_a = 0.0f;
        state->line_b_m = 0.0f;
        state->approach_offset_m = 0.0f;
        state->init_marker = DOCK_SLIDING_PATH_INIT_MARKER;
    }
    return st;
}

dock_status_t dock_sliding_path_init(dock_sliding_path_state_t *state,
                                     const dock_sliding_path_params_t *params)
{
    dock_status_t st = (state == NULL) ? DOCK_E_NULL : dock_sliding_path_validate(params);
    if (st == DOCK_OK) {
        st = dock_sliding_path_reset(state);
    } else if (state != NULL) {
        state->init_marker = 0u; /* an init that failed leaves an unusable state */
    }
    return st;
}

dock_status_t dock_sliding_path_step(dock_sliding_path_state_t *state,
                                     const dock_sliding_path_params_t *params,
                                     const dock_input_t *input, dock_output_t *output)
{
    const uint8_t args_ok =
        ((state != NULL) && (params != NULL) && (input != NULL) && (output != NULL)) ? 1u : 0u;
    const uint8_t state_ok =
        ((state != NULL) && (state->init_marker == DOCK_SLIDING_PATH_INIT_MARKER)) ? 1u : 0u;
    dock_status_t st =
        dock_law_step_check(args_ok, state_ok, dock_sliding_path_validate(params), input);
    if (st != DOCK_OK) {
        /* An initialised state holds its last output, even when another argument is NULL. */
        (void)dock_law_reject(DOCK_LAW_HOLD_IF(state_ok, state), input, output, st);
    } else {
        dock_sliding_path_state_t s = *state; /* the state changes only on success */
        dock_ilos_params_t ilos;
        dock_hysteresis_params_t band;
        const float x = input->x_m;
        const float y = input->y_m;
        const float u_dock = input->dock_speed_mps;
        const float u_c = input->current_x_mps;
        const float v_c = input->current_y_mps;
        uint32_t flags = 0u;
        float heading = 0.0f;
        float surge = u_dock;
        int32_t mode = s.mode;

        sp_ilos_params(params, &ilos);
        sp_band_params(params, &band);
        if (mode == (int32_t)DOCK_MODE_UNINIT) {
            mode = (int32_t)DOCK_MODE_SP_APPROACH;
        }
        if (mode == (int32_t)DOCK_MODE_SP_APPROACH) {
            /* (24)-(25): chi_s = atan(v_c / u_dock), y_a = -l sin(chi_s)
             *            = -l v_c / sqrt(u_dock^2 + v_c^2)   (sin(atan t) = t / sqrt(1 + t^2)). */
            s.approach_offset_m = -params->slide_length_m * v_c / sqrtf((u_dock * u_dock) + (v_c * v_c));
            const float dx_t = x - params->slide_target_x_m;
            if (((dx_t * dx_t) + (y * y)) <= (params->slide_length_m * params->slide_length_m)) {
                /* Change point 2: the line from P_cp2 to (x_t, 0), eqs. (29)-(30). */
                const float x_t = params->slide_target_x_m;
                const float run = x_t - x;
                if (run >= DOCK_SLIDING_MIN_LENGTH_M) {
                    s.line_a = (0.0f - y) / run;
                    s.line_b_m = 0.0f - (s.line_a * x_t);
                } else {
                    s.line_a = 0.0f;
                    s.line_b_m = 0.0f;
                }
                (void)dock_hysteresis_reset(&s.zone);
                mode = (int32_t)DOCK_MODE_SP_SLIDE_ILOS;
            } else {
                /* ILOS accepts |y| <= DOCK_MAX_ABS_POSITION_M; a larger offset from the path
                 * (possible with a valid position near the limit) steers the same (atan
                 * saturates), so it is clamped. */
                const float e_a = dock_law_saturate(y - s.approach_offset_m, DOCK_MAX_ABS_POSITION_M);
                st = dock_ilos_step(&s.ilos, &ilos, e_a, 0.0f, params->dt_s, &heading, &flags);
            }
        }
        if ((st == DOCK_OK) && (mode != (int32_t)DOCK_MODE_SP_APPROACH)) {
            const float e_v = y - ((s.line_a * x) + s.line_b_m); /* vertical offset, eqs. (31)-(36) */
            uint8_t inside = 0u;
            st = dock_hysteresis_update(&s.zone, &band, e_v, &inside, NULL);
            if ((st == DOCK_OK) && (inside != 0u)) {
                /* SRG, eqs. (26)-(28), (37)-(38). */
                /* sign of the current, proportional near zero current */
                const float sgn = dock_law_saturate(v_c / params->current_sign_ref_mps, 1.0f);
                float e;
                float s_c;
                float u_srg;
                float psi = 0.0f;
                e = -sgn * e_v;
                s_c = params->srg_max_ratio * u_dock * SP_TWO_OVER_PI * atanf(params->srg_gain_per_m * e);
                u_srg = u_dock - u_c - s_c;
                (void)dock_angle_wrap(input->heading_rad, &psi);
                /* Over ground along body x = through water + body-x current (conventions.md):
                 * u_ref = u_srg + u_c cos(psi) + v_c sin(psi); psi = 0 gives u_dock - S_c. */
                surge = u_srg + (u_c * cosf(psi)) + (v_c * sinf(psi));
                heading = 0.0f;
                mode = (int32_t)DOCK_MODE_SP_SLIDE_SRG;
            } else if (st == DOCK_OK) {
                const float theta = atanf(s.line_a);
                const float e_s = dock_law_saturate(e_v * cosf(theta), DOCK_MAX_ABS_POSITION_M);
                st = dock_ilos_step(&s.ilos, &ilos, e_s, theta, params->dt_s, &heading, &flags);
                mode = (int32_t)DOCK_MODE_SP_SLIDE_ILOS;
            } else {
                /* error reported below */
            }
        }
        if (surge > params->surge_max_mps) {
            surge = params->surge_max_mps;
            flags |= DOCK_FLAG_OUTPUT_SATURATED;
        } else if (surge < 0.0f) {
            surge = 0.0f;
            flags |= DOCK_FLAG_OUTPUT_SATURATED;
        } else {
            /* in range (a NaN cannot reach here: every operand is checked and bounded) */
        }
        if ((st != DOCK_OK) || !isfinite(heading) || !isfinite(surge)) {
            st = dock_law_reject(DOCK_LAW_HOLD_OF(state), input, output, (st != DOCK_OK) ? st : DOCK_E_INPUT_RANGE);
        } else {
            (void)dock_law_current_flag(input, &flags);
            st = dock_law_output(state->mode, mode, heading, surge, flags, input, output);
            s.mode = mode;
            s.last_heading_ref_rad = heading;
            s.has_output = 1u;
            *state = s;
        }
    }
    return st;
}
