# host_tools/solve: the double-precision MDP (transition.hpp), modified policy iteration
# (solver.hpp), the policy file (policy_file.hpp) and the `mdptrack solve` subcommand.
target_sources(mdptrack_tools PRIVATE transition.cpp solver.cpp policy_file.cpp
  solve_command.cpp)
target_link_libraries(mdptrack_tools PUBLIC CLI11::CLI11)

# Solves the Table I set and one 6 m-grid speed; prints solve_table1_total_s and
# solve_6m_grid_per_speed_s.
add_executable(solve_bench solve_bench.cpp)
target_link_libraries(solve_bench PRIVATE mdptrack_tools mdptrack_warnings)
mdptrack_add_bench(solve COMMAND $<TARGET_FILE:solve_bench> DEPENDS solve_bench)
