// Shared fixtures of the sensor models' Check suites (test_sensors_usbl.cpp, test_sensors_dvl_ahrs.cpp,
// test_sensors_suite.cpp): pi and degrees, sample statistics with their 5-sigma checks of a standard
// deviation, a mean and a rate, and a truth at a pose.
#pragma once

#include <check.h>

#include <cmath>

#include "sil/sensing/sensors.hpp"

namespace sensors_test {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

struct Stats {
    int n = 0;
    double sum = 0.0;
    double sum2 = 0.0;
    void add(double v) {
        ++n;
        sum += v;
        sum2 += v * v;
    }
    double mean() const { return sum / n; }
    double sd() const { return std::sqrt(sum2 / n - mean() * mean()); }
};

// 5-sigma check of a sample standard deviation against sigma (sd of the estimate sigma/sqrt(2n)).
inline void check_sd(const Stats& s, double sigma, const char* what) {
    const double tol = 5.0 * sigma / std::sqrt(2.0 * s.n);
    ck_assert_msg(std::fabs(s.sd() - sigma) < tol, "%s: sd %.6g, expected %.6g +- %.3g", what, s.sd(), sigma, tol);
}
inline void check_mean(const Stats& s, double mean, double sigma, const char* what) {
    const double tol = 5.0 * sigma / std::sqrt(static_cast<double>(s.n));
    ck_assert_msg(std::fabs(s.mean() - mean) < tol, "%s: mean %.6g, expected %.6g +- %.3g", what, s.mean(), mean, tol);
}
inline void check_rate(int hits, int n, double p, const char* what) {
    const double rate = static_cast<double>(hits) / n;
    const double tol = 5.0 * std::sqrt(p * (1.0 - p) / n);
    ck_assert_msg(std::fabs(rate - p) < tol, "%s: rate %.5f, expected %.5f +- %.4f", what, rate, p, tol);
}

inline sil::SensorTruth truth_at(double x, double y, double z, double psi) {
    sil::SensorTruth t;
    t.pos_m[0] = x;
    t.pos_m[1] = y;
    t.pos_m[2] = z;
    t.rpy_rad[2] = psi;
    return t;
}

}  // namespace sensors_test
