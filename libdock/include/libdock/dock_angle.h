/**
 * @file dock_angle.h
 * @brief Angle helpers: wrapping to [-pi, pi) and the signed difference of two headings.
 */
#ifndef LIBDOCK_DOCK_ANGLE_H
#define LIBDOCK_DOCK_ANGLE_H

#include "libdock/dock_types.h"

#ifdef __cplusplus
extern "C" {
#endif

#define DOCK_PI_F 3.14159265358979323846f

/**
 * Wraps an angle to [-pi, pi).
 * @param angle_rad   any finite angle [rad]
 * @param wrapped_rad out: the equivalent angle in [-pi, pi) [rad]
 * @return DOCK_OK; DOCK_E_NULL; DOCK_E_INPUT_NONFINITE (out set to 0).
 */
dock_status_t dock_angle_wrap(float angle_rad, float *wrapped_rad);

/**
 * Signed smallest difference a - b, wrapped to [-pi, pi).
 * @return DOCK_OK; DOCK_E_NULL; DOCK_E_INPUT_NONFINITE (out set to 0).
 */
dock_status_t dock_angle_diff(float a_rad, float b_rad, float *diff_rad);

#ifdef __cplusplus
}
#endif

#endif /* LIBDOCK_DOCK_ANGLE_H */
