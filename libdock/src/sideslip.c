/**
 * @file sideslip.c
 * @brief Sideslip docking guidance (survey eqs. 13-21, Park et al. [33]); see sideslip.h.
 */
#include "libdock/sideslip.h"

#include <math.h>
#include <stddef.h>

#include "dock_law_core.h"
#include "libdock/dock_angle.h"

#if DOCK_PARAM_NAMES
static const char *const k_ss_offset_modes[] = {"fixed", "planned"}; /* dock_sideslip_offset_mode_t */
static const char *const k_ss_blends[] = {"printed", "endpoints"};   /* dock_sideslip_blend_t */
#endif

/* Parameter rows (docs/parameters.md): REAL(field, unit, min, max, default), ranges inclusive;
 * CHOICE(field, names, n, default). */
#define SS_ROWS(REAL, CHOICE)                                                                                          \
    DOCK_PARAM_DT_ROW(REAL)                                                                                            \
    REAL(kp_rad_per_m, "rad/m", 0.0f, DOCK_PARAM_MAX_FINITE, 0.18f)                                                    \
    REAL(ki_rad_per_m_s, "rad/(m s)", 0.0f, DOCK_PARAM_MAX_FINITE, 0.004f)                                             \
    REAL(kd_rad_s_per_m, "rad s/m", 0.0f, DOCK_PARAM_MAX_FINITE, 0.3f)                                                 \
    REAL(integral_limit_rad, "rad", 0.0f, DOCK_PARAM_MAX_FINITE, 0.9f)                                                 \
    REAL(heading_limit_rad, "rad", DOCK_PARAM_MIN_POSITIVE, DOCK_HALF_PI_F, 70.0f * DOCK_DEG_TO_RAD_F)                 \
    REAL(settle_cross_track_m, "m", DOCK_PARAM_MIN_POSITIVE, DOCK_PARAM_MAX_FINITE, 0.5f)                              \
    REAL(settle_lateral_speed_mps, "m/s", DOCK_PARAM_MIN_POSITIVE, DOCK_MAX_ABS_SPEED_MPS, 0.02f)                      \
    REAL(settle_rate_radps, "rad/s", DOCK_PARAM_MIN_POSITIVE, DOCK_PARAM_MAX_FINITE, 0.005f)                           \
    REAL(settle_time_s, "s", 0.0f, 1.0e5f, 10.0f)                                                                      \
    REAL(offset_gain, "1", 0.0f, 100.0f, 0.8f)                                                                         \
    REAL(offset_along_gain, "1", 0.0f, 10.0f, 0.15f)                                                                   \
    REAL(offset_max_m, "m", 0.0f, DOCK_MAX_ABS_POSITION_M, 25.0f)                                                      \
    REAL(slide_surge_gain, "1", 1.0f, 10.0f, 1.5f)                                                                     \
    REAL(slide_max_time_s, "s", DOCK_PARAM_MIN_POSITIVE, 1.0e5f, 120.0f)                                               \
    REAL(surge_max_mps, "m/s", DOCK_PARAM_MIN_POSITIVE, DOCK_MAX_ABS_SPEED_MPS, 1.5f)                                  \
    REAL(final_distance_m, "m", DOCK_PARAM_MIN_POSITIVE, DOCK_MAX_ABS_POSITION_M, 20.0f)                               \
    REAL(lateral_floor_m, "m", DOCK_PARAM_MIN_POSITIVE, DOCK_MAX_ABS_POSITION_M, 1.0f)                                 \
    CHOICE(offset_mode, k_ss_offset_modes, 2, DOCK_SIDESLIP_OFFSET_FIXED)                                              \
    REAL(offset_m, "m", 0.0f, DOCK_MAX_ABS_POSITION_M, 3.0f)                                                           \
    REAL(offset_min_current_mps, "m/s", 0.0f, DOCK_MAX_ABS_SPEED_MPS, 0.05f)                                           \
    CHOICE(final_blend, k_ss_blends, 2, DOCK_SIDESLIP_BLEND_PRINTED)                                                   \
    DOCK_PARAM_PID_DERIVATIVE_ROWS(REAL, CHOICE)

#define DOCK_PARAM_STRUCT dock_sideslip_params_t
DOCK_PARAM_LAW_TABLE(sideslip, SS_ROWS);

dock_status_t dock_sideslip_check(const dock_sideslip_params_t *params, int32_t *bad_index)
{
    return DOCK_PARAM_LAW_ROWS_STATUS(sideslip, SS_ROWS, bad_index);
}

