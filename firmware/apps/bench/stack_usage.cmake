# cmake -DSU=<corridor.cpp.su> [-DKEY=<key>] -P stack_usage.cmake
# (KEY defaults to refine_stack_bytes_static; lib/refine/src/rollout.cpp's is printed as
# rollout_stack_bytes_static: its functions are not recursive either, so the sum bounds
# RolloutRefiner::Decide's own chain; the lookup callback's frames come on top.)
# Prints refine_stack_bytes_static: the sum of every frame GCC's -fstack-usage reports for
# lib/refine/src/corridor.cpp. The deepest call chain (Decide -> BackupLayer -> Stencil ->
# StencilWeightsQ30 -> 64-bit division helper) uses at most all of them once, and none is
# recursive, so the sum bounds the chain (the libgcc division helper adds < 64 bytes).
if(NOT KEY)
  set(KEY refine_stack_bytes_static)
endif()
if(NOT EXISTS "${SU}")
  message(FATAL_ERROR "stack usage file not found: ${SU}")
endif()
file(STRINGS "${SU}" lines)
set(total 0)
set(dynamic FALSE)
foreach(line IN LISTS lines)
  if(line MATCHES "\t([0-9]+)\t([a-z,]+)$")
    math(EXPR total "${total} + ${CMAKE_MATCH_1}")
    if(NOT CMAKE_MATCH_2 STREQUAL "static")
      set(dynamic TRUE)
    endif()
  endif()
endforeach()
execute_process(COMMAND ${CMAKE_COMMAND} -E echo "${KEY}: ${total}")
if(dynamic)
  execute_process(COMMAND ${CMAKE_COMMAND} -E echo "refine_stack_dynamic_frames: yes")
endif()
