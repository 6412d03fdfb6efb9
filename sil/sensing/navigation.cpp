// Navigation: Level-1 truth pass-through and the Level-2/3 Kalman filters (navigation.hpp,
// docs/sensing.md).
#include "sil/sensing/navigation.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/Dense>

#include "sil/base/param_check.hpp"
#include "sil/base/rotation.hpp"

namespace sil {

namespace {

const ParamCheck require{"navigation parameters"};

Eigen::Matrix2d rot2(double psi) {
    const double c = std::cos(psi);
    const double s = std::sin(psi);
    Eigen::Matrix2d r;
    r << c, -s, s, c;
    return r;
}

bool positive_definite(const Eigen::Matrix2d& m) { return m(0, 0) > 0.0 && m(1, 1) > 0.0 && m.determinant() > 0.0; }

Eigen::Matrix2d symmetrised(const Eigen::Matrix2d& m) { return 0.5 * (m + m.transpose()); }

constexpr double kUsPerS = 1e6;
constexpr double kMinVariance = 1e-12;  // floor of a measurement variance [m^2] or [m^2/s^2]

}  // namespace

const char* station_estimate_name(StationEstimate mode) noexcept {
    switch (mode) {
    case StationEstimate::Fixes: return "fixes";
    case StationEstimate::FixesGated: return "fixes-gated";
    case StationEstimate::Filtered: return "filtered";
    }
    return "fixes";
}

StationEstimate parse_station_estimate(const std::string& name) {
    for (StationEstimate m : {StationEstimate::Fixes, StationEstimate::FixesGated, StationEstimate::Filtered}) {
        if (name == station_estimate_name(m)) {
            return m;
        }
    }
    throw std::invalid_argument("station estimate '" + name + "' is not one of fixes, fixes-gated, filtered");
}

NavigationParams default_navigation_params(const SensorParams& s) {
    NavigationParams p;
    const UsblParams& u = s.usbl;
    // The vehicle knows the device's nominal figures, not this run's draws.
    if (u.model == static_cast<int>(UsblModelKind::Stonefish)) {
        // The Stonefish model (sensors.hpp): no time-of-flight range term and no per-run scale; a
        // per-fix fractional noise of each coordinate, the phase term, and the fixed scale e_d / d.
        const UsblStonefishParams& f = u.stonefish;
        const bool header = f.noise_units == static_cast<int>(StonefishNoiseUnits::Header);
        p.usbl_range_sigma_m = header ? 0.5 * u.sound_speed_mps * f.tof_sigma : 0.0;
        const double sv = header ? f.sound_velocity_sigma / u.sound_speed_mps : f.sound_velocity_sigma;
        p.usbl_fraction_sigma = header ? sv : std::hypot(f.tof_sigma, sv);
        p.usbl_axis_sigma = (u.sound_speed_mps / f.carrier_hz) * f.phase_sigma_rad / (2.0 * kPi * f.baseline_m);
        p.usbl_scale_sigma = std::fabs(f.baseline_error_m / f.baseline_m);
    } else {
        p.usbl_range_sigma_m = 0.5 * u.sound_speed_mps * u.tof_sigma_s;
        p.usbl_axis_sigma = (u.sound_speed_mps / u.carrier_hz) * u.phase_sigma_rad / (2.0 * kPi * u.baseline_m);
        p.usbl_scale_sigma = 2.0 * u.sound_speed_sigma_mps / u.sound_speed_mps;
    }
    p.usbl_lever_arm_x_m = u.lever_arm_m[0];
    p.usbl_lever_arm_y_m = u.lever_arm_m[1];
    p.transponder_x_m = u.transponder_m[0];
    p.transponder_y_m = u.transponder_m[1];
    p.heading_sigma_rad = s.ahrs_depth.heading_sigma_rad;
    p.heading_bias_sigma_rad = s.ahrs_depth.heading_bias_sigma_rad;
    p.dvl_bottom_sigma_mps = s.dvl.bottom_sigma_mps;
    p.dvl_water_sigma_mps = s.dvl.water_sigma_mps;
    p.dvl_period_s = 1.0 / s.dvl.rate_hz;
    p.ahrs_period_s = 1.0 / s.ahrs_depth.rate_hz;
    return p;
}

void validate_navigation_params(const NavigationParams& p) {
    require.nonnegative(p.usbl_range_sigma_m, "usbl_range_sigma_m");
    require.nonnegative(p.usbl_axis_sigma, "usbl_axis_sigma");
    require.nonnegative(p.usbl_scale_sigma, "usbl_scale_sigma");
    require.nonnegative(p.usbl_fraction_sigma, "usbl_fraction_sigma");
    require(std::isfinite(p.usbl_lever_arm_x_m) && std::isfinite(p.usbl_lever_arm_y_m),
            "usbl_lever_arm_x_m and usbl_lever_arm_y_m must be finite");
    require(std::isfinite(p.transponder_x_m) && std::isfinite(p.transponder_y_m),
            "transponder_x_m and transponder_y_m must be finite");
    require(std::isfinite(p.reference_x_m) && std::fabs(p.reference_x_m) <= 10.0,
            "reference_x_m must be finite and within 10 m of the CG");
    require.nonnegative(p.heading_sigma_rad, "heading_sigma_rad");
    require.nonnegative(p.heading_bias_sigma_rad, "heading_bias_sigma_rad");
    require.nonnegative(p.scale_drift_time_s, "scale_drift_time_s");
    require.nonnegative(p.dvl_bottom_sigma_mps, "dvl_bottom_sigma_mps");
    require.nonnegative(p.dvl_water_sigma_mps, "dvl_water_sigma_mps");
    require.positive(p.dvl_period_s, "dvl_period_s");
    require.positive(p.ahrs_period_s, "ahrs_period_s");
    require.nonnegative(p.position_random_walk_m2ps, "position_random_walk_m2ps");
    require.nonnegative(p.current_random_walk_m2ps3, "current_random_walk_m2ps3");
    require.positive(p.current_prior_sigma_mps, "current_prior_sigma_mps");
    require(std::isfinite(p.gate_probability) && p.gate_probability > 0.0 && p.gate_probability < 1.0,
            "gate_probability must be in (0, 1) (got " + std::to_string(p.gate_probability) + ")");
    require(p.reinit_after_rejections >= 1, "reinit_after_rejections must be >= 1");
    require.positive(p.velocity_timeout_s, "velocity_timeout_s");
    require.nonnegative(p.velocity_lost_sigma_mps, "velocity_lost_sigma_mps");
    require.positive(p.history_max_age_s, "history_max_age_s");
}

Navigation::Navigation(const NavigationParams& params) : params_(params) {
    validate_navigation_params(params);
    // chi-square with 2 degrees of freedom: P(X <= x) = 1 - exp(-x / 2).
    gate_ = -2.0 * std::log(1.0 - params.gate_probability);
    reset(1, NavPrior{});
}

void Navigation::reset(int level, const NavPrior& prior, StationEstimate mode) {
    if (level < 1 || level > 3) {
        throw std::invalid_argument("navigation: level must be 1, 2 or 3 (got " + std::to_string(level) + ")");
    }
    if (!(std::isfinite(prior.x_m) && std::isfinite(prior.y_m) && std::isfinite(prior.z_m) &&
          std::isfinite(prior.heading_rad) && std::isfinite(prior.sigma_m) && prior.sigma_m > 0.0)) {
        throw std::invalid_argument("navigation: the prior must be finite with sigma_m > 0");
    }
    level_ = level;
    mode_ = mode;
    prior_ = prior;
    started_ = false;
    t_last_s_ = 0.0;
    has_truth_ = false;
    truth_ = SensorTruth{};
    p_ = Eigen::Vector2d(prior.x_m, prior.y_m);
    P_ = Eigen::Matrix2d::Identity() * (prior.sigma_m * prior.sigma_m);
    held_p_ = p_;
    held_P_ = P_;
    // The filter works in the frame of the fixes (rotated by the heading bias, scaled by the
    // sound-speed error); the GPS prior is in the true frame, off by the systematic error at p.
    P_ = symmetrised(P_ + systematic_cov(p_));
    c_.setZero();
    Pc_ = Eigen::Matrix2d::Identity() * (params_.current_prior_sigma_mps * params_.current_prior_sigma_mps);
    disp_.setZero();
    qsum_.setZero();
    vel_d_.setZero();
    has_heading_ = false;
    heading_rad_ = wrap_pi(prior.heading_rad);
    yaw_rate_radps_ = 0.0;
    depth_m_ = prior.z_m;
    has_bottom_ = false;
    bottom_t_s_ = 0.0;
    bottom_uv_[0] = bottom_uv_[1] = 0.0;
    has_water_ = false;
    water_t_s_ = 0.0;
    water_uv_[0] = water_uv_[1] = 0.0;
    bottom_lost_ = false;
    bottom_lost_since_s_ = 0.0;
    surge_mps_ = 0.0;
    sway_mps_ = 0.0;
    current_t_s_ = 0.0;
    hist_head_ = 0;
    hist_count_ = 0;
    head_head_ = 0;
    head_count_ = 0;
    pending_count_ = 0;
    consecutive_rejects_ = 0;
    fixes_used_ = 0;
    fixes_rejected_ = 0;
    held_ = false;
    held_t_s_ = 0.0;
    held_disp_.setZero();
    held_qsum_.setZero();
    held_consecutive_rejects_ = 0;
    stats_ = NavStats{};
    est_ = dock::nav_estimate_t{};
    est_.level = static_cast<std::int8_t>(level);
    est_.x_m = prior.x_m;
    est_.y_m = prior.y_m;
    est_.z_m = prior.z_m;
    est_.heading_rad = heading_rad_;
    out_ = est_;
}

// ------------------------------------------------------------------------------------- inputs

bool Navigation::on_truth(const SensorTruth& truth) noexcept {
    if (!truth_is_finite(truth)) {
        ++stats_.inputs_rejected;
        return false;
    }
    truth_ = truth;
    has_truth_ = true;
    return true;
}

bool Navigation::on_ahrs_depth(const dock::ahrs_depth_t& m) noexcept {
    if (!(std::isfinite(m.heading_rad) && std::isfinite(m.yaw_rate_radps) && std::isfinite(m.depth_m))) {
        ++stats_.inputs_rejected;
        return false;
    }
    heading_rad_ = wrap_pi(m.heading_rad);
    yaw_rate_radps_ = m.yaw_rate_radps;
    depth_m_ = m.depth_m;
    has_heading_ = true;
    HeadingEntry& e = headings_[static_cast<std::size_t>((head_head_ + head_count_) % kHeadings)];
    e.t_s = static_cast<double>(m.utime) / kUsPerS;
    e.heading_rad = heading_rad_;
    if (head_count_ < kHeadings) {
        ++head_count_;
    } else {
        head_head_ = (head_head_ + 1) % kHeadings;
    }
    return true;
}

bool Navigation::on_dvl(const dock::dvl_t& m) noexcept {
    const bool bottom = m.bottom_valid != 0;
    const bool water = m.water_valid != 0;
    if ((bottom && !(std::isfinite(m.bottom_vel_mps[0]) && std::isfinite(m.bottom_vel_mps[1]))) ||
        (water && !(std::isfinite(m.water_vel_mps[0]) && std::isfinite(m.water_vel_mps[1])))) {
        ++stats_.inputs_rejected;
        return false;
    }
    const double t = static_cast<double>(m.utime) / kUsPerS;
    if (bottom) {
        has_bottom_ = true;
        bottom_t_s_ = t;
        bottom_uv_[0] = m.bottom_vel_mps[0];
        bottom_uv_[1] = m.bottom_vel_mps[1];
    }
    if (water) {
        has_water_ = true;
        water_t_s_ = t;
        water_uv_[0] = m.water_vel_mps[0];
        water_uv_[1] = m.water_vel_mps[1];
    }
    if (bottom && water && has_heading_) {
        // Current in {D} = R(psi) (bottom-track - water-track), horizontal part. Measurement
        // noise: both tracks' noise plus the heading noise across the measured vector.
        const Eigen::Vector2d rel_b(bottom_uv_[0] - water_uv_[0], bottom_uv_[1] - water_uv_[1]);
        const Eigen::Vector2d z = rot2(heading_rad_) * rel_b;
        const double var = params_.dvl_bottom_sigma_mps * params_.dvl_bottom_sigma_mps +
                           params_.dvl_water_sigma_mps * params_.dvl_water_sigma_mps +
                           rel_b.squaredNorm() * params_.heading_sigma_rad * params_.heading_sigma_rad;
        const Eigen::Matrix2d R = Eigen::Matrix2d::Identity() * std::max(var, kMinVariance);
        const Eigen::Matrix2d S = Pc_ + R;
        const Eigen::Matrix2d K = Pc_ * S.inverse();
        c_ += K * (z - c_);
        Pc_ = symmetrised((Eigen::Matrix2d::Identity() - K) * Pc_);
    }
    return true;
}

bool Navigation::on_usbl(const dock::usbl_fix_t& m) noexcept {
    if (!(std::isfinite(m.range_m) && std::isfinite(m.bearing_rad) && std::isfinite(m.elevation_rad) &&
          m.range_m >= 0.0 && std::isfinite(m.station_rel_x_m) && std::isfinite(m.station_rel_y_m) &&
          m.utime_measured <= m.utime)) {
        ++stats_.inputs_rejected;
        return false;
    }
    if (pending_count_ == kPendingFixes) {  // drop the oldest queued fix
        for (int i = 1; i < kPendingFixes; ++i) {
            pending_[static_cast<std::size_t>(i - 1)] = pending_[static_cast<std::size_t>(i)];
        }
        --pending_count_;
        ++stats_.usbl_stale;
    }
    pending_[static_cast<std::size_t>(pending_count_)] = m;
    ++pending_count_;
    return true;
}

// --------------------------------------------------------------------------------------- step

const dock::nav_estimate_t& Navigation::step(double t_s) {
    if (!std::isfinite(t_s) || (started_ && t_s < t_last_s_)) {
        throw std::invalid_argument("navigation: step time " + std::to_string(t_s) +
                                    " s is not finite or earlier than the previous step " + std::to_string(t_last_s_) +
                                    " s");
    }
    if (level_ == 1) {
        step_truth(t_s);
    } else {
        step_filter(t_s);
    }
    started_ = true;
    t_last_s_ = t_s;
    est_.utime = static_cast<std::int64_t>(std::llround(t_s * kUsPerS));
    est_.level = static_cast<std::int8_t>(level_);
    out_ = est_;
    if (params_.reference_x_m != 0.0) {
        // The point at body x = a from the CG: p + a (cos psi, sin psi), v + r a (-sin psi, cos psi).
        const double a = params_.reference_x_m;
        const double c = std::cos(out_.heading_rad), s = std::sin(out_.heading_rad);
        out_.x_m += a * c;
        out_.y_m += a * s;
        out_.vel_x_mps -= out_.yaw_rate_radps * a * s;
        out_.vel_y_mps += out_.yaw_rate_radps * a * c;
    }
    return out_;
}

void Navigation::step_truth(double /*t_s*/) {
    pending_count_ = 0;  // Level 1 ignores the sensors
    if (!has_truth_) {
        return;  // keeps the prior-based estimate written by reset()
    }
    const Eigen::Matrix3d R = rot_nb(truth_.rpy_rad);
    const Eigen::Vector3d vg(truth_.nu_ground[0], truth_.nu_ground[1], truth_.nu_ground[2]);
    const Eigen::Vector3d vw(truth_.nu_water[0], truth_.nu_water[1], truth_.nu_water[2]);
    const Eigen::Vector3d vel_d = R * vg;
    const Eigen::Vector3d cur_d = R * (vg - vw);  // the plant defines nu_water = nu_ground - R^T v_c
    est_.x_m = truth_.pos_m[0];
    est_.y_m = truth_.pos_m[1];
    est_.z_m = truth_.pos_m[2];
    est_.heading_rad = wrap_pi(truth_.rpy_rad[2]);
    est_.vel_x_mps = vel_d.x();
    est_.vel_y_mps = vel_d.y();
    est_.surge_mps = truth_.nu_ground[0];
    est_.sway_mps = truth_.nu_ground[1];
    est_.yaw_rate_radps = truth_.nu_ground[5];
    est_.current_x_mps = cur_d.x();
    est_.current_y_mps = cur_d.y();
    for (int i = 0; i < 4; ++i) {
        est_.pos_cov_m2[i] = 0.0;
        est_.current_cov_m2ps2[i] = 0.0;
    }
    est_.usbl_fixes_used = 0;
    est_.usbl_fixes_rejected = 0;
}

void Navigation::step_filter(double t_s) {
    const double dt = started_ ? t_s - t_last_s_ : 0.0;

    // Body velocity over ground used for dead reckoning: bottom-track when fresh; otherwise
    // water-track plus the current estimate (rotated to the body); otherwise the last velocity.
    const NavigationParams& q = params_;
    double q_rate = q.position_random_walk_m2ps;  // [m^2/s], isotropic
    const bool bottom_fresh = has_bottom_ && (t_s - bottom_t_s_) <= q.velocity_timeout_s;
    const bool water_fresh = has_water_ && (t_s - water_t_s_) <= q.velocity_timeout_s;
    const Eigen::Matrix2d Rpsi = rot2(heading_rad_);
    if (bottom_fresh) {
        bottom_lost_ = false;
        surge_mps_ = bottom_uv_[0];
        sway_mps_ = bottom_uv_[1];
        vel_d_ = Rpsi * Eigen::Vector2d(surge_mps_, sway_mps_);
        q_rate += q.dvl_bottom_sigma_mps * q.dvl_bottom_sigma_mps * q.dvl_period_s;
    } else {
        if (!bottom_lost_) {
            bottom_lost_ = true;
            bottom_lost_since_s_ = t_s;
        }
        if (water_fresh) {
            const Eigen::Vector2d c_b = Rpsi.transpose() * c_;
            surge_mps_ = water_uv_[0] + c_b.x();
            sway_mps_ = water_uv_[1] + c_b.y();
            vel_d_ = Rpsi * Eigen::Vector2d(surge_mps_, sway_mps_);
            // The current error acts as a bias: its variance contribution grows as
            // lambda_max(Pc) * T^2, whose rate is 2 lambda_max(Pc) T.
            const double lam =
                0.5 * (Pc_.trace() + std::sqrt(std::pow(Pc_(0, 0) - Pc_(1, 1), 2) + 4.0 * Pc_(0, 1) * Pc_(0, 1)));
            q_rate += q.dvl_water_sigma_mps * q.dvl_water_sigma_mps * q.dvl_period_s +
                      2.0 * lam * (t_s - bottom_lost_since_s_);
            ++stats_.dvl_water_fallback;
        } else {
            // Keep the last velocity in {D}; its uncertainty grows.
            q_rate += q.velocity_lost_sigma_mps * q.velocity_lost_sigma_mps * 1.0;
        }
    }
    const double speed2 = vel_d_.squaredNorm();
    q_rate += speed2 * q.heading_sigma_rad * q.heading_sigma_rad * q.ahrs_period_s;
    // The fixes are scaled by the run's sound-speed error and the dead reckoning is not: in the
    // frame of the fixes the vehicle moves with an extra velocity s v, a bias, taken as a random
    // walk with the same variance over the filter's memory tau: (s_sigma |v|)^2 tau.
    q_rate += speed2 * q.usbl_scale_sigma * q.usbl_scale_sigma * q.scale_drift_time_s;

    if (dt > 0.0) {
        const Eigen::Vector2d dp = vel_d_ * dt;
        const Eigen::Matrix2d dQ = Eigen::Matrix2d::Identity() * (q_rate * dt);
        p_ += dp;
        P_ += dQ;
        disp_ += dp;
        qsum_ += dQ;
        Pc_ += Eigen::Matrix2d::Identity() * (q.current_random_walk_m2ps3 * dt);
    }

    // History entry for this step (the state before this step's fixes: delayed-state reference).
    HistoryEntry& h = history_[static_cast<std::size_t>((hist_head_ + hist_count_) % kHistory)];
    h.t_s = t_s;
    h.displacement = disp_;
    h.process_cov = qsum_;
    if (hist_count_ < kHistory) {
        ++hist_count_;
    } else {
        hist_head_ = (hist_head_ + 1) % kHistory;
    }

    for (int i = 0; i < pending_count_; ++i) {
        FixPosition fp;
        if (!fix_position(pending_[static_cast<std::size_t>(i)], fp)) {
            ++stats_.usbl_stale;
            continue;
        }
        apply_fix(fp);
        if (mode_ != StationEstimate::Filtered) {
            hold_fix(fp);
        }
    }
    pending_count_ = 0;
    stats_.filter_fixes_used = fixes_used_;
    stats_.filter_fixes_rejected = fixes_rejected_;

    // The published position: the filter's, or the held fix moved by the dead reckoning since
    // its measurement time (before the first fix: the prior moved by the dead reckoning).
    // Covariance relative to the truth: the estimate's own, plus (once fixes are in) the
    // systematic error of the fixes at that position, which no fix averages out.
    Eigen::Vector2d pos = p_;
    Eigen::Matrix2d pos_cov = fixes_used_ > 0 ? symmetrised(P_ + systematic_cov(p_)) : P_;
    if (mode_ != StationEstimate::Filtered) {
        pos = held_p_ + (disp_ - held_disp_);
        pos_cov = symmetrised(held_P_ + (qsum_ - held_qsum_));
        if (held_) {
            pos_cov = symmetrised(pos_cov + systematic_cov(pos));
        }
    }
    est_.x_m = pos.x();
    est_.y_m = pos.y();
    est_.z_m = depth_m_;
    est_.heading_rad = heading_rad_;
    est_.vel_x_mps = vel_d_.x();
    est_.vel_y_mps = vel_d_.y();
    est_.surge_mps = surge_mps_;
    est_.sway_mps = sway_mps_;
    est_.yaw_rate_radps = yaw_rate_radps_;
    est_.current_x_mps = c_.x();
    est_.current_y_mps = c_.y();
    est_.pos_cov_m2[0] = pos_cov(0, 0);
    est_.pos_cov_m2[1] = pos_cov(0, 1);
    est_.pos_cov_m2[2] = pos_cov(1, 0);
    est_.pos_cov_m2[3] = pos_cov(1, 1);
    // The current is measured with the biased heading too: rotated by b (error b J c).
    const Eigen::Vector2d jc(-c_.y(), c_.x());
    const Eigen::Matrix2d cur_cov =
        symmetrised(Pc_ + (params_.heading_bias_sigma_rad * params_.heading_bias_sigma_rad) * (jc * jc.transpose()));
    est_.current_cov_m2ps2[0] = cur_cov(0, 0);
    est_.current_cov_m2ps2[1] = cur_cov(0, 1);
    est_.current_cov_m2ps2[2] = cur_cov(1, 0);
    est_.current_cov_m2ps2[3] = cur_cov(1, 1);
    if (mode_ == StationEstimate::Filtered) {
        est_.usbl_fixes_used = fixes_used_;
        est_.usbl_fixes_rejected = fixes_rejected_;
    } else {
        est_.usbl_fixes_used = stats_.held_fixes_used;
        est_.usbl_fixes_rejected = stats_.held_fixes_rejected;
    }
}

bool Navigation::heading_at(double t_s, double& heading) const noexcept {
    // Nearest AHRS sample within one and a half periods of t_s.
    double best = 1.5 * params_.ahrs_period_s;
    bool found = false;
    for (int i = head_count_ - 1; i >= 0; --i) {
        const HeadingEntry& e = headings_[static_cast<std::size_t>((head_head_ + i) % kHeadings)];
        const double d = std::fabs(e.t_s - t_s);
        if (d <= best) {
            best = d;
            heading = e.heading_rad;
            found = true;
        }
        if (e.t_s < t_s - best) {
            break;  // entries are in time order: older ones only get farther
        }
    }
    return found;
}

bool Navigation::history_at(double t_s, const HistoryEntry*& entry) const noexcept {
    if (hist_count_ == 0) {
        return false;
    }
    const HistoryEntry& newest = history_[static_cast<std::size_t>((hist_head_ + hist_count_ - 1) % kHistory)];
    if (t_s >= newest.t_s) {
        entry = &newest;
        return true;
    }
    const HistoryEntry& oldest = history_[static_cast<std::size_t>(hist_head_)];
    if (t_s < oldest.t_s || newest.t_s - t_s > params_.history_max_age_s) {
        return false;
    }
    // Last entry at or before t_s (entries are in time order; search back from the newest).
    for (int i = hist_count_ - 1; i >= 0; --i) {
        const HistoryEntry& e = history_[static_cast<std::size_t>((hist_head_ + i) % kHistory)];
        if (e.t_s <= t_s + 1e-9) {
            entry = &e;
            return true;
        }
    }
    return false;
}

Eigen::Matrix2d Navigation::systematic_cov(const Eigen::Vector2d& p) const noexcept {
    // Errors that are the same for every fix of a run. The heading bias b ~ N(0, sb^2) rotates
    // every fix about the station: error (R(b) - I) p, whose second moment is
    // E[sin^2 b] (J p)(J p)^T + E[(1 - cos b)^2] p p^T with E[sin^2 b] = (1 - e^(-2 sb^2)) / 2 and
    // E[(1 - cos b)^2] = 3/2 - 2 e^(-sb^2 / 2) + e^(-2 sb^2) / 2 (about 3/4 sb^4). The sound-speed
    // error scales it: error s p with s ~ N(0, ss^2).
    const double v = params_.heading_bias_sigma_rad * params_.heading_bias_sigma_rad;
    const double e_sin2 = 0.5 * (1.0 - std::exp(-2.0 * v));
    const double e_cos2 = 1.5 - 2.0 * std::exp(-0.5 * v) + 0.5 * std::exp(-2.0 * v);
    // p is taken from the transponder, about which the errors rotate and scale the fixes.
    const Eigen::Vector2d pt = p - Eigen::Vector2d(params_.transponder_x_m, params_.transponder_y_m);
    const Eigen::Vector2d jp(-pt.y(), pt.x());
    return e_sin2 * (jp * jp.transpose()) +
           (e_cos2 + params_.usbl_scale_sigma * params_.usbl_scale_sigma) * (pt * pt.transpose());
}

bool Navigation::fix_position(const dock::usbl_fix_t& fix, FixPosition& out) const noexcept {
    const double t_m = static_cast<double>(fix.utime_measured) / kUsPerS;
    const HistoryEntry* then = nullptr;
    double psi_m = 0.0;
    if (!history_at(t_m, then) || !heading_at(t_m, psi_m)) {
        return false;
    }
    // Fix -> vehicle position (CG) in {D} at t_m. The fix is the transponder relative to the
    // transceiver (body frame); the transceiver sits at the lever arm l from the CG, so the
    // station relative to the CG is fix + l and p = -R(psi_m) (fix + l) (horizontal part).
    const NavigationParams& q = params_;
    const Eigen::Vector2d rel_t(fix.station_rel_x_m, fix.station_rel_y_m);
    const Eigen::Vector2d rel_b = rel_t + Eigen::Vector2d(q.usbl_lever_arm_x_m, q.usbl_lever_arm_y_m);
    const Eigen::Matrix2d Rpsi = rot2(psi_m);
    out.z = -(Rpsi * rel_b);
    if (q.transponder_x_m != 0.0 || q.transponder_y_m != 0.0) {
        out.z += Eigen::Vector2d(q.transponder_x_m, q.transponder_y_m);  // the transponder's place on the station
    }

    // Measurement covariance (Tong's per-axis model, linearised): the time-of-flight term moves
    // both axes along the line of sight, sigma_R u u^T with u = fix / R; the phase term adds
    // (R sigma_a)^2 to each axis independently; the white heading noise rotates the whole vector
    // (its lever arm included) by sigma_psi. The run's heading bias and sound-speed scale are
    // not in R: they are the same for every fix of a run (see systematic_cov).
    const double r = std::max(fix.range_m, 1e-6);
    const Eigen::Vector2d u = rel_t / r;
    const double range_var = q.usbl_range_sigma_m * q.usbl_range_sigma_m + std::pow(r * q.usbl_fraction_sigma, 2);
    const Eigen::Matrix2d Sb =
        range_var * (u * u.transpose()) + Eigen::Matrix2d::Identity() * std::pow(r * q.usbl_axis_sigma, 2);
    const Eigen::Vector2d jz(-out.z.y(), out.z.x());  // J z: the direction a heading error moves z
    Eigen::Matrix2d Rm =
        Rpsi * Sb * Rpsi.transpose() + (q.heading_sigma_rad * q.heading_sigma_rad) * (jz * jz.transpose());
    Rm(0, 0) = std::max(Rm(0, 0), kMinVariance);
    Rm(1, 1) = std::max(Rm(1, 1), kMinVariance);
    out.R = symmetrised(Rm);
    out.t_m_s = t_m;
    out.then = then;
    return true;
}

void Navigation::apply_fix(const FixPosition& fp) {
    const HistoryEntry* then = fp.then;
    const Eigen::Vector2d& z = fp.z;
    const Eigen::Matrix2d& Rm = fp.R;
    const NavigationParams& q = params_;

    // Delayed-state correction. The dead-reckoning model is p(t) = p(t_m) + D(t) - D(t_m) with
    // additive noise Q(t) - Q(t_m), so p(t_m) = p - dD, Cov(p(t_m)) = P - dQ, and the cross
    // covariance of p and p(t_m) is P - dQ as well (exact when no fix was applied in between).
    const Eigen::Vector2d dD = disp_ - then->displacement;
    const Eigen::Matrix2d dQ = qsum_ - then->process_cov;
    Eigen::Matrix2d Pm = P_ - dQ;
    if (!positive_definite(Pm)) {
        Pm = P_;
    }
    const Eigen::Vector2d nu = z - (p_ - dD);
    const Eigen::Matrix2d S = Pm + Rm;
    const Eigen::Matrix2d Sinv = S.inverse();
    const double nis = nu.dot(Sinv * nu);
    stats_.last_usbl_nis = nis;
    if (!std::isfinite(nis)) {
        ++stats_.inputs_rejected;
        return;
    }
    if (nis > gate_) {
        ++consecutive_rejects_;
        if (consecutive_rejects_ < q.reinit_after_rejections) {
            ++fixes_rejected_;
            return;
        }
        // The filter has lost the vehicle (or the prior was wrong): restart from this fix.
        p_ = z + dD;
        P_ = symmetrised(Rm + dQ);
        consecutive_rejects_ = 0;
        ++fixes_used_;
        ++stats_.usbl_reinit;
        return;
    }
    consecutive_rejects_ = 0;
    const Eigen::Matrix2d K = Pm * Sinv;
    p_ += K * nu;
    P_ = symmetrised(P_ - K * Pm);
    ++fixes_used_;
}

void Navigation::hold_fix(const FixPosition& fp) {
    if (held_ && fp.t_m_s < held_t_s_) {
        ++stats_.usbl_stale;  // measured before the fix already held
        return;
    }
    const HistoryEntry* then = fp.then;
    if (mode_ == StationEstimate::FixesGated) {
        // Gate against the held fix (or the prior) moved by the dead reckoning to t_m.
        const Eigen::Vector2d pred = held_p_ + (then->displacement - held_disp_);
        const Eigen::Matrix2d Ppred = held_P_ + (then->process_cov - held_qsum_);
        const Eigen::Vector2d nu = fp.z - pred;
        const double nis = nu.dot((Ppred + fp.R).inverse() * nu);
        stats_.last_held_nis = nis;
        if (!std::isfinite(nis)) {
            ++stats_.inputs_rejected;
            return;
        }
        if (nis > gate_) {
            ++held_consecutive_rejects_;
            if (held_consecutive_rejects_ < params_.reinit_after_rejections) {
                ++stats_.held_fixes_rejected;
                return;
            }
            ++stats_.held_reinit;  // taken below: the held estimate, not the fixes, was wrong
        }
        held_consecutive_rejects_ = 0;
    }
    held_ = true;
    held_t_s_ = fp.t_m_s;
    held_p_ = fp.z;
    held_P_ = fp.R;
    held_disp_ = then->displacement;
    held_qsum_ = then->process_cov;
    ++stats_.held_fixes_used;
}

}  // namespace sil
