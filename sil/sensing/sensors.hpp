// Sensor models of the SIL bench: inverted USBL, DVL (bottom- and water-track, altitude), AHRS
// (heading, yaw rate) with depth. Truth in, noisy LCM messages out, each sensor on its own seeded
// stream (seed.hpp). Models and numbers: docs/sensing.md, docs/parameters.md.
//
// Use: SensorSuite suite(default_sensor_params(), dt_s, derive_seed(...)); then once per fixed
// step k (t_s = k * dt_s): const SensorOutputs& out = suite.step(t_s, truth); and publish the
// messages whose has_* flag is set. No heap allocation after construction.
#pragma once

#include <cstddef>
#include <cstdint>

#include <dock/ahrs_depth_t.hpp>
#include <dock/dvl_t.hpp>
#include <dock/usbl_fix_t.hpp>

#include "sil/base/angle.hpp"
#include "sil/sensing/rng.hpp"

namespace sil {

/// What the sensors see of the plant; the plant side fills it from sil::PlantTruth (sensor_truth_of).
struct SensorTruth {
    double time_s = 0.0;                                   ///< simulated time [s]
    double pos_m[3] = {0.0, 0.0, 0.0};                     ///< centre of gravity in {D} (x, y, z down) [m]
    double rpy_rad[3] = {0.0, 0.0, 0.0};                   ///< roll, pitch, heading (ZYX Euler) [rad]
    double nu_ground[6] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};  ///< body velocity over ground u v w [m/s], p q r [rad/s]
    double nu_water[6] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};   ///< body velocity through the water, same layout
};

/// What the sensors (Levels 2/3) or the pass-through navigation (Level 1) see of a plant state:
/// sil::PlantTruth, or its PLANT_TRUTH message (same field names).
template <class Truth> SensorTruth sensor_truth_of(double time_s, const Truth& t) {
    SensorTruth s;
    s.time_s = time_s;
    for (int i = 0; i < 3; ++i) {
        s.pos_m[i] = t.pos_m[i];
        s.rpy_rad[i] = t.rpy_rad[i];
    }
    for (int i = 0; i < 6; ++i) {
        s.nu_ground[i] = t.nu_ground[i];
        s.nu_water[i] = t.nu_water[i];
    }
    return s;
}

/// Which expression the USBL computes a fix with (UsblParams::model; docs/sensing.md).
enum class UsblModelKind : int {
    /// Tong et al. 2019 (survey ref. [46]) per array axis, derived here: a two-way time of flight
    /// and a phase difference across one baseline, both converted with the device's sound speed
    /// (one draw per run), the product form exact (the default).
    Tong = 0,
    /// The survey's simulator: Stonefish's realistic USBL (Library/src/comms/USBLReal.cpp), per
    /// axis as its code computes it, x_i = R cos(theta_i) (1 + n_t + n_sv - e_d / d)
    /// + R (c / f) n_phi / (2 pi d), its noise drawn per fix and axis; no dropouts, no outliers.
    Stonefish = 1,
};

/// How the Stonefish model reads its time-of-flight and sound-velocity figures
/// (UsblStonefishParams::noise_units).
enum class StonefishNoiseUnits : int {
    /// As its code adds them: both as fractions of the coordinate (the default).
    Code = 0,
    /// As its header documents them: seconds of time of flight (a range error c n_t / 2, the
    /// fraction c n_t / (2 R)) and m/s of sound velocity (the fraction n_sv / c).
    Header = 1,
};

/// The Stonefish model's figures: its documented example (docs/comms.rst of Stonefish, "Realistic
/// USBL": specs frequency 25000, baseline 0.05; noise time_of_flight 0.00001, sound_velocity 1.0,
/// phase 0.01, depth 0.1, baseline_error 0.0001).
struct UsblStonefishParams {
    double carrier_hz = 25000.0;        ///< carrier frequency f [Hz]
    double baseline_m = 0.05;           ///< transducer pair spacing d [m]
    double tof_sigma = 1.0e-5;          ///< time-of-flight figure (its header: s; its code: a fraction)
    double sound_velocity_sigma = 1.0;  ///< sound-velocity figure s (its header: m/s; its code: a fraction)
    double phase_sigma_rad = 0.01;      ///< phase noise per axis [rad]
    double baseline_error_m = 1.0e-4;   ///< pair spacing error e_d [m]
    double depth_sigma_m = 0.1;         ///< depth noise of each end for the vertical coordinate [m]
    int noise_units = 0;                ///< StonefishNoiseUnits
};

