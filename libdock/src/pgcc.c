/**
 * @file pgcc.c
 * @brief Pursuit guidance with current compensation (survey eqs. 4-7).
 */
#include "libdock/pgcc.h"

#include <math.h>
#include <stddef.h>

#include "libdock/dock_angle.h"
#include "libdock/dock_common.h"
#include "dock_law_common.h"

dock_status_t dock_pgcc_default_params(dock_pgcc_params_t *params)
{
    dock_status_t status = DOCK_OK;
    if (params == NULL) {
        status = DOCK_E_NULL;
    } else {
        params->dt_s = DOCK_PGCC_DEFAULT_DT_S;
        params->lookahead_m = DOCK_PGCC_DEFAULT_LOOKAHEAD_M;
        params->crab_limit_rad = DOCK_PGCC_DEFAULT_CRAB_LIMIT_RAD;
    }
    return status;
}

dock_status_t dock_pgcc_validate(const dock_pgcc_params_t *params)
{
    dock_status_t status = DOCK_OK;
    if (params == NULL) {
        status = DOCK_E_NULL;
    } else if (!isfinite(params->dt_s) || !isfinite(params->lookahead_m) ||
               !isfinite(params->crab_limit_rad)) {
        status = DOCK_E_PARAM_NONFINITE;
    } else if ((params->lookahead_m <= 0.0f) || (params->lookahead_m > DOCK_MAX_ABS_POSITION_M) ||
               (params->crab_limit_rad <= 0.0f) ||
               (params->crab_limit_rad > DOCK_PGCC_MAX_CRAB_LIMIT_RAD)) {
        status = DOCK_E_PARAM_RANGE;
    } else {
        status = dock_dt_check(params->dt_s);
    }
    return status;
}

dock_status_t dock_pgcc_reset(dock_pgcc_state_t *state)
{
    dock_status_t status = DOCK_OK;
    if (state == NULL) {
        status = DOCK_E_NULL;
    } else {
        state->init_marker = DOCK_PGCC_INIT_MARKER;
        state->mode = (int32_t)DOCK_MODE_UNINIT;
        state->last_heading_ref_rad = 0.0f;
        state->has_output = 0u;
    }
    return status;
}

dock_status_t dock_pgcc_init(dock_pgcc_state_t *state, const dock_pgcc_params_t *params)
{
    dock_status_t status = (state == NULL) ? DOCK_E_NULL : dock_pgcc_validate(params);
    if (status == DOCK_OK) {
        status = dock_pgcc_reset(state);
    } else if (state != NULL) {
        state->init_marker = 0u; /* an init that failed leaves an unusable state */
    }
    return status;
}

/* 1 when the state is initialised and in one of this law's modes (0 for NULL). */
static uint8_t pgcc_state_ok(const dock_pgcc_state_t *state)
{
    return ((state != NULL) && (state->init_marker == DOCK_PGCC_INIT_MARKER) &&
            ((state->mode == (int32_t)DOCK_MODE_UNINIT) ||
             (state->mode == (int32_t)DOCK_MODE_PURSUIT)))
               ? 1u
               : 0u;
}

dock_status_t dock_pgcc_step(dock_pgcc_state_t *state, const dock_pgcc_params_t *params,
                             const dock_input_t *input, dock_output_t *output)
{
    const uint8_t args_ok =
        ((state != NULL) && (params != NULL) && (input != NULL) && (output != NULL)) ? 1u : 0u;
    const uint8_t state_ok = pgcc_state_ok(state);
    dock_status_t status =
        dock_law_step_check(args_ok, state_ok, dock_pgcc_validate(params), input);
    if (status != DOCK_OK) {
        /* The last output is held only when every argument is given and the state is trusted. */
        (void)dock_law_reject(DOCK_LAW_HOLD_IF((args_ok != 0u) && (state_ok != 0u), state), input,
                              output, status);
    } else {
        uint32_t flags = 0u;
        float psi_d = 0.0f;
        const float psi = input->heading_rad;
        const float cpsi = cosf(psi);
        const float spsi = sinf(psi);
        const float uc = input->current_x_mps;
        const float vc = input->current_y_mps;
        const float u_dock = input->dock_speed_mps;
        /* Body-frame current (docs/conventions.md). */
        const float uc_b = (uc * cpsi) + (vc * spsi);
        const float vc_b = (vc * cpsi) - (uc * spsi);
        /* eq. 4: through-water surge. */
        const float u_w = u_dock - uc_b;
        const float lim = params->crab_limit_rad;
        /* eq. 6: pursuit heading without current. */
        const float psi_nc = atan2f(-input->y_m, params->lookahead_m);
        float psi_crab = 0.0f;
        /* eq. 5; v_c^B == 0 gives 0 (see pgcc.h), so the signed zero never picks +-180 deg. */
        if ((vc_b > 0.0f) || (vc_b < 0.0f)) {
            psi_crab = atan2f(-vc_b, u_w);
        }
        if (psi_crab > lim) {
            psi_crab = lim;
            flags |= DOCK_FLAG_CRAB_LIMITED;
        } else if (psi_crab < -lim) {
            psi_crab = -lim;
            flags |= DOCK_FLAG_CRAB_LIMITED;
        } else {
            /* inside the limit */
        }
        (void)dock_law_current_flag(input, &flags); /* |v_c| >= u_dock */
        /* eq. 7 */
        (void)dock_angle_wrap(psi_nc + psi_crab, &psi_d);
        status = dock_law_output(state->mode, (int32_t)DOCK_MODE_PURSUIT, psi_d, u_dock, flags,
                                 input, output);
        state->mode = (int32_t)DOCK_MODE_PURSUIT;
        state->last_heading_ref_rad = psi_d;
        state->has_output = 1u;
    }
    return status;
}
