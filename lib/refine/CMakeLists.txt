# lib/refine: online fine-grid refinement in fixed point (see README.md).
target_sources(mdptrack PRIVATE src/corridor.cpp src/rollout.cpp)
# The decision loop is the hot path of every step: optimise it for speed even in size-
# optimised firmware builds (-O2 after the preset's -Os: 1.67 M vs 2.10 M instructions per
# decision on f405), and emit per-function stack frames for the static stack figure
# (firmware/apps/bench).
# The coverage build keeps them unoptimised like the rest of lib/ (an -O2 here would come
# after lib/'s -O0 and win, and gcov would then count the branches of the inlined copies).
if(MDPTRACK_COVERAGE)
  set(refine_optimisation "")
else()
  set(refine_optimisation "-O2")
endif()
set_source_files_properties(src/corridor.cpp src/rollout.cpp DIRECTORY ${CMAKE_CURRENT_LIST_DIR}/..
  PROPERTIES COMPILE_OPTIONS "${refine_optimisation};-fstack-usage")
