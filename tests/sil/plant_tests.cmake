# Check suites of the plant.
sil_add_check_test(test_thrusters ${CMAKE_CURRENT_SOURCE_DIR}/test_thrusters.cpp)
sil_add_check_test(test_hydrodynamics ${CMAKE_CURRENT_SOURCE_DIR}/test_hydrodynamics.cpp)
sil_add_check_test(test_plant_dynamics ${CMAKE_CURRENT_SOURCE_DIR}/test_plant_dynamics.cpp)
sil_add_check_test(test_plant_contacts ${CMAKE_CURRENT_SOURCE_DIR}/test_plant_contacts.cpp)
sil_add_check_test(test_plant_step ${CMAKE_CURRENT_SOURCE_DIR}/test_plant_step.cpp)
sil_add_check_test(test_station ${CMAKE_CURRENT_SOURCE_DIR}/test_station.cpp)
