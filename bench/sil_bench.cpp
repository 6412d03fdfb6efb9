// bench_sil: speed of the SIL loop (docs/sil-loop.md, "Speed").
//
// Prints, in one run, per core (single thread):
//   1. the bare loop: one ODE body (dWorldQuickStep at the plant step) with the same Fossen
//      hydrodynamic force computation as the plant (sil::Hydrodynamics::relative_acceleration +
//      rigid_body_wrench), a constant thrust wrench, nothing else;
//   2. sil::Plant::step alone (adds thrusters with rotor dynamics, the near-station test, truth);
//   3. full sil::run_one runs (plant + sensors + navigation + guidance + control + LCM) for
//      Level 1, 2 and 3, no event log, and Level 2 with an event log;
// as microseconds per plant step, simulated seconds per second, and the ratio of each to the bare
// loop. Goals: the full Level 2 step <= 1.5x the bare loop over the whole run, >= 10,000x real
// time per core. The bare loop keeps dWorldQuickStep (the reference stays what it was); the plant
// steps a joint-free body without it (sil::FreeBodyStepper, the same arithmetic), so Plant::step
// alone can cost less than the bare loop.
//
// Timing: the machine is shared, so each figure is the best of `repeats` measurements (the rows
// measured in turn within each repeat), taken on
// the thread's CPU clock (CLOCK_THREAD_CPUTIME_ID: the time this core spent on the work, which is
// what "per core" means; a preempted thread does not count the other processes' time). The wall
// clock of the same best repeat is printed beside it.
#include <time.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include <ode/ode.h>

#include "sil/plant/hydrodynamics.hpp"
#include "sil/plant/plant.hpp"
#include "sil/plant/vehicle_params.hpp"
#include "sil/run/run.hpp"

namespace
{

double cpu_now()
{
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}
double wall_now()
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

struct Timing {
    double cpu_s = 1e300;  // best repeat, thread CPU time
    double wall_s = 1e300; // wall time of that repeat
    void keep(double cpu, double wall)
    {
        if (cpu < cpu_s) {
            cpu_s = cpu;
            wall_s = wall;
        }
    }
};

// The bare loop: the floor the full step is compared with.
Timing bare_loop(int steps)
{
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
    tau[0] = 100.0; // about the cruise thrust: the body settles near 1 m/s
    tau[5] = 0.5;   // a slow turn, so that every term of the model is exercised
    const Eigen::Vector3d current(0.2, -0.3, 0.0);
    const double h = sil::kPlantStepS;
    double checksum = 0.0;
    const double c0 = cpu_now();
    const double w0 = wall_now();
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
    Timing tm;
    tm.keep(cpu_now() - c0, wall_now() - w0);
    checksum = dBodyGetPosition(body)[0];
    dWorldDestroy(world);
    if (!std::isfinite(checksum)) {
        std::fprintf(stderr, "bench_sil: bare loop diverged\n");
        std::exit(1);
    }
    return tm;
}

Timing plant_alone(int steps)
{
    sil::Plant plant;
    plant.reset(-300.0, 0.0, 0.0, 0.2, -0.3);
    const std::array<double, 3> sp{0.6, 0.58, 0.05};
    const double c0 = cpu_now();
    const double w0 = wall_now();
    for (int k = 0; k < steps; ++k) {
        plant.step(sil::kPlantStepS, sp);
    }
    Timing tm;
    tm.keep(cpu_now() - c0, wall_now() - w0);
    return tm;
}

struct RunFigure {
    Timing best;        // best run (per plant step below)
    double sim_s = 0.0; // simulated time of that run
    std::string outcome;
    double us_per_step() const { return best.cpu_s / (sim_s / sil::kPlantStepS) * 1e6; }
    double wall_us_per_step() const { return best.wall_s / (sim_s / sil::kPlantStepS) * 1e6; }
    double realtime() const { return sim_s / best.cpu_s; }
};

// One more repeat of the run (cross-track, current (0.2, -0.3), trial 0, start -300 m) into f;
// time_limit_s > 0 stops it early (250 s: the open-water approach only, before the plant's
// sub-stepped contact phase near the station).
void full_run(RunFigure& f, int level, const std::string& log_path, double time_limit_s = 0.0)
{
    sil::RunSpec s;
    s.method_id = 3; // cross-track
    s.level = level;
    s.current_x_mps = 0.2;
    s.current_y_mps = -0.3;
    s.current_index = 55;
    s.trial = 0;
    s.log_path = log_path;
    s.time_limit_s = time_limit_s;
    const double c0 = cpu_now();
    const double w0 = wall_now();
    const dock::run_result_t r = sil::run_one(s);
    const double cpu = cpu_now() - c0;
    const double wall = wall_now() - w0;
    if (cpu < f.best.cpu_s) {
        f.best.keep(cpu, wall);
        f.sim_s = r.sim_time_s;
        f.outcome = r.outcome_name;
    }
}

} // namespace

