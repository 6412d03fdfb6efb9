# All tests, run by ctest: Check suites for C (libdock) and C++ (sil), pytest for the tools,
# the embedded checks (heap/stdio symbols, cross-compile, install + consumer), the bounded fuzz run
# the static checks (clang-format, cppcheck MISRA C:2012), the processor-in-the-loop tests
# (tests/pil), LCM on the wire between processes (tests/wire) and the distributed sweep on a local
# Dask cluster (tests/dask).
add_subdirectory(libdock)
add_subdirectory(embedded)
add_subdirectory(fuzz)
add_subdirectory(static)
if(LIBDOCK_BUILD_SIL)
  add_subdirectory(sil)
  add_subdirectory(pil)
  add_subdirectory(wire)
endif()
add_subdirectory(python)
add_subdirectory(dask)
