/**
 * @file fuzzy.c
 * @brief Fuzzy docking guidance, first-order Takagi-Sugeno (see fuzzy.h, docs/fuzzy-design.md).
 */
#include "libdock/fuzzy.h"

#include <math.h>
#include <stddef.h>
#include <string.h>

#include "libdock/dock_angle.h"
#include "libdock/dock_common.h"
#include "dock_law_common.h"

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

/* Folds a bounded angle into [-pi, pi) by whole turns. Used only for rule headings and their
 * differences, whose magnitude is bounded (rule inputs saturated at 50 m, so |psi_k| < 14 rad and
 * at most three turns are removed): the cheap path of dock_angle_wrap, which still wraps the
 * output. Keeps the step inside its instruction budget (docs/fuzzy-design.md). */
#define FZ_TWO_PI 6.28318530717958648f
static float fold_angle(float a)
{
    float r = a;
    int i;
    for (i = 0; (i < 8) && (r >= DOCK_PI_F); ++i) {
        r -= FZ_TWO_PI;
    }
    for (i = 0; (i < 8) && (r < -DOCK_PI_F); ++i) {
        r += FZ_TWO_PI;
    }
    return r;
}

/* psi_k at saturated (AR, CR), as dock_fuzzy_table_eval computes it (without the call). */
static float rule_heading(const dock_fuzzy_rule_t *r, float ar_sat, float cr_sat)
{
    return r->heading_offset_rad + (r->heading_per_cr_radpm * cr_sat) + (r->heading_per_ar_radpm * ar_sat);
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
    } else {
        /* Straight-line checks (this runs on every step; see the instruction budget in
         * docs/fuzzy-design.md). A sum of finite values can overflow, so each is checked. */
        const float *b = params->along_breaks_m;
        const float *c = params->corridor_m;
        const float *n = params->near_corridor_m;
        const float *h = params->behind_cross_m;
        const int finite = isfinite(params->dt_s) && isfinite(b[0]) && isfinite(b[1]) &&
                           isfinite(b[2]) && isfinite(b[3]) && isfinite(b[4]) && isfinite(b[5]) &&
                           isfinite(c[0]) && isfinite(c[1]) && isfinite(n[0]) && isfinite(n[1]) &&
                           isfinite(h[0]) && isfinite(h[1]) && isfinite(h[2]) && isfinite(h[3]) &&
                           isfinite(params->surge_max_mps);
        if (!finite) {
            st = DOCK_E_PARAM_NONFINITE;
        } else if ((params->dt_s <= 0.0f) || (params->dt_s > DOCK_MAX_DT_S) || (c[0] <= 0.0f) ||
                   (n[0] <= 0.0f) || (h[0] <= 0.0f) || (params->surge_max_mps <= 0.0f) ||
                   (params->surge_max_mps > DOCK_MAX_ABS_SPEED_MPS)) {
            st = DOCK_E_PARAM_RANGE;
        } else if ((b[1] <= b[0]) || (b[2] <= b[1]) || (b[3] <= b[2]) || (b[4] <= b[3]) ||
                   (b[5] <= b[4]) || (c[1] <= c[0]) || (n[1] <= n[0]) || (h[1] <= h[0]) ||
                   (h[2] <= h[1]) || (h[3] <= h[2])) {
            st = DOCK_E_PARAM_ORDER;
        } else {
            /* valid */
        }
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
    dock_status_t st = (state == NULL) ? DOCK_E_NULL : dock_fuzzy_validate(params);
    if (st == DOCK_OK) {
        st = dock_fuzzy_reset(state);
    } else if (state != NULL) {
        state->init_marker = 0u; /* an init that failed leaves an unusable state */
    }
    return st;
}

