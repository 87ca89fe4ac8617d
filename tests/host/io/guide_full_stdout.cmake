# `mdptrack guide > /dev/full`: the replies are lost, so the command must exit non-zero and
# say so on stderr.
if(NOT EXISTS /dev/full)
  message(STATUS "no /dev/full on this system: nothing to check")
  return()
endif()
execute_process(COMMAND ${MDPTRACK} guide --controller heuristic
  INPUT_FILE ${REQUESTS} OUTPUT_FILE /dev/full
  RESULT_VARIABLE rc ERROR_VARIABLE err)
if(rc EQUAL 0)
  message(FATAL_ERROR "mdptrack guide > /dev/full exited 0: its replies were lost silently")
endif()
if(NOT err MATCHES "standard output")
  message(FATAL_ERROR "mdptrack guide > /dev/full: no message on stderr (got '${err}')")
endif()
message(STATUS "guide > /dev/full: exit ${rc}, ${err}")
