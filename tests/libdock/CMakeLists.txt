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

# One suite per module, then the system-level suites: the dispatcher, the contract every law keeps
# (run over the seven method ids), every public function's error paths, the closed-loop test.
foreach(_t common angle pid ilos hysteresis pure_pursuit pgcc cross_track touchdown
           fuzzy_tables fuzzy sideslip sliding_path params dock_law law_contract api_errors closed_loop go_around)
  libdock_add_check_test(test_${_t} test_${_t}.c)
endforeach()
target_include_directories(test_closed_loop PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
# the contract suite reads docs/parameters.md (every law row listed with its range)
target_compile_definitions(test_law_contract PRIVATE LIBDOCK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_definitions(test_go_around PRIVATE LIBDOCK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
