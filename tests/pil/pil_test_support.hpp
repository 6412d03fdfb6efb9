// Shared by the PIL test suites: a deterministic input sequence, its dock_input_t, every row of a
// law's parameter table as (index, value) pairs, and float bit comparison.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

#include "libdock/dock_law.h"
#include "libdock/dock_params.h"
#include "sil/pil/pil_protocol.hpp"

namespace pil_test
{

// Step k of an approach from (-60, 8) with a turn, a cross current and the vehicle's own speed:
// x rises 0.2 m per step and crosses 0 at k = 300, so 400 steps cover every phase of every law.
inline sil::pil::StepInput input_at(int k)
{
    const double t = 0.1 * k;
    sil::pil::StepInput in;
    in.x_m = static_cast<float>(-60.0 + 0.2 * k);
    in.y_m = static_cast<float>(8.0 * std::exp(-0.004 * k) * std::cos(0.02 * k));
    in.heading_rad = static_cast<float>(-0.3 * std::sin(0.05 * t) + 0.002 * k);
    in.vel_x_mps = static_cast<float>(0.95 + 0.05 * std::cos(0.1 * t));
    in.vel_y_mps = static_cast<float>(0.1 * std::sin(0.07 * k));
    in.yaw_rate_radps = static_cast<float>(0.01 * std::cos(0.05 * k));
    in.current_x_mps = 0.1f;
    in.current_y_mps = 0.3f;
    in.dock_speed_mps = 1.0f;
    return in;
}

inline dock_input_t dock_input_of(const sil::pil::StepInput& s)
{
    dock_input_t in{};
    in.x_m = s.x_m;
    in.y_m = s.y_m;
    in.heading_rad = s.heading_rad;
    in.vel_x_mps = s.vel_x_mps;
    in.vel_y_mps = s.vel_y_mps;
    in.yaw_rate_radps = s.yaw_rate_radps;
    in.current_x_mps = s.current_x_mps;
    in.current_y_mps = s.current_y_mps;
    in.dock_speed_mps = s.dock_speed_mps;
    return in;
}

// Every row of the params' table, in table order; empty when libdock refuses.
inline std::vector<sil::pil::ParamValue> all_rows(const dock_law_params_t& p)
{
    const dock_param_desc_t* table = nullptr;
    std::uint32_t count = 0;
    std::vector<sil::pil::ParamValue> rows;
    if (dock_law_param_table(p.method, &table, &count) == DOCK_OK) {
        for (std::uint32_t i = 0; i < count; ++i) {
            float v = 0.0f;
            if (dock_law_param_get(&p, i, &v) != DOCK_OK) {
                return {};
            }
            rows.push_back({static_cast<std::uint16_t>(i), v});
        }
    }
    return rows;
}

inline bool same_bits(float a, float b)
{
    return std::memcmp(&a, &b, sizeof a) == 0;
}

// Distance in units in the last place between two finite floats of any sign.
inline std::int64_t ulp_distance(float a, float b)
{
    std::int32_t ia = 0;
    std::int32_t ib = 0;
    std::memcpy(&ia, &a, sizeof ia);
    std::memcpy(&ib, &b, sizeof ib);
    const std::int64_t la = (ia < 0) ? static_cast<std::int64_t>(INT32_MIN) - ia : ia;
    const std::int64_t lb = (ib < 0) ? static_cast<std::int64_t>(INT32_MIN) - ib : ib;
    return (la > lb) ? la - lb : lb - la;
}

} // namespace pil_test
