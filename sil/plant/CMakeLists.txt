# plant: see README.md.
sil_add_layer(sil_plant vehicle_params.cpp thrusters.cpp hydrodynamics.cpp station.cpp station_settings.cpp plant.cpp)
target_link_libraries(sil_plant PUBLIC sil_base Eigen3::Eigen PkgConfig::ODE Threads::Threads)
