# bench_coverage: zero the counters, run the host unit tests (the host.* CTest tests), then
# print lib/'s coverage as bench keys. Branch outcomes are gcov's, without the ones gcov marks
# unreachable (gcovr --exclude-unreachable-branches); lib/ throws nothing, so no exception
# branches exist to exclude.
file(GLOB_RECURSE old_counts ${BUILD_DIR}/lib/*.gcda)
if(old_counts)
  file(REMOVE ${old_counts})
endif()
execute_process(COMMAND ${CTEST} --test-dir ${BUILD_DIR} -R "^host\\." -j 2
  RESULT_VARIABLE tests_rc OUTPUT_VARIABLE tests_out ERROR_VARIABLE tests_out)
if(NOT tests_rc EQUAL 0)
  message(FATAL_ERROR "coverage: host tests failed, coverage not measured:\n${tests_out}")
endif()
file(MAKE_DIRECTORY ${BUILD_DIR}/coverage)
execute_process(
  COMMAND ${GCOVR} --root ${SOURCE_DIR} --object-directory ${BUILD_DIR}/lib
    --filter ${SOURCE_DIR}/lib/ --exclude-unreachable-branches
    --txt ${BUILD_DIR}/coverage/lib.txt
    --json-summary ${BUILD_DIR}/coverage/summary.json
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "coverage: gcovr failed (${rc}):\n${err}")
endif()
file(READ ${BUILD_DIR}/coverage/summary.json summary)
string(JSON line_pct GET "${summary}" line_percent)
string(JSON branch_pct GET "${summary}" branch_percent)
string(JSON lines_covered GET "${summary}" line_covered)
string(JSON lines_total GET "${summary}" line_total)
string(JSON branches_covered GET "${summary}" branch_covered)
string(JSON branches_total GET "${summary}" branch_total)
message("lib_line_coverage_pct: ${line_pct}")
message("lib_branch_coverage_pct: ${branch_pct}")
message("lib_lines_covered: ${lines_covered}/${lines_total}")
message("lib_branches_covered: ${branches_covered}/${branches_total}")
message("coverage_detail: ${BUILD_DIR}/coverage/lib.txt")
