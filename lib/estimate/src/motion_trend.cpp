#include "mdptrack/estimate/motion_trend.hpp"

#include "mdptrack/fixed/rounding.hpp"
#include "mdptrack/fixed/sqrt.hpp"
#include "mdptrack/fixed/trig.hpp"

namespace mdptrack::estimate {

MotionTrendStatus Validate(const MotionTrendConfig& config) {
  if (config.steady_window_steps < 1 || config.steady_window_steps > kMaxSteadyWindow) {
    return MotionTrendStatus::kBadWindow;
  }
  if (config.steady_speed_change_q16 < 0) return MotionTrendStatus::kBadBand;
  if (config.velocity_lead_steps < 0 || config.velocity_lead_steps > kMaxSteadyWindow) {
    return MotionTrendStatus::kBadLead;
  }
  return MotionTrendStatus::kOk;
}

MotionTrendStatus MotionTrend::Init(const MotionTrendConfig& config) {
  const MotionTrendStatus status = Validate(config);
  if (status != MotionTrendStatus::kOk) return status;
  config_ = config;
  Reset();
  return MotionTrendStatus::kOk;
}

void MotionTrend::Reset() {
  count_ = 0;
  next_ = 0;
}

MotionTrendReading MotionTrend::Push(const TargetEstimate& estimate) {
  const Sample now{estimate.speed_m_s.raw(), estimate.vx_m_s.raw(), estimate.vy_m_s.raw()};
  history_[static_cast<size_t>(next_)] = now;
  next_ = (next_ + 1) % kSlots;
  if (count_ < kSlots) ++count_;
  MotionTrendReading reading{};
  const int32_t window = config_.steady_window_steps;
  if (count_ <= window) return reading;  // Not enough history yet: steady.
  const Sample& past = history_[static_cast<size_t>((next_ - 1 - window + 2 * kSlots) % kSlots)];
  const int64_t band = config_.steady_speed_change_q16;
  const int64_t change = int64_t{now.speed_q16} - past.speed_q16;
  if (fixed::Magnitude(change) > static_cast<uint64_t>(band)) {
    reading.accel_q16 = fixed::SaturateToInt32(fixed::RoundDiv(change, window));
  }
  // dv saturated to int32 (32768 m/s, far above any target), so each square is <= 2^62 and
  // |dv|^2 > band^2 is exact in uint64 (no square root on the per-step path).
  reading.dvx_q16 = fixed::SaturateToInt32(int64_t{now.vx_q16} - past.vx_q16);
  reading.dvy_q16 = fixed::SaturateToInt32(int64_t{now.vy_q16} - past.vy_q16);
  const uint64_t dvx = fixed::Magnitude(reading.dvx_q16);
  const uint64_t dvy = fixed::Magnitude(reading.dvy_q16);
  reading.velocity_changed =
      dvx * dvx + dvy * dvy > static_cast<uint64_t>(band) * static_cast<uint64_t>(band);
  return reading;
}

GroundMotion UnledMotion(const TargetEstimate& estimate) {
  return {.x_mm = estimate.x_mm,
          .y_mm = estimate.y_mm,
          .course = estimate.course,
          .speed_m_s = estimate.speed_m_s,
          .course_held = estimate.course_held,
          .quality = estimate.quality};
}

GroundMotion MotionTrend::Lead(const TargetEstimate& estimate, const MotionTrendReading& reading,
                               int32_t hold_below_speed_mm_s) const {
  GroundMotion motion = UnledMotion(estimate);
  motion.accel_q16 = reading.accel_q16;
  const int32_t lead = config_.velocity_lead_steps;
  // No lead while the estimator holds the course: the velocity's direction is not trusted then.
  if (lead == 0 || !reading.velocity_changed || estimate.course_held) return motion;
  const int32_t window = config_.steady_window_steps;
  const int32_t vx = fixed::SaturateToInt32(
      int64_t{estimate.vx_m_s.raw()} + fixed::RoundDiv(int64_t{reading.dvx_q16} * lead, window));
  const int32_t vy = fixed::SaturateToInt32(
      int64_t{estimate.vy_m_s.raw()} + fixed::RoundDiv(int64_t{reading.dvy_q16} * lead, window));
  motion.speed_m_s = fixed::HypotQ(fixed::Q16::FromRaw(vx), fixed::Q16::FromRaw(vy));
  motion.velocity_led = true;
  const int64_t speed_mm_s = motion.speed_m_s.ToMilli();
  if (speed_mm_s > 0 && speed_mm_s >= hold_below_speed_mm_s) motion.course = fixed::Atan2(vy, vx);
  return motion;
}

}  // namespace mdptrack::estimate
