# Check suites of the SIL bench (C++), one ctest each.
# sil_add_check_test(<name> <sources...>)
function(sil_add_check_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE sil_core PkgConfig::CHECK)
  target_compile_features(${name} PRIVATE cxx_std_17)
  add_test(NAME sil.${name} COMMAND ${name})
  # Check's default per-case limit (4 s) trips on a loaded machine; ctest's TIMEOUT is the bound.
  set_tests_properties(sil.${name} PROPERTIES LABELS "sil" TIMEOUT 900 ENVIRONMENT "CK_DEFAULT_TIMEOUT=120")
endfunction()

# The base layer's write rule (safe_write) and SHA-256.
sil_add_check_test(test_safe_write "${CMAKE_CURRENT_SOURCE_DIR}/test_safe_write.cpp")

include("${CMAKE_CURRENT_SOURCE_DIR}/plant_tests.cmake")
include("${CMAKE_CURRENT_SOURCE_DIR}/sensing_tests.cmake")
include("${CMAKE_CURRENT_SOURCE_DIR}/vehicle_tests.cmake")
include("${CMAKE_CURRENT_SOURCE_DIR}/sweep_tests.cmake")
include("${CMAKE_CURRENT_SOURCE_DIR}/thread_tests.cmake")
