# `cmake --build --preset <p> --target bench` runs every registered benchmark.
# Benchmarks print their headline figures as `key: value` lines.
add_custom_target(bench)

# mdptrack_add_bench(<name> COMMAND <cmd...> [DEPENDS <targets...>])
# Registers a benchmark step; it runs in the build tree, with output shown as it comes.
function(mdptrack_add_bench name)
  cmake_parse_arguments(ARG "" "" "COMMAND;DEPENDS" ${ARGN})
  add_custom_target(bench_${name}
    COMMAND ${ARG_COMMAND}
    WORKING_DIRECTORY ${CMAKE_BINARY_DIR}
    USES_TERMINAL
    COMMENT "benchmark ${name}")
  if(ARG_DEPENDS)
    add_dependencies(bench_${name} ${ARG_DEPENDS})
  endif()
  add_dependencies(bench bench_${name})
endfunction()
