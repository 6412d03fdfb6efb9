/**
 * @file dock_pid.h
 * @brief PID on a scalar error with integral anti-windup (clamped integrator, conditional
 *        integration while the output is saturated) and output saturation. Fixed step dt_s.
 *
 * Output u = kp*e + ki*I + kd*D with I = integral of e dt, |ki*I| <= integral_limit and
 * |u| <= output_limit, and D the derivative of the error. Two ways to get the raw de/dt r_k, same
 * anti-windup, saturation and checks otherwise:
 *   - dock_pid_step: the error difference r_k = (e_k - e_{k-1}) / dt_s (first step after reset or
 *     dock_pid_restart_derivative: 0), as a conventional PID computes it;
 *   - dock_pid_step_rate: a measured rate of the error given by the caller (no differencing, so a
 *     jump of a corrected position estimate gives no derivative spike).
 * Then a first-order low-pass of time constant d_filter_tau_s (backward Euler,
 * tau dD/dt + D = r):  D_k = a D_{k-1} + (1 - a) r_k,  a = tau / (tau + dt_s),  D_0 = 0 after a
 * reset; tau = 0 gives a = 0 and D_k = r_k exactly (no filter).
 * The cross-track, touchdown and sideslip laws choose the form with their derivative_source row
 * (survey eq. 8 and Sections III-C, III-E: "a PID control law, acting over e"; anti-windup as in
 * Fossen, Marine Control Systems, ref. [40]).
 */
#ifndef LIBDOCK_DOCK_PID_H
#define LIBDOCK_DOCK_PID_H

#include "libdock/dock_types.h"

