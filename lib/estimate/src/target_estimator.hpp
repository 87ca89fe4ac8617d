#pragma once
// Private to lib/estimate (the motion stage): the one interface of the target estimators and
// the adapter that puts an estimator behind it.
//
// Why virtual functions: the estimator is chosen once (MotionEstimator::Init) and then called
// every step; one indirect call per step replaces a choice by kind on every call. No heap:
// the adapter lives in MotionEstimator's storage, and nothing is deleted through the
// interface, so its destructor is protected and not virtual (a virtual one would emit a
// deleting destructor that references operator delete).
// Why private: lib/ is built without RTTI, and a caller built with RTTI and UBSan's vptr check
// needs the typeinfo of every polymorphic class it touches. So no polymorphic type appears in
// a public header: CvKalmanFilter and FiniteDifferenceEstimator stay plain value types, and
// only this file's adapters are polymorphic.

#include "mdptrack/estimate/estimate_types.hpp"
#include "mdptrack/estimate/observation.hpp"

namespace mdptrack::estimate {

class TargetEstimator {
 public:
  /// An observation dt_us after the previous call: initialise, fuse, or reject.
  [[nodiscard]] virtual EstimateStatus Step(const Observation& obs, int64_t dt_us) = 0;
  /// No observation for dt_us since the previous call: predict, or mark stale.
  [[nodiscard]] virtual EstimateStatus Predict(int64_t dt_us) = 0;
  /// Forgets the target (back to EstimateQuality::kNone); keeps the configuration.
  virtual void Reset() = 0;
  /// The estimate after the last Step(), Predict() or Reset().
  [[nodiscard]] virtual const TargetEstimate& estimate() const = 0;
  /// The covariance after the last call; all zero for an estimator that keeps none.
  [[nodiscard]] virtual MotionCovariance covariance() const = 0;

 protected:
  TargetEstimator() = default;
  TargetEstimator(const TargetEstimator&) = default;
  TargetEstimator& operator=(const TargetEstimator&) = default;
  ~TargetEstimator() = default;
};

/// An estimator (CvKalmanFilter, FiniteDifferenceEstimator) behind TargetEstimator.
template <typename Estimator>
class EstimatorBehindInterface final : public TargetEstimator {
 public:
  explicit EstimatorBehindInterface(const EstimatorConfig& config) : estimator_(config) {}
  [[nodiscard]] EstimateStatus Step(const Observation& obs, int64_t dt_us) override {
    return estimator_.Step(obs, dt_us);
  }
  [[nodiscard]] EstimateStatus Predict(int64_t dt_us) override { return estimator_.Predict(dt_us); }
  void Reset() override { estimator_.Reset(); }
  [[nodiscard]] const TargetEstimate& estimate() const override { return estimator_.estimate(); }
  [[nodiscard]] MotionCovariance covariance() const override {
    if constexpr (requires { estimator_.covariance(); }) {
      return estimator_.covariance();
    } else {
      return MotionCovariance{};
    }
  }

 private:
  Estimator estimator_;
};

}  // namespace mdptrack::estimate
