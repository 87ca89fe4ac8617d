#include "mdptrack/estimate/finite_difference.hpp"

#include "mdptrack/fixed/rounding.hpp"
#include "mdptrack/fixed/sqrt.hpp"

namespace mdptrack::estimate {
namespace {

using fixed::Q16;

// v (m/s) * t (us) = mm, rounded to nearest (the rational of v * t_ms: the same bits at whole
// milliseconds). |v| < 2^31 raw and t <= the stale time (6e8 us): the product fits int64.
int64_t Travel(Q16 v_m_s, int64_t t_us) {
  return fixed::RoundDiv(int64_t{v_m_s.raw()} * t_us, int64_t{1000} << 16);
}

// |a - b| clamped to 2^31 so squares of two components fit uint64.
uint64_t ClampedDiff(int64_t a, int64_t b) {
  const uint64_t d = fixed::Magnitude(a - b);
  return d > (uint64_t{1} << 31) ? (uint64_t{1} << 31) : d;
}

}  // namespace

FiniteDifferenceEstimator::FiniteDifferenceEstimator(const EstimatorConfig& config)
    : EstimatorBase(config) {
  Reset();
}

void FiniteDifferenceEstimator::Reset() {
  last_ = {};
  ResetEstimate();
}

void FiniteDifferenceEstimator::Initialise(const Observation& obs) {
  last_ = obs;
  hold_.Reset();
  estimate_.vx_m_s = estimate_.vy_m_s = Q16();
  estimate_.quality = EstimateQuality::kPositionOnly;
  estimate_.missed_steps = 0;
  estimate_.since_fix_us = 0;
  estimate_.consecutive_rejections = 0;
  Publish();
}

void FiniteDifferenceEstimator::Publish() {
  const int64_t since_us = estimate_.since_fix_us;
  estimate_.x_mm = fixed::SaturateToInt32(last_.x_mm + Travel(estimate_.vx_m_s, since_us));
  estimate_.y_mm = fixed::SaturateToInt32(last_.y_mm + Travel(estimate_.vy_m_s, since_us));
  estimate_.speed_m_s = fixed::HypotQ(estimate_.vx_m_s, estimate_.vy_m_s);
  PublishCourse(estimate_.vx_m_s, estimate_.vy_m_s);
}

EstimateStatus FiniteDifferenceEstimator::Step(const Observation& obs, int64_t dt_us) {
  if (Check(obs) != ObservationStatus::kOk) return EstimateStatus::kRejectedOutOfRange;
  if (dt_us < 0) dt_us = 0;
  if (estimate_.quality == EstimateQuality::kNone) {
    Initialise(obs);
    return EstimateStatus::kInitialised;
  }
  if (estimate_.quality == EstimateQuality::kStale || LaterThanStale(dt_us)) {
    Initialise(obs);
    return EstimateStatus::kReinitialised;
  }
  // <= the stale time (600 s at most), > 0 unless two fixes share a time (then saturated).
  const int64_t elapsed_us = estimate_.since_fix_us + dt_us;
  if (estimate_.quality == EstimateQuality::kTracking) {
    const uint64_t dx = ClampedDiff(obs.x_mm, last_.x_mm + Travel(estimate_.vx_m_s, elapsed_us));
    const uint64_t dy = ClampedDiff(obs.y_mm, last_.y_mm + Travel(estimate_.vy_m_s, elapsed_us));
    const auto gate = static_cast<uint64_t>(config_.gate_distance_mm);
    if (dx * dx + dy * dy > gate * gate) return RejectOutlier(obs, dt_us);
  }
  // mm * 1000 / us = m / s: the paper's finite difference, one rounding.
  estimate_.vx_m_s = Q16::FromRatio((int64_t{obs.x_mm} - last_.x_mm) * 1000, elapsed_us);
  estimate_.vy_m_s = Q16::FromRatio((int64_t{obs.y_mm} - last_.y_mm) * 1000, elapsed_us);
  last_ = obs;
  estimate_.quality = EstimateQuality::kTracking;
  estimate_.missed_steps = 0;
  estimate_.since_fix_us = 0;
  estimate_.consecutive_rejections = 0;
  Publish();
  return EstimateStatus::kUpdated;
}

EstimateStatus FiniteDifferenceEstimator::Predict(int64_t dt_us) {
  if (estimate_.quality == EstimateQuality::kNone) return EstimateStatus::kNotInitialised;
  if (estimate_.quality == EstimateQuality::kStale) return EstimateStatus::kStale;
  return CountPrediction(dt_us < 0 ? 0 : dt_us);
}

}  // namespace mdptrack::estimate
