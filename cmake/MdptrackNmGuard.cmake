# cmake -P script: the link-time guard on a static library built for the target.
#   cmake -DNM=<arm-none-eabi-nm> -DARCHIVE=<lib.a> -P MdptrackNmGuard.cmake
# Fails if any object of the archive references (or defines) a symbol that a freestanding,
# heap-free, float-free library must not touch:
#   heap:             malloc free calloc realloc _sbrk (and newlib's reentrant _*_r forms)
#   operator new/delete: _Znw* _Zna* _Zdl* _Zda*
#   C++ runtime:      __cxa_* __gxx_personality*
#   soft float:       __aeabi_f* __aeabi_d*  (float/double arithmetic under -mfloat-abi=soft)
# On failure it prints every offending symbol with its object, and the one-line summary
# "nm-guard: N forbidden symbol(s): <sorted names>".
include(${CMAKE_CURRENT_LIST_DIR}/MdptrackScriptArgs.cmake)
mdptrack_require_script_args(MdptrackNmGuard NM ARCHIVE)
if(NOT EXISTS "${ARCHIVE}")
  message(FATAL_ERROR "nm-guard: archive ${ARCHIVE} does not exist")
endif()

# POSIX format, one line per symbol: "<archive>[<member>]: <name> <type> ..."
execute_process(COMMAND ${NM} -A -P ${ARCHIVE}
  RESULT_VARIABLE nm_status OUTPUT_VARIABLE nm_output ERROR_VARIABLE nm_error)
if(NOT nm_status EQUAL 0)
  message(FATAL_ERROR "nm-guard: ${NM} failed (${nm_status}): ${nm_error}")
endif()

set(forbidden_regex
  "^(malloc|free|calloc|realloc|_sbrk|_sbrk_r|_malloc_r|_free_r|_calloc_r|_realloc_r|_Znw.*|_Zna.*|_Zdl.*|_Zda.*|__cxa_.*|__gxx_personality.*|__aeabi_f.*|__aeabi_d.*)$")

string(REPLACE "\n" ";" lines "${nm_output}")
set(symbol_count 0)
set(offenders "")
set(names "")
foreach(line IN LISTS lines)
  if(line MATCHES "^(.*): ([^ ]+) ([A-Za-z])")
    math(EXPR symbol_count "${symbol_count} + 1")
    set(where "${CMAKE_MATCH_1}")
    set(symbol "${CMAKE_MATCH_2}")
    set(type "${CMAKE_MATCH_3}")
    if(symbol MATCHES "${forbidden_regex}")
      list(APPEND offenders "  ${symbol} (${type}) in ${where}")
      list(APPEND names "${symbol}")
    endif()
  endif()
endforeach()

if(symbol_count EQUAL 0)
  message(FATAL_ERROR "nm-guard: no symbols in ${ARCHIVE}: nothing was checked")
endif()
if(offenders)
  list(REMOVE_DUPLICATES names)
  list(SORT names)
  list(LENGTH names name_count)
  list(JOIN offenders "\n" offender_text)
  list(JOIN names " " name_text)
  message("nm-guard: forbidden references in ${ARCHIVE}:\n${offender_text}")
  message(FATAL_ERROR "nm-guard: ${name_count} forbidden symbol(s): ${name_text}")
endif()
message(STATUS "nm-guard: ${ARCHIVE}: ${symbol_count} symbols, none forbidden")
