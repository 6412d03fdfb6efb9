/**
 * @file fuzzy.c
 * @brief Fuzzy docking guidance, first-order Takagi-Sugeno (see fuzzy.h, docs/fuzzy-design.md).
 */
#include "libdock/fuzzy.h"

#include <math.h>
#include <stddef.h>

#include "libdock/dock_angle.h"
#include "libdock/dock_common.h"

/* 1 for v <= lo, 0 for v >= hi, linear in between (lo < hi, checked by validate). */
static float ramp_down(float v, float lo, float hi)
{
    float r;
    if (v <= lo) {
        r = 1.0f;
    } else if (v >= hi) {
        r = 0.0f;
    } else {
        r = (hi - v) / (hi - lo);
    }
    return r;
}

static int all_finite(const float *v, int n)
{
    int ok = 1;
    int i;
    for (i = 0; i < n; ++i) {
        if (!isfinite(v[i])) {
            ok = 0;
        }
    }
    return ok;
}

static int strictly_increasing(const float *v, int n)
{
    int ok = 1;
    int i;
    for (i = 1; i < n; ++i) {
        if (!(v[i] > v[i - 1])) {
            ok = 0;
        }
    }
    return ok;
}

dock_status_t dock_fuzzy_default_params(dock_fuzzy_params_t *params)
{
    dock_status_t st = DOCK_OK;
    if (params == NULL) {
        st = DOCK_E_NULL;
    } else {
        params->dt_s = 0.1f;
        params->along_breaks_m[0] = -3.0f;
        params->along_breaks_m[1] = -1.0f;
        params->along_breaks_m[2] = 10.0f;
        params->along_breaks_m[3] = 20.0f;
        params->along_breaks_m[4] = 40.0f;
        params->along_breaks_m[5] = 60.0f;
        params->corridor_m[0] = 5.0f;
        params->corridor_m[1] = 10.0f;
        params->near_corridor_m[0] = 1.0f;
        params->near_corridor_m[1] = 3.0f;
        params->behind_cross_m[0] = 2.0f;
        params->behind_cross_m[1] = 4.0f;
        params->behind_cross_m[2] = 8.0f;
        params->behind_cross_m[3] = 12.0f;
        params->surge_max_mps = 1.5f;
    }
    return st;
}

dock_status_t dock_fuzzy_validate(const dock_fuzzy_params_t *params)
{
    dock_status_t st = DOCK_OK;
    if (params == NULL) {
        st = DOCK_E_NULL;
    } else if (!isfinite(params->dt_s) || !all_finite(params->along_breaks_m, DOCK_FUZZY_ALONG_BREAKS) ||
               !all_finite(params->corridor_m, 2) || !all_finite(params->near_corridor_m, 2) ||
               !all_finite(params->behind_cross_m, 4) || !isfinite(params->surge_max_mps)) {
        st = DOCK_E_PARAM_NONFINITE;
    } else if ((dock_dt_check(params->dt_s) != DOCK_OK) || !(params->corridor_m[0] > 0.0f) ||
               !(params->near_corridor_m[0] > 0.0f) || !(params->behind_cross_m[0] > 0.0f) ||
               !(params->surge_max_mps > 0.0f) || (params->surge_max_mps > DOCK_MAX_ABS_SPEED_MPS)) {
        st = DOCK_E_PARAM_RANGE;
    } else if (!strictly_increasing(params->along_breaks_m, DOCK_FUZZY_ALONG_BREAKS) ||
               !strictly_increasing(params->corridor_m, 2) ||
               !strictly_increasing(params->near_corridor_m, 2) ||
               !strictly_increasing(params->behind_cross_m, 4)) {
        st = DOCK_E_PARAM_ORDER;
    } else {
        /* valid */
    }
    return st;
}

dock_status_t dock_fuzzy_reset(dock_fuzzy_state_t *state)
{
    dock_status_t st = DOCK_OK;
    if (state == NULL) {
        st = DOCK_E_NULL;
    } else {
        int k;
        state->mode = (int32_t)DOCK_MODE_UNINIT;
        state->last_heading_ref_rad = 0.0f;
        state->has_output = 0u;
        for (k = 0; k < DOCK_FUZZY_NUM_SECTIONS; ++k) {
            state->firing[k] = 0.0f;
        }
        state->init_marker = DOCK_FUZZY_INIT_MARKER;
    }
    return st;
}

