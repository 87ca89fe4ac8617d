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
  Vec2 wind_m_s;  ///< True wind at t_s.
  double distance_m;
  double heading_change_rad;  ///< Applied after this step (quantised).
};

/// A finished run.
struct RunResult {
  std::vector<StepRecord> steps;
  RunMetrics metrics;
  double compute_us_per_step = 0.0;  ///< Mean wall time of the Decide calls of a step, us.
};

/// Flies `scenario` with `controller` on the observations `obs` (one per track sample):
/// at step k the distance |uav_k - target_k| is recorded, the controller decides, the
/// answer is quantised to the nearest action and the UAV flies one step.
[[nodiscard]] RunResult RunClosedLoop(const Scenario& scenario,
                                      const std::vector<std::optional<Vec2>>& obs,
                                      Controller& controller, const ControllerSetup& setup);

/// The same on an observation stream (ObserveStream) through an air mass (`wind`, still air
/// when default): the controller is called at every observation with its time, the UAV's
/// position at that time and the wind estimate (`wind.EstimateAt`, none in still air); the
/// answer at each decision instant is quantised and flown for one step, during which the air
/// mass carries the UAV by `wind.Displacement`. The oracle gets the true wind by
/// ControllerSetup::wind_truth.
[[nodiscard]] RunResult RunClosedLoop(const Scenario& scenario,
                                      const std::vector<ObservationSample>& stream,
                                      Controller& controller, const ControllerSetup& setup,
                                      const WindSeries& wind);

}  // namespace mdptrack::sim
