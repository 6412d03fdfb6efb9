# The distributed sweep (dock-tools sweep on Dask, docs/distributed.md): pytest suites run with the
# venv's interpreter against this build's libdock_sweep module (PYTHONPATH) and dock-sweep
# (DOCK_SWEEP_BIN). Each local cluster has 2 single-threaded workers and binds 127.0.0.1 only;
# the two cluster suites hold one lock so that they do not share the 2 cores with each other.
#   dask.units    the driver's pure pieces: batch sizes, progress line, addresses
#   dask.binding  the binding against dock-sweep: command line, manifest, work list, runs, writer
#   dask.sweep    result set equal to dock-sweep's, a killed worker, a run that kills its worker
#                 twice, a running cluster, a host with another build, a scheduler that does not
#                 answer, refusals, the network rule, SIGINT
#   dask.resume   each program resumes the other's killed sweep (torn tail included)
# Without the module or dock-sweep (LIBDOCK_BUILD_PYTHON / LIBDOCK_BUILD_SIL off) the suites cannot
# run: one test is registered that fails and says why, so that such a build is not green with the
# distributed sweep untested.
if(NOT TARGET libdock_sweep OR NOT TARGET dock-sweep)
  set(_missing "")
  if(NOT TARGET libdock_sweep)
    list(APPEND _missing "the libdock_sweep module (LIBDOCK_BUILD_PYTHON=ON)")
  endif()
  if(NOT TARGET dock-sweep)
    list(APPEND _missing "dock-sweep (LIBDOCK_BUILD_SIL=ON)")
  endif()
  string(JOIN " and " _missing ${_missing})
  set(_why "the Dask sweep's suites (tests/dask) need ${_missing}, which this build does not make")
  message(WARNING "libdock: ${_why}; ctest's dask.not_built fails")
  file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/not_built.cmake" "message(FATAL_ERROR \"${_why}\")\n")
  add_test(NAME dask.not_built COMMAND "${CMAKE_COMMAND}" -P "${CMAKE_CURRENT_BINARY_DIR}/not_built.cmake")
  set_tests_properties(dask.not_built PROPERTIES LABELS "python;dask")
  return()
endif()
# A second build of the module whose runs are the fake ones of the sweep tests: the workers of a
# test cluster import it, so that they compute other numbers than the driver (its check of each
# host's first result must stop the sweep).
nanobind_add_module(libdock_sweep_fake NB_STATIC "${PROJECT_SOURCE_DIR}/sil/python/sweep_module.cpp")
target_link_libraries(libdock_sweep_fake PRIVATE sil_cli sil_sweep sil_core)
target_include_directories(libdock_sweep_fake PRIVATE "${PROJECT_SOURCE_DIR}/tests/sil")
target_compile_definitions(libdock_sweep_fake PRIVATE LIBDOCK_SWEEP_FAKE_RUN)
set(_fake_module_dir "${CMAKE_CURRENT_BINARY_DIR}/fake_module")
set_target_properties(libdock_sweep_fake PROPERTIES OUTPUT_NAME libdock_sweep
  LIBRARY_OUTPUT_DIRECTORY "${_fake_module_dir}" BUILD_RPATH "${LIBDOCK_LCM_LIBDIR}")

set(_dask_dir "${CMAKE_CURRENT_SOURCE_DIR}")
set(_dask_env "PYTHONPATH=${LIBDOCK_PYTHON_MODULE_DIR}" "DOCK_SWEEP_BIN=$<TARGET_FILE:dock-sweep>"
              "PYTHONDONTWRITEBYTECODE=1" "LIBDOCK_SWEEP_FAKE_MODULE_DIR=${_fake_module_dir}")
foreach(_suite units binding sweep resume)
  add_test(NAME dask.${_suite}
           COMMAND "${LIBDOCK_PYTHON}" -m pytest "${_dask_dir}/test_dask_${_suite}.py" -q -p no:cacheprovider
                   --rootdir "${_dask_dir}")
  set_tests_properties(dask.${_suite} PROPERTIES LABELS "python;dask" TIMEOUT 600 ENVIRONMENT "${_dask_env}")
endforeach()
set_tests_properties(dask.sweep dask.resume PROPERTIES RESOURCE_LOCK dask_local_cluster)
