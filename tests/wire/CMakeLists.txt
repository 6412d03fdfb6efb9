# LCM on the wire between processes (ctest label "wire"; docs/sil-loop.md, "Three ways a run's
# messages travel"): tests/wire/wire_runs.py, one ctest per group. Every group runs inside a private
# network namespace that holds only loopback (the script enters it with unshare -n); a machine
# where that cannot be made skips them (exit 77).
set(_wire "${CMAKE_CURRENT_SOURCE_DIR}/wire_runs.py")
set(_wire_args --dock-sim $<TARGET_FILE:dock-sim> --dock-vehicle $<TARGET_FILE:dock-vehicle>
               --types "${LIBDOCK_LCMTYPES_PYTHON_DIR}" --work "${CMAKE_CURRENT_BINARY_DIR}/work"
               --lcm-jar "${LIBDOCK_LCM_JAR_RUNTIME}")
foreach(_group cli live split faults)
  add_test(NAME wire.${_group} COMMAND "${LIBDOCK_PYTHON}" "${_wire}" ${_group} ${_wire_args})
  set_tests_properties(wire.${_group} PROPERTIES LABELS "wire" TIMEOUT 600 SKIP_RETURN_CODE 77)
endforeach()
add_test(NAME pil.split COMMAND "${LIBDOCK_PYTHON}" "${_wire}" pil ${_wire_args}
                              --pil-mute "${LIBDOCK_PIL_FIRMWARE_MUTE}")
set_tests_properties(pil.split PROPERTIES LABELS "pil;wire" TIMEOUT 600 SKIP_RETURN_CODE 77)

# The tests that need a JDK: LCM's TCP hub (lcm.jar's TCPService) and the Java reader of a run log
# with the generated classes.
if(LIBDOCK_LCMTYPES_JAR)
  set(_classes "${CMAKE_CURRENT_BINARY_DIR}/java")
  add_custom_command(
    OUTPUT "${_classes}/LogReader.class"
    COMMAND ${CMAKE_COMMAND} -E make_directory "${_classes}"
    COMMAND "${Java_JAVAC_EXECUTABLE}" -encoding UTF-8 -cp "${LIBDOCK_LCM_JAR_RUNTIME}:${LIBDOCK_LCMTYPES_JAR}"
            -d "${_classes}" "${CMAKE_CURRENT_SOURCE_DIR}/LogReader.java"
    DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/LogReader.java" dock_lcmtypes_java
    COMMENT "javac: tests/wire/LogReader.java"
    VERBATIM)
  add_custom_target(wire_java_reader ALL DEPENDS "${_classes}/LogReader.class")
  add_test(NAME wire.java COMMAND "${LIBDOCK_PYTHON}" "${_wire}" java ${_wire_args}
                                  --java-classes "${LIBDOCK_LCMTYPES_JAR}:${_classes}")
  add_test(NAME wire.tcpq COMMAND "${LIBDOCK_PYTHON}" "${_wire}" tcpq ${_wire_args})
  set_tests_properties(wire.java wire.tcpq PROPERTIES LABELS "wire" TIMEOUT 600 SKIP_RETURN_CODE 77)
else()
  message(STATUS "libdock: no JDK: the tests wire.java and wire.tcpq are left out")
endif()
