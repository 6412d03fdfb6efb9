# Tests of dock-sweep (W; docs/sweep.md).
# test_sweep: Check suite of the engine with a fake run function (fast).
find_package(nlohmann_json 3 REQUIRED)  # the contract fixtures' expected.json
sil_add_check_test(test_sweep "${CMAKE_CURRENT_LIST_DIR}/test_sweep.cpp")
target_link_libraries(test_sweep PRIVATE sil_cli nlohmann_json::nlohmann_json)
target_include_directories(test_sweep PRIVATE "${CMAKE_CURRENT_LIST_DIR}")
set_tests_properties(sil.test_sweep PROPERTIES TIMEOUT 300)
# test_sweep_rules: the write rule at every output path, the lock, write errors, link faults, the
# logs of finished runs, empty values (the fake run function).
sil_add_check_test(test_sweep_rules "${CMAKE_CURRENT_LIST_DIR}/test_sweep_rules.cpp")
target_link_libraries(test_sweep_rules PRIVATE sil_cli)
target_include_directories(test_sweep_rules PRIVATE "${CMAKE_CURRENT_LIST_DIR}" "${PROJECT_SOURCE_DIR}/sil/apps")

# The kill/resume script: SIGKILL a sweep half-way, tear its last event, resume, and compare the
# result set with an uninterrupted sweep. Against the fake program (always) and the real
# dock-sweep.
add_executable(dock-sweep-fake "${CMAKE_CURRENT_LIST_DIR}/sweep_fake_main.cpp")
target_link_libraries(dock-sweep-fake PRIVATE sil_cli)
target_include_directories(dock-sweep-fake PRIVATE "${CMAKE_CURRENT_LIST_DIR}")
set_target_properties(dock-sweep-fake PROPERTIES BUILD_RPATH "${LIBDOCK_LCM_LIBDIR}")

set(_sweep_script "${CMAKE_CURRENT_LIST_DIR}/sweep_kill_resume.sh")
add_test(NAME sil.sweep_kill_resume_fake
  COMMAND bash "${_sweep_script}" "$<TARGET_FILE:dock-sweep-fake>"
          "${CMAKE_CURRENT_BINARY_DIR}/sweep_kill_resume_fake" "${LIBDOCK_PYTHON}" "${LIBDOCK_LCMTYPES_PYTHON_DIR}"
          --throttle-ms 150)
set_tests_properties(sil.sweep_kill_resume_fake PROPERTIES LABELS "sil" TIMEOUT 120)
  add_test(NAME sil.sweep_kill_resume
    COMMAND bash "${_sweep_script}" "$<TARGET_FILE:dock-sweep>"
            "${CMAKE_CURRENT_BINARY_DIR}/sweep_kill_resume_real" "${LIBDOCK_PYTHON}" "${LIBDOCK_LCMTYPES_PYTHON_DIR}"
            --throttle-ms 400)
  set_tests_properties(sil.sweep_kill_resume PROPERTIES LABELS "sil" TIMEOUT 600)
target_compile_definitions(test_sweep PRIVATE LIBDOCK_TEST_DATA_DIR="${CMAKE_SOURCE_DIR}/tests/data")

# The corruption suite (tests/corruption/corruption_suite.py, docs/sweep.md "Tests"): a finished
# 48-run sweep damaged in every way on its list (truncations at every byte of the last event, bit
# flips in headers and payloads, foreign logs, links, foreign events in the middle, out-of-range
# fields, manifests of wrong types, deep nesting), resumed with dock-sweep and read with the tools;
# they must agree, refuse with nothing changed or resume to the uninterrupted result set. Full
# list against dock-sweep-fake, a shorter one (every 7th truncation, one bit per header byte)
# against the real dock-sweep.
set(_corruption "${CMAKE_SOURCE_DIR}/tests/corruption/corruption_suite.py")
add_test(NAME sil.corruption_suite_fake
  COMMAND "${LIBDOCK_PYTHON}" "${_corruption}" "$<TARGET_FILE:dock-sweep-fake>" "${CMAKE_CURRENT_BINARY_DIR}/corruption_fake")
set_tests_properties(sil.corruption_suite_fake PROPERTIES LABELS "sil;corruption" TIMEOUT 600 ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")
add_test(NAME sil.corruption_suite
  COMMAND "${LIBDOCK_PYTHON}" "${_corruption}" "$<TARGET_FILE:dock-sweep>" "${CMAKE_CURRENT_BINARY_DIR}/corruption_real" --quick)
set_tests_properties(sil.corruption_suite PROPERTIES LABELS "sil;corruption" TIMEOUT 600 ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")

# test_sweep_kinds: the request beyond the protocol's kind (the go-around supervisor), fake runs.
sil_add_check_test(test_sweep_kinds "${CMAKE_CURRENT_LIST_DIR}/test_sweep_kinds.cpp")
target_link_libraries(test_sweep_kinds PRIVATE sil_cli)
target_include_directories(test_sweep_kinds PRIVATE "${CMAKE_CURRENT_LIST_DIR}")