#ifdef __cplusplus
extern "C" {
#endif

#define DOCK_PID_MAX_ABS_ERROR 1.0e6f /**< |error| above this is rejected (DOCK_E_INPUT_RANGE) [error unit] */
/** Each of the P, I, D terms is clamped to this before summing, so that overflowing products never
 *  make NaN [output unit]. */
#define DOCK_PID_TERM_LIMIT 1.0e30f
/** |error_rate| above this is rejected by dock_pid_step_rate (DOCK_E_INPUT_RANGE) [error unit / s]. */
#define DOCK_PID_MAX_ABS_ERROR_RATE 1.0e6f
/** Largest accepted derivative filter time constant [s]. */
#define DOCK_PID_MAX_D_FILTER_TAU_S 1.0e4f

/** Where a law's PID takes the raw derivative from (the laws' derivative_source parameter row). */
typedef enum {
    DOCK_PID_D_ERROR_DIFFERENCE = 0, /**< "error_difference": (e_k - e_{k-1}) / dt_s, dock_pid_step (the printed PID) */
    DOCK_PID_D_MEASURED_RATE = 1     /**< "measured_rate": a measured de/dt, dock_pid_step_rate */
} dock_pid_derivative_source_t;

typedef struct {
    float kp;             /**< proportional gain [output unit / error unit], >= 0 */
    float ki;             /**< integral gain [output unit / (error unit s)], >= 0 */
    float kd;             /**< derivative gain [output unit s / error unit], >= 0: multiplies the
                               error difference per dt_s (dock_pid_step) or the measured error
                               rate (dock_pid_step_rate) */
    float integral_limit; /**< anti-windup limit on |ki * I| [output unit], >= 0 */
    float output_limit;   /**< saturation of |u| [output unit], > 0 */
    float d_filter_tau_s; /**< time constant of the first-order filter of the derivative [s],
                               0 <= tau <= DOCK_PID_MAX_D_FILTER_TAU_S; 0: no filter */
} dock_pid_params_t;

typedef struct {
    float integral;   /**< I, integral of the error [error unit s] */
    float prev_error; /**< error of the previous step [error unit] (kept by both steps; only
                           dock_pid_step's D term reads it) */
    float d_rate;     /**< D, the (filtered) derivative of the last step [error unit / s] */
    uint8_t has_prev; /**< 1 once prev_error is valid */
} dock_pid_state_t;

/** @return DOCK_OK; DOCK_E_NULL; DOCK_E_PARAM_NONFINITE; DOCK_E_PARAM_RANGE. */
dock_status_t dock_pid_validate(const dock_pid_params_t *params);

/** Zeroes the integrator and the derivative and forgets the previous error. @return DOCK_OK; DOCK_E_NULL. */
dock_status_t dock_pid_reset(dock_pid_state_t *state);

/**
 * Forgets the previous error and zeroes the derivative D, keeping the integrator: the next
 * dock_pid_step has r = 0, as after a reset. For a change of the error's reference (sideslip's
 * parallel path), so that the jump of e is not differenced into a derivative kick.
 * @return DOCK_OK; DOCK_E_NULL.
 */
dock_status_t dock_pid_restart_derivative(dock_pid_state_t *state);

/**
 * One PID step, D term from the error difference: r = (e - prev_error) / dt_s (0 on the first
 * step after reset or dock_pid_restart_derivative), filtered as the file comment says; the term
 * is kd * D (0 when kd == 0).
 *
 * I_new = I + e*dt (explicit Euler), clamped to |ki*I_new| <= integral_limit; if the unsaturated
 * output exceeds output_limit with the same sign as e, I keeps its old value (conditional
 * integration). With ki == 0, I is held at 0. Both anti-windup actions set
 * DOCK_FLAG_INTEGRATOR_LIMITED.
 * @param error  the error e [error unit]
 * @param dt_s   step [s], > 0
 * @param output out: u [output unit]
 * @param flags  out (may be NULL): DOCK_FLAG_INTEGRATOR_LIMITED and/or DOCK_FLAG_OUTPUT_SATURATED
 *               are OR-ed in
 * @return DOCK_OK; DOCK_E_NULL (output 0 if output is not NULL); DOCK_E_INPUT_NONFINITE (error or
 *         dt_s not finite) / DOCK_E_INPUT_RANGE (|error| > DOCK_PID_MAX_ABS_ERROR, dt_s <= 0 or
 *         dt_s > DOCK_MAX_DT_S): state untouched, output 0. On every error *flags is untouched.
 *         The params are not re-validated here: call dock_pid_validate once before use.
 */
dock_status_t dock_pid_step(dock_pid_state_t *state, const dock_pid_params_t *params, float error, float dt_s,
                            float *output, uint32_t *flags);

/**
 * One PID step, D term from a measured rate of the error: r = error_rate, filtered as the file
 * comment says; the term kd * D is clamped to +-DOCK_PID_TERM_LIMIT. The error history is not
 * used (prev_error is still updated, so that a later dock_pid_step differences from this step's
 * error). P, I, anti-windup, saturation, flags and state update are those of dock_pid_step.
 * @param error      the error e [error unit]
 * @param error_rate the measured de/dt [error unit / s] (e.g. v_y over ground [m/s] for e = y
 *                   of a path parallel to the x axis)
 * @param dt_s       step [s] (integration step of I), > 0
 * @param output     out: u [output unit]
 * @param flags      out (may be NULL): DOCK_FLAG_INTEGRATOR_LIMITED and/or
 *                   DOCK_FLAG_OUTPUT_SATURATED are OR-ed in
 * @return DOCK_OK; DOCK_E_NULL (output 0 if output is not NULL); DOCK_E_INPUT_NONFINITE (error,
 *         error_rate or dt_s not finite) / DOCK_E_INPUT_RANGE (|error| > DOCK_PID_MAX_ABS_ERROR,
 *         |error_rate| > DOCK_PID_MAX_ABS_ERROR_RATE, dt_s <= 0 or dt_s > DOCK_MAX_DT_S): state
 *         untouched, output 0. On every error *flags is untouched. The params are not
 *         re-validated here: call dock_pid_validate once before use.
 */
dock_status_t dock_pid_step_rate(dock_pid_state_t *state, const dock_pid_params_t *params, float error,
                                 float error_rate, float dt_s, float *output, uint32_t *flags);

#ifdef __cplusplus
}
#endif

#endif /* LIBDOCK_DOCK_PID_H */
