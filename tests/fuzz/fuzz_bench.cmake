# Runs one libFuzzer target for a fixed number of executions and prints its bench keys:
#   fuzz_<NAME>_execs: <executed units>   fuzz_<NAME>_findings: <0 or 1>
# cmake -DFUZZER=<exe> -DNAME=<name> -DRUNS=<n> -DCORPUS=<dir> -DSEEDS=<dir> -P fuzz_bench.cmake
# A finding (a crash, an ASan/UBSan report, a trap) makes libFuzzer exit non-zero: the bench
# prints findings 1 and fails.
file(MAKE_DIRECTORY ${CORPUS})
execute_process(
  COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=1
    ${FUZZER} -runs=${RUNS} -timeout=10 -rss_limit_mb=1024 -print_final_stats=1
    ${CORPUS} ${SEEDS}
  RESULT_VARIABLE rc
  OUTPUT_VARIABLE out
  ERROR_VARIABLE out)
string(REGEX MATCH "stat::number_of_executed_units: *([0-9]+)" _ "${out}")
set(execs "${CMAKE_MATCH_1}")
if(execs STREQUAL "")
  set(execs 0)
endif()
if(rc EQUAL 0)
  set(findings 0)
else()
  set(findings 1)
endif()
message("fuzz_${NAME}_execs: ${execs}")
message("fuzz_${NAME}_findings: ${findings}")
if(NOT rc EQUAL 0)
  string(LENGTH "${out}" n)
  math(EXPR start "${n} - 3000")
  if(start LESS 0)
    set(start 0)
  endif()
  string(SUBSTRING "${out}" ${start} -1 tail)
  message(FATAL_ERROR "fuzz ${NAME}: libFuzzer exited ${rc}:\n${tail}")
endif()
