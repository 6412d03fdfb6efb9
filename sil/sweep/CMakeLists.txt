# sweep: see README.md. The engine takes the run function as a parameter, so its tests run with a
# fake one.
sil_add_layer(sil_sweep sweep_request.cpp manifest_schema.cpp sweep_manifest.cpp result_limits.cpp results_log.cpp
  sweep_dir.cpp sweep_engine.cpp sweep_logs.cpp)
find_package(valijson REQUIRED)  # Debian libvalijson-dev: JSON Schema for nlohmann-json (header-only)
target_link_libraries(sil_sweep PUBLIC sil_run dock_lcmtypes_cpp Threads::Threads PRIVATE nlohmann_json::nlohmann_json valijson libdock_formats)
target_compile_definitions(sil_sweep PRIVATE SIL_SWEEP_VERSION="${PROJECT_VERSION}")
