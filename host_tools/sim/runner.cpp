#include "sim/runner.hpp"

#include <chrono>

namespace mdptrack::sim {

RunResult RunClosedLoop(const Scenario& scenario, const std::vector<std::optional<Vec2>>& obs,
                        Controller& controller, const ControllerSetup& setup) {
  std::vector<ObservationSample> stream;
  stream.reserve(scenario.track.size());
  for (size_t k = 0; k < scenario.track.size(); ++k) {
    ObservationSample o;
    o.t_s = scenario.track[k].t_s;
    o.obs_m = k < obs.size() ? obs[k] : std::nullopt;
    o.step = k;
    o.decision = true;
    stream.push_back(o);
  }
  return RunClosedLoop(scenario, stream, controller, setup, WindSeries());
}

RunResult RunClosedLoop(const Scenario& scenario, const std::vector<ObservationSample>& stream,
                        Controller& controller, const ControllerSetup& setup,
                        const WindSeries& wind) {
  RunResult r;
  ControllerSetup s = setup;
  s.truth = &scenario.track;
  s.wind_truth = wind.still() ? nullptr : &wind;
  controller.Reset(s);
  const Airframe& a = s.airframe;
  UavState uav = scenario.uav_start;
  std::vector<double> distances;
  distances.reserve(scenario.track.size());
  r.steps.reserve(scenario.track.size());
  double total_us = 0.0;
  size_t next = 0;  // the next observation of the stream
  for (size_t k = 0; k < scenario.track.size(); ++k) {
    const TargetSample& target = scenario.track[k];
    const double d = Norm(uav.position_m - target.position_m);
    distances.push_back(d);
    // The decision instant: the step's first observation (or none, a stream without it).
    StepInput in{target.t_s, std::nullopt, uav.position_m, uav.heading_rad};
    if (!wind.still()) in.wind_m_s = wind.EstimateAt(target.t_s);
    if (next < stream.size() && stream[next].step == k && stream[next].decision) {
      in.obs_m = stream[next].obs_m;
      ++next;
    }
    auto t0 = std::chrono::steady_clock::now();
    const double desired = controller.Decide(in);
    total_us +=
        std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
    const double change = QuantiseHeadingChange(desired, a);
    r.steps.push_back(
        {target.t_s, target.position_m, in.obs_m, uav, wind.TrueAt(target.t_s), d, change});
    const UavState flown = StepUav(uav, change, a);
    // Observations between this decision and the next: the UAV is on its new heading.
    while (next < stream.size() && stream[next].step == k) {
      const ObservationSample& o = stream[next++];
      const double into_s = o.t_s - target.t_s;
      StepInput between{o.t_s, o.obs_m,
                        uav.position_m +
                            (a.uav_speed_m_s * into_s) * UnitFromAngle(flown.heading_rad) +
                            wind.Displacement(target.t_s, o.t_s),
                        flown.heading_rad};
      if (!wind.still()) between.wind_m_s = wind.EstimateAt(o.t_s);
      between.decision = false;
      t0 = std::chrono::steady_clock::now();
      static_cast<void>(controller.Decide(between));
      total_us +=
          std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
    }
    uav = StepUav(uav, change, a, wind.Displacement(target.t_s, target.t_s + a.step_s));
  }
  r.metrics = ComputeMetrics(distances, a.c_max_m);
  if (!scenario.track.empty()) {
    r.compute_us_per_step = total_us / static_cast<double>(scenario.track.size());
  }
  return r;
}

}  // namespace mdptrack::sim
