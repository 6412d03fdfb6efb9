// The plant's state as LCM messages: see sil/run/plant_messages.hpp.
#include "sil/run/plant_messages.hpp"

namespace sil {

dock::plant_truth_t truth_message(std::int64_t utime, const PlantTruth& t) {
    dock::plant_truth_t m{};
    m.utime = utime;
    for (int i = 0; i < 3; ++i) {
        m.pos_m[i] = t.pos_m[i];
        m.rpy_rad[i] = t.rpy_rad[i];
        m.nose_m[i] = t.nose_m[i];
        m.current_mps[i] = t.current_mps[i];
    }
    for (int i = 0; i < 6; ++i) {
        m.nu_ground[i] = t.nu_ground[i];
        m.nu_water[i] = t.nu_water[i];
    }
    m.contact_count = t.contact_count;
    m.contact_force_n = t.contact_force_n;
    return m;
}

dock::thrusters_t thrusters_message(std::int64_t utime, const PlantTruth& t) {
    dock::thrusters_t m{};
    m.utime = utime;
    for (int i = 0; i < 3; ++i) {
        m.setpoint[i] = t.setpoint[i];
        m.rotor_rps[i] = t.rotor_rps[i];
        m.thrust_n[i] = t.thrust_n[i];
    }
    m.surge_force_n = t.surge_force_n;
    m.yaw_moment_nm = t.yaw_moment_nm;
    m.heave_force_n = t.heave_force_n;
    return m;
}

}  // namespace sil
