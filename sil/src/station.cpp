#include "sil/station.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "sil/angle.hpp"

namespace sil {

namespace {
void require(bool ok, const std::string& what) {
    if (!ok) {
        throw std::invalid_argument("StationParams: " + what);
    }
}
bool positive(double x) { return std::isfinite(x) && x > 0.0; }
}  // namespace

void validate(const StationParams& p) {
    require(positive(p.mouth_radius_m), "mouth_radius_m must be > 0");
    require(positive(p.throat_radius_m) && p.throat_radius_m < p.mouth_radius_m,
            "throat_radius_m must be > 0 and below mouth_radius_m");
    require(std::isfinite(p.mouth_x_m) && p.mouth_x_m < 0.0, "mouth_x_m must be < 0");
    require(positive(p.tube_length_m), "tube_length_m must be > 0");
    require(positive(p.wall_thickness_m), "wall_thickness_m must be > 0");
    require(p.segments >= 8 && p.segments <= 1024, "segments must be 8..1024");
    require(std::isfinite(p.friction_mu) && p.friction_mu >= 0.0, "friction_mu must be >= 0");
    require(std::isfinite(p.bounce) && p.bounce >= 0.0 && p.bounce <= 1.0, "bounce must be 0..1");
    require(std::isfinite(p.bounce_min_vel_mps) && p.bounce_min_vel_mps >= 0.0, "bounce_min_vel_mps must be >= 0");
    require(std::isfinite(p.soft_erp) && p.soft_erp > 0.0 && p.soft_erp <= 1.0, "soft_erp must be in (0, 1]");
    require(std::isfinite(p.soft_cfm) && p.soft_cfm >= 0.0, "soft_cfm must be >= 0");
}

std::vector<std::array<double, 2>> station_profile(const StationParams& p) {
    validate(p);
    const double t = p.wall_thickness_m;
    const double xe = p.tube_length_m;
    std::vector<std::array<double, 2>> prof;
    prof.push_back({p.mouth_x_m, p.mouth_radius_m});         // mouth rim, inner edge
    prof.push_back({0.0, p.throat_radius_m});                // throat (inner cone -> tube)
    prof.push_back({xe, p.throat_radius_m});                 // back of the tube, inner
    prof.push_back({xe, p.throat_radius_m + t});             // back of the tube, outer
    prof.push_back({0.0, p.throat_radius_m + t});            // outer skin at the throat
    prof.push_back({p.mouth_x_m, p.mouth_radius_m + t});     // mouth rim, outer edge
    return prof;  // closes back to the first point across the rim annulus
}

StationGeometry::StationGeometry(const StationParams& p, dSpaceID space) : p_(p) {
    const std::vector<std::array<double, 2>> prof = station_profile(p_);
    const int n = p_.segments;
    const int k = static_cast<int>(prof.size());
    vertices_.reserve(static_cast<size_t>(3 * n * k));
    bounds_ = {1e300, 1e300, 1e300, -1e300, -1e300, -1e300};
    for (int i = 0; i < k; ++i) {
        for (int j = 0; j < n; ++j) {
            const double th = 2.0 * kPi * j / n;
            const double xyz[3] = {prof[i][0], prof[i][1] * std::cos(th), prof[i][1] * std::sin(th)};
            for (int c = 0; c < 3; ++c) {
                vertices_.push_back(xyz[c]);
                bounds_[c] = std::fmin(bounds_[c], xyz[c]);
                bounds_[3 + c] = std::fmax(bounds_[3 + c], xyz[c]);
            }
        }
    }
    // Revolving a profile segment A -> B: the triangles (A_j, B_j, A_j+1) and (B_j, B_j+1, A_j+1)
    // have the normal (B - A) x e_theta, the right-hand normal of the segment in the (x, r) plane,
    // which points out of the solid because the profile keeps the solid on its left.
    auto idx = [n](int i, int j) { return static_cast<dTriIndex>(i * n + (j % n)); };
    for (int i = 0; i < k; ++i) {
        const int a = i;
        const int b = (i + 1) % k;
        const bool a_on_axis = prof[a][1] <= 0.0;
        const bool b_on_axis = prof[b][1] <= 0.0;
        for (int j = 0; j < n; ++j) {
            if (!a_on_axis) {
                indices_.push_back(idx(a, j));
                indices_.push_back(idx(b, j));
                indices_.push_back(idx(a, j + 1));
            }
            if (!b_on_axis) {
                indices_.push_back(idx(b, j));
                indices_.push_back(idx(b, j + 1));
                indices_.push_back(idx(a, j + 1));
            }
        }
    }
    data_ = dGeomTriMeshDataCreate();
    dGeomTriMeshDataBuildDouble(data_, vertices_.data(), 3 * sizeof(double),
                                static_cast<int>(vertices_.size() / 3), indices_.data(),
                                static_cast<int>(indices_.size()), 3 * sizeof(dTriIndex));
    geom_ = dCreateTriMesh(space, data_, nullptr, nullptr, nullptr);
    // Temporal coherence off: every collision query depends only on the current poses.
    dGeomTriMeshEnableTC(geom_, dCapsuleClass, 0);
    dGeomTriMeshEnableTC(geom_, dCylinderClass, 0);
    dGeomSetPosition(geom_, 0.0, 0.0, 0.0);
    if (p_.end_stop) {
        const double side = 2.0 * (p_.throat_radius_m + p_.wall_thickness_m);
        stop_ = dCreateBox(space, p_.wall_thickness_m, side, side);
        dGeomSetPosition(stop_, p_.tube_length_m + 0.5 * p_.wall_thickness_m, 0.0, 0.0);
        bounds_[3] = std::fmax(bounds_[3], p_.tube_length_m + p_.wall_thickness_m);
    }
}

StationGeometry::~StationGeometry() {
    if (stop_ != nullptr) {
        dGeomDestroy(stop_);
    }
    if (geom_ != nullptr) {
        dGeomDestroy(geom_);
    }
    if (data_ != nullptr) {
        dGeomTriMeshDataDestroy(data_);
    }
}

}  // namespace sil
