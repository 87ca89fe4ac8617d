#include "sim/reference_tracker.hpp"

#include <numbers>
#include <utility>

namespace mdptrack::sim {
namespace {

/// The table action of a grid state, from the policy.
estimate::EstimatorConfig EstimatorWith(const DoublePolicy& policy, config::SensorNoise noise) {
  estimate::EstimatorConfig c = tracker::DefaultConfig(policy.params).estimator_config;
  config::ApplySensorNoise(noise, &c);
  return c;
}

reference::LookupCallback PolicyLookup(const DoublePolicy& policy) {
  return [&policy](int32_t speed_index, int32_t ix, int32_t iy, int32_t heading) {
    return int32_t{policy.speeds[static_cast<size_t>(speed_index)]
                       .action[model::StateIndex(policy.params, ix, iy, heading)]};
  };
}

}  // namespace

ReferenceTrackerController::ReferenceTrackerController(std::shared_ptr<const DoublePolicy> policy,
                                                       std::string name,
                                                       reference::TrackerReferenceMode mode,
                                                       config::SensorNoise noise)
    : policy_(std::move(policy)), name_(std::move(name)), twin_([&] {
        const estimate::EstimatorConfig c = EstimatorWith(*policy_, noise);
        return reference::TrackerReference(policy_->params, mode, PolicyLookup(*policy_), &c);
      }()) {}

void ReferenceTrackerController::Reset(const ControllerSetup&) { twin_.Reset(); }

double ReferenceTrackerController::Decide(const StepInput& in) {
  // Every call reaches the twin with its time, as every call reaches the lib/ Tracker: the
  // twin keeps the Tracker's decision clock (fusing between instants) and flies the wind.
  const double step_rad = 2.0 * std::numbers::pi / policy_->params.heading_count;
  const reference::TrackerReference::Step step =
      twin_.Update(in.t_s, in.obs_m, in.uav_position_m, in.uav_heading_rad,
                   in.wind_m_s.value_or(Vec2{}), in.obs_sigma_m);
  return step.action * step_rad;
}

}  // namespace mdptrack::sim
