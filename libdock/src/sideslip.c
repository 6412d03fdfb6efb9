/**
 * @file sideslip.c
 * @brief Sideslip docking guidance (survey eqs. 13-21, Park et al. [33]); see sideslip.h.
 */
#include "libdock/sideslip.h"

#include <math.h>
#include <stddef.h>

#include "libdock/dock_angle.h"
#include "libdock/dock_common.h"
#include "dock_law_common.h"

#define SS_HALF_PI 1.57079632679489662f

static float ss_clamp(float v, float lo, float hi)
{
    float r = v;
    if (r < lo) {
        r = lo;
    } else if (r > hi) {
        r = hi;
    } else {
        /* inside */
    }
    return r;
}

static float ss_max3(float a, float b, float c)
{
    float m = (a > b) ? a : b;
    return (m > c) ? m : c;
}

static void ss_pid_params(const dock_sideslip_params_t *p, dock_pid_params_t *pid)
{
    pid->kp = p->kp_rad_per_m;
    pid->ki = p->ki_rad_per_m_s;
    pid->kd = p->kd_rad_s_per_m;
    pid->integral_limit = p->integral_limit_rad;
    pid->output_limit = p->heading_limit_rad;
}

dock_status_t dock_sideslip_default_params(dock_sideslip_params_t *params)
{
    dock_status_t st = DOCK_OK;
    if (params == NULL) {
        st = DOCK_E_NULL;
    } else {
        params->dt_s = 0.1f;
        params->kp_rad_per_m = 0.18f;
        params->ki_rad_per_m_s = 0.004f;
        params->kd_rad_s_per_m = 0.3f;
        params->integral_limit_rad = 0.9f;
        params->heading_limit_rad = 1.22173048f; /* 70 deg */
        params->settle_cross_track_m = 0.5f;
        params->settle_lateral_speed_mps = 0.02f;
        params->settle_rate_radps = 0.005f;
        params->settle_time_s = 10.0f;
        params->offset_gain = 0.8f;
        params->offset_along_gain = 0.15f;
        params->offset_max_m = 25.0f;
        params->slide_surge_gain = 1.5f;
        params->slide_max_time_s = 120.0f;
        params->surge_max_mps = 1.5f;
        params->final_distance_m = 20.0f;
        params->lateral_floor_m = 1.0f;
    }
    return st;
}

dock_status_t dock_sideslip_validate(const dock_sideslip_params_t *params)
{
    dock_status_t st = DOCK_OK;
    if (params == NULL) {
        st = DOCK_E_NULL;
    } else if (!isfinite(params->dt_s) || !isfinite(params->kp_rad_per_m) ||
               !isfinite(params->ki_rad_per_m_s) || !isfinite(params->kd_rad_s_per_m) ||
               !isfinite(params->integral_limit_rad) || !isfinite(params->heading_limit_rad) ||
               !isfinite(params->settle_cross_track_m) || !isfinite(params->settle_rate_radps) ||
               !isfinite(params->settle_lateral_speed_mps) || !isfinite(params->slide_max_time_s) ||
               !isfinite(params->settle_time_s) || !isfinite(params->offset_gain) ||
               !isfinite(params->offset_max_m) || !isfinite(params->offset_along_gain) ||
               !isfinite(params->slide_surge_gain) || !isfinite(params->surge_max_mps) ||
               !isfinite(params->final_distance_m) || !isfinite(params->lateral_floor_m)) {
        st = DOCK_E_PARAM_NONFINITE;
    } else if ((dock_dt_check(params->dt_s) != DOCK_OK) || (params->kp_rad_per_m < 0.0f) ||
               (params->ki_rad_per_m_s < 0.0f) || (params->kd_rad_s_per_m < 0.0f) ||
               (params->integral_limit_rad < 0.0f) || !(params->heading_limit_rad > 0.0f) ||
               (params->heading_limit_rad > SS_HALF_PI) || !(params->settle_cross_track_m > 0.0f) ||
               !(params->settle_rate_radps > 0.0f) || !(params->settle_lateral_speed_mps > 0.0f) ||
               (params->settle_lateral_speed_mps > DOCK_MAX_ABS_SPEED_MPS) ||
               !(params->slide_max_time_s > 0.0f) || (params->slide_max_time_s > 1.0e5f) ||
               (params->settle_time_s < 0.0f) ||
               (params->settle_time_s > 1.0e5f) || (params->offset_gain < 0.0f) ||
               (params->offset_gain > 100.0f) || (params->offset_max_m < 0.0f) ||
               (params->offset_along_gain < 0.0f) || (params->offset_along_gain > 10.0f) ||
               (params->offset_max_m > DOCK_MAX_ABS_POSITION_M) ||
               (params->slide_surge_gain < 1.0f) || (params->slide_surge_gain > 10.0f) ||
               !(params->surge_max_mps > 0.0f) || (params->surge_max_mps > DOCK_MAX_ABS_SPEED_MPS) ||
               !(params->final_distance_m > 0.0f) ||
               (params->final_distance_m > DOCK_MAX_ABS_POSITION_M) ||
               !(params->lateral_floor_m > 0.0f) ||
               (params->lateral_floor_m > DOCK_MAX_ABS_POSITION_M)) {
        st = DOCK_E_PARAM_RANGE;
    } else {
        dock_pid_params_t pid;
        ss_pid_params(params, &pid);
        st = dock_pid_validate(&pid);
    }
    return st;
}

