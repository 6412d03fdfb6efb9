# Check suites of the vehicle side: low-level control, the loop (sil::run_one: its runs, test_run; its
# event log, test_run_log; its rules without a run, test_run_rules), the ALOS entry law in the closed
# loop (test_alos_entry_run) and the dock-sim command line (the real binary, run from ctest), plus a
# Python read-back of its log.
sil_add_check_test(test_control "${CMAKE_CURRENT_LIST_DIR}/test_control.cpp")
sil_add_check_test(test_run "${CMAKE_CURRENT_LIST_DIR}/test_run.cpp")
sil_add_check_test(test_run_log "${CMAKE_CURRENT_LIST_DIR}/test_run_log.cpp")
sil_add_check_test(test_run_rules "${CMAKE_CURRENT_LIST_DIR}/test_run_rules.cpp")
sil_add_check_test(test_bus "${CMAKE_CURRENT_LIST_DIR}/test_bus.cpp")
sil_add_check_test(test_lcm_link "${CMAKE_CURRENT_LIST_DIR}/test_lcm_link.cpp")
sil_add_check_test(test_guidance "${CMAKE_CURRENT_LIST_DIR}/test_guidance.cpp")
  add_executable(test_cli "${CMAKE_CURRENT_LIST_DIR}/test_cli.cpp")
  target_link_libraries(test_cli PRIVATE PkgConfig::CHECK)
  target_compile_features(test_cli PRIVATE cxx_std_17)
  add_dependencies(test_cli dock-sim)
  add_test(NAME sil.test_cli COMMAND test_cli $<TARGET_FILE:dock-sim>)
  set_tests_properties(sil.test_cli PROPERTIES LABELS "sil" TIMEOUT 300)
  add_test(NAME sil.dock_sim_log_python
           COMMAND "${LIBDOCK_PYTHON}" "${CMAKE_CURRENT_LIST_DIR}/read_log.py" $<TARGET_FILE:dock-sim>
                   "${LIBDOCK_LCMTYPES_PYTHON_DIR}" "${CMAKE_CURRENT_BINARY_DIR}")
  set_tests_properties(sil.dock_sim_log_python PROPERTIES LABELS "sil" TIMEOUT 120)
sil_add_check_test(test_alos_entry_run "${CMAKE_CURRENT_LIST_DIR}/test_alos_entry_run.cpp")
sil_add_check_test(test_go_around_runs "${CMAKE_CURRENT_LIST_DIR}/test_go_around_runs.cpp")
