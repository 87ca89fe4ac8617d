#pragma once
/// The one interface of the target estimators (CvKalmanFilter, FiniteDifferenceEstimator):
/// what a caller needs per step, whichever estimator was chosen.
///
/// Why virtual functions: the estimator is chosen once (MotionEstimator::Init) and then called
/// every step; one indirect call per step replaces a choice by kind on every call. No RTTI
/// and no heap are involved: an implementation lives in its caller's storage (a member, or
/// MotionEstimator's storage), and nothing is ever deleted through this interface, so its
/// destructor is protected and not virtual (a virtual one would emit a deleting destructor
/// that references operator delete).

#include <cstdint>

#include "mdptrack/estimate/estimate_types.hpp"
#include "mdptrack/estimate/observation.hpp"

namespace mdptrack::estimate {

/// Which target estimator a MotionEstimator runs.
enum class EstimatorKind : uint8_t {
  kKalman = 0,            ///< Constant-velocity Kalman filter (default; cv_kalman.hpp).
  kFiniteDifference = 1,  ///< The paper's finite difference, for reproduction.
};

class TargetEstimator {
 public:
  /// One step with an observation: initialise, fuse, or reject (see EstimateStatus).
  [[nodiscard]] virtual EstimateStatus Step(const Observation& obs) = 0;
  /// One step without an observation (dropout): predict, or mark stale.
  [[nodiscard]] virtual EstimateStatus Predict() = 0;
  /// Forgets the target (back to EstimateQuality::kNone); keeps the configuration.
  virtual void Reset() = 0;
  /// The estimate after the last Step(), Predict() or Reset().
  [[nodiscard]] virtual const TargetEstimate& estimate() const = 0;

 protected:
  TargetEstimator() = default;
  TargetEstimator(const TargetEstimator&) = default;
  TargetEstimator& operator=(const TargetEstimator&) = default;
  ~TargetEstimator() = default;
};

}  // namespace mdptrack::estimate
