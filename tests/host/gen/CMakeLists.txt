# The committed generated files are fresh, and the bench cases cover what they claim:
#   host.gen.fresh.*   each host_tools/gen generator, run now, writes its committed file
#                      byte for byte (fresh.cmake)
#   host.gen           bench_cases_test.cpp: the rollout cases against this lib/ and the
#                      double reference (agreement bound), and their coverage
set(bench_generated ${PROJECT_SOURCE_DIR}/firmware/apps/bench/generated)
set(fresh_script ${CMAKE_CURRENT_SOURCE_DIR}/fresh.cmake)
function(mdptrack_gen_fresh_test name gen committed)
  cmake_parse_arguments(ARG "STDOUT" "" "ARGS" ${ARGN})
  add_test(NAME host.gen.fresh.${name}
    COMMAND ${CMAKE_COMMAND} -DGEN=$<TARGET_FILE:${gen}> "-DARGS=${ARG_ARGS}"
      -DSTDOUT=${ARG_STDOUT} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/${name}.fresh
      -DCOMMITTED=${committed} -P ${fresh_script})
  set_tests_properties(host.gen.fresh.${name} PROPERTIES TIMEOUT 600 LABELS gen)
endfunction()
mdptrack_gen_fresh_test(refine_bench_cases refine_bench_gen
  ${bench_generated}/refine_bench_cases.hpp ARGS 2000)
mdptrack_gen_fresh_test(rollout_bench_cases rollout_bench_gen
  ${bench_generated}/rollout_bench_cases.hpp ARGS 2000)
mdptrack_gen_fresh_test(guide_golden guide_golden_gen
  ${PROJECT_SOURCE_DIR}/firmware/apps/guide/generated/guide_golden.hpp STDOUT)

mdptrack_add_host_test(gen SOURCES bench_cases_test.cpp LIBS mdptrack_tools mdptrack_table1)
target_include_directories(gen_test PRIVATE ${bench_generated})
