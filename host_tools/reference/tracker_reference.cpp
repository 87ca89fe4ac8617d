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

void TrackerReference::ForgetTarget() {
  estimator_ = CvKalmanReference(config_.estimator_config);
  trend_.Reset();
  lost_ = false;
}

void TrackerReference::Reset() {
  ForgetTarget();
  has_clock_ = false;
  estimator_has_time_ = false;
  next_decision_s_ = last_call_s_ = last_decision_s_ = last_fix_s_ = estimator_time_s_ = 0.0;
  in_force_ = 0;
}

int32_t TrackerReference::Update(const std::optional<Vec2>& obs_m, Vec2 uav_m,
                                 double uav_heading_rad) {
  const double step_s = params_.step_ms / 1000.0;
  return Update(has_clock_ ? last_call_s_ + step_s : 0.0, obs_m, uav_m, uav_heading_rad, {}).action;
}

TargetEstimateReference TrackerReference::StepEstimator(double time_s,
                                                        const std::optional<Vec2>& obs_m,
                                                        double obs_sigma_m) {
  const double dt_s =
      estimator_has_time_ ? std::max(0.0, time_s - estimator_time_s_) : params_.step_ms / 1000.0;
  estimator_has_time_ = true;
  estimator_time_s_ = std::max(estimator_time_s_, time_s);
  const TargetEstimateReference e = estimator_.Step(obs_m, dt_s, obs_sigma_m);
  if (e.fix_accepted) last_fix_s_ = time_s;
  return e;
}

TrackerReference::Step TrackerReference::Update(double time_s, const std::optional<Vec2>& obs_m,
                                                Vec2 uav_m, double uav_heading_rad, Vec2 wind_m_s,
                                                double obs_sigma_m) {
  Step out;
  if (has_clock_ && !(time_s > last_call_s_)) {
    out.action = in_force_;
    out.lost = lost_;
    return out;  // Time not increasing: nothing changes.
  }
  const double step_s = params_.step_ms / 1000.0;
  const double tolerance_s = config_.decision_tolerance_ms / 1000.0;
  const bool decide = !has_clock_ || time_s + tolerance_s >= next_decision_s_;
  if (!has_clock_) next_decision_s_ = time_s;
  has_clock_ = true;
  last_call_s_ = time_s;
  if (!decide) {
    if (obs_m) {
      if (lost_) ForgetTarget();  // The first fix after the loss re-acquires.
      static_cast<void>(StepEstimator(time_s, obs_m, obs_sigma_m));
    }
    out.action = in_force_;
    out.lost = lost_;
    return out;
  }
  next_decision_s_ = time_s + tolerance_s >= next_decision_s_ + step_s ? time_s + step_s
                                                                       : next_decision_s_ + step_s;
  in_force_ = Decide(time_s, obs_m, uav_m, uav_heading_rad, wind_m_s, obs_sigma_m);
  last_decision_s_ = time_s;
  out.action = in_force_;
  out.decided = true;
  out.lost = lost_;
  return out;
}

int32_t TrackerReference::TurnToward(Vec2 point_m, Vec2 uav_m, double uav_heading_rad) const {
  const Vec2 to = point_m - uav_m;
  const double step_rad = 2.0 * std::numbers::pi / params_.heading_count;
  const double error_rad = WrapPi(WrapPi(std::atan2(to.y, to.x) - uav_heading_rad));
  if (!std::isfinite(error_rad)) return 0;
  const double steps = std::round(error_rad / step_rad);
  const auto limit = static_cast<double>(model::MaxActionSteps(params_));
  return static_cast<int32_t>(std::clamp(steps, -limit, limit));
}

int32_t TrackerReference::Decide(double time_s, const std::optional<Vec2>& obs_m, Vec2 uav_m,
                                 double uav_heading_rad, Vec2 wind_m_s, double obs_sigma_m) {
  const bool was_lost = lost_;
  const bool reacquired = lost_ && obs_m.has_value();
  if (reacquired) ForgetTarget();
  const TargetEstimateReference e = StepEstimator(time_s, obs_m, obs_sigma_m);
  if (!e.valid) return 0;
  MotionReference motion;
  motion.speed_m_s = e.speed_m_s;
  motion.course_rad = e.course_rad;
  if (mode_ == TrackerReferenceMode::kOnline) motion = trend_.PushAndRead(e);
  const model::ModelParams& p = params_;
  if (!reacquired && !lost_ && time_s - last_fix_s_ > config_.lost_after_ms / 1000.0) {
    lost_ = true;
    loiter_centre_m_ = e.position_m;
  } else if (lost_ && was_lost) {
    loiter_centre_m_ = loiter_centre_m_ + (time_s - last_decision_s_) * wind_m_s;
  }
  if (lost_) {
    // Toward the point of the circle a lead angle ahead of the UAV's angle around the centre.
    const double radius_m = p.min_turn_radius_mm / 1000.0;
    const double lead_rad =
        std::min(2.0 * p.uav_speed_mm_s * p.step_ms / (1000.0 * p.min_turn_radius_mm),
                 std::numbers::pi / 2.0);
    const Vec2 from = uav_m - loiter_centre_m_;
    const double aim_rad = std::atan2(from.y, from.x) + lead_rad;
    return TurnToward(loiter_centre_m_ + radius_m * UnitFromAngle(aim_rad), uav_m, uav_heading_rad);
  }
  // The frame sees the motion through the air; no velocity yet (one fix) stays as it is.
  const AirRelativeMotionReference air =
      !e.position_only ? RelativeToAirMassReference(
                             motion.course_rad, motion.speed_m_s, motion.accel_m_s2, wind_m_s,
                             config_.estimator_config.hold_below_speed_mm_s / 1000.0)
                       : AirRelativeMotionReference{motion.course_rad, motion.speed_m_s,
                                                    motion.accel_m_s2, false};
  const double top_speed_m_s = p.target_speed_mm_s[p.target_speed_count - 1] / 1000.0;
  if (air.speed_m_s > top_speed_m_s) {
    // Above the table: toward the target predicted tau = range / airspeed ahead (at most
    // kChaseLeadMaxMs) with its air-relative velocity (tracker::CommandBuilder::Chase).
    const double range_m = Norm(e.position_m - uav_m);
    const double lead_s =
        std::min(range_m * 1000.0 / p.uav_speed_mm_s, tracker::kChaseLeadMaxMs / 1000.0);
    return TurnToward(e.position_m + lead_s * air.speed_m_s * UnitFromAngle(air.course_rad), uav_m,
                      uav_heading_rad);
  }
  const GridStateReference s =
      NearestGridState(p, uav_m, uav_heading_rad, e.position_m, air.course_rad, air.speed_m_s);
  if (!s.in_grid) return TurnToward(e.position_m, uav_m, uav_heading_rad);
  if (mode_ == TrackerReferenceMode::kLookup) {
    return lookup_(s.speed_index, s.ix, s.iy, s.heading);
  }
  const reference::RolloutReferenceInput input{
      s.position_m.x,     s.position_m.y, uav_heading_rad - air.course_rad,
      air.speed_m_s,      air.accel_m_s2, e.pos_var_m2,
      e.pos_vel_cov_m2_s, e.vel_var_m2_s2};
  return reference::RolloutReference(p, config_.rollout_config, input, lookup_).action;
}

}  // namespace mdptrack::reference
