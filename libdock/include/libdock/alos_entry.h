/**
 * @file alos_entry.h
 * @brief ALOS entry docking guidance: ours, not one of the survey's seven (docs/alos-entry.md has
 *        the derivation, the stability argument and what was tuned on what). Three parts, each
 *        from a published idea that addresses a failure the bench measures:
 *  - adaptive line-of-sight path following with an online crab-angle estimate (ALOS, Fossen,
 *    IEEE TCST 31(6) 2023; the integral LOS of Caharija et al., survey ref. [42], is its
 *    integral-state cousin), on top of a feed-forward crab angle from the current estimate;
 *  - a managed surge that holds the speed over ground along the station axis at u_dock and goes
 *    astern through the water when the along current exceeds it (the Managed Surge Controller of
 *    Esteba et al., Sensors 23(1) 241, 2023), with a crab limit: where holding u_dock would need
 *    a crab angle beyond crab_limit_rad the speed is raised just enough to keep the crab there;
 *  - an aimed entry: the path is the line parallel to the axis at y_t, on the side the current
 *    sets, where the heading the vehicle holds points at the station centre from its reference
 *    point at the moment its nose reaches the mouth (what eq. (46) of the survey rewards).
 *
 * Managed surge, every step, from the current estimate (u_c, v_c) and u_dock, a = u_dock - u_c:
 *   (M2) psi_ff = atan2(-v_c, a) (ahead, a >= 0) or atan2(v_c, -a) (astern, a < 0: the body
 *        points against its through-water velocity (a, -v_c)); dir = +1 ahead, -1 astern
 *   (M1) feasible at u_dock: |psi_ff| <= crab_limit (astern: + astern_band while already astern);
 *        surge_plan = dock_speed: always; then u_x = u_dock
 *   (M3) otherwise ahead at the crab limit: psi_ff = -sgn(v_c) crab_limit,
 *        u_x = u_c + |v_c| / tan(crab_limit) (> u_dock: the price, DOCK_FLAG_CRAB_LIMITED)
 *   (M4) surge_ref = (u_x + v_c^B sin psi) / cos psi, v_c^B = -u_c sin psi + v_c cos psi, psi the
 *        measured heading clamped to +-heading_limit: the body-x ground speed that gives u_x along
 *        the axis; clamped to [0, surge_max_mps] (DOCK_FLAG_OUTPUT_SATURATED). Astern through the
 *        water needs no negative reference: the low level's surge loop feeds forward the
 *        through-water speed u_ref - u_c^B, negative when the along current exceeds u_x
 * ALOS on the entry line, e = y_B - y_t, look-ahead Delta, gain gamma:
 *   (A1) psi_e = psi_ff - dir b_hat,  psi_d = psi_e - dir atan(e / Delta)   (clamped to +-heading_limit)
 *   (A2) d b_hat / dt = gamma Delta e / sqrt(Delta^2 + e^2), |b_hat| <= adapt_limit (explicit Euler
 *        at dt_s; DOCK_FLAG_INTEGRATOR_LIMITED at the limit)
 *   (E1) y_t = -d_e tan(psi_e), d_e = nose_offset_m - mouth_x_m (1.5 m: the reference point's
 *        distance from the station centre when the nose is at the mouth), |y_t| <= entry_offset_max;
 *        entry_line = axis: y_t = 0
 * Phases (dock_mode_t):
 *  - DOCK_MODE_AE_APPROACH: (M1)-(M4), (E1) every step, (A1)-(A2).
 *  - (A3) DOCK_MODE_AE_INSIDE from the first step with x_B + nose_offset cos(psi) >= mouth_x (the
 *    nose at the mouth plane; latched until reset): y_t and b_hat frozen (contact forces are not
 *    the current), (M1)-(M4) and (A1) go on.
 * Flags: DOCK_FLAG_MODE_CHANGED (also on the first valid step), DOCK_FLAG_INTEGRATOR_LIMITED,
 * DOCK_FLAG_OUTPUT_SATURATED, DOCK_FLAG_CRAB_LIMITED (u_x raised above u_dock by (M3)),
 * DOCK_FLAG_PAST_STATION, DOCK_FLAG_CURRENT_EXCEEDS_SPEED.
 */
