/**
 * @file alos_entry.c
 * @brief ALOS entry docking guidance (ours, not in the survey); see alos_entry.h and
 *        docs/alos-entry.md for the equations (M1)-(M4), (A1)-(A3), (E1).
 */
#include "libdock/alos_entry.h"

#include <math.h>
#include <stddef.h>

#include "dock_law_core.h"
#include "libdock/dock_angle.h"

#if DOCK_PARAM_NAMES
static const char *const k_ae_surge_plans[] = {"crab_limited", "dock_speed"}; /* dock_alos_entry_surge_plan_t */
static const char *const k_ae_entry_lines[] = {"aimed", "axis"};              /* dock_alos_entry_line_t */
#endif

/* Parameter rows (docs/parameters.md): REAL(field, unit, min, max, default), ranges inclusive;
 * CHOICE(field, names, n, default). */
#define AE_ROWS(REAL, CHOICE)                                                                                          \
    DOCK_PARAM_DT_ROW(REAL)                                                                                            \
    REAL(lookahead_m, "m", DOCK_ALOS_ENTRY_MIN_LOOKAHEAD_M, DOCK_ALOS_ENTRY_MAX_LOOKAHEAD_M,                           \
         DOCK_ALOS_ENTRY_DEFAULT_LOOKAHEAD_M)                                                                          \
    REAL(adapt_gain_rad_per_m_s, "rad/(m s)", 0.0f, DOCK_ALOS_ENTRY_MAX_ADAPT_GAIN,                                    \
         DOCK_ALOS_ENTRY_DEFAULT_ADAPT_GAIN)                                                                           \
    REAL(adapt_limit_rad, "rad", 0.0f, DOCK_HALF_PI_F, DOCK_ALOS_ENTRY_DEFAULT_ADAPT_LIMIT_RAD)                        \
    REAL(crab_limit_rad, "rad", DOCK_ALOS_ENTRY_MIN_CRAB_LIMIT_RAD, DOCK_ALOS_ENTRY_MAX_CRAB_LIMIT_RAD,                \
         DOCK_ALOS_ENTRY_DEFAULT_CRAB_LIMIT_RAD)                                                                       \
    REAL(astern_band_rad, "rad", 0.0f, DOCK_HALF_PI_F, DOCK_ALOS_ENTRY_DEFAULT_ASTERN_BAND_RAD)                        \
    REAL(heading_limit_rad, "rad", DOCK_PARAM_MIN_POSITIVE, DOCK_ALOS_ENTRY_MAX_HEADING_LIMIT_RAD,                     \
         DOCK_ALOS_ENTRY_DEFAULT_HEADING_LIMIT_RAD)                                                                    \
    REAL(mouth_x_m, "m", -DOCK_MAX_ABS_POSITION_M, 0.0f, DOCK_ALOS_ENTRY_DEFAULT_MOUTH_X_M)                            \
    REAL(nose_offset_m, "m", 0.0f, DOCK_MAX_ABS_POSITION_M, DOCK_ALOS_ENTRY_DEFAULT_NOSE_OFFSET_M)                     \
    REAL(entry_offset_max_m, "m", 0.0f, DOCK_MAX_ABS_POSITION_M, DOCK_ALOS_ENTRY_DEFAULT_ENTRY_OFFSET_MAX_M)           \
    REAL(surge_max_mps, "m/s", DOCK_PARAM_MIN_POSITIVE, DOCK_MAX_ABS_SPEED_MPS, DOCK_ALOS_ENTRY_DEFAULT_SURGE_MAX_MPS) \
    CHOICE(surge_plan, k_ae_surge_plans, 2, DOCK_ALOS_ENTRY_SURGE_CRAB_LIMITED)                                        \
    CHOICE(entry_line, k_ae_entry_lines, 2, DOCK_ALOS_ENTRY_LINE_AIMED)

#define DOCK_PARAM_STRUCT dock_alos_entry_params_t
DOCK_PARAM_LAW_TABLE(alos_entry, AE_ROWS);

dock_status_t dock_alos_entry_check(const dock_alos_entry_params_t *params, int32_t *bad_index)
{
    return DOCK_PARAM_LAW_ROWS_STATUS(alos_entry, AE_ROWS, bad_index);
}

/* 1 when the state is initialised, in one of this law's modes, b_hat finite and within its
 * largest range, the entry line finite and the branch flag 0 or 1 (0 for NULL). */
