/**
 * @file cross_track.c
 * @brief Cross-track docking guidance (survey eq. 8) with a PID and integral anti-windup.
 */
#include "libdock/cross_track.h"

#include <math.h>
#include <stddef.h>

#include "dock_law_core.h"
#include "libdock/dock_angle.h"

/* Parameter rows (docs/parameters.md): REAL(field, unit, min, max, default), ranges inclusive. */
#define XT_ROWS(REAL, CHOICE)                                                                                          \
    DOCK_PARAM_DT_ROW(REAL)                                                                                            \
    REAL(kp_rad_per_m, "rad/m", 0.0f, DOCK_PARAM_MAX_FINITE, DOCK_CROSS_TRACK_DEFAULT_KP_RAD_PER_M)                    \
    REAL(ki_rad_per_m_s, "rad/(m s)", 0.0f, DOCK_PARAM_MAX_FINITE, DOCK_CROSS_TRACK_DEFAULT_KI_RAD_PER_M_S)            \
    REAL(kd_rad_s_per_m, "rad s/m", 0.0f, DOCK_PARAM_MAX_FINITE, DOCK_CROSS_TRACK_DEFAULT_KD_RAD_S_PER_M)              \
    REAL(integral_limit_rad, "rad", 0.0f, DOCK_PARAM_MAX_FINITE, DOCK_CROSS_TRACK_DEFAULT_INTEGRAL_LIMIT_RAD)          \
    REAL(heading_limit_rad, "rad", DOCK_PARAM_MIN_POSITIVE, DOCK_CROSS_TRACK_MAX_HEADING_LIMIT_RAD,                    \
         DOCK_CROSS_TRACK_DEFAULT_HEADING_LIMIT_RAD)                                                                   \
    DOCK_PARAM_PID_DERIVATIVE_ROWS(REAL, CHOICE)

#define DOCK_PARAM_STRUCT dock_cross_track_params_t
DOCK_PARAM_LAW_TABLE(cross_track, XT_ROWS);

dock_status_t dock_cross_track_check(const dock_cross_track_params_t *params, int32_t *bad_index)
{
    return DOCK_PARAM_LAW_ROWS_STATUS(cross_track, XT_ROWS, bad_index);
}

/* 1 when the state is initialised, in one of this law's modes and its PID finite (0 for NULL). */
static uint8_t xt_state_ok(const dock_cross_track_state_t *state)
{
    return ((dock_law_core_ok(DOCK_LAW_CORE_OF(state), DOCK_CROSS_TRACK_INIT_MARKER, (int32_t)DOCK_MODE_CROSS_TRACK,
                              (int32_t)DOCK_MODE_CROSS_TRACK) != 0u) &&
            isfinite(state->pid.integral) && isfinite(state->pid.prev_error) && isfinite(state->pid.d_rate))
               ? 1u
               : 0u;
}

dock_status_t dock_cross_track_step(dock_cross_track_state_t *state, const dock_cross_track_params_t *params,
                                    const dock_input_t *input, dock_output_t *output)
{
    dock_status_t status = dock_law_step_begin(DOCK_LAW_CORE_OF(state), xt_state_ok(state), params,
                                               dock_cross_track_check(params, NULL), input, output);
    if (status == DOCK_OK) {
        dock_law_work_t w = dock_law_work_start(input); /* surge = u_dock */
        const dock_pid_params_t pid = DOCK_LAW_PID_OF(params);
        dock_pid_state_t pid_next = state->pid;
        float u = 0.0f;
        /* eq. 8: e = y_B; the D term on the backward difference of e (derivative_source
         * error_difference, the PID "acting over e") or on the measured de/dt = v_y over ground
         * (measured_rate: the path is the x axis). |y_B| <= DOCK_MAX_ABS_POSITION_M <
         * DOCK_PID_MAX_ABS_ERROR, |v_y| <= DOCK_MAX_ABS_SPEED_MPS < DOCK_PID_MAX_ABS_ERROR_RATE and
         * dt_s was validated, so the PID step cannot fail here; its status is still honoured. */
        w.status = dock_law_pid_step(&pid_next, &pid, params->derivative_source, input->y_m, input->vel_y_mps,
                                     params->dt_s, &u, &w.flags);
        (void)dock_angle_wrap(-u, &w.heading_ref_rad); /* e > 0 -> psi_d < 0: back to the line */
        status = dock_law_step_end(&state->core, (int32_t)DOCK_MODE_CROSS_TRACK, &w, input, output);
        if (status == DOCK_OK) {
            state->pid = pid_next;
        }
    }
    return status;
}
