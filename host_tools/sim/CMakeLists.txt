# host_tools/sim: scenarios, controllers (the lib/ Tracker, its double twin from
# host_tools/reference, baselines, oracle), metrics, the closed-loop runner, gnuplot output and
# the `mdptrack sim` command.
target_sources(mdptrack_tools PRIVATE
  scenario.cpp baseline_estimator.cpp baselines.cpp policy.cpp reference_tracker.cpp oracle.cpp
  metrics.cpp runner.cpp registry.cpp batch.cpp noise_sweep.cpp output.cpp sim_command.cpp
  lib_tracker.cpp wind.cpp progress.cpp)

# `cmake --build --preset host --target bench`: the paper's set (Table II, Figs. 6-10 in
# sim_paper/, oracle convergence), headline lines `rmse_*`, `gap_closed_*`.
mdptrack_add_bench(sim_paper COMMAND $<TARGET_FILE:mdptrack_cli> sim --paper --out sim_paper
  DEPENDS mdptrack_cli)

# The noise sweep: every controller on the six scenarios at sigma 1, 2.24, 5, 10, 20 m over
# seeds 1-20, the lib/ Tracker with nothing told about the noise, the baselines on their
# better estimator; keys `rmse_<controller>_<scenario>_sigma<s>_m`, `best_baseline_*`,
# `online_minus_best_baseline_*`.
mdptrack_add_bench(sim_noise COMMAND $<TARGET_FILE:mdptrack_cli> sim --noise-sweep --seeds 20
  DEPENDS mdptrack_cli)

# `bench_sim_wind`: the paper's set in a 6 m/s wind from the north with 1 m/s gusts, the same
# `rmse_*` and `gap_closed_*` lines. 10 seeds, not 100: with gusts every seed has its own air
# mass, so the oracle (seconds of beam search per run) runs once per seed instead of once per
# path; 10 seeds take a few minutes on two cores, 100 about twenty.
mdptrack_add_bench(sim_wind COMMAND $<TARGET_FILE:mdptrack_cli> sim --paper --wind 6 --gust 1
  --seeds 10 --out sim_wind DEPENDS mdptrack_cli)

# `bench_sim_obs_rate`: online at 1 Hz and at 10 Hz observations (the same noise on each), the
# paper's three paths, 100 seeds: keys rmse_online_<path>_obs_<n>hz_m and
# obs_10hz_minus_1hz_<path>_m (obs_rate_bench.cmake). No oracle runs, so it takes well under a
# minute.
mdptrack_add_bench(sim_obs_rate COMMAND ${CMAKE_COMMAND} -DMDPTRACK=$<TARGET_FILE:mdptrack_cli>
  -DSEEDS=100 -P ${CMAKE_CURRENT_SOURCE_DIR}/obs_rate_bench.cmake DEPENDS mdptrack_cli)

# `bench_sim_heldout`: the held-out set (parked, walker, stopgo, circle, scurve, turn90,
# wander) on its own seeds 1001-1010, every controller; keys `rmse_*`,
# `<controller>_over_oracle_<scenario>`, `heldout_<controller>_over_oracle`,
# `heldout_<controller>_over_best_baseline`. A judge of controllers tuned on the paper's six
# scenarios (seeds 1-20), never a set to tune on.
mdptrack_add_bench(sim_heldout COMMAND $<TARGET_FILE:mdptrack_cli> sim --heldout
  DEPENDS mdptrack_cli)
