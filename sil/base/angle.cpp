// Angle helpers of the SIL bench: see sil/base/angle.hpp.
#include "sil/base/angle.hpp"

#include <cmath>

namespace sil {

double wrap_pi(double angle_rad) noexcept {
    if (!std::isfinite(angle_rad)) {
        return angle_rad;
    }
    double a = std::fmod(angle_rad + kPi, 2.0 * kPi);
    if (a < 0.0) {
        a += 2.0 * kPi;
    }
    a -= kPi;
    if (a >= kPi) {  // rounding at the upper edge
        a -= 2.0 * kPi;
    }
    return a;
}

}  // namespace sil
