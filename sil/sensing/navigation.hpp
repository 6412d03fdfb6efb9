// Vehicle navigation of the SIL bench (docs/sensing.md, sections "Navigation" and "Station
// estimate").
//  Level 1: truth pass-through (true pose, velocity over ground and current).
//  Levels 2, 3: a 2-state Kalman filter of the vehicle position (x, y) in {D}, predicted by DVL
//  bottom-track dead reckoning rotated by the AHRS heading and corrected by USBL fixes (converted
//  to a vehicle position with the AHRS heading at the fix's measurement time, applied at that
//  time by a delayed-state correction, behind a chi-square gate); plus a 2-state Kalman filter of
//  the ocean current from bottom-track minus water-track velocity rotated to {D}.
//  The position published in NAV_ESTIMATE (the one the guidance uses) depends on the run's
//  station-estimate mode (StationEstimate): the filter's position, or the latest USBL fix turned
//  into a position and held with the dead-reckoned motion since its measurement time.
//
// Use per step: feed the messages that arrived (on_ahrs_depth, on_dvl, on_usbl; at Level 1
// on_truth), then const dock::nav_estimate_t& est = nav.step(t_s). No heap after construction;
// fixed-size Eigen 2x2 matrices only.
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include <Eigen/Core>

#include <dock/ahrs_depth_t.hpp>
#include <dock/dvl_t.hpp>
#include <dock/nav_estimate_t.hpp>
#include <dock/usbl_fix_t.hpp>

#include "sil/base/angle.hpp"
#include "sil/sensing/sensors.hpp"

