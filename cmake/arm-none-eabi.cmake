# Cross toolchain for the firmware presets (f405, m3, m7): arm-none-eabi-gcc, newlib-nano.
# The board (MDPTRACK_BOARD) picks the CPU; cmake/MdptrackFirmware.cmake holds the rest of
# the board table (QEMU machine, linker script, SysTick clock).
#   netduinoplus2 (STM32F405): -mcpu=cortex-m4
#   mps2-an385:                -mcpu=cortex-m3
#   mps2-an500:                -mcpu=cortex-m7
# Every board is built soft-float (-mfloat-abi=soft): the fixed-point path must not depend on
# an FPU, and any stray float or double then shows up as an __aeabi_f*/__aeabi_d* call, which
# the nm guard (tests/firmware) rejects.
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)

set(MDPTRACK_BOARD "netduinoplus2" CACHE STRING
  "Firmware board: netduinoplus2 (STM32F405), mps2-an385 (Cortex-M3), mps2-an500 (Cortex-M7)")
set_property(CACHE MDPTRACK_BOARD PROPERTY STRINGS netduinoplus2 mps2-an385 mps2-an500)

if(MDPTRACK_BOARD STREQUAL "netduinoplus2")
  set(MDPTRACK_CPU cortex-m4)
elseif(MDPTRACK_BOARD STREQUAL "mps2-an385")
  set(MDPTRACK_CPU cortex-m3)
elseif(MDPTRACK_BOARD STREQUAL "mps2-an500")
  set(MDPTRACK_CPU cortex-m7)
else()
  message(FATAL_ERROR "Unknown MDPTRACK_BOARD '${MDPTRACK_BOARD}' "
    "(expected netduinoplus2, mps2-an385 or mps2-an500)")
endif()

set(CMAKE_C_COMPILER arm-none-eabi-gcc)
set(CMAKE_CXX_COMPILER arm-none-eabi-g++)
set(CMAKE_ASM_COMPILER arm-none-eabi-gcc)
set(CMAKE_AR arm-none-eabi-ar CACHE FILEPATH "archiver")
set(CMAKE_RANLIB arm-none-eabi-ranlib CACHE FILEPATH "ranlib")
set(CMAKE_OBJCOPY arm-none-eabi-objcopy CACHE FILEPATH "objcopy")
set(CMAKE_SIZE arm-none-eabi-size CACHE FILEPATH "size")
set(CMAKE_NM arm-none-eabi-nm CACHE FILEPATH "nm")

# Nothing can be linked without a linker script and startup code, so try-compile builds a
# static library instead of an executable. The board must reach try-compile projects too.
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)
list(APPEND CMAKE_TRY_COMPILE_PLATFORM_VARIABLES MDPTRACK_BOARD)

set(MDPTRACK_ARCH_FLAGS "-mcpu=${MDPTRACK_CPU} -mthumb -mfloat-abi=soft")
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
