# Check suites of the fuzzy rule tables and of the fuzzy, sideslip and sliding-path laws
# (owner: L2). Included by tests/libdock/CMakeLists.txt. A suite is registered only when its
# source exists, so this file stays configure-clean while suites are being added.
set(LIBDOCK_LAWS2_TESTS fuzzy_tables fuzzy sideslip sliding_path)
foreach(_t IN LISTS LIBDOCK_LAWS2_TESTS)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/test_${_t}.c")
    libdock_add_check_test(test_${_t} test_${_t}.c)
  endif()
endforeach()
