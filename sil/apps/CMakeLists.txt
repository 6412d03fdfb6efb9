# apps: see README.md. sil_cli: the command lines' shared parts and dock-sweep's command line.
# The programs are written to <build>/sil/ (build/sil/dock-sim, build/sil/dock-sweep) and
# installed with an rpath to the LCM wheel's lib dir, where liblcm.so lives.
add_library(sil_cli STATIC cli_common.cpp sweep_cli.cpp)
target_include_directories(sil_cli PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(sil_cli PUBLIC sil_sweep CLI11::CLI11)
target_compile_options(sil_cli PRIVATE -Wall -Wextra -Wpedantic -Wshadow)

foreach(_app dock-sim dock-sweep dock-vehicle)
  string(REPLACE "-" "_" _src "${_app}")
  add_executable(${_app} "${_src}.cpp")
  target_link_libraries(${_app} PRIVATE sil_cli sil_core)
  target_compile_options(${_app} PRIVATE -Wall -Wextra -Wpedantic -Wshadow)
  set_target_properties(${_app} PROPERTIES
    RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/sil"
    BUILD_RPATH "${LIBDOCK_LCM_LIBDIR}"
    INSTALL_RPATH "${LIBDOCK_LCM_LIBDIR}")
  install(TARGETS ${_app} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endforeach()
