# A tiny project that uses an installed libdock the way a user would:
#   cmake -S tests/embedded/consumer -B b -DCMAKE_PREFIX_PATH=<install prefix> && cmake --build b
cmake_minimum_required(VERSION 3.20)
project(libdock_consumer LANGUAGES C)

find_package(libdock REQUIRED)

add_executable(libdock_consumer main.c)
target_link_libraries(libdock_consumer PRIVATE libdock::libdock)
set_target_properties(libdock_consumer PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
# The installed headers must be clean under a strict user build too.
target_compile_options(libdock_consumer PRIVATE -Wall -Wextra -Wpedantic -Werror -Wconversion
  -Wshadow -Wdouble-promotion -Wstrict-prototypes)
