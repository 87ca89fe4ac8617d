# Running firmware ELFs in qemu-system-arm, as CTest tests and as benchmarks.
#
#   mdptrack_add_qemu_test(NAME <test> ELF <target> [WILL_FAIL] [TIMEOUT <s>]
#                          [STDIN <file>] [EXPECT <file>] [ICOUNT])
#     Registers CTest test <test>: runs the ELF under QEMU (see MdptrackQemuRun.cmake for the
#     command line); the test passes iff the firmware exits with status 0 (SYS_EXIT_EXTENDED)
#     and, with EXPECT, its console output is byte for byte the file's content.
#     Installed with the package (find_package(mdptrack) of a firmware preset's install), it
#     runs an integrator's own firmware tests: ELF linked with mdptrack::qemu_testing.
#     TIMEOUT (default 60 s) is enforced twice: by the runner (kills QEMU, test fails) and by
#     CTest. STDIN feeds a file to the firmware's console input. ICOUNT adds
#     -icount shift=${MDPTRACK_ICOUNT_SHIFT} (deterministic instruction counts).
#     WILL_FAIL inverts the result (for firmware that must fail).
#
#   mdptrack_add_firmware_bench(<name> ELF <target> [STDIN <file>] [TIMEOUT <s>])
#     Adds the ELF, run with -icount, to `cmake --build --preset <p> --target bench`
#     (through mdptrack_add_bench); its `key: value` lines are printed as they come.
#
#   mdptrack_add_nm_guard(NAME <test> LIBRARY <target> [WILL_FAIL])
#     Registers a test running arm-none-eabi-nm and -objdump on the archive of LIBRARY; it
#     fails if the archive references the heap, C++ runtime support or soft-float helpers, or
#     contains VFP arithmetic instructions (see MdptrackNmGuard.cmake for the lists).
include_guard(GLOBAL)
include(${CMAKE_CURRENT_LIST_DIR}/MdptrackFirmware.cmake)

find_program(MDPTRACK_QEMU qemu-system-arm REQUIRED)
set(MDPTRACK_QEMU_RUN_SCRIPT ${CMAKE_CURRENT_LIST_DIR}/MdptrackQemuRun.cmake)
set(MDPTRACK_NM_GUARD_SCRIPT ${CMAKE_CURRENT_LIST_DIR}/MdptrackNmGuard.cmake)

# Completes the calling function's parsed ELF-runner arguments: ARG_TIMEOUT defaults to
# default_timeout_s, and a relative ARG_STDIN is taken from the calling directory.
macro(_mdptrack_qemu_defaults default_timeout_s)
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT ${default_timeout_s})
  endif()
  if(ARG_STDIN AND NOT IS_ABSOLUTE "${ARG_STDIN}")
    set(ARG_STDIN ${CMAKE_CURRENT_SOURCE_DIR}/${ARG_STDIN})
  endif()
  if(ARG_EXPECT AND NOT IS_ABSOLUTE "${ARG_EXPECT}")
    set(ARG_EXPECT ${CMAKE_CURRENT_SOURCE_DIR}/${ARG_EXPECT})
  endif()
endmacro()

# The runner command for one ELF (a list, for add_test / add_custom_target).
function(_mdptrack_qemu_command out_var elf_target timeout_s stdin_file icount)
  cmake_parse_arguments(RUN "" "EXPECT" "" ${ARGN})
  set(command ${CMAKE_COMMAND}
    -DQEMU=${MDPTRACK_QEMU}
    -DMACHINE=${MDPTRACK_QEMU_MACHINE}
    -DELF=$<TARGET_FILE:${elf_target}>
    -DTIMEOUT=${timeout_s})
  if(stdin_file)
    list(APPEND command -DSTDIN=${stdin_file})
  endif()
  if(icount)
    list(APPEND command -DICOUNT_SHIFT=${MDPTRACK_ICOUNT_SHIFT})
  endif()
  if(RUN_EXPECT)
    list(APPEND command -DEXPECT=${RUN_EXPECT})
  endif()
  list(APPEND command -P ${MDPTRACK_QEMU_RUN_SCRIPT})
  set(${out_var} "${command}" PARENT_SCOPE)
endfunction()

function(mdptrack_add_qemu_test)
  cmake_parse_arguments(ARG "WILL_FAIL;ICOUNT" "NAME;ELF;TIMEOUT;STDIN;EXPECT" "" ${ARGN})
  if(NOT ARG_NAME OR NOT ARG_ELF)
    message(FATAL_ERROR "mdptrack_add_qemu_test: NAME and ELF are required")
  endif()
  _mdptrack_qemu_defaults(60)
  _mdptrack_qemu_command(command ${ARG_ELF} ${ARG_TIMEOUT} "${ARG_STDIN}" "${ARG_ICOUNT}"
    EXPECT "${ARG_EXPECT}")
  add_test(NAME ${ARG_NAME} COMMAND ${command})
  # CTest's own limit is a backstop a little beyond the runner's.
  math(EXPR ctest_timeout "${ARG_TIMEOUT} + 10")
  set_tests_properties(${ARG_NAME} PROPERTIES TIMEOUT ${ctest_timeout} LABELS "firmware;qemu")
  if(ARG_WILL_FAIL)
    set_tests_properties(${ARG_NAME} PROPERTIES WILL_FAIL TRUE)
  endif()
endfunction()

function(mdptrack_add_firmware_bench name)
  cmake_parse_arguments(ARG "" "ELF;TIMEOUT;STDIN" "" ${ARGN})
  if(NOT ARG_ELF)
    message(FATAL_ERROR "mdptrack_add_firmware_bench(${name}): ELF is required")
  endif()
  _mdptrack_qemu_defaults(300)
  _mdptrack_qemu_command(command ${ARG_ELF} ${ARG_TIMEOUT} "${ARG_STDIN}" TRUE)
  mdptrack_add_bench(${name} COMMAND ${command} DEPENDS ${ARG_ELF})
endfunction()

function(mdptrack_add_nm_guard)
  cmake_parse_arguments(ARG "WILL_FAIL" "NAME;LIBRARY" "" ${ARGN})
  if(NOT ARG_NAME OR NOT ARG_LIBRARY)
    message(FATAL_ERROR "mdptrack_add_nm_guard: NAME and LIBRARY are required")
  endif()
  add_test(NAME ${ARG_NAME}
    COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} -DOBJDUMP=${CMAKE_OBJDUMP}
      -DARCHIVE=$<TARGET_FILE:${ARG_LIBRARY}> -P ${MDPTRACK_NM_GUARD_SCRIPT})
  set_tests_properties(${ARG_NAME} PROPERTIES TIMEOUT 60 LABELS "firmware;nm")
  if(ARG_WILL_FAIL)
    set_tests_properties(${ARG_NAME} PROPERTIES WILL_FAIL TRUE)
  endif()
endfunction()
