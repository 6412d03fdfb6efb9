# libdock_sweep: the Python binding of the sweep engine and the run function (nanobind), for the
# distributed driver `dock-tools sweep` (docs/distributed.md). The module is written to
# <build>/python/, which the venv puts on sys.path through the .pth file scripts/setup.sh writes
# (the tests set PYTHONPATH to their own build's directory).
#
# The module is a shared object that links the static sweep and SIL libraries, so those are
# compiled as position-independent code (the same objects dock-sweep and dock-sim link: both paths
# run the same machine code).
option(LIBDOCK_BUILD_PYTHON "Build the libdock_sweep Python module (nanobind) for dock-tools sweep" ON)
if(NOT LIBDOCK_BUILD_PYTHON)
  return()
endif()

set(Python_EXECUTABLE "${LIBDOCK_PYTHON}")
find_package(Python 3.11 REQUIRED COMPONENTS Interpreter Development.Module)
execute_process(
  COMMAND "${Python_EXECUTABLE}" -m nanobind --cmake_dir
  OUTPUT_VARIABLE _nb_dir OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE _nb_rc)
if(NOT _nb_rc EQUAL 0)
  message(FATAL_ERROR "libdock: ${Python_EXECUTABLE} has no nanobind (tools/requirements.txt pins nanobind==3.1.0): "
                      "run scripts/setup.sh, or configure with -DLIBDOCK_BUILD_PYTHON=OFF")
endif()
find_package(nanobind 3.1 REQUIRED CONFIG PATHS "${_nb_dir}" NO_DEFAULT_PATH)

get_property(_sil_layers GLOBAL PROPERTY SIL_LAYER_TARGETS)
set_target_properties(sil_cli ${_sil_layers} libdock PROPERTIES POSITION_INDEPENDENT_CODE ON)

nanobind_add_module(libdock_sweep NB_STATIC "${CMAKE_CURRENT_SOURCE_DIR}/sweep_module.cpp")
target_link_libraries(libdock_sweep PRIVATE sil_cli sil_sweep sil_core)
target_compile_options(libdock_sweep PRIVATE -Wall -Wextra -Wshadow)
set_target_properties(nanobind-static PROPERTIES SYSTEM ON)  # its headers: no warnings of ours
set(LIBDOCK_PYTHON_MODULE_DIR "${CMAKE_BINARY_DIR}/python" CACHE INTERNAL "where libdock_sweep is built")
set_target_properties(libdock_sweep PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY "${LIBDOCK_PYTHON_MODULE_DIR}"
  BUILD_RPATH "${LIBDOCK_LCM_LIBDIR}"
  INSTALL_RPATH "${LIBDOCK_LCM_LIBDIR}")
