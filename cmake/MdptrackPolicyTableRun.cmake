# cmake -P script behind mdptrack_add_policy_table (MdptrackPolicyTable.cmake):
#   cmake -DTOOL=<mdptrack> -DCONFIG=<json> -DDIR=<output dir> -DNAME=<name> -P this file
# Writes DIR/mdptrack/tables/NAME.c and .h, and DIR/NAME.policy and DIR/NAME.model_hash, the
# model hash they were made for. Solves and packs only when the config's model hash differs
# from NAME.model_hash (or an output is missing); otherwise leaves every file untouched, so
# nothing downstream rebuilds. Fails with the tool's own message on a bad config.
include(${CMAKE_CURRENT_LIST_DIR}/MdptrackScriptArgs.cmake)
mdptrack_require_script_args(MdptrackPolicyTableRun TOOL CONFIG DIR NAME)

execute_process(COMMAND ${TOOL} solve --config ${CONFIG} --model-hash
  RESULT_VARIABLE status OUTPUT_VARIABLE hash ERROR_VARIABLE error
  OUTPUT_STRIP_TRAILING_WHITESPACE)
if(NOT status EQUAL 0)
  string(STRIP "${error}" error)
  message(FATAL_ERROR "mdptrack table ${NAME}: ${error}")
endif()

set(policy ${DIR}/${NAME}.policy)
set(hash_file ${DIR}/${NAME}.model_hash)
set(source ${DIR}/mdptrack/tables/${NAME}.c)
set(header ${DIR}/mdptrack/tables/${NAME}.h)
if(EXISTS ${hash_file} AND EXISTS ${source} AND EXISTS ${header})
  file(READ ${hash_file} cached)
  if(cached STREQUAL hash)
    message(STATUS "mdptrack table ${NAME}: model hash ${hash} unchanged, not solved again")
    return()
  endif()
endif()

file(MAKE_DIRECTORY ${DIR}/mdptrack/tables)
file(REMOVE ${hash_file})
foreach(step IN ITEMS solve pack)
  if(step STREQUAL "solve")
    set(command ${TOOL} solve --config ${CONFIG} --out ${policy})
  else()
    set(command ${TOOL} pack --policy ${policy} --config ${CONFIG} --out-c ${source})
  endif()
  execute_process(COMMAND ${command} RESULT_VARIABLE status OUTPUT_VARIABLE output
    ERROR_VARIABLE error)
  if(NOT status EQUAL 0)
    string(STRIP "${error}" error)
    message(FATAL_ERROR "mdptrack table ${NAME}: ${step} failed: ${error}")
  endif()
  string(STRIP "${output}" output)
  message(STATUS "mdptrack table ${NAME}: ${output}")
endforeach()
file(WRITE ${hash_file} "${hash}")
