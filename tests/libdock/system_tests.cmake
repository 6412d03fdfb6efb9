# System-level Check suites of libdock: the dispatcher and the closed-loop kinematic test.
# Both need every law and the dispatcher; until all of them are in libdock/src (development) the
# suites are not registered and a message says which module is missing.
set(_libdock_system_missing "")
foreach(_m pure_pursuit pgcc cross_track fuzzy touchdown sideslip sliding_path dock_law)
  if(NOT EXISTS "${PROJECT_SOURCE_DIR}/libdock/src/${_m}.c")
    list(APPEND _libdock_system_missing ${_m})
  endif()
endforeach()
if(_libdock_system_missing)
  message(STATUS "libdock system tests (dock_law, closed_loop) not registered yet: missing ${_libdock_system_missing}")
else()
  libdock_add_check_test(test_dock_law test_dock_law.c)
  libdock_add_check_test(test_closed_loop test_closed_loop.c)
  target_include_directories(test_closed_loop PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
endif()
