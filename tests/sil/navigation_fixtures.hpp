// Shared fixtures of the navigation's Check suites (test_navigation_filter.cpp,
// test_navigation_fixes.cpp, test_navigation_interface.cpp): the loop step, pi, and the kinematic
// truth of a straight approach in a cross current that the sensor models turn into messages.
#pragma once

#include <cmath>

#include "sil/sensing/sensors.hpp"

namespace nav_test {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDt = 0.01;

// Kinematic truth: constant velocity over ground (1, 0) m/s in {D} from (-300, y0), current
// (cx, cy); heading psi(t) = psi0 + 0.05 sin(0.2 t), psi0 = atan2(-cy, 1 - cx) (nose into the
// current so that the velocity through the water is roughly along the body axis).
struct Kinematic {
    double cx, cy, y0;
    double depth_at_t[2] = {-1.0, -1.0};  // optional interval [t0, t1] at depth 0.8 m (no bottom lock)
    sil::SensorTruth at(double t) const {
        sil::SensorTruth s;
        s.time_s = t;
        s.pos_m[0] = -300.0 + t;
        s.pos_m[1] = y0;
        s.pos_m[2] = (t >= depth_at_t[0] && t <= depth_at_t[1]) ? 0.8 : 0.0;
        const double psi0 = std::atan2(-cy, 1.0 - cx);
        const double psi = psi0 + 0.05 * std::sin(0.2 * t);
        s.rpy_rad[2] = psi;
        const double c = std::cos(psi), sn = std::sin(psi);
        // body = R^T * vector in {D}
        s.nu_ground[0] = c * 1.0 + sn * 0.0;
        s.nu_ground[1] = -sn * 1.0 + c * 0.0;
        s.nu_water[0] = c * (1.0 - cx) + sn * (0.0 - cy);
        s.nu_water[1] = -sn * (1.0 - cx) + c * (0.0 - cy);
        s.nu_ground[5] = s.nu_water[5] = 0.01 * std::cos(0.2 * t);
        return s;
    }
};

}  // namespace nav_test
