# Tests of dock-sweep (W; docs/sweep.md).
# The sweep's Check suites, one per module of sil/sweep/ (and the command line), with a fake run
# function (fast); shared fixtures in sweep_fixtures.hpp.
find_package(nlohmann_json 3 REQUIRED)  # the contract fixtures' expected.json
foreach(_suite test_sweep_request test_sweep_manifest test_results_log test_sweep_dir test_sweep_engine test_sweep_cli)
  sil_add_check_test(${_suite} "${CMAKE_CURRENT_LIST_DIR}/${_suite}.cpp")
  target_link_libraries(${_suite} PRIVATE sil_cli nlohmann_json::nlohmann_json libdock_formats)
  target_include_directories(${_suite} PRIVATE "${CMAKE_CURRENT_LIST_DIR}")
  target_compile_definitions(${_suite} PRIVATE LIBDOCK_TEST_DATA_DIR="${CMAKE_SOURCE_DIR}/tests/data")
  set_tests_properties(sil.${_suite} PROPERTIES TIMEOUT 300)
endforeach()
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

# The agreement of the two readers of each format (tests/corruption/format_agreement.py): the same
# corrupt manifests and results logs fed to dock-sweep's readers (format-probe) and the tools'
# must be refused alike, for the same reason, and the same events kept.
add_executable(format-probe "${CMAKE_CURRENT_LIST_DIR}/format_probe.cpp")
target_link_libraries(format-probe PRIVATE sil_sweep nlohmann_json::nlohmann_json)
set_target_properties(format-probe PROPERTIES BUILD_RPATH "${LIBDOCK_LCM_LIBDIR}")
add_test(NAME sil.format_agreement
  COMMAND "${LIBDOCK_PYTHON}" "${CMAKE_SOURCE_DIR}/tests/corruption/format_agreement.py" "$<TARGET_FILE:format-probe>"
          "${CMAKE_CURRENT_BINARY_DIR}/format_agreement")
set_tests_properties(sil.format_agreement PROPERTIES LABELS "sil;corruption" TIMEOUT 300 ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")

# test_sweep_kinds: the request beyond the protocol's kind (the go-around supervisor), fake runs.
sil_add_check_test(test_sweep_kinds "${CMAKE_CURRENT_LIST_DIR}/test_sweep_kinds.cpp")
target_link_libraries(test_sweep_kinds PRIVATE sil_cli)
target_include_directories(test_sweep_kinds PRIVATE "${CMAKE_CURRENT_LIST_DIR}")

# test_sweep_regions: the region studies (docs/regions.md): work lists, poses by hand, manifest,
# resume refused across axes, bad requests (fake runs), and the method hold run for real.
sil_add_check_test(test_sweep_regions "${CMAKE_CURRENT_LIST_DIR}/test_sweep_regions.cpp")
target_link_libraries(test_sweep_regions PRIVATE sil_cli)
target_include_directories(test_sweep_regions PRIVATE "${CMAKE_CURRENT_LIST_DIR}")
# A region study killed and resumed, refused across axes and kinds, one run replayed from its
# identity, bad lines (the real dock-sweep).
add_test(NAME sil.region_sweep_resume
  COMMAND bash "${CMAKE_CURRENT_LIST_DIR}/region_sweep_resume.sh" "$<TARGET_FILE:dock-sweep>"
          "${CMAKE_CURRENT_BINARY_DIR}/region_sweep_resume" "${LIBDOCK_PYTHON}" "${LIBDOCK_LCMTYPES_PYTHON_DIR}"
          --throttle-ms 300)
set_tests_properties(sil.region_sweep_resume PROPERTIES LABELS "sil" TIMEOUT 300)
