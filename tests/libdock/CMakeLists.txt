# Check suites of libdock: one executable (one Suite) per module, one ctest each.
# libdock_add_check_test(<name> <sources...>) builds tests/libdock/<sources> against libdock and Check.
function(libdock_add_check_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE libdock PkgConfig::CHECK m)
  set_target_properties(${name} PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON)
  target_compile_options(${name} PRIVATE -Wall -Wextra -Werror -Wno-float-equal)
  add_test(NAME libdock.${name} COMMAND ${name})
  # Check's own per-case limit (default 4 s) is a wall-clock bound that a loaded machine trips;
  # ctest's TIMEOUT is the bound that counts (docs: "no timed test that flakes").
  set_tests_properties(libdock.${name} PROPERTIES LABELS "libdock" TIMEOUT 300 ENVIRONMENT "CK_DEFAULT_TIMEOUT=120")
endfunction()

# One suite per module: the shared modules, every law of the table of the laws (DOCK_LAWS,
# libdock/cmake/LibdockLaws.cmake: each law must have its tests/libdock/test_<law>.c), then the
# system-level suites: the dispatcher, the contract every law keeps (run over every method id), every
# public function's error paths, the closed-loop test; the go-around supervisor and its contract (the
# law contract through the supervisor wrapping every method id).
include("${PROJECT_SOURCE_DIR}/libdock/cmake/LibdockLaws.cmake")
libdock_read_laws("${PROJECT_SOURCE_DIR}/libdock/include/libdock/dock_law.h" _test_laws _test_law_names)
foreach(_law IN LISTS _test_laws)
  if(NOT EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/test_${_law}.c")
    message(FATAL_ERROR "tests/libdock: the law ${_law} of DOCK_LAWS has no suite test_${_law}.c")
  endif()
endforeach()
foreach(_t common angle pid pid_limits ilos hysteresis fuzzy_tables ${_test_laws} sideslip_final params dock_law law_contract api_errors
           closed_loop go_around
           go_around_contract)
  libdock_add_check_test(test_${_t} test_${_t}.c)
endforeach()
target_include_directories(test_closed_loop PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
# the contract suite reads docs/parameters.md (every law row listed with its range)
target_compile_definitions(test_law_contract PRIVATE LIBDOCK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_definitions(test_go_around PRIVATE LIBDOCK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
