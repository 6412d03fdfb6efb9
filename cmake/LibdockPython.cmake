# Locates the project's Python venv (made by scripts/setup.sh) and the LCM 1.5.3 wheel inside it,
# so that a plain `cmake -S . -B build` finds liblcm, its headers and lcm-gen without extra flags.
#
# Sets: LIBDOCK_PYTHON (interpreter), LIBDOCK_SITE_PACKAGES, LCM_GEN (lcm-gen executable),
# and imports the `lcm` CMake package (target `lcm`, the shared library; see docs/toolchain notes:
# `lcm-static` needs a GLib2::glib target that the wheel's config does not define).
set(LIBDOCK_PYTHON "" CACHE FILEPATH "Python interpreter of the venv holding the LCM wheel")
if(NOT LIBDOCK_PYTHON)
  if(EXISTS "${PROJECT_SOURCE_DIR}/.venv/bin/python")
    set(LIBDOCK_PYTHON "${PROJECT_SOURCE_DIR}/.venv/bin/python" CACHE FILEPATH "" FORCE)
  else()
    message(FATAL_ERROR
      "libdock: no Python venv found at ${PROJECT_SOURCE_DIR}/.venv.\n"
      "Run scripts/setup.sh first (it installs the Debian packages and the pinned wheels), "
      "or pass -DLIBDOCK_PYTHON=/path/to/python of an environment with lcm==1.5.3.")
  endif()
endif()

execute_process(
  COMMAND "${LIBDOCK_PYTHON}" -c "import lcm, os; print(os.path.dirname(os.path.dirname(lcm.__file__)))"
  OUTPUT_VARIABLE LIBDOCK_SITE_PACKAGES
  OUTPUT_STRIP_TRAILING_WHITESPACE
  RESULT_VARIABLE _libdock_py_rc)
if(NOT _libdock_py_rc EQUAL 0 OR NOT EXISTS "${LIBDOCK_SITE_PACKAGES}/lib/lcm/cmake/lcmConfig.cmake")
  message(FATAL_ERROR "libdock: ${LIBDOCK_PYTHON} cannot import lcm (the LCM 1.5.3 wheel). Run scripts/setup.sh.")
endif()

find_package(lcm 1.5.3 REQUIRED CONFIG PATHS "${LIBDOCK_SITE_PACKAGES}/lib/lcm/cmake" NO_DEFAULT_PATH)
set(LCM_GEN "${LIBDOCK_SITE_PACKAGES}/bin/lcm-gen")
if(NOT EXISTS "${LCM_GEN}")
  message(FATAL_ERROR "libdock: lcm-gen not found at ${LCM_GEN}")
endif()
set(LIBDOCK_LCM_LIBDIR "${LIBDOCK_SITE_PACKAGES}/lib")
message(STATUS "libdock: LCM ${lcm_VERSION} from ${LIBDOCK_SITE_PACKAGES}")
