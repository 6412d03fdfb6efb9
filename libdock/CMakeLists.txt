# libdock: the C99 guidance library. Builds alone too (cmake -S libdock -B build-libdock).
cmake_minimum_required(VERSION 3.20)
if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  project(libdock VERSION 0.1.0 LANGUAGES C)
  include(GNUInstallDirs)
endif()

# The warning set the library must stay clean with (STYLE.md); -Werror makes it a gate.
set(LIBDOCK_C_WARNINGS
  -Wall -Wextra -Wpedantic -Werror -Wconversion -Wshadow -Wdouble-promotion
  -Wfloat-equal -Wstrict-prototypes)

# One module per file pair: src/<m>.c + include/libdock/<m>.h: the shared modules, then every law
# of the table of the laws (DOCK_LAWS in dock_law.h, read by cmake/LibdockLaws.cmake), then the
# dispatcher. dock_law_core.c (the functions every law has in the same form, generated from
# DOCK_LAWS) has no header of its own. The umbrella header must include every law's header.
include("${CMAKE_CURRENT_SOURCE_DIR}/cmake/LibdockLaws.cmake")
libdock_read_laws("${CMAKE_CURRENT_SOURCE_DIR}/include/libdock/dock_law.h" LIBDOCK_LAWS LIBDOCK_LAW_NAMES)
file(READ "${CMAKE_CURRENT_SOURCE_DIR}/include/libdock/libdock.h" _libdock_umbrella)
foreach(_law IN LISTS LIBDOCK_LAWS)
  string(FIND "${_libdock_umbrella}" "#include \"libdock/${_law}.h\"" _at)
  if(_at EQUAL -1)
    message(FATAL_ERROR "libdock/include/libdock/libdock.h does not include libdock/${_law}.h (a law of DOCK_LAWS)")
  endif()
endforeach()
set(LIBDOCK_MODULES
  dock_common dock_angle dock_pid dock_ilos dock_hysteresis dock_fuzzy_tables dock_params
  ${LIBDOCK_LAWS}
  dock_law go_around)
set(LIBDOCK_SOURCES src/dock_law_core.c src/go_around_phases.c)
set(LIBDOCK_HEADERS "${CMAKE_CURRENT_SOURCE_DIR}/include/libdock/dock_types.h"
                    "${CMAKE_CURRENT_SOURCE_DIR}/include/libdock/libdock.h")
foreach(_m IN LISTS LIBDOCK_MODULES)
  list(APPEND LIBDOCK_SOURCES "src/${_m}.c")
  list(APPEND LIBDOCK_HEADERS "${CMAKE_CURRENT_SOURCE_DIR}/include/libdock/${_m}.h")
endforeach()

# Parameter names and units in the descriptor tables (dock_params.h): on for host builds, off by
# default for a cross build (firmware), where they cost flash (docs/design.md).
if(CMAKE_CROSSCOMPILING)
  set(_libdock_names_default OFF)
else()
  set(_libdock_names_default ON)
endif()
option(LIBDOCK_PARAM_NAMES "Compile parameter names and units into libdock's descriptor tables" ${_libdock_names_default})

add_library(libdock STATIC ${LIBDOCK_SOURCES})
add_library(libdock::libdock ALIAS libdock)
set_target_properties(libdock PROPERTIES
  OUTPUT_NAME dock            # libdock.a
  C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF
  PUBLIC_HEADER "${LIBDOCK_HEADERS}")
target_include_directories(libdock PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_options(libdock PRIVATE ${LIBDOCK_C_WARNINGS} -fno-fast-math)
if(LIBDOCK_PARAM_NAMES)
  target_compile_definitions(libdock PRIVATE DOCK_PARAM_NAMES=1)
else()
  target_compile_definitions(libdock PRIVATE DOCK_PARAM_NAMES=0)
endif()
# Position-independent code on hosted targets only (the SIL links libdock into executables and a
# consumer may link it into a shared object); a Cortex-M firmware image gets plain code.
if(NOT CMAKE_CROSSCOMPILING)
  set_target_properties(libdock PROPERTIES POSITION_INDEPENDENT_CODE ON)
endif()
# libm for the f maths functions on hosted targets.
if(UNIX AND NOT CMAKE_CROSSCOMPILING)
  target_link_libraries(libdock PUBLIC m)
endif()

# Install: headers, library and a CMake package (find_package(libdock) -> libdock::libdock).
include(CMakePackageConfigHelpers)
install(TARGETS libdock EXPORT libdockTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  PUBLIC_HEADER DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/libdock)
install(EXPORT libdockTargets NAMESPACE libdock:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/libdock)
configure_package_config_file("${CMAKE_CURRENT_SOURCE_DIR}/cmake/libdockConfig.cmake.in"
  "${CMAKE_CURRENT_BINARY_DIR}/libdockConfig.cmake"
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/libdock)
write_basic_package_version_file("${CMAKE_CURRENT_BINARY_DIR}/libdockConfigVersion.cmake"
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/libdockConfig.cmake"
  "${CMAKE_CURRENT_BINARY_DIR}/libdockConfigVersion.cmake"
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/libdock)
