// Deterministic RNG (see rng.hpp for the algorithm). Compiled with -ffp-contract=off
// (sil/sensing_sources.cmake) so that no fused multiply-add changes a bit of det_log or normal().
#include "sil/sensing/rng.hpp"

#include <cmath>
#include <limits>

namespace sil {

namespace {

constexpr std::uint64_t kGolden = 0x9E3779B97F4A7C15ULL;

inline std::uint64_t rotl(std::uint64_t x, int k) noexcept { return (x << k) | (x >> (64 - k)); }

// ln 2 split in a high part with trailing zero bits and a low correction (the fdlibm constants).
constexpr double kLn2Hi = 6.93147180369123816490e-01;
constexpr double kLn2Lo = 1.90821492927058770002e-10;
constexpr double kSqrtHalf = 0.70710678118654752440;

}  // namespace

std::uint64_t mix64(std::uint64_t z) noexcept {
    z += kGolden;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
}

double det_log(double x) noexcept {
    if (std::isnan(x) || x < 0.0) {
        return std::numeric_limits<double>::quiet_NaN();
    }
    if (x == 0.0) {
        return -std::numeric_limits<double>::infinity();
    }
    if (std::isinf(x)) {
        return x;
    }
    int e = 0;
    double m = std::frexp(x, &e);  // x = m * 2^e, m in [0.5, 1): exact
    if (m < kSqrtHalf) {
        m *= 2.0;  // exact
        e -= 1;
    }
    // m in [sqrt(1/2), sqrt(2)): ln m = 2 atanh(f) = 2 (f + f^3/3 + f^5/5 + ...), |f| <= 0.1716.
    const double f = (m - 1.0) / (m + 1.0);
    const double f2 = f * f;
    double s = 1.0 / 23.0;
    for (int k = 21; k >= 1; k -= 2) {
        s = s * f2 + 1.0 / static_cast<double>(k);
    }
    const double ln_m = 2.0 * f * s;
    const double de = static_cast<double>(e);
    return de * kLn2Hi + (ln_m + de * kLn2Lo);
}

Rng::Rng(std::uint64_t seed, std::uint64_t stream_id) noexcept : s_{0, 0, 0, 0} { reseed(seed, stream_id); }

void Rng::reseed(std::uint64_t seed, std::uint64_t stream_id) noexcept {
    const std::uint64_t x = mix64(seed ^ mix64(stream_id));
    for (int i = 0; i < 4; ++i) {
        s_[i] = mix64(x + static_cast<std::uint64_t>(i) * kGolden);
    }
    // xoshiro256** must not start from the all-zero state; SplitMix64 outputs make that
    // practically impossible, but guard it anyway.
    if ((s_[0] | s_[1] | s_[2] | s_[3]) == 0U) {
        s_[0] = kGolden;
    }
    cached_normal_ = 0.0;
    has_cached_normal_ = false;
}

void Rng::set_state(const std::uint64_t state[4]) noexcept {
    for (int i = 0; i < 4; ++i) {
        s_[i] = state[i];
    }
    if ((s_[0] | s_[1] | s_[2] | s_[3]) == 0U) {
        s_[0] = kGolden;
    }
    has_cached_normal_ = false;
}

std::uint64_t Rng::next_u64() noexcept {
    const std::uint64_t result = rotl(s_[1] * 5U, 7) * 9U;
    const std::uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return result;
}

double Rng::uniform() noexcept { return static_cast<double>(next_u64() >> 11) * 0x1.0p-53; }

double Rng::uniform(double lo, double hi) noexcept { return lo + (hi - lo) * uniform(); }

double Rng::normal() noexcept {
    if (has_cached_normal_) {
        has_cached_normal_ = false;
        return cached_normal_;
    }
    double u = 0.0;
    double v = 0.0;
    double s = 0.0;
    do {
        u = 2.0 * uniform() - 1.0;
        v = 2.0 * uniform() - 1.0;
        s = u * u + v * v;
    } while (s >= 1.0 || s == 0.0);
    const double mul = std::sqrt(-2.0 * det_log(s) / s);  // sqrt is correctly rounded (IEEE-754)
    cached_normal_ = v * mul;
    has_cached_normal_ = true;
    return u * mul;
}

double Rng::normal(double mean, double sigma) noexcept { return mean + sigma * normal(); }

bool Rng::bernoulli(double p) noexcept { return uniform() < p; }

}  // namespace sil
