// dock-sweep: the resumable, parallel Monte Carlo sweep of SIL docking runs (docs/sweep.md).
// The command line and the engine live in sil/src/sweep.cpp; this program gives them the real
// run function, sil::run_one, and ODE's per-thread set-up for the worker threads.
#include <ode/ode.h>

#include "sil/run.hpp"
#include "sil/sweep.hpp"

int main(int argc, char** argv) {
    // ODE: initialise once per process; every thread that steps a world allocates its own ODE
    // data first and frees it at its end (ODE's threading rules; docs/toolchain notes).
    dInitODE2(0);
    int rc = sil::sweep_main(
        argc, argv, [](const sil::RunSpec& spec) { return sil::run_one(spec); },
        [] { dAllocateODEDataForThread(dAllocateMaskAll); }, [] { dCleanupODEAllDataForThread(); });
    dCloseODE();
    return rc;
}
