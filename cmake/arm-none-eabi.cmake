# Cross toolchain for the firmware presets (f405, f405-soft, m3, m7): arm-none-eabi-gcc,
# newlib-nano. The board (MDPTRACK_BOARD) picks the CPU and its FPU; MDPTRACK_FLOAT_ABI the
# float calling convention; cmake/MdptrackFirmware.cmake holds the rest of the board table
# (QEMU machine, linker script, SysTick clock).
#   netduinoplus2 (STM32F405): -mcpu=cortex-m4, FPU fpv4-sp-d16
#   mps2-an385:                -mcpu=cortex-m3, no FPU (soft only)
#   mps2-an500:                -mcpu=cortex-m7, FPU fpv5-d16
# The float ABI must match the firmware the archive is linked into: GNU ld refuses to mix
# objects that pass floats in VFP registers (hard) with objects that do not (soft). So a
# board with an FPU defaults to hard (-mfloat-abi=hard -mfpu=<fpu>, what flight-controller
# firmware uses) and MDPTRACK_FLOAT_ABI=soft builds the same code for soft-float firmware.
# lib/ computes nothing in floating point under either ABI: the nm guard rejects soft-float
# helper calls and, under hard float, VFP arithmetic instructions (tests/firmware).
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)

set(MDPTRACK_BOARD "netduinoplus2" CACHE STRING
  "Firmware board: netduinoplus2 (STM32F405), mps2-an385 (Cortex-M3), mps2-an500 (Cortex-M7)")
set_property(CACHE MDPTRACK_BOARD PROPERTY STRINGS netduinoplus2 mps2-an385 mps2-an500)

if(MDPTRACK_BOARD STREQUAL "netduinoplus2")
  set(MDPTRACK_CPU cortex-m4)
  set(MDPTRACK_FPU fpv4-sp-d16)
elseif(MDPTRACK_BOARD STREQUAL "mps2-an385")
  set(MDPTRACK_CPU cortex-m3)
  set(MDPTRACK_FPU "")
elseif(MDPTRACK_BOARD STREQUAL "mps2-an500")
  set(MDPTRACK_CPU cortex-m7)
  set(MDPTRACK_FPU fpv5-d16)
else()
  message(FATAL_ERROR "Unknown MDPTRACK_BOARD '${MDPTRACK_BOARD}' "
    "(expected netduinoplus2, mps2-an385 or mps2-an500)")
endif()

if(MDPTRACK_FPU)
  set(default_float_abi hard)
else()
  set(default_float_abi soft)
endif()
set(MDPTRACK_FLOAT_ABI ${default_float_abi} CACHE STRING
  "Float ABI of the firmware: hard (FPU, VFP register arguments) or soft")
set_property(CACHE MDPTRACK_FLOAT_ABI PROPERTY STRINGS hard soft)
if(MDPTRACK_FLOAT_ABI STREQUAL "hard")
  if(NOT MDPTRACK_FPU)
    message(FATAL_ERROR "MDPTRACK_FLOAT_ABI=hard: board '${MDPTRACK_BOARD}' has no FPU")
  endif()
  set(float_flags "-mfloat-abi=hard -mfpu=${MDPTRACK_FPU}")
elseif(MDPTRACK_FLOAT_ABI STREQUAL "soft")
  set(float_flags "-mfloat-abi=soft")
else()
  message(FATAL_ERROR "Unknown MDPTRACK_FLOAT_ABI '${MDPTRACK_FLOAT_ABI}' (expected hard or soft)")
endif()

set(CMAKE_C_COMPILER arm-none-eabi-gcc)
set(CMAKE_CXX_COMPILER arm-none-eabi-g++)
set(CMAKE_ASM_COMPILER arm-none-eabi-gcc)
set(CMAKE_AR arm-none-eabi-ar CACHE FILEPATH "archiver")
set(CMAKE_RANLIB arm-none-eabi-ranlib CACHE FILEPATH "ranlib")
set(CMAKE_OBJCOPY arm-none-eabi-objcopy CACHE FILEPATH "objcopy")
set(CMAKE_SIZE arm-none-eabi-size CACHE FILEPATH "size")
set(CMAKE_NM arm-none-eabi-nm CACHE FILEPATH "nm")
set(CMAKE_OBJDUMP arm-none-eabi-objdump CACHE FILEPATH "objdump")

# Nothing can be linked without a linker script and startup code, so try-compile builds a
# static library instead of an executable. The board must reach try-compile projects too.
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)
list(APPEND CMAKE_TRY_COMPILE_PLATFORM_VARIABLES MDPTRACK_BOARD MDPTRACK_FLOAT_ABI)

set(MDPTRACK_ARCH_FLAGS "-mcpu=${MDPTRACK_CPU} -mthumb ${float_flags}")
set(CMAKE_C_FLAGS_INIT "${MDPTRACK_ARCH_FLAGS}")
set(CMAKE_CXX_FLAGS_INIT "${MDPTRACK_ARCH_FLAGS}")
set(CMAKE_ASM_FLAGS_INIT "${MDPTRACK_ARCH_FLAGS}")
# newlib-nano supplies memcpy/memset only; startup comes from firmware/platform and there is
# no syscall layer, so anything that needs _sbrk or _write fails to link.
set(CMAKE_EXE_LINKER_FLAGS_INIT "--specs=nano.specs -nostartfiles -Wl,--gc-sections")

set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)
