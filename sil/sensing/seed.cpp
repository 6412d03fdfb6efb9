// Run identity -> seed (see seed.hpp for the documented chain).
#include "sil/sensing/seed.hpp"

#include "sil/sensing/rng.hpp"

namespace sil {

namespace {
inline std::uint64_t field(int v) noexcept { return static_cast<std::uint64_t>(static_cast<std::int64_t>(v)); }
}  // namespace

std::uint64_t derive_seed(int level, int method_id, int current_index, int trial) noexcept {
    std::uint64_t h = kSeedDomain;
    h = mix64(h ^ field(level));
    h = mix64(h ^ field(method_id));
    h = mix64(h ^ field(current_index));
    h = mix64(h ^ field(trial));
    return h;
}

}  // namespace sil
