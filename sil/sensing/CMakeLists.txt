# sensing: see README.md.
sil_add_layer(sil_sensing rng.cpp seed.cpp sensors.cpp navigation.cpp sensing_settings.cpp)
target_link_libraries(sil_sensing PUBLIC sil_base Eigen3::Eigen dock_lcmtypes_cpp)
# Bit-identical random draws: no fused multiply-add contraction in the generator.
set_source_files_properties(rng.cpp PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
