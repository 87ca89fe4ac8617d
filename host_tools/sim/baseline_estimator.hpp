#pragma once
/// The baselines' target estimators, in double. They are not twins of lib/estimate (its
/// twin is reference/cv_kalman_reference.hpp): a continuous-time constant-velocity Kalman
/// filter tuned for the baselines, and the paper's finite difference without a gate.

#include <array>
#include <optional>

#include "sim/types.hpp"

namespace mdptrack::sim {

/// A baseline's target estimate at the time of the latest update.
struct BaselineEstimate {
  bool valid = false;  ///< False until the first observation.
  Vec2 position_m;
  Vec2 velocity_m_s;
};

/// Which estimator a baseline uses.
enum class BaselineEstimatorKind : uint8_t {
  kKalman,            ///< Constant-velocity Kalman filter (lgvf's and l1's default).
  kFiniteDifference,  ///< The paper's x_k - x_{k-1} on raw observations.
};

/// Constant-velocity Kalman filter on [x, y, vx, vy] with white-acceleration process noise.
/// Dropouts (no observation) predict only; a gap of dt_s <= 0 is treated as no motion.
class BaselineKalman {
 public:
  /// accel_psd_m2_s3: process noise spectral density; noise_variance_m2: per-axis R.
  BaselineKalman(double accel_psd_m2_s3, double noise_variance_m2);
  void Reset();
  /// Advances to time t_s and folds in the observation if there is one.
  BaselineEstimate Update(double t_s, const std::optional<Vec2>& obs_m);

 private:
  double q_;
  double r_;
  bool init_ = false;
  double t_s_ = 0.0;
  std::array<double, 4> x_{};
  std::array<std::array<double, 4>, 4> p_{};
};

/// The paper's estimator: velocity from the last two decision steps' observations (dropouts
/// hold the last velocity and dead-reckon the position). With several observations per step
/// (`--obs-rate`), each step's observations count as one, their mean at their mean time, and
/// the position is extrapolated from there to the decision instant.
class BaselineFiniteDifference {
 public:
  void Reset();
  /// Folds in one observation; `closes_step` (a decision instant) ends the step's set and
  /// updates the estimate, which is returned (between decisions: the last one).
  BaselineEstimate Update(double t_s, const std::optional<Vec2>& obs_m, bool closes_step = true);

 private:
  bool have_ = false;
  double t_s_ = 0.0;
  Vec2 pos_m_;
  Vec2 vel_m_s_;
  Vec2 bin_sum_m_;  ///< Observations of the current step.
  double bin_t_sum_s_ = 0.0;
  int32_t bin_count_ = 0;
};

/// Either estimator behind one call.
class BaselineEstimator {
 public:
  BaselineEstimator(BaselineEstimatorKind kind, double noise_variance_m2);
  void Reset();
  /// The Kalman filter folds in every observation; the finite difference see above.
  BaselineEstimate Update(double t_s, const std::optional<Vec2>& obs_m, bool closes_step = true);
  [[nodiscard]] BaselineEstimatorKind kind() const { return kind_; }

  /// Process noise of the Kalman filter (m^2/s^3); tuned on the paper paths (see report).
  static constexpr double kAccelPsd = 0.5;

 private:
  BaselineEstimatorKind kind_;
  BaselineKalman kf_;
  BaselineFiniteDifference fd_;
};

}  // namespace mdptrack::sim
