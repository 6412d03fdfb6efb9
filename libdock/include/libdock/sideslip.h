/**
 * @file sideslip.h
 * @brief Sideslip docking guidance (survey Section III-F, eqs. 13-21, after Park et al., ref. [33]).
 *
 * Phases (dock_mode_t):
 *  - DOCK_MODE_SS_CROSS_TRACK: cross-track PID (dock_pid.h) on e = y_B, psi_d = -PID(e) = beta.
 *    In this phase and in SS_PARALLEL the PID's derivative comes from derivative_source as in
 *    cross_track.h: the backward difference of e (error_difference, default) or v_y over ground
 *    (measured_rate, our option: both paths are parallel to the x axis, so de/dt = v_y), through
 *    the optional filter derivative_filter_tau_s.
 *    Change point 1 ("beta has settled"): for settle_time_s without interruption
 *    |e| <= settle_cross_track_m, |dy_B/dt| (vel_y_mps, over ground) <= settle_lateral_speed_mps
 *    and beta stays inside a band of settle_rate_radps * settle_time_s over the window (its mean
 *    rate is at most settle_rate_radps; a per-step rate bound would be reset by every
 *    navigation fix at Level 2). The first step (no previous beta) never counts.
 *    At change point 1 the offset y_off of the parallel path is fixed (frozen) on the side the
 *    current comes from (v_c = current_y_mps: a current towards +y comes from the -y side):
 *      offset_mode = fixed (default, the survey: "until the cross-track error is around 3 m on the
 *      side from where the current is coming"): y_off = -sgn(v_c) offset_m, and y_off = 0 when
 *      |v_c| < offset_min_current_mps (no current, no side: our reading of the case the text
 *      leaves open);
 *      offset_mode = planned (our option): y_off = -sgn(v_c) * min(offset_max_m, offset_gain *
 *      |v_c| * final_distance_m / u_t), u_t = max(u_dock + offset_along_gain * u_c, 0.1 u_dock),
 *      about the distance the current carries the vehicle across during the final manoeuvre
 *      (4.8 m for v_c = 0.3 m/s, u_c = 0, u_dock = 1 m/s), continuous in v_c and 0 without current.
 *    When the vehicle is already at (or beyond) y_off, in particular y_off = 0, the slide-out is
 *    skipped and the law goes straight on to SS_PARALLEL.
 *  - DOCK_MODE_SS_SLIDE_OUT: heading held at beta_1 (the PID output at change point 1), surge
 *    raised to min(slide_surge_gain * u_dock, surge_max_mps). With the crab angle pointing into the
 *    current, the extra speed carries the vehicle upstream. Change point 2: y_B reaches y_off
 *    ((y_B - y_off) sgn(y_off) <= 0). Abort (also to SS_PARALLEL) when the vehicle drifts the wrong
 *    way by more than settle_cross_track_m or after slide_max_time_s. The output of the step on
 *    which a phase ends is already the next phase's. The PID is not stepped here (its
 *    integral is kept); when the parallel phase starts, its derivative is restarted
 *    (dock_pid_restart_derivative: D = 0 on its first error_difference step), so neither the
 *    jump of the error's reference to y_B - y_off nor the slide-out's stale previous error is
 *    differenced into a kick. The same restart when change point 1 finds y_off already reached
 *    (y_off != 0).
 *    Change point 1 latches beta_1, one sample of the PID output (P, I and D of that step): a
 *    noisy e at that step is held as the slide-out heading (docs/fidelity.md).
 *  - DOCK_MODE_SS_PARALLEL: the PID on e = y_B - y_off (path parallel to the axis), surge u_dock.
 *  - DOCK_MODE_SS_FINAL (change point 3: d = -x_B <= final_distance_m, entered from any phase):
 *    with the vector from the AUV to the station e_x = -x_B, e_y = -y_B, rho = |(e_x, e_y)|
 *    (eqs. 13-14), chi_s = atan2(e_y, e_x) (line-of-sight bearing to the station) and the values
 *    at the start of the manoeuvre (index 0), beta_0 = the heading reference of the previous step:
 *      w1 = max(e_x,0) / max(e_x, e_x0, eps),  w3 = rho / max(rho, rho0, eps)    (eqs. 16, 18)
 *      w2 = |e_y| / max(|e_y|, |e_y0|, floor)                                   (eq. 17)
 *    Sign reading of eq. (17): e_y and e_y0 are signed (either side of the axis), and
 *    e_y / max(e_y, e_y0) leaves [0, 1] (eq. 15) whenever they are negative; the magnitudes keep
 *    w2 in [0, 1] with w2 = 1 at the start and w2 -> 0 on the axis. floor = eps for the printed
 *    blend (a guard of 0 / 0 only), lateral_floor_m for the endpoints blend.
 *      final_blend = printed (default, eqs. 19-21 as printed):
 *        alpha = (1 - w2) beta_0 + w2 chi_s,  gamma = (1 - w1) psi_D + w2 beta_0,
 *        psi_d = (1 - w3) alpha + w3 gamma,  psi_D = 0,  surge u_dock.
 *        Then psi_d = beta_0 when the manoeuvre starts (w1 = w2 = w3 = 1) and psi_d -> beta_0 as
 *        rho -> 0 (w2, w3 -> 0): the printed weights bring the heading back to the crab angle, not
 *        to psi_D (docs/fidelity.md measures it);
 *      final_blend = endpoints (our option, docs/conventions.md): psi_D in (19) where beta_0 is
 *        printed and w1 in (20) where w2 is printed: alpha = (1 - w2) psi_D + w2 chi_s,
 *        gamma = (1 - w1) psi_D + w1 beta_0, so that psi_d = beta_0 at the start and
 *        psi_d -> psi_D = 0 as rho -> 0, continuous in between.
 * Flags: DOCK_FLAG_MODE_CHANGED (also on the first valid step), PID flags, DOCK_FLAG_OUTPUT_SATURATED
 * (surge clamped to surge_max_mps), DOCK_FLAG_PAST_STATION, DOCK_FLAG_CURRENT_EXCEEDS_SPEED (informative).
 */
