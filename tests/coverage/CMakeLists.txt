# Structural coverage of lib/ (the host-coverage preset): every host test runs on the
# gcov-instrumented library, then gcovr reports lib/'s line and branch coverage.
#   cmake --preset host-coverage && cmake --build --preset host-coverage &&
#     cmake --build --preset host-coverage --target bench_coverage
# prints lib_line_coverage_pct and lib_branch_coverage_pct, a coverage_file line per lib/ file
# not fully covered, and writes the per-file reports in build/host-coverage/coverage/
# (coverage_bench.cmake).
find_program(MDPTRACK_GCOVR gcovr REQUIRED)
add_custom_target(bench_coverage
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DGCOVR=${MDPTRACK_GCOVR} -DCTEST=${CMAKE_CTEST_COMMAND}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/coverage_bench.cmake
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR}
  USES_TERMINAL
  COMMENT "benchmark coverage")
add_dependencies(bench bench_coverage)
