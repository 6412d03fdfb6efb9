# messaging: see README.md.
sil_add_layer(sil_messaging bus.cpp event_log.cpp lcm_link.cpp)
target_link_libraries(sil_messaging PUBLIC sil_base dock_lcmtypes_cpp)
