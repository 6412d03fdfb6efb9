// Angle helpers shared by the SIL bench (plant, sensors, navigation, control, loop).
#pragma once

namespace sil {

constexpr double kPi = 3.14159265358979323846;

/// Wraps an angle to [-pi, pi); a non-finite angle is returned unchanged.
double wrap_pi(double angle_rad) noexcept;

}  // namespace sil
