# Processor-in-the-loop tests (ctest label "pil"; docs/pil.md):
#   pil.vectors         tests/pil/vectors.txt is what make_vectors.py computes (zlib, struct)
#   pil.protocol        host link code and the firmware's framing (compiled for the host) against
#                       the vectors; the firmware's request handler behind the host's reader
#   pil.link            the link with QEMU: lifecycle, every law on the target, faults, no zombie
#   pil.runs_level1/2   PIL runs against host runs of the same identity
#   pil.runs_supervised the same with the go-around supervisor on the firmware (runs that go around)
#   pil.runs_faults     runs whose firmware fails: guidance_fault in bounded time
#   pil.cli             dock-sim --pil and dock-sweep --pil
#   pil.same_libdock    the firmware links the Cortex-M4F build's libdock.a, member for member
set(_pil "${CMAKE_CURRENT_SOURCE_DIR}")
set(_fw "${PROJECT_SOURCE_DIR}/firmware")

# The firmware's portable C (framing and request handler), compiled for the host with the
# library's warnings (libdock/CMakeLists.txt's list), linked with the host libdock.
get_directory_property(_libdock_warnings DIRECTORY "${PROJECT_SOURCE_DIR}/libdock" DEFINITION LIBDOCK_C_WARNINGS)
add_library(pil_firmware_host STATIC "${_fw}/src/pil_frame.c" "${_fw}/src/pil_server.c")
set_target_properties(pil_firmware_host PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_include_directories(pil_firmware_host PUBLIC "${_fw}/include" "${_fw}/src")
target_compile_options(pil_firmware_host PRIVATE ${_libdock_warnings})
target_link_libraries(pil_firmware_host PUBLIC libdock)

function(pil_add_check_test name)
  add_executable(${name} "${_pil}/${name}.cpp")
  target_link_libraries(${name} PRIVATE sil_core PkgConfig::CHECK ${ARGN})
  target_compile_features(${name} PRIVATE cxx_std_17)
  target_compile_options(${name} PRIVATE -Wall -Wextra -Wpedantic -Wshadow)
  target_include_directories(${name} PRIVATE "${_pil}")
endfunction()

pil_add_check_test(test_pil_protocol pil_firmware_host)
pil_add_check_test(test_pil_link)
pil_add_check_test(test_pil_runs)
add_dependencies(test_pil_link dock_pil_firmware)
add_dependencies(test_pil_runs dock_pil_firmware)

add_test(NAME pil.vectors COMMAND "${LIBDOCK_PYTHON}" "${_pil}/make_vectors.py" --check "${_pil}/vectors.txt")
add_test(NAME pil.protocol COMMAND test_pil_protocol "${_pil}/vectors.txt")
add_test(NAME pil.link COMMAND test_pil_link "${LIBDOCK_PIL_FIRMWARE}" "${LIBDOCK_PIL_FIRMWARE_MUTE}"
                               "${LIBDOCK_QEMU_SYSTEM_ARM}")
foreach(_group level1 level2 supervised faults)
  add_test(NAME pil.runs_${_group} COMMAND test_pil_runs "${LIBDOCK_PIL_FIRMWARE}" "${LIBDOCK_QEMU_SYSTEM_ARM}" ${_group})
endforeach()
set_tests_properties(pil.vectors pil.protocol pil.link pil.runs_level1 pil.runs_level2 pil.runs_supervised pil.runs_faults
  PROPERTIES LABELS "pil" TIMEOUT 600 ENVIRONMENT "CK_DEFAULT_TIMEOUT=120")

add_test(NAME pil.cli COMMAND "${LIBDOCK_PYTHON}" "${_pil}/pil_cli.py" $<TARGET_FILE:dock-sim> $<TARGET_FILE:dock-sweep>
                              "${LIBDOCK_LCMTYPES_PYTHON_DIR}" "${CMAKE_CURRENT_BINARY_DIR}" "${LIBDOCK_PIL_FIRMWARE}"
                              "${LIBDOCK_PIL_FIRMWARE_MUTE}")
set_tests_properties(pil.cli PROPERTIES LABELS "pil" TIMEOUT 600)

find_program(LIBDOCK_BASH bash REQUIRED)
add_test(NAME pil.same_libdock
  COMMAND ${LIBDOCK_BASH} "${_pil}/same_libdock.sh" "${PROJECT_SOURCE_DIR}" "${LIBDOCK_PIL_FIRMWARE_DIR}/libdock/libdock.a"
          "${CMAKE_CURRENT_BINARY_DIR}/same-libdock")
set_tests_properties(pil.same_libdock PROPERTIES LABELS "pil" TIMEOUT 600)
