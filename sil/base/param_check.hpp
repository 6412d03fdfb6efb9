// The one parameter check of the SIL bench: every parameter struct's validate() (vehicle,
// thrusters, station, sensors, navigation, low-level control) refuses a bad value with
// std::invalid_argument("<owner>: <what is wrong>").
#pragma once

#include <cmath>
#include <string>

namespace sil {

/// True for a finite value > 0.
inline bool finite_positive(double v) noexcept { return std::isfinite(v) && v > 0.0; }
/// True for a finite value >= 0.
inline bool finite_nonnegative(double v) noexcept { return std::isfinite(v) && v >= 0.0; }

/// The checks of one parameter struct; `owner` starts each message ("sensor parameters",
/// "StationParams", ...). Use: `const ParamCheck require{"StationParams"};
/// require(p.radius_m > 0.0, "radius_m must be > 0"); require.positive(p.rate_hz, "rate_hz");`
class ParamCheck {
  public:
    explicit constexpr ParamCheck(const char* owner) noexcept : owner_(owner) {}

    /// Throws std::invalid_argument("<owner>: <what>") when !ok.
    void operator()(bool ok, const std::string& what) const;
    /// `name` must be finite and >= 0.
    void nonnegative(double v, const char* name) const;
    /// `name` must be finite and > 0.
    void positive(double v, const char* name) const;
    /// `name` must be a probability in [0, 1].
    void probability(double v, const char* name) const;

  private:
    const char* owner_;
};

}  // namespace sil
