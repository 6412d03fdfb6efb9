// bench_sil: speed of the SIL loop (docs/sil-loop.md, "Speed").
//
// Prints, in one run, per core (single thread):
//   1. the bare loop: one ODE body (dWorldQuickStep at the plant step) with the same Fossen
//      hydrodynamic force computation as the plant (sil::Hydrodynamics::relative_acceleration +
//      rigid_body_wrench), a constant thrust wrench, nothing else;
//   2. sil::Plant::step alone (adds thrusters with rotor dynamics, the near-station test, truth);
//   3. full sil::run_one runs (plant + sensors + navigation + guidance + control + LCM) for
//      Level 1, 2 and 3, no event log, and Level 2 with an event log;
// as microseconds per plant step, simulated seconds per wall second, and the ratio of the full
// Level 2 step to the bare loop. Goals (issue): full step <= 3x bare, >= 10,000x real time.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include <ode/ode.h>

#include "sil/hydrodynamics.hpp"
#include "sil/plant.hpp"
#include "sil/run.hpp"
#include "sil/vehicle_params.hpp"

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// The bare loop: the floor the full step is compared with.
double bare_loop_us_per_step(int steps) {
    sil::ode_thread_init();
    const sil::VehicleParams vp = sil::sparus2_params();
    const sil::Hydrodynamics hydro(vp);
    dWorldID world = dWorldCreate();
    dWorldSetGravity(world, 0, 0, 0);
    dBodyID body = dBodyCreate(world);
    dMass m;
    dMassSetZero(&m);
    m.mass = vp.mass_kg;
    m.I[0] = vp.inertia_kgm2[0];
    m.I[5] = vp.inertia_kgm2[1];
    m.I[10] = vp.inertia_kgm2[2];
    dBodySetMass(body, &m);
    dBodySetPosition(body, -300.0, 0.0, 0.0);
    sil::Vector6d tau = sil::Vector6d::Zero();
    tau[0] = 100.0;  // about the cruise thrust: the body settles near 1 m/s
    tau[5] = 0.5;    // a slow turn, so that every term of the model is exercised
    const Eigen::Vector3d current(0.2, -0.3, 0.0);
    const double h = sil::kPlantStepS;
    double checksum = 0.0;
    const auto t0 = Clock::now();
    for (int k = 0; k < steps; ++k) {
        const dReal* r = dBodyGetRotation(body);
        Eigen::Matrix3d R;
        R << r[0], r[1], r[2], r[4], r[5], r[6], r[8], r[9], r[10];
        const dReal* lv = dBodyGetLinearVel(body);
        const dReal* av = dBodyGetAngularVel(body);
        sil::Vector6d nu_r;
        nu_r.head<3>() = R.transpose() * (Eigen::Vector3d(lv[0], lv[1], lv[2]) - current);
        nu_r.tail<3>() = R.transpose() * Eigen::Vector3d(av[0], av[1], av[2]);
        const sil::Vector6d acc = hydro.relative_acceleration(nu_r, R, tau);
        const sil::Vector6d w = hydro.rigid_body_wrench(nu_r, acc);
        const Eigen::Vector3d f = R * w.head<3>();
        const Eigen::Vector3d t = R * w.tail<3>();
        dBodyAddForce(body, f[0], f[1], f[2]);
        dBodyAddTorque(body, t[0], t[1], t[2]);
        dWorldQuickStep(world, h);
    }
    const double wall = seconds_since(t0);
    checksum = dBodyGetPosition(body)[0];
    dWorldDestroy(world);
    if (!std::isfinite(checksum)) {
        std::fprintf(stderr, "bench_sil: bare loop diverged\n");
        std::exit(1);
    }
    return wall / steps * 1e6;
}

double plant_us_per_step(int steps) {
    sil::Plant plant;
    plant.reset(-300.0, 0.0, 0.0, 0.2, -0.3);
    const std::array<double, 3> sp{0.6, 0.58, 0.05};
    const auto t0 = Clock::now();
    for (int k = 0; k < steps; ++k) {
        plant.step(sil::kPlantStepS, sp);
    }
    return seconds_since(t0) / steps * 1e6;
}

struct RunFigure {
    double us_per_step = 0.0;
    double realtime = 0.0;
    double sim_s = 0.0;
    double wall_s = 0.0;
    std::string outcome;
};

RunFigure full_run(int level, const std::string& log_path, int repeats) {
    RunFigure f;
    for (int i = 0; i < repeats; ++i) {
        sil::RunSpec s;
        s.method_id = 3;  // cross-track
        s.level = level;
        s.current_x_mps = 0.2;
        s.current_y_mps = -0.3;
        s.current_index = 55;
        s.trial = i;
        s.log_path = log_path;
        const auto t0 = Clock::now();
        const dock::run_result_t r = sil::run_one(s);
        f.wall_s += seconds_since(t0);
        f.sim_s += r.sim_time_s;
        f.outcome = r.outcome_name;
    }
    const double steps = f.sim_s / sil::kPlantStepS;
    f.us_per_step = f.wall_s / steps * 1e6;
    f.realtime = f.sim_s / f.wall_s;
    return f;
}

}  // namespace

int main(int argc, char** argv) {
    int repeats = 5;
    if (argc > 1) {
        repeats = std::atoi(argv[1]);
        if (repeats < 1 || repeats > 1000) {
            std::fprintf(stderr, "usage: bench_sil [repeats 1..1000] (default 5)\n");
            return 2;
        }
    }
    const double dt = sil::kPlantStepS;
    const int steps = 30000 * repeats;
    bare_loop_us_per_step(10000);  // warm up
    const double bare = bare_loop_us_per_step(steps);
    const double plant = plant_us_per_step(steps);
    std::printf("bench_sil: one core, plant step %.3f s (%.0f Hz), %d repeats\n", dt, 1.0 / dt, repeats);
    std::printf("  bare loop (ODE body + hydrodynamics): %8.3f us/step  %9.0fx real time\n", bare,
                dt / (bare * 1e-6));
    std::printf("  sil::Plant::step alone:               %8.3f us/step  %9.0fx real time  (%.2fx bare)\n", plant,
                dt / (plant * 1e-6), plant / bare);
    const RunFigure l2 = full_run(2, "", repeats);
    for (int level = 1; level <= 3; ++level) {
        const RunFigure f = (level == 2) ? l2 : full_run(level, "", repeats);
        std::printf("  full run_one, Level %d, no log:        %8.3f us/step  %9.0fx real time  (%.2fx bare)  "
                    "[%.0f sim s in %.3f wall s, last outcome %s]\n",
                    level, f.us_per_step, f.realtime, f.us_per_step / bare, f.sim_s, f.wall_s, f.outcome.c_str());
    }
    const std::string log_path = "bench_sil_tmp.lcmlog";
    const RunFigure lg = full_run(2, log_path, repeats);
    std::remove(log_path.c_str());
    std::printf("  full run_one, Level 2, event log:     %8.3f us/step  %9.0fx real time  (%.2fx bare)\n",
                lg.us_per_step, lg.realtime, lg.us_per_step / bare);
    std::printf("summary: full Level 2 step / bare loop = %.2f (goal <= 3); Level 2 = %.0fx real time per core "
                "(goal >= 10000)\n",
                l2.us_per_step / bare, l2.realtime);
    return 0;
}
