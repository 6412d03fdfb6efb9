# Check suites of the sensors, RNG / seeds and navigation.
sil_add_check_test(test_rng ${CMAKE_CURRENT_SOURCE_DIR}/test_rng.cpp)
sil_add_check_test(test_sensors_usbl ${CMAKE_CURRENT_SOURCE_DIR}/test_sensors_usbl.cpp)
sil_add_check_test(test_sensors_dvl_ahrs ${CMAKE_CURRENT_SOURCE_DIR}/test_sensors_dvl_ahrs.cpp)
sil_add_check_test(test_sensors_suite ${CMAKE_CURRENT_SOURCE_DIR}/test_sensors_suite.cpp)
sil_add_check_test(test_navigation_filter ${CMAKE_CURRENT_SOURCE_DIR}/test_navigation_filter.cpp)
sil_add_check_test(test_navigation_fixes ${CMAKE_CURRENT_SOURCE_DIR}/test_navigation_fixes.cpp)
sil_add_check_test(test_navigation_interface ${CMAKE_CURRENT_SOURCE_DIR}/test_navigation_interface.cpp)
sil_add_check_test(test_usbl_models ${CMAKE_CURRENT_SOURCE_DIR}/test_usbl_models.cpp)