namespace sil {

/// Where the published position (NAV_ESTIMATE x_m, y_m, pos_cov_m2; what the guidance uses)
/// comes from at Levels 2 and 3. Velocity, heading, depth and current come from the filter in
/// every mode. docs/sensing.md, "Station estimate".
enum class StationEstimate {
    /// The survey's vehicle (default): each USBL fix, as it arrives, turned into a position with
    /// the AHRS heading at its measurement time, held between fixes with the dead-reckoned
    /// displacement since that time. Every fix is taken (the survey names no gate on them).
    Fixes,
    /// As Fixes, but a new fix is taken only if it passes a chi-square gate against the
    /// dead-reckoned prediction of the held one (reinitialised after reinit_after_rejections
    /// rejections in a row).
    FixesGated,
    /// The Kalman filter's position (with its own chi-square gate).
    Filtered,
};

/// "fixes", "fixes-gated" or "filtered".
const char* station_estimate_name(StationEstimate mode) noexcept;

/// Parses a name of station_estimate_name(); throws std::invalid_argument naming the value.
StationEstimate parse_station_estimate(const std::string& name);

/// Filter parameters. The measurement-noise figures default to the sensor models' (a matched
/// filter); the rest are tuning values documented in docs/parameters.md.
struct NavigationParams {
    double usbl_range_sigma_m = 0.0075;  ///< slant-range noise from the time of flight, c sigma_t / 2 [m]
    double usbl_axis_sigma = 0.001 / 1.4142135623730951;  ///< noise of a measured direction cosine (phase term) [1]
    double usbl_scale_sigma =
        2.0 * 3.0 / 1500.0;  ///< sigma of the run's horizontal scale error of the fixes, 2 sigma_c / c [1]
    double scale_drift_time_s =
        10.0;  ///< memory over which the fixes' scale error acts as a velocity bias (tuning) [s]
    double usbl_fraction_sigma = 0.0;  ///< per-fix, per-axis fractional noise of the fix coordinates (the
                                       ///< Stonefish model's time-of-flight and sound-velocity terms) [1]
    double usbl_lever_arm_x_m = 0.50;  ///< transceiver position from the CG, body x [m]
    double usbl_lever_arm_y_m = 0.0;   ///< transceiver position from the CG, body y [m]
    double transponder_x_m = 0.0;      ///< the transponder on the station, {D} x [m] (known)
    double transponder_y_m = 0.0;      ///< the transponder on the station, {D} y [m] (known)
    double reference_x_m = 0.0;        ///< the published position is of the point at this body x from the CG [m]
                                       ///< (0: the CG, the laws' reference point; docs/sensing.md)
    double heading_sigma_rad = 0.1 * kPi / 180.0;       ///< AHRS white heading noise [rad]
    double heading_bias_sigma_rad = 1.0 * kPi / 180.0;  ///< sigma of the AHRS per-run heading bias [rad]
    double dvl_bottom_sigma_mps = 0.003;                ///< bottom-track noise per axis [m/s]
    double dvl_water_sigma_mps = 0.0075;                ///< water-track noise per axis [m/s]
    double dvl_period_s = 0.2;                          ///< DVL sample period (each sample is held this long) [s]
    double ahrs_period_s = 0.05;                        ///< AHRS sample period [s]
    double position_random_walk_m2ps =
        1e-4;  ///< extra position process noise (unmodelled motion between samples) [m^2/s]
    double current_random_walk_m2ps3 = 1e-6;  ///< current process noise (the current is nearly constant) [m^2/s^3]
    double current_prior_sigma_mps = 0.5;     ///< prior sigma of each current component (prior mean 0) [m/s]
    double gate_probability = 0.999;   ///< chi-square (2 dof) gate on the USBL innovation (filter and fixes-gated) [1]
    int reinit_after_rejections = 10;  ///< this many consecutive gated fixes re-initialise the position [count]
    double velocity_timeout_s = 1.0;   ///< no usable DVL velocity for longer: inflate the process noise [s]
    double velocity_lost_sigma_mps = 0.3;  ///< velocity uncertainty while the DVL is silent [m/s]
    double history_max_age_s = 5.0;        ///< fixes measured longer ago than this are dropped as stale [s]
};

/// The defaults, with the measurement-noise figures and sample periods taken from `sensors`.
NavigationParams default_navigation_params(const SensorParams& sensors = default_sensor_params());

/// Throws std::invalid_argument naming the first bad field.
void validate_navigation_params(const NavigationParams& params);

/// Initial state. The survey initialises at the surface with GPS; here: a position with an
/// isotropic sigma. A very large sigma (e.g. 1e4 m) makes the first USBL fix initialise.
struct NavPrior {
    double x_m = -300.0;       ///< prior position in {D}, x [m]
    double y_m = 0.0;          ///< prior position in {D}, y [m]
    double sigma_m = 5.0;      ///< prior sigma of each coordinate [m]
    double z_m = 0.0;          ///< depth reported until the first depth measurement [m]
    double heading_rad = 0.0;  ///< heading reported until the first AHRS measurement [rad]
};

/// Counters beyond the ones in dock::nav_estimate_t.
struct NavStats {
    std::int64_t inputs_rejected = 0;  ///< messages refused: non-finite or inconsistent fields
    std::int64_t usbl_stale = 0;   ///< fixes not used: measured too long ago (outside the history), without a heading
                                   ///< near their measurement time, or dropped from a full queue
    std::int64_t usbl_reinit = 0;  ///< filter re-initialisations after reinit_after_rejections gated fixes
    std::int64_t dvl_water_fallback = 0;     ///< propagation steps on water-track + current (no bottom lock)
    double last_usbl_nis = 0.0;              ///< normalised innovation squared of the last fix in the filter [1]
    std::int32_t filter_fixes_used = 0;      ///< fixes the filter applied (all modes)
    std::int32_t filter_fixes_rejected = 0;  ///< fixes the filter's gate refused (all modes)
    std::int32_t held_fixes_used = 0;        ///< fixes taken as the held station fix (Fixes, FixesGated)
    std::int32_t held_fixes_rejected = 0;    ///< fixes the fixes-gated gate refused (FixesGated)
    std::int64_t held_reinit = 0;            ///< fixes-gated re-initialisations after reinit_after_rejections refusals
    double last_held_nis = 0.0;              ///< FixesGated: NIS of the last fix against the held prediction [1]
};

class Navigation {
  public:
    /// Throws std::invalid_argument for invalid params.
    explicit Navigation(const NavigationParams& params = default_navigation_params());

    /// Starts a run at `level` (1, 2 or 3) from `prior`, publishing the position of `mode` at
    /// Levels 2 and 3 (ignored at Level 1). Throws std::invalid_argument for a bad level or a
    /// non-finite / non-positive prior.
    void reset(int level, const NavPrior& prior, StationEstimate mode = StationEstimate::Fixes);

    /// Level 1 input (ignored at Levels 2 and 3). Returns false for non-finite truth.
    bool on_truth(const SensorTruth& truth) noexcept;
    /// Sensor inputs. Each returns false (and leaves the state untouched) for a message with a
    /// non-finite field it would use. Fixes are queued and applied in the next step().
    bool on_ahrs_depth(const dock::ahrs_depth_t& msg) noexcept;
    bool on_dvl(const dock::dvl_t& msg) noexcept;
    bool on_usbl(const dock::usbl_fix_t& msg) noexcept;

    /// Propagates to t_s, applies queued fixes, and returns the estimate (valid until the next
    /// call). Throws std::invalid_argument for a non-finite t_s or one before the previous step.
    const dock::nav_estimate_t& step(double t_s);

