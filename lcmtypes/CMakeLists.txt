# The LCM message definitions, the one contract between libdock's SIL parts and the tools.
# lcm-gen (from the LCM 1.5.3 wheel, located by cmake/LibdockPython.cmake) generates:
#   C:      dock_lcmtypes_c     (static library, headers dock_<type>.h)
#   C++:    dock_lcmtypes_cpp   (interface library, headers dock/<type>.hpp)
#   Python: ${LIBDOCK_LCMTYPES_PYTHON_DIR}/dock/*.py (the tools package generates its own copy at
#           set-up, see scripts/setup.sh; this one serves the build tree's tests)
#   Java:   ${LIBDOCK_LCMTYPES_JAR} (dock_lcmtypes.jar: the classes lcm-spy, lcm-logplayer-gui and
#           any Java LCM program decode our channels with; built when a JDK is found, docs/tools.md)
# A file holds one type named after it, except those listed in LIBDOCK_LCM_TYPES_<file>.
set(LIBDOCK_LCM_FILES
  ahrs_depth_t.lcm
  dvl_t.lcm
  guidance_ref_t.lcm
  nav_estimate_t.lcm
  plant_truth_t.lcm
  run_result_t.lcm
  section_crossing_t.lcm
  thruster_cmd_t.lcm
  thrusters_t.lcm
  usbl_fix_t.lcm
  lockstep.lcm
)
# lockstep.lcm: the split run's handshake (docs/sil-loop.md, "Split processes")
set(LIBDOCK_LCM_TYPES_lockstep sim_start_t sim_step_t vehicle_state_t)
set(_gen_dir "${CMAKE_CURRENT_BINARY_DIR}/gen")
set(_c_sources "")
set(_c_headers "")
set(_cpp_headers "")
set(_py_files "${_gen_dir}/python/dock/__init__.py")
set(_lcm_abs "")
set(_java_files "")
foreach(_f IN LISTS LIBDOCK_LCM_FILES)
  get_filename_component(_stem "${_f}" NAME_WE)
  list(APPEND _lcm_abs "${CMAKE_CURRENT_SOURCE_DIR}/${_f}")
  set(_types "${_stem}")
  if(DEFINED LIBDOCK_LCM_TYPES_${_stem})
    set(_types ${LIBDOCK_LCM_TYPES_${_stem}})
  endif()
  foreach(_type IN LISTS _types)
    list(APPEND _c_sources "${_gen_dir}/c/dock_${_type}.c")
    list(APPEND _c_headers "${_gen_dir}/c/dock_${_type}.h")
    list(APPEND _cpp_headers "${_gen_dir}/cpp/dock/${_type}.hpp")
    list(APPEND _py_files "${_gen_dir}/python/dock/${_type}.py")
    list(APPEND _java_files "${_gen_dir}/java/dock/${_type}.java")
  endforeach()
endforeach()

add_custom_command(
  OUTPUT ${_c_sources} ${_c_headers} ${_cpp_headers} ${_py_files}
  COMMAND ${CMAKE_COMMAND} -E make_directory "${_gen_dir}/c" "${_gen_dir}/cpp" "${_gen_dir}/python"
  COMMAND "${LCM_GEN}" -c --c-cpath "${_gen_dir}/c" --c-hpath "${_gen_dir}/c" ${_lcm_abs}
  COMMAND "${LCM_GEN}" -x --cpp-hpath "${_gen_dir}/cpp" ${_lcm_abs}
  COMMAND "${LCM_GEN}" -p --ppath "${_gen_dir}/python" ${_lcm_abs}
  DEPENDS ${_lcm_abs}
  COMMENT "lcm-gen: generating C, C++ and Python message types"
  VERBATIM)
add_custom_target(dock_lcmtypes_gen DEPENDS ${_c_sources} ${_cpp_headers} ${_py_files})

add_library(dock_lcmtypes_c STATIC ${_c_sources})
target_include_directories(dock_lcmtypes_c PUBLIC "${_gen_dir}/c")
target_link_libraries(dock_lcmtypes_c PUBLIC lcm)
set_target_properties(dock_lcmtypes_c PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_library(dock_lcmtypes_cpp INTERFACE)
add_dependencies(dock_lcmtypes_cpp dock_lcmtypes_gen)
target_include_directories(dock_lcmtypes_cpp INTERFACE "${_gen_dir}/cpp")
target_link_libraries(dock_lcmtypes_cpp INTERFACE lcm)

set(LIBDOCK_LCMTYPES_PYTHON_DIR "${_gen_dir}/python" CACHE INTERNAL "generated Python LCM types")

# Java classes and their jar, for LCM's Java tools (lcm-spy, lcm-logplayer-gui): lcm-gen -j, then
# javac against the wheel's lcm.jar and jar. Skipped with a note when no JDK is found.
set(LIBDOCK_LCM_JAR_RUNTIME "${LIBDOCK_SITE_PACKAGES}/share/java/lcm.jar" CACHE INTERNAL "the LCM wheel's lcm.jar")
find_package(Java 1.8 COMPONENTS Development QUIET)
if(Java_JAVAC_EXECUTABLE AND Java_JAR_EXECUTABLE AND EXISTS "${LIBDOCK_LCM_JAR_RUNTIME}")
  set(_jar "${CMAKE_CURRENT_BINARY_DIR}/dock_lcmtypes.jar")
  set(_classes "${_gen_dir}/java-classes")
  add_custom_command(
    OUTPUT ${_java_files} "${_jar}"
    COMMAND ${CMAKE_COMMAND} -E rm -rf "${_gen_dir}/java" "${_classes}"
    COMMAND ${CMAKE_COMMAND} -E make_directory "${_gen_dir}/java" "${_classes}"
    COMMAND "${LCM_GEN}" -j --jpath "${_gen_dir}/java" ${_lcm_abs}
    COMMAND "${Java_JAVAC_EXECUTABLE}" -nowarn -encoding UTF-8
            -cp "${LIBDOCK_LCM_JAR_RUNTIME}" -d "${_classes}" ${_java_files}
    COMMAND "${Java_JAR_EXECUTABLE}" cf "${_jar}" -C "${_classes}" .
    DEPENDS ${_lcm_abs}
    COMMENT "lcm-gen -j, javac, jar: the Java message types (dock_lcmtypes.jar)"
    VERBATIM)
  add_custom_target(dock_lcmtypes_java ALL DEPENDS "${_jar}")
  set(LIBDOCK_LCMTYPES_JAR "${_jar}" CACHE INTERNAL "the Java message types' jar")
  message(STATUS "libdock: Java message types for lcm-spy: ${_jar} (javac ${Java_VERSION_STRING})")
else()
  set(LIBDOCK_LCMTYPES_JAR "" CACHE INTERNAL "the Java message types' jar")
  message(STATUS "libdock: no JDK found (javac and jar): the Java message types for lcm-spy are not built; "
                 "install one (Debian: default-jdk-headless) and configure again")
endif()
