# bench_sil: speed of the SIL loop against a bare ODE + hydrodynamics loop. Included by
# bench/CMakeLists.txt (OPTIONAL). Needs the SIL bench (sil_core with run_one).
if(TARGET sil_core)
  add_executable(bench_sil "${CMAKE_CURRENT_LIST_DIR}/sil_bench.cpp")
  target_link_libraries(bench_sil PRIVATE sil_core)
  target_compile_features(bench_sil PRIVATE cxx_std_17)
  target_compile_options(bench_sil PRIVATE -Wall -Wextra -Wpedantic -Wshadow)
  # bench_rim_hit: heading change and speed loss of a hull hitting the rim (docs/plant.md).
  add_executable(bench_rim_hit "${CMAKE_CURRENT_LIST_DIR}/rim_hit.cpp")
  target_link_libraries(bench_rim_hit PRIVATE sil_core)
  target_compile_features(bench_rim_hit PRIVATE cxx_std_17)
  target_compile_options(bench_rim_hit PRIVATE -Wall -Wextra -Wpedantic -Wshadow)
  # bench_usbl_fix_rate: the USBL's fix rate against distance on a straight approach, per choice
  # of field of view, line of sight and transponder mount (docs/sensing.md).
  add_executable(bench_usbl_fix_rate "${CMAKE_CURRENT_LIST_DIR}/usbl_fix_rate.cpp")
  target_link_libraries(bench_usbl_fix_rate PRIVATE sil_core)
  target_compile_features(bench_usbl_fix_rate PRIVATE cxx_std_17)
  target_compile_options(bench_usbl_fix_rate PRIVATE -Wall -Wextra -Wpedantic -Wshadow)
endif()

# bench_pil: the processor-in-the-loop figures (firmware memory, target facts and libm, every law's
# default run on the host and in PIL; docs/pil.md). bench/pil_bench.sh.
if(TARGET sil_core AND TARGET dock_pil_firmware)
  add_executable(pil_probe_host "${CMAKE_CURRENT_LIST_DIR}/pil_probe.c")
  set_target_properties(pil_probe_host PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
  target_compile_options(pil_probe_host PRIVATE -O2 -fno-fast-math -Wall -Wextra -Werror)
  target_link_libraries(pil_probe_host PRIVATE m)
  find_program(LIBDOCK_BASH bash REQUIRED)
  add_custom_target(bench_pil
    COMMAND ${LIBDOCK_BASH} "${CMAKE_CURRENT_LIST_DIR}/pil_bench.sh" "${LIBDOCK_PYTHON}" $<TARGET_FILE:dock-sim>
            "${LIBDOCK_PIL_FIRMWARE_DIR}/dock-pil.map" "${LIBDOCK_PIL_FIRMWARE_DIR}/pil-probe.elf"
            $<TARGET_FILE:pil_probe_host> "${LIBDOCK_QEMU_SYSTEM_ARM}" "${CMAKE_CURRENT_BINARY_DIR}/pil"
    DEPENDS dock-sim pil_probe_host dock_pil_firmware
    USES_TERMINAL
    COMMENT "PIL: firmware memory, target facts, libm agreement, every law on the host and in PIL")
endif()
