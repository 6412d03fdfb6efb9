// Deterministic random numbers for the SIL bench: the same seed gives the same bits on every
// compiler and platform with IEEE-754 doubles (no std:: distributions, no libm in the draws).
//
// Algorithm (documented so that it can be re-implemented; tests/sil/rng_reference.py does so):
//  - mix64(z): the SplitMix64 step (Steele, Lea, Flood 2014; public-domain reference by Vigna):
//        z += 0x9E3779B97F4A7C15; z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9;
//        z = (z ^ (z >> 27)) * 0x94D049BB133111EB; return z ^ (z >> 31);
//  - Rng(seed, stream_id): x = mix64(seed ^ mix64(stream_id)); the four words of the
//    xoshiro256** state (Blackman, Vigna 2018) are mix64(x), mix64(x + G), mix64(x + 2G),
//    mix64(x + 3G) with G = 0x9E3779B97F4A7C15 (i.e. four outputs of a SplitMix64 generator whose
//    state starts at x).
//  - next_u64(): xoshiro256**.  uniform(): (next_u64() >> 11) * 2^-53, in [0, 1).
//  - normal(): Marsaglia's polar method, with a natural logarithm written out in plain IEEE
//    arithmetic (frexp + atanh series, sil::det_log), so that no libm result enters the draw.
//    The second value of each pair is cached.
#pragma once

#include <cstdint>

namespace sil {

/// SplitMix64 step as a pure function (see the header comment).
std::uint64_t mix64(std::uint64_t z) noexcept;

/// Natural logarithm from + - * / and frexp only (deterministic on IEEE-754 doubles). For x > 0
/// finite; returns -inf for 0 and NaN for x < 0 or NaN. Relative error below 1e-15.
double det_log(double x) noexcept;

/// xoshiro256** generator with one independent stream per (seed, stream_id).
class Rng {
  public:
    /// Seeds the generator; equal (seed, stream_id) pairs give equal sequences.
    Rng(std::uint64_t seed, std::uint64_t stream_id) noexcept;

    /// Re-seeds (same as constructing anew; drops the cached normal).
    void reseed(std::uint64_t seed, std::uint64_t stream_id) noexcept;

    /// Sets the raw xoshiro256** state (known-answer tests). An all-zero state is replaced by
    /// the one reseed() would never produce (s[0] = 0x9E3779B97F4A7C15) to keep the generator alive.
    void set_state(const std::uint64_t state[4]) noexcept;

    /// Next raw 64-bit output.
    std::uint64_t next_u64() noexcept;

    /// Uniform in [0, 1) with 53 random bits.
    double uniform() noexcept;

    /// Uniform in [lo, hi). Requires lo <= hi (not checked in the hot path).
    double uniform(double lo, double hi) noexcept;

    /// Standard normal N(0, 1) (Marsaglia polar method).
    double normal() noexcept;

    /// Normal N(mean, sigma^2). sigma >= 0.
    double normal(double mean, double sigma) noexcept;

    /// True with probability p (p <= 0: never, p >= 1: always). Always consumes one draw.
    bool bernoulli(double p) noexcept;

  private:
    std::uint64_t s_[4];
    double cached_normal_ = 0.0;
    bool has_cached_normal_ = false;
};

}  // namespace sil
