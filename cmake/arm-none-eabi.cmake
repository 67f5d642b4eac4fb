# CMake toolchain file: Cortex-M4F (STM32F4) with Debian's gcc-arm-none-eabi and newlib-nano.
# Used by the fw-* presets (CMakePresets.json); MAGAV_FIRMWARE_ONLY builds only the firmware side.
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)

find_program(MAGAV_ARM_GCC arm-none-eabi-gcc)
if(NOT MAGAV_ARM_GCC)
  message(FATAL_ERROR "arm-none-eabi-gcc not found: install gcc-arm-none-eabi libnewlib-arm-none-eabi "
                      "libstdc++-arm-none-eabi-newlib (scripts/setup.sh does)")
endif()
get_filename_component(magav_arm_bin ${MAGAV_ARM_GCC} DIRECTORY)
set(CMAKE_C_COMPILER ${magav_arm_bin}/arm-none-eabi-gcc)
set(CMAKE_CXX_COMPILER ${magav_arm_bin}/arm-none-eabi-g++)
set(CMAKE_ASM_COMPILER ${magav_arm_bin}/arm-none-eabi-gcc)
set(CMAKE_OBJCOPY ${magav_arm_bin}/arm-none-eabi-objcopy CACHE FILEPATH "objcopy")
set(CMAKE_SIZE ${magav_arm_bin}/arm-none-eabi-size CACHE FILEPATH "size")
set(CMAKE_NM ${magav_arm_bin}/arm-none-eabi-nm CACHE FILEPATH "nm")

# No executables can run during configuration: test-compile static libraries only.
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)

# The M4F's single-precision FPU with the hard-float ABI; doubles are soft-float (libgcc). No FMA
# contraction, so that the model's doubles round exactly as on the host (bit-identical samples).
set(magav_mcu_flags "-mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16")
set(magav_common_flags "${magav_mcu_flags} -ffreestanding -ffunction-sections -fdata-sections -ffp-contract=off")
set(CMAKE_C_FLAGS_INIT "${magav_common_flags}")
set(CMAKE_CXX_FLAGS_INIT
    "${magav_common_flags} -fno-exceptions -fno-rtti -fno-threadsafe-statics -fno-use-cxa-atexit")
set(CMAKE_ASM_FLAGS_INIT "${magav_mcu_flags}")
# newlib-nano for memcpy/memset and libm's sqrt; our own startup code (no crt0), no syscalls and no heap
# (the images are checked for malloc after the link).
set(CMAKE_EXE_LINKER_FLAGS_INIT
    "${magav_mcu_flags} --specs=nano.specs --specs=nosys.specs -nostartfiles -Wl,--gc-sections")

set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)
