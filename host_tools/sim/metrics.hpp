#pragma once
/// Scores of one run and their aggregation over seeds (the Table II analogue).

#include <cstddef>
#include <vector>

namespace mdptrack::sim {

/// Scores of one run, over every step's UAV-target distance.
struct RunMetrics {
  double rmse_m = 0.0;           ///< sqrt(mean(d^2)), the paper's RMSE of the distance.
  double mean_distance_m = 0.0;  ///< mean(d).
  double within_c_max = 0.0;     ///< Fraction of steps with d <= C_max, in [0, 1].
  size_t steps = 0;
};

/// Metrics of a distance series; an empty series gives all zeros.
[[nodiscard]] RunMetrics ComputeMetrics(const std::vector<double>& distance_m, double c_max_m);

/// Mean and sample standard deviation (n - 1; 0 for fewer than two values).
struct MeanStd {
  double mean = 0.0;
  double std = 0.0;
};
[[nodiscard]] MeanStd Summarise(const std::vector<double>& values);

/// (best_baseline - controller) / (best_baseline - oracle): 1 means the controller reaches
/// the oracle, 0 means no better than the best baseline. NaN if the denominator is 0.
[[nodiscard]] double GapClosed(double best_baseline, double controller, double oracle);

}  // namespace mdptrack::sim
