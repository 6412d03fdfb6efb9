/**
 * @file dock_types.h
 * @brief Types shared by every libdock guidance law: status codes, the law input and output,
 *        output flags, the law phases (modes) and the core every law state starts with.
 *
 * Conventions (docs/conventions.md): docking-station frame {D} with x along the station axis in
 * the direction of docking, z down, y to starboard of a vehicle heading 0; heading psi from +x
 * towards +y, wrapped to [-pi, pi); SI units, angles in radians.
 */
#ifndef LIBDOCK_DOCK_TYPES_H
#define LIBDOCK_DOCK_TYPES_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/** Status returned by every libdock function. 0 is success, errors are negative. */
typedef enum {
    DOCK_OK = 0,                 /**< success */
    DOCK_E_NULL = -1,            /**< a required pointer argument is NULL */
    DOCK_E_PARAM_NONFINITE = -2, /**< a parameter is NaN or infinite */
    DOCK_E_PARAM_RANGE = -3,     /**< a parameter is out of its range (e.g. negative gain, zero look-ahead) */
    DOCK_E_PARAM_ORDER = -4,     /**< parameters inconsistent with each other (e.g. inverted hysteresis band) */
    DOCK_E_INPUT_NONFINITE = -5, /**< a measurement given to step is NaN or infinite; safe output written */
    DOCK_E_INPUT_RANGE = -6,     /**< a measurement outside its range (e.g. u_dock <= 0); safe output written */
    DOCK_E_STATE = -7,           /**< the state was not initialised (or is corrupt); safe output written */
    DOCK_E_UNKNOWN_METHOD = -8   /**< unknown guidance method id (dock_law.h) */
} dock_status_t;

/** Output flags (bit set in dock_output_t.flags). */
#define DOCK_FLAG_INPUT_INVALID         (1u << 0) /**< step rejected the input: outputs are the safe hold values */
#define DOCK_FLAG_INTEGRATOR_LIMITED    (1u << 1) /**< an integrator (PID or ILOS) is held at its anti-windup limit */
#define DOCK_FLAG_OUTPUT_SATURATED      (1u << 2) /**< a heading correction or speed reference hit its limit */
#define DOCK_FLAG_CRAB_LIMITED          (1u << 3) /**< crab angle clamped (PGCC: +-90 deg; ALOS entry: its limit) */
#define DOCK_FLAG_CURRENT_EXCEEDS_SPEED (1u << 4) /**< |current| >= docking speed: the law cannot hold the path */
#define DOCK_FLAG_MODE_CHANGED          (1u << 5) /**< the law changed phase during this step */
#define DOCK_FLAG_PAST_STATION          (1u << 6) /**< the vehicle is at or beyond the station centre (x >= 0) */
#define DOCK_FLAG_GO_AROUND             (1u << 7) /**< go-around supervisor (go_around.h): it drives (stop, turn, outbound) */
#define DOCK_FLAG_GO_AROUND_COMMITTED   (0x100u) /**< go-around supervisor: past its gate, the law drives to the end */

/** Law phases, one enum for all laws so that a log shows the phase with one number. */
typedef enum {
    DOCK_MODE_UNINIT = 0,              /**< no valid step yet */
    DOCK_MODE_PURSUIT = 1,             /**< pure pursuit / PGCC: steering to the look-ahead point */
    DOCK_MODE_CROSS_TRACK = 2,         /**< cross-track PID on the centre line */
    DOCK_MODE_TD_CROSS_TRACK = 10,     /**< touchdown: cross-track phase, crab angle beta from the PID */
    DOCK_MODE_TD_FINAL_ALIGN = 11,     /**< touchdown: cosine final alignment, eq. (10) */
    DOCK_MODE_SS_CROSS_TRACK = 20,     /**< sideslip: cross-track until the crab angle settles (before cp 1) */
    DOCK_MODE_SS_SLIDE_OUT = 21,       /**< sideslip: heading held at beta, drifting to the offset path (cp 1 -> 2) */
    DOCK_MODE_SS_PARALLEL = 22,        /**< sideslip: following the offset path parallel to the axis (cp 2 -> 3) */
    DOCK_MODE_SS_FINAL = 23,           /**< sideslip: final blend, eqs. (13)-(21) (after cp 3; cp = change point) */
    DOCK_MODE_SP_APPROACH = 30,        /**< sliding path: ILOS on the approach path offset by y_a */
    DOCK_MODE_SP_SLIDE_ILOS = 31,      /**< sliding path: ILOS on the sliding path */
    DOCK_MODE_SP_SLIDE_SRG = 32,       /**< sliding path: speed-regulated guidance, heading 0 */
    DOCK_MODE_AE_APPROACH = 60,        /**< ALOS entry: ALOS on the entry line, managed surge */
    DOCK_MODE_AE_INSIDE = 61,          /**< ALOS entry: the nose past the mouth plane (line and estimate frozen) */
    DOCK_MODE_FUZZY_SECTION_BASE = 40, /**< fuzzy: 40 + k when section k (1..15) fires most */
    DOCK_MODE_GA_STOP = 90,            /**< go-around supervisor (go_around.h): stopping, heading held */
    DOCK_MODE_GA_TURN = 91,            /**< go-around supervisor: turning in place to point out along the axis */
    DOCK_MODE_GA_OUTBOUND = 92         /**< go-around supervisor: out along the axis to the stand-off point */
} dock_mode_t;

/**
 * Input of one guidance step: the navigation estimate in the station frame {D}.
 * The reference point is the vehicle's navigation point.
 */
typedef struct {
    float x_m;            /**< position x in {D} [m] (negative in front of the station) */
    float y_m;            /**< position y in {D} [m] */
    float heading_rad;    /**< heading psi [rad], any value (wrapped internally) */
    float vel_x_mps;      /**< velocity over ground in {D}, x [m/s] */
    float vel_y_mps;      /**< velocity over ground in {D}, y [m/s] */
    float yaw_rate_radps; /**< yaw rate [rad/s] */
    float current_x_mps;  /**< ocean current estimate in {D}, x [m/s] (> 0 flows towards the station) */
    float current_y_mps;  /**< ocean current estimate in {D}, y [m/s] */
    float dock_speed_mps; /**< docking speed u_dock [m/s], > 0 */
} dock_input_t;

/** Output of one guidance step. Never NaN or Inf. */
typedef struct {
    float heading_ref_rad; /**< heading reference, wrapped to [-pi, pi) [rad] */
    float surge_ref_mps;   /**< surge reference over ground along body x [m/s] */
    int32_t mode;          /**< dock_mode_t of the law after this step */
    uint32_t flags;        /**< DOCK_FLAG_* bit set */
} dock_output_t;

/**
 * The first member of every law's state (dock_<law>_state_t.core): what the shared step checks,
 * the safe output holds and init / reset set. Caller-owned like the rest of the state.
 */
typedef struct {
    uint32_t init_marker;       /**< the law's DOCK_<LAW>_INIT_MARKER after init / reset; 0 after a failed init */
    int32_t mode;               /**< dock_mode_t after the last valid step; DOCK_MODE_UNINIT before it */
    float last_heading_ref_rad; /**< last valid heading reference [rad] (held by the safe output) */
    uint8_t has_output;         /**< 1 after the first valid step (last_heading_ref_rad is valid) */
} dock_law_core_t;

#ifdef __cplusplus
}
#endif

#endif /* LIBDOCK_DOCK_TYPES_H */