/// Inverted USBL (transceiver on the vehicle at the lever arm, transponder on the station), one of
/// two models (UsblModelKind). Both have the field of view and the line of sight of the
/// simulator's acoustic devices: a fix exists only when the transponder lies within the
/// transceiver's elevation limits, the transceiver within the transponder's, and the segment
/// between them crosses neither the station nor the hull (SensorSuite::set_line_of_sight).
/// Numbers and sources: docs/parameters.md; derivation: docs/sensing.md.
struct UsblParams {
    int model = 0;                               ///< UsblModelKind (0: Tong, the default; 1: Stonefish)
    double rate_hz = 1.0;                        ///< interrogation rate [Hz] (Stonefish example)
    double carrier_hz = 26000.0;                 ///< carrier frequency f [Hz] (centre of the 18-34 kHz band)
    double baseline_m = 1500.0 / 26000.0 / 2.0;  ///< element spacing d of each axis pair [m] (half a wavelength at f)
    double tof_sigma_s = 1.0e-5;  ///< two-way time-of-flight noise [s] (Stonefish realistic-USBL example)
    double phase_sigma_rad =
        0.001 * kPi / 1.4142135623730951;  ///< phase-difference noise per axis [rad] (0.1 % of R Drms)
    double baseline_error_m = 0.0;         ///< the device's spacing minus the true spacing [m] (calibrated array)
    double sound_speed_mps = 1500.0;       ///< true speed of sound; latency = 2 R / c (two-way travel) [m/s]
    double sound_speed_sigma_mps = 3.0;    ///< per-run error of the device's sound speed [m/s] (assumption)
    double depth_sigma_m = 0.02;           ///< depth noise of each end for the vertical coordinate [m]
    double lever_arm_m[3] = {0.50, 0.0,
                             -0.16};            ///< transceiver position in the body frame from the CG [m] (assumption)
    double transponder_m[3] = {0.0, 0.0, 0.0};  ///< transponder position in {D} [m] (assumption: the {D} origin)
    double min_elevation_rad = -20.0 * kPi / 180.0;              ///< lowest elevation of the transponder seen from the
                                                                 ///< transceiver (body axes, up positive) [rad]
    double max_elevation_rad = 90.0 * kPi / 180.0;               ///< highest [rad]
    double transponder_min_elevation_rad = -20.0 * kPi / 180.0;  ///< lowest elevation of the transceiver seen
                                                                 ///< from the transponder ({D}, up positive) [rad]
    double transponder_max_elevation_rad = 90.0 * kPi / 180.0;   ///< highest [rad]
    bool occlusion = true;               ///< no fix when the segment between the ends crosses the station or the hull
    double min_range_m = 0.5;            ///< no fix below this slant range (near field) [m] (assumption)
    double max_range_m = 1000.0;         ///< no fix beyond this slant range [m] (Stonefish's operating range)
    double dropout_prob_base = 0.02;     ///< Tong model: dropout probability at zero range [1] (assumption)
    double dropout_prob_per_m = 0.0005;  ///< Tong model: dropout probability added per metre of range [1/m]
    double outlier_prob = 0.0;           ///< Tong model: probability that a delivered fix is an outlier [1] (0: none)
    double outlier_range_min_m = 5.0;    ///< outlier range error magnitude, lower bound [m] (assumption)
    double outlier_range_max_m = 30.0;   ///< outlier range error magnitude, upper bound [m] (assumption)
    double outlier_bearing_min_rad = 3.0 * kPi / 180.0;   ///< outlier bearing error magnitude, lower bound [rad]
    double outlier_bearing_max_rad = 15.0 * kPi / 180.0;  ///< outlier bearing error magnitude, upper bound [rad]
    UsblStonefishParams stonefish;                        ///< the Stonefish model's figures
};

/// The segment test of the line of sight: the world (the plant) answers it (sil/run/plant_side).
class LineOfSight {
  public:
    virtual ~LineOfSight() = default;
    /// True when the straight segment from a to b ({D}, m) crosses neither the station nor the hull.
    virtual bool clear(const double a[3], const double b[3]) const = 0;
};