#ifndef LIBDOCK_SIDESLIP_H
#define LIBDOCK_SIDESLIP_H

#include "libdock/dock_pid.h"
#include "libdock/dock_types.h"

#ifdef __cplusplus
extern "C" {
#endif

#define DOCK_SIDESLIP_INIT_MARKER 0x53534C50u /**< "SSLP" */

/** Where the parallel path lies (parameter offset_mode). */
typedef enum {
    DOCK_SIDESLIP_OFFSET_FIXED = 0,  /**< "fixed": |y_off| = offset_m on the side the current comes from (survey) */
    DOCK_SIDESLIP_OFFSET_PLANNED = 1 /**< "planned": y_off planned from the current (ours, see above) */
} dock_sideslip_offset_mode_t;

/** The final manoeuvre's blend (parameter final_blend). */
typedef enum {
    DOCK_SIDESLIP_BLEND_PRINTED = 0,  /**< "printed": eqs. (19)-(20) as printed */
    DOCK_SIDESLIP_BLEND_ENDPOINTS = 1 /**< "endpoints": psi_D in (19), w1 in (20) (ours, see above) */
} dock_sideslip_blend_t;
#define DOCK_SIDESLIP_EPS_M 1.0e-3f /**< floor of the e_x and rho denominators [m] */

/** Parameters (defaults in brackets; docs/parameters.md). */
typedef struct {
    float dt_s;                     /**< guidance step [s] (0.1) */
    float kp_rad_per_m;             /**< PID kp [rad/m] (0.18) */
    float ki_rad_per_m_s;           /**< PID ki [rad/(m s)] (0.004) */
    float kd_rad_s_per_m;           /**< PID kd [rad s/m] on de/dt [m/s] (0.3) */
    float integral_limit_rad;       /**< |ki*I| limit [rad] (0.9) */
    float heading_limit_rad;        /**< |beta| limit [rad], (0, pi/2] (1.2217: 70 deg) */
    float settle_cross_track_m;     /**< change point 1: |e| bound [m] (0.5) */
    float settle_lateral_speed_mps; /**< change point 1: |dy/dt| over ground bound [m/s] (0.02) */
    float settle_rate_radps;        /**< change point 1: |d beta/dt| bound [rad/s] (0.005) */
    float settle_time_s;            /**< change point 1: time both hold [s] (10) */
    float offset_gain;              /**< k_off of the planned offset [1] (0.8) */
    float offset_along_gain;        /**< kappa: the final manoeuvre's transit speed is u_dock + kappa u_c [1] (0.15) */
    float offset_max_m;             /**< largest |y_off| [m] (25) */
    float slide_surge_gain;         /**< slide-out surge / u_dock [1] (1.5), >= 1 */
    float slide_max_time_s;         /**< longest slide-out before SS_PARALLEL takes over [s] (120) */
    float surge_max_mps;            /**< largest surge reference [m/s] (1.5) */
    float final_distance_m;         /**< change point 3, d = -x_B [m] (20) */
    float lateral_floor_m;          /**< floor of the w2 denominator of the endpoints blend [m] (1.0), > 0 */
    int32_t offset_mode;            /**< dock_sideslip_offset_mode_t: fixed (0, default) or planned (1) */
    float offset_m;                 /**< fixed offset |y_off| [m] (3.0, the survey's "around 3 m") */
    float offset_min_current_mps;   /**< fixed offset: |v_c| below this has no side, y_off = 0 [m/s] (0.05) */
    int32_t final_blend;            /**< dock_sideslip_blend_t: printed (0, default) or endpoints (1) */
    int32_t derivative_source; /**< dock_pid_derivative_source_t: error_difference (0, default) or measured_rate (1) */
    float derivative_filter_tau_s; /**< first-order filter of the derivative [s], [0, 1e4] (0: none) */
} dock_sideslip_params_t;

/** State (caller-owned). */
typedef struct {
    dock_law_core_t core;      /**< marker DOCK_SIDESLIP_INIT_MARKER, mode (UNINIT or SS_*), held heading */
    dock_pid_state_t pid;      /**< cross-track PID */
    float settle_timer_s;      /**< time the change-point-1 conditions have held [s] */
    float settle_beta_min_rad; /**< smallest beta of the current settle window [rad] */
    float settle_beta_max_rad; /**< largest beta of the current settle window [rad] */
    float beta_hold_rad;       /**< beta_1, held during the slide-out [rad] */
    float offset_y_m;          /**< y_off planned at change point 1 [m] */
    float beta0_rad;           /**< beta_0 at change point 3 [rad] */
    float ex0_m;               /**< e_x,0 [m] */
    float ey0_m;               /**< |e_y,0| [m] */
    float rho0_m;              /**< rho_0 [m] */
} dock_sideslip_state_t;

/**
 * Writes the defaults above (the law's parameter rows, dock_params.h).
 * @return DOCK_OK; DOCK_E_NULL (nothing written).
 */
dock_status_t dock_sideslip_default_params(dock_sideslip_params_t *params);

/**
 * Checks the parameter rows (the law's table, dock_law_param_table; their ranges are listed in
 * docs/parameters.md); no pair of sideslip parameters is ordered, so there is no rule between
 * them and DOCK_E_PARAM_ORDER does not occur.
 * @return DOCK_OK; DOCK_E_NULL; DOCK_E_PARAM_NONFINITE; DOCK_E_PARAM_RANGE.
 */
dock_status_t dock_sideslip_validate(const dock_sideslip_params_t *params);

/**
 * Validates params, then resets the state. On an error with state not NULL (params NULL or
 * rejected) the marker is cleared and nothing else is written: a later step returns DOCK_E_STATE.
 * @return DOCK_OK; DOCK_E_NULL; the validate error.
 */
dock_status_t dock_sideslip_init(dock_sideslip_state_t *state, const dock_sideslip_params_t *params);

/**
 * Every field 0 (the PID, timers and planned values zeroed, mode UNINIT, no held heading), then the marker:
 * the state of a good init, from any bytes. @return DOCK_OK; DOCK_E_NULL.
 */
dock_status_t dock_sideslip_reset(dock_sideslip_state_t *state);

/**
 * One guidance step.
 * @return DOCK_OK; DOCK_E_NULL; DOCK_E_STATE (marker or mode invalid); the validate error (params re-checked
 *         every step); DOCK_E_INPUT_NONFINITE / DOCK_E_INPUT_RANGE (dock_input_check). On every
 *         error the safe output (dock_common.h) is written when output is not NULL, and the
 *         state is untouched.
 */
dock_status_t dock_sideslip_step(dock_sideslip_state_t *state, const dock_sideslip_params_t *params,
                                 const dock_input_t *input, dock_output_t *output);

#ifdef __cplusplus
}
#endif

#endif /* LIBDOCK_SIDESLIP_H */
