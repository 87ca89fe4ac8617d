#include "reference/tracker_reference.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

namespace mdptrack::reference {

TrackerReference::TrackerReference(const model::ModelParams& params, TrackerReferenceMode mode,
                                   reference::LookupCallback lookup,
                                   const estimate::EstimatorConfig* estimator)
    : params_(params),
      mode_(mode),
      lookup_(std::move(lookup)),
      config_(tracker::DefaultConfig(params)),
      estimator_(estimator != nullptr ? *estimator : config_.estimator_config),
      trend_(TrendConfigOf(config_)) {
  if (estimator != nullptr) config_.estimator_config = *estimator;
}

void TrackerReference::Reset() {
  estimator_ = CvKalmanReference(config_.estimator_config);
  trend_.Reset();
}

int32_t TrackerReference::Update(const std::optional<Vec2>& obs_m, Vec2 uav_m,
                                 double uav_heading_rad, double obs_sigma_m) {
  const TargetEstimateReference e = estimator_.Step(obs_m, obs_sigma_m);
  if (!e.valid) return 0;
  MotionReference motion;
  motion.speed_m_s = e.speed_m_s;
  motion.course_rad = e.course_rad;
  if (mode_ == TrackerReferenceMode::kOnline) motion = trend_.PushAndRead(e);
  const model::ModelParams& p = params_;
  const GridStateReference s = NearestGridState(p, uav_m, uav_heading_rad, e.position_m,
                                                motion.course_rad, motion.speed_m_s);
  if (!s.in_grid) {
    // The nearest action toward the target's bearing.
    const Vec2 to = e.position_m - uav_m;
    const double step_rad = 2.0 * std::numbers::pi / p.heading_count;
    const double error_rad = WrapPi(WrapPi(std::atan2(to.y, to.x) - uav_heading_rad));
    if (!std::isfinite(error_rad)) return 0;
    const double steps = std::round(error_rad / step_rad);
    const auto limit = static_cast<double>(model::MaxActionSteps(p));
    return static_cast<int32_t>(std::clamp(steps, -limit, limit));
  }
  if (mode_ == TrackerReferenceMode::kLookup) {
    return lookup_(s.speed_index, s.ix, s.iy, s.heading);
  }
  const reference::RolloutReferenceInput input{s.position_m.x, s.position_m.y,
                                               uav_heading_rad - motion.course_rad,
                                               motion.speed_m_s, motion.accel_m_s2};
  return reference::RolloutReference(p, config_.rollout_config, input, lookup_).action;
}

}  // namespace mdptrack::reference
