// The plant's state as the LCM messages of the contract (PLANT_TRUTH, THRUSTERS).
#pragma once

#include <cstdint>

#include <dock/plant_truth_t.hpp>
#include <dock/thrusters_t.hpp>

#include "sil/plant/plant.hpp"

namespace sil {

/// PLANT_TRUTH of a plant state.
dock::plant_truth_t truth_message(std::int64_t utime, const PlantTruth& truth);

/// THRUSTERS of a plant state.
dock::thrusters_t thrusters_message(std::int64_t utime, const PlantTruth& truth);

}  // namespace sil
