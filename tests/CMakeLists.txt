# All tests, run by ctest: Check suites for C (libdock) and C++ (sil), pytest for the tools,
# the embedded checks (heap/stdio symbols, cross-compile, install + consumer) and the bounded fuzz run.
foreach(_part libdock embedded fuzz sil python)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${_part}/CMakeLists.txt")
    if(_part STREQUAL "sil" AND NOT LIBDOCK_BUILD_SIL)
      continue()
    endif()
    add_subdirectory(${_part})
  endif()
endforeach()