#ifndef LIBDOCK_ALOS_ENTRY_H
#define LIBDOCK_ALOS_ENTRY_H

#include "libdock/dock_angle.h"
#include "libdock/dock_types.h"

#ifdef __cplusplus
extern "C" {
#endif

#define DOCK_ALOS_ENTRY_INIT_MARKER 0x414C4F53u /**< "ALOS" */

#define DOCK_ALOS_ENTRY_DEFAULT_LOOKAHEAD_M        6.0f   /**< Delta [m] (docs/parameters.md) */
#define DOCK_ALOS_ENTRY_DEFAULT_ADAPT_GAIN         0.005f /**< gamma [rad/(m s)] */
#define DOCK_ALOS_ENTRY_DEFAULT_ADAPT_LIMIT_RAD    0.35f  /**< |b_hat| limit [rad] (20 deg) */
#define DOCK_ALOS_ENTRY_DEFAULT_CRAB_LIMIT_RAD     0.40f  /**< crab limit of (M1), (M3) [rad] (22.9 deg) */
#define DOCK_ALOS_ENTRY_DEFAULT_ASTERN_BAND_RAD    0.07f  /**< astern kept while |psi_ff| <= crab_limit + 0.07 [rad] */
#define DOCK_ALOS_ENTRY_DEFAULT_HEADING_LIMIT_RAD  (DOCK_PI_F / 3.0f) /**< |psi_d| limit [rad] (60 deg) */
#define DOCK_ALOS_ENTRY_DEFAULT_MOUTH_X_M          (-0.7f)            /**< the mouth plane of our station [m] */
#define DOCK_ALOS_ENTRY_DEFAULT_NOSE_OFFSET_M      0.8f               /**< Sparus II: nose 0.8 m ahead of {B} [m] */
#define DOCK_ALOS_ENTRY_DEFAULT_ENTRY_OFFSET_MAX_M 0.8f               /**< |y_t| limit [m] */
#define DOCK_ALOS_ENTRY_DEFAULT_SURGE_MAX_MPS      1.5f   /**< |surge_ref| limit [m/s] (Sparus II 1.54 m/s top speed) */
#define DOCK_ALOS_ENTRY_MIN_LOOKAHEAD_M            0.1f   /**< smallest accepted Delta [m] */
#define DOCK_ALOS_ENTRY_MAX_LOOKAHEAD_M            1.0e4f /**< largest accepted Delta [m] */
#define DOCK_ALOS_ENTRY_MAX_ADAPT_GAIN             10.0f  /**< largest accepted gamma [rad/(m s)] */
#define DOCK_ALOS_ENTRY_MIN_CRAB_LIMIT_RAD         0.01f /**< smallest accepted crab limit [rad] (keeps 1 / tan finite) */
#define DOCK_ALOS_ENTRY_MAX_CRAB_LIMIT_RAD         1.4f /**< largest accepted crab limit [rad] (80 deg) */
#define DOCK_ALOS_ENTRY_MAX_HEADING_LIMIT_RAD                                                                          \
    1.4f /**< largest accepted heading limit [rad] (80 deg: cos > 0.16 in (M4)) */

/** What the managed surge holds (parameter surge_plan). */
typedef enum {
    DOCK_ALOS_ENTRY_SURGE_CRAB_LIMITED =
        0, /**< "crab_limited": u_dock where the crab stays within crab_limit, else faster (M3) */
    DOCK_ALOS_ENTRY_SURGE_DOCK_SPEED = 1 /**< "dock_speed": u_x = u_dock always, whatever crab it takes */
} dock_alos_entry_surge_plan_t;

/** Where the path lies (parameter entry_line). */
typedef enum {
    DOCK_ALOS_ENTRY_LINE_AIMED = 0, /**< "aimed": y_t of (E1) */
    DOCK_ALOS_ENTRY_LINE_AXIS = 1   /**< "axis": the station axis, y_t = 0 */
} dock_alos_entry_line_t;

/** Parameters (defaults in brackets; docs/parameters.md). */
typedef struct {
    float dt_s;                   /**< guidance step [s] (0.1) */
    float lookahead_m;            /**< ALOS look-ahead Delta [m] (6) */
    float adapt_gain_rad_per_m_s; /**< ALOS adaptation gain gamma [rad/(m s)] (0.005); 0: no adaptation */
    float adapt_limit_rad;        /**< |b_hat| limit [rad], [0, pi/2] (0.35) */
    float crab_limit_rad;         /**< largest planned crab angle [rad], [0.01, 1.4] (0.40) */
    float astern_band_rad;        /**< hysteresis of the astern branch [rad], [0, pi/2] (0.07) */
    float heading_limit_rad;      /**< |psi_d| limit [rad], (0, 1.4] (pi/3) */
    float mouth_x_m;              /**< x of the funnel's mouth plane in {D} [m], <= 0 (-0.7) */
    float nose_offset_m;          /**< the nose ahead of the reference point [m], >= 0 (0.8) */
    float entry_offset_max_m;     /**< |y_t| limit [m], >= 0 (0.8) */
    float surge_max_mps;          /**< |surge reference| limit [m/s] (1.5) */
    int32_t surge_plan;           /**< dock_alos_entry_surge_plan_t: crab_limited (0, default) or dock_speed (1) */
    int32_t entry_line;           /**< dock_alos_entry_line_t: aimed (0, default) or axis (1) */
} dock_alos_entry_params_t;

/** State (caller-owned; never points at the params). */
typedef struct {
    dock_law_core_t
        core;        /**< marker DOCK_ALOS_ENTRY_INIT_MARKER, mode (UNINIT, AE_APPROACH or AE_INSIDE), held heading */
    float b_hat_rad; /**< ALOS crab-angle correction b_hat [rad] (frozen inside) */
    float entry_y_m; /**< y_t of the entry line [m] (frozen inside) */
    uint8_t astern;  /**< 1 when the last step's plan was astern (M2) */
} dock_alos_entry_state_t;

/**
 * Writes the defaults above (the law's parameter rows, dock_params.h).
 * @return DOCK_OK; DOCK_E_NULL (nothing written).
 */
dock_status_t dock_alos_entry_default_params(dock_alos_entry_params_t *params);

/**
 * Checks the parameter rows (the law's table, dock_law_param_table; their ranges are listed in
 * docs/parameters.md); no rule between parameters, so DOCK_E_PARAM_ORDER does not occur.
 * @return DOCK_OK; DOCK_E_NULL; DOCK_E_PARAM_NONFINITE; DOCK_E_PARAM_RANGE.
 */
dock_status_t dock_alos_entry_validate(const dock_alos_entry_params_t *params);

/**
 * Validates params, then resets the state. On an error with state not NULL (params NULL or
 * rejected) the marker is cleared and nothing else is written: a later step returns DOCK_E_STATE.
 * @return DOCK_OK; DOCK_E_NULL; the validate error.
 */
dock_status_t dock_alos_entry_init(dock_alos_entry_state_t *state, const dock_alos_entry_params_t *params);

/**
 * Every field 0 (b_hat, the entry line and the branch zeroed, mode UNINIT, no held heading), then
 * the marker: the state of a good init, from any bytes. @return DOCK_OK; DOCK_E_NULL.
 */
dock_status_t dock_alos_entry_reset(dock_alos_entry_state_t *state);

/**
 * One guidance step.
 * @return DOCK_OK; DOCK_E_NULL; DOCK_E_STATE (marker or mode invalid, b_hat or y_t not finite or
 *         out of range, branch flag not 0 / 1); the validate error (params re-checked every step);
 *         DOCK_E_INPUT_NONFINITE / DOCK_E_INPUT_RANGE (dock_input_check). On every error the safe
 *         output (dock_common.h) is written when output is not NULL, and the state is untouched.
 */
dock_status_t dock_alos_entry_step(dock_alos_entry_state_t *state, const dock_alos_entry_params_t *params,
                                   const dock_input_t *input, dock_output_t *output);

#ifdef __cplusplus
}
#endif

#endif /* LIBDOCK_ALOS_ENTRY_H */
