# f405 benchmark of lib/refine (see refine_bench.cpp). refine_bench_cases.hpp is generated on
# the host by host_tools/refine/refine_bench_gen, rollout_bench_cases.hpp (the rollout's) by
# rollout_bench_gen (rollout_bench_gen.cpp here, built by the host preset in tests/host/e2e);
# each file's first line gives the command.
if(TARGET mdptrack_table1)
  mdptrack_add_firmware(refine_bench SOURCES refine_bench.cpp LIBS mdptrack_table1 mdptrack)
  target_include_directories(refine_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  mdptrack_add_firmware_bench(refine ELF refine_bench TIMEOUT 600)
  # Static stack figure: -fstack-usage on lib/refine's source (see lib/refine/CMakeLists.txt).
  mdptrack_add_bench(refine_stack_static
    COMMAND ${CMAKE_COMMAND}
      -DSU=${CMAKE_BINARY_DIR}/lib/CMakeFiles/mdptrack.dir/refine/src/corridor.cpp.su
      -P ${CMAKE_CURRENT_SOURCE_DIR}/stack_usage.cmake
    DEPENDS mdptrack)
  mdptrack_add_bench(rollout_stack_static
    COMMAND ${CMAKE_COMMAND}
      -DSU=${CMAKE_BINARY_DIR}/lib/CMakeFiles/mdptrack.dir/refine/src/rollout.cpp.su
      -DKEY=rollout_stack_bytes_static -P ${CMAKE_CURRENT_SOURCE_DIR}/stack_usage.cmake
    DEPENDS mdptrack)
endif()
