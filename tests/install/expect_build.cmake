# cmake -P script: builds BUILD_DIR and checks the outcome and the build's output.
#   cmake -DBUILD_DIR=<dir> -DREGEX=<regex> [-DMUST_FAIL=ON] -P expect_build.cmake
# Passes iff the build succeeds (or, with MUST_FAIL, fails) and its output matches REGEX.
include(${CMAKE_CURRENT_LIST_DIR}/../../cmake/MdptrackScriptArgs.cmake)
mdptrack_require_script_args(expect_build BUILD_DIR REGEX)
execute_process(COMMAND ${CMAKE_COMMAND} --build ${BUILD_DIR}
  RESULT_VARIABLE status OUTPUT_VARIABLE output ERROR_VARIABLE output)
message("${output}")
if(MUST_FAIL AND status EQUAL 0)
  message(FATAL_ERROR "expect_build: the build of ${BUILD_DIR} succeeded, expected a failure")
elseif(NOT MUST_FAIL AND NOT status EQUAL 0)
  message(FATAL_ERROR "expect_build: the build of ${BUILD_DIR} failed (${status})")
endif()
if(NOT output MATCHES "${REGEX}")
  message(FATAL_ERROR "expect_build: the build output does not match '${REGEX}'")
endif()
message(STATUS "expect_build: as expected")
