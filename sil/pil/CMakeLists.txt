# pil: see README.md.
sil_add_layer(sil_pil pil_protocol.cpp pil_link.cpp pil_session.cpp)
target_include_directories(sil_pil PUBLIC "${PROJECT_SOURCE_DIR}/firmware/include")  # the wire contract (dock_pil/pil_wire.h)
target_link_libraries(sil_pil PUBLIC sil_base Threads::Threads)
# The link's defaults: the firmware image this build makes and the QEMU it found
# (cmake/LibdockFirmware.cmake); the SIL programs build the firmware with them.
set_property(SOURCE pil_link.cpp APPEND PROPERTY COMPILE_DEFINITIONS
  "LIBDOCK_PIL_FIRMWARE_DEFAULT=\"${LIBDOCK_PIL_FIRMWARE}\"" "LIBDOCK_QEMU_DEFAULT=\"${LIBDOCK_QEMU_SYSTEM_ARM}\"")
add_dependencies(sil_pil dock_pil_firmware)
