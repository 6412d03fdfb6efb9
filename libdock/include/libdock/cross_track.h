/**
 * @file cross_track.h
 * @brief Cross-track docking guidance (survey Section III-C, eq. 8; refs. [4], [39]): a PID on the
 *        cross-track error with integral anti-windup (dock_pid.h; Fossen, ref. [40]).
 *
 *     e = y_B                                      (eq. 8)
 *     u = kp e + ki I + kd D     (I = integral of e dt) with |ki*I| <= integral_limit_rad,
 *                                |u| <= heading_limit_rad
 *     psi_d = wrap(-u),   surge_ref = u_dock
 *
 * Sign: e > 0 (vehicle to starboard of the centre line) gives psi_d < 0, i.e. the vehicle turns
 * back towards the line. The integral supplies the crab angle that holds the line in a cross
 * current. The derivative D (dock_pid.h), by derivative_source:
 *   error_difference (default; the survey's "PID control law, acting over e", III-C): the
 *     backward difference (e_k - e_{k-1}) / dt_s of e as the law sees it (dock_pid_step), so a
 *     jump of the position estimate (a USBL fix) enters as kd * jump / dt_s;
 *   measured_rate (our option): de/dt = v_y over ground (dock_input_t.vel_y_mps; the path is the
 *     x axis of {D}, so the two agree for a true position), and a jump moves psi_d by kp * dy
 *     only (dock_pid_step_rate);
 * either through a first-order filter of time constant derivative_filter_tau_s (0: none). Mode DOCK_MODE_CROSS_TRACK
 * (DOCK_FLAG_MODE_CHANGED on the first valid step); DOCK_FLAG_INTEGRATOR_LIMITED / DOCK_FLAG_OUTPUT_SATURATED from the
 * PID; DOCK_FLAG_PAST_STATION when x_B >= 0. Defaults: see docs/parameters.md for their derivation.
 */
#ifndef LIBDOCK_CROSS_TRACK_H
#define LIBDOCK_CROSS_TRACK_H

#include "libdock/dock_angle.h"
#include "libdock/dock_pid.h"
#include "libdock/dock_types.h"

#ifdef __cplusplus
extern "C" {
#endif

/** Marker stored in an initialised state (ASCII "XTRK"). */
#define DOCK_CROSS_TRACK_INIT_MARKER 0x5854524Bu

#define DOCK_CROSS_TRACK_DEFAULT_KP_RAD_PER_M       0.18f              /**< default kp [rad/m] (about 1 / 5.5 m) */
#define DOCK_CROSS_TRACK_DEFAULT_KI_RAD_PER_M_S     0.004f             /**< default ki [rad/(m s)] */
#define DOCK_CROSS_TRACK_DEFAULT_KD_RAD_S_PER_M     0.2f               /**< default kd [rad s/m] (per m/s of de/dt) */
#define DOCK_CROSS_TRACK_DEFAULT_INTEGRAL_LIMIT_RAD 1.0f               /**< default |ki*I| limit [rad] (57 deg) */
#define DOCK_CROSS_TRACK_DEFAULT_HEADING_LIMIT_RAD  (DOCK_PI_F / 3.0f) /**< default |psi_d| limit [rad] (60 deg) */
#define DOCK_CROSS_TRACK_MAX_HEADING_LIMIT_RAD      DOCK_HALF_PI_F /**< largest accepted heading limit [rad] (90 deg) */

/** Parameters. */
typedef struct {
    float dt_s;                /**< guidance step [s] (PID integration step), 0 < dt_s <= DOCK_MAX_DT_S; default 0.1 */
    float kp_rad_per_m;        /**< proportional gain [rad/m], >= 0; default 0.18 */
    float ki_rad_per_m_s;      /**< integral gain [rad/(m s)], >= 0; default 0.004 */
    float kd_rad_s_per_m;      /**< derivative gain [rad s/m] on de/dt [m/s], >= 0; default 0.2 */
    float integral_limit_rad;  /**< anti-windup limit of |ki*I| [rad], >= 0; default 1.0 */
    float heading_limit_rad;   /**< limit of |psi_d| [rad], 0 < limit <= pi/2; default pi/3 (60 deg) */
    int32_t derivative_source; /**< dock_pid_derivative_source_t: error_difference (0, default) or measured_rate (1) */
    float derivative_filter_tau_s; /**< first-order filter of the derivative [s], [0, 1e4]; default 0 (none) */
} dock_cross_track_params_t;

/** State (caller-owned; never points at the params). */
typedef struct {
    dock_law_core_t core; /**< marker DOCK_CROSS_TRACK_INIT_MARKER, mode (UNINIT or CROSS_TRACK), held heading */
    dock_pid_state_t pid; /**< PID on e */
} dock_cross_track_state_t;

/**
 * Writes the defaults above (the law's parameter rows, dock_params.h).
 * @return DOCK_OK; DOCK_E_NULL (nothing written).
 */
dock_status_t dock_cross_track_default_params(dock_cross_track_params_t *params);

/**
 * Checks the parameter rows (the law's table, dock_law_param_table; their ranges are listed in
 * docs/parameters.md).
 * @return DOCK_OK; DOCK_E_NULL; DOCK_E_PARAM_NONFINITE; DOCK_E_PARAM_RANGE.
 */
dock_status_t dock_cross_track_validate(const dock_cross_track_params_t *params);

/**
 * Validates params, then resets the state. On an error with state not NULL (params NULL or
 * rejected) the marker is cleared and nothing else is written: a later step returns DOCK_E_STATE.
 * @return DOCK_OK; DOCK_E_NULL; the validate error.
 */
dock_status_t dock_cross_track_init(dock_cross_track_state_t *state, const dock_cross_track_params_t *params);

/**
 * Every field 0 (the PID zeroed, mode UNINIT, no held heading), then the marker:
 * the state of a good init, from any bytes. @return DOCK_OK; DOCK_E_NULL.
 */
dock_status_t dock_cross_track_reset(dock_cross_track_state_t *state);

/**
 * One guidance step.
 * @return DOCK_OK; DOCK_E_NULL; DOCK_E_STATE (marker or mode invalid, PID state not finite); the validate error (params
 * re-checked every step); DOCK_E_INPUT_NONFINITE / DOCK_E_INPUT_RANGE (dock_input_check). On every error the safe
 * output (dock_common.h) is written when output is not NULL, and the state is untouched.
 */
dock_status_t dock_cross_track_step(dock_cross_track_state_t *state, const dock_cross_track_params_t *params,
                                    const dock_input_t *input, dock_output_t *output);

#ifdef __cplusplus
}
#endif

#endif /* LIBDOCK_CROSS_TRACK_H */
