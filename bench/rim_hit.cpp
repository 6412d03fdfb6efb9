// bench_rim_hit: what a rim hit does to the hull (docs/plant.md, "Added mass in contacts").
//
// The plant alone (sil::Plant, default vehicle and station, no current). The hull runs at a steady
// 0.5 m/s (thrust setpoint found in open water first) on a heading of +20 deg from the station
// axis, depth held, its axis line aimed to cross the mouth plane (x = -0.70 m) at y_aim; it meets
// the rim or the cone near the mouth. Printed per aim: the speed and heading just before the first
// contact, the least speed and the largest heading change within 3 s after it, the heading change
// and speed 3 s after it, the peak yaw rate, the contact steps, and whether the nose ended inside
// the mouth radius past the mouth plane. Deterministic: the same binary prints the same table.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include "sil/plant/plant.hpp"

namespace
{

constexpr double kDt = 0.01;
constexpr double kPi = 3.14159265358979323846;

double speed(const sil::PlantTruth& t)
{
    return std::sqrt(t.nu_ground[0] * t.nu_ground[0] + t.nu_ground[1] * t.nu_ground[1] +
                     t.nu_ground[2] * t.nu_ground[2]);
}

// Heave setpoint holding z = 0 (net buoyancy 5.5 N feed-forward + PD), as in tests/sil/plant_fixtures.hpp.
double depth_hold(const sil::PlantTruth& t)
{
    const double s = 0.2343 - 2.0 * t.pos_m[2] - 2.0 * t.nu_ground[2];
    return s > 1.0 ? 1.0 : (s < -1.0 ? -1.0 : s);
}

double wrap(double a)
{
    while (a > kPi) {
        a -= 2.0 * kPi;
    }
    while (a < -kPi) {
        a += 2.0 * kPi;
    }
    return a;
}

// Surge setpoint (both thrusters) that settles at u in open water, by bisection on 60 s runs.
double setpoint_for(double u)
{
    double lo = 0.0, hi = 1.0;
    for (int it = 0; it < 30; ++it) {
        const double s = 0.5 * (lo + hi);
        sil::Plant p;
        p.reset(-200.0, 0.0, 0.0, 0.0, 0.0);
        for (int i = 0; i < 6000; ++i) {
            p.step(kDt, {s, s, depth_hold(p.truth())});
        }
        (speed(p.truth()) < u ? lo : hi) = s;
    }
    return 0.5 * (lo + hi);
}

} // namespace

int main()
{
    const double u = 0.5;
    const double psi = 20.0 * kPi / 180.0;
    const double s = setpoint_for(u);
    std::printf(
        "bench_rim_hit: hull at %.2f m/s (setpoint %.4f), heading %+.0f deg, aimed at the mouth plane at y_aim\n", u, s,
        psi * 180.0 / kPi);
    std::printf("  y_aim  speed_in  min_speed  speed_3s  loss_3s  max|dpsi|  dpsi_3s  peak|r|   contact  nose in\n");
    std::printf("    [m]     [m/s]      [m/s]     [m/s]      [%%]      [deg]    [deg]  [deg/s]   [steps]\n");
    for (const double y_aim : {0.25, 0.35, 0.45, 0.55}) {
        sil::Plant p;
        // Start with the nose 1.5 m before the mouth plane along the line, at speed u.
        const double nose_to_cg = 0.8;
        const double back = 1.5 + nose_to_cg;
        sil::PlantInitialState st;
        st.pos_m = {-0.70 - back * std::cos(psi), y_aim - back * std::sin(psi), 0.0};
        st.rpy_rad = {0.0, 0.0, psi};
        st.nu_ground = {u, 0.0, 0.0, 0.0, 0.0, 0.0};
        p.reset(st); // rotors start at rest and spin up (0.2 s lag) during the 3 s approach
        double t_contact = -1.0, speed_in = 0.0, psi_in = 0.0;
        double min_speed = 1e9, max_dpsi = 0.0, peak_r = 0.0, speed_3 = 0.0, dpsi_3 = 0.0;
        int contacts = 0;
        for (int i = 0; i < 1200; ++i) {
            const sil::PlantTruth before = p.truth();
            p.step(kDt, {s, s, depth_hold(p.truth())});
            const sil::PlantTruth& t = p.truth();
            if (t.contact_count > 0) {
                ++contacts;
                if (t_contact < 0.0) {
                    t_contact = t.time_s;
                    speed_in = speed(before);
                    psi_in = before.rpy_rad[2];
                }
            }
            if (t_contact >= 0.0 && t.time_s <= t_contact + 3.0 + 1e-9) {
                const double dpsi = wrap(t.rpy_rad[2] - psi_in);
                min_speed = std::min(min_speed, speed(t));
                max_dpsi = std::max(max_dpsi, std::fabs(dpsi));
                peak_r = std::max(peak_r, std::fabs(t.nu_ground[5]));
                speed_3 = speed(t);
                dpsi_3 = dpsi;
            }
        }
        const sil::PlantTruth& e = p.truth();
        const bool inside = e.nose_m[0] > -0.70 && std::hypot(e.nose_m[1], e.nose_m[2]) < 0.50;
        if (t_contact < 0.0) {
            std::printf("  %5.2f  no contact\n", y_aim);
            continue;
        }
        std::printf("  %5.2f  %8.3f  %9.3f  %8.3f  %7.1f  %9.2f  %7.2f  %7.2f  %8d  %s\n", y_aim, speed_in, min_speed,
                    speed_3, 100.0 * (1.0 - speed_3 / speed_in), max_dpsi * 180.0 / kPi, dpsi_3 * 180.0 / kPi,
                    peak_r * 180.0 / kPi, contacts, inside ? "yes" : "no");
    }
    return 0;
}
