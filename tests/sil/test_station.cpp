// Check suite of the funnel station's collision geometry (sil/station.hpp): the profile, a
// closed and outward-oriented trimesh of the expected volume, and ODE contacts against a
// capsule hull: free in the tube, touching the cone with normals out of the wall.
#include <array>
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <vector>

#include "sil/plant/plant.hpp"
#include "sil/plant/station.hpp"

// check.h last: it defines a macro named fail that clashes with std::basic_ios::fail.
#include <check.h>

namespace {

constexpr double kPi = 3.14159265358979323846;

START_TEST(test_profile_points) {
    const sil::StationParams p;  // defaults: R 0.50 at -0.70, r 0.16, tube 1.60, wall 0.03
    const std::vector<std::array<double, 2>> prof = sil::station_profile(p);
    const double expect[][2] = {{-0.70, 0.50}, {0.0, 0.16}, {1.60, 0.16}, {1.60, 0.19}, {0.0, 0.19}, {-0.70, 0.53}};
    ck_assert_uint_eq(prof.size(), 6);
    for (int i = 0; i < 6; ++i) {
        ck_assert_double_eq_tol(prof[i][0], expect[i][0], 1e-12);
        ck_assert_double_eq_tol(prof[i][1], expect[i][1], 1e-12);
    }
}
END_TEST

struct World {
    World() {
        sil::ode_thread_init();
        space = dSimpleSpaceCreate(nullptr);
        dSpaceSetCleanup(space, 0);
    }
    ~World() { dSpaceDestroy(space); }
    dSpaceID space;
};

START_TEST(test_mesh_closed_and_outward) {
    World w;
    const sil::StationParams p;
    sil::StationGeometry g(p, w.space);
    // Triangles: 6 profile edges x 2 per facet column x 48 columns = 576.
    ck_assert_int_eq(g.triangle_count(), 576);
    // Signed volume by the divergence theorem (sum of det(v0, v1, v2) / 6): positive when the
    // normals point out of the solid. Expected: the wall of revolution, by hand,
    //   tube shell  pi (0.19^2 - 0.16^2) 1.6            = 0.0527788
    //   cone shell  pi 0.7 / 3 [(0.53^2 + 0.53*0.19 + 0.19^2) - (0.5^2 + 0.5*0.16 + 0.16^2)]
    //             = 0.7330383 * (0.4177 - 0.3556)        = 0.0455217
    //   sum 0.0983005 m^3; a regular 48-gon of circumradius r has area r^2 * 48/(2 pi) sin(2 pi/48)
    //   = 0.9971452 pi r^2, so the faceted solid holds 0.0980199 m^3.
    dTriMeshDataID data = dGeomTriMeshGetTriMeshDataID(g.geom());
    (void)data;
    double vol = 0.0;
    for (int i = 0; i < g.triangle_count(); ++i) {
        dVector3 a, b, c;
        dGeomTriMeshGetTriangle(g.geom(), i, &a, &b, &c);
        vol += (a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
                a[2] * (b[0] * c[1] - b[1] * c[0])) /
               6.0;
    }
    ck_assert_double_eq_tol(vol, 0.0980199, 2e-6);
    // Bounds.
    const std::array<double, 6>& bb = g.bounds();
    ck_assert_double_eq_tol(bb[0], -0.70, 1e-12);
    ck_assert_double_eq_tol(bb[3], 1.63, 1e-12);  // the end stop's back face
    ck_assert_double_eq_tol(bb[4], 0.53, 1e-12);
    ck_assert_double_eq_tol(bb[1], -0.53, 1e-12);
}
END_TEST

START_TEST(test_mesh_shared) {
    // Stations of one shape share one trimesh (built once per process); another shape, or a
    // change of a contact parameter only, behaves as expected.
    World w;
    sil::StationParams p;
    sil::StationGeometry a(p, w.space);
    p.friction_mu = 0.9;  // not part of the shape
    sil::StationGeometry b(p, w.space);
    ck_assert_ptr_eq(dGeomTriMeshGetTriMeshDataID(a.geom()), dGeomTriMeshGetTriMeshDataID(b.geom()));
    p.mouth_radius_m = 0.6;
    sil::StationGeometry c(p, w.space);
    ck_assert_ptr_ne(dGeomTriMeshGetTriMeshDataID(a.geom()), dGeomTriMeshGetTriMeshDataID(c.geom()));
    ck_assert_double_eq_tol(c.bounds()[4], 0.63, 1e-12);  // its own mesh: rim outer radius 0.6 + 0.03
    ck_assert_double_eq_tol(a.bounds()[4], 0.53, 1e-12);
    // A shared mesh outlives the geometry that built it.
    {
        sil::StationParams q;
        q.segments = 40;
        sil::StationGeometry d(q, w.space);
        ck_assert_int_eq(d.triangle_count(), 6 * 2 * 40);
    }
    sil::StationParams q;
    q.segments = 40;
    sil::StationGeometry e(q, w.space);
    ck_assert_int_eq(e.triangle_count(), 480);
    dVector3 v0, v1, v2;
    dGeomTriMeshGetTriangle(e.geom(), 479, &v0, &v1, &v2);
    ck_assert(std::isfinite(v0[0] + v1[1] + v2[2]));
}
END_TEST

// Capsule of the hull (radius 0.115, length 1.6 overall) along +x at (x, y, z).
dGeomID hull_at(dSpaceID space, double x, double y, double z, double yaw) {
    dGeomID c = dCreateCapsule(space, 0.115, 1.6 - 0.23);
    dMatrix3 ry, rz, r;
    dRFromAxisAndAngle(ry, 0.0, 1.0, 0.0, 0.5 * kPi);
    dRFromAxisAndAngle(rz, 0.0, 0.0, 1.0, yaw);
    dMultiply0(r, rz, ry, 3, 3, 3);
    dGeomSetRotation(c, r);
    dGeomSetPosition(c, x, y, z);
    return c;
}

START_TEST(test_contacts) {
    World w;
    sil::StationGeometry g(sil::StationParams{}, w.space);
    dContactGeom cg[16];
    // Centred in the tube (hull r 0.115 < tube r 0.16, nose at 1.55 < end plate 1.60): free.
    dGeomID h = hull_at(w.space, 0.75, 0.0, 0.0, 0.0);
    ck_assert_int_eq(dCollide(h, g.geom(), 16, cg, sizeof(dContactGeom)), 0);
    // Nose 1 cm into the end stop (box at x 1.60..1.63): contacts from the box only.
    dGeomSetPosition(h, 0.81, 0.0, 0.0);
    ck_assert_int_eq(dCollide(h, g.geom(), 16, cg, sizeof(dContactGeom)), 0);
    ck_assert_ptr_nonnull(g.end_stop_geom());
    const int ns = dCollide(h, g.end_stop_geom(), 4, cg, sizeof(dContactGeom));
    ck_assert_int_gt(ns, 0);
    ck_assert_double_ge(std::fabs(cg[0].normal[0]), 0.99);
    ck_assert_double_eq_tol(cg[0].depth, 0.01, 1e-6);
    // Far in front of the mouth: free.
    dGeomSetPosition(h, -3.0, 0.0, 0.0);
    ck_assert_int_eq(dCollide(h, g.geom(), 16, cg, sizeof(dContactGeom)), 0);
    // In the tube pressed 1 cm into its top (CG z = -0.055: hull top at -0.17, wall at -0.16):
    // contacts whose normal pushes the hull down (+z) and deep about 1 cm.
    dGeomSetPosition(h, 0.75, 0.0, -0.055);
    int n = dCollide(h, g.geom(), 16, cg, sizeof(dContactGeom));
    ck_assert_int_gt(n, 0);
    // Facets within acos((0.16 - 0.115) / 0.055) = 35 deg of the top overlap the hull, so every
    // normal lies within 35 deg of the vertical (|n_z| >= cos 35 deg = 0.819), all on one side,
    // and the deepest is about 1 cm (the facet right above the hull).
    const double nz = cg[0].normal[2];
    double deepest = 0.0;
    for (int i = 0; i < n; ++i) {
        ck_assert_double_ge(std::fabs(cg[i].normal[2]), 0.81);
        ck_assert(cg[i].normal[2] * nz > 0.0);
        ck_assert_double_le(cg[i].depth, 0.0105);
        deepest = std::fmax(deepest, cg[i].depth);
    }
    ck_assert_double_eq_tol(deepest, 0.01, 0.001);
    // Nose cap 2 cm into the cone wall half way down the cone, off-axis towards +y: one normal is
    // the cone's inner normal (towards the axis and back towards the mouth), with the sign
    // convention found in the tube.
    dGeomDestroy(h);
    // Inner cone at x = -0.35: radius 0.33; normal direction (-0.34, -0.70 radial)/|.| = (-0.437, -0.899).
    const double nx = -0.34 / std::hypot(0.34, 0.7), nr = -0.7 / std::hypot(0.34, 0.7);
    // The nose cap's centre lies 0.115 - 0.02 = 0.095 m off the wall point (-0.35, 0.33) along
    // the inner normal.
    const double px = -0.35 + 0.095 * nx, py = 0.33 + 0.095 * nr;
    h = hull_at(w.space, px - 0.685, py, 0.0, 0.0);
    n = dCollide(h, g.geom(), 16, cg, sizeof(dContactGeom));
    ck_assert_int_gt(n, 0);
    double best = 0.0;
    for (int i = 0; i < n; ++i) {
        const double s = nz > 0.0 ? 1.0 : -1.0;  // the tube case fixes which way the normals point
        // In the tube the hull sat at -z and the wall pushed it towards +z: s * normal is the
        // direction from the wall into the hull. For the cone, that is the cone's inner normal.
        const double dot = s * (cg[i].normal[0] * nx + cg[i].normal[1] * nr);
        best = std::fmax(best, dot);
    }
    ck_assert_double_ge(best, 0.95);
    dGeomDestroy(h);
}
END_TEST

// A capsule geom (no body) of the hull at centre c with axis direction u (unit), and its axis
// segment ends for may_touch.
struct Pose {
    double c[3];
    double u[3];
    void place(dGeomID g) const {
        dMatrix3 r;
        dRFromZAxis(r, u[0], u[1], u[2]);  // the capsule's local z (its axis) along u
        dGeomSetRotation(g, r);
        dGeomSetPosition(g, c[0], c[1], c[2]);
    }
    sil::StationReach reach(const sil::StationGeometry& s, double margin) const {
        const double h = 0.8 - 0.115;
        const double a[3] = {c[0] - h * u[0], c[1] - h * u[1], c[2] - h * u[2]};
        const double b[3] = {c[0] + h * u[0], c[1] + h * u[1], c[2] + h * u[2]};
        return s.may_touch(a, b, 0.115, margin);
    }
};

double unit_rand(unsigned long long& s) {  // splitmix64 -> [0, 1)
    s += 0x9E3779B97F4A7C15ull;
    unsigned long long z = s;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    return static_cast<double>(z >> 11) * 0x1.0p-53;
}

Pose random_pose(unsigned long long& s) {
    Pose p;
    p.c[0] = -2.5 + 5.5 * unit_rand(s);
    p.c[1] = -1.0 + 2.0 * unit_rand(s);
    p.c[2] = -1.0 + 2.0 * unit_rand(s);
    const double yaw = kPi * (2.0 * unit_rand(s) - 1.0);
    const double pitch = 0.7 * (2.0 * unit_rand(s) - 1.0);
    p.u[0] = std::cos(pitch) * std::cos(yaw);
    p.u[1] = std::cos(pitch) * std::sin(yaw);
    p.u[2] = -std::sin(pitch);
    return p;
}

int collide(dGeomID hull, dGeomID part) {
    dContactGeom cg[64];
    return dCollide(hull, part, 64, cg, sizeof(dContactGeom));
}

START_TEST(test_reach_bound) {
    World w;
    sil::StationGeometry g(sil::StationParams{}, w.space);
    const double margin = 0.01;
    // Facets: the chord depth of a 48-gon at the rim's outer radius, 0.53 (1 - cos(pi / 48)) = 1.13 mm.
    ck_assert_double_eq_tol(g.facet_deviation_m(), 0.53 * (1.0 - std::cos(kPi / 48.0)), 1e-15);
    dGeomID hull = dCreateCapsule(w.space, 0.115, 1.6 - 0.23);
    // By hand: centred in the tube the axis is 0.16 from the wall (> 0.115 + 0.0011 + 0.01) and
    // its end 1.6 - 1.435 = 0.165 from the end stop: nothing reachable. Lifted 5.5 cm towards the
    // top of the tube (0.105 from it): the wall. Nose 1 cm into the end stop: the end stop only.
    Pose p{{0.75, 0.0, 0.0}, {1.0, 0.0, 0.0}};
    ck_assert(!p.reach(g, margin).wall && !p.reach(g, margin).end_stop);
    p.c[2] = -0.055;
    ck_assert(p.reach(g, margin).wall && !p.reach(g, margin).end_stop);
    p = Pose{{0.81, 0.0, 0.0}, {1.0, 0.0, 0.0}};
    ck_assert(!p.reach(g, margin).wall && p.reach(g, margin).end_stop);
    // Far in front of the mouth, or beside the station: nothing.
    p = Pose{{-3.0, 0.0, 0.0}, {1.0, 0.0, 0.0}};
    ck_assert(!p.reach(g, margin).wall && !p.reach(g, margin).end_stop);
    p = Pose{{0.5, 0.9, 0.0}, {1.0, 0.0, 0.0}};  // 0.9 - 0.19 = 0.71 from the outer skin
    ck_assert(!p.reach(g, margin).wall);

    // Conservative: wherever the bound says a part is out of reach, dCollide finds no contact
    // with it. Random poses around the station, then poses on the bound's own boundary (bisected
    // between a clear pose and a reachable one, 0.05 mm apart), where the capsule is closest to
    // the part while still declared clear.
    unsigned long long seed = 20261216ull;
    int clear_wall = 0, clear_stop = 0, reach_wall_hit = 0, boundary = 0;
    for (int i = 0; i < 40000; ++i) {
        const Pose q = random_pose(seed);
        const sil::StationReach r = q.reach(g, margin);
        q.place(hull);
        const int nw = collide(hull, g.geom());
        const int ns = collide(hull, g.end_stop_geom());
        if (!r.wall) {
            ++clear_wall;
            ck_assert_msg(nw == 0, "pose %d: wall contacts where the bound says clear", i);
        } else if (nw > 0) {
            ++reach_wall_hit;
        }
        if (!r.end_stop) {
            ++clear_stop;
            ck_assert_msg(ns == 0, "pose %d: end-stop contacts where the bound says clear", i);
        }
    }
    ck_assert_int_gt(clear_wall, 10000);     // the bound spares the collider often...
    ck_assert_int_gt(reach_wall_hit, 2000);  // ...and the random poses do hit the wall
    ck_assert_int_gt(clear_stop, 30000);
    for (int i = 0; i < 3000; ++i) {
        Pose a = random_pose(seed);
        // Towards a random point on the station's axis: some poses end up reaching a part.
        const double tx = -0.7 + 2.4 * unit_rand(seed);
        Pose b = a;
        b.c[0] = tx;
        b.c[1] = 0.0;
        b.c[2] = 0.0;
        for (int part = 0; part < 2; ++part) {
            const auto reaches = [&](const Pose& x) {
                const sil::StationReach r = x.reach(g, margin);
                return part == 0 ? r.wall : r.end_stop;
            };
            if (reaches(a) || !reaches(b)) {
                continue;
            }
            Pose lo = a, hi = b;  // lo clear, hi reachable
            for (int k = 0; k < 40; ++k) {
                Pose mid = lo;
                for (int j = 0; j < 3; ++j) {
                    mid.c[j] = 0.5 * (lo.c[j] + hi.c[j]);
                }
                (reaches(mid) ? hi : lo) = mid;
            }
            lo.place(hull);
            ck_assert_msg(collide(hull, part == 0 ? g.geom() : g.end_stop_geom()) == 0,
                          "boundary pose %d: contacts with part %d where the bound says clear", i, part);
            ++boundary;
        }
    }
    ck_assert_int_gt(boundary, 1500);
    dGeomDestroy(hull);
}
END_TEST

START_TEST(test_bad_params) {
    const struct {
        const char* what;
        void (*spoil)(sil::StationParams&);
    } cases[] = {
        {"throat wider than mouth", [](sil::StationParams& p) { p.throat_radius_m = 0.6; }},
        {"mouth behind the centre", [](sil::StationParams& p) { p.mouth_x_m = 0.1; }},
        {"zero wall", [](sil::StationParams& p) { p.wall_thickness_m = 0.0; }},
        {"few segments", [](sil::StationParams& p) { p.segments = 4; }},
        {"negative friction", [](sil::StationParams& p) { p.friction_mu = -0.1; }},
        {"bounce above 1", [](sil::StationParams& p) { p.bounce = 1.5; }},
        {"zero erp", [](sil::StationParams& p) { p.soft_erp = 0.0; }},
        {"NaN tube", [](sil::StationParams& p) { p.tube_length_m = std::nan(""); }},
    };
    for (const auto& c : cases) {
        sil::StationParams p;
        c.spoil(p);
        bool thrown = false;
        try {
            sil::validate(p);
        } catch (const std::invalid_argument&) {
            thrown = true;
        }
        ck_assert_msg(thrown, "validate accepted: %s", c.what);
    }
}
END_TEST

Suite* station_suite() {
    Suite* s = suite_create("station");
    TCase* tc = tcase_create("geometry");
    tcase_add_test(tc, test_profile_points);
    tcase_add_test(tc, test_mesh_closed_and_outward);
    tcase_add_test(tc, test_mesh_shared);
    suite_add_tcase(s, tc);
    tc = tcase_create("contacts");
    tcase_add_test(tc, test_contacts);
    tcase_add_test(tc, test_reach_bound);
    suite_add_tcase(s, tc);
    tc = tcase_create("errors");
    tcase_add_test(tc, test_bad_params);
    suite_add_tcase(s, tc);
    return s;
}

}  // namespace

int main() {
    SRunner* sr = srunner_create(station_suite());
    srunner_run_all(sr, CK_NORMAL);
    const int failed = srunner_ntests_failed(sr);
    srunner_free(sr);
    return failed == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
