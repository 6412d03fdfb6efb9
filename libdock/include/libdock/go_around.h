/**
 * @file go_around.h
 * @brief Go-around supervisor: wraps any guidance law of the dispatcher (dock_law.h), predicts the
 *        entrance a few metres before the funnel's mouth, and when it predicts no entry stops the
 *        vehicle, turns it in place, flies it out along the station axis to a stand-off point and
 *        hands the approach back to the law (reset); at most max_attempts approaches
 *        (docs/go-around.md).
 *
 * Not in the survey: the survey defines the entrance's quality g (IV-C, eqs. 43-46) and stops at
 * one attempt. The supervisor uses g as its predictor, and the law only through dock_law_step /
 * dock_law_reset / dock_law_validate, so it wraps every law of DOCK_LAWS without naming one.
 *
 * Phases (dock_go_around_phase_t) and what the output carries (u the velocity over ground along
 * the body x axis, floored at 0 where said; L = nose_offset_m; the supervisor never asks for
 * astern surge: a torpedo hull steers poorly astern):
 *   APPROACH   the law's output (its mode and flags). Gate: the first step at which the nose,
 *              x_B + L cos(psi), is at or past mouth_x_m - d_gate with
 *                  d_gate = gate_margin_m + u^2 / (2 a) + max(u_c, 0) (u / a + pi / r),
 *              a = stop_decel_mps2, r = turn_rate_radps, u_c the current estimate along x (> 0
 *              towards the station): the run of a stop, the current's drift during the stop and
 *              the half turn that follow, and a margin. There the predictor below gives g_p; with
 *              g_p > accept_g_min, or on the last attempt (attempts = max_attempts), or with the
 *              nose already at or past the mouth plane (never back out of the funnel), the phase
 *              becomes COMMITTED; otherwise STOP.
 *   COMMITTED  the law's output with DOCK_FLAG_GO_AROUND_COMMITTED, to the end of the run.
 *   STOP       heading held at the heading measured at the gate, surge reference 0 over ground
 *              (the low-level controller slews to it), mode DOCK_MODE_GA_STOP, flag
 *              DOCK_FLAG_GO_AROUND; until u <= stop_speed_mps.
 *   TURN       in place, surge 0, heading reference a quarter turn ahead of the heading on the
 *              side the vehicle was on at the gate (sgn y_B, + for 0: away from the axis), mode
 *              DOCK_MODE_GA_TURN, flag DOCK_FLAG_GO_AROUND; until the outbound heading below is
 *              within a quarter turn, then OUTBOUND in the same step.
 *   OUTBOUND   out along the station axis, away from the station, mode DOCK_MODE_GA_OUTBOUND, flag
 *              DOCK_FLAG_GO_AROUND: heading psi_o from ILOS (dock_ilos.h) on the path along -x (path
 *              angle pi) with the cross-track error -y_B (its starboard is -y of {D}), the integral
 *              absorbing the current's drift; surge u_dock max(cos(psi_o - psi), 0). When
 *              x_B <= -standoff_m: dock_law_reset(law), attempts + 1, APPROACH, the law's first
 *              step in the same step (it turns the vehicle back towards the station).
 * DOCK_FLAG_MODE_CHANGED is set on every step whose output mode differs from the previous one,
 * DOCK_FLAG_PAST_STATION when x_B >= 0.
 *
 * Predictor (the entrance's g, survey eqs. 43-46, in the reading of docs/scoring.md 'survey'): the
 * nose N = (x_B, y_B) + L (cos psi, sin psi) moves along the velocity over ground (v_x, v_y) with
 * the heading held. With v_x <= DOCK_GO_AROUND_MIN_CLOSING_MPS it never reaches the mouth plane:
 * g_p = -1 (the score's value of a run that never crossed). Otherwise
 * t = (mouth_x_m - N_x) / v_x, the nose meets the plane at y_e = N_y + v_y t, {B} is then at
 * (x_e, y_B,e) = (mouth_x_m - L cos psi, y_e - L sin psi), and
 *     alpha_o = atan2(-y_B,e, -x_e),  e_alpha = wrap(psi - alpha_o),
 *     w = 1 when sgn(y_e) = sgn(e_alpha) (sgn 0 = 0), else 3.05,
 *     g_p = 1 - w |e_alpha| (1 + |alpha_o|).
 *
 * Use: dock_law_default_params + dock_law_init for the law, dock_go_around_default_params +
 * dock_go_around_init for the supervisor, then dock_go_around_step every dt_s in place of
 * dock_law_step. The supervisor's state never points at the params or at the law's state.
 */
