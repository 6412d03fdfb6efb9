/**
 * @file go_around_phases.c
 * @brief The go-around supervisor's own phases, its gate and its predictor (go_around.h). Internal:
 *        a translation unit of its own so that none of it is inlined into dock_go_around_step, whose
 *        frame lies under the wrapped law's step (the stack budget, docs/go-around.md).
 */
#include "go_around_phases.h"

#include <math.h>
#include <stddef.h>

#include "dock_law_core.h"
#include "libdock/dock_angle.h"
#include "libdock/dock_common.h"

/* sgn as eq. (45) compares it: -1, 0 or 1. */
static int32_t ga_sign(float v)
{
    int32_t s = 0;
    if (v > 0.0f) {
        s = 1;
    } else if (v < 0.0f) {
        s = -1;
    } else {
        s = 0;
    }
    return s;
}

/* The predictor (go_around.h): g_p of eqs. (43)-(46) at the nose's straight-line crossing of the
 * mouth plane, heading held. Inputs checked by the caller. */
float dock_go_around_predicted_g_(const dock_go_around_params_t *p, const dock_input_t *in)
{
    float g = DOCK_GO_AROUND_NEVER_CROSSES_G;
    const float c = cosf(in->heading_rad);
    const float s = sinf(in->heading_rad);
    const float nose_x = in->x_m + (p->nose_offset_m * c);
    const float nose_y = in->y_m + (p->nose_offset_m * s);
    if (in->vel_x_mps > DOCK_GO_AROUND_MIN_CLOSING_MPS) {
        /* |x|, |y| <= 1e5, |v| <= 50, v_x >= 1e-3: t <= 2e8 s and every product stays finite. */
        const float t = (p->mouth_x_m - nose_x) / in->vel_x_mps;
        const float ye = nose_y + (in->vel_y_mps * t);
        const float xb = p->mouth_x_m - (p->nose_offset_m * c);
        const float yb = ye - (p->nose_offset_m * s);
        const float alpha_o = atan2f(-yb, -xb);
        float e_alpha = 0.0f;
        (void)dock_angle_diff(in->heading_rad, alpha_o, &e_alpha);
        {
            const float w = (ga_sign(ye) == ga_sign(e_alpha)) ? DOCK_GO_AROUND_W1 : DOCK_GO_AROUND_W2;
            g = 1.0f - ((w * fabsf(e_alpha)) * (1.0f + fabsf(alpha_o)));
        }
    }
    return g;
}

/* The nose's x [m] (heading psi). */
static float ga_nose_x(const dock_go_around_params_t *p, const dock_input_t *in)
{
    return in->x_m + (p->nose_offset_m * cosf(in->heading_rad));
}

/* The velocity over ground along the body x axis [m/s]. */
static float ga_along_mps(const dock_input_t *in)
{
    return (in->vel_x_mps * cosf(in->heading_rad)) + (in->vel_y_mps * sinf(in->heading_rad));
}

/* The gate's distance of the nose before the mouth plane (go_around.h) [m]. */
static float ga_gate_distance(const dock_go_around_params_t *p, const dock_input_t *in)
{
    /* u >= 0: the stop takes u / a over u^2 / (2a); then the turn in place pi / r. A current
     * towards the station (u_c > 0) carries the vehicle u_c (u / a + pi / r) closer meanwhile.
     * |v| <= 50 m/s, a, r >= 1e-3: finite. */
    float u = ga_along_mps(in);
    const float u_c = (in->current_x_mps > 0.0f) ? in->current_x_mps : 0.0f;
    u = (u > 0.0f) ? u : 0.0f;
    return p->gate_margin_m + ((u * u) / (2.0f * p->stop_decel_mps2)) +
           (u_c * ((u / p->stop_decel_mps2) + (DOCK_PI_F / p->turn_rate_radps)));
}

/* The outbound path's heading (ILOS on the path along -x through the station, angle pi, whose
 * starboard is -y of {D}: cross-track error -y) from the stored integral, without integrating. */
static float ga_outbound_heading(const dock_go_around_state_t *state, const dock_go_around_params_t *p,
                                 const dock_input_t *in)
{
    float psi = 0.0f;
    const float ye = -in->y_m + (p->out_sigma * state->ilos.y_int_m);
    (void)dock_angle_wrap(DOCK_PI_F - atanf(ye / p->out_lookahead_m), &psi);
    return psi;
}