/* 1 when the state is initialised and in one of this law's modes (0 for NULL). */
static uint8_t ss_state_ok(const dock_sideslip_state_t *state)
{
    return dock_law_core_ok(DOCK_LAW_CORE_OF(state), DOCK_SIDESLIP_INIT_MARKER, (int32_t)DOCK_MODE_SS_CROSS_TRACK,
                            (int32_t)DOCK_MODE_SS_FINAL);
}

static float ss_max3(float a, float b, float c)
{
    const float m = (a > b) ? a : b;
    return (m > c) ? m : c;
}

/* Offset of the parallel path, on the side the current comes from (see sideslip.h): fixed,
 * y_off = -sgn(v_c) offset_m (0 when |v_c| < offset_min_current_mps); or planned,
 * y_off = -sgn(v_c) min(offset_max_m, offset_gain |v_c| final_distance_m / u_transit). */
static float ss_plan_offset(const dock_sideslip_params_t *p, float v_c, float u_transit)
{
    float mag;
    float off;
    if (p->offset_mode == (int32_t)DOCK_SIDESLIP_OFFSET_FIXED) {
        mag = (fabsf(v_c) < p->offset_min_current_mps) ? 0.0f : p->offset_m;
    } else {
        mag = p->offset_gain * fabsf(v_c) * p->final_distance_m / u_transit;
        if (mag > p->offset_max_m) {
            mag = p->offset_max_m;
        }
    }
    if (mag <= 0.0f) {
        off = 0.0f;
    } else if (v_c > 0.0f) {
        off = -mag;
    } else if (v_c < 0.0f) {
        off = mag;
    } else {
        off = 0.0f;
    }
    return off;
}

/* 1 when y has reached (or passed) the offset path, seen from the centre line. */
static uint8_t ss_offset_reached(float y, float y_off)
{
    uint8_t reached;
    if (y_off > 0.0f) {
        reached = (y >= y_off) ? 1u : 0u;
    } else if (y_off < 0.0f) {
        reached = (y <= y_off) ? 1u : 0u;
    } else {
        reached = 1u; /* no offset: nothing to slide out to */
    }
    return reached;
}

/* Final blend, eqs. (13)-(21) (sideslip.h): the printed (19)-(20), or the endpoints reading. */
static float ss_final_heading(const dock_sideslip_params_t *p, const dock_sideslip_state_t *s, float x, float y)
{
    const uint8_t printed = (p->final_blend == (int32_t)DOCK_SIDESLIP_BLEND_PRINTED) ? 1u : 0u;
    const float ex = -x;
    const float ey = -y;
    const float rho = sqrtf((ex * ex) + (ey * ey));
    const float ex_pos = (ex > 0.0f) ? ex : 0.0f;
    const float chi = ((ex_pos > 0.0f) || (fabsf(ey) > 0.0f)) ? atan2f(ey, ex) : 0.0f;
    const float floor_m = (printed != 0u) ? DOCK_SIDESLIP_EPS_M : p->lateral_floor_m;
    const float w1 = ex_pos / ss_max3(ex_pos, s->ex0_m, DOCK_SIDESLIP_EPS_M);
    const float w2 = fabsf(ey) / ss_max3(fabsf(ey), s->ey0_m, floor_m);
    const float w3 = rho / ss_max3(rho, s->rho0_m, DOCK_SIDESLIP_EPS_M);
    const float psi_station = 0.0f;
    float alpha;
    float gamma;
    if (printed != 0u) {
        alpha = ((1.0f - w2) * s->beta0_rad) + (w2 * chi);         /* (19) as printed */
        gamma = ((1.0f - w1) * psi_station) + (w2 * s->beta0_rad); /* (20) as printed */
    } else {
        alpha = ((1.0f - w2) * psi_station) + (w2 * chi);
        gamma = ((1.0f - w1) * psi_station) + (w1 * s->beta0_rad);
    }
    return ((1.0f - w3) * alpha) + (w3 * gamma); /* (21) */
}

/* Start of a step: UNINIT begins in CROSS_TRACK. Change point 3 (d = -x_B <= final_distance_m),
 * from any earlier phase, enters FINAL and freezes the manoeuvre's start values beta_0 (the
 * previous heading reference, clamped to +-pi/2), e_x0, |e_y0|, rho_0 (eqs. 16-18). */
