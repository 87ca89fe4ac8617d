# host_tools/pack: the table encoder and verifier (on lib/table's format), the generated C++
# writer, the `mdptrack pack` subcommand and the host size benchmark.
target_sources(mdptrack_tools PRIVATE encoder.cpp synthetic_policy.cpp generated_cpp.cpp
  pack_command.cpp)

add_executable(mdptrack_table_bench table_bench.cpp)
target_link_libraries(mdptrack_table_bench PRIVATE mdptrack_tools mdptrack_warnings)
mdptrack_add_bench(table_host COMMAND mdptrack_table_bench DEPENDS mdptrack_table_bench)
