# libFuzzer over every law's step (ctest label "fuzz"). fuzz.build compiles libdock and the target
# with clang + -fsanitize=fuzzer,address,undefined in this build directory (a compile separate from
# the main one); fuzz.<method> runs it for LIBDOCK_FUZZ_SECONDS (default 30) with the method forced;
# fuzz.any lets the input choose the method (including the invalid ids 0 and 8: dispatcher paths).
find_program(LIBDOCK_BASH bash REQUIRED)
set(LIBDOCK_FUZZ_SECONDS 30 CACHE STRING "Length of each bounded libFuzzer run [s]")
set(_fuzz_work "${CMAKE_CURRENT_BINARY_DIR}/work")

add_test(NAME fuzz.build
  COMMAND ${LIBDOCK_BASH} "${CMAKE_CURRENT_SOURCE_DIR}/run_fuzz.sh" build "${PROJECT_SOURCE_DIR}" "${_fuzz_work}")
set_tests_properties(fuzz.build PROPERTIES LABELS "fuzz" TIMEOUT 600 FIXTURES_SETUP libdock_fuzz_bin)

foreach(_method pure-pursuit pgcc cross-track fuzzy touchdown sideslip sliding-path any)
  add_test(NAME fuzz.${_method}
    COMMAND ${LIBDOCK_BASH} "${CMAKE_CURRENT_SOURCE_DIR}/run_fuzz.sh" run "${_fuzz_work}" ${_method}
            ${LIBDOCK_FUZZ_SECONDS})
  math(EXPR _timeout "${LIBDOCK_FUZZ_SECONDS} * 3 + 120")
  set_tests_properties(fuzz.${_method} PROPERTIES LABELS "fuzz" TIMEOUT ${_timeout}
    FIXTURES_REQUIRED libdock_fuzz_bin)
endforeach()
