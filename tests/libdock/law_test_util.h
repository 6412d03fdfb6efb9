/**
 * @file law_test_util.h
 * @brief Helpers shared by the Check suites of the guidance laws that drive a law through the
 *        dispatcher (libdock/dock_law.h), so that one piece of test code serves every law.
 *        Header-only, test code only (include <check.h> first).
 */
#ifndef LIBDOCK_TESTS_LAW_TEST_UTIL_H
#define LIBDOCK_TESTS_LAW_TEST_UTIL_H

#include <check.h>
#include <math.h>
#include <stddef.h>

#include "core_test_util.h"
#include "kinematic_vehicle.h"
#include "libdock/dock_law.h"

/** The law's default parameters (guidance step 0.1 s, every law's default) and a fresh state. */
static inline void law_init_default(dock_method_t method, dock_law_state_t *state,
                                    dock_law_params_t *params)
{
    ck_assert_int_eq(dock_law_default_params(method, 0.1f, params), DOCK_OK);
    ck_assert_int_eq(dock_law_init(state, params), DOCK_OK);
}

/** surge_max_mps of the laws that clamp their surge reference (fuzzy, sideslip, sliding path). */
static inline float law_surge_max(const dock_law_params_t *params)
{
    float surge_max = 0.0f;
    switch (params->method) {
    case DOCK_METHOD_FUZZY:
        surge_max = params->u.fuzzy.surge_max_mps;
        break;
    case DOCK_METHOD_SIDESLIP:
        surge_max = params->u.sideslip.surge_max_mps;
        break;
    case DOCK_METHOD_SLIDING_PATH:
        surge_max = params->u.sliding_path.surge_max_mps;
        break;
    default:
        ck_abort_msg("law_surge_max: method %d has no surge_max_mps", (int)params->method);
        break;
    }
    return surge_max;
}

/**
 * Quick closed loop of one law with its defaults (the official one is test_closed_loop.c): the
 * kinematic vehicle of kinematic_vehicle.h with its defaults (first-order heading response,
 * tau 1 s, |r| <= 0.3 rad/s; through-water speed u_w = clamp(surge_ref - u_c^B, 0, 1.54) along the
 * body axis; drifted by the uniform current (cx, cy); Euler at the guidance step 0.1 s), from
 * (-300, y0) m, heading 0, for at most 40000 steps. Every step must return DOCK_OK with a finite
 * output, the heading in [-pi, pi) and 0 <= surge <= the law's surge_max_mps.
 * @return 1 when the reference point crosses the mouth plane x = -0.7 m; then *y_e and (when
 *         psi_e is not NULL) *psi_e are the values there, interpolated linearly between the two
 *         steps that straddle it (the heading by its wrapped difference).
 */
static inline int law_closed_loop(dock_method_t method, double u_dock, double y0, double cx,
                                  double cy, double *y_e, double *psi_e)
{
    dock_law_params_t p;
    dock_law_state_t s;
    kv_params_t vp = kv_default_params(cx, cy);
    kv_state_t v;
    float surge_max;
    int k;
    int crossed = 0;
    law_init_default(method, &s, &p);
    surge_max = law_surge_max(&p);
    vp.dock_speed_mps = u_dock;
    kv_reset(&v, &vp, -300.0, y0, 0.0);
    for (k = 0; (k < 40000) && !crossed; ++k) {
        const dock_input_t in = kv_input(&v, &vp);
        const double x0 = v.x_m, y_prev = v.y_m, psi_prev = v.psi_rad;
        dock_output_t out;
        ck_assert_int_eq(dock_law_step(&s, &p, &in, &out), DOCK_OK);
        ck_assert(isfinite(out.heading_ref_rad) && isfinite(out.surge_ref_mps));
        ck_assert(out.surge_ref_mps >= 0.0f && out.surge_ref_mps <= surge_max);
        ck_assert(out.heading_ref_rad >= -3.1415927f && out.heading_ref_rad < 3.1415927f);
        kv_step(&v, &vp, (double)out.heading_ref_rad, (double)out.surge_ref_mps, 0.1);
        if ((x0 < -0.7) && (v.x_m >= -0.7)) {
            const double f = (-0.7 - x0) / (v.x_m - x0);
            *y_e = y_prev + f * (v.y_m - y_prev);
            if (psi_e != NULL) {
                *psi_e = psi_prev + f * kv_wrap(v.psi_rad - psi_prev);
            }
            crossed = 1;
        }
    }
    return crossed;
}

/**
 * The extreme-input sequence (core_test_util.h: core_extreme_input, all CORE_N_EXTREME_INPUTS
 * cases) stepped in order through one state of the law with its defaults, so that the phases
 * change in between: every step DOCK_OK, the output finite, the heading in [-pi, pi) and
 * 0 <= surge <= the law's surge_max_mps.
 */
static inline void law_check_extreme_inputs(dock_method_t method)
{
    dock_law_params_t p;
    dock_law_state_t s;
    float surge_max;
    int n;
    law_init_default(method, &s, &p);
    surge_max = law_surge_max(&p);
    for (n = 0; n < CORE_N_EXTREME_INPUTS; ++n) {
        const dock_input_t in = core_extreme_input(n);
        dock_output_t out;
        ck_assert_int_eq(dock_law_step(&s, &p, &in, &out), DOCK_OK);
        core_check_extreme_output(&out, surge_max, n);
    }
}

#endif /* LIBDOCK_TESTS_LAW_TEST_UTIL_H */
