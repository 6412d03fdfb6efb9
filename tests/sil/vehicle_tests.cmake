# Check suites of the vehicle side (S3): low-level control, the loop (sil::run_one) and the
# dock-sim command line.
sil_add_check_test(test_control "${CMAKE_CURRENT_LIST_DIR}/test_control.cpp")
sil_add_check_test(test_run "${CMAKE_CURRENT_LIST_DIR}/test_run.cpp")
