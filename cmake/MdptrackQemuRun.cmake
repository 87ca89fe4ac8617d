# cmake -P script: runs one firmware ELF in qemu-system-arm and returns its exit status.
#   cmake -DQEMU=<qemu-system-arm> -DMACHINE=<machine> -DELF=<elf> [-DTIMEOUT=<s>]
#         [-DSTDIN=<file>] [-DICOUNT_SHIFT=<n>] [-DEXPECT=<file>] -P MdptrackQemuRun.cmake
# QEMU command line:
#   qemu-system-arm -M <machine> -display none -monitor none -serial none
#     -semihosting-config enable=on,target=native [-icount shift=<n>] -kernel <elf>
# The firmware's console is QEMU's stdio (semihosting ":tt"); its SYS_EXIT_EXTENDED status
# becomes QEMU's exit status. The script succeeds iff that status is 0 within TIMEOUT seconds
# (default 60) and, with EXPECT, the console output equals the file's bytes; otherwise it
# fails, saying why.
include(${CMAKE_CURRENT_LIST_DIR}/MdptrackScriptArgs.cmake)
mdptrack_require_script_args(MdptrackQemuRun QEMU MACHINE ELF)
if(NOT EXISTS "${ELF}")
  message(FATAL_ERROR "qemu: firmware ${ELF} does not exist (build it first)")
endif()
if(DEFINED STDIN AND NOT EXISTS "${STDIN}")
  message(FATAL_ERROR "qemu: stdin file ${STDIN} does not exist")
endif()
if(NOT DEFINED TIMEOUT)
  set(TIMEOUT 60)
endif()

set(command ${QEMU} -M ${MACHINE} -display none -monitor none -serial none
  -semihosting-config enable=on,target=native)
if(DEFINED ICOUNT_SHIFT)
  list(APPEND command -icount shift=${ICOUNT_SHIFT})
endif()
list(APPEND command -kernel ${ELF})

if(DEFINED STDIN)
  set(input ${STDIN})
else()
  set(input /dev/null)
endif()

list(JOIN command " " command_text)
message(STATUS "qemu: ${command_text} < ${input}")
if(DEFINED EXPECT)
  if(NOT EXISTS "${EXPECT}")
    message(FATAL_ERROR "qemu: expected-output file ${EXPECT} does not exist")
  endif()
  execute_process(COMMAND ${command}
    INPUT_FILE ${input}
    TIMEOUT ${TIMEOUT}
    RESULT_VARIABLE status
    OUTPUT_VARIABLE output)
  message("${output}")
else()
  execute_process(COMMAND ${command}
    INPUT_FILE ${input}
    TIMEOUT ${TIMEOUT}
    RESULT_VARIABLE status)
endif()

if(NOT status MATCHES "^[0-9]+$")
  message(FATAL_ERROR "qemu: firmware did not exit: ${status} (timeout ${TIMEOUT} s)")
elseif(NOT status EQUAL 0)
  message(FATAL_ERROR "qemu: firmware exited with status ${status}")
endif()
if(DEFINED EXPECT)
  file(READ ${EXPECT} expected)
  if(NOT output STREQUAL expected)
    message(FATAL_ERROR "qemu: the console output differs from ${EXPECT}")
  endif()
  message(STATUS "qemu: console output equals ${EXPECT}")
endif()
message(STATUS "qemu: firmware exited with status 0")
