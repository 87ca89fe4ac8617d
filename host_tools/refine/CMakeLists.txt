# host_tools/refine: the generator of the f405 benchmark's corridor sample states
# (firmware/apps/refine_bench/refine_bench_cases.hpp) and the refinement studies. The double
# references of lib/refine live in host_tools/reference.
if(TARGET mdptrack_table1)
  add_executable(refine_bench_gen refine_bench_gen.cpp)
  target_link_libraries(refine_bench_gen PRIVATE mdptrack_tools mdptrack_table1
    mdptrack_warnings)
  target_include_directories(refine_bench_gen PRIVATE
    ${PROJECT_SOURCE_DIR}/firmware/apps/refine_bench)
endif()

# refine_eval: target-frame closed loop used to choose the defaults (see refine_eval.cpp).
if(TARGET mdptrack_table1)
  add_executable(refine_eval refine_eval.cpp)
  target_link_libraries(refine_eval PRIVATE mdptrack_tools mdptrack_table1 mdptrack_warnings)
endif()

# refine_study: closed-loop study of refinement variants (terminal values) in the simulator;
# see the file header and lib/refine/README.md. A development tool, not installed.
add_executable(refine_study refine_study.cpp)
target_link_libraries(refine_study PRIVATE mdptrack_tools CLI11::CLI11 mdptrack_warnings)
