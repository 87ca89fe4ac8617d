# host_tools/gen: every generator of committed or test data. Each writes one committed file
# whose first line names the command (run from the source tree), the config and the table
# with its hashes; tests/host/gen checks that every committed file is what its generator
# writes now.
#   refine_bench_gen   firmware/apps/bench/generated/refine_bench_cases.hpp (corridor cases)
#   rollout_bench_gen  firmware/apps/bench/generated/rollout_bench_cases.hpp (rollout cases)
#   guide_golden_gen   firmware/apps/guide/generated/guide_golden.hpp (boot self-test goldens)
# tests/firmware/guide/paper_requests.txt is written by the e2e test's closed loop (it records
# what the simulator sent the firmware), see tests/host/e2e/paper_requests_test.cpp.
add_library(mdptrack_gen_support STATIC gen_support.cpp)
target_link_libraries(mdptrack_gen_support PUBLIC mdptrack mdptrack_table1 mdptrack_table_wind
  PRIVATE mdptrack_warnings mdptrack_host)
target_include_directories(mdptrack_gen_support PUBLIC ${PROJECT_SOURCE_DIR}/host_tools)

foreach(gen refine_bench_gen rollout_bench_gen guide_golden_gen)
  add_executable(${gen} ${gen}.cpp)
  target_link_libraries(${gen} PRIVATE mdptrack_gen_support mdptrack_tools mdptrack_table1
    mdptrack_warnings mdptrack_host)
endforeach()
