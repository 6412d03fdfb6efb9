/**
 * @file go_around_phases.h
 * @brief Internal to libdock (not installed): what go_around.c calls in go_around_phases.c, the
 *        supervisor's own phases, its gate and its predictor (go_around.h).
 */
#ifndef LIBDOCK_SRC_GO_AROUND_PHASES_H
#define LIBDOCK_SRC_GO_AROUND_PHASES_H

#include <stdint.h>

#include "libdock/dock_law.h"
#include "libdock/dock_types.h"
#include "libdock/go_around.h"

/** What a step decides before the law drives it, stored only when the law's step succeeds. */
typedef struct {
    int32_t phase;      /**< dock_go_around_phase_t after the step */
    uint32_t attempts;  /**< approaches begun after the step */
    float predicted_g;  /**< g_p of the last gate after the step */
    uint8_t law_drives; /**< 1: the law drives this step (the supervisor wrote nothing) */
} ga_next_t;

/** g_p of the predictor (go_around.h) for checked params and input. */
float dock_go_around_predicted_g_(const dock_go_around_params_t *p, const dock_input_t *in);

/**
 * 0 when the nose is surely short of the gate (checked input), tested without trigonometry:
 * |nose - x_B| <= L and the speed along the body <= |v|, so x_B + L below mouth_x_m - (margin +
 * |v|^2 / (2a) + max(u_c, 0) (|v| / a + pi / r)) cannot be at the gate (most steps of an approach).
 */
uint8_t dock_go_around_near_gate_(const dock_go_around_params_t *p, const dock_input_t *in);

/** One OUTBOUND step (go_around.h): output and state written on success (next stored). */
dock_status_t dock_go_around_outbound_(dock_go_around_state_t *state, const dock_go_around_params_t *p,
                                       const dock_input_t *in, const ga_next_t *next, dock_output_t *out);

/**
 * The supervisor's part of a step on checked arguments: its own phases and the gate. Either it
 * drives the step itself (next->law_drives 0: output and state written, the status returned,
 * state untouched on an error), or the law drives it (next->law_drives 1, DOCK_OK returned, next
 * holding what to store after the law's step; at the stand-off point the law has been reset).
 */
dock_status_t dock_go_around_supervise_(dock_go_around_state_t *state, const dock_go_around_params_t *p,
                                        dock_law_state_t *law, const dock_input_t *in, dock_output_t *out,
                                        ga_next_t *next);

#endif /* LIBDOCK_SRC_GO_AROUND_PHASES_H */
