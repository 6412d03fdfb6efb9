# Benchmarks. `cmake --build <build> --target bench_libdock` prints, for every guidance law, the
# instructions per step counted by callgrind at -O2 on x86-64 and the -fstack-usage frame of its
# step (bench/libdock_callgrind.sh). The SIL engineers add theirs in bench/sil.cmake.

# Its own copy of libdock, at -O2 (whatever the build type) with -fstack-usage.
get_target_property(_bench_libdock_sources libdock SOURCES)
list(TRANSFORM _bench_libdock_sources PREPEND "${PROJECT_SOURCE_DIR}/libdock/")
add_library(libdock_bench_o2 STATIC ${_bench_libdock_sources})
target_include_directories(libdock_bench_o2 PUBLIC "${PROJECT_SOURCE_DIR}/libdock/include")
set_target_properties(libdock_bench_o2 PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_compile_options(libdock_bench_o2 PRIVATE -O2 -fstack-usage -fno-fast-math)

add_executable(libdock_step_bench libdock_step_bench.c)
target_include_directories(libdock_step_bench PRIVATE "${PROJECT_SOURCE_DIR}/tests/libdock")
target_link_libraries(libdock_step_bench PRIVATE libdock_bench_o2 m)
set_target_properties(libdock_step_bench PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON)
target_compile_options(libdock_step_bench PRIVATE -O2 -Wall -Wextra -Werror)

find_program(LIBDOCK_BASH bash REQUIRED)
add_custom_target(bench_libdock
  COMMAND ${LIBDOCK_BASH} "${CMAKE_CURRENT_SOURCE_DIR}/libdock_callgrind.sh" "$<TARGET_FILE:libdock_step_bench>"
          "${CMAKE_CURRENT_BINARY_DIR}/CMakeFiles/libdock_bench_o2.dir" "${CMAKE_CURRENT_BINARY_DIR}/callgrind"
  DEPENDS libdock_step_bench libdock_bench_o2
  USES_TERMINAL
  COMMENT "libdock: instructions per step (callgrind) and stack per step (-fstack-usage)")

if(LIBDOCK_BUILD_SIL)
  include("${CMAKE_CURRENT_SOURCE_DIR}/sil.cmake")
endif()