dock_status_t dock_sideslip_reset(dock_sideslip_state_t *state)
{
    dock_status_t st = DOCK_OK;
    if (state == NULL) {
        st = DOCK_E_NULL;
    } else {
        (void)dock_pid_reset(&state->pid);
        state->mode = (int32_t)DOCK_MODE_UNINIT;
        state->last_heading_ref_rad = 0.0f;
        state->has_output = 0u;
        state->settle_timer_s = 0.0f;
        state->settle_beta_min_rad = 0.0f;
        state->settle_beta_max_rad = 0.0f;
        state->beta_hold_rad = 0.0f;
        state->offset_y_m = 0.0f;
        state->beta0_rad = 0.0f;
        state->ex0_m = 0.0f;
        state->ey0_m = 0.0f;
        state->rho0_m = 0.0f;
        state->init_marker = DOCK_SIDESLIP_INIT_MARKER;
    }
    return st;
}

dock_status_t dock_sideslip_init(dock_sideslip_state_t *state, const dock_sideslip_params_t *params)
{
    dock_status_t st = (state == NULL) ? DOCK_E_NULL : dock_sideslip_validate(params);
    if (st == DOCK_OK) {
        st = dock_sideslip_reset(state);
    } else if (state != NULL) {
        state->init_marker = 0u; /* an init that failed leaves an unusable state */
    }
    return st;
}

/* Offset of the parallel path, on the side the current comes from (see sideslip.h):
 * y_off = -sgn(v_c) min(offset_max_m, offset_gain |v_c| final_distance_m / u_transit). */
static float ss_plan_offset(const dock_sideslip_params_t *p, float v_c, float u_transit)
{
    float mag = p->offset_gain * fabsf(v_c) * p->final_distance_m / u_transit;
    float off;
    if (mag > p->offset_max_m) {
        mag = p->offset_max_m;
    }
    if (v_c > 0.0f) {
        off = -mag;
    } else if (v_c < 0.0f) {
        off = mag;
    } else {
        off = 0.0f;
    }
    return off;
}

/* 1 when y has reached (or passed) the offset path, seen from the centre line. */
static int ss_offset_reached(float y, float y_off)
{
    int reached;
    if (y_off > 0.0f) {
        reached = (y >= y_off) ? 1 : 0;
    } else if (y_off < 0.0f) {
        reached = (y <= y_off) ? 1 : 0;
    } else {
        reached = 1; /* no offset: nothing to slide out to */
    }
    return reached;
}

