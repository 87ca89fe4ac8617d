#include "sim/metrics.hpp"

#include <cmath>
#include <limits>

namespace mdptrack::sim {

RunMetrics ComputeMetrics(const std::vector<double>& distance_m, double c_max_m) {
  RunMetrics m;
  m.steps = distance_m.size();
  if (distance_m.empty()) return m;
  double sum = 0.0;
  double sum_sq = 0.0;
  size_t within = 0;
  for (const double d : distance_m) {
    sum += d;
    sum_sq += d * d;
    if (d <= c_max_m) ++within;
  }
  const auto n = static_cast<double>(distance_m.size());
  m.rmse_m = std::sqrt(sum_sq / n);
  m.mean_distance_m = sum / n;
  m.within_c_max = static_cast<double>(within) / n;
  return m;
}

MeanStd Summarise(const std::vector<double>& values) {
  MeanStd s;
  if (values.empty()) return s;
  double sum = 0.0;
  for (const double v : values) sum += v;
  s.mean = sum / static_cast<double>(values.size());
  if (values.size() < 2) return s;
  double ss = 0.0;
  for (const double v : values) ss += (v - s.mean) * (v - s.mean);
  s.std = std::sqrt(ss / static_cast<double>(values.size() - 1));
  return s;
}

double GapClosed(double best_baseline, double controller, double oracle) {
  const double den = best_baseline - oracle;
  if (den == 0.0) return std::numeric_limits<double>::quiet_NaN();
  return (best_baseline - controller) / den;
}

}  // namespace mdptrack::sim
