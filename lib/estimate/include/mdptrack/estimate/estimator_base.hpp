#pragma once
/// What the two target estimators (CvKalmanFilter, FiniteDifferenceEstimator) share: the
/// configuration, the course hold and the published estimate, the public calls that only
/// read or convert, and the bookkeeping of gate rejections and missed steps.
///
/// A plain base, not an interface: no virtual functions (lib/ is built without RTTI, and a
/// polymorphic type in a public header would need its typeinfo under UBSan's vptr check;
/// src/target_estimator.hpp holds the one interface). The estimator passes itself as
/// `Estimator` and befriends the base, which calls its Step(), Initialise() and Publish().

#include "mdptrack/estimate/estimate_types.hpp"
#include "mdptrack/estimate/observation.hpp"

namespace mdptrack::estimate {

template <typename Estimator>
class EstimatorBase {
 public:
  /// One step with an observation in metres (checked conversion; on NaN/inf/out-of-range the
  /// estimate is unchanged, time does not advance, and the caller should Predict()).
  [[nodiscard]] EstimateStatus StepFromMetres(float x_m, float y_m) {
    const ObservationResult r = ObservationFromMetres(x_m, y_m);
    return r.status == ObservationStatus::kOk ? Self().Step(r.obs) : RejectionStatus(r.status);
  }

  [[nodiscard]] const TargetEstimate& estimate() const { return estimate_; }
  [[nodiscard]] ConfigStatus config_status() const { return config_status_; }

 protected:
  /// config must pass Validate(); otherwise the estimator uses DefaultConfig() and
  /// config_status() says why.
  explicit EstimatorBase(const EstimatorConfig& config)
      : config_(config), config_status_(Validate(config)) {
    if (config_status_ != ConfigStatus::kOk) config_ = DefaultConfig();
  }
  EstimatorBase(const EstimatorBase&) = default;
  EstimatorBase& operator=(const EstimatorBase&) = default;
  ~EstimatorBase() = default;

  /// Forgets the course and the estimate (back to kNone, course held); rejected_total stays.
  void ResetEstimate() {
    hold_.Reset();
    const uint32_t rejected = estimate_.rejected_total;
    estimate_ = TargetEstimate{};
    estimate_.rejected_total = rejected;
    estimate_.course_held = true;
    estimate_.quality = EstimateQuality::kNone;
  }

  /// The nominal step, microseconds.
  [[nodiscard]] int64_t StepUs() const { return int64_t{config_.step_ms} * 1000; }

  /// True when a fix dt_us after the previous call comes later than the stale time after the
  /// last accepted one: the estimate would have turned stale by then, so the fix restarts it.
  [[nodiscard]] bool LaterThanStale(int64_t dt_us) const {
    return estimate_.since_fix_us + dt_us > StaleAfterUs(config_);
  }

  /// The part of a dt_us without a fix worth predicting: up to the stale time, >= 0.
  [[nodiscard]] int64_t PredictableUs(int64_t dt_us) const {
    const int64_t left_us = StaleAfterUs(config_) - estimate_.since_fix_us;
    return dt_us < left_us ? (dt_us > 0 ? dt_us : 0) : (left_us > 0 ? left_us : 0);
  }

  /// `obs` failed the gate: counted (rejected_total saturating); after
  /// reinit_after_rejections in a row the estimator restarts from it (kReinitialised),
  /// otherwise the call counts as missed over dt_us (kRejectedOutlier).
  [[nodiscard]] EstimateStatus RejectOutlier(const Observation& obs, int64_t dt_us) {
    CountRejection(&estimate_);
    if (estimate_.consecutive_rejections >= config_.reinit_after_rejections) {
      Self().Initialise(obs);
      return EstimateStatus::kReinitialised;
    }
    CountMissedTime(config_, dt_us, &estimate_);
    Self().Publish();
    return EstimateStatus::kRejectedOutlier;
  }

  /// The end of a Predict() that predicted: one missed call of dt_us, published; kStale if the
  /// estimate turned stale, kPredicted otherwise.
  [[nodiscard]] EstimateStatus CountPrediction(int64_t dt_us) {
    CountMissedTime(config_, dt_us, &estimate_);
    Self().Publish();
    return estimate_.quality == EstimateQuality::kStale ? EstimateStatus::kStale
                                                        : EstimateStatus::kPredicted;
  }

  /// Publishes the course for velocity (vx_m_s, vy_m_s) at the estimate's speed: the hold
  /// follows it while tracking, and keeps its course otherwise.
  void PublishCourse(fixed::Q16 vx_m_s, fixed::Q16 vy_m_s) {
    if (estimate_.quality == EstimateQuality::kTracking) {
      estimate_.course = hold_.Update(vx_m_s, vy_m_s, estimate_.speed_m_s, config_);
    } else {
      estimate_.course = hold_.course();
    }
    estimate_.course_held = hold_.held();
  }

  EstimatorConfig config_;
  ConfigStatus config_status_;
  CourseHold hold_;
  TargetEstimate estimate_{};

 private:
  Estimator& Self() { return static_cast<Estimator&>(*this); }
};

}  // namespace mdptrack::estimate