static uint8_t ae_state_ok(const dock_alos_entry_state_t *state)
{
    return ((dock_law_core_ok(DOCK_LAW_CORE_OF(state), DOCK_ALOS_ENTRY_INIT_MARKER, (int32_t)DOCK_MODE_AE_APPROACH,
                              (int32_t)DOCK_MODE_AE_INSIDE) != 0u) &&
            isfinite(state->b_hat_rad) && (fabsf(state->b_hat_rad) <= DOCK_HALF_PI_F) && isfinite(state->entry_y_m) &&
            (fabsf(state->entry_y_m) <= DOCK_MAX_ABS_POSITION_M) && (state->astern <= 1u))
               ? 1u
               : 0u;
}

/* What the managed surge plans for this step. */
typedef struct {
    float u_x_mps;    /* speed over ground along the station axis, x of {D} [m/s] */
    float psi_ff_rad; /* heading that holds a path parallel to the axis at u_x (feed-forward) [rad] */
    float dir;        /* +1 ahead through the water, -1 astern */
} ae_plan_t;

/* Managed surge (M1)-(M3): with a = u_dock - u_c the through-water velocity that holds the path at
 * u_x = u_dock is (a, -v_c). Ahead (a >= 0) the body points along it, psi_ff = atan2(-v_c, a);
 * astern (a < 0: the along current exceeds u_dock) the body points against it,
 * psi_ff = atan2(v_c, -a). The plan is feasible when |psi_ff| <= crab_limit, astern also up to
 * crab_limit + astern_band while the previous step was astern (so that a noisy current estimate
 * does not switch the branch every step); with surge_plan = dock_speed always. Otherwise: ahead at
 * the crab limit, psi_ff = -sgn(v_c) crab_limit and the slowest speed that holds the path there,
 * u_x = u_c + |v_c| / tan(crab_limit) > u_dock. *astern is the branch taken. */
static ae_plan_t ae_plan(const dock_alos_entry_params_t *p, const dock_input_t *in, uint8_t *astern)
{
    const float u_dock = in->dock_speed_mps;
    const float u_c = in->current_x_mps;
    const float v_c = in->current_y_mps;
    const float a = u_dock - u_c;
    const uint8_t ahead = (a >= 0.0f) ? 1u : 0u;
    const float band = ((ahead == 0u) && (*astern != 0u)) ? p->astern_band_rad : 0.0f;
    const uint8_t any_crab = (p->surge_plan == (int32_t)DOCK_ALOS_ENTRY_SURGE_DOCK_SPEED) ? 1u : 0u;
    ae_plan_t plan;
    plan.psi_ff_rad = (ahead != 0u) ? atan2f(-v_c, a) : atan2f(v_c, -a); /* (M2) */
    plan.u_x_mps = u_dock;
    plan.dir = (ahead != 0u) ? 1.0f : -1.0f;
    if ((any_crab != 0u) || (fabsf(plan.psi_ff_rad) <= (p->crab_limit_rad + band))) {
        *astern = (uint8_t)(1u - ahead); /* (M1) feasible at u_dock */
    } else {
        plan.psi_ff_rad = (v_c > 0.0f) ? -p->crab_limit_rad : p->crab_limit_rad; /* (M3) */
        plan.u_x_mps = u_c + (fabsf(v_c) / tanf(p->crab_limit_rad));
        plan.dir = 1.0f;
        *astern = 0u;
    }
    return plan;
}

/* Entry line (E1): y_t = -d_e tan(psi_e), d_e = nose_offset - mouth_x (the distance of the
 * reference point from the station centre when the nose is at the mouth on a course along the
 * axis), so that the heading psi_e held on the line points at the station centre there; clamped
 * to +-entry_offset_max_m. entry_line = axis: y_t = 0. */
static float ae_entry_line(const dock_alos_entry_params_t *p, float psi_e)
{
    float y_t = 0.0f;
    if (p->entry_line == (int32_t)DOCK_ALOS_ENTRY_LINE_AIMED) {
        const float d_e = p->nose_offset_m - p->mouth_x_m;
        y_t = dock_clamp(-d_e * tanf(psi_e), -p->entry_offset_max_m, p->entry_offset_max_m);
    }
    return y_t;
}

/* ALOS (A1)-(A2) on the line y = y_t, path angle 0, cross-track error e = y - y_t:
 *   psi_d = psi_e - dir atan(e / Delta),  psi_e = psi_ff - dir b_hat
 * and, when adapt is 1, b_hat advanced one explicit Euler step of
 *   d b_hat / dt = gamma Delta e / sqrt(Delta^2 + e^2)
 * clamped to +-adapt_limit (a projection). Returns psi_d, clamped to +-heading_limit. */
