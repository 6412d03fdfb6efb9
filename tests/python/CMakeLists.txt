# pytest suites of the tools (tools/src/libdock_tools), run with the venv's interpreter.
# pytest exits 5 when it collects no tests: ctest counts any non-zero exit as a failure.
# python.tools: every unit suite (the end-to-end sweep test excluded);
# python.e2e_sweep: tests/python/test_e2e_sweep.py against the real dock-sweep binary, registered
# only when the dock-sweep target exists (the binary's path is passed as DOCK_SWEEP_BIN).
set(_py_dir "${CMAKE_CURRENT_SOURCE_DIR}")
set(_py_env "MPLBACKEND=Agg" "PYTHONDONTWRITEBYTECODE=1")

add_test(NAME python.tools
         COMMAND "${LIBDOCK_PYTHON}" -m pytest "${_py_dir}" -q -p no:cacheprovider
                 --ignore=${_py_dir}/test_e2e_sweep.py)
set_tests_properties(python.tools PROPERTIES LABELS "python" TIMEOUT 600 ENVIRONMENT "${_py_env}")

if(TARGET dock-sweep)
  add_test(NAME python.e2e_sweep
           COMMAND "${CMAKE_COMMAND}" -E env "DOCK_SWEEP_BIN=$<TARGET_FILE:dock-sweep>"
                   "${LIBDOCK_PYTHON}" -m pytest "${_py_dir}/test_e2e_sweep.py" -q -p no:cacheprovider -rs)
  set_tests_properties(python.e2e_sweep PROPERTIES LABELS "python;e2e" TIMEOUT 1200 ENVIRONMENT "${_py_env}"
                       SKIP_REGULAR_EXPRESSION "[0-9]+ skipped")
endif()