/* Firing strengths at finite (AR, CR); params assumed valid (see dock_fuzzy_firing). */
static void compute_firing(const dock_fuzzy_params_t *params, float along_range_m,
                           float cross_range_m, float firing[DOCK_FUZZY_NUM_SECTIONS])
{
    const float *b = params->along_breaks_m;
    const float a = along_range_m;
    const float c = fabsf(cross_range_m);
    const int pos = (cross_range_m >= 0.0f) ? 1 : 0;
    float along[DOCK_FUZZY_ALONG_COUNT];
    float cross[9];
    float cross_near[9];
    const float *cross_of_band[DOCK_FUZZY_ALONG_COUNT];
    float r01, r23, r45, corridor, near_corridor, shadow, wide;
    const dock_fuzzy_rule_t *rules = NULL;
    int k;

    /* Along-range partition of unity: the three ramps do not overlap (b strictly increasing). */
    r01 = ramp_down(a, b[0], b[1]);
    r23 = ramp_down(a, b[2], b[3]);
    r45 = ramp_down(a, b[4], b[5]);
    along[DOCK_FUZZY_ALONG_BEHIND] = r01;
    along[DOCK_FUZZY_ALONG_NEAR] = (1.0f - r01) * r23;
    along[DOCK_FUZZY_ALONG_MID] = (1.0f - r23) * r45;
    along[DOCK_FUZZY_ALONG_FAR] = 1.0f - r45;

    /* Cross-range sets. The corridor set is shared by FAR and MID; NEAR has its own, narrower
     * one; the behind sets are used only by the BEHIND band (each band's sets sum to 1). */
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
    cross_near[DOCK_FUZZY_CROSS_CORRIDOR] = near_corridor;
    cross_near[DOCK_FUZZY_CROSS_LATERAL_POS] = pos ? (1.0f - near_corridor) : 0.0f;
    cross_near[DOCK_FUZZY_CROSS_LATERAL_NEG] = pos ? 0.0f : (1.0f - near_corridor);
    for (k = DOCK_FUZZY_CROSS_SHADOW_POS; k <= DOCK_FUZZY_CROSS_WIDE_NEG; ++k) {
        cross_near[k] = 0.0f; /* behind sets never fire in front */
    }
    cross_of_band[DOCK_FUZZY_ALONG_FAR] = cross;
    cross_of_band[DOCK_FUZZY_ALONG_MID] = cross;
    cross_of_band[DOCK_FUZZY_ALONG_NEAR] = cross_near;
    cross_of_band[DOCK_FUZZY_ALONG_BEHIND] = cross;

    (void)dock_fuzzy_table_rules(&rules);
    for (k = 0; k < DOCK_FUZZY_NUM_SECTIONS; ++k) {
        const uint8_t band = rules[k].along_band;
        firing[k] = along[band] * cross_of_band[band][rules[k].cross_set];
    }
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
        compute_firing(params, along_range_m, cross_range_m, firing);
    }
    return st;
}

dock_status_t dock_fuzzy_step(dock_fuzzy_state_t *state, const dock_fuzzy_params_t *params,
                              const dock_input_t *input, dock_output_t *output)
{
    const uint8_t args_ok =
        ((state != NULL) && (params != NULL) && (input != NULL) && (output != NULL)) ? 1u : 0u;
    const uint8_t state_ok =
        ((state != NULL) && (state->init_marker == DOCK_FUZZY_INIT_MARKER)) ? 1u : 0u;
    dock_status_t st =
        dock_law_step_check(args_ok, state_ok, dock_fuzzy_validate(params), input);
    if (st != DOCK_OK) {
        /* An initialised state holds its last output, even when another argument is NULL. */
        (void)dock_law_reject(DOCK_LAW_HOLD_IF(state_ok, state), input, output, st);
    } else {
        float w[DOCK_FUZZY_NUM_SECTIONS];
        const float ar = -input->x_m;
        const float cr = input->y_m;
        int32_t dominant = 1;
        float w_max = -1.0f;
        const float ar_sat = dock_law_saturate(ar, DOCK_FUZZY_RULE_INPUT_LIMIT_M);
        const float cr_sat = dock_law_saturate(cr, DOCK_FUZZY_RULE_INPUT_LIMIT_M);
        const dock_fuzzy_rule_t *rules = NULL;
        float ref_heading = 0.0f;
        float heading = 0.0f;
        float speed_factor = 0.0f;
        float surge;
        uint32_t flags = 0u;
        int32_t k;
        int32_t mode;

        compute_firing(params, ar, cr, w); /* input checked: ar, cr finite */
        st = DOCK_OK;
        (void)dock_fuzzy_table_rules(&rules);
        /* One pass: the dominant section (largest w, lowest index on a tie) and the weighted mean
         * psi = psi_ref + sum_k w_k wrap(psi_k - psi_ref), sum_k w_k = 1, about the heading of the
         * first firing rule. Differences are wrapped, so rules either side of +-180 deg average to
         * a heading near 180 deg, not near 0; the result does not depend on which firing rule is
         * the reference while the firing rules lie within 180 deg of each other (they do: at most
         * four neighbouring sections fire). Rule headings are bounded (inputs saturated at
         * 50 m), so one wrap of each difference is exact. */
        for (k = 0; (st == DOCK_OK) && (k < DOCK_FUZZY_NUM_SECTIONS); ++k) {
            const float wk = w[k];
            if (wk > 0.0f) {
                const float hk = rule_heading(&rules[k], ar_sat, cr_sat);
                if (w_max < 0.0f) {
                    ref_heading = hk; /* first firing rule */
                }
                if (wk > w_max) {
                    w_max = wk;
                    dominant = k + 1;
                }
                heading += wk * fold_angle(hk - ref_heading);
                speed_factor += wk * rules[k].speed_factor;
            }
        }
        if (st == DOCK_OK) {
            st = dock_angle_wrap(fold_angle(ref_heading + heading), &heading);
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
            st = dock_law_reject(DOCK_LAW_HOLD_OF(state), input, output, DOCK_E_INPUT_RANGE);
        } else {
            mode = (int32_t)DOCK_MODE_FUZZY_SECTION_BASE + dominant;
            (void)dock_law_current_flag(input, &flags);
            st = dock_law_output(state->mode, mode, heading, surge, flags, input, output);
            (void)memcpy(state->firing, w, sizeof(state->firing));
            state->mode = mode;
            state->last_heading_ref_rad = heading;
            state->has_output = 1u;
        }
    }
    return st;
}
