# bench_coverage: zero the counters, run the host unit tests (the host.* CTest tests), then
# print lib/'s coverage as bench keys: lib/'s lines as run from lib/'s objects and from the
# tests' own (inline functions of lib/'s headers). Branch outcomes are gcov's, without the ones gcov marks
# unreachable (gcovr --exclude-unreachable-branches) and without exception edges
# (--exclude-throw-branches): lib/ ships built with -fno-exceptions and has no such edge; they
# appear only where a test, compiled with exceptions, inlines a lib/ header function that calls
# a function not declared noexcept (the edge is the test's unwinding, not a lib/ outcome).
# Reports in ${BUILD_DIR}/coverage/: lib.txt (per file: lines, and the lines never run),
# lib_branches.txt (per file: branch outcomes, and the lines with an outcome never taken),
# lib.json (every line and branch), and the summary the keys come from.
file(GLOB_RECURSE old_counts ${BUILD_DIR}/lib/*.gcda ${BUILD_DIR}/tests/*.gcda)
if(old_counts)
  file(REMOVE ${old_counts})
endif()
execute_process(COMMAND ${CTEST} --test-dir ${BUILD_DIR} -R "^host\\." -j 2
  RESULT_VARIABLE tests_rc OUTPUT_VARIABLE tests_out ERROR_VARIABLE tests_out)
if(NOT tests_rc EQUAL 0)
  message(FATAL_ERROR "coverage: host tests failed, coverage not measured:\n${tests_out}")
endif()
file(MAKE_DIRECTORY ${BUILD_DIR}/coverage)
set(gcovr_common --root ${SOURCE_DIR} --object-directory ${BUILD_DIR} ${BUILD_DIR}/lib ${BUILD_DIR}/tests
  --filter ${SOURCE_DIR}/lib/ --exclude-unreachable-branches --exclude-throw-branches)
execute_process(
  COMMAND ${GCOVR} ${gcovr_common}
    --txt ${BUILD_DIR}/coverage/lib.txt
    --json ${BUILD_DIR}/coverage/lib.json
    --json-summary ${BUILD_DIR}/coverage/summary.json
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "coverage: gcovr failed (${rc}):\n${err}")
endif()
execute_process(
  COMMAND ${GCOVR} ${gcovr_common} --branches --txt ${BUILD_DIR}/coverage/lib_branches.txt
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "coverage: gcovr (branches) failed (${rc}):\n${err}")
endif()
file(READ ${BUILD_DIR}/coverage/summary.json summary)
string(JSON lines_covered GET "${summary}" line_covered)
string(JSON lines_total GET "${summary}" line_total)
string(JSON branches_covered GET "${summary}" branch_covered)
string(JSON branches_total GET "${summary}" branch_total)
# One line per file that is not fully covered, so that a drop names its file.
string(JSON file_count LENGTH "${summary}" files)
if(file_count GREATER 0)
  math(EXPR last "${file_count} - 1")
  foreach(i RANGE ${last})
    string(JSON name GET "${summary}" files ${i} filename)
    string(JSON f_lines GET "${summary}" files ${i} line_covered)
    string(JSON f_lines_total GET "${summary}" files ${i} line_total)
    string(JSON f_branches GET "${summary}" files ${i} branch_covered)
    string(JSON f_branches_total GET "${summary}" files ${i} branch_total)
    if(NOT f_lines EQUAL f_lines_total OR NOT f_branches EQUAL f_branches_total)
      message("coverage_file: ${name} lines ${f_lines}/${f_lines_total}"
        " branches ${f_branches}/${f_branches_total}")
    endif()
  endforeach()
endif()
# Percentages to 0.1, rounded down from the counts, so that 100 means every line (or outcome).
function(coverage_pct covered total out)
  if(total EQUAL 0)
    set(${out} 100 PARENT_SCOPE)
    return()
  endif()
  math(EXPR tenths "(${covered} * 1000) / ${total}")
  math(EXPR whole "${tenths} / 10")
  math(EXPR frac "${tenths} % 10")
  if(frac EQUAL 0)
    set(${out} ${whole} PARENT_SCOPE)
  else()
    set(${out} ${whole}.${frac} PARENT_SCOPE)
  endif()
endfunction()
coverage_pct(${lines_covered} ${lines_total} line_pct)
coverage_pct(${branches_covered} ${branches_total} branch_pct)
message("lib_line_coverage_pct: ${line_pct}")
message("lib_branch_coverage_pct: ${branch_pct}")
message("lib_lines_covered: ${lines_covered}/${lines_total}")
message("lib_branches_covered: ${branches_covered}/${branches_total}")
message("coverage_detail: ${BUILD_DIR}/coverage/lib.txt ${BUILD_DIR}/coverage/lib_branches.txt")