/* Final blend, eqs. (13)-(21) as read in sideslip.h. */
static float ss_final_heading(const dock_sideslip_params_t *p, const dock_sideslip_state_t *s,
                              float x, float y)
{
    const float ex = -x;
    const float ey = -y;
    const float rho = sqrtf((ex * ex) + (ey * ey));
    const float ex_pos = (ex > 0.0f) ? ex : 0.0f;
    const float chi = ((ex_pos > 0.0f) || (fabsf(ey) > 0.0f)) ? atan2f(ey, ex) : 0.0f;
    const float w1 = ex_pos / ss_max3(ex_pos, s->ex0_m, DOCK_SIDESLIP_EPS_M);
    const float w2 = fabsf(ey) / ss_max3(fabsf(ey), s->ey0_m, p->lateral_floor_m);
    const float w3 = rho / ss_max3(rho, s->rho0_m, DOCK_SIDESLIP_EPS_M);
    const float psi_station = 0.0f;
    const float alpha = ((1.0f - w2) * psi_station) + (w2 * chi);
    const float gamma = ((1.0f - w1) * psi_station) + (w1 * s->beta0_rad);
    return ((1.0f - w3) * alpha) + (w3 * gamma);
}

dock_status_t dock_sideslip_step(dock_sideslip_state_t *state, const dock_sideslip_params_t *params,
                                 const dock_input_t *input, dock_output_t *output)
{
    const uint8_t args_ok =
        ((state != NULL) && (params != NULL) && (input != NULL) && (output != NULL)) ? 1u : 0u;
    const uint8_t state_ok =
        ((state != NULL) && (state->init_marker == DOCK_SIDESLIP_INIT_MARKER)) ? 1u : 0u;
    dock_status_t st =
        dock_law_step_check(args_ok, state_ok, dock_sideslip_validate(params), input);
    if (st != DOCK_OK) {
        /* An initialised state holds its last output, even when another argument is NULL. */
        (void)dock_law_reject(DOCK_LAW_HOLD_IF(state_ok, state), input, output, st);
    } else {
        dock_sideslip_state_t s = *state; /* work on a copy: the state changes only on success */
        dock_pid_params_t pid;
        const float x = input->x_m;
        const float y = input->y_m;
        const float d = -x;
        const float u_dock = input->dock_speed_mps;
        uint32_t flags = 0u;
        float heading = 0.0f;
        float surge = u_dock;
        float u_pid = 0.0f;
        int32_t mode = s.mode;
        int computed = 0; /* 1 when this step's output is already computed */

        ss_pid_params(params, &pid);
        if (mode == (int32_t)DOCK_MODE_UNINIT) {
            mode = (int32_t)DOCK_MODE_SS_CROSS_TRACK;
        }
        /* Change point 3 from any earlier phase. */
        if ((mode != (int32_t)DOCK_MODE_SS_FINAL) && (d <= params->final_distance_m)) {
            const float ex0 = (d > 0.0f) ? d : 0.0f;
            s.beta0_rad = (s.has_output != 0u) ? ss_clamp(s.last_heading_ref_rad, -SS_HALF_PI, SS_HALF_PI)
                                               : 0.0f;
            s.ex0_m = ex0;
            s.ey0_m = fabsf(y);
            s.rho0_m = sqrtf((x * x) + (y * y));
            mode = (int32_t)DOCK_MODE_SS_FINAL;
        }

        if (mode == (int32_t)DOCK_MODE_SS_CROSS_TRACK) {
            /* e = y_B, de/dt = v_y over ground (path along the x axis): no position differencing */
            st = dock_pid_step_rate(&s.pid, &pid, y, input->vel_y_mps, params->dt_s, &u_pid,
                                    &flags);
            heading = -u_pid;
            computed = 1;
            if (st == DOCK_OK) {
                /* beta has settled when, over the whole window, it stays inside a band of
                 * settle_rate_radps * settle_time_s (a bound on its mean rate). A per-step rate
                 * would be reset by every navigation fix's kp * dy at Level 2. */
                const float band_rad = params->settle_rate_radps * params->settle_time_s;
                if ((s.has_output == 0u) || (fabsf(y) > params->settle_cross_track_m) ||
                    (fabsf(input->vel_y_mps) > params->settle_lateral_speed_mps)) {
                    s.settle_timer_s = 0.0f; /* the first step has no previous beta */
                } else if (s.settle_timer_s <= 0.0f) {
                    s.settle_beta_min_rad = heading; /* a window starts */
                    s.settle_beta_max_rad = heading;
                    s.settle_timer_s = params->dt_s;
                } else {
                    s.settle_beta_min_rad = (heading < s.settle_beta_min_rad) ? heading : s.settle_beta_min_rad;
                    s.settle_beta_max_rad = (heading > s.settle_beta_max_rad) ? heading : s.settle_beta_max_rad;
                    if ((s.settle_beta_max_rad - s.settle_beta_min_rad) > band_rad) {
                        s.settle_beta_min_rad = heading; /* left the band: a new window */
                        s.settle_beta_max_rad = heading;
                        s.settle_timer_s = params->dt_s;
                    } else {
                        s.settle_timer_s += params->dt_s;
                    }
                }
                if (s.settle_timer_s >= params->settle_time_s) {
                    /* Change point 1. */
                    s.beta_hold_rad = heading;
                    /* Transit speed of the final manoeuvre: u_dock + kappa u_c, at least
                     * 0.1 u_dock (see offset_along_gain). */
                    float u_transit = u_dock + (params->offset_along_gain * input->current_x_mps);
                    if (u_transit < (0.1f * u_dock)) {
                        u_transit = 0.1f * u_dock;
                    }
                    s.offset_y_m = ss_plan_offset(params, input->current_y_mps, u_transit);
                    mode = ss_offset_reached(y, s.offset_y_m) ? (int32_t)DOCK_MODE_SS_PARALLEL
                                                              : (int32_t)DOCK_MODE_SS_SLIDE_OUT;
                    s.settle_timer_s = 0.0f; /* from here on: time spent sliding out */
                }
            }
        } else if (mode == (int32_t)DOCK_MODE_SS_SLIDE_OUT) {
            const float wrong_way = (s.offset_y_m > 0.0f) ? -y : y; /* > 0: away from the offset side */
            s.settle_timer_s += params->dt_s;
            if (ss_offset_reached(y, s.offset_y_m) || (wrong_way > params->settle_cross_track_m) ||
                (s.settle_timer_s > params->slide_max_time_s)) {
                /* Change point 2 (or abort): this step already follows the offset path. */
                mode = (int32_t)DOCK_MODE_SS_PARALLEL;
            } else {
                /* The PID is not stepped: its integral (the crab angle) is kept for the parallel
                 * phase, and its D term there reads v_y, so nothing has to be primed here. */
                heading = s.beta_hold_rad;
                computed = 1;
                surge = params->slide_surge_gain * u_dock;
            }
        } else {
            /* PARALLEL or FINAL: handled below */
        }
        if (computed != 0) {
            /* CROSS_TRACK or SLIDE_OUT output computed above (its phase may end at this step) */
        } else if (mode == (int32_t)DOCK_MODE_SS_PARALLEL) {
            /* e = y_B - y_off of a path parallel to the x axis: de/dt = v_y as well */
            st = dock_pid_step_rate(&s.pid, &pid, y - s.offset_y_m, input->vel_y_mps,
                                    params->dt_s, &u_pid, &flags);
            heading = -u_pid;
        } else {
            heading = ss_final_heading(params, &s, x, y);
        }
        if (surge > params->surge_max_mps) {
            surge = params->surge_max_mps; /* u_dock above the vehicle's top speed, or the slide-out */
            flags |= DOCK_FLAG_OUTPUT_SATURATED;
        }
        if (st == DOCK_OK) {
            st = dock_angle_wrap(heading, &heading);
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
