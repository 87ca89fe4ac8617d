#include "reference/motion_trend_reference.hpp"

#include <cmath>

namespace mdptrack::reference {

MotionTrendReferenceConfig TrendConfigOf(const tracker::TrackerConfig& config) {
  MotionTrendReferenceConfig c;
  c.window_steps = config.motion_trend.steady_window_steps;
  c.band_m_s = config.motion_trend.steady_speed_change_q16 / 65536.0;
  c.lead_steps = config.motion_trend.velocity_lead_steps;
  c.hold_speed_m_s = 1e-3 * config.estimator_config.hold_below_speed_mm_s;
  return c;
}

MotionReference MotionTrendReference::PushAndRead(const TargetEstimateReference& e) {
  MotionReference motion;
  motion.speed_m_s = e.speed_m_s;
  motion.course_rad = e.course_rad;
  const auto window = static_cast<size_t>(config_.window_steps);
  history_.push_back({e.speed_m_s, e.velocity_m_s});
  if (history_.size() > window + 1) history_.pop_front();
  if (history_.size() <= window) return motion;  // Not enough history yet: steady.
  const Sample& past = history_.front();
  const double change = e.speed_m_s - past.speed_m_s;
  if (std::abs(change) > config_.band_m_s) {
    motion.speed_changed = true;
    motion.accel_m_s2 = change / static_cast<double>(window);
  }
  const Vec2 dv = e.velocity_m_s - past.velocity_m_s;
  // No lead while the estimator holds the course: the velocity's direction is not trusted then.
  if (config_.lead_steps != 0 && !e.course_held && std::hypot(dv.x, dv.y) > config_.band_m_s) {
    const double lead = config_.lead_steps / static_cast<double>(window);
    const Vec2 led = e.velocity_m_s + lead * dv;
    motion.velocity_led = true;
    motion.speed_m_s = std::hypot(led.x, led.y);
    if (motion.speed_m_s > 0.0 && motion.speed_m_s >= config_.hold_speed_m_s) {
      motion.course_rad = std::atan2(led.y, led.x);
    }
  }
  return motion;
}

}  // namespace mdptrack::reference
