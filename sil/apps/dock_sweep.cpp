// dock-sweep: the resumable, parallel Monte Carlo sweep of SIL docking runs (docs/sweep.md).
// The command line is sil/apps/sweep_cli.cpp, the engine sil/src/sweep_*.cpp; this program gives
// them the real run function, sil::run_one, and ODE's per-thread set-up. sil::Plant gives each
// world its own step threading and serialises the station collisions, whose OPCODE colliders
// Debian's ODE shares process-wide, so runs on threads give the same results as alone.
#include "sil/plant/plant.hpp"
#include "sil/run/run.hpp"
#include "sweep_cli.hpp"

int main(int argc, char** argv) {
    // ODE's threading rules: dInitODE2 once per process, dAllocateODEDataForThread in every thread
    // that steps a world. sil::ode_thread_init does both (once-flag + thread_local, freed when the
    // thread ends); Plant's constructor calls it too, each worker calls it first to fail early.
    return sil::sweep_main(
        argc, argv, [](const sil::RunSpec& spec) { return sil::run_one(spec); }, [] { sil::ode_thread_init(); }, {});
}
