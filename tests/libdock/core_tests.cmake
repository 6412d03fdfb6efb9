# Check suites of libdock's shared modules and of the pure-pursuit, PGCC, cross-track and touchdown
# laws (owner: L1). Included by tests/libdock/CMakeLists.txt. A suite is registered only when its
# source exists, so this file stays configure-clean while suites are being added.
set(LIBDOCK_CORE_TESTS
  common angle pid ilos hysteresis pure_pursuit pgcc cross_track touchdown)
foreach(_t IN LISTS LIBDOCK_CORE_TESTS)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/test_${_t}.c")
    libdock_add_check_test(test_${_t} test_${_t}.c)
  endif()
endforeach()
