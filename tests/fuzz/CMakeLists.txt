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

# One run per law of the table of the laws (DOCK_LAWS in dock_law.h: X(id, TAG, prefix, "name")),
# seeded with its id, and "any" (seeded with the first id past the table, an invalid id). The rows
# must carry the ids 1, 2, ... in order (dock_law_core.c checks the same at compile time).
file(READ "${PROJECT_SOURCE_DIR}/libdock/include/libdock/dock_law.h" _law_h)
string(REGEX MATCHALL "X\\([0-9]+, *[A-Z_]+, *[a-z_]+, *\"[a-z-]+\"\\)" _law_rows "${_law_h}")
set(_fuzz_runs "")
set(_n_laws 0)
foreach(_row IN LISTS _law_rows)
  string(REGEX MATCH "X\\(([0-9]+), *[A-Z_]+, *[a-z_]+, *\"([a-z-]+)\"\\)" _m "${_row}")
  math(EXPR _n_laws "${_n_laws} + 1")
  if(NOT CMAKE_MATCH_1 EQUAL _n_laws)
    message(FATAL_ERROR "tests/fuzz: row ${_n_laws} of DOCK_LAWS in dock_law.h has id ${CMAKE_MATCH_1}")
  endif()
  list(APPEND _fuzz_runs "${CMAKE_MATCH_2}:${CMAKE_MATCH_1}")
endforeach()
if(_n_laws EQUAL 0)
  message(FATAL_ERROR "tests/fuzz: read no law from DOCK_LAWS in dock_law.h")
endif()
math(EXPR _any_seed "${_n_laws} + 1")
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
