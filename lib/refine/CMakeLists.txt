# lib/refine: online fine-grid refinement in fixed point (see README.md).
target_sources(mdptrack PRIVATE src/corridor.cpp src/rollout.cpp)
# The decision loop is the hot path of every step: optimise it for speed even in size-
# optimised firmware builds (-O2 after the preset's -Os: 1.67 M vs 2.10 M instructions per
# decision on f405), and emit per-function stack frames for the static stack figure
# (firmware/apps/bench).
set_source_files_properties(src/corridor.cpp src/rollout.cpp DIRECTORY ${CMAKE_CURRENT_LIST_DIR}/..
  PROPERTIES COMPILE_OPTIONS "-O2;-fstack-usage")
