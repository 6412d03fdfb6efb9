# CMake toolchain file: libdock for an Arm Cortex-M4F with Debian's bare-metal GCC
# (gcc-arm-none-eabi + libnewlib-arm-none-eabi).
#   cmake -S libdock -B build-m4 -DCMAKE_TOOLCHAIN_FILE=cmake/arm-none-eabi.cmake
#   cmake --build build-m4        # -> build-m4/libdock.a
# Set ARM_NONE_EABI_PREFIX (e.g. /opt/gcc-arm/bin/arm-none-eabi-) to use another installation.
# The CPU flags below are the Cortex-M4 with its single-precision FPU, hard-float ABI, Thumb-2;
# override them with -DARM_NONE_EABI_CPU_FLAGS="..." for another core.
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)

if(NOT DEFINED ARM_NONE_EABI_PREFIX)
  set(ARM_NONE_EABI_PREFIX "arm-none-eabi-")
endif()
set(CMAKE_C_COMPILER "${ARM_NONE_EABI_PREFIX}gcc")
set(CMAKE_CXX_COMPILER "${ARM_NONE_EABI_PREFIX}g++")
set(CMAKE_ASM_COMPILER "${ARM_NONE_EABI_PREFIX}gcc")
set(CMAKE_AR "${ARM_NONE_EABI_PREFIX}ar" CACHE FILEPATH "archiver")
set(CMAKE_RANLIB "${ARM_NONE_EABI_PREFIX}ranlib" CACHE FILEPATH "ranlib")
set(CMAKE_NM "${ARM_NONE_EABI_PREFIX}nm" CACHE FILEPATH "nm")
set(CMAKE_OBJCOPY "${ARM_NONE_EABI_PREFIX}objcopy" CACHE FILEPATH "objcopy")
set(CMAKE_SIZE "${ARM_NONE_EABI_PREFIX}size" CACHE FILEPATH "size")

if(NOT DEFINED ARM_NONE_EABI_CPU_FLAGS)
  set(ARM_NONE_EABI_CPU_FLAGS "-mcpu=cortex-m4 -mfpu=fpv4-sp-d16 -mfloat-abi=hard -mthumb")
endif()
set(CMAKE_C_FLAGS_INIT "${ARM_NONE_EABI_CPU_FLAGS} -ffunction-sections -fdata-sections")
set(CMAKE_CXX_FLAGS_INIT "${ARM_NONE_EABI_CPU_FLAGS} -ffunction-sections -fdata-sections")
set(CMAKE_ASM_FLAGS_INIT "${ARM_NONE_EABI_CPU_FLAGS}")
# newlib without an OS: link test programs against the stub syscalls.
set(CMAKE_EXE_LINKER_FLAGS_INIT "--specs=nosys.specs -Wl,--gc-sections")
# No executable can run on the build machine: let CMake's compiler check build a library.
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)

set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)
