// The funnel docking station as ODE collision geometry (docs/plant.md, docs/parameters.md).
//
// Station frame = {D}: axis along +x through y = 0, z = 0, station heading 0. The wall is a solid
// of revolution about the x axis with a closed cross-section (profile), so the trimesh is a
// closed, outward-oriented shell: inner cone from the mouth (x_m, R) to the throat (0, r_t), inner
// tube (0, r_t) -> (L_t, r_t), the tube's back annulus, the outer skin offset by the wall
// thickness, and the mouth's rim annulus closing the section. The end stop that closes the tube's
// back is a separate ODE box (convex primitives collide more robustly than a triangle fan).
#pragma once

#include <array>
#include <memory>
#include <vector>

#include <ode/ode.h>

namespace sil {

struct StationParams {
    double mouth_radius_m = 0.50;    ///< inner radius of the funnel mouth R [m] (assumption)
    double mouth_x_m = -0.70;        ///< x of the mouth plane in {D} [m] (assumption, < 0)
    double throat_radius_m = 0.16;   ///< inner radius at the throat x = 0 and of the tube [m] (assumption)
    double tube_length_m = 1.60;     ///< tube length along +x from the throat [m] (assumption)
    double wall_thickness_m = 0.03;  ///< radial wall thickness of the shell [m] (assumption)
    bool end_stop = true;            ///< close the tube's back with a plate (a box of wall thickness)
    int segments = 48;               ///< facets around the axis [count]
    // Contact (ODE surface parameters)
    double friction_mu = 0.3;          ///< Coulomb friction, POM rails on the hull (assumption)
    double bounce = 0.1;               ///< restitution [1] (assumption: soft POM rails)
    double bounce_min_vel_mps = 0.05;  ///< no bounce below this approach speed [m/s]
    double soft_erp = 0.2;             ///< contact error reduction [1]
    double soft_cfm = 1e-5;            ///< contact constraint force mixing (regularises redundant contacts) [ODE units]
};

/// Throws std::invalid_argument naming the first bad field.
void validate(const StationParams& p);

/// Closed cross-section of the funnel-and-tube wall in the (x, r) half-plane, ordered with the
/// solid on the left (the end stop is not part of it).
std::vector<std::array<double, 2>> station_profile(const StationParams& p);

/// Which station parts a capsule may touch (StationGeometry::may_touch).
struct StationReach {
    bool wall = true;      ///< the funnel-and-tube trimesh
    bool end_stop = true;  ///< the end-stop box (false without end stop)
};

/// The trimesh of one station shape: built once per process and shared by every StationGeometry
/// of the same shape (ODE trimesh data may back several geoms; collisions only read it).
struct StationMesh;

/// Owns the trimesh geom (inside a space owned by the caller) and a share of its mesh data.
/// Not copyable.
class StationGeometry {
  public:
    StationGeometry(const StationParams& p, dSpaceID space);
    ~StationGeometry();
    StationGeometry(const StationGeometry&) = delete;
    StationGeometry& operator=(const StationGeometry&) = delete;

    dGeomID geom() const { return geom_; }
    /// The end-stop box behind the tube, nullptr without end stop.
    dGeomID end_stop_geom() const { return stop_; }
    int triangle_count() const;
    /// Axis-aligned bounds of the wall in {D}: {xmin, ymin, zmin, xmax, ymax, zmax} [m].
    const std::array<double, 6>& bounds() const { return bounds_; }
    const StationParams& params() const { return p_; }

    /// Conservative contact bound for a capsule of axis segment a-b ({D}, m) and radius r [m]: a
    /// part is reported as untouchable only if the capsule stays more than `margin_m` clear of it,
    /// so dCollide with it returns no contact (docs/plant.md, "Where contacts can occur").
    /// The wall is a solid of revolution, so the distance of a point to it is the distance of
    /// (x, sqrt(y^2 + z^2)) to the profile polygon; the trimesh's facets lie within
    /// facet_deviation_m() of that solid; the end stop lies inside a cylinder of its
    /// half-diagonal. The distance along the segment is 1-Lipschitz in arc length, which bounds
    /// it between samples (intervals are halved until the bound decides).
    StationReach may_touch(const double a[3], const double b[3], double r, double margin_m) const;
    /// Largest distance of a trimesh point from the solid of revolution it approximates: the
    /// chord depth R_max (1 - cos(pi / segments)) at the largest profile radius [m].
    double facet_deviation_m() const { return facet_dev_; }

  private:
    StationParams p_;
    std::shared_ptr<const StationMesh> mesh_;
    std::array<double, 6> bounds_{};
    std::vector<std::array<double, 2>> profile_;  // the wall's (x, r) cross-section
    double facet_dev_ = 0.0;
    double stop_x0_ = 0.0, stop_x1_ = 0.0, stop_r_ = 0.0;  // end stop as x0..x1, r <= stop_r_
    dGeomID geom_ = nullptr;
    dGeomID stop_ = nullptr;
};

}  // namespace sil
