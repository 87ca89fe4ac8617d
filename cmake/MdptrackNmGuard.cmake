# cmake -P script: the link-time guard on a static library built for the target.
#   cmake -DNM=<arm-none-eabi-nm> -DARCHIVE=<lib.a> [-DOBJDUMP=<arm-none-eabi-objdump>]
#         -P MdptrackNmGuard.cmake
# Fails if any object of the archive references (or defines) a symbol that a freestanding,
# heap-free, float-free library must not touch:
#   heap:             malloc free calloc realloc _sbrk (and newlib's reentrant _*_r forms)
#   operator new/delete: _Znw* _Zna* _Zdl* _Zda*
#   C++ runtime:      __cxa_* __gxx_personality*
#   soft float:       __aeabi_f* __aeabi_d*  (float/double arithmetic under -mfloat-abi=soft)
# With OBJDUMP (hard-float builds, where float arithmetic is inlined as VFP instructions and
# calls no helper) it also disassembles the archive and fails on every VFP arithmetic or
# conversion instruction (vadd, vmul, vdiv, vcvt, vcmp, vsqrt, ...). Moves between core and
# VFP registers (vmov, vldr, vstr, vpush, vpop) are allowed: the hard-float ABI passes float
# arguments in s-registers, and the float boundary reads their bits with integer code.
# On failure it prints every offending symbol with its object, and the one-line summaries
# "nm-guard: N forbidden symbol(s): <sorted names>" and
# "nm-guard: N floating-point instruction(s): <sorted mnemonics>".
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

set(fp_mnemonics "")
set(insn_count 0)
if(DEFINED OBJDUMP)
  execute_process(COMMAND ${OBJDUMP} -d ${ARCHIVE}
    RESULT_VARIABLE objdump_status OUTPUT_VARIABLE objdump_output ERROR_VARIABLE objdump_error)
  if(NOT objdump_status EQUAL 0)
    message(FATAL_ERROR "nm-guard: ${OBJDUMP} failed (${objdump_status}): ${objdump_error}")
  endif()
  # A disassembled line: "<address>:\t<encoding> \t<mnemonic>\t<operands>"; the mnemonic
  # is the word after the encoding's tab.
  string(REGEX MATCHALL "\n *[0-9a-f]+:\t" insns "${objdump_output}")
  list(LENGTH insns insn_count)
  string(REGEX MATCHALL
    "\t(v(add|sub|mul|nmul|div|sqrt|abs|neg|cvt[a-z]*|cmp|cmpe|mla|mls|nmla|nmls|fma|fms|fnma|fnms|rint[a-z]*|sel[a-z]*|maxnm|minnm)(\\.[a-z0-9.]+)?)[\t\n]"
    fp_hits "${objdump_output}")
  foreach(hit IN LISTS fp_hits)
    string(STRIP "${hit}" mnemonic)
    list(APPEND fp_mnemonics "${mnemonic}")
  endforeach()
  if(insn_count EQUAL 0)
    message(FATAL_ERROR "nm-guard: no instructions in ${ARCHIVE}: nothing was disassembled")
  endif()
endif()

if(offenders)
  list(REMOVE_DUPLICATES names)
  list(SORT names)
  list(LENGTH names name_count)
  list(JOIN offenders "\n" offender_text)
  list(JOIN names " " name_text)
  message("nm-guard: forbidden references in ${ARCHIVE}:\n${offender_text}")
  message("nm-guard: ${name_count} forbidden symbol(s): ${name_text}")
endif()
if(fp_mnemonics)
  list(REMOVE_DUPLICATES fp_mnemonics)
  list(SORT fp_mnemonics)
  list(LENGTH fp_mnemonics fp_count)
  list(JOIN fp_mnemonics " " fp_text)
  message("nm-guard: ${fp_count} floating-point instruction(s): ${fp_text}")
endif()
if(offenders OR fp_mnemonics)
  message(FATAL_ERROR "nm-guard: ${ARCHIVE} breaks the freestanding rules")
endif()
message(STATUS "nm-guard: ${ARCHIVE}: ${symbol_count} symbols, ${insn_count} instructions "
  "checked, none forbidden")