static float ae_alos(dock_alos_entry_state_t *s, const dock_alos_entry_params_t *p, const dock_input_t *in, float psi_e,
                     float dir, uint8_t adapt)
{
    const float delta = p->lookahead_m;
    /* |y|, |y_t| <= DOCK_MAX_ABS_POSITION_M: e^2 <= 4e10 stays finite in float */
    const float e = in->y_m - s->entry_y_m;
    const float psi_d = dock_clamp(psi_e - (dir * atanf(e / delta)), -p->heading_limit_rad, p->heading_limit_rad);
    if (adapt != 0u) {
        const float rate = p->adapt_gain_rad_per_m_s * delta * e / sqrtf((delta * delta) + (e * e));
        s->b_hat_rad = dock_clamp(s->b_hat_rad + (p->dt_s * rate), -p->adapt_limit_rad, p->adapt_limit_rad);
    }
    return psi_d;
}

/* Surge reference over ground along body x (M4): a vehicle at heading psi (measured, clamped to
 * +-heading_limit: cos psi >= cos(DOCK_ALOS_ENTRY_MAX_HEADING_LIMIT_RAD) > 0) moving through the
 * water along its axis has the body-y ground speed v_c^B = -u_c sin psi + v_c cos psi, so its speed
 * over ground along x is u_x when u_ref = (u_x + v_c^B sin psi) / cos psi; clamped to
 * [0, surge_max_mps] (astern through the water is the low level's: its surge loop feeds forward
 * u_ref - u_c^B; a negative speed over ground along the body would only come from a transient
 * heading far off the plan). c, sn: cos and sin of the clamped heading. */
static float ae_surge(const dock_alos_entry_params_t *p, const dock_input_t *in, float u_x, float c, float sn,
                      uint32_t *flags)
{
    const float v_cb = (-in->current_x_mps * sn) + (in->current_y_mps * c);
    return dock_clamp_flag((u_x + (v_cb * sn)) / c, 0.0f, p->surge_max_mps, DOCK_FLAG_OUTPUT_SATURATED, flags);
}

dock_status_t dock_alos_entry_step(dock_alos_entry_state_t *state, const dock_alos_entry_params_t *params,
                                   const dock_input_t *input, dock_output_t *output)
{
    dock_status_t st = dock_law_step_begin(DOCK_LAW_CORE_OF(state), ae_state_ok(state), params,
                                           dock_alos_entry_check(params, NULL), input, output);
    if (st == DOCK_OK) {
        dock_alos_entry_state_t s = *state;             /* the state changes only on success */
        dock_law_work_t w = dock_law_work_start(input); /* heading 0, surge u_dock */
        const ae_plan_t plan = ae_plan(params, input, &s.astern);
        const float lim = params->heading_limit_rad;
        const float psi_e = dock_clamp(plan.psi_ff_rad - (plan.dir * s.b_hat_rad), -lim, lim);
        int32_t mode = (s.core.mode == (int32_t)DOCK_MODE_UNINIT) ? (int32_t)DOCK_MODE_AE_APPROACH : s.core.mode;
        float psi_m = 0.0f;
        float c;
        float sn;
        (void)dock_angle_wrap(input->heading_rad, &psi_m);
        psi_m = dock_clamp(psi_m, -lim, lim);
        c = cosf(psi_m);
        sn = sinf(psi_m);
        if (mode == (int32_t)DOCK_MODE_AE_APPROACH) {
            s.entry_y_m = ae_entry_line(params, psi_e);
            /* (A3) the nose (nose_offset ahead along the heading) reaches the mouth plane; the
             * heading clamped to the limit only shortens the nose's reach (cos is larger) */
            if ((input->x_m + (params->nose_offset_m * c)) >= params->mouth_x_m) {
                mode = (int32_t)DOCK_MODE_AE_INSIDE;
            }
        }
        /* inside the funnel: the line and b_hat stay as they were at the mouth (contact forces
         * are not the current) */
        w.heading_ref_rad =
            ae_alos(&s, params, input, psi_e, plan.dir, (mode == (int32_t)DOCK_MODE_AE_APPROACH) ? 1u : 0u);
        w.surge_ref_mps = ae_surge(params, input, plan.u_x_mps, c, sn, &w.flags);
        if (fabsf(s.b_hat_rad) >= params->adapt_limit_rad) {
            w.flags |= DOCK_FLAG_INTEGRATOR_LIMITED;
        }
        if (plan.u_x_mps > input->dock_speed_mps) {
            w.flags |= DOCK_FLAG_CRAB_LIMITED;
        }
        (void)dock_angle_wrap(w.heading_ref_rad, &w.heading_ref_rad);
        dock_law_current_flag(input, &w.flags);
        st = dock_law_step_end(&s.core, mode, &w, input, output);
        if (st == DOCK_OK) {
            *state = s;
        }
    }
    return st;
}
