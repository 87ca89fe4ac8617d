#pragma once
/// scenarios x controllers x seeds, aggregated into the Table II analogue.

#include <cstdint>
#include <string>
#include <vector>

#include "sim/registry.hpp"
#include "sim/runner.hpp"
#include "sim/scenario.hpp"

namespace mdptrack::sim {

struct BatchOptions {
  std::vector<std::string> scenarios;    ///< MakeScenario names.
  std::vector<std::string> controllers;  ///< Registry names.
  int32_t max_steps = 0;                 ///< Truncate every track to this many steps (0: all).
  int32_t seeds = 5;                     ///< Runs per (scenario, controller), >= 1.
  uint64_t first_seed = 1;
  ObservationModel observation;
  int32_t observations_per_step = 1;  ///< `--obs-rate` times step_s, 1..kMaxObservationsPerStep.
  WindOptions wind;                   ///< Steady wind and gusts (still air by default).
  ControllerContext context;
  int32_t jobs = 2;            ///< Worker threads.
  bool keep_first_run = true;  ///< Keep seed 0's steps (for CSV tracks and plots).
  bool progress = false;       ///< Show progress on stderr when it is a terminal.
};

/// One (scenario, controller) cell.
struct CellResult {
  std::string scenario;
  std::string controller;
  ControllerRole role = ControllerRole::kBaseline;
  std::vector<RunMetrics> per_seed;
  MeanStd rmse_m;
  MeanStd mean_distance_m;
  MeanStd within_c_max;
  double compute_us_per_step = 0.0;  ///< Mean over seeds.
  RunResult first_run;               ///< Seed 0 (if kept).
};

struct BatchResult {
  std::vector<Scenario> scenarios;
  std::vector<CellResult> cells;  ///< Scenario-major, in the order asked.
  std::string error;              ///< Set (and cells empty) on a bad scenario or controller.
  [[nodiscard]] const CellResult* Find(const std::string& scenario,
                                       const std::string& controller) const;
};

/// The airframe every run uses: from the policy's model if there is one, else Table I.
[[nodiscard]] Airframe BatchAirframe(const ControllerContext& ctx);

/// Runs everything. Every controller sees the same observation stream and flies through the
/// same wind per (scenario, seed); the oracle ignores observations, so in still air and in a
/// steady wind it runs once per scenario (std 0), with gusts once per seed.
[[nodiscard]] BatchResult RunBatch(const BatchOptions& options,
                                   const ControllerRegistry& registry = DefaultRegistry());

/// The Table II analogue as text.
[[nodiscard]] std::string FormatTable(const BatchResult& result);

/// `rmse_<controller>_<scenario>_m: v` and `gap_closed_<controller>_<scenario>: v` lines for
/// the given scenarios (gap_closed needs the oracle and at least one baseline).
[[nodiscard]] std::string FormatHeadlines(const BatchResult& result,
                                          const std::vector<std::string>& scenarios);

/// The held-out summary of the given scenarios: per scenario `<controller>_over_oracle_<s>`
/// and `<controller>_over_best_baseline_<s>` for every MDP controller, then their means over
/// the scenarios, `heldout_<controller>_over_oracle` and `heldout_<controller>_over_best_baseline`
/// (ratios of RMSE; the best baseline is the lowest of BaselineNames() on that scenario), each
/// after `<mean key>_scenarios: N`, the number of scenarios that have the ratio. A mean is
/// printed only when all of them do: with a scenario lacking the controller, the oracle or
/// every baseline, its key is absent rather than a mean over fewer.
[[nodiscard]] std::string FormatHeldoutSummary(const BatchResult& result,
                                               const std::vector<std::string>& scenarios);

}  // namespace mdptrack::sim