/// Teledyne WHN 600 DVL (values close to its public simulator settings; docs/parameters.md).
struct DvlParams {
    double rate_hz = 5.0;             ///< measurement rate [Hz]
    double bottom_sigma_mps = 0.003;  ///< bottom-track velocity noise per axis [m/s]
    double water_sigma_mps = 0.0075;  ///< water-track velocity noise per axis [m/s]
    double altitude_sigma_m = 0.03;   ///< altitude noise [m] (Stonefish example)
    double min_altitude_m = 0.5;      ///< bottom lock lost below [m] (Stonefish example)
    double max_altitude_m = 50.0;     ///< bottom lock lost above [m] (Stonefish example)
    double seabed_depth_m = 1.0;      ///< flat seabed depth below the station axis (z down) [m] (assumption)
};

/// AHRS (IMU + compass) heading and yaw rate, and the pressure depth sensor, one message.
struct AhrsDepthParams {
    double rate_hz = 10.0;  ///< measurement rate [Hz] (assumption: the navigation and control rate)
    double heading_sigma_rad = 0.1 * kPi / 180.0;  ///< white heading noise [rad] (Stonefish compass example 0.1 deg)
    double heading_bias_sigma_rad =
        1.0 * kPi / 180.0;  ///< sigma of the per-run heading bias [rad] (MEMS AHRS heading accuracy 1 deg)
    double yaw_rate_sigma_radps = 0.001;  ///< yaw-rate noise [rad/s] (assumption)
    double depth_sigma_m = 0.02;          ///< depth noise [m] (assumption)
};

struct SensorParams {
    UsblParams usbl;
    DvlParams dvl;
    AhrsDepthParams ahrs_depth;
};

/// The defaults above (docs/parameters.md).
SensorParams default_sensor_params();

/// Throws std::invalid_argument naming the first bad field (non-finite, negative, out of range).
void validate_sensor_params(const SensorParams& params);

/// True when every field of the truth is finite.
bool truth_is_finite(const SensorTruth& truth) noexcept;

/// USBL counters (since the last reseed).
struct UsblStats {
    std::int64_t pings = 0;        ///< interrogations
    std::int64_t dropouts = 0;     ///< pings without a fix (drawn dropout, out of range or view, occluded)
    std::int64_t out_of_view = 0;  ///< of those: an end outside the other's elevation limits
    std::int64_t occluded = 0;     ///< of those: the segment crosses the station or the hull
    std::int64_t outliers = 0;     ///< fixes drawn as outliers
};

/// The USBL alone: one interrogation per measure() call.
class UsblModel {
  public:
    /// Throws std::invalid_argument for invalid params.
    explicit UsblModel(const UsblParams& params, std::uint64_t run_seed = 0);
    void reseed(std::uint64_t run_seed) noexcept;

    /// Interrogates at t_s. On a fix returns true and writes it: utime_measured = t_s,
    /// utime = t_s + 2 R / c (R the true slant range from the transceiver), station_rel_* the
    /// measured transponder position relative to the transceiver in the body frame. Always
    /// draws the same number of random values per ping for its model (Tong 11, Stonefish 8).
    /// Returns false (no fix) on a dropout, out of range, out of view, occluded (when `los` is
    /// given and the occlusion test is on) or for non-finite truth.
    bool measure(double t_s, const SensorTruth& truth, dock::usbl_fix_t& fix,
                 const LineOfSight* los = nullptr) noexcept;
    /// True when the transponder lies in the transceiver's elevation limits and the transceiver
    /// in the transponder's (the field of view of both ends) for this truth.
    bool in_view(const SensorTruth& truth) const noexcept;

    /// Dropout probability at slant range range_m, clamped to [0, 1].
    double dropout_prob_at(double range_m) const noexcept;
    /// The device's sound speed this run (drawn at reseed from stream::sound_speed) [m/s].
    double device_sound_speed_mps() const noexcept { return device_c_; }
    /// Standard deviation of the measured slant range from the time of flight [m]:
    /// c_dev sigma_t / 2.
    double range_sigma_m() const noexcept;
    /// Standard deviation of a measured direction cosine from the phase noise [1]:
    /// (c_dev / f) sigma_phi / (2 pi d_dev).
    double axis_sigma() const noexcept;
    /// The factor between a measured and the true direction cosine this run, noise aside:
    /// (c_dev / c) (d / d_dev).
    double cosine_scale() const noexcept;
    /// The factor between the measured and the true slant range this run, noise aside: c_dev / c.
    double range_scale() const noexcept { return device_c_ / params_.sound_speed_mps; }

    const UsblStats& stats() const noexcept { return stats_; }
    const UsblParams& params() const noexcept { return params_; }

