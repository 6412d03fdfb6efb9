# libFuzzer over every law's step (ctest label "fuzz"). fuzz.build compiles libdock and the target
# with clang + -fsanitize=fuzzer,address,undefined in this build directory (a compile separate from
# the main one); fuzz.<method> runs it for LIBDOCK_FUZZ_SECONDS (default 30) with the method forced;
# fuzz.any lets the input choose the method (including the invalid ids 0 and DOCK_METHOD_COUNT + 1:
# dispatcher paths).
find_program(LIBDOCK_BASH bash REQUIRED)
set(LIBDOCK_FUZZ_SECONDS 30 CACHE STRING "Length of each bounded libFuzzer run [s]")
set(_fuzz_work "${CMAKE_CURRENT_BINARY_DIR}/work")

add_test(NAME fuzz.build
  COMMAND ${LIBDOCK_BASH} "${CMAKE_CURRENT_SOURCE_DIR}/run_fuzz.sh" build "${PROJECT_SOURCE_DIR}" "${_fuzz_work}")
set_tests_properties(fuzz.build PROPERTIES LABELS "fuzz" TIMEOUT 600 FIXTURES_SETUP libdock_fuzz_bin)

# One run per law of the table of the laws (DOCK_LAWS in dock_law.h, libdock/cmake/LibdockLaws.cmake),
# seeded with its id, and "any" (seeded with the first id past the table, an invalid id).
include("${PROJECT_SOURCE_DIR}/libdock/cmake/LibdockLaws.cmake")
libdock_read_laws("${PROJECT_SOURCE_DIR}/libdock/include/libdock/dock_law.h" _fuzz_prefixes _fuzz_names)
set(_fuzz_runs "")
set(_id 0)
foreach(_name IN LISTS _fuzz_names)
  math(EXPR _id "${_id} + 1")
  list(APPEND _fuzz_runs "${_name}:${_id}")
endforeach()
math(EXPR _any_seed "${_id} + 1")
list(APPEND _fuzz_runs "any:${_any_seed}")
foreach(_run IN LISTS _fuzz_runs)
  string(REPLACE ":" ";" _pair "${_run}")
  list(GET _pair 0 _method)
  list(GET _pair 1 _seed)
  add_test(NAME fuzz.${_method}
    COMMAND ${LIBDOCK_BASH} "${CMAKE_CURRENT_SOURCE_DIR}/run_fuzz.sh" run "${_fuzz_work}" ${_method}
            ${LIBDOCK_FUZZ_SECONDS} ${_seed})
  math(EXPR _timeout "${LIBDOCK_FUZZ_SECONDS} * 3 + 120")
  set_tests_properties(fuzz.${_method} PROPERTIES LABELS "fuzz" TIMEOUT ${_timeout}
    FIXTURES_REQUIRED libdock_fuzz_bin)
endforeach()
