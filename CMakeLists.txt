cmake_minimum_required(VERSION 3.20)
project(libdock VERSION 0.1.0 DESCRIPTION "Docking guidance laws for non-holonomic AUVs and their SIL bench"
        LANGUAGES C CXX)

# Parts of the project. libdock alone needs only a C99 compiler; the SIL bench, the tools and the
# tests need the packages that scripts/setup.sh installs.
option(LIBDOCK_BUILD_SIL   "Build the SIL bench (ODE + Eigen plant, dock-sim, dock-sweep)" ON)
option(LIBDOCK_BUILD_TESTS "Build and register the tests with ctest" ON)
option(LIBDOCK_BUILD_BENCH "Build the benchmarks under bench/" ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

list(APPEND CMAKE_MODULE_PATH "${PROJECT_SOURCE_DIR}/cmake")
include(GNUInstallDirs)

add_subdirectory(libdock)

if(LIBDOCK_BUILD_SIL OR LIBDOCK_BUILD_TESTS)
  find_package(PkgConfig REQUIRED)
  include(LibdockPython)
endif()

if(LIBDOCK_BUILD_SIL)
  find_package(Eigen3 3.4 REQUIRED NO_MODULE)
  pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)
  find_package(Threads REQUIRED)
  add_subdirectory(lcmtypes)
  add_subdirectory(formats)   # the manifest schema and the results' limits, read by C++ and Python
  include(LibdockFirmware)  # the processor-in-the-loop firmware (firmware/, docs/pil.md)
  add_subdirectory(sil)
endif()

if(LIBDOCK_BUILD_TESTS)
  enable_testing()
  pkg_check_modules(CHECK REQUIRED IMPORTED_TARGET check)
  add_subdirectory(tests)
endif()

if(LIBDOCK_BUILD_BENCH)
  add_subdirectory(bench)
endif()
