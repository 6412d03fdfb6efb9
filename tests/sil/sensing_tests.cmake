# Check suites of the sensors, RNG / seeds and navigation.
sil_add_check_test(test_rng ${CMAKE_CURRENT_SOURCE_DIR}/test_rng.cpp)
sil_add_check_test(test_sensors ${CMAKE_CURRENT_SOURCE_DIR}/test_sensors.cpp)
sil_add_check_test(test_navigation ${CMAKE_CURRENT_SOURCE_DIR}/test_navigation.cpp)
sil_add_check_test(test_usbl_models ${CMAKE_CURRENT_SOURCE_DIR}/test_usbl_models.cpp)
