# host_tools/sim: scenarios, controllers (reference lookup, baselines, oracle), metrics,
# the closed-loop runner, gnuplot output and the `mdptrack sim` command.
target_sources(mdptrack_tools PRIVATE
  scenario.cpp estimator.cpp baselines.cpp policy.cpp lookup.cpp oracle.cpp metrics.cpp
  runner.cpp registry.cpp batch.cpp output.cpp sim_command.cpp)
