# Static checks of the sources (ctest label "static"):
#   static.format          clang-format --dry-run --Werror over LIBDOCK_FORMAT_GLOBS (.clang-format)
#   static.misra           cppcheck 2.10 + MISRA C:2012 addon over libdock; deviations only those of
#                          misra_suppressions.txt (docs/misra.md)
#   static.misra_selftest  the same check fails on a fixture with a new violation
find_program(LIBDOCK_BASH bash REQUIRED)
find_program(LIBDOCK_CLANG_FORMAT NAMES clang-format-14 clang-format)
find_program(LIBDOCK_CPPCHECK cppcheck)

# Files under the format check, as globs relative to the source root. A folder joins the check
# when it has been formatted: add its globs here. The C++ of the SIL bench (sil/, tests/sil/) has
# its own .clang-format that inherits the root one and keeps its attached braces.
set(LIBDOCK_FORMAT_GLOBS
  "libdock/include/libdock/*.h" "libdock/src/*.c" "libdock/src/*.h"
  "tests/libdock/*.c" "tests/libdock/*.h"
  "tests/fuzz/*.c"
  "tests/embedded/*.c" "tests/embedded/consumer/*.c"
  "tests/static/*.c"
  "bench/libdock*.c"
  "firmware/src/*.c" "firmware/src/*.h" "firmware/include/dock_pil/*.h" "bench/pil_probe.c"
  "tests/pil/*.cpp" "tests/pil/*.hpp"
  "sil/*/*.cpp" "sil/*/*.hpp"
  "tests/sil/*.cpp" "tests/sil/*.hpp"
  "bench/*.cpp")

if(NOT LIBDOCK_CLANG_FORMAT)
  set(LIBDOCK_CLANG_FORMAT clang-format) # the test then fails, naming the missing tool
endif()
if(NOT LIBDOCK_CPPCHECK)
  set(LIBDOCK_CPPCHECK cppcheck)
endif()

add_test(NAME static.format
  COMMAND ${LIBDOCK_BASH} "${CMAKE_CURRENT_SOURCE_DIR}/check_format.sh" "${LIBDOCK_CLANG_FORMAT}"
          "${PROJECT_SOURCE_DIR}" ${LIBDOCK_FORMAT_GLOBS})
add_test(NAME static.misra
  COMMAND ${LIBDOCK_BASH} "${CMAKE_CURRENT_SOURCE_DIR}/check_misra.sh" "${LIBDOCK_CPPCHECK}" "${PROJECT_SOURCE_DIR}")
add_test(NAME static.misra_selftest
  COMMAND ${LIBDOCK_BASH} "${CMAKE_CURRENT_SOURCE_DIR}/check_misra.sh" --selftest "${LIBDOCK_CPPCHECK}"
          "${PROJECT_SOURCE_DIR}")
set_tests_properties(static.format static.misra static.misra_selftest PROPERTIES LABELS "static" TIMEOUT 600)

# The SIL bench's layers (sil/README.md): every include runs down the layers or stays inside one,
# as each folder's README.md allows, and no units include each other in a circle; the self-test
# checks that damaged copies of sil/ are refused.
add_test(NAME static.sil_layers
  COMMAND "${LIBDOCK_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/check_sil_layers.py" "${PROJECT_SOURCE_DIR}")
add_test(NAME static.sil_layers_selftest
  COMMAND "${LIBDOCK_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/check_sil_layers.py" --selftest "${PROJECT_SOURCE_DIR}")
set_tests_properties(static.sil_layers static.sil_layers_selftest PROPERTIES LABELS "static" ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")
