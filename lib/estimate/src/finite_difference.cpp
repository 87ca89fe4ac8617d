#include "mdptrack/estimate/finite_difference.hpp"

#include "mdptrack/fixed/rounding.hpp"
#include "mdptrack/fixed/sqrt.hpp"

namespace mdptrack::estimate {
namespace {

using fixed::Q16;

// v (m/s) * t (ms) = mm, rounded to nearest.
int64_t Travel(Q16 v_m_s, int64_t t_ms) {
  return fixed::RoundShiftRight(int64_t{v_m_s.raw()} * t_ms, 16);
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
  estimate_.consecutive_rejections = 0;
  Publish();
}

void FiniteDifferenceEstimator::Publish() {
  const int64_t since_ms = int64_t{estimate_.missed_steps} * config_.step_ms;
  estimate_.x_mm = fixed::SaturateToInt32(last_.x_mm + Travel(estimate_.vx_m_s, since_ms));
  estimate_.y_mm = fixed::SaturateToInt32(last_.y_mm + Travel(estimate_.vy_m_s, since_ms));
  estimate_.speed_m_s = fixed::HypotQ(estimate_.vx_m_s, estimate_.vy_m_s);
  PublishCourse(estimate_.vx_m_s, estimate_.vy_m_s);
}

EstimateStatus FiniteDifferenceEstimator::Step(const Observation& obs) {
  if (Check(obs) != ObservationStatus::kOk) return EstimateStatus::kRejectedOutOfRange;
  if (estimate_.quality == EstimateQuality::kNone) {
    Initialise(obs);
    return EstimateStatus::kInitialised;
  }
  if (estimate_.quality == EstimateQuality::kStale) {
    Initialise(obs);
    return EstimateStatus::kReinitialised;
  }
  const int64_t elapsed_ms = int64_t{estimate_.missed_steps + 1} * config_.step_ms;
  if (estimate_.quality == EstimateQuality::kTracking) {
    const uint64_t dx = ClampedDiff(obs.x_mm, last_.x_mm + Travel(estimate_.vx_m_s, elapsed_ms));
    const uint64_t dy = ClampedDiff(obs.y_mm, last_.y_mm + Travel(estimate_.vy_m_s, elapsed_ms));
    const auto gate = static_cast<uint64_t>(config_.gate_distance_mm);
    if (dx * dx + dy * dy > gate * gate) return RejectOutlier(obs);
  }
  // mm / ms = m / s: the paper's finite difference, one rounding.
  estimate_.vx_m_s = Q16::FromRatio(int64_t{obs.x_mm} - last_.x_mm, elapsed_ms);
  estimate_.vy_m_s = Q16::FromRatio(int64_t{obs.y_mm} - last_.y_mm, elapsed_ms);
  last_ = obs;
  estimate_.quality = EstimateQuality::kTracking;
  estimate_.missed_steps = 0;
  estimate_.consecutive_rejections = 0;
  Publish();
  return EstimateStatus::kUpdated;
}

EstimateStatus FiniteDifferenceEstimator::Predict() {
  if (estimate_.quality == EstimateQuality::kNone) return EstimateStatus::kNotInitialised;
  if (estimate_.quality == EstimateQuality::kStale) return EstimateStatus::kStale;
  return CountPrediction();
}

}  // namespace mdptrack::estimate
