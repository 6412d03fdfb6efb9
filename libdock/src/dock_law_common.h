/**
 * @file dock_law_common.h
 * @brief Internal to libdock (not installed, not part of the API): the step prologue and epilogue
 *        that every guidance law shares, so that a law's file holds its own checks and equations
 *        and nothing else.
 *
 * A law's step reads, in this order:
 *   1. dock_law_step_check(): NULL pointers, the law's state check, the law's validate() of its
 *      params, dock_input_check(); on a failure dock_law_reject() writes the safe output
 *      (dock_common.h);
 *   2. the law's equations, on a copy of whatever state they change;
 *   3. dock_law_output(): the flags every law sets and the output; the law stores its own state.
 * A failure after step 1 (a helper such as the PID refusing) goes through dock_law_reject() too.
 * Last, dock_law_saturate(): the symmetric clamp the fuzzy law, its tables and sliding path use.
 */
#ifndef LIBDOCK_SRC_DOCK_LAW_COMMON_H
#define LIBDOCK_SRC_DOCK_LAW_COMMON_H

#include <stddef.h>

#include "libdock/dock_common.h"
#include "libdock/dock_types.h"

/**
 * What the safe output of a law holds: the last valid heading reference and the current mode of a
 * state the law trusts. "Nothing held" is {any, DOCK_MODE_UNINIT, 0}: the measured heading (or 0)
 * and mode DOCK_MODE_UNINIT.
 */
typedef struct {
    float last_heading_ref_rad; /**< the state's last valid heading reference [rad] */
    int32_t mode;               /**< the state's mode (kept by the safe output) */
    uint8_t has_output;         /**< 1 when last_heading_ref_rad is valid */
} dock_law_hold_t;

/** The hold of a state the law does not trust (or a NULL argument): nothing held. */
#define DOCK_LAW_NOTHING_HELD ((dock_law_hold_t){0.0f, (int32_t)DOCK_MODE_UNINIT, 0u})

/** The hold of a trusted law state (every law's state has these three fields). */
#define DOCK_LAW_HOLD_OF(state) \
    ((dock_law_hold_t){(state)->last_heading_ref_rad, (state)->mode, (state)->has_output})

/** The state's hold when trusted is not 0, else nothing held (state is read only when trusted). */
#define DOCK_LAW_HOLD_IF(trusted, state) \
    (((trusted) != 0u) ? DOCK_LAW_HOLD_OF(state) : DOCK_LAW_NOTHING_HELD)

/**
 * Writes the safe output of a rejected step holding hold (see dock_common.h); nothing is written
 * when output is NULL.
 * @return why (the caller's error status)
 */
static inline dock_status_t dock_law_reject(dock_law_hold_t hold, const dock_input_t *input,
                                            dock_output_t *output, dock_status_t why)
{
    if (output != NULL) {
        (void)dock_safe_output(hold.last_heading_ref_rad, hold.has_output, input, hold.mode,
                               output);
    }
    return why;
}

/**
 * The checks a law's step makes before its equations, in the order every law makes them; the
 * first that fails decides the status:
 *   1. args_ok == 0 (state, params, input or output NULL): DOCK_E_NULL;
 *   2. state_ok == 0 (the law's own check of its state: marker, mode, finite fields): DOCK_E_STATE;
 *   3. params_status (the law's validate() of its params, re-checked every step) when not DOCK_OK;
 *   4. dock_input_check(input) when not DOCK_OK.
 * On a failure the law writes the safe output with dock_law_reject(), holding what it chooses
 * (DOCK_LAW_HOLD_IF: when its state counts as trusted is the law's own rule). The hold is built
 * only then, so that nothing of it stays live in the law's frame during its equations.
 * @return DOCK_OK when the law may run its equations; the first failing status otherwise.
 */
static inline dock_status_t dock_law_step_check(uint8_t args_ok, uint8_t state_ok,
                                                dock_status_t params_status,
                                                const dock_input_t *input)
{
    dock_status_t status = DOCK_OK;
    if (args_ok == 0u) {
        status = DOCK_E_NULL;
    } else if (state_ok == 0u) {
        status = DOCK_E_STATE;
    } else if (params_status != DOCK_OK) {
        status = params_status;
    } else {
        status = dock_input_check(input);
    }
    return status;
}

/**
 * Ends a valid step: adds the flags every law sets (DOCK_FLAG_MODE_CHANGED when mode differs from
 * prev_mode, the mode before this step; DOCK_FLAG_PAST_STATION when input->x_m >= 0) to flags and
 * writes heading, surge, mode and the flags to *output. The law stores its own state.
 * @return DOCK_OK (the caller has checked input and output)
 */
static inline dock_status_t dock_law_output(int32_t prev_mode, int32_t mode,
                                            float heading_ref_rad, float surge_ref_mps,
                                            uint32_t flags, const dock_input_t *input,
                                            dock_output_t *output)
{
    uint32_t all = flags;
    if (mode != prev_mode) {
        all |= DOCK_FLAG_MODE_CHANGED;
    }
    if (input->x_m >= 0.0f) {
        all |= DOCK_FLAG_PAST_STATION;
    }
    output->heading_ref_rad = heading_ref_rad;
    output->surge_ref_mps = surge_ref_mps;
    output->mode = mode;
    output->flags = all;
    return DOCK_OK;
}

/**
 * Adds DOCK_FLAG_CURRENT_EXCEEDS_SPEED to *flags when |current| >= u_dock (compared squared: both
 * sides >= 0, no square root needed): the law cannot hold its path against the current.
 * @return DOCK_OK (the caller has checked input and flags)
 */
static inline dock_status_t dock_law_current_flag(const dock_input_t *input, uint32_t *flags)
{
    const float uc = input->current_x_mps;
    const float vc = input->current_y_mps;
    const float u_dock = input->dock_speed_mps;
    if (((uc * uc) + (vc * vc)) >= (u_dock * u_dock)) {
        *flags |= DOCK_FLAG_CURRENT_EXCEEDS_SPEED;
    }
    return DOCK_OK;
}

/** v clamped to [-limit, limit] (limit >= 0); a NaN stays NaN. */
static inline float dock_law_saturate(float v, float limit)
{
    float r = v;
    if (r > limit) {
        r = limit;
    } else if (r < -limit) {
        r = -limit;
    } else {
        /* inside */
    }
    return r;
}

#endif /* LIBDOCK_SRC_DOCK_LAW_COMMON_H */
