# Check suites of the sensors, RNG / seeds and navigation.
sil_add_check_test(test_rng ${CMAKE_CURRENT_SOURCE_DIR}/test_rng.cpp)
sil_add_check_test(test_sensors ${CMAKE_CURRENT_SOURCE_DIR}/test_sensors.cpp)
sil_add_check_test(test_navigation_filter ${CMAKE_CURRENT_SOURCE_DIR}/test_navigation_filter.cpp)
sil_add_check_test(test_navigation_fixes ${CMAKE_CURRENT_SOURCE_DIR}/test_navigation_fixes.cpp)
sil_add_check_test(test_navigation_interface ${CMAKE_CURRENT_SOURCE_DIR}/test_navigation_interface.cpp)
sil_add_check_test(test_usbl_models ${CMAKE_CURRENT_SOURCE_DIR}/test_usbl_models.cpp)
