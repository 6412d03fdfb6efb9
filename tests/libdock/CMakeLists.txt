# Check suites of libdock: one executable (one Suite) per module, one ctest each.
# libdock_add_check_test(<name> <sources...>) builds tests/libdock/<sources> against libdock and Check.
function(libdock_add_check_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE libdock PkgConfig::CHECK m)
  set_target_properties(${name} PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON)
  target_compile_options(${name} PRIVATE -Wall -Wextra -Werror -Wno-float-equal)
  add_test(NAME libdock.${name} COMMAND ${name})
  set_tests_properties(libdock.${name} PROPERTIES LABELS "libdock" TIMEOUT 300)
endfunction()

# One list per group of modules (kept apart so that they can be written side by side).
include("${CMAKE_CURRENT_SOURCE_DIR}/core_tests.cmake" OPTIONAL)   # shared modules + 4 laws
include("${CMAKE_CURRENT_SOURCE_DIR}/laws2_tests.cmake" OPTIONAL)  # fuzzy, sideslip, sliding path
include("${CMAKE_CURRENT_SOURCE_DIR}/system_tests.cmake" OPTIONAL) # dispatcher, closed loop
