// Shared fixtures of the plant's Check suites (test_plant_dynamics.cpp, test_plant_contacts.cpp,
// test_plant_step.cpp): the step, the hull's radius, the depth-holding heave setpoint, the funnel
// wall written out independently of sil::station_profile and the hull's clearance to it, and the
// speed over ground. Golden values are derived by hand in the comments from docs/parameters.md.
#pragma once

#include <cmath>

#include "sil/plant/plant.hpp"

namespace plant_test {

constexpr double kDt = 0.01;
constexpr double kPi = 3.14159265358979323846;
constexpr double kHullR = 0.115;
constexpr double kHalfSegment = 0.8 - kHullR;  // capsule axis segment half-length [m]

// Heave setpoint holding z = 0: feed-forward for the 5.5 N of net buoyancy
// (n = sqrt(5.5 / (rho D^4 kT)) = sqrt(5.5 / (0.041984 * 0.537)) = 15.62 rev/s -> 15.62 / 66.67
// = 0.2343), plus a PD term on depth (z down: above the target -> more downward thrust).
inline double depth_hold(const sil::PlantTruth& t) {
    const double s = 0.2343 - 2.0 * t.pos_m[2] - 2.0 * t.nu_ground[2];
    return s > 1.0 ? 1.0 : (s < -1.0 ? -1.0 : s);
}

// The funnel wall's cross-section in the (x, r) half-plane for the default station, written out
// from the stated geometry (mouth r 0.50 at x -0.70, throat r 0.16 at 0, tube to 1.60, end plate,
// wall 0.03 m): independent of sil::station_profile.
const double kWall[][2] = {{-0.70, 0.50}, {0.0, 0.16},  {1.60, 0.16}, {1.60, 0.0},
                           {1.63, 0.0},   {1.63, 0.19}, {0.0, 0.19},  {-0.70, 0.53}};
constexpr int kWallN = 8;

// Signed distance from (x, r) to the wall cross-section: negative inside the solid.
inline double wall_distance(double x, double r) {
    double dmin = 1e300;
    bool inside = false;
    for (int i = 0; i < kWallN; ++i) {
        const double* a = kWall[i];
        const double* b = kWall[(i + 1) % kWallN];
        const double ex = b[0] - a[0], er = b[1] - a[1];
        double t = ((x - a[0]) * ex + (r - a[1]) * er) / (ex * ex + er * er);
        t = t < 0.0 ? 0.0 : (t > 1.0 ? 1.0 : t);
        const double dx = x - (a[0] + t * ex), dr = r - (a[1] + t * er);
        dmin = std::fmin(dmin, std::sqrt(dx * dx + dr * dr));
        if ((a[1] > r) != (b[1] > r)) {
            const double xc = a[0] + (r - a[1]) / (b[1] - a[1]) * ex;
            if (x < xc) {
                inside = !inside;
            }
        }
    }
    return inside ? -dmin : dmin;
}

// Smallest distance of the hull's axis segment (17 samples) to the wall minus the hull radius:
// below zero means the hull overlaps the wall by that much.
inline double hull_clearance(const sil::PlantTruth& t) {
    double ax[3];
    for (int i = 0; i < 3; ++i) {
        ax[i] = (t.nose_m[i] - t.pos_m[i]) / 0.8;
    }
    double c = 1e300;
    for (int k = -8; k <= 8; ++k) {
        const double s = kHalfSegment * k / 8.0;
        const double x = t.pos_m[0] + s * ax[0];
        const double y = t.pos_m[1] + s * ax[1];
        const double z = t.pos_m[2] + s * ax[2];
        c = std::fmin(c, wall_distance(x, std::sqrt(y * y + z * z)) - kHullR);
    }
    return c;
}

inline double ground_speed(const sil::PlantTruth& t) {
    return std::sqrt(t.nu_ground[0] * t.nu_ground[0] + t.nu_ground[1] * t.nu_ground[1] +
                     t.nu_ground[2] * t.nu_ground[2]);
}

}  // namespace plant_test
