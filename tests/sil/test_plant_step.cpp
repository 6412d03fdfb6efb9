// Check suite of the plant's step (sil/plant/plant.hpp): long-run stability under random setpoints,
// determinism, no heap per step, and the joint-free body step against ODE's own.
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <random>
#include <stdexcept>
#include <thread>
#include <vector>

#include "plant_fixtures.hpp"
#include "sil/plant/plant.hpp"
#include "throws.hpp"

// check.h last: it defines a macro named fail that clashes with std::basic_ios::fail.
#include <check.h>

#include "alloc_counter.hpp"  // g_alloc_count

namespace {

using plant_test::depth_hold;
using plant_test::ground_speed;
using plant_test::hull_clearance;
using plant_test::kDt;

// ----------------------------------------------------------------------- robustness, determinism

double uniform_pm1(std::mt19937_64& g) { return 2.0 * static_cast<double>(g() >> 11) * 0x1.0p-53 - 1.0; }

START_TEST(test_long_random_run_stable) {
    // 2000 s of random setpoints (held 2 s each) far from the station, then 60 s next to it.
    std::mt19937_64 g(20261212u);
    sil::Plant p;
    p.reset(-1000.0, 0.0, 0.0, 0.2, -0.3);
    std::array<double, 3> sp{0.0, 0.0, 0.0};
    double max_speed = 0.0, max_rate = 0.0;
    for (int i = 0; i < 200000; ++i) {
        if (i % 200 == 0) {
            sp = {uniform_pm1(g), uniform_pm1(g), uniform_pm1(g)};
        }
        p.step(kDt, sp);  // throws std::runtime_error on a non-finite state
        const sil::PlantTruth& t = p.truth();
        max_speed = std::fmax(max_speed, ground_speed(t));
        max_rate = std::fmax(max_rate, std::sqrt(t.nu_ground[3] * t.nu_ground[3] + t.nu_ground[4] * t.nu_ground[4] +
                                                 t.nu_ground[5] * t.nu_ground[5]));
    }
    ck_assert_double_le(max_speed, 3.0);
    ck_assert_double_le(max_rate, 5.0);
    p.reset(-2.5, 0.1, 0.0, 0.1, 0.1);
    double worst_clearance = 1e9;
    for (int i = 0; i < 6000; ++i) {
        if (i % 100 == 0) {
            sp = {0.5 + 0.5 * uniform_pm1(g), 0.5 + 0.5 * uniform_pm1(g), 0.0};
        }
        sp[2] = depth_hold(p.truth());
        p.step(kDt, sp);
        worst_clearance = std::fmin(worst_clearance, hull_clearance(p.truth()));
    }
    ck_assert_double_ge(worst_clearance, -0.02);
}
END_TEST

std::vector<double> record_run() {
    sil::Plant p;
    p.reset(-4.0, 0.3, 0.1, 0.2, -0.1);
    std::vector<double> out;
    for (int i = 0; i < 1000; ++i) {
        p.step(kDt, {0.9, 0.8, depth_hold(p.truth())});
        const sil::PlantTruth& t = p.truth();
        out.push_back(t.time_s);
        out.insert(out.end(), t.pos_m.begin(), t.pos_m.end());
        out.insert(out.end(), t.rpy_rad.begin(), t.rpy_rad.end());
        out.insert(out.end(), t.nu_ground.begin(), t.nu_ground.end());
        out.insert(out.end(), t.nu_water.begin(), t.nu_water.end());
        out.insert(out.end(), t.nose_m.begin(), t.nose_m.end());
        out.insert(out.end(), t.rotor_rps.begin(), t.rotor_rps.end());
        out.insert(out.end(), t.thrust_n.begin(), t.thrust_n.end());
        out.push_back(t.contact_count);
        out.push_back(t.contact_force_n);
    }
    return out;
}

START_TEST(test_determinism) {
    // The same run twice in this thread and once in another thread: bit-identical truth,
    // including the steps in contact with the funnel.
    const std::vector<double> a = record_run();
    const std::vector<double> b = record_run();
    std::vector<double> c;
    std::thread th([&c] { c = record_run(); });
    th.join();
    ck_assert_uint_eq(a.size(), b.size());
    ck_assert_uint_eq(a.size(), c.size());
    ck_assert_int_eq(std::memcmp(a.data(), b.data(), a.size() * sizeof(double)), 0);
    ck_assert_int_eq(std::memcmp(a.data(), c.data(), a.size() * sizeof(double)), 0);
    // 30 values per step (time 1, pos 3, rpy 3, nu 6 + 6, nose 3, rotors 3, thrust 3, then the
    // contact count at offset 28 and the force at 29).
    ck_assert_uint_eq(a.size(), 1000u * 30u);
    double contacts = 0.0;
    for (size_t i = 0; i < a.size(); i += 30) {
        contacts += a[i + 28];
    }
    ck_assert_double_gt(contacts, 0.0);  // the recorded run did touch the station
}
END_TEST

START_TEST(test_no_heap_per_step) {
    // Far from the station: no allocation at all. Near it: ODE grows its step arena and contact
    // joint group during the first contacts of a Plant's life; the same run again after a reset
    // allocates nothing.
    sil::Plant p;
    p.reset(-300.0, 0.0, 0.0, 0.1, 0.0);
    p.step(kDt, {0.5, 0.5, 0.2});
    long before = g_alloc_count;
    for (int i = 0; i < 10000; ++i) {
        p.step(kDt, {0.5, 0.5, 0.2});
    }
    ck_assert_int_eq(g_alloc_count - before, 0);
    int contacts = 0;
    for (int pass = 0; pass < 2; ++pass) {
        p.reset(-4.0, 0.3, 0.0, 0.0, 0.0);
        before = g_alloc_count;
        for (int i = 0; i < 1500; ++i) {
            p.step(kDt, {0.8, 0.8, depth_hold(p.truth())});
            contacts += p.truth().contact_count > 0 ? 1 : 0;
        }
    }
    ck_assert_int_eq(g_alloc_count - before, 0);
    ck_assert_int_gt(contacts, 100);  // the run did spend time in contact
}
END_TEST

// ------------------------------------------------------------------- the joint-free body step

using sil_test::throws;

// A body in its own world, as the plant sets it up (gravity off, gyroscopic term off).
struct OdeBody {
    dWorldID world = dWorldCreate();
    dBodyID body = dBodyCreate(world);
    OdeBody(const dMass& m, std::mt19937_64& g) {
        dWorldSetGravity(world, 0.0, 0.0, 0.0);
        dBodySetMass(body, &m);
        dBodySetGyroscopicMode(body, 0);
        dBodySetAutoDisableFlag(body, 0);
        dQuaternion q = {uniform_pm1(g), uniform_pm1(g), uniform_pm1(g), uniform_pm1(g)};
        dBodySetQuaternion(body, q);
        dBodySetPosition(body, 300.0 * uniform_pm1(g), 10.0 * uniform_pm1(g), uniform_pm1(g));
        dBodySetLinearVel(body, uniform_pm1(g), uniform_pm1(g), 0.1 * uniform_pm1(g));
        dBodySetAngularVel(body, uniform_pm1(g), 0.5 * uniform_pm1(g), 0.2 * uniform_pm1(g));
    }
    ~OdeBody() { dWorldDestroy(world); }
    // Position, quaternion, rotation (3x4), velocities: the whole integrated state.
    std::vector<double> state() const {
        std::vector<double> v;
        v.insert(v.end(), dBodyGetPosition(body), dBodyGetPosition(body) + 3);
        v.insert(v.end(), dBodyGetQuaternion(body), dBodyGetQuaternion(body) + 4);
        v.insert(v.end(), dBodyGetRotation(body), dBodyGetRotation(body) + 12);
        v.insert(v.end(), dBodyGetLinearVel(body), dBodyGetLinearVel(body) + 3);
        v.insert(v.end(), dBodyGetAngularVel(body), dBodyGetAngularVel(body) + 3);
        v.insert(v.end(), dBodyGetForce(body), dBodyGetForce(body) + 3);
        v.insert(v.end(), dBodyGetTorque(body), dBodyGetTorque(body) + 3);
        return v;
    }
};

START_TEST(test_free_step_matches_ode) {
    // The plant's joint-free step against dWorldQuickStep and dWorldStep on twin bodies: random
    // states, forces, torques and step sizes, the vehicle's diagonal inertia and a full one, and
    // forces already in the accumulators; every state value must be the same bits after every step.
    sil::ode_thread_init();
    std::mt19937_64 g(7u);
    const sil::VehicleParams vp = sil::sparus2_params();
    for (int variant = 0; variant < 4; ++variant) {
        dMass m;
        dMassSetZero(&m);
        if (variant % 2 == 0) {
            dMassSetParameters(&m, vp.mass_kg, 0.0, 0.0, 0.0, vp.inertia_kgm2[0], vp.inertia_kgm2[1],
                               vp.inertia_kgm2[2], 0.0, 0.0, 0.0);
        } else {
            dMassSetParameters(&m, 37.3, 0.0, 0.0, 0.0, 2.1, 5.7, 6.3, 0.31, -0.22, 0.17);
        }
        const bool use_step = variant >= 2;
        OdeBody mine(m, g);
        OdeBody ode(m, g);
        // Same start state for both (the second constructor drew other numbers).
        dBodySetPosition(ode.body, dBodyGetPosition(mine.body)[0], dBodyGetPosition(mine.body)[1],
                         dBodyGetPosition(mine.body)[2]);
        dBodySetQuaternion(ode.body, dBodyGetQuaternion(mine.body));
        dBodySetLinearVel(ode.body, dBodyGetLinearVel(mine.body)[0], dBodyGetLinearVel(mine.body)[1],
                          dBodyGetLinearVel(mine.body)[2]);
        dBodySetAngularVel(ode.body, dBodyGetAngularVel(mine.body)[0], dBodyGetAngularVel(mine.body)[1],
                           dBodyGetAngularVel(mine.body)[2]);
        ck_assert(mine.state() == ode.state());
        const sil::FreeBodyStepper stepper(mine.body);
        for (int i = 0; i < 3000; ++i) {
            const double h = (i % 3 == 0) ? 0.01 : (i % 3 == 1 ? 0.005 : 0.001 * (1.0 + 0.5 * uniform_pm1(g)));
            const double f[3] = {200.0 * uniform_pm1(g), 200.0 * uniform_pm1(g), 50.0 * uniform_pm1(g)};
            const double t[3] = {5.0 * uniform_pm1(g), 20.0 * uniform_pm1(g), 20.0 * uniform_pm1(g)};
            if (i % 7 == 0) {  // something already in the accumulators
                const double fa = 3.0 * uniform_pm1(g), ta = uniform_pm1(g);
                dBodyAddForce(mine.body, fa, 0.0, -fa);
                dBodyAddForce(ode.body, fa, 0.0, -fa);
                dBodyAddTorque(mine.body, 0.0, ta, 0.0);
                dBodyAddTorque(ode.body, 0.0, ta, 0.0);
            }
            stepper.step(h, f, t);
            dBodyAddForce(ode.body, f[0], f[1], f[2]);
            dBodyAddTorque(ode.body, t[0], t[1], t[2]);
            if (use_step) {
                dWorldStep(ode.world, h);
            } else {
                dWorldQuickStep(ode.world, h);
            }
            const std::vector<double> a = mine.state(), b = ode.state();
            ck_assert_msg(std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0,
                          "variant %d: the states differ after step %d", variant, i);
        }
        // The run moved and turned the body (the comparison was not of a body at rest).
        ck_assert_double_gt(std::fabs(dBodyGetQuaternion(mine.body)[0] - 0.5), 0.0);
    }
}
END_TEST

START_TEST(test_free_step_refuses_other_modes) {
    sil::ode_thread_init();
    std::mt19937_64 g(8u);
    dMass m;
    dMassSetSphereTotal(&m, 10.0, 0.2);
    {
        OdeBody b(m, g);
        dBodySetGyroscopicMode(b.body, 1);
        ck_assert(throws<std::logic_error>([&] { sil::FreeBodyStepper s(b.body); }));
    }
    {
        OdeBody b(m, g);
        dBodySetLinearDamping(b.body, 0.01);
        ck_assert(throws<std::logic_error>([&] { sil::FreeBodyStepper s(b.body); }));
    }
    {
        OdeBody b(m, g);
        dBodySetMaxAngularSpeed(b.body, 10.0);
        ck_assert(throws<std::logic_error>([&] { sil::FreeBodyStepper s(b.body); }));
    }
    {
        OdeBody b(m, g);
        dWorldSetGravity(b.world, 0.0, 0.0, 9.81);
        ck_assert(throws<std::logic_error>([&] { sil::FreeBodyStepper s(b.body); }));
    }
    {
        OdeBody b(m, g);
        dBodySetFiniteRotationMode(b.body, 1);
        ck_assert(throws<std::logic_error>([&] { sil::FreeBodyStepper s(b.body); }));
    }
    {
        // A joint attached after construction: step refuses.
        OdeBody b(m, g);
        const sil::FreeBodyStepper s(b.body);
        const double zero[3] = {0.0, 0.0, 0.0};
        s.step(0.01, zero, zero);
        dJointID j = dJointCreateBall(b.world, nullptr);
        dJointAttach(j, b.body, nullptr);
        ck_assert(throws<std::logic_error>([&] { s.step(0.01, zero, zero); }));
    }
}
END_TEST

Suite* plant_suite() {
    Suite* s = suite_create("plant");
    TCase* tc = tcase_create("robustness");
    tcase_set_timeout(tc, 120);
    tcase_add_test(tc, test_long_random_run_stable);
    tcase_add_test(tc, test_determinism);
    tcase_add_test(tc, test_no_heap_per_step);
    suite_add_tcase(s, tc);
    tc = tcase_create("free_body_step");
    tcase_add_test(tc, test_free_step_matches_ode);
    tcase_add_test(tc, test_free_step_refuses_other_modes);
    suite_add_tcase(s, tc);
    return s;
}

}  // namespace

int main() {
    SRunner* sr = srunner_create(plant_suite());
    srunner_run_all(sr, CK_NORMAL);
    const int failed = srunner_ntests_failed(sr);
    srunner_free(sr);
    return failed == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
