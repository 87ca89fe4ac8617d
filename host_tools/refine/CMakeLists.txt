# host_tools/refine: the refinement studies. The double references of lib/refine live in
# host_tools/reference, the generators of the f405 benchmark's cases in host_tools/gen.

# refine_eval: target-frame closed loop used to choose the defaults (see refine_eval.cpp).
if(TARGET mdptrack_table1)
  add_executable(refine_eval refine_eval.cpp)
  target_link_libraries(refine_eval PRIVATE mdptrack_tools mdptrack_table1 mdptrack_warnings)
endif()

# refine_study: closed-loop study of refinement variants (terminal values) in the simulator;
# see the file header and lib/refine/README.md. A development tool, not installed.
add_executable(refine_study refine_study.cpp)
target_link_libraries(refine_study PRIVATE mdptrack_tools CLI11::CLI11 mdptrack_warnings)