  private:
    bool measure_tong(double t_s, const SensorTruth& truth, dock::usbl_fix_t& fix, const LineOfSight* los) noexcept;
    bool measure_stonefish(double t_s, const SensorTruth& truth, dock::usbl_fix_t& fix,
                           const LineOfSight* los) noexcept;
    /// The geometry of a ping: the station seen from the transceiver in the body frame, and
    /// whether the fix may exist (range, view, line of sight); counts what stops it.
    bool geometry(const SensorTruth& truth, const LineOfSight* los, double rel_b[3], double* range) noexcept;

    UsblParams params_;
    Rng rng_;
    UsblStats stats_;
    double device_c_ = 1500.0;
};

/// The DVL alone: one measurement per measure() call.
class DvlModel {
  public:
    explicit DvlModel(const DvlParams& params, std::uint64_t run_seed = 0);
    void reseed(std::uint64_t run_seed) noexcept;
    /// Measures at t_s (7 draws always). Non-finite truth gives both tracks invalid.
    void measure(double t_s, const SensorTruth& truth, dock::dvl_t& msg) noexcept;
    const DvlParams& params() const noexcept { return params_; }

  private:
    DvlParams params_;
    Rng rng_;
};

/// The AHRS + depth sensor alone.
class AhrsDepthModel {
  public:
    explicit AhrsDepthModel(const AhrsDepthParams& params, std::uint64_t run_seed = 0);
    /// Also draws this run's heading bias (one normal from stream::heading_bias).
    void reseed(std::uint64_t run_seed) noexcept;
    /// Measures at t_s (3 draws always). Returns false (message untouched) for non-finite truth.
    bool measure(double t_s, const SensorTruth& truth, dock::ahrs_depth_t& msg) noexcept;
    const AhrsDepthParams& params() const noexcept { return params_; }
    /// This run's heading bias [rad].
    double heading_bias_rad() const noexcept { return bias_; }

  private:
    AhrsDepthParams params_;
    Rng rng_;
    double bias_ = 0.0;
};

/// The messages due at one step. Valid until the next SensorSuite::step.
struct SensorOutputs {
    bool has_usbl = false;
    dock::usbl_fix_t usbl{};
    bool has_dvl = false;
    dock::dvl_t dvl{};
    bool has_ahrs_depth = false;
    dock::ahrs_depth_t ahrs_depth{};
};

/// All sensors on a fixed step: each rate must be a whole number of steps of dt_s.
class SensorSuite {
  public:
    /// Throws std::invalid_argument for invalid params, dt_s <= 0 or a rate that is not
    /// 1 / (n dt_s) for a whole n.
    SensorSuite(const SensorParams& params, double dt_s, std::uint64_t run_seed);

    /// Back to step 0 with a new seed; drops USBL fixes still in flight.
    void reset(std::uint64_t run_seed) noexcept;
    /// The line-of-sight test of the USBL (nullptr: none, every segment clear). Not owned.
    void set_line_of_sight(const LineOfSight* los) noexcept { los_ = los; }

    /// One fixed step at t_s (expected k * dt_s on the k-th call since reset). Interrogates /
    /// samples the sensors due at this step and delivers the USBL fix whose travel time has
    /// elapsed (at most one per step, oldest first). Throws std::invalid_argument for a
    /// non-finite t_s or one earlier than the previous step's.
    const SensorOutputs& step(double t_s, const SensorTruth& truth);

    std::int64_t steps_per_usbl() const noexcept { return usbl_period_; }
    std::int64_t steps_per_dvl() const noexcept { return dvl_period_; }
    std::int64_t steps_per_ahrs_depth() const noexcept { return ahrs_period_; }
    const UsblModel& usbl() const noexcept { return usbl_; }
    const AhrsDepthModel& ahrs_depth() const noexcept { return ahrs_; }
    /// Fixes dropped because more than kMaxInFlight were travelling at once.
    std::int64_t usbl_overflow() const noexcept { return overflow_; }

    static constexpr std::size_t kMaxInFlight = 8;

  private:
    SensorParams params_;
    double dt_s_;
    std::int64_t usbl_period_;
    std::int64_t dvl_period_;
    std::int64_t ahrs_period_;
    UsblModel usbl_;
    DvlModel dvl_;
    AhrsDepthModel ahrs_;
    std::int64_t step_index_ = 0;
    double last_t_s_ = 0.0;
    dock::usbl_fix_t in_flight_[kMaxInFlight];
    std::size_t in_flight_head_ = 0;
    std::size_t in_flight_count_ = 0;
    std::int64_t overflow_ = 0;
    const LineOfSight* los_ = nullptr;
    SensorOutputs out_;
};

}  // namespace sil