int main(int argc, char** argv)
{
    int repeats = 5;
    if (argc > 1) {
        repeats = std::atoi(argv[1]);
        if (repeats < 1 || repeats > 1000) {
            std::fprintf(stderr, "usage: bench_sil [repeats 1..1000] (default 5)\n");
            return 2;
        }
    }
    const double dt = sil::kPlantStepS;
    const int steps = 30000; // 300 s at 100 Hz, as long as a protocol run
    bare_loop(steps);        // warm up
    // The repeats go round every row in turn, so that a burst of load from other jobs on the shared
    // machine spoils one repeat of every row rather than all repeats of one row.
    Timing bare;
    Timing plant;
    RunFigure level_run[3];
    RunFigure ap;
    RunFigure lg;
    const std::string log_path = "bench_sil_tmp.lcmlog";
    for (int i = 0; i < repeats; ++i) {
        const Timing b = bare_loop(steps);
        bare.keep(b.cpu_s, b.wall_s);
        const Timing p = plant_alone(steps);
        plant.keep(p.cpu_s, p.wall_s);
        for (int level = 1; level <= 3; ++level) {
            full_run(level_run[level - 1], level, "");
        }
        full_run(ap, 2, "", 250.0);
        full_run(lg, 2, log_path);
    }
    std::remove(log_path.c_str());
    const double bare_us = bare.cpu_s / steps * 1e6;
    const double plant_us = plant.cpu_s / steps * 1e6;
    std::printf("bench_sil: one core, plant step %.3f s (%.0f Hz), best of %d repeats (taken in turn), thread CPU "
                "time (wall time of the same repeat in brackets)\n",
                dt, 1.0 / dt, repeats);
    std::printf("  bare loop (ODE body + hydrodynamics):  %7.3f us/step [%7.3f]  %8.0fx real time\n", bare_us,
                bare.wall_s / steps * 1e6, dt / (bare_us * 1e-6));
    std::printf("  sil::Plant::step alone (open water):   %7.3f us/step [%7.3f]  %8.0fx real time  %5.2fx bare\n",
                plant_us, plant.wall_s / steps * 1e6, dt / (plant_us * 1e-6), plant_us / bare_us);
    for (int level = 1; level <= 3; ++level) {
        const RunFigure& f = level_run[level - 1];
        std::printf("  run_one Level %d, no log:               %7.3f us/step [%7.3f]  %8.0fx real time  %5.2fx bare"
                    "  (%.0f s simulated, %s)\n",
                    level, f.us_per_step(), f.wall_us_per_step(), f.realtime(), f.us_per_step() / bare_us, f.sim_s,
                    f.outcome.c_str());
    }
    const RunFigure& l2 = level_run[1];
    std::printf("  run_one Level 2, approach only (250 s): %6.3f us/step [%7.3f]  %8.0fx real time  %5.2fx bare\n",
                ap.us_per_step(), ap.wall_us_per_step(), ap.realtime(), ap.us_per_step() / bare_us);
    std::printf("  run_one Level 2, with event log:       %7.3f us/step [%7.3f]  %8.0fx real time  %5.2fx bare\n",
                lg.us_per_step(), lg.wall_us_per_step(), lg.realtime(), lg.us_per_step() / bare_us);
    std::printf("summary: Level 2 full step / bare loop = %.2f over the whole run, %.2f in open water (goal <= 1.5); "
                "Level 2 = %.0fx real time per core over the whole run, %.0fx in open water (goal >= 10000)\n",
                l2.us_per_step() / bare_us, ap.us_per_step() / bare_us, l2.realtime(), ap.realtime());
    return 0;
}
