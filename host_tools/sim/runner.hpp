#pragma once
/// One closed-loop run: a scenario, a controller, an observation stream.

#include <cstdint>
#include <optional>
#include <vector>

#include "sim/controller.hpp"
#include "sim/metrics.hpp"
#include "sim/scenario.hpp"

namespace mdptrack::sim {

/// One step of a run, as written to the CSV tracks.
struct StepRecord {
  double t_s;
  Vec2 target_m;
  std::optional<Vec2> obs_m;
  UavState uav;
  double distance_m;
  double heading_change_rad;  ///< Applied after this step (quantised).
};

/// A finished run.
struct RunResult {
  std::vector<StepRecord> steps;
  RunMetrics metrics;
  double compute_us_per_step = 0.0;  ///< Mean wall time of Decide, microseconds.
};

/// Flies `scenario` with `controller` on the observations `obs` (one per track sample):
/// at step k the distance |uav_k - target_k| is recorded, the controller decides, the
/// answer is quantised to the nearest action and the UAV flies one step.
[[nodiscard]] RunResult RunClosedLoop(const Scenario& scenario,
                                      const std::vector<std::optional<Vec2>>& obs,
                                      Controller& controller, const ControllerSetup& setup);

}  // namespace mdptrack::sim
