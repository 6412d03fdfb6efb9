# dock-sweep: the resumable, parallel Monte Carlo sweep (W; docs/sweep.md).
# sil_sweep: the engine (work list, manifest, results log, thread pool, command line); it takes the
# run function as a parameter, so its tests run with a fake one. dock-sweep passes sil::run_one.
add_library(sil_sweep STATIC "${CMAKE_CURRENT_LIST_DIR}/src/sweep.cpp")
target_compile_features(sil_sweep PUBLIC cxx_std_17)
target_include_directories(sil_sweep PUBLIC "${CMAKE_CURRENT_LIST_DIR}/include")
target_link_libraries(sil_sweep PUBLIC dock_lcmtypes_cpp Threads::Threads)
target_compile_definitions(sil_sweep PRIVATE SIL_SWEEP_VERSION="${PROJECT_VERSION}")
target_compile_options(sil_sweep PRIVATE -Wall -Wextra -Wpedantic -Wshadow)

# The program: the engine with sil::run_one.
  add_executable(dock-sweep "${CMAKE_CURRENT_LIST_DIR}/apps/dock_sweep.cpp")
  target_link_libraries(dock-sweep PRIVATE sil_sweep sil_core)
  target_compile_options(dock-sweep PRIVATE -Wall -Wextra -Wpedantic -Wshadow)
  set_target_properties(dock-sweep PROPERTIES
    BUILD_RPATH "${LIBDOCK_LCM_LIBDIR}"
    INSTALL_RPATH "${LIBDOCK_LCM_LIBDIR}")
  install(TARGETS dock-sweep RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
