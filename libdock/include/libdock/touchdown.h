/**
 * @file touchdown.h
 * @brief Touchdown alignment docking guidance (survey Section III-E, eqs. 9-12; Park et al.,
 *        ref. [31]): cross-track guidance with a crab angle, then a cosine final alignment that
 *        brings the heading to the station heading (0) at the station.
 *
 * Phase DOCK_MODE_TD_CROSS_TRACK: the cross-track PID (cross_track.h) gives the crab angle
 *     beta = wrap(-PID(y_B)),  psi_d = beta,
 * its derivative by derivative_source as in cross_track.h: the backward difference of e = y_B
 * (error_difference, default: III-E's "conventional PID") or de/dt = v_y over ground
 * (measured_rate, our option), through the optional filter derivative_filter_tau_s.
 * Each step it computes, with d = -x_B (eq. 9),
 *     d_f = k * |beta * pi * u_dock / (2 r_max)|      (eqs. 11-12: d_f,min from the peak rate of (10))
 * and switches to DOCK_MODE_TD_FINAL_ALIGN (DOCK_FLAG_MODE_CHANGED) on the first step with
 * d <= d_f, freezing beta and d_f. Phase DOCK_MODE_TD_FINAL_ALIGN (eq. 10, docs/conventions.md):
 *     psi_d = -(beta/2) cos(pi * s) + beta/2,   s = clamp(d / d_f, 0, 1)
 * so psi_d = beta at d = d_f and 0 at d <= 0. The switch is latched until reset: if d grows
 * again (e.g. a head current pushes the vehicle back) s is clamped to 1 and the law holds the
 * frozen crab angle beta; it never returns to the cross-track phase. If the frozen d_f is below
 * DOCK_TOUCHDOWN_MIN_DF_M (beta ~ 0: nothing to align) psi_d = 0. The PID is not stepped during
 * the final alignment (its integrator keeps its value). surge_ref = u_dock in both phases.
 * DOCK_FLAG_PAST_STATION when x_B >= 0.
 * The latch takes one sample: beta and d_f are the PID output of the switching step, P, I and
 * D together. A noisy e (a USBL fix's jump of y_B, differenced into kd * jump / dt_s) is frozen
 * into beta for the whole alignment and into d_f (proportional to |beta|): the latch does not
 * average. docs/fidelity.md measures what this does at Levels 2 and 3.
 */
#ifndef LIBDOCK_TOUCHDOWN_H
#define LIBDOCK_TOUCHDOWN_H

#include "libdock/dock_angle.h"
#include "libdock/dock_pid.h"
#include "libdock/dock_types.h"