static int32_t ss_start(dock_sideslip_state_t *s, const dock_sideslip_params_t *p, const dock_input_t *in)
{
    const float x = in->x_m;
    const float y = in->y_m;
    const float d = -x;
    int32_t mode = s->core.mode;
    if (mode == (int32_t)DOCK_MODE_UNINIT) {
        mode = (int32_t)DOCK_MODE_SS_CROSS_TRACK;
    }
    if ((mode != (int32_t)DOCK_MODE_SS_FINAL) && (d <= p->final_distance_m)) {
        s->beta0_rad = (s->core.has_output != 0u)
                           ? dock_clamp(s->core.last_heading_ref_rad, -DOCK_HALF_PI_F, DOCK_HALF_PI_F)
                           : 0.0f;
        s->ex0_m = (d > 0.0f) ? d : 0.0f;
        s->ey0_m = fabsf(y);
        s->rho0_m = sqrtf((x * x) + (y * y));
        mode = (int32_t)DOCK_MODE_SS_FINAL;
    }
    return mode;
}

/* Change point 1 test (sideslip.h): the time |e| <= settle_cross_track_m, |v_y| <=
 * settle_lateral_speed_mps and beta inside a band of settle_rate_radps * settle_time_s (a bound on
 * its mean rate, not a per-step rate, which every navigation fix's kp * dy would reset at
 * Level 2) have held; the first step (no previous beta) never counts. */
static void ss_settle(dock_sideslip_state_t *s, const dock_sideslip_params_t *p, const dock_input_t *in, float beta)
{
    const float band_rad = p->settle_rate_radps * p->settle_time_s;
    if ((s->core.has_output == 0u) || (fabsf(in->y_m) > p->settle_cross_track_m) ||
        (fabsf(in->vel_y_mps) > p->settle_lateral_speed_mps)) {
        s->settle_timer_s = 0.0f;
    } else if (s->settle_timer_s <= 0.0f) {
        s->settle_beta_min_rad = beta; /* a window starts */
        s->settle_beta_max_rad = beta;
        s->settle_timer_s = p->dt_s;
    } else {
        s->settle_beta_min_rad = (beta < s->settle_beta_min_rad) ? beta : s->settle_beta_min_rad;
        s->settle_beta_max_rad = (beta > s->settle_beta_max_rad) ? beta : s->settle_beta_max_rad;
        if ((s->settle_beta_max_rad - s->settle_beta_min_rad) > band_rad) {
            s->settle_beta_min_rad = beta; /* left the band: a new window */
            s->settle_beta_max_rad = beta;
            s->settle_timer_s = p->dt_s;
        } else {
            s->settle_timer_s += p->dt_s;
        }
    }
}

/* Cross-track phase: beta = -PID(e = y_B), D per derivative_source (the backward difference of e,
 * or v_y over ground: path along the x axis). At change point 1 it holds beta_1, plans y_off on the side the current
 * comes from with the final manoeuvre's transit speed u_t = max(u_dock + kappa u_c, 0.1 u_dock)
 * and returns SLIDE_OUT, or PARALLEL when y_off is already reached; else CROSS_TRACK. This step's
 * output is the PID's either way. */
static int32_t ss_cross_track(dock_sideslip_state_t *s, const dock_sideslip_params_t *p, const dock_input_t *in,
                              dock_law_work_t *w)
{
    const dock_pid_params_t pid = DOCK_LAW_PID_OF(p);
    float u_pid = 0.0f;
    int32_t mode = (int32_t)DOCK_MODE_SS_CROSS_TRACK;
    w->status =
        dock_law_pid_step(&s->pid, &pid, p->derivative_source, in->y_m, in->vel_y_mps, p->dt_s, &u_pid, &w->flags);
    w->heading_ref_rad = -u_pid;
    if (w->status == DOCK_OK) {
        ss_settle(s, p, in, w->heading_ref_rad);
        if (s->settle_timer_s >= p->settle_time_s) {
            const float u_dock = in->dock_speed_mps;
            float u_transit = u_dock + (p->offset_along_gain * in->current_x_mps);
            if (u_transit < (0.1f * u_dock)) {
                u_transit = 0.1f * u_dock;
            }
            s->beta_hold_rad = w->heading_ref_rad;
            s->offset_y_m = ss_plan_offset(p, in->current_y_mps, u_transit);
            if (ss_offset_reached(in->y_m, s->offset_y_m) != 0u) {
                mode = (int32_t)DOCK_MODE_SS_PARALLEL;
                if (fabsf(s->offset_y_m) > 0.0f) {
                    /* the error's reference moves to y_off: no derivative of the jump */
                    (void)dock_pid_restart_derivative(&s->pid);
                }
            } else {
                mode = (int32_t)DOCK_MODE_SS_SLIDE_OUT;
            }
            s->settle_timer_s = 0.0f; /* from here on: time spent sliding out */
        }
    }
    return mode;
}

