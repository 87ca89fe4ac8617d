# Firmware tests, registered only in the firmware presets (f405, m3, m7):
#   fw.selftest        platform self-test in QEMU (-icount, stdin from selftest_stdin.txt)
#   fw.fail            a firmware exiting with status 1: WILL_FAIL (a failing firmware fails)
#   fw.fault           a firmware hitting a UsageFault: WILL_FAIL (faults exit non-zero)
#   fw.fault_report    the same firmware: its report names the fault, PC and CFSR
#   fw.stack_overflow  unbounded-depth recursion: WILL_FAIL (the MPU stack guard faults)
#   fw.stack_overflow_report  ... reported as a MemManage stack overflow
#   fw.timeout         a firmware that never exits: the runner's timeout must stop and fail it
#   link.*             the linker scripts' ASSERTs: links that must be rejected
#   nm_guard.lib       the nm guard on the target archive of lib/ (mdptrack)
#   nm_guard.canary    the nm guard on a canary using malloc, new, delete and float: WILL_FAIL
#   nm_guard.canary_report  ... and the guard names exactly those symbols (and, under the
#                      hard-float ABI, the VFP multiply the float arithmetic became)
mdptrack_add_qemu_test(NAME fw.selftest ELF selftest ICOUNT TIMEOUT 120 STDIN selftest_stdin.txt)
mdptrack_add_qemu_test(NAME fw.fail ELF selftest_fail WILL_FAIL)
mdptrack_add_qemu_test(NAME fw.fault ELF selftest_fault WILL_FAIL)
mdptrack_add_qemu_test(NAME fw.fault_report ELF selftest_fault)
# Passes on the output alone (the exit status is checked by fw.fault): UsageFault with
# CFSR.UNDEFINSTR (bit 16) set and a stacked PC inside the image.
set_tests_properties(fw.fault_report PROPERTIES
  PASS_REGULAR_EXPRESSION "FAULT: UsageFault pc=0x[0-9a-f]+ lr=0x[0-9a-f]+ xpsr=0x[0-9a-f]+ cfsr=0x00010000")

mdptrack_add_qemu_test(NAME fw.stack_overflow ELF selftest_stack_overflow WILL_FAIL)
mdptrack_add_qemu_test(NAME fw.stack_overflow_report ELF selftest_stack_overflow)
# Passes on the output alone (the exit status is checked by fw.stack_overflow).
set_tests_properties(fw.stack_overflow_report PROPERTIES
  PASS_REGULAR_EXPRESSION "FAULT: MemManage .*cfsr=0x[0-9a-f]+ .*\\(stack overflow\\)")

mdptrack_add_qemu_test(NAME fw.timeout ELF selftest_hang TIMEOUT 3)
# Passes only on the runner's timeout message (QEMU killed after 3 s, test failed by it).
set_tests_properties(fw.timeout PROPERTIES
  PASS_REGULAR_EXPRESSION "qemu: firmware did not exit: Process terminated due to timeout")

mdptrack_add_nm_guard(NAME nm_guard.lib LIBRARY mdptrack)

# The canary is never linked into firmware: it exists to prove the guard can fail.
add_library(nm_guard_canary STATIC nm_canary/nm_canary.cpp)
target_link_libraries(nm_guard_canary PRIVATE mdptrack_embedded)
mdptrack_add_nm_guard(NAME nm_guard.canary LIBRARY nm_guard_canary WILL_FAIL)
mdptrack_add_nm_guard(NAME nm_guard.canary_report LIBRARY nm_guard_canary)
if(MDPTRACK_FLOAT_ABI STREQUAL "hard")
  # The float multiply is one VFP instruction: no helper symbol, caught in the disassembly.
  set(canary_report "nm-guard: 3 forbidden symbol\\(s\\): _ZdlPvj _Znwj malloc\n.*nm-guard: 1 floating-point instruction\\(s\\): vmul.f32")
else()
  set(canary_report "nm-guard: 4 forbidden symbol\\(s\\): _ZdlPvj _Znwj __aeabi_fmul malloc")
endif()
set_tests_properties(nm_guard.canary_report PROPERTIES PASS_REGULAR_EXPRESSION "${canary_report}")
# The guard's findings depend on the float ABI (helper calls or VFP instructions): part of the
# f405-soft subset (label float_abi, see tests/run_all).
set_tests_properties(nm_guard.lib nm_guard.canary nm_guard.canary_report PROPERTIES
  LABELS "firmware;nm;float_abi")

# Link-time guards of the linker scripts: each canary is linked by hand with the board's
# script and must be rejected with the script's own message (or ld's region overflow).
separate_arguments(mdptrack_link_flags UNIX_COMMAND
  "${MDPTRACK_ARCH_FLAGS} ${CMAKE_EXE_LINKER_FLAGS_INIT}")
function(mdptrack_add_link_failure_test name source expected_regex)
  add_library(mdptrack_link_canary_${name} OBJECT ${source})
  target_link_libraries(mdptrack_link_canary_${name} PRIVATE mdptrack_embedded)
  target_compile_definitions(mdptrack_link_canary_${name} PRIVATE
    MDPTRACK_FLASH_BYTES=${MDPTRACK_FLASH_BYTES} MDPTRACK_RAM_BYTES=${MDPTRACK_RAM_BYTES})
  add_test(NAME link.${name}
    COMMAND ${CMAKE_CXX_COMPILER} ${mdptrack_link_flags} ${MDPTRACK_FIRMWARE_LINK_OPTIONS}
      ${ARGN} $<TARGET_OBJECTS:mdptrack_link_canary_${name}> $<TARGET_FILE:mdptrack_platform>
      -o ${CMAKE_CURRENT_BINARY_DIR}/link_${name}.elf)
  # Passes only if the link printed the expected rejection.
  set_tests_properties(link.${name} PROPERTIES
    PASS_REGULAR_EXPRESSION "${expected_regex}" TIMEOUT 60 LABELS "firmware;link")
endfunction()
mdptrack_add_link_failure_test(stack_too_small link_canary/small_main.cpp
  "mdptrack: too little stack" -Wl,--defsym=mdptrack_stack_size=1024)
mdptrack_add_link_failure_test(flash_overflow link_canary/flash_overflow.cpp
  "mdptrack: flash overflow|region `[A-Z0-9]+' overflowed")
mdptrack_add_link_failure_test(ram_overflow link_canary/ram_overflow.cpp
  "mdptrack: RAM overflow|region `[A-Z0-9]+' overflowed")

add_subdirectory(unit)  # fw.unit.*: the portable lib/ unit tests in QEMU (unit/README.md)

# The guide firmware's tests and budget gates (tests/firmware/guide/CMakeLists.txt).
if(TARGET guide)
  add_subdirectory(guide)
endif()
