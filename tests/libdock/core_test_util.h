/**
 * @file core_test_util.h
 * @brief Helpers shared by the Check suites of libdock's shared modules and the pure-pursuit,
 *        PGCC, cross-track and touchdown laws (owner: L1). Header-only, test code only.
 */
#ifndef LIBDOCK_TESTS_CORE_TEST_UTIL_H
#define LIBDOCK_TESTS_CORE_TEST_UTIL_H

#include <math.h>
#include <stddef.h>
#include <string.h>

#include "libdock/dock_types.h"

/** One float field of dock_input_t, by name and offset (for the bad-input tables). */
typedef struct {
    const char *name;
    size_t offset;
    float out_of_range; /**< a finite value that dock_input_check rejects, or NAN if none */
} core_input_field_t;

/* Heading has no range (any finite value is wrapped), hence NAN there. */
static const core_input_field_t CORE_INPUT_FIELDS[] = {
    {"x_m", offsetof(dock_input_t, x_m), 2.0e5f},
    {"y_m", offsetof(dock_input_t, y_m), -2.0e5f},
    {"heading_rad", offsetof(dock_input_t, heading_rad), NAN},
    {"vel_x_mps", offsetof(dock_input_t, vel_x_mps), 60.0f},
    {"vel_y_mps", offsetof(dock_input_t, vel_y_mps), -60.0f},
    {"yaw_rate_radps", offsetof(dock_input_t, yaw_rate_radps), 20.0f},
    {"current_x_mps", offsetof(dock_input_t, current_x_mps), 51.0f},
    {"current_y_mps", offsetof(dock_input_t, current_y_mps), -51.0f},
    {"dock_speed_mps", offsetof(dock_input_t, dock_speed_mps), 0.0f},
};
#define CORE_N_INPUT_FIELDS ((int)(sizeof(CORE_INPUT_FIELDS) / sizeof(CORE_INPUT_FIELDS[0])))

static inline float *core_input_field(dock_input_t *in, int i)
{
    return (float *)(void *)((char *)in + CORE_INPUT_FIELDS[i].offset);
}

/** A valid input: position (x, y), heading psi, a current, docking speed u. */
static inline dock_input_t core_input(float x, float y, float psi, float cx, float cy, float u)
{
    dock_input_t in;
    memset(&in, 0, sizeof in);
    in.x_m = x;
    in.y_m = y;
    in.heading_rad = psi;
    in.vel_x_mps = u * cosf(psi) + cx;
    in.vel_y_mps = u * sinf(psi) + cy;
    in.yaw_rate_radps = 0.01f;
    in.current_x_mps = cx;
    in.current_y_mps = cy;
    in.dock_speed_mps = u;
    return in;
}

/** 1 when every float of the output is finite and the heading is in [-pi, pi). */
static inline int core_output_ok(const dock_output_t *out)
{
    return isfinite(out->heading_ref_rad) && isfinite(out->surge_ref_mps) &&
           (out->heading_ref_rad >= -3.14159274f) && (out->heading_ref_rad < 3.14159274f);
}

/** Bitwise equality of two outputs' fields. */
static inline int core_output_same(const dock_output_t *a, const dock_output_t *b)
{
    return (memcmp(&a->heading_ref_rad, &b->heading_ref_rad, sizeof(float)) == 0) &&
           (memcmp(&a->surge_ref_mps, &b->surge_ref_mps, sizeof(float)) == 0) &&
           (a->mode == b->mode) && (a->flags == b->flags);
}

static inline int core_float_same(float a, float b)
{
    return memcmp(&a, &b, sizeof(float)) == 0;
}

#endif /* LIBDOCK_TESTS_CORE_TEST_UTIL_H */