/* Ends a step the supervisor drives itself: the output (dock_law_step_end on its core: common
 * flags, the core) and, on success, the state. */
static dock_status_t ga_own_output(dock_go_around_state_t *state, const dock_law_work_t *w, int32_t mode,
                                   const ga_next_t *next, const dock_input_t *in, dock_output_t *out)
{
    const dock_status_t status = dock_law_step_end(&state->core, mode, w, in, out);
    if (status == DOCK_OK) {
        state->phase = next->phase;
        state->attempts = next->attempts;
        state->predicted_g = next->predicted_g;
    }
    return status;
}

/* The output of a step in which the supervisor drives: heading, surge, DOCK_FLAG_GO_AROUND. */
static dock_law_work_t ga_work(const dock_input_t *in, float heading_rad, float surge_mps)
{
    dock_law_work_t w = dock_law_work_start(in);
    w.heading_ref_rad = heading_rad;
    w.surge_ref_mps = surge_mps;
    w.flags = DOCK_FLAG_GO_AROUND;
    return w;
}

uint8_t dock_go_around_near_gate_(const dock_go_around_params_t *p, const dock_input_t *in)
{
    const float v2 = (in->vel_x_mps * in->vel_x_mps) + (in->vel_y_mps * in->vel_y_mps);
    const float u_c = (in->current_x_mps > 0.0f) ? in->current_x_mps : 0.0f;
    const float reach = p->gate_margin_m + (v2 / (2.0f * p->stop_decel_mps2)) +
                        (u_c * ((sqrtf(v2) / p->stop_decel_mps2) + (DOCK_PI_F / p->turn_rate_radps)));
    return ((in->x_m + p->nose_offset_m) >= (p->mouth_x_m - reach)) ? 1u : 0u;
}

/* The gate of APPROACH (go_around.h): COMMITTED (next->phase) with an entry predicted, on the last
 * attempt or with the nose at the mouth; otherwise STOP, whose first output it writes (returns 1). */
static uint8_t ga_gate(dock_go_around_state_t *state, const dock_go_around_params_t *p, const dock_input_t *in,
                       ga_next_t *next, dock_output_t *out, dock_status_t *status)
{
    uint8_t own = 0u;
    if (dock_go_around_near_gate_(p, in) != 0u) {
        const float nose_x = ga_nose_x(p, in);
        if (nose_x >= (p->mouth_x_m - ga_gate_distance(p, in))) {
            next->predicted_g = dock_go_around_predicted_g_(p, in);
            if ((next->predicted_g > p->accept_g_min) || ((float)next->attempts >= p->max_attempts) ||
                (nose_x >= p->mouth_x_m)) {
                next->phase = (int32_t)DOCK_GO_AROUND_COMMITTED;
            } else {
                /* abort: stop with the measured heading held; turn later towards the side the vehicle is
                 * on (away from the axis); the outbound integral starts at 0 */
                float held = 0.0f;
                dock_law_work_t w;
                (void)dock_angle_wrap(in->heading_rad, &held);
                w = ga_work(in, held, 0.0f);
                next->phase = (int32_t)DOCK_GO_AROUND_STOP;
                *status = ga_own_output(state, &w, (int32_t)DOCK_MODE_GA_STOP, next, in, out);
                if (*status == DOCK_OK) {
                    state->hold_heading_rad = held;
                    if (in->y_m < 0.0f) {
                        state->turn_sign = -1;
                    } else {
                        state->turn_sign = 1;
                    }
                    (void)dock_ilos_reset(&state->ilos);
                }
                own = 1u;
            }
        }
    }
    return own;
}

/* STOP: heading held, surge 0 over ground; TURN once the speed along the body is below
 * stop_speed_mps. */
static dock_status_t ga_stop(dock_go_around_state_t *state, const dock_go_around_params_t *p, const dock_input_t *in,
                             ga_next_t *next, dock_output_t *out)
{
    const dock_law_work_t w = ga_work(in, state->hold_heading_rad, 0.0f);
    if (ga_along_mps(in) <= p->stop_speed_mps) {
        next->phase = (int32_t)DOCK_GO_AROUND_TURN;
    }
    return ga_own_output(state, &w, (int32_t)DOCK_MODE_GA_STOP, next, in, out);
}

