# pytest suites of the tools (tools/src/libdock_tools), run with the venv's interpreter.
# pytest exits 5 when it collects no tests: ctest counts any non-zero exit as a failure.
#   python.tools           every unit suite (the end-to-end sweep test excluded);
#   python.e2e_sweep       tests/python/test_e2e_sweep.py against the real dock-sweep (registered
#                          when the dock-sweep target exists; its path is passed as DOCK_SWEEP_BIN);
#   python.e2e_sweep_fake  the same test against dock-sweep-fake (the sweep engine with its fake,
#                          deterministic run function: tests/sil/sweep_tests.cmake), when defined.
# Inside pytest the e2e test is skipped only when DOCK_SWEEP_BIN is unset (plain `pytest tests/python`).
set(_py_dir "${CMAKE_CURRENT_SOURCE_DIR}")
set(_py_env "MPLBACKEND=Agg" "PYTHONDONTWRITEBYTECODE=1")

add_test(NAME python.tools
         COMMAND "${LIBDOCK_PYTHON}" -m pytest "${_py_dir}" -q -p no:cacheprovider
                 "--ignore=${_py_dir}/test_e2e_sweep.py")
set_tests_properties(python.tools PROPERTIES LABELS "python" TIMEOUT 600 ENVIRONMENT "${_py_env}")

foreach(_bin dock-sweep dock-sweep-fake)
  if(TARGET ${_bin})
    string(REPLACE "dock-sweep" "e2e_sweep" _name "${_bin}")
    string(REPLACE "-" "_" _name "${_name}")
    add_test(NAME python.${_name}
             COMMAND "${CMAKE_COMMAND}" -E env "DOCK_SWEEP_BIN=$<TARGET_FILE:${_bin}>"
                     "${LIBDOCK_PYTHON}" -m pytest "${_py_dir}/test_e2e_sweep.py" -q -p no:cacheprovider -rs)
    set_tests_properties(python.${_name} PROPERTIES LABELS "python;e2e" TIMEOUT 1200 ENVIRONMENT "${_py_env}")
  endif()
endforeach()
