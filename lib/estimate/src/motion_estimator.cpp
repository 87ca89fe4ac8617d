#include "mdptrack/estimate/motion_estimator.hpp"

#include <new>
#include <type_traits>

#include "target_estimator.hpp"

namespace mdptrack::estimate {
namespace {

using Kalman = EstimatorBehindInterface<CvKalmanFilter>;
using FiniteDifference = EstimatorBehindInterface<FiniteDifferenceEstimator>;

}  // namespace

MotionEstimator::MotionEstimator()
    : live_(::new (static_cast<void*>(storage_)) Kalman(DefaultConfig())),
      hold_below_speed_mm_s_(DefaultConfig().hold_below_speed_mm_s) {
  static_assert(sizeof(Kalman) <= kStorageBytes && sizeof(FiniteDifference) <= kStorageBytes &&
                    alignof(Kalman) <= kStorageAlign && alignof(FiniteDifference) <= kStorageAlign,
                "the storage holds either estimator");
  // Init() constructs over the previous estimator without destroying it.
  static_assert(std::is_trivially_destructible_v<Kalman> &&
                    std::is_trivially_destructible_v<FiniteDifference>,
                "the estimators need no destructor");
}

MotionEstimatorStatus MotionEstimator::Init(EstimatorKind kind, const EstimatorConfig& estimator,
                                            const MotionTrendConfig& trend, MotionTrendUse use) {
  if (kind != EstimatorKind::kKalman && kind != EstimatorKind::kFiniteDifference) {
    return MotionEstimatorStatus::kBadEstimatorKind;
  }
  if (Validate(estimator) != ConfigStatus::kOk) return MotionEstimatorStatus::kBadEstimatorConfig;
  if (trend_.Init(trend) != MotionTrendStatus::kOk) return MotionEstimatorStatus::kBadTrendConfig;
  // The one choice of the estimator: constructed here, called through TargetEstimator after.
  void* const storage = static_cast<void*>(storage_);
  if (kind == EstimatorKind::kKalman) {
    live_ = ::new (storage) Kalman(estimator);
  } else {
    live_ = ::new (storage) FiniteDifference(estimator);
  }
  kind_ = kind;
  use_ = use;
  hold_below_speed_mm_s_ = estimator.hold_below_speed_mm_s;
  step_us_ = int64_t{estimator.step_ms} * 1000;
  time_us_ = 0;
  has_time_ = false;
  return MotionEstimatorStatus::kOk;
}

const TargetEstimate& MotionEstimator::estimate() const { return live_->estimate(); }

void MotionEstimator::Reset() {
  live_->Reset();
  trend_.Reset();
}

int64_t MotionEstimator::Advance(uint64_t time_us) {
  int64_t dt_us = step_us_;
  if (has_time_) {
    // Intervals beyond an hour are an hour: the estimators stop at the stale time (<= 600 s).
    constexpr uint64_t kLongestUs = 3600000000ULL;
    const uint64_t dt = time_us > time_us_ ? time_us - time_us_ : 0;
    dt_us = static_cast<int64_t>(dt < kLongestUs ? dt : kLongestUs);
  }
  if (!has_time_ || time_us > time_us_) time_us_ = time_us;
  has_time_ = true;
  return dt_us;
}

EstimateStatus MotionEstimator::StepEstimator(const Observation* observation, int64_t dt_us) {
  if (observation == nullptr) return live_->Predict(dt_us);
  const EstimateStatus status = live_->Step(*observation, dt_us);
  // A refused observation leaves the estimate and the clock alone; the step still passes. An
  // integer observation is refused only out of range (NaN/inf is the metres conversion's).
  if (status != EstimateStatus::kRejectedOutOfRange) return status;
  const EstimateStatus predicted = live_->Predict(dt_us);
  (void)predicted;  // The refusal is what the caller must see; the estimate says the rest.
  return status;
}

EstimateStatus MotionEstimator::Fuse(const Observation& observation, uint64_t time_us) {
  if (Check(observation) != ObservationStatus::kOk) return EstimateStatus::kRejectedOutOfRange;
  return live_->Step(observation, Advance(time_us));
}

MotionStep MotionEstimator::Step(const Observation* observation) {
  return Step(observation, has_time_ ? time_us_ + static_cast<uint64_t>(step_us_) : 0);
}

MotionStep MotionEstimator::Step(const Observation* observation, uint64_t time_us) {
  MotionStep step{StepEstimator(observation, Advance(time_us)), GroundMotion{}, MotionCovariance{}};
  const TargetEstimate& target = live_->estimate();
  if (target.quality == EstimateQuality::kNone) return step;
  step.covariance = live_->covariance();
  step.motion = use_ == MotionTrendUse::kOn
                    ? trend_.Lead(target, trend_.Push(target), hold_below_speed_mm_s_)
                    : UnledMotion(target);
  return step;
}

}  // namespace mdptrack::estimate
