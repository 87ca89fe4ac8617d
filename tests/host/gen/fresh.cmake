# cmake -DGEN=<generator> [-DARGS=<a;b>] [-DSTDOUT=ON] -DOUT=<scratch file>
#       -DCOMMITTED=<committed file> -P fresh.cmake
# Runs a host_tools/gen generator into a scratch file and fails unless it is byte-identical to
# the committed file (the committed file is what this commit's generator writes).
if(STDOUT)
  execute_process(COMMAND ${GEN} ${ARGS} OUTPUT_FILE ${OUT} RESULT_VARIABLE rc)
else()
  execute_process(COMMAND ${GEN} ${OUT} ${ARGS} RESULT_VARIABLE rc)
endif()
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${GEN} failed (${rc})")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${OUT} ${COMMITTED}
  RESULT_VARIABLE differ)
if(NOT differ EQUAL 0)
  file(READ ${COMMITTED} committed_text LIMIT 400)
  string(REGEX MATCH "Made by `[^`]*`" how "${committed_text}")
  message(FATAL_ERROR "${COMMITTED} is stale: ${OUT} differs. Regenerate it (${how}).")
endif()
message(STATUS "${COMMITTED}: fresh")
