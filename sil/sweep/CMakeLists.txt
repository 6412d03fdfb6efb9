# sweep: see README.md. The engine takes the run function as a parameter, so its tests run with a
# fake one.
sil_add_layer(sil_sweep sweep_request.cpp sweep_manifest.cpp results_log.cpp sweep_dir.cpp sweep_engine.cpp
              sweep_logs.cpp)
target_link_libraries(sil_sweep PUBLIC sil_run dock_lcmtypes_cpp Threads::Threads PRIVATE nlohmann_json::nlohmann_json)
target_compile_definitions(sil_sweep PRIVATE SIL_SWEEP_VERSION="${PROJECT_VERSION}")
