#include "sil/plant/station.hpp"

#include <cmath>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "sil/base/angle.hpp"
#include "sil/base/param_check.hpp"

namespace sil {

namespace {
const ParamCheck require{"StationParams"};

// Distance from (x, r) to a closed polygon in the half-plane (0 inside it).
double polygon_distance(const std::vector<std::array<double, 2>>& poly, double x, double r) {
    double d2 = 1e300;
    bool inside = false;
    const size_t n = poly.size();
    for (size_t i = 0; i < n; ++i) {
        const std::array<double, 2>& a = poly[i];
        const std::array<double, 2>& b = poly[(i + 1) % n];
        const double ex = b[0] - a[0], er = b[1] - a[1];
        double t = ((x - a[0]) * ex + (r - a[1]) * er) / (ex * ex + er * er);
        t = t < 0.0 ? 0.0 : (t > 1.0 ? 1.0 : t);
        const double dx = x - (a[0] + t * ex), dr = r - (a[1] + t * er);
        d2 = std::fmin(d2, dx * dx + dr * dr);
        if ((a[1] > r) != (b[1] > r) && x < a[0] + (r - a[1]) / (b[1] - a[1]) * ex) {
            inside = !inside;
        }
    }
    return inside ? 0.0 : std::sqrt(d2);
}

// Distance from (x, r) to the rectangle x0..x1, 0..r1 of the half-plane (0 inside it).
double rect_distance(double x0, double x1, double r1, double x, double r) {
    const double dx = x < x0 ? x0 - x : (x > x1 ? x - x1 : 0.0);
    const double dr = r > r1 ? r - r1 : 0.0;
    return std::sqrt(dx * dx + dr * dr);
}

// True if the 1-Lipschitz function f on [0, len] (f(s): distance of the segment point at arc
// length s) may fall to `thr` or below. Between samples s0 < s1, f >= (f0 + f1 - (s1 - s0)) / 2;
// intervals where that bound does not decide are halved, down to 1 mm (then: may touch).
template <class F> bool may_reach(const F& f, double len, double thr) {
    struct Interval {
        double s0, s1, f0, f1;
    };
    Interval stack[64];
    int top = 0;
    const double fa = f(0.0), fb = f(len);
    if (fa <= thr || fb <= thr) {
        return true;
    }
    stack[top++] = {0.0, len, fa, fb};
    while (top > 0) {
        const Interval iv = stack[--top];
        if (0.5 * (iv.f0 + iv.f1 - (iv.s1 - iv.s0)) > thr) {
            continue;  // clear on this interval
        }
        if (iv.s1 - iv.s0 < 1e-3 || top + 2 > 64) {
            return true;
        }
        const double sm = 0.5 * (iv.s0 + iv.s1);
        const double fm = f(sm);
        if (fm <= thr) {
            return true;
        }
        stack[top++] = {iv.s0, sm, iv.f0, fm};
        stack[top++] = {sm, iv.s1, fm, iv.f1};
    }
    return false;
}
}  // namespace

void validate(const StationParams& p) {
    require(finite_positive(p.mouth_radius_m), "mouth_radius_m must be > 0");
    require(finite_positive(p.throat_radius_m) && p.throat_radius_m < p.mouth_radius_m,
            "throat_radius_m must be > 0 and below mouth_radius_m");
    require(std::isfinite(p.mouth_x_m) && p.mouth_x_m < 0.0, "mouth_x_m must be < 0");
    require(finite_positive(p.tube_length_m), "tube_length_m must be > 0");
    require(finite_positive(p.wall_thickness_m), "wall_thickness_m must be > 0");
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
    prof.push_back({p.mouth_x_m, p.mouth_radius_m});      // mouth rim, inner edge
    prof.push_back({0.0, p.throat_radius_m});             // throat (inner cone -> tube)
    prof.push_back({xe, p.throat_radius_m});              // back of the tube, inner
    prof.push_back({xe, p.throat_radius_m + t});          // back of the tube, outer
    prof.push_back({0.0, p.throat_radius_m + t});         // outer skin at the throat
    prof.push_back({p.mouth_x_m, p.mouth_radius_m + t});  // mouth rim, outer edge
    return prof;                                          // closes back to the first point across the rim annulus
}

struct StationMesh {
    std::vector<double> vertices;
    std::vector<dTriIndex> indices;
    std::array<double, 6> bounds{};
    dTriMeshDataID data = nullptr;
    StationMesh() = default;
    StationMesh(const StationMesh&) = delete;
    StationMesh& operator=(const StationMesh&) = delete;
    ~StationMesh() {
        if (data != nullptr) {
            dGeomTriMeshDataDestroy(data);
        }
    }
};

namespace {

bool same_shape(const StationParams& a, const StationParams& b) {
    return a.mouth_radius_m == b.mouth_radius_m && a.mouth_x_m == b.mouth_x_m &&
           a.throat_radius_m == b.throat_radius_m && a.tube_length_m == b.tube_length_m &&
           a.wall_thickness_m == b.wall_thickness_m && a.segments == b.segments;
}

std::shared_ptr<const StationMesh> build_mesh(const StationParams& p, const std::vector<std::array<double, 2>>& prof) {
    auto m = std::make_shared<StationMesh>();
    const int n = p.segments;
    const int k = static_cast<int>(prof.size());
    m->vertices.reserve(static_cast<size_t>(3 * n * k));
    m->bounds = {1e300, 1e300, 1e300, -1e300, -1e300, -1e300};
    for (int i = 0; i < k; ++i) {
        for (int j = 0; j < n; ++j) {
            const double th = 2.0 * kPi * j / n;
            const double xyz[3] = {prof[i][0], prof[i][1] * std::cos(th), prof[i][1] * std::sin(th)};
            for (int c = 0; c < 3; ++c) {
                m->vertices.push_back(xyz[c]);
                m->bounds[c] = std::fmin(m->bounds[c], xyz[c]);
                m->bounds[3 + c] = std::fmax(m->bounds[3 + c], xyz[c]);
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
                m->indices.push_back(idx(a, j));
                m->indices.push_back(idx(b, j));
                m->indices.push_back(idx(a, j + 1));
            }
            if (!b_on_axis) {
                m->indices.push_back(idx(b, j));
                m->indices.push_back(idx(b, j + 1));
                m->indices.push_back(idx(a, j + 1));
            }
        }
    }
    m->data = dGeomTriMeshDataCreate();
    dGeomTriMeshDataBuildDouble(m->data, m->vertices.data(), 3 * sizeof(double),
                                static_cast<int>(m->vertices.size() / 3), m->indices.data(),
                                static_cast<int>(m->indices.size()), 3 * sizeof(dTriIndex));
    return m;
}

// The meshes built so far (the last few shapes; a sweep uses one). Building the OPCODE tree
// costs about as much as 2,000 open-water plant steps, once per run without the cache.
std::shared_ptr<const StationMesh> shared_mesh(const StationParams& p, const std::vector<std::array<double, 2>>& prof) {
    static std::mutex mutex;
    static std::vector<std::pair<StationParams, std::shared_ptr<const StationMesh>>> cache;
    const std::lock_guard<std::mutex> lock(mutex);
    for (const auto& e : cache) {
        if (same_shape(e.first, p)) {
            return e.second;
        }
    }
    std::shared_ptr<const StationMesh> m = build_mesh(p, prof);
    if (cache.size() >= 8) {
        cache.erase(cache.begin());
    }
    cache.emplace_back(p, m);
    return m;
}

}  // namespace

StationGeometry::StationGeometry(const StationParams& p, dSpaceID space) : p_(p) {
    const std::vector<std::array<double, 2>> prof = station_profile(p_);
    profile_ = prof;
    double r_max = 0.0;
    for (const std::array<double, 2>& v : prof) {
        r_max = std::fmax(r_max, v[1]);
    }
    facet_dev_ = r_max * (1.0 - std::cos(kPi / p_.segments));
    mesh_ = shared_mesh(p_, prof);
    bounds_ = mesh_->bounds;
    geom_ = dCreateTriMesh(space, mesh_->data, nullptr, nullptr, nullptr);
    // Temporal coherence off: every collision query depends only on the current poses.
    dGeomTriMeshEnableTC(geom_, dCapsuleClass, 0);
    dGeomTriMeshEnableTC(geom_, dCylinderClass, 0);
    dGeomSetPosition(geom_, 0.0, 0.0, 0.0);
    if (p_.end_stop) {
        const double side = 2.0 * (p_.throat_radius_m + p_.wall_thickness_m);
        stop_ = dCreateBox(space, p_.wall_thickness_m, side, side);
        dGeomSetPosition(stop_, p_.tube_length_m + 0.5 * p_.wall_thickness_m, 0.0, 0.0);
        bounds_[3] = std::fmax(bounds_[3], p_.tube_length_m + p_.wall_thickness_m);
        stop_x0_ = p_.tube_length_m;
        stop_x1_ = p_.tube_length_m + p_.wall_thickness_m;
        stop_r_ = 0.5 * side * std::sqrt(2.0);
    }
}

StationReach StationGeometry::may_touch(const double a[3], const double b[3], double r, double margin_m) const {
    const double d[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
    const double len = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    const double inv = len > 0.0 ? 1.0 / len : 0.0;
    // (x, r) of the segment point at arc length s.
    const auto at = [&](double s, double& x, double& rho) {
        const double t = s * inv;
        x = a[0] + t * d[0];
        const double y = a[1] + t * d[1], z = a[2] + t * d[2];
        rho = std::sqrt(y * y + z * z);
    };
    StationReach out;
    out.wall = may_reach(
        [&](double s) {
            double x, rho;
            at(s, x, rho);
            return polygon_distance(profile_, x, rho);
        },
        len, r + facet_dev_ + margin_m);
    out.end_stop = stop_ != nullptr && may_reach(
                                           [&](double s) {
                                               double x, rho;
                                               at(s, x, rho);
                                               return rect_distance(stop_x0_, stop_x1_, stop_r_, x, rho);
                                           },
                                           len, r + margin_m);
    return out;
}

StationGeometry::~StationGeometry() {
    if (stop_ != nullptr) {
        dGeomDestroy(stop_);
    }
    if (geom_ != nullptr) {
        dGeomDestroy(geom_);
    }
}

int StationGeometry::triangle_count() const { return static_cast<int>(mesh_->indices.size() / 3); }

}  // namespace sil