#ifdef __cplusplus
extern "C" {
#endif

/** Marker stored in an initialised state (ASCII "TDWN"). */
#define DOCK_TOUCHDOWN_INIT_MARKER 0x5444574Eu

#define DOCK_TOUCHDOWN_DEFAULT_KP_RAD_PER_M       0.18f  /**< default kp [rad/m] (as cross_track.h) */
#define DOCK_TOUCHDOWN_DEFAULT_KI_RAD_PER_M_S     0.004f /**< default ki [rad/(m s)] (as cross_track.h) */
#define DOCK_TOUCHDOWN_DEFAULT_KD_RAD_S_PER_M     0.2f /**< default kd [rad s/m] (per m/s of de/dt; as cross_track.h) */
#define DOCK_TOUCHDOWN_DEFAULT_INTEGRAL_LIMIT_RAD 1.0f /**< default |ki*I| limit [rad] (as cross_track.h) */
#define DOCK_TOUCHDOWN_DEFAULT_HEADING_LIMIT_RAD  (DOCK_PI_F / 3.0f) /**< default |beta| limit [rad] (60 deg) */
#define DOCK_TOUCHDOWN_DEFAULT_YAW_RATE_MAX_RADPS 0.3f /**< default r_max [rad/s] (assumed vehicle yaw-rate limit) */
#define DOCK_TOUCHDOWN_DEFAULT_MARGIN_K           1.5f /**< default k of eq. 12 [1] */
#define DOCK_TOUCHDOWN_MAX_HEADING_LIMIT_RAD      DOCK_HALF_PI_F /**< largest accepted heading limit [rad] (90 deg) */
#define DOCK_TOUCHDOWN_MIN_YAW_RATE_MAX_RADPS     1.0e-3f /**< smallest accepted r_max [rad/s] (keeps d_f finite) */
#define DOCK_TOUCHDOWN_MAX_MARGIN_K               100.0f  /**< largest accepted k [1] */
#define DOCK_TOUCHDOWN_MIN_DF_M                   1.0e-3f /**< d_f below this: no alignment needed, psi_d = 0 [m] */

/** Parameters. */
typedef struct {
    float dt_s;               /**< guidance step [s] (PID integration step), 0 < dt_s <= DOCK_MAX_DT_S; default 0.1 */
    float kp_rad_per_m;       /**< cross-track proportional gain [rad/m], >= 0; default 0.18 */
    float ki_rad_per_m_s;     /**< cross-track integral gain [rad/(m s)], >= 0; default 0.004 */
    float kd_rad_s_per_m;     /**< cross-track derivative gain [rad s/m] on de/dt [m/s], >= 0; default 0.2 */
    float integral_limit_rad; /**< anti-windup limit of |ki*I| [rad], >= 0; default 1.0 */
    float heading_limit_rad;  /**< limit of |beta| [rad], 0 < limit <= pi/2; default pi/3 */
    float yaw_rate_max_radps; /**< r_max, the vehicle's yaw-rate limit [rad/s], DOCK_TOUCHDOWN_MIN_YAW_RATE_MAX_RADPS <=
                                 r_max <= DOCK_MAX_ABS_YAW_RATE_RADPS; default 0.3 */
    float margin_k; /**< k of eq. 12 (d_f = k d_f,min) [1], 1 <= k <= DOCK_TOUCHDOWN_MAX_MARGIN_K; default 1.5 */
    int32_t derivative_source; /**< dock_pid_derivative_source_t: error_difference (0, default) or measured_rate (1) */
    float derivative_filter_tau_s; /**< first-order filter of the derivative [s], [0, 1e4]; default 0 (none) */
} dock_touchdown_params_t;

/** State (caller-owned; never points at the params). */
typedef struct {
    dock_law_core_t
        core; /**< marker DOCK_TOUCHDOWN_INIT_MARKER, mode (UNINIT, TD_CROSS_TRACK or TD_FINAL_ALIGN), held heading */
    dock_pid_state_t pid; /**< cross-track PID on e = y_B */
    float beta_rad;       /**< crab angle beta: latest in cross-track, frozen in final alignment [rad] */
    float d_f_m;          /**< switch distance d_f: latest in cross-track, frozen in final alignment [m] */
} dock_touchdown_state_t;

/**
 * Writes the defaults above (the law's parameter rows, dock_params.h).
 * @return DOCK_OK; DOCK_E_NULL (nothing written).
 */
dock_status_t dock_touchdown_default_params(dock_touchdown_params_t *params);

/**
 * Checks the parameter rows (the law's table, dock_law_param_table; their ranges are listed in
 * docs/parameters.md).
 * @return DOCK_OK; DOCK_E_NULL; DOCK_E_PARAM_NONFINITE; DOCK_E_PARAM_RANGE.
 */
dock_status_t dock_touchdown_validate(const dock_touchdown_params_t *params);

/**
 * Validates params, then resets the state. On an error with state not NULL (params NULL or
 * rejected) the marker is cleared and nothing else is written: a later step returns DOCK_E_STATE.
 * @return DOCK_OK; DOCK_E_NULL; the validate error.
 */
dock_status_t dock_touchdown_init(dock_touchdown_state_t *state, const dock_touchdown_params_t *params);

/**
 * Every field 0 (the PID, beta and d_f zeroed, mode UNINIT, no held heading), then the marker:
 * the state of a good init, from any bytes. @return DOCK_OK; DOCK_E_NULL.
 */
dock_status_t dock_touchdown_reset(dock_touchdown_state_t *state);

/**
 * One guidance step.
 * @return DOCK_OK; DOCK_E_NULL; DOCK_E_STATE (marker or mode invalid, PID state, beta or d_f not finite, d_f < 0); the
 * validate error (params re-checked every step); DOCK_E_INPUT_NONFINITE / DOCK_E_INPUT_RANGE (dock_input_check). On
 * every error the safe output (dock_common.h) is written when output is not NULL, and the state is untouched.
 */
dock_status_t dock_touchdown_step(dock_touchdown_state_t *state, const dock_touchdown_params_t *params,
                                  const dock_input_t *input, dock_output_t *output);

#ifdef __cplusplus
}
#endif

#endif /* LIBDOCK_TOUCHDOWN_H */
