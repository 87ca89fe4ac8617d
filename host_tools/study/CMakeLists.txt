# host_tools/study: RESEARCH TOOLS, NOT PRODUCT. They answered design questions (which
# refinement, which defaults) and are kept to reproduce those answers. Built by the host preset
# so that they cannot rot, but not installed and not part of the `mdptrack` binary.
#   refine_study  closed-loop study of refinement variants in the simulator (file header)
#   refine_eval   target-frame closed loop used to choose refine's defaults (file header)
add_executable(refine_study refine_study.cpp)
target_link_libraries(refine_study PRIVATE mdptrack_tools CLI11::CLI11 mdptrack_warnings)

add_executable(refine_eval refine_eval.cpp)
target_link_libraries(refine_eval PRIVATE mdptrack_tools mdptrack_table1 mdptrack_warnings)
