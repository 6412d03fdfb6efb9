/**
 * @file touchdown.c
 * @brief Touchdown alignment docking guidance (survey eqs. 9-12).
 */
#include "libdock/touchdown.h"

#include <math.h>
#include <stddef.h>

#include "dock_law_core.h"
#include "libdock/dock_angle.h"

/* Parameter rows (docs/parameters.md): REAL(field, unit, min, max, default), ranges inclusive. */
#define TD_ROWS(REAL, CHOICE)                                                                                          \
    DOCK_PARAM_DT_ROW(REAL)                                                                                            \
    REAL(kp_rad_per_m, "rad/m", 0.0f, DOCK_PARAM_MAX_FINITE, DOCK_TOUCHDOWN_DEFAULT_KP_RAD_PER_M)                      \
    REAL(ki_rad_per_m_s, "rad/(m s)", 0.0f, DOCK_PARAM_MAX_FINITE, DOCK_TOUCHDOWN_DEFAULT_KI_RAD_PER_M_S)              \
    REAL(kd_rad_s_per_m, "rad s/m", 0.0f, DOCK_PARAM_MAX_FINITE, DOCK_TOUCHDOWN_DEFAULT_KD_RAD_S_PER_M)                \
    REAL(integral_limit_rad, "rad", 0.0f, DOCK_PARAM_MAX_FINITE, DOCK_TOUCHDOWN_DEFAULT_INTEGRAL_LIMIT_RAD)            \
    REAL(heading_limit_rad, "rad", DOCK_PARAM_MIN_POSITIVE, DOCK_TOUCHDOWN_MAX_HEADING_LIMIT_RAD,                      \
         DOCK_TOUCHDOWN_DEFAULT_HEADING_LIMIT_RAD)                                                                     \
    REAL(yaw_rate_max_radps, "rad/s", DOCK_TOUCHDOWN_MIN_YAW_RATE_MAX_RADPS, DOCK_MAX_ABS_YAW_RATE_RADPS,              \
         DOCK_TOUCHDOWN_DEFAULT_YAW_RATE_MAX_RADPS)                                                                    \
    REAL(margin_k, "1", 1.0f, DOCK_TOUCHDOWN_MAX_MARGIN_K, DOCK_TOUCHDOWN_DEFAULT_MARGIN_K)                            \
    DOCK_PARAM_PID_DERIVATIVE_ROWS(REAL, CHOICE)

#define DOCK_PARAM_STRUCT dock_touchdown_params_t
DOCK_PARAM_LAW_TABLE(touchdown, TD_ROWS);

dock_status_t dock_touchdown_check(const dock_touchdown_params_t *params, int32_t *bad_index)
{
    return DOCK_PARAM_LAW_ROWS_STATUS(touchdown, TD_ROWS, bad_index);
}

/* 1 when the state is initialised, in one of this law's modes and its fields finite (0 for
 * NULL). */
static uint8_t td_state_ok(const dock_touchdown_state_t *state)
{
    return ((dock_law_core_ok(DOCK_LAW_CORE_OF(state), DOCK_TOUCHDOWN_INIT_MARKER, (int32_t)DOCK_MODE_TD_CROSS_TRACK,
                              (int32_t)DOCK_MODE_TD_FINAL_ALIGN) != 0u) &&
            isfinite(state->pid.integral) && isfinite(state->pid.prev_error) && isfinite(state->pid.d_rate) &&
            isfinite(state->beta_rad) && isfinite(state->d_f_m) && (state->d_f_m >= 0.0f))
               ? 1u
               : 0u;
}

/* Final alignment heading, eq. 10: psi_d = beta/2 - (beta/2) cos(pi s), s = clamp(d / d_f, 0, 1);
 * 0 when d_f is too small to divide by (nothing to align). */
static float td_final_heading(float beta_rad, float d_f_m, float d_m)
{
    float psi = 0.0f;
    if (d_f_m >= DOCK_TOUCHDOWN_MIN_DF_M) {
        const float s = dock_clamp(d_m / d_f_m, 0.0f, 1.0f);
        psi = (0.5f * beta_rad) - ((0.5f * beta_rad) * cosf(DOCK_PI_F * s));
    }
    return psi;
}

/* Cross-track phase: beta = wrap(-PID(y_B)) (D per derivative_source), and the switch distance
 * d_f = k |beta pi u_dock / (2 r_max)| (eqs. 11-12). Next mode: FINAL_ALIGN on the first step with
 * d = -x_B <= d_f (eq. 9; beta and d_f then frozen, this step already aligns), else CROSS_TRACK. */
static int32_t td_cross_track(dock_touchdown_state_t *s, const dock_touchdown_params_t *params,
                              const dock_input_t *input, dock_law_work_t *w)
{
    const dock_pid_params_t pid = DOCK_LAW_PID_OF(params);
    const float d = -input->x_m;
    float u = 0.0f;
    int32_t mode = (int32_t)DOCK_MODE_TD_CROSS_TRACK;
    /* e = y_B; D on its backward difference (error_difference) or on de/dt = v_y over ground
     * (measured_rate; path along the x axis). Cannot fail: |y_B|, |v_y| and dt_s are within the
     * PID's ranges (checked by the step). */
    w->status = dock_law_pid_step(&s->pid, &pid, params->derivative_source, input->y_m, input->vel_y_mps, params->dt_s,
                                  &u, &w->flags);
    (void)dock_angle_wrap(-u, &s->beta_rad); /* cross-track sign: e > 0 -> beta < 0 */
    s->d_f_m = params->margin_k *
               fabsf((s->beta_rad * DOCK_PI_F * input->dock_speed_mps) / (2.0f * params->yaw_rate_max_radps));
    if (d <= s->d_f_m) {
        mode = (int32_t)DOCK_MODE_TD_FINAL_ALIGN; /* latched until reset */
        w->heading_ref_rad = td_final_heading(s->beta_rad, s->d_f_m, d);
    } else {
        w->heading_ref_rad = s->beta_rad;
    }
    return mode;
}

/* Final alignment phase, eq. 10 on the frozen beta and d_f (the PID is not stepped). */
static int32_t td_final_align(const dock_touchdown_state_t *s, const dock_input_t *input, dock_law_work_t *w)
{
    w->heading_ref_rad = td_final_heading(s->beta_rad, s->d_f_m, -input->x_m);
    return (int32_t)DOCK_MODE_TD_FINAL_ALIGN;
}

dock_status_t dock_touchdown_step(dock_touchdown_state_t *state, const dock_touchdown_params_t *params,
                                  const dock_input_t *input, dock_output_t *output)
{
    dock_status_t status = dock_law_step_begin(DOCK_LAW_CORE_OF(state), td_state_ok(state), params,
                                               dock_touchdown_check(params, NULL), input, output);
    if (status == DOCK_OK) {
        dock_touchdown_state_t s = *state;              /* the state changes only on success */
        dock_law_work_t w = dock_law_work_start(input); /* surge = u_dock in both phases */
        int32_t mode;
        if (s.core.mode != (int32_t)DOCK_MODE_TD_FINAL_ALIGN) {
            mode = td_cross_track(&s, params, input, &w);
        } else {
            mode = td_final_align(&s, input, &w);
        }
        (void)dock_angle_wrap(w.heading_ref_rad, &w.heading_ref_rad);
        status = dock_law_step_end(&s.core, mode, &w, input, output);
        if (status == DOCK_OK) {
            *state = s;
        }
    }
    return status;
}
