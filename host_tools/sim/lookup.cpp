#include "sim/lookup.hpp"

#include "mdptrack/tracker/tracker.hpp"
#include "refine/rollout_reference.hpp"

#include <cmath>
#include <numbers>

namespace mdptrack::sim {

GridState NearestState(const model::ModelParams& p, const std::vector<SpeedPolicy>& speeds,
                       Vec2 uav_m, double uav_heading_rad, Vec2 target_m, double target_heading_rad,
                       double target_speed_m_s) {
  GridState s;
  const Vec2 d = uav_m - target_m;
  const double c = std::cos(target_heading_rad);
  const double sn = std::sin(target_heading_rad);
  const Vec2 rel{c * d.x + sn * d.y, -sn * d.x + c * d.y};
  const double cell_m = 1e-3 * p.cell_mm;
  const double fx = std::round(rel.x / cell_m) + (p.grid_vertices_x - 1) / 2;
  const double fy = std::round(rel.y / cell_m) + (p.grid_vertices_y - 1) / 2;
  s.position_m = rel;
  s.inside = fx >= 0.0 && fx < p.grid_vertices_x && fy >= 0.0 && fy < p.grid_vertices_y;
  if (s.inside) {
    s.ix = static_cast<int32_t>(fx);
    s.iy = static_cast<int32_t>(fy);
  }
  const double step = 2.0 * std::numbers::pi / p.heading_count;
  const double theta = WrapPi(uav_heading_rad - target_heading_rad);
  auto k = static_cast<int32_t>(std::round(theta / step)) % p.heading_count;
  if (k < 0) k += p.heading_count;
  s.heading = k;
  double best = 1e300;
  for (size_t i = 0; i < speeds.size(); ++i) {
    const double err = std::abs(1e-3 * speeds[i].target_speed_mm_s - target_speed_m_s);
    if (err < best) {
      best = err;
      s.speed_index = i;
    }
  }
  return s;
}

LookupController::LookupController(std::shared_ptr<const DoublePolicy> policy, std::string name,
                                   bool refine)
    : policy_(std::move(policy)),
      name_(std::move(name)),
      refine_(refine),
      est_(estimate::DefaultConfig()) {}

void LookupController::Reset(const ControllerSetup& setup) {
  setup_ = setup;
  // The lib/ Tracker's estimator configuration (its DefaultConfig at the model's step), so
  // this double pipeline is the twin of `lookup-fx` (see lib_twin_estimator.hpp).
  estimate::EstimatorConfig config = estimate::DefaultConfig();
  config.step_ms = policy_->params.step_ms;
  est_ = LibTwinKalman(config);
  history_.clear();
}

double LookupController::Decide(const StepInput& in) {
  const LibTwinKalman::Output e = est_.Step(in.obs_m);
  if (!e.valid) return 0.0;
  double speed = e.speed_m_s;
  double course_rad = e.course_rad;
  const model::ModelParams& p = policy_->params;
  double accel_m_s2 = 0.0;
  if (refine_) {
    // The Tracker's online rules (tracker::TrackerConfig defaults), over the last W steps:
    // the rollouts get the acceleration dv / W when the speed changed by more than the band
    // (else 0), and the frame takes the led velocity v + L dv / W when the velocity vector
    // changed by more than the band and the course is not held (its course only at or above
    // the hold speed).
    history_.push_back({speed, e.velocity_m_s});
    const tracker::TrackerConfig defaults = tracker::DefaultConfig(p);
    const auto window = static_cast<size_t>(defaults.motion_trend.steady_window_steps);
    const double band_m_s = defaults.motion_trend.steady_speed_change_q16 / 65536.0;
    const size_t n = history_.size();
    if (n > window) {
      const Sample& past = history_[n - 1 - window];
      const double change = speed - past.speed_m_s;
      if (std::abs(change) > band_m_s) accel_m_s2 = change / static_cast<double>(window);
      const Vec2 dv = e.velocity_m_s - past.velocity_m_s;
      if (defaults.motion_trend.velocity_lead_steps != 0 && !e.course_held &&
          std::hypot(dv.x, dv.y) > band_m_s) {
        const double lead = defaults.motion_trend.velocity_lead_steps / static_cast<double>(window);
        const Vec2 led = e.velocity_m_s + lead * dv;
        speed = std::hypot(led.x, led.y);
        const double hold_m_s = 1e-3 * defaults.estimator_config.hold_below_speed_mm_s;
        if (speed > 0.0 && speed >= hold_m_s) {
          course_rad = std::atan2(led.y, led.x);
        }
      }
    }
  }
  const GridState s = NearestState(p, policy_->speeds, in.uav_position_m, in.uav_heading_rad,
                                   e.position_m, course_rad, speed);
  const double step = 2.0 * std::numbers::pi / p.heading_count;
  if (!s.inside) {
    const Vec2 to = e.position_m - in.uav_position_m;
    return QuantiseHeadingChange(WrapPi(std::atan2(to.y, to.x) - in.uav_heading_rad),
                                 setup_.airframe);
  }
  const int8_t act =
      policy_->speeds[s.speed_index].action[model::StateIndex(p, s.ix, s.iy, s.heading)];
  if (!refine_) return act * step;
  const DoublePolicy& policy = *policy_;
  const refine::reference::LookupCallback lookup = [&policy](int32_t speed_index, int32_t ix,
                                                             int32_t iy, int32_t heading) {
    return int32_t{policy.speeds[static_cast<size_t>(speed_index)]
                       .action[model::StateIndex(policy.params, ix, iy, heading)]};
  };
  const refine::reference::RolloutReferenceInput input{
      s.position_m.x, s.position_m.y, in.uav_heading_rad - course_rad, speed, accel_m_s2};
  return step *
         refine::reference::RolloutReference(p, refine::DefaultRolloutConfig(p), input, lookup)
             .action;
}

}  // namespace mdptrack::sim
