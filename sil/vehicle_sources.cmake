# Vehicle side of the SIL bench (S3): low-level control, the libdock guidance adapter and the
# lock-step LCM loop behind sil::run_one. Files are listed only once they exist, so that this
# fragment stays configure-clean while the parts land.
foreach(_s low_level_control guidance_adapter loop run)
  if(EXISTS "${CMAKE_CURRENT_LIST_DIR}/src/${_s}.cpp")
    list(APPEND SIL_VEHICLE_SOURCES "${CMAKE_CURRENT_LIST_DIR}/src/${_s}.cpp")
  endif()
endforeach()
