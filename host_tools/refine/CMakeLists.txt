# host_tools/refine: the double-precision reference of lib/refine, and the generator of the
# f405 benchmark's sample states (firmware/apps/refine_bench/refine_bench_cases.hpp).
target_sources(mdptrack_tools PRIVATE refine_reference.cpp rollout_reference.cpp)

if(TARGET mdptrack_table1)
  add_executable(refine_bench_gen refine_bench_gen.cpp)
  target_link_libraries(refine_bench_gen PRIVATE mdptrack_tools mdptrack_table1
    mdptrack_warnings)
  target_include_directories(refine_bench_gen PRIVATE
    ${PROJECT_SOURCE_DIR}/firmware/apps/refine_bench)
endif()
