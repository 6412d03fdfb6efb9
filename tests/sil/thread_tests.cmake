# Thread determinism of sil::run_one / sil::Plant (P; docs/plant.md "Threads", docs/sweep.md "Workers").
# test_thread_determinism: 63 station-contact runs on 1, 2 and 4 threads must be bit-identical; two
# plants colliding in two threads at once; ODE's global random seed untouched; runs replayed alone
# by dock-sim (its path is the test's argument) give the same bytes.
  add_executable(test_thread_determinism "${CMAKE_CURRENT_LIST_DIR}/test_thread_determinism.cpp")
  target_link_libraries(test_thread_determinism PRIVATE sil_core PkgConfig::CHECK)
  target_compile_features(test_thread_determinism PRIVATE cxx_std_17)
  target_compile_options(test_thread_determinism PRIVATE -Wall -Wextra)
  add_dependencies(test_thread_determinism dock-sim)
  add_test(NAME sil.test_thread_determinism COMMAND test_thread_determinism "$<TARGET_FILE:dock-sim>")
  set_tests_properties(sil.test_thread_determinism PROPERTIES LABELS "sil" TIMEOUT 900 ENVIRONMENT "CK_DEFAULT_TIMEOUT=120")
