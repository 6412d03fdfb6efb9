# The table of the laws for the build: the rows of DOCK_LAWS in libdock/include/libdock/dock_law.h,
# X(id, TAG, prefix, "name"), read once here so that no CMake file lists the laws itself.
#   libdock_read_laws(<dock_law.h> <prefixes-var> <names-var>)
# sets <prefixes-var> to the laws' C prefixes (pure_pursuit, ...) and <names-var> to their method
# names (pure-pursuit, ...), in id order. Fails the configure step when the table has no row or its
# ids are not 1, 2, ... in row order (dock_law_core.c checks the same at compile time).
function(libdock_read_laws law_h prefixes_var names_var)
  file(READ "${law_h}" _text)
  string(REGEX MATCHALL "X\\([0-9]+, *[A-Z_]+, *[a-z_]+, *\"[a-z-]+\"\\)" _rows "${_text}")
  set(_prefixes "")
  set(_names "")
  set(_n 0)
  foreach(_row IN LISTS _rows)
    string(REGEX MATCH "X\\(([0-9]+), *[A-Z_]+, *([a-z_]+), *\"([a-z-]+)\"\\)" _m "${_row}")
    math(EXPR _n "${_n} + 1")
    if(NOT CMAKE_MATCH_1 EQUAL _n)
      message(FATAL_ERROR "${law_h}: row ${_n} of DOCK_LAWS has id ${CMAKE_MATCH_1}")
    endif()
    list(APPEND _prefixes "${CMAKE_MATCH_2}")
    list(APPEND _names "${CMAKE_MATCH_3}")
  endforeach()
  if(_n EQUAL 0)
    message(FATAL_ERROR "${law_h}: no row of DOCK_LAWS found")
  endif()
  set(${prefixes_var} "${_prefixes}" PARENT_SCOPE)
  set(${names_var} "${_names}" PARENT_SCOPE)
endfunction()
