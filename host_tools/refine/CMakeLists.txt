# host_tools/refine: the double-precision reference of lib/refine (the generators of the f405
# benchmark's cases that use it are in host_tools/gen).
target_sources(mdptrack_tools PRIVATE refine_reference.cpp rollout_reference.cpp)

# refine_eval: target-frame closed loop used to choose the defaults (see refine_eval.cpp).
if(TARGET mdptrack_table1)
  add_executable(refine_eval refine_eval.cpp)
  target_link_libraries(refine_eval PRIVATE mdptrack_tools mdptrack_table1 mdptrack_warnings)
endif()

# refine_study: closed-loop study of refinement variants (terminal values) in the simulator;
# see the file header and lib/refine/README.md. A development tool, not installed.
add_executable(refine_study refine_study.cpp)
target_link_libraries(refine_study PRIVATE mdptrack_tools CLI11::CLI11 mdptrack_warnings)