dock_status_t dock_fuzzy_init(dock_fuzzy_state_t *state, const dock_fuzzy_params_t *params)
{
    dock_status_t st;
    if (state == NULL) {
        st = DOCK_E_NULL;
    } else {
        st = dock_fuzzy_validate(params);
        if (st == DOCK_OK) {
            st = dock_fuzzy_reset(state);
        } else {
            state->init_marker = 0u; /* an init that failed leaves an unusable state */
        }
    }
    return st;
}

dock_status_t dock_fuzzy_firing(const dock_fuzzy_params_t *params, float along_range_m,
                                float cross_range_m, float firing[DOCK_FUZZY_NUM_SECTIONS])
{
    dock_status_t st = DOCK_OK;
    if ((params == NULL) || (firing == NULL)) {
        st = DOCK_E_NULL;
    } else if (!isfinite(along_range_m) || !isfinite(cross_range_m)) {
        st = DOCK_E_INPUT_NONFINITE;
    } else {
        const float *b = params->along_breaks_m;
        const float a = along_range_m;
        const float c = fabsf(cross_range_m);
        const int pos = (cross_range_m >= 0.0f) ? 1 : 0;
        float along[DOCK_FUZZY_ALONG_COUNT];
        float cross[9];
        float r01, r23, r45, corridor, near_corridor, shadow, wide;
        int k;

        /* Along-range partition of unity: the three ramps do not overlap (b strictly increasing). */
        r01 = ramp_down(a, b[0], b[1]);
        r23 = ramp_down(a, b[2], b[3]);
        r45 = ramp_down(a, b[4], b[5]);
        along[DOCK_FUZZY_ALONG_BEHIND] = r01;
        along[DOCK_FUZZY_ALONG_NEAR] = (1.0f - r01) * r23;
        along[DOCK_FUZZY_ALONG_MID] = (1.0f - r23) * r45;
        along[DOCK_FUZZY_ALONG_FAR] = 1.0f - r45;

        /* Cross-range sets. The corridor set is shared by FAR and MID; NEAR has its own. */
        corridor = ramp_down(c, params->corridor_m[0], params->corridor_m[1]);
        near_corridor = ramp_down(c, params->near_corridor_m[0], params->near_corridor_m[1]);
        shadow = ramp_down(c, params->behind_cross_m[0], params->behind_cross_m[1]);
        wide = 1.0f - ramp_down(c, params->behind_cross_m[2], params->behind_cross_m[3]);
        cross[DOCK_FUZZY_CROSS_CORRIDOR] = corridor;
        cross[DOCK_FUZZY_CROSS_LATERAL_POS] = pos ? (1.0f - corridor) : 0.0f;
        cross[DOCK_FUZZY_CROSS_LATERAL_NEG] = pos ? 0.0f : (1.0f - corridor);
        cross[DOCK_FUZZY_CROSS_SHADOW_POS] = pos ? shadow : 0.0f;
        cross[DOCK_FUZZY_CROSS_SHADOW_NEG] = pos ? 0.0f : shadow;
        cross[DOCK_FUZZY_CROSS_BESIDE_POS] = pos ? (1.0f - shadow - wide) : 0.0f;
        cross[DOCK_FUZZY_CROSS_BESIDE_NEG] = pos ? 0.0f : (1.0f - shadow - wide);
        cross[DOCK_FUZZY_CROSS_WIDE_POS] = pos ? wide : 0.0f;
        cross[DOCK_FUZZY_CROSS_WIDE_NEG] = pos ? 0.0f : wide;

        for (k = 1; k <= DOCK_FUZZY_NUM_SECTIONS; ++k) {
            const dock_fuzzy_rule_t *rule = NULL;
            float w = 0.0f;
            if (dock_fuzzy_table_rule(k, &rule) == DOCK_OK) {
                float cw = cross[rule->cross_set];
                /* In the NEAR band the corridor and lateral sets use the narrower corridor. */
                if (rule->along_band == (uint8_t)DOCK_FUZZY_ALONG_NEAR) {
                    if (rule->cross_set == (uint8_t)DOCK_FUZZY_CROSS_CORRIDOR) {
                        cw = near_corridor;
                    } else if (rule->cross_set == (uint8_t)DOCK_FUZZY_CROSS_LATERAL_POS) {
                        cw = pos ? (1.0f - near_corridor) : 0.0f;
                    } else {
                        cw = pos ? 0.0f : (1.0f - near_corridor);
                    }
                }
                w = along[rule->along_band] * cw;
            }
            firing[k - 1] = w;
        }
    }
    return st;
}

