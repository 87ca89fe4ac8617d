#include "sim/runner.hpp"

#include <chrono>

namespace mdptrack::sim {

RunResult RunClosedLoop(const Scenario& scenario, const std::vector<std::optional<Vec2>>& obs,
                        Controller& controller, const ControllerSetup& setup) {
  RunResult r;
  ControllerSetup s = setup;
  s.truth = &scenario.track;
  controller.Reset(s);
  UavState uav = scenario.uav_start;
  std::vector<double> distances;
  distances.reserve(scenario.track.size());
  r.steps.reserve(scenario.track.size());
  double total_us = 0.0;
  for (size_t k = 0; k < scenario.track.size(); ++k) {
    const TargetSample& target = scenario.track[k];
    const std::optional<Vec2> o = k < obs.size() ? obs[k] : std::nullopt;
    const double d = Norm(uav.position_m - target.position_m);
    distances.push_back(d);
    const StepInput in{target.t_s, o, uav.position_m, uav.heading_rad};
    const auto t0 = std::chrono::steady_clock::now();
    const double desired = controller.Decide(in);
    const auto t1 = std::chrono::steady_clock::now();
    total_us += std::chrono::duration<double, std::micro>(t1 - t0).count();
    const double change = QuantiseHeadingChange(desired, s.airframe);
    r.steps.push_back({target.t_s, target.position_m, o, uav, d, change});
    uav = StepUav(uav, change, s.airframe);
  }
  r.metrics = ComputeMetrics(distances, s.airframe.c_max_m);
  if (!scenario.track.empty()) {
    r.compute_us_per_step = total_us / static_cast<double>(scenario.track.size());
  }
  return r;
}

}  // namespace mdptrack::sim
