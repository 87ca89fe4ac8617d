# Board table and the firmware link helper for the firmware presets (f405, m3, m7).
# Included by MdptrackQemu.cmake; only meaningful when cross compiling with
# cmake/arm-none-eabi.cmake (which sets MDPTRACK_BOARD and the CPU flags).
#
#   board          QEMU machine    linker script         SysTick clock  flash    RAM      usual MCU
#   netduinoplus2  netduinoplus2   linker/stm32f405.ld   168 MHz        1 MiB    128 KiB  STM32F405 168 MHz
#   mps2-an385     mps2-an385      linker/mps2-an385.ld   25 MHz        4 MiB    4 MiB    STM32F103 72 MHz
#   mps2-an500     mps2-an500      linker/mps2-an500.ld   25 MHz        4 MiB    4 MiB    STM32F7 216 MHz
# ("usual MCU": the flight-controller MCU of that core and its clock, MDPTRACK_CORE_CLOCK_MHZ,
# for the benches' time figures; QEMU itself has no clock.)
# (SysTick clocked from the CPU clock, CLKSOURCE = 1; flash/RAM = the linker script regions
# for code and for .data/.bss/stack.)
include_guard(GLOBAL)

# The linker scripts: linker/ of the source tree, or linker/ beside this file once installed.
if(EXISTS ${CMAKE_CURRENT_LIST_DIR}/linker)
  set(MDPTRACK_LINKER_DIR ${CMAKE_CURRENT_LIST_DIR}/linker)
else()
  set(MDPTRACK_LINKER_DIR ${CMAKE_CURRENT_LIST_DIR}/../linker)
endif()
cmake_path(NORMAL_PATH MDPTRACK_LINKER_DIR)
if(MDPTRACK_BOARD STREQUAL "netduinoplus2")
  set(MDPTRACK_QEMU_MACHINE netduinoplus2)
  set(MDPTRACK_LINKER_SCRIPT ${MDPTRACK_LINKER_DIR}/stm32f405.ld)
  set(MDPTRACK_SYSTICK_HZ 168000000)
  set(MDPTRACK_CORE_CLOCK_MHZ 168)
  set(MDPTRACK_FLASH_BYTES 1048576)
  set(MDPTRACK_RAM_BYTES 131072)
elseif(MDPTRACK_BOARD STREQUAL "mps2-an385")
  set(MDPTRACK_QEMU_MACHINE mps2-an385)
  set(MDPTRACK_LINKER_SCRIPT ${MDPTRACK_LINKER_DIR}/mps2-an385.ld)
  set(MDPTRACK_SYSTICK_HZ 25000000)
  set(MDPTRACK_CORE_CLOCK_MHZ 72)
  set(MDPTRACK_FLASH_BYTES 4194304)
  set(MDPTRACK_RAM_BYTES 4194304)
elseif(MDPTRACK_BOARD STREQUAL "mps2-an500")
  set(MDPTRACK_QEMU_MACHINE mps2-an500)
  set(MDPTRACK_LINKER_SCRIPT ${MDPTRACK_LINKER_DIR}/mps2-an500.ld)
  set(MDPTRACK_SYSTICK_HZ 25000000)
  set(MDPTRACK_CORE_CLOCK_MHZ 216)
  set(MDPTRACK_FLASH_BYTES 4194304)
  set(MDPTRACK_RAM_BYTES 4194304)
else()
  message(FATAL_ERROR "MdptrackFirmware: unknown MDPTRACK_BOARD '${MDPTRACK_BOARD}'")
endif()

# Under `qemu-system-arm -icount shift=N` every instruction takes 2^N ns of virtual time.
# N = 7 (128 ns) gives 21.504 SysTick ticks per instruction at 168 MHz and 3.2 at 25 MHz:
# more than one tick per instruction on every board, so instruction counts are exact.
set(MDPTRACK_ICOUNT_SHIFT 7)

# The link options of every firmware image, for targets and for raw link commands.
set(MDPTRACK_FIRMWARE_LINK_OPTIONS -L${MDPTRACK_LINKER_DIR} -T${MDPTRACK_LINKER_SCRIPT}
  -Wl,--gc-sections)

# mdptrack_add_firmware(<name> SOURCES <files...> [LIBS <targets...>] [STACK_SIZE <bytes>])
# Builds ${CMAKE_BINARY_DIR}/bin/<name>.elf for MDPTRACK_BOARD: linked with the board's linker
# script and --gc-sections, with the map file <name>.elf.map next to it, against
# mdptrack_platform (startup, faults, console, instruction counter), mdptrack_embedded and
# mdptrack_warnings plus LIBS (e.g. mdptrack). Prints the section sizes after each link.
function(mdptrack_add_firmware name)
  cmake_parse_arguments(ARG "" "STACK_SIZE" "SOURCES;LIBS" ${ARGN})
  if(NOT ARG_SOURCES)
    message(FATAL_ERROR "mdptrack_add_firmware(${name}): SOURCES is required")
  endif()
  add_executable(${name} ${ARG_SOURCES})
  set_target_properties(${name} PROPERTIES
    SUFFIX ".elf"
    RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin
    LINK_DEPENDS
      "${MDPTRACK_LINKER_SCRIPT};${MDPTRACK_LINKER_DIR}/mdptrack_layout.ld;${MDPTRACK_LINKER_DIR}/mdptrack_sections.ld")
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} mdptrack_platform mdptrack_embedded
    mdptrack_warnings)
  target_link_options(${name} PRIVATE
    ${MDPTRACK_FIRMWARE_LINK_OPTIONS}
    -Wl,-Map=$<TARGET_FILE:${name}>.map
    -Wl,--cref)
  if(ARG_STACK_SIZE)
    target_link_options(${name} PRIVATE -Wl,--defsym=mdptrack_stack_size=${ARG_STACK_SIZE})
  endif()
  add_custom_command(TARGET ${name} POST_BUILD
    COMMAND ${CMAKE_SIZE} $<TARGET_FILE:${name}>
    VERBATIM)
endfunction()