/* Writes the safe output for a rejected step; the state is not modified. */
static dock_status_t reject(const dock_fuzzy_state_t *state, const dock_input_t *input,
                            dock_output_t *output, dock_status_t why)
{
    if (output != NULL) {
        if ((state != NULL) && (state->init_marker == DOCK_FUZZY_INIT_MARKER)) {
            (void)dock_safe_output(state->last_heading_ref_rad, state->has_output, input,
                                   state->mode, output);
        } else {
            (void)dock_safe_output(0.0f, 0u, input, (int32_t)DOCK_MODE_UNINIT, output);
        }
    }
    return why;
}

dock_status_t dock_fuzzy_step(dock_fuzzy_state_t *state, const dock_fuzzy_params_t *params,
                              const dock_input_t *input, dock_output_t *output)
{
    dock_status_t st;
    if ((state == NULL) || (params == NULL) || (input == NULL) || (output == NULL)) {
        st = reject(state, input, output, DOCK_E_NULL);
    } else if (state->init_marker != DOCK_FUZZY_INIT_MARKER) {
        st = reject(state, input, output, DOCK_E_STATE);
    } else if ((st = dock_fuzzy_validate(params)) != DOCK_OK) {
        st = reject(state, input, output, st);
    } else if ((st = dock_input_check(input)) != DOCK_OK) {
        st = reject(state, input, output, st);
    } else {
        float w[DOCK_FUZZY_NUM_SECTIONS];
        const float ar = -input->x_m;
        const float cr = input->y_m;
        int32_t dominant = 1;
        float w_max = -1.0f;
        float ref_heading = 0.0f;
        float ref_speed = 0.0f;
        float heading = 0.0f;
        float speed_factor = 0.0f;
        float surge;
        uint32_t flags = 0u;
        int32_t k;
        int32_t mode;

        st = dock_fuzzy_firing(params, ar, cr, w);
        for (k = 1; (st == DOCK_OK) && (k <= DOCK_FUZZY_NUM_SECTIONS); ++k) {
            if (w[k - 1] > w_max) {
                w_max = w[k - 1];
                dominant = k;
            }
        }
        if (st == DOCK_OK) {
            st = dock_fuzzy_table_eval(dominant, ar, cr, &ref_heading, &ref_speed);
        }
        /* Weighted mean about the dominant rule's heading: psi = psi_dom + sum_k w_k wrap(psi_k -
         * psi_dom) with sum_k w_k = 1. Differences are wrapped, so rules either side of +-180 deg
         * average to a heading near 180 deg, not near 0. */
        for (k = 1; (st == DOCK_OK) && (k <= DOCK_FUZZY_NUM_SECTIONS); ++k) {
            if (w[k - 1] > 0.0f) {
                float hk = 0.0f;
                float fk = 0.0f;
                float dk = 0.0f;
                st = dock_fuzzy_table_eval(k, ar, cr, &hk, &fk);
                if (st == DOCK_OK) {
                    st = dock_angle_diff(hk, ref_heading, &dk);
                }
                heading += w[k - 1] * dk;
                speed_factor += w[k - 1] * fk;
            }
        }
        if (st == DOCK_OK) {
            st = dock_angle_wrap(ref_heading + heading, &heading);
        }
        surge = input->dock_speed_mps * speed_factor;
        if (!(surge <= params->surge_max_mps)) {
            surge = params->surge_max_mps;
            flags |= DOCK_FLAG_OUTPUT_SATURATED;
        } else if (surge < 0.0f) {
            surge = 0.0f;
            flags |= DOCK_FLAG_OUTPUT_SATURATED;
        } else {
            /* in range */
        }
        if ((st != DOCK_OK) || !isfinite(heading) || !isfinite(surge)) {
            /* Cannot happen with validated params and a checked input; kept as a guard. */
            st = reject(state, input, output, DOCK_E_INPUT_RANGE);
        } else {
            mode = (int32_t)DOCK_MODE_FUZZY_SECTION_BASE + dominant;
            if (mode != state->mode) {
                flags |= DOCK_FLAG_MODE_CHANGED;
            }
            if (input->x_m >= 0.0f) {
                flags |= DOCK_FLAG_PAST_STATION;
            }
            if ((input->current_x_mps * input->current_x_mps) +
                    (input->current_y_mps * input->current_y_mps) >=
                input->dock_speed_mps * input->dock_speed_mps) {
                flags |= DOCK_FLAG_CURRENT_EXCEEDS_SPEED;
            }
            for (k = 0; k < DOCK_FUZZY_NUM_SECTIONS; ++k) {
                state->firing[k] = w[k];
            }
            state->mode = mode;
            state->last_heading_ref_rad = heading;
            state->has_output = 1u;
            output->heading_ref_rad = heading;
            output->surge_ref_mps = surge;
            output->mode = mode;
            output->flags = flags;
        }
    }
    return st;
}
