# run: see README.md.
sil_add_layer(sil_run scenario.cpp settings.cpp run_spec_check.cpp plant_messages.cpp plant_side.cpp run_recorder.cpp remote_vehicle.cpp run.cpp)
target_link_libraries(sil_run PUBLIC sil_vehicle sil_plant sil_sensing sil_messaging sil_base)
