# host_tools/sim: scenarios, controllers (reference lookup, baselines, oracle), metrics,
# the closed-loop runner, gnuplot output and the `mdptrack sim` command.
target_sources(mdptrack_tools PRIVATE
  scenario.cpp estimator.cpp baselines.cpp policy.cpp lookup.cpp oracle.cpp metrics.cpp
  runner.cpp registry.cpp batch.cpp output.cpp sim_command.cpp lib_tracker.cpp
  lib_twin_estimator.cpp)

# `cmake --build --preset host --target bench`: the paper's set (Table II, Figs. 6-10 in
# sim_paper/, oracle convergence), headline lines `rmse_*`, `gap_closed_*`.
mdptrack_add_bench(sim_paper COMMAND $<TARGET_FILE:mdptrack_cli> sim --paper --out sim_paper
  DEPENDS mdptrack_cli)