/* Slide-out phase: heading held at beta_1, surge slide_surge_gain * u_dock. Change point 2 (y_B
 * reaches y_off), or an abort (drifting the wrong way by more than settle_cross_track_m, or
 * longer than slide_max_time_s), returns PARALLEL, whose output this step then takes. The PID is
 * not stepped: its integral (the crab angle) is kept for the parallel phase, and its derivative
 * is restarted there. */
static int32_t ss_slide_out(dock_sideslip_state_t *s, const dock_sideslip_params_t *p, const dock_input_t *in,
                            dock_law_work_t *w)
{
    const float y = in->y_m;
    const float wrong_way = (s->offset_y_m > 0.0f) ? -y : y; /* > 0: away from the offset side */
    int32_t mode = (int32_t)DOCK_MODE_SS_SLIDE_OUT;
    s->settle_timer_s += p->dt_s;
    if ((ss_offset_reached(y, s->offset_y_m) != 0u) || (wrong_way > p->settle_cross_track_m) ||
        (s->settle_timer_s > p->slide_max_time_s)) {
        mode = (int32_t)DOCK_MODE_SS_PARALLEL;
        /* The error's reference moves to y_off, and the PID's previous error is as old as the
         * slide-out: the parallel phase's derivative starts afresh (D = 0 on its first step with
         * error_difference), the integral (the crab angle) is kept. */
        (void)dock_pid_restart_derivative(&s->pid);
    } else {
        w->heading_ref_rad = s->beta_hold_rad;
        w->surge_ref_mps = p->slide_surge_gain * in->dock_speed_mps;
    }
    return mode;
}

/* Parallel phase: beta = -PID(e = y_B - y_off) on the path parallel to the x axis (D per
 * derivative_source; de/dt = v_y here too). */
static int32_t ss_parallel(dock_sideslip_state_t *s, const dock_sideslip_params_t *p, const dock_input_t *in,
                           dock_law_work_t *w)
{
    const dock_pid_params_t pid = DOCK_LAW_PID_OF(p);
    float u_pid = 0.0f;
    w->status = dock_law_pid_step(&s->pid, &pid, p->derivative_source, in->y_m - s->offset_y_m, in->vel_y_mps, p->dt_s,
                                  &u_pid, &w->flags);
    w->heading_ref_rad = -u_pid;
    return (int32_t)DOCK_MODE_SS_PARALLEL;
}

dock_status_t dock_sideslip_step(dock_sideslip_state_t *state, const dock_sideslip_params_t *params,
                                 const dock_input_t *input, dock_output_t *output)
{
    dock_status_t st = dock_law_step_begin(DOCK_LAW_CORE_OF(state), ss_state_ok(state), params,
                                           dock_sideslip_check(params, NULL), input, output);
    if (st == DOCK_OK) {
        dock_sideslip_state_t s = *state;               /* work on a copy: the state changes only on success */
        dock_law_work_t w = dock_law_work_start(input); /* heading 0, surge u_dock */
        int32_t mode = ss_start(&s, params, input);
        if (mode == (int32_t)DOCK_MODE_SS_CROSS_TRACK) {
            mode = ss_cross_track(&s, params, input, &w);
        } else {
            if (mode == (int32_t)DOCK_MODE_SS_SLIDE_OUT) {
                mode = ss_slide_out(&s, params, input, &w);
            }
            if (mode == (int32_t)DOCK_MODE_SS_PARALLEL) {
                mode = ss_parallel(&s, params, input, &w);
            } else if (mode == (int32_t)DOCK_MODE_SS_FINAL) {
                w.heading_ref_rad = ss_final_heading(params, &s, input->x_m, input->y_m);
            } else {
                /* SLIDE_OUT: output computed above */
            }
        }
        /* u_dock above the vehicle's top speed, or the slide-out */
        w.surge_ref_mps =
            dock_clamp_flag(w.surge_ref_mps, 0.0f, params->surge_max_mps, DOCK_FLAG_OUTPUT_SATURATED, &w.flags);
        if (w.status == DOCK_OK) {
            w.status = dock_angle_wrap(w.heading_ref_rad, &w.heading_ref_rad);
        }
        dock_law_current_flag(input, &w.flags);
        st = dock_law_step_end(&s.core, mode, &w, input, output);
        if (st == DOCK_OK) {
            *state = s;
        }
    }
    return st;
}
