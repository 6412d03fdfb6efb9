// Simulated time as LCM messages carry it: microseconds since the start of the run.
#pragma once

#include <cmath>
#include <cstdint>

namespace sil {

/// A time in seconds as the nearest whole microsecond (the `utime` of every message).
inline std::int64_t to_utime(double t_s) noexcept { return static_cast<std::int64_t>(std::llround(t_s * 1e6)); }

}  // namespace sil
