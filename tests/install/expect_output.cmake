# cmake -P script: runs PROGRAM and requires exit status 0 and a standard output that is byte
# for byte the content of EXPECT.
#   cmake -DPROGRAM=<executable> -DEXPECT=<file> -P expect_output.cmake
include(${CMAKE_CURRENT_LIST_DIR}/../../cmake/MdptrackScriptArgs.cmake)
mdptrack_require_script_args(expect_output PROGRAM EXPECT)
execute_process(COMMAND ${PROGRAM} RESULT_VARIABLE status OUTPUT_VARIABLE output TIMEOUT 60)
message("${output}")
if(NOT status STREQUAL "0")
  message(FATAL_ERROR "expect_output: ${PROGRAM} exited with '${status}'")
endif()
file(READ ${EXPECT} expected)
if(NOT output STREQUAL expected)
  message(FATAL_ERROR "expect_output: the output of ${PROGRAM} differs from ${EXPECT}")
endif()
message(STATUS "expect_output: the output equals ${EXPECT}")
