# cmake -P script: runs one guide firmware ELF in QEMU on an input file and checks its
# output line by line against an expectation file, each of whose lines is a regular
# expression that must match the whole output line. Also requires exit status 0.
#   -DQEMU=... -DMACHINE=... -DELF=... -DINPUT=... -DEXPECT=... [-DTIMEOUT=s]
cmake_policy(SET CMP0007 NEW)
if(NOT TIMEOUT)
  set(TIMEOUT 60)
endif()
execute_process(
  COMMAND ${QEMU} -M ${MACHINE} -display none -monitor none -serial none
    -semihosting-config enable=on,target=native -kernel ${ELF}
  INPUT_FILE ${INPUT}
  OUTPUT_VARIABLE out
  RESULT_VARIABLE rc
  TIMEOUT ${TIMEOUT})
message("${out}")
if(NOT rc STREQUAL "0")
  message(FATAL_ERROR "guide_expect: firmware exit status '${rc}', expected 0")
endif()
file(STRINGS ${EXPECT} expected)
string(REPLACE "\n" ";" got "${out}")
list(FILTER got EXCLUDE REGEX "^$")
list(LENGTH expected n_expected)
list(LENGTH got n_got)
if(NOT n_expected EQUAL n_got)
  message(FATAL_ERROR "guide_expect: ${n_got} output lines, expected ${n_expected}")
endif()
math(EXPR last "${n_expected} - 1")
foreach(i RANGE ${last})
  list(GET expected ${i} pattern)
  list(GET got ${i} line)
  if(NOT line MATCHES "^${pattern}$")
    math(EXPR lineno "${i} + 1")
    message(FATAL_ERROR "guide_expect: line ${lineno}: '${line}' does not match '${pattern}'")
  endif()
endforeach()
message("guide_expect: ${n_got} lines as expected")
