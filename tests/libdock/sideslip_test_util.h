/**
 * @file sideslip_test_util.h
 * @brief Helpers shared by the Check suites of the sideslip law (test_sideslip.c,
 *        test_sideslip_final.c): the input at a point, the law with its defaults or with our options,
 *        stepping to the next mode change, and a state brought to the slide-out. Header-only, test
 *        code only (include <check.h> first).
 */
#ifndef LIBDOCK_TESTS_SIDESLIP_TEST_UTIL_H
#define LIBDOCK_TESTS_SIDESLIP_TEST_UTIL_H

#include <check.h>
#include <stdint.h>

#include "libdock/dock_common.h"
#include "libdock/sideslip.h"

static inline dock_input_t mk(float x, float y)
{
    dock_input_t in;
    in.x_m = x;
    in.y_m = y;
    in.heading_rad = 0.0f;
    in.vel_x_mps = 1.0f;
    in.vel_y_mps = 0.0f;
    in.yaw_rate_radps = 0.0f;
    in.current_x_mps = 0.0f;
    in.current_y_mps = 0.0f;
    in.dock_speed_mps = 1.0f;
    return in;
}

static inline void init_default(dock_sideslip_state_t *s, dock_sideslip_params_t *p)
{
    ck_assert_int_eq(dock_sideslip_default_params(p), DOCK_OK);
    ck_assert_int_eq(dock_sideslip_init(s, p), DOCK_OK);
}

/* The law with our options (sideslip.h): the planned offset and the endpoints blend. */
static inline void init_options(dock_sideslip_state_t *s, dock_sideslip_params_t *p)
{
    ck_assert_int_eq(dock_sideslip_default_params(p), DOCK_OK);
    p->offset_mode = DOCK_SIDESLIP_OFFSET_PLANNED;
    p->final_blend = DOCK_SIDESLIP_BLEND_ENDPOINTS;
    ck_assert_int_eq(dock_sideslip_init(s, p), DOCK_OK);
}

/* Steps with the same input until the mode changes; returns the number of steps taken (the
 * changing step included), or -1 after max_steps. */
static inline int steps_until_mode_change(dock_sideslip_state_t *s, const dock_sideslip_params_t *p,
                                          const dock_input_t *in, int max_steps, dock_output_t *out)
{
    int k;
    int32_t m0 = s->core.mode;
    for (k = 1; k <= max_steps; ++k) {
        ck_assert_int_eq(dock_sideslip_step(s, p, in, out), DOCK_OK);
        if ((k > 1 || m0 != DOCK_MODE_UNINIT) && (out->flags & DOCK_FLAG_MODE_CHANGED) != 0u) {
            return k;
        }
        m0 = s->core.mode;
    }
    return -1;
}

/* Brings a state to the slide-out with v_c = 0.3 (y_off = -4.8) and beta_1 = 0. */
static inline void to_slide_out(dock_sideslip_state_t *s, dock_sideslip_params_t *p)
{
    dock_input_t in = mk(-250.0f, 0.0f);
    dock_output_t out;
    init_options(s, p);
    in.current_y_mps = 0.3f;
    ck_assert_int_gt(steps_until_mode_change(s, p, &in, 200, &out), 0);
    ck_assert_int_eq(s->core.mode, DOCK_MODE_SS_SLIDE_OUT);
    ck_assert_float_eq(s->beta_hold_rad, 0.0f);
}

#endif /* LIBDOCK_TESTS_SIDESLIP_TEST_UTIL_H */
