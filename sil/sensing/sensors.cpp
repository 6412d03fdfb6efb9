// Sensor models (see sensors.hpp and docs/sensing.md).
#include "sil/sensing/sensors.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/Dense>

#include "sil/base/param_check.hpp"
#include "sil/base/rotation.hpp"
#include "sil/base/sim_time.hpp"
#include "sil/sensing/seed.hpp"

namespace sil {

namespace {

const ParamCheck require{"sensor parameters"};

std::int64_t period_steps(double rate_hz, double dt_s, const char* name) {
    const double n = 1.0 / (rate_hz * dt_s);
    const double n_round = std::round(n);
    if (!(n_round >= 1.0) || std::fabs(n - n_round) > 1e-6 * n_round) {
        throw std::invalid_argument(std::string("sensor suite: ") + name + " rate " + std::to_string(rate_hz) +
                                    " Hz is not 1 / (n * dt) for a whole n >= 1 with dt = " + std::to_string(dt_s) +
                                    " s");
    }
    return static_cast<std::int64_t>(n_round);
}

}  // namespace

bool truth_is_finite(const SensorTruth& t) noexcept {
    bool ok = std::isfinite(t.time_s);
    for (int i = 0; i < 3; ++i) {
        ok = ok && std::isfinite(t.pos_m[i]) && std::isfinite(t.rpy_rad[i]);
    }
    for (int i = 0; i < 6; ++i) {
        ok = ok && std::isfinite(t.nu_ground[i]) && std::isfinite(t.nu_water[i]);
    }
    return ok;
}

SensorParams default_sensor_params() { return SensorParams{}; }

void validate_sensor_params(const SensorParams& p) {
    const UsblParams& u = p.usbl;
    require.positive(u.rate_hz, "usbl.rate_hz");
    require.positive(u.carrier_hz, "usbl.carrier_hz");
    require.positive(u.baseline_m, "usbl.baseline_m");
    require.nonnegative(u.tof_sigma_s, "usbl.tof_sigma_s");
    require.nonnegative(u.phase_sigma_rad, "usbl.phase_sigma_rad");
    require(std::isfinite(u.baseline_error_m) && std::fabs(u.baseline_error_m) < 0.5 * u.baseline_m,
            "usbl.baseline_error_m must be finite and smaller than half of usbl.baseline_m in magnitude");
    require.positive(u.sound_speed_mps, "usbl.sound_speed_mps");
    require(std::isfinite(u.sound_speed_sigma_mps) && u.sound_speed_sigma_mps >= 0.0 &&
                u.sound_speed_sigma_mps < 0.05 * u.sound_speed_mps,
            "usbl.sound_speed_sigma_mps must be in [0, 5 % of usbl.sound_speed_mps)");
    require.nonnegative(u.depth_sigma_m, "usbl.depth_sigma_m");
    for (int i = 0; i < 3; ++i) {
        require(std::isfinite(u.lever_arm_m[i]) && std::fabs(u.lever_arm_m[i]) <= 10.0,
                "usbl.lever_arm_m components must be finite and within 10 m");
    }
    require.nonnegative(u.min_range_m, "usbl.min_range_m");
    require.positive(u.max_range_m, "usbl.max_range_m");
    require(u.max_range_m > u.min_range_m, "usbl.max_range_m must exceed usbl.min_range_m");
    require.probability(u.dropout_prob_base, "usbl.dropout_prob_base");
    require.nonnegative(u.dropout_prob_per_m, "usbl.dropout_prob_per_m");
    require.probability(u.outlier_prob, "usbl.outlier_prob");
    require.nonnegative(u.outlier_range_min_m, "usbl.outlier_range_min_m");
    require.nonnegative(u.outlier_range_max_m, "usbl.outlier_range_max_m");
    require(u.outlier_range_max_m >= u.outlier_range_min_m,
            "usbl.outlier_range_max_m must be >= usbl.outlier_range_min_m");
    require.nonnegative(u.outlier_bearing_min_rad, "usbl.outlier_bearing_min_rad");
    require.nonnegative(u.outlier_bearing_max_rad, "usbl.outlier_bearing_max_rad");
    require(u.outlier_bearing_max_rad >= u.outlier_bearing_min_rad && u.outlier_bearing_max_rad <= kPi,
            "usbl.outlier_bearing_max_rad must be in [usbl.outlier_bearing_min_rad, pi]");
    require(u.model == static_cast<int>(UsblModelKind::Tong) || u.model == static_cast<int>(UsblModelKind::Stonefish),
            "usbl.model must be 0 (tong) or 1 (stonefish)");
    for (int i = 0; i < 3; ++i) {
        require(std::isfinite(u.transponder_m[i]) && std::fabs(u.transponder_m[i]) <= 100.0,
                "usbl.transponder_m components must be finite and within 100 m of the station centre");
    }
    const double half_pi = 0.5 * kPi;
    require(std::isfinite(u.min_elevation_rad) && std::isfinite(u.max_elevation_rad) &&
                u.min_elevation_rad >= -half_pi && u.max_elevation_rad <= half_pi &&
                u.min_elevation_rad <= u.max_elevation_rad,
            "usbl.min_elevation_rad <= usbl.max_elevation_rad, both in [-pi/2, pi/2]");
    require(std::isfinite(u.transponder_min_elevation_rad) && std::isfinite(u.transponder_max_elevation_rad) &&
                u.transponder_min_elevation_rad >= -half_pi && u.transponder_max_elevation_rad <= half_pi &&
                u.transponder_min_elevation_rad <= u.transponder_max_elevation_rad,
            "usbl.transponder_min_elevation_rad <= usbl.transponder_max_elevation_rad, both in [-pi/2, pi/2]");
    const UsblStonefishParams& f = u.stonefish;
    require.positive(f.carrier_hz, "usbl.sf_carrier_hz");
    require.positive(f.baseline_m, "usbl.sf_baseline_m");
    require.nonnegative(f.tof_sigma, "usbl.sf_tof_sigma");
    require.nonnegative(f.sound_velocity_sigma, "usbl.sf_sound_velocity_sigma");
    require.nonnegative(f.phase_sigma_rad, "usbl.sf_phase_sigma_rad");
    require(std::isfinite(f.baseline_error_m) && std::fabs(f.baseline_error_m) < f.baseline_m,
            "usbl.sf_baseline_error_m must be finite and smaller than usbl.sf_baseline_m in magnitude");
    require.nonnegative(f.depth_sigma_m, "usbl.sf_depth_sigma_m");
    require(f.noise_units == static_cast<int>(StonefishNoiseUnits::Code) ||
                f.noise_units == static_cast<int>(StonefishNoiseUnits::Header),
            "usbl.sf_noise_units must be 0 (code) or 1 (header)");
    const DvlParams& d = p.dvl;
    require.positive(d.rate_hz, "dvl.rate_hz");
    require.nonnegative(d.bottom_sigma_mps, "dvl.bottom_sigma_mps");
    require.nonnegative(d.water_sigma_mps, "dvl.water_sigma_mps");
    require.nonnegative(d.altitude_sigma_m, "dvl.altitude_sigma_m");
    require.nonnegative(d.min_altitude_m, "dvl.min_altitude_m");
    require.positive(d.max_altitude_m, "dvl.max_altitude_m");
    require(d.max_altitude_m > d.min_altitude_m, "dvl.max_altitude_m must exceed dvl.min_altitude_m");
    require(std::isfinite(d.seabed_depth_m), "dvl.seabed_depth_m must be finite");
    const AhrsDepthParams& a = p.ahrs_depth;
    require.positive(a.rate_hz, "ahrs_depth.rate_hz");
    require.nonnegative(a.heading_sigma_rad, "ahrs_depth.heading_sigma_rad");
    require(std::isfinite(a.heading_bias_sigma_rad) && a.heading_bias_sigma_rad >= 0.0 &&
                a.heading_bias_sigma_rad <= 0.2,
            "ahrs_depth.heading_bias_sigma_rad must be in [0, 0.2] rad");
    require.nonnegative(a.yaw_rate_sigma_radps, "ahrs_depth.yaw_rate_sigma_radps");
    require.nonnegative(a.depth_sigma_m, "ahrs_depth.depth_sigma_m");
}

// ---------------------------------------------------------------------------------------- USBL

UsblModel::UsblModel(const UsblParams& params, std::uint64_t run_seed) : params_(params), rng_(run_seed, stream::usbl) {
    SensorParams all;
    all.usbl = params;
    validate_sensor_params(all);
    reseed(run_seed);
}

void UsblModel::reseed(std::uint64_t run_seed) noexcept {
    rng_.reseed(run_seed, stream::usbl);
    stats_ = UsblStats{};
    // One draw per run on its own stream, so the per-ping draws are the same whatever sigma is.
    Rng rc(run_seed, stream::sound_speed);
    device_c_ = params_.sound_speed_mps + params_.sound_speed_sigma_mps * rc.normal();
}

double UsblModel::dropout_prob_at(double range_m) const noexcept {
    const double p = params_.dropout_prob_base + params_.dropout_prob_per_m * range_m;
    return p < 0.0 ? 0.0 : (p > 1.0 ? 1.0 : p);
}

double UsblModel::range_sigma_m() const noexcept { return 0.5 * device_c_ * params_.tof_sigma_s; }

double UsblModel::axis_sigma() const noexcept {
    const double d_dev = params_.baseline_m + params_.baseline_error_m;
    return (device_c_ / params_.carrier_hz) * params_.phase_sigma_rad / (2.0 * kPi * d_dev);
}

double UsblModel::cosine_scale() const noexcept {
    return range_scale() * params_.baseline_m / (params_.baseline_m + params_.baseline_error_m);
}

namespace {

// Elevation of vector v above the horizontal plane of its frame (z down: up is -z) [rad].
double elevation_of(double x, double y, double z) { return std::atan2(-z, std::hypot(x, y)); }

}  // namespace

bool UsblModel::in_view(const SensorTruth& truth) const noexcept {
    const Eigen::Matrix3d Rnb = rot_nb(truth.rpy_rad);
    const Eigen::Vector3d lever(params_.lever_arm_m[0], params_.lever_arm_m[1], params_.lever_arm_m[2]);
    const Eigen::Vector3d p(truth.pos_m[0], truth.pos_m[1], truth.pos_m[2]);
    const Eigen::Vector3d t(params_.transponder_m[0], params_.transponder_m[1], params_.transponder_m[2]);
    const Eigen::Vector3d rel_d = t - (p + Rnb * lever);  // transceiver -> transponder, {D}
    const Eigen::Vector3d rel_b = Rnb.transpose() * rel_d;
    const double e_b = elevation_of(rel_b.x(), rel_b.y(), rel_b.z());
    const double e_t = elevation_of(-rel_d.x(), -rel_d.y(), -rel_d.z());
    return e_b >= params_.min_elevation_rad && e_b <= params_.max_elevation_rad &&
           e_t >= params_.transponder_min_elevation_rad && e_t <= params_.transponder_max_elevation_rad;
}

bool UsblModel::geometry(const SensorTruth& truth, const LineOfSight* los, double rel[3], double* range) noexcept {
    // The transponder T seen from the transceiver (at the lever arm l from the CG), in the body
    // frame: r_b = R_nb^T (T - p) - l. (For T = 0 exactly the expression of the previous model.)
    const Eigen::Matrix3d Rnb = rot_nb(truth.rpy_rad);
    const Eigen::Vector3d lever(params_.lever_arm_m[0], params_.lever_arm_m[1], params_.lever_arm_m[2]);
    const Eigen::Vector3d rel_d(params_.transponder_m[0] - truth.pos_m[0], params_.transponder_m[1] - truth.pos_m[1],
                                params_.transponder_m[2] - truth.pos_m[2]);
    const Eigen::Vector3d rel_b = Rnb.transpose() * rel_d - lever;
    *range = rel_b.norm();
    for (int i = 0; i < 3; ++i) {
        rel[i] = rel_b[i];
    }
    if (*range < params_.min_range_m || *range > params_.max_range_m) {
        return false;
    }
    if (!in_view(truth)) {
        ++stats_.out_of_view;
        return false;
    }
    if (params_.occlusion && los != nullptr) {
        const Eigen::Vector3d a = Eigen::Vector3d(truth.pos_m[0], truth.pos_m[1], truth.pos_m[2]) + Rnb * lever;
        const double pa[3] = {a.x(), a.y(), a.z()};
        if (!los->clear(pa, params_.transponder_m)) {
            ++stats_.occluded;
            return false;
        }
    }
    return true;
}

bool UsblModel::measure(double t_s, const SensorTruth& truth, dock::usbl_fix_t& fix, const LineOfSight* los) noexcept {
    return params_.model == static_cast<int>(UsblModelKind::Stonefish) ? measure_stonefish(t_s, truth, fix, los)
                                                                       : measure_tong(t_s, truth, fix, los);
}

bool UsblModel::measure_tong(double t_s, const SensorTruth& truth, dock::usbl_fix_t& fix,
                             const LineOfSight* los) noexcept {
    // Fixed number of draws per ping, whatever the branch: 2 uniforms (dropout, outlier),
    // 5 normals (time of flight, phase x, phase y, depth at each end), 4 uniforms (outlier
    // magnitudes and signs).
    const double u_drop = rng_.uniform();
    const double u_out = rng_.uniform();
    const double n_t = rng_.normal();
    const double n_px = rng_.normal();
    const double n_py = rng_.normal();
    const double n_z1 = rng_.normal();
    const double n_z2 = rng_.normal();
    const double u_or = rng_.uniform();
    const double u_ob = rng_.uniform();
    const double u_sr = rng_.uniform();
    const double u_sb = rng_.uniform();
    ++stats_.pings;

    double rel[3] = {0.0, 0.0, 0.0};
    double range = 0.0;
    if (!std::isfinite(t_s) || !truth_is_finite(truth) || !geometry(truth, los, rel, &range) ||
        u_drop < dropout_prob_at(range)) {
        ++stats_.dropouts;
        return false;
    }
    const Eigen::Vector3d rel_b(rel[0], rel[1], rel[2]);
    // Tong's per-axis model. The device measures the two-way time of flight t = 2 R / c and, per
    // horizontal array axis i, the phase difference phi_i = 2 pi d cos(theta_i) f / c across its
    // pair; it converts both with its own sound speed c_dev and spacing d_dev:
    //   R_m = c_dev (t + dt) / 2,   cos_m,i = c_dev (phi_i + dphi_i) / (2 pi f d_dev),
    //   x_i = R_m cos_m,i.
    const double f = params_.carrier_hz;
    const double d_dev = params_.baseline_m + params_.baseline_error_m;
    const double t_tof = 2.0 * range / params_.sound_speed_mps;
    double r_m = 0.5 * device_c_ * (t_tof + params_.tof_sigma_s * n_t);
    const double phi_x = 2.0 * kPi * params_.baseline_m * (rel_b.x() / range) * f / params_.sound_speed_mps;
    const double phi_y = 2.0 * kPi * params_.baseline_m * (rel_b.y() / range) * f / params_.sound_speed_mps;
    const double cos_x = device_c_ * (phi_x + params_.phase_sigma_rad * n_px) / (2.0 * kPi * f * d_dev);
    const double cos_y = device_c_ * (phi_y + params_.phase_sigma_rad * n_py) / (2.0 * kPi * f * d_dev);
    double x_m = r_m * cos_x;
    double y_m = r_m * cos_y;
    // Vertical coordinate from the two ends' depth sensors (as Stonefish does), not acoustics.
    const double z_m = rel_b.z() + params_.depth_sigma_m * (n_z1 - n_z2);

    const bool outlier = u_out < params_.outlier_prob;
    if (outlier) {
        // Our addition (not in the survey's model): a gross range and bearing error.
        const double er =
            params_.outlier_range_min_m + (params_.outlier_range_max_m - params_.outlier_range_min_m) * u_or;
        const double eb = params_.outlier_bearing_min_rad +
                          (params_.outlier_bearing_max_rad - params_.outlier_bearing_min_rad) * u_ob;
        const double r_out = std::fabs(r_m + (u_sr < 0.5 ? -er : er));
        const double scale = r_m > 0.0 ? r_out / r_m : 1.0;
        const double a = (u_sb < 0.5 ? -eb : eb);
        const double xr = scale * (std::cos(a) * x_m - std::sin(a) * y_m);
        const double yr = scale * (std::sin(a) * x_m + std::cos(a) * y_m);
        x_m = xr;
        y_m = yr;
        r_m = r_out;
        ++stats_.outliers;
    }
    r_m = std::fabs(r_m);  // a slant range is never negative

    fix.utime_measured = to_utime(t_s);
    fix.utime = to_utime(t_s + t_tof);
    fix.range_m = r_m;
    fix.bearing_rad = wrap_pi(std::atan2(y_m, x_m));
    fix.elevation_rad = std::atan2(z_m, std::hypot(x_m, y_m));
    fix.station_rel_x_m = x_m;
    fix.station_rel_y_m = y_m;
    fix.station_rel_z_m = z_m;
    fix.is_outlier = outlier ? 1 : 0;
    return true;
}

bool UsblModel::measure_stonefish(double t_s, const SensorTruth& truth, dock::usbl_fix_t& fix,
                                  const LineOfSight* los) noexcept {
    // Eight normals per ping, whatever the branch: per horizontal axis the time-of-flight, the
    // sound-velocity and the phase draws (its code draws each anew for each axis), then the two
    // ends' depth noise.
    double n[8];
    for (double& v : n) {
        v = rng_.normal();
    }
    ++stats_.pings;
    double rel[3] = {0.0, 0.0, 0.0};
    double range = 0.0;
    if (!std::isfinite(t_s) || !truth_is_finite(truth) || !geometry(truth, los, rel, &range)) {
        ++stats_.dropouts;
        return false;
    }
    // Stonefish's USBLReal::CalcModel, per axis i with theta_i the angle between the line of sight
    // and the device's axis i, R the true slant range:
    //   x_i = R cos(theta_i) (1 + a_i) + R (c / f) sigma_phi n_phi,i / (2 pi d),
    //   a_i = sigma_t n_t,i + sigma_sv n_sv,i - e_d / d        (its code: the figures as fractions)
    //   a_i = (c / (2 R)) sigma_t n_t,i + sigma_sv n_sv,i / c - e_d / d   (its header's units)
    const UsblStonefishParams& q = params_.stonefish;
    const double c = params_.sound_speed_mps;
    const bool header = q.noise_units == static_cast<int>(StonefishNoiseUnits::Header);
    const double k_t = header ? c / (2.0 * range) : 1.0;
    const double k_sv = header ? 1.0 / c : 1.0;
    const double phase = range * (c / q.carrier_hz) * q.phase_sigma_rad / (2.0 * kPi * q.baseline_m);
    double xy[2];
    for (int i = 0; i < 2; ++i) {
        const double a = k_t * q.tof_sigma * n[3 * i] + k_sv * q.sound_velocity_sigma * n[3 * i + 1] -
                         q.baseline_error_m / q.baseline_m;
        xy[i] = rel[i] * (1.0 + a) + phase * n[3 * i + 2];
    }
    const double z_m = rel[2] + q.depth_sigma_m * (n[6] - n[7]);
    const double t_tof = 2.0 * range / c;
    fix.utime_measured = to_utime(t_s);
    fix.utime = to_utime(t_s + t_tof);
    fix.range_m = range;  // its code reports the travelled distance's half, without noise
    fix.bearing_rad = wrap_pi(std::atan2(xy[1], xy[0]));
    fix.elevation_rad = std::atan2(z_m, std::hypot(xy[0], xy[1]));
    fix.station_rel_x_m = xy[0];
    fix.station_rel_y_m = xy[1];
    fix.station_rel_z_m = z_m;
    fix.is_outlier = 0;
    return true;
}

// ----------------------------------------------------------------------------------------- DVL

DvlModel::DvlModel(const DvlParams& params, std::uint64_t run_seed) : params_(params), rng_(run_seed, stream::dvl) {
    SensorParams all;
    all.dvl = params;
    validate_sensor_params(all);
}

void DvlModel::reseed(std::uint64_t run_seed) noexcept { rng_.reseed(run_seed, stream::dvl); }

void DvlModel::measure(double t_s, const SensorTruth& truth, dock::dvl_t& msg) noexcept {
    double n[7];
    for (double& v : n) {
        v = rng_.normal();
    }
    msg.utime = std::isfinite(t_s) ? to_utime(t_s) : 0;
    if (!std::isfinite(t_s) || !truth_is_finite(truth)) {
        msg.bottom_valid = 0;
        msg.water_valid = 0;
        for (int i = 0; i < 3; ++i) {
            msg.bottom_vel_mps[i] = 0.0;
            msg.water_vel_mps[i] = 0.0;
        }
        msg.altitude_m = 0.0;
        return;
    }
    // Flat seabed, DVL at the CG looking down: altitude = seabed depth - vehicle depth.
    const double altitude = params_.seabed_depth_m - truth.pos_m[2];
    const bool lock = altitude >= params_.min_altitude_m && altitude <= params_.max_altitude_m;
    msg.bottom_valid = lock ? 1 : 0;
    msg.water_valid = 1;
    for (int i = 0; i < 3; ++i) {
        msg.bottom_vel_mps[i] = lock ? truth.nu_ground[i] + params_.bottom_sigma_mps * n[i] : 0.0;
        msg.water_vel_mps[i] = truth.nu_water[i] + params_.water_sigma_mps * n[3 + i];
    }
    msg.altitude_m = lock ? altitude + params_.altitude_sigma_m * n[6] : 0.0;
}

// ---------------------------------------------------------------------------------- AHRS/depth

AhrsDepthModel::AhrsDepthModel(const AhrsDepthParams& params, std::uint64_t run_seed)
    : params_(params), rng_(run_seed, stream::ahrs_depth) {
    SensorParams all;
    all.ahrs_depth = params;
    validate_sensor_params(all);
    reseed(run_seed);
}

void AhrsDepthModel::reseed(std::uint64_t run_seed) noexcept {
    rng_.reseed(run_seed, stream::ahrs_depth);
    Rng rb(run_seed, stream::heading_bias);
    bias_ = params_.heading_bias_sigma_rad * rb.normal();
}

bool AhrsDepthModel::measure(double t_s, const SensorTruth& truth, dock::ahrs_depth_t& msg) noexcept {
    const double n_h = rng_.normal();
    const double n_r = rng_.normal();
    const double n_d = rng_.normal();
    if (!std::isfinite(t_s) || !truth_is_finite(truth)) {
        return false;
    }
    msg.utime = to_utime(t_s);
    msg.heading_rad = wrap_pi(truth.rpy_rad[2] + bias_ + params_.heading_sigma_rad * n_h);
    msg.yaw_rate_radps = truth.nu_ground[5] + params_.yaw_rate_sigma_radps * n_r;
    msg.depth_m = truth.pos_m[2] + params_.depth_sigma_m * n_d;
    return true;
}

// ---------------------------------------------------------------------------------------- suite

SensorSuite::SensorSuite(const SensorParams& params, double dt_s, std::uint64_t run_seed)
    : params_(params), dt_s_(dt_s), usbl_period_(0), dvl_period_(0), ahrs_period_(0), usbl_(params.usbl, run_seed),
      dvl_(params.dvl, run_seed), ahrs_(params.ahrs_depth, run_seed) {
    validate_sensor_params(params);
    if (!(std::isfinite(dt_s) && dt_s > 0.0)) {
        throw std::invalid_argument("sensor suite: dt_s must be finite and > 0 (got " + std::to_string(dt_s) + ")");
    }
    usbl_period_ = period_steps(params.usbl.rate_hz, dt_s, "USBL");
    dvl_period_ = period_steps(params.dvl.rate_hz, dt_s, "DVL");
    ahrs_period_ = period_steps(params.ahrs_depth.rate_hz, dt_s, "AHRS/depth");
    reset(run_seed);
}

void SensorSuite::reset(std::uint64_t run_seed) noexcept {
    usbl_.reseed(run_seed);
    dvl_.reseed(run_seed);
    ahrs_.reseed(run_seed);
    step_index_ = 0;
    last_t_s_ = -INFINITY;
    in_flight_head_ = 0;
    in_flight_count_ = 0;
    overflow_ = 0;
    out_ = SensorOutputs{};
}

const SensorOutputs& SensorSuite::step(double t_s, const SensorTruth& truth) {
    if (!std::isfinite(t_s) || t_s < last_t_s_) {
        throw std::invalid_argument("sensor suite: step time " + std::to_string(t_s) +
                                    " s is not finite or earlier than the previous step " + std::to_string(last_t_s_) +
                                    " s");
    }
    last_t_s_ = t_s;
    out_.has_usbl = false;
    out_.has_dvl = false;
    out_.has_ahrs_depth = false;

    if (step_index_ % ahrs_period_ == 0) {
        out_.has_ahrs_depth = ahrs_.measure(t_s, truth, out_.ahrs_depth);
    }
    if (step_index_ % dvl_period_ == 0) {
        dvl_.measure(t_s, truth, out_.dvl);
        out_.has_dvl = true;
    }
    if (step_index_ % usbl_period_ == 0) {
        dock::usbl_fix_t fix{};
        if (usbl_.measure(t_s, truth, fix, los_)) {
            if (in_flight_count_ < kMaxInFlight) {
                in_flight_[(in_flight_head_ + in_flight_count_) % kMaxInFlight] = fix;
                ++in_flight_count_;
            } else {
                ++overflow_;
            }
        }
    }
    // Deliver the oldest fix whose travel time has elapsed (pings are in time order and the
    // travel time changes by far less than a ping period, so the queue stays time ordered).
    if (in_flight_count_ > 0 && in_flight_[in_flight_head_].utime <= to_utime(t_s)) {
        out_.usbl = in_flight_[in_flight_head_];
        out_.has_usbl = true;
        in_flight_head_ = (in_flight_head_ + 1) % kMaxInFlight;
        --in_flight_count_;
    }
    ++step_index_;
    return out_;
}

}  // namespace sil