#ifndef LIBDOCK_GO_AROUND_H
#define LIBDOCK_GO_AROUND_H

#include <stdint.h>

#include "libdock/dock_ilos.h"
#include "libdock/dock_law.h"
#include "libdock/dock_params.h"
#include "libdock/dock_types.h"

#ifdef __cplusplus
extern "C" {
#endif

/** Marker stored in an initialised state (ASCII "GOAR"). */
#define DOCK_GO_AROUND_INIT_MARKER 0x474F4152u

#define DOCK_GO_AROUND_MAX_ATTEMPTS    9       /**< largest max_attempts accepted [count] */
#define DOCK_GO_AROUND_MIN_CLOSING_MPS 1.0e-3f /**< below this v_x the nose never reaches the mouth plane [m/s] */
#define DOCK_GO_AROUND_W1              1.0f    /**< eq. (45) weight w1 (survey IV-C-2) */
#define DOCK_GO_AROUND_W2              3.05f   /**< eq. (45) weight w2 (survey IV-C-2) */
#define DOCK_GO_AROUND_NEVER_CROSSES_G (-1.0f) /**< g_p when the nose does not close on the mouth plane */

/** Phases of the supervisor (dock_go_around_phase). */
typedef enum {
    DOCK_GO_AROUND_APPROACH = 0,  /**< the law drives; the gate lies ahead */
    DOCK_GO_AROUND_COMMITTED = 1, /**< past the gate with an entry predicted, or the last attempt */
    DOCK_GO_AROUND_STOP = 2,      /**< aborted: heading held, surge 0, until (nearly) stopped */
    DOCK_GO_AROUND_TURN = 3,      /**< turning in place until pointing out along the axis */
    DOCK_GO_AROUND_OUTBOUND = 4   /**< forward along the axis away from the station to the stand-off point */
} dock_go_around_phase_t;

/** Parameters (rows: dock_go_around_param_table; ranges and sources in docs/parameters.md). */
typedef struct {
    float dt_s;            /**< guidance step [s], (0, DOCK_MAX_DT_S]; default 0.1 */
    float gate_margin_m;   /**< margin of the gate before the mouth plane [m], >= 0; default 1.5 */
    float stop_decel_mps2; /**< deceleration of a stop (the low level's surge slew) [m/s^2]; default 0.15 */
    float mouth_x_m;       /**< x of the funnel's mouth plane in {D} [m], <= 0; default -0.70 */
    float nose_offset_m;   /**< {B} to the nose along body x [m], >= 0; default 0.80 */
    float accept_g_min;    /**< the approach goes on when g_p > this [1], [-100, 1]; default 0 */
    float max_attempts;    /**< most approaches, an integer 1..9 [count]; default 3 */
    float standoff_m;      /**< the law takes over again at x_B <= -standoff_m [m]; default 30 */
    float stop_speed_mps;  /**< STOP ends below this speed along the body [m/s], > 0; default 0.05 */
    float turn_rate_radps; /**< the vehicle's yaw-rate limit (the half turn's time in d_gate) [rad/s]; default 0.2 */
    float out_lookahead_m; /**< ILOS Delta of OUTBOUND [m]; default 5.5 */
    float out_sigma;       /**< ILOS sigma of OUTBOUND [1]; default 0.5 */
    float out_integral_limit_m; /**< ILOS |y_int| limit of OUTBOUND [m]; default 25 */
} dock_go_around_params_t;

/** State (caller-owned; never points at the params or at the law's state). */
typedef struct {
    dock_law_core_t core;   /**< marker DOCK_GO_AROUND_INIT_MARKER, mode and heading of the last output */
    int32_t phase;          /**< dock_go_around_phase_t */
    uint32_t attempts;      /**< approaches begun, 1..max_attempts */
    float hold_heading_rad; /**< heading held while stopping [rad] */
    int32_t turn_sign;      /**< side of the turn in place: +1 (heading increasing) or -1; 0 before an abort */
    float predicted_g;      /**< g_p of the last gate (0 before the first) [1] */
    dock_ilos_state_t ilos; /**< OUTBOUND's steering */
} dock_go_around_state_t;

/**
 * The supervisor's parameter table (dock_params.h): *count rows describing dock_go_around_params_t,
 * row 0 is dt_s. @return DOCK_OK; DOCK_E_NULL (outputs untouched).
 */
dock_status_t dock_go_around_param_table(const dock_param_desc_t **table, uint32_t *count);

/** Writes the rows' defaults. @return DOCK_OK; DOCK_E_NULL (nothing written). */
dock_status_t dock_go_around_default_params(dock_go_around_params_t *params);

/**
 * Checks the rows (dock_param_table_check), then the rules between parameters:
 * max_attempts an integer (DOCK_E_PARAM_RANGE at its row); the stand-off point farther out than
 * the gate's margin, standoff_m > gate_margin_m + nose_offset_m - mouth_x_m (DOCK_E_PARAM_ORDER,
 * index -1).
 * @param bad_index out (may be NULL): the first offending row, -1 when valid, for DOCK_E_PARAM_ORDER
 *                  and for DOCK_E_NULL
 * @return DOCK_OK; DOCK_E_NULL; DOCK_E_PARAM_NONFINITE; DOCK_E_PARAM_RANGE; DOCK_E_PARAM_ORDER.
 */
dock_status_t dock_go_around_param_check(const dock_go_around_params_t *params, int32_t *bad_index);

/** dock_go_around_param_check without the row index. */
dock_status_t dock_go_around_validate(const dock_go_around_params_t *params);

/**
 * Every field 0, then the marker, phase APPROACH and attempts 1 (the law is not touched).
 * @return DOCK_OK; DOCK_E_NULL.
 */
dock_status_t dock_go_around_reset(dock_go_around_state_t *state);

/**
 * Validates params, then resets the state. On an error with state not NULL the marker is cleared
 * and nothing else is written (a later step returns DOCK_E_STATE).
 * @return DOCK_OK; DOCK_E_NULL; the validate error.
 */
dock_status_t dock_go_around_init(dock_go_around_state_t *state, const dock_go_around_params_t *params);

/**
 * The predictor alone (file comment): g_p of the entrance the state in input heads for.
 * @param params       checked (dock_go_around_validate) by the caller
 * @param input        checked (dock_input_check) by the caller
 * @param predicted_g  out [1]
 * @return DOCK_OK; DOCK_E_NULL (nothing written); DOCK_E_INPUT_NONFINITE / DOCK_E_INPUT_RANGE
 *         (input refused by dock_input_check: nothing written).
 */
dock_status_t dock_go_around_predict(const dock_go_around_params_t *params, const dock_input_t *input,
                                     float *predicted_g);

/**
 * One supervised guidance step (file comment). Checks, in this order, and on the first failure
 * writes the safe output (dock_common.h: the supervisor's last heading and mode when its state is
 * trusted, surge 0, DOCK_FLAG_INPUT_INVALID) and returns: state, params, law_state, law_params,
 * input or output NULL (DOCK_E_NULL); the supervisor's state (DOCK_E_STATE); its params (the
 * validate error); the law's state not initialised for law_params->method (DOCK_E_STATE) or an
 * unknown method (DOCK_E_UNKNOWN_METHOD); the law's params (dock_law_validate's error); the input
 * (dock_input_check's error). Where the law drives the step and the supervisor cannot stop it
 * (COMMITTED, and APPROACH short of the gate) the last two are the law's own step's checks, in the
 * same order. A law step that fails returns its error with the same safe output.
 * On every error both states are untouched, but for a law step that fails at the stand-off point
 * (after the law's reset: its step cannot fail on checked params and input but by the law's own
 * output guard).
 * @return DOCK_OK or the error.
 */
dock_status_t dock_go_around_step(dock_go_around_state_t *state, const dock_go_around_params_t *params,
                                  dock_law_state_t *law_state, const dock_law_params_t *law_params,
                                  const dock_input_t *input, dock_output_t *output);

/** Approaches begun so far (1..max_attempts). @return DOCK_OK; DOCK_E_NULL; DOCK_E_STATE (not initialised). */
dock_status_t dock_go_around_attempts(const dock_go_around_state_t *state, uint32_t *attempts);

/** The current phase (dock_go_around_phase_t). @return DOCK_OK; DOCK_E_NULL; DOCK_E_STATE (not initialised). */
dock_status_t dock_go_around_phase(const dock_go_around_state_t *state, int32_t *phase);

#ifdef __cplusplus
}
#endif

#endif /* LIBDOCK_GO_AROUND_H */
