// Run identity -> seed, and the stream ids each random consumer uses (docs/sensing.md).
//
// derive_seed(level, method_id, current_index, trial) chains mix64 (rng.hpp) over the fields:
//     h = 0x6C6962646F636B31            ("libdock1" in ASCII, a domain constant)
//     h = mix64(h ^ (uint64)(int64)level)
//     h = mix64(h ^ (uint64)(int64)method_id)
//     h = mix64(h ^ (uint64)(int64)current_index)   (-1, off the grid, becomes 2^64 - 1)
//     h = mix64(h ^ (uint64)(int64)trial)
// so any single run can be re-run alone from its identity. Every random consumer then draws from
// sil::Rng(derive_seed(...), <its stream id>).
#pragma once

#include <cstdint>

namespace sil {

/// Stream ids: one per random consumer of a run. Add new ones here, never reuse a number.
namespace stream {
constexpr std::uint64_t usbl = 1;                 ///< USBL noise, dropouts, outliers
constexpr std::uint64_t dvl = 2;                  ///< DVL bottom/water-track and altitude noise
constexpr std::uint64_t ahrs_depth = 3;           ///< heading, yaw-rate and depth noise
constexpr std::uint64_t heading_bias = 4;         ///< the run's AHRS heading bias (one draw per run)
constexpr std::uint64_t sound_speed = 5;          ///< the run's error of the USBL's sound speed (one draw per run)
constexpr std::uint64_t start_perturbation = 16;  ///< the trial's perturbation of the start state
constexpr std::uint64_t nav_prior = 17;           ///< a drawn navigation prior (e.g. GPS fix at the surface)
}  // namespace stream

/// Domain constant that starts the chain ("libdock1").
constexpr std::uint64_t kSeedDomain = 0x6C6962646F636B31ULL;

/// The run seed of (level, method, current index, trial). Pure function, any int values.
std::uint64_t derive_seed(int level, int method_id, int current_index, int trial) noexcept;

}  // namespace sil
