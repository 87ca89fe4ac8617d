#pragma once
/// The noise sweep: every controller on each scenario at each observation noise sigma, the
/// baselines each with the better of their two estimators at that sigma (the Kalman filter
/// tuned to the true noise, or the finite difference), the lib/ Tracker with its default
/// configuration (the noise learned, nothing told).

#include <string>
#include <vector>

#include "sim/batch.hpp"

namespace mdptrack::sim {

struct NoiseSweepOptions {
  std::vector<double> sigmas_m = {1.0, 2.24, 5.0, 10.0, 20.0};
  BatchOptions batch;  ///< Scenarios, controllers, seeds, context; the noise is set per sigma.
};

/// One (controller, scenario, sigma) cell; for a baseline, the better estimator's result.
struct NoiseSweepCell {
  std::string controller;
  std::string scenario;
  double sigma_m = 0.0;
  double rmse_m = 0.0;
  std::string estimator;  ///< Baselines: "kalman" or "fd", the one that won; else empty.
};

struct NoiseSweepResult {
  std::vector<NoiseSweepCell> cells;
  std::string error;
};

/// Runs the sweep (the oracle, which ignores observations, once per scenario).
[[nodiscard]] NoiseSweepResult RunNoiseSweep(const NoiseSweepOptions& options);

/// `rmse_<controller>_<scenario>_sigma<s>_m: v` for every cell, `estimator_<baseline>_..._sigma<s>:
/// kalman|fd` for the baselines, and per scenario and sigma `best_baseline_<scenario>_sigma<s>_m`
/// and `online_minus_best_baseline_<scenario>_sigma<s>_m` (when online ran).
[[nodiscard]] std::string FormatNoiseSweep(const NoiseSweepResult& result);

/// The sigma as a key fragment: 1 -> "1", 2.24 -> "2.24".
[[nodiscard]] std::string SigmaKey(double sigma_m);

}  // namespace mdptrack::sim
