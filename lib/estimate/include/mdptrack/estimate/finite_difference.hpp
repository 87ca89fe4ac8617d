#pragma once
/// The paper's estimator (Sec. III-A, kept for reproduction): the velocity is the finite
/// difference of the last two accepted observations, v = (z_k - z_{k-1}) / T, where T is the
/// time between them (dT, or a multiple of it after dropouts), and the position is the last
/// observation, propagated at v through missed steps.
///
/// Gate: an observation farther than gate_distance_mm from the propagated position is
/// rejected and counted; after reinit_after_rejections in a row the estimator restarts from
/// that observation. The second observation is never gated (no velocity to predict with).
/// Formats: velocity Q16 m/s computed as round(dz_mm / T_ms) (exact int64, one rounding).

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

  [[nodiscard]] EstimateStatus Step(const Observation& obs);
  [[nodiscard]] EstimateStatus Predict();
  void Reset();

 private:
  void Initialise(const Observation& obs);
  void Publish();
  friend class EstimatorBase<FiniteDifferenceEstimator>;

  Observation last_{};
};

}  // namespace mdptrack::estimate
