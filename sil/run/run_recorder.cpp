// The run recorder: see sil/run/run_recorder.hpp and docs/sil-loop.md.
#include "sil/run/run_recorder.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sil/base/angle.hpp"
#include "sil/base/rotation.hpp"

namespace sil {

NoseSample nose_sample(const PlantTruth& t) {
    NoseSample n;
    n.t_s = t.time_s;
    for (int i = 0; i < 3; ++i) {
        n.nose_m[i] = t.nose_m[i];
        n.cg_m[i] = t.pos_m[i];
    }
    n.heading_rad = t.rpy_rad[2];
    const Eigen::Vector3d v_d =
        rot_nb(t.rpy_rad.data()) * Eigen::Vector3d(t.nu_ground[0], t.nu_ground[1], t.nu_ground[2]);
    for (int i = 0; i < 3; ++i) {
        n.vel_d_mps[i] = v_d[i];
    }
    return n;
}

bool find_crossing(double plane_x_m, const NoseSample& a, const NoseSample& b, Crossing* c) {
    if (!(a.nose_m[0] < plane_x_m && b.nose_m[0] >= plane_x_m)) {
        return false;
    }
    const double f = (plane_x_m - a.nose_m[0]) / (b.nose_m[0] - a.nose_m[0]);  // in (0, 1]
    const auto lerp = [f](double p, double q) { return p + f * (q - p); };
    c->fraction = f;
    c->t_s = lerp(a.t_s, b.t_s);
    c->x_m = plane_x_m;
    c->y_m = lerp(a.nose_m[1], b.nose_m[1]);
    c->z_m = lerp(a.nose_m[2], b.nose_m[2]);
    c->cg_x_m = lerp(a.cg_m[0], b.cg_m[0]);
    c->cg_y_m = lerp(a.cg_m[1], b.cg_m[1]);
    c->heading_rad = wrap_pi(a.heading_rad + f * wrap_pi(b.heading_rad - a.heading_rad));
    c->vel_x_mps = lerp(a.vel_d_mps[0], b.vel_d_mps[0]);
    c->vel_y_mps = lerp(a.vel_d_mps[1], b.vel_d_mps[1]);
    const double vz = lerp(a.vel_d_mps[2], b.vel_d_mps[2]);
    c->speed_mps = std::sqrt(c->vel_x_mps * c->vel_x_mps + c->vel_y_mps * c->vel_y_mps + vz * vz);
    if (std::hypot(c->vel_x_mps, c->vel_y_mps) > kStillSpeedMps) {
        c->course_rad = std::atan2(c->vel_y_mps, c->vel_x_mps);
        c->crab_rad = wrap_pi(c->heading_rad - c->course_rad);
    } else {
        c->course_rad = c->heading_rad;
        c->crab_rad = 0.0;
    }
    return true;
}

void OutcomeRules::on_mouth_crossing(double y_m, double z_m) {
    if (!mouth_crossed_) {
        mouth_crossed_ = true;
        inside_rim_ = std::hypot(y_m, z_m) <= lim_.mouth_radius_m;
    }
}

bool OutcomeRules::in_tube(double y_m, double z_m) const {
    return std::hypot(y_m, z_m) <= lim_.throat_radius_m + outcome_rules::kTubeToleranceM;
}

bool OutcomeRules::check(double t, const double cg[3], const double nose[3], int contact_count, bool at_limit,
                         Outcome* outcome) {
    using namespace outcome_rules;
    const bool finite = std::isfinite(cg[0]) && std::isfinite(cg[1]) && std::isfinite(cg[2]) &&
                        std::isfinite(nose[0]) && std::isfinite(nose[1]) && std::isfinite(nose[2]);
    if (!finite || std::hypot(cg[0], cg[1]) > kDivergedM) {
        *outcome = Outcome::Diverged;
        return true;
    }
    if (cg[0] >= 0.0 && std::hypot(cg[1], cg[2]) > lim_.mouth_radius_m) {
        *outcome = Outcome::Missed;  // the CG passed the station centre beside the station
        return true;
    }
    if (mouth_crossed_ && nose[0] < lim_.mouth_x_m - kBackOutM) {
        *outcome = Outcome::Missed;  // reached the mouth plane, then backed away from the funnel
        return true;
    }
    if (throat_crossed_) {
        const bool inside = nose[0] >= 0.0 && in_tube(nose[1], nose[2]);
        if (inside && !in_tube_) {
            in_tube_ = true;
            in_tube_since_s_ = t;
        } else if (!inside) {
            in_tube_ = false;
        }
        if (in_tube_ && t - in_tube_since_s_ >= kSettleS - 1e-9) {
            *outcome = Outcome::Docked;
            return true;
        }
    }
    if (!has_progress_ || nose[0] > best_nose_x_m_ + kStuckProgressM) {
        has_progress_ = true;
        best_nose_x_m_ = nose[0];
        progress_time_s_ = t;
    }
    if (contact_count > 0 && t - progress_time_s_ >= kStuckS - 1e-9) {
        *outcome = Outcome::Stuck;
        return true;
    }
    if (at_limit) {
        *outcome = Outcome::Timeout;
        return true;
    }
    return false;
}

RunRecorder::RunRecorder(const StationParams& station, double plant_step_s)
    : rules_([&station] {
          OutcomeLimits limits;
          limits.mouth_x_m = station.mouth_x_m;
          limits.mouth_radius_m = station.mouth_radius_m;
          limits.throat_radius_m = station.throat_radius_m;
          return limits;
      }()),
      mouth_x_m_(station.mouth_x_m), dt_s_(plant_step_s) {
    if (!(std::isfinite(plant_step_s) && plant_step_s > 0.0)) {
        throw std::invalid_argument("RunRecorder: the plant step must be finite and > 0");
    }
}

const StepCrossings& RunRecorder::on_plant_step(const PlantTruth& prev, const PlantTruth& now, bool stepped) {
    step_ = StepCrossings{};
    // Section crossings (first forward crossing of the nose; interpolated within the step) and
    // the thrusters' surge impulse between them (trapezoid, cut at the crossing fractions).
    double seg_lo = 0.0;
    double seg_hi = 1.0;
    if (stepped && prev.nose_m[0] < 0.0 && now.nose_m[0] >= mouth_x_m_) {
        const NoseSample a = nose_sample(prev);
        const NoseSample b = nose_sample(now);
        Crossing c;
        if (!rules_.mouth_crossed() && find_crossing(mouth_x_m_, a, b, &c)) {
            step_.mouth = true;
            step_.mouth_crossing = c;
            mouth_recorded_ = true;
            mouth_ = c;
            seg_lo = c.fraction;
            rules_.on_mouth_crossing(c.y_m, c.z_m);
        }
        if (rules_.mouth_crossed() && !rules_.throat_crossed() && find_crossing(0.0, a, b, &c) &&
            rules_.in_tube(c.y_m, c.z_m)) {
            step_.throat = true;
            step_.throat_crossing = c;
            throat_recorded_ = true;
            throat_ = c;
            seg_hi = c.fraction;
            rules_.on_throat_crossing();
        }
    }
    if (stepped && mouth_recorded_ && (!throat_recorded_ || step_.throat)) {
        const double f0 = prev.surge_force_n;
        const double f1 = now.surge_force_n;
        const double fa = f0 + seg_lo * (f1 - f0);
        const double fb = f0 + seg_hi * (f1 - f0);
        impulse_ns_ += 0.5 * (fa + fb) * (seg_hi - seg_lo) * dt_s_;
    }
    if (stepped) {  // the surge thrusters' effort, trapezoid over the step
        effort_ns_ += 0.5 *
                      (std::fabs(prev.thrust_n[0]) + std::fabs(prev.thrust_n[1]) + std::fabs(now.thrust_n[0]) +
                       std::fabs(now.thrust_n[1])) *
                      dt_s_;
    }
    if (now.contact_count > 0) {
        ++contact_steps_;
        peak_contact_n_ = std::max(peak_contact_n_, now.contact_force_n);
    }
    return step_;
}

bool RunRecorder::check(double t_s, const PlantTruth& now, bool at_limit, Outcome* outcome) {
    return rules_.check(t_s, now.pos_m.data(), now.nose_m.data(), now.contact_count, at_limit, outcome);
}

void RunRecorder::fill(dock::run_result_t& r) const {
    if (mouth_recorded_) {
        const Crossing& c = mouth_;
        r.mouth_crossed = 1;
        r.mouth_time_s = c.t_s;
        r.mouth_nose_x_m = c.x_m;
        r.mouth_nose_y_m = c.y_m;
        r.mouth_nose_z_m = c.z_m;
        r.mouth_cg_x_m = c.cg_x_m;
        r.mouth_cg_y_m = c.cg_y_m;
        r.mouth_heading_rad = c.heading_rad;
        r.mouth_course_rad = c.course_rad;
        r.mouth_crab_rad = c.crab_rad;
        r.mouth_speed_mps = c.speed_mps;
    }
    if (throat_recorded_) {
        const Crossing& c = throat_;
        r.throat_crossed = 1;
        r.throat_time_s = c.t_s;
        r.throat_nose_x_m = c.x_m;
        r.throat_nose_y_m = c.y_m;
        r.throat_nose_z_m = c.z_m;
        r.throat_cg_x_m = c.cg_x_m;
        r.throat_cg_y_m = c.cg_y_m;
        r.throat_heading_rad = c.heading_rad;
        r.throat_course_rad = c.course_rad;
        r.throat_crab_rad = c.crab_rad;
        r.throat_speed_mps = c.speed_mps;
    }
    r.thruster_impulse_ns = impulse_ns_;
    r.thruster_effort_ns = effort_ns_;
    r.peak_contact_force_n = peak_contact_n_;
    r.contact_steps = static_cast<std::int32_t>(std::min<std::int64_t>(contact_steps_, INT32_MAX));
}

}  // namespace sil
