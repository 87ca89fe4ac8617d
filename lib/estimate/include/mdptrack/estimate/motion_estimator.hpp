#pragma once
/// The motion stage: the chosen target estimator and, when asked for, the motion trend (the
/// acceleration and the velocity lead, motion_trend.hpp), as one owned stage. Per step it fuses
/// or predicts and publishes the target's motion over the ground (GroundMotion).
///
/// Storage: the estimator chosen at Init() is constructed in this object's own storage (the
/// size of the larger estimator) and called through one interface (lib/estimate's private
/// TargetEstimator, src/target_estimator.hpp), so only the chosen one exists and no step
/// chooses again. The adapters are trivially destructible (static_asserted in
/// motion_estimator.cpp), so Init() constructs over the previous one.
#include <cstddef>
#include <cstdint>

#include "mdptrack/estimate/cv_kalman.hpp"
#include "mdptrack/estimate/estimate_types.hpp"
#include "mdptrack/estimate/finite_difference.hpp"
#include "mdptrack/estimate/motion_trend.hpp"
#include "mdptrack/estimate/observation.hpp"

namespace mdptrack::estimate {

/// Which target estimator a MotionEstimator runs.
enum class EstimatorKind : uint8_t {
  kKalman = 0,            ///< Constant-velocity Kalman filter (default; cv_kalman.hpp).
  kFiniteDifference = 1,  ///< The paper's finite difference, for reproduction.
};

class TargetEstimator;  // src/target_estimator.hpp: the estimators' interface, private.

/// Whether the stage reads the trend.
enum class MotionTrendUse : uint8_t {
  kOff = 0,  ///< The motion is the estimate as it is, acceleration 0 (constant velocity).
  kOn = 1,   ///< The trend's acceleration and velocity lead (motion_trend.hpp).
};

/// Why MotionEstimator::Init() refused (the stage then keeps its previous state).
enum class MotionEstimatorStatus : uint8_t {
  kOk = 0,
  kBadEstimatorKind,    ///< Not an EstimatorKind value.
  kBadEstimatorConfig,  ///< estimate::Validate(EstimatorConfig) failed.
  kBadTrendConfig,      ///< estimate::Validate(MotionTrendConfig) failed (even with kOff).
};

/// What one MotionEstimator::Step() did.
struct MotionStep {
  EstimateStatus estimate_status;  ///< What the estimator did with this step's observation.
  GroundMotion motion;             ///< The motion after the step (quality kNone: no target).
  /// The estimator's covariance after the step (all zero with no target, or from the finite
  /// difference): how far the decision's start state may be off.
  MotionCovariance covariance;
};

class MotionEstimator {
 public:
  /// A Kalman filter at DefaultConfig(), trend off, until Init().
  MotionEstimator();
  MotionEstimator(const MotionEstimator&) = delete;
  MotionEstimator& operator=(const MotionEstimator&) = delete;

  /// Chooses and configures the estimator and the trend, and forgets the target. Checks, in
  /// this order, the kind, the estimator config and the trend config (validated whatever
  /// `use`, so a config is accepted or refused alike in every mode).
  [[nodiscard]] MotionEstimatorStatus Init(EstimatorKind kind, const EstimatorConfig& estimator,
                                           const MotionTrendConfig& trend, MotionTrendUse use);

  /// One decision step at time_us: fuses `observation` (or predicts to time_us when it is
  /// nullptr). A refused observation (kRejectedNotFinite, kRejectedOutOfRange) leaves the
  /// estimate alone and the step is predicted; the status is the refusal. With kOn every
  /// step that ends with an estimate enters the trend's history (the trend counts decision
  /// steps). time_us is the stage's clock: the interval since its previous call is what the
  /// estimator predicts over (a time not after it counts as no interval).
  [[nodiscard]] MotionStep Step(const Observation* observation, uint64_t time_us);
  /// One decision step of step_ms after the previous call (the first call at time 0).
  [[nodiscard]] MotionStep Step(const Observation* observation);
  /// An observation at time_us between decision steps: fused (the estimate moves to
  /// time_us), the trend untouched. A refused observation changes nothing, the clock neither.
  [[nodiscard]] EstimateStatus Fuse(const Observation& observation, uint64_t time_us);

  /// Forgets the target and the trend's history; keeps the configuration and the clock.
  void Reset();

  [[nodiscard]] const TargetEstimate& estimate() const;
  [[nodiscard]] EstimatorKind kind() const { return kind_; }

 private:
  [[nodiscard]] EstimateStatus StepEstimator(const Observation* observation, int64_t dt_us);
  /// The interval from the clock to time_us (0 when not after it; one step before any call),
  /// and the clock moved to time_us.
  [[nodiscard]] int64_t Advance(uint64_t time_us);

  static constexpr size_t kStorageAlign = 8;
  /// The larger estimator plus the interface's vtable pointer, rounded up to the alignment
  /// (checked in motion_estimator.cpp).
  static constexpr size_t kStorageBytes =
      ((sizeof(CvKalmanFilter) > sizeof(FiniteDifferenceEstimator)
            ? sizeof(CvKalmanFilter)
            : sizeof(FiniteDifferenceEstimator)) +
       sizeof(void*) + kStorageAlign - 1) /
      kStorageAlign * kStorageAlign;
  /// The chosen estimator lives here; live_ points to it.
  alignas(kStorageAlign) std::byte storage_[kStorageBytes];
  TargetEstimator* live_ = nullptr;
  EstimatorKind kind_ = EstimatorKind::kKalman;
  MotionTrend trend_;
  MotionTrendUse use_ = MotionTrendUse::kOff;
  int32_t hold_below_speed_mm_s_ = 0;  ///< The estimator's hold speed, for the lead's course.
  int64_t step_us_ = 1000000;          ///< The estimator's step.
  uint64_t time_us_ = 0;               ///< The clock: the time of the last call.
  bool has_time_ = false;              ///< False until the first call after Init().
};

}  // namespace mdptrack::estimate
