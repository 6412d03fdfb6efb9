# The SIL bench in layers, one folder and one static library each (sil/README.md). A layer's
# library links only the layers below it, and its sources include only their headers (checked by
# the ctest static.sil_layers). Bottom up:
#   sil_base       helpers every layer may use (angles, rotations, text, parameter checks, time)
#   sil_messaging  the contract's channels, the in-process bus, the event log
#   sil_plant      the Sparus II rigid body in ODE, hydrodynamics, thrusters, the funnel station
#   sil_sensing    seeded random draws, the USBL / DVL / AHRS / depth models, the navigation filter
#   sil_pil        the processor-in-the-loop link to the Cortex-M4F firmware under QEMU
#   sil_vehicle    the vehicle computer: guidance adapter (libdock), law settings, low-level control
#   sil_run        one run: scenario, spec checks, plant side, recorder, the lock-step loop (run_one)
#   sil_sweep      the Monte Carlo sweep: request, manifest, results log, directory, engine
#   apps/          dock-sim, dock-sweep and their command lines (sil_cli); python/: libdock_sweep
# sil_core (everything up to the run) is what the tests and benchmarks of one run link.
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)

# Every layer library: C++17, includes written from the project root ("sil/<layer>/<file>.hpp").
# The global property SIL_LAYER_TARGETS lists them (the Python module builds them as PIC).
function(sil_add_layer target)
  add_library(${target} STATIC ${ARGN})
  target_compile_features(${target} PUBLIC cxx_std_17)
  target_include_directories(${target} PUBLIC "${PROJECT_SOURCE_DIR}")
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow)
  set_property(GLOBAL APPEND PROPERTY SIL_LAYER_TARGETS ${target})
endfunction()

add_subdirectory(base)
add_subdirectory(messaging)
add_subdirectory(plant)
add_subdirectory(sensing)
add_subdirectory(pil)
add_subdirectory(vehicle)
add_subdirectory(run)
add_subdirectory(sweep)

add_library(sil_core INTERFACE)
target_link_libraries(sil_core INTERFACE sil_run)

add_subdirectory(apps)
# libdock_sweep: the sweep engine and the run function as a Python module (dock-tools sweep).
add_subdirectory(python)
