#pragma once
/// The paper's estimator (Sec. III-A, kept for reproduction): the velocity is the finite
/// difference of the last two accepted observations, v = (z_k - z_{k-1}) / T, where T is the
/// time between them (the real interval: dT at the model's rate, longer after dropouts), and
/// the position is the last observation, propagated at v through the time since.
///
/// Gate: an observation farther than gate_distance_mm from the propagated position is
/// rejected and counted; after reinit_after_rejections in a row the estimator restarts from
/// that observation. The second observation is never gated (no velocity to predict with).
/// Formats: velocity Q16 m/s computed as round(dz_mm * 1000 / T_us) (exact int64, one
/// rounding; the same bits as round(dz_mm / T_ms) when T is whole milliseconds).

#include <cstdint>

#include "mdptrack/estimate/estimate_types.hpp"
#include "mdptrack/estimate/estimator_base.hpp"
#include "mdptrack/estimate/observation.hpp"

namespace mdptrack::estimate {

/// The calls are CvKalmanFilter's (cv_kalman.hpp); StepFromMetres(), estimate() and
/// config_status() come from EstimatorBase.
class FiniteDifferenceEstimator : public EstimatorBase<FiniteDifferenceEstimator> {
 public:
  /// config must pass Validate(); otherwise DefaultConfig() is used and config_status() says why.
  explicit FiniteDifferenceEstimator(const EstimatorConfig& config);

  [[nodiscard]] EstimateStatus Step(const Observation& obs, int64_t dt_us);
  [[nodiscard]] EstimateStatus Predict(int64_t dt_us);
  [[nodiscard]] EstimateStatus Step(const Observation& obs) { return Step(obs, StepUs()); }
  [[nodiscard]] EstimateStatus Predict() { return Predict(StepUs()); }
  void Reset();

 private:
  void Initialise(const Observation& obs);
  void Publish();
  friend class EstimatorBase<FiniteDifferenceEstimator>;

  Observation last_{};
};

}  // namespace mdptrack::estimate
