# vehicle: see README.md. The only layer that links libdock.
sil_add_layer(sil_vehicle methods.cpp law_settings.cpp guidance_adapter.cpp low_level_control.cpp vehicle_side.cpp
  vehicle_server.cpp)
target_link_libraries(sil_vehicle PUBLIC sil_messaging sil_sensing sil_pil libdock dock_lcmtypes_cpp)