/* TURN: in place (surge 0 over ground), a heading reference a quarter turn ahead on the chosen
 * side (the low level turns at its rate limit), until the outbound heading is within a quarter
 * turn; then OUTBOUND, whose first output this step gives. */
static dock_status_t ga_turn(dock_go_around_state_t *state, const dock_go_around_params_t *p, const dock_input_t *in,
                             ga_next_t *next, dock_output_t *out)
{
    dock_status_t status = DOCK_OK;
    float e = 0.0f;
    (void)dock_angle_diff(ga_outbound_heading(state, p, in), in->heading_rad, &e);
    if (fabsf(e) <= DOCK_HALF_PI_F) {
        next->phase = (int32_t)DOCK_GO_AROUND_OUTBOUND;
        status = dock_go_around_outbound_(state, p, in, next, out);
    } else {
        float ref = 0.0f;
        dock_law_work_t w;
        (void)dock_angle_wrap(in->heading_rad + ((float)state->turn_sign * DOCK_HALF_PI_F), &ref);
        w = ga_work(in, ref, 0.0f);
        status = ga_own_output(state, &w, (int32_t)DOCK_MODE_GA_TURN, next, in, out);
    }
    return status;
}

dock_status_t dock_go_around_outbound_(dock_go_around_state_t *state, const dock_go_around_params_t *p,
                                       const dock_input_t *in, const ga_next_t *next, dock_output_t *out)
{
    dock_law_work_t w = ga_work(in, 0.0f, 0.0f);
    dock_ilos_state_t ilos_next = state->ilos;
    dock_ilos_params_t ilos;
    dock_status_t status = DOCK_OK;
    float e = 0.0f;
    ilos.lookahead_m = p->out_lookahead_m;
    ilos.sigma = p->out_sigma;
    ilos.integral_limit_m = p->out_integral_limit_m;
    /* the path along -x (angle pi) through the station: its starboard is -y of {D}, so the
     * cross-track error is -y */
    w.status = dock_ilos_step(&ilos_next, &ilos, -in->y_m, DOCK_PI_F, p->dt_s, &w.heading_ref_rad, &w.flags);
    /* surge u_dock cos(heading error), none while the vehicle still points the other way */
    (void)dock_angle_diff(w.heading_ref_rad, in->heading_rad, &e);
    w.surge_ref_mps = in->dock_speed_mps * ((cosf(e) > 0.0f) ? cosf(e) : 0.0f);
    status = ga_own_output(state, &w, (int32_t)DOCK_MODE_GA_OUTBOUND, next, in, out);
    if (status == DOCK_OK) {
        state->ilos = ilos_next;
    }
    return status;
}

dock_status_t dock_go_around_supervise_(dock_go_around_state_t *state, const dock_go_around_params_t *p,
                                        dock_law_state_t *law, const dock_input_t *in, dock_output_t *out,
                                        ga_next_t *next)
{
    dock_status_t status = DOCK_OK;
    next->phase = state->phase;
    next->attempts = state->attempts;
    next->predicted_g = state->predicted_g;
    next->law_drives = 0u;
    if (state->phase == (int32_t)DOCK_GO_AROUND_STOP) {
        status = ga_stop(state, p, in, next, out);
    } else if (state->phase == (int32_t)DOCK_GO_AROUND_TURN) {
        status = ga_turn(state, p, in, next, out);
    } else if ((state->phase == (int32_t)DOCK_GO_AROUND_OUTBOUND) && (in->x_m > -p->standoff_m)) {
        status = dock_go_around_outbound_(state, p, in, next, out);
    } else if (state->phase == (int32_t)DOCK_GO_AROUND_OUTBOUND) {
        /* the stand-off point: the law takes the next approach */
        (void)dock_law_reset(law); /* the tag was checked against the law's params: cannot fail */
        next->phase = (int32_t)DOCK_GO_AROUND_APPROACH;
        next->attempts = state->attempts + 1u;
        next->law_drives = 1u;
    } else if (state->phase == (int32_t)DOCK_GO_AROUND_APPROACH) {
        if (ga_gate(state, p, in, next, out, &status) == 0u) {
            next->law_drives = 1u;
        }
    } else {
        next->law_drives = 1u; /* COMMITTED */
    }
    return status;
}