    const dock::nav_estimate_t& estimate() const noexcept { return out_; }
    const NavStats& stats() const noexcept { return stats_; }
    StationEstimate mode() const noexcept { return mode_; }
    /// The Kalman filter's own position and covariance (every mode; what Filtered publishes).
    Eigen::Vector2d position() const noexcept { return p_; }
    Eigen::Matrix2d position_cov() const noexcept { return P_; }
    /// True once a station fix is held (Fixes, FixesGated).
    bool has_held_fix() const noexcept { return held_; }
    Eigen::Vector2d current() const noexcept { return c_; }
    Eigen::Matrix2d current_cov() const noexcept { return Pc_; }
    /// The gate threshold on the normalised innovation squared: -2 ln(1 - gate_probability).
    double gate_threshold() const noexcept { return gate_; }

    static constexpr int kHistory = 1024;    ///< dead-reckoning history entries (one per step)
    static constexpr int kHeadings = 128;    ///< AHRS heading history entries
    static constexpr int kPendingFixes = 4;  ///< fixes queued between two steps

  private:
    struct HistoryEntry {
        double t_s;
        Eigen::Vector2d displacement;  // cumulative dead-reckoning displacement since reset [m]
        Eigen::Matrix2d process_cov;   // cumulative process noise since reset [m^2]
    };
    struct HeadingEntry {
        double t_s;
        double heading_rad;
    };

    /// A fix turned into a vehicle position at its measurement time.
    struct FixPosition {
        double t_m_s;              // measurement time [s]
        Eigen::Vector2d z;         // vehicle position in {D} at t_m [m]
        Eigen::Matrix2d R;         // its covariance [m^2]
        const HistoryEntry* then;  // dead-reckoning history at t_m
    };

    void step_truth(double t_s);
    void step_filter(double t_s);
    bool fix_position(const dock::usbl_fix_t& fix, FixPosition& out) const noexcept;
    Eigen::Matrix2d systematic_cov(const Eigen::Vector2d& p) const noexcept;
    void apply_fix(const FixPosition& fp);
    void hold_fix(const FixPosition& fp);
    bool heading_at(double t_s, double& heading) const noexcept;
    bool history_at(double t_s, const HistoryEntry*& entry) const noexcept;

    NavigationParams params_;
    double gate_ = 0.0;
    int level_ = 1;
    StationEstimate mode_ = StationEstimate::Fixes;
    NavPrior prior_{};
    bool started_ = false;
    double t_last_s_ = 0.0;

    // Level 1
    bool has_truth_ = false;
    SensorTruth truth_{};

    // Levels 2, 3
    Eigen::Vector2d p_ = Eigen::Vector2d::Zero();
    Eigen::Matrix2d P_ = Eigen::Matrix2d::Identity();
    Eigen::Vector2d c_ = Eigen::Vector2d::Zero();
    Eigen::Matrix2d Pc_ = Eigen::Matrix2d::Identity();
    Eigen::Vector2d disp_ = Eigen::Vector2d::Zero();
    Eigen::Matrix2d qsum_ = Eigen::Matrix2d::Zero();
    Eigen::Vector2d vel_d_ = Eigen::Vector2d::Zero();

    bool has_heading_ = false;
    double heading_rad_ = 0.0;
    double yaw_rate_radps_ = 0.0;
    double depth_m_ = 0.0;
    bool has_bottom_ = false;
    double bottom_t_s_ = 0.0;
    double bottom_uv_[2] = {0.0, 0.0};
    bool has_water_ = false;
    double water_t_s_ = 0.0;
    double water_uv_[2] = {0.0, 0.0};
    double bottom_lost_since_s_ = 0.0;
    bool bottom_lost_ = false;
    double surge_mps_ = 0.0;
    double sway_mps_ = 0.0;
    double current_t_s_ = 0.0;

    std::array<HistoryEntry, kHistory> history_{};
    int hist_head_ = 0;  // index of the oldest entry
    int hist_count_ = 0;
    std::array<HeadingEntry, kHeadings> headings_{};
    int head_head_ = 0;
    int head_count_ = 0;
    std::array<dock::usbl_fix_t, kPendingFixes> pending_{};
    int pending_count_ = 0;

    int consecutive_rejects_ = 0;
    std::int32_t fixes_used_ = 0;
    std::int32_t fixes_rejected_ = 0;

    // Held station fix (Fixes, FixesGated): the position at the fix's measurement time, its
    // covariance, and the dead-reckoning totals then; before the first fix, the prior at t = 0.
    bool held_ = false;
    double held_t_s_ = 0.0;
    Eigen::Vector2d held_p_ = Eigen::Vector2d::Zero();
    Eigen::Matrix2d held_P_ = Eigen::Matrix2d::Identity();
    Eigen::Vector2d held_disp_ = Eigen::Vector2d::Zero();
    Eigen::Matrix2d held_qsum_ = Eigen::Matrix2d::Zero();
    int held_consecutive_rejects_ = 0;
    NavStats stats_{};
    dock::nav_estimate_t est_{};  // the CG's estimate
    dock::nav_estimate_t out_{};  // what step() publishes: est_ moved to the reference point
};

}  // namespace sil
