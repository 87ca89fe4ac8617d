#pragma once
/// The double twin of lib/estimate's CvKalmanFilter and CourseHold: the same model,
/// initialisation, gate, re-initialisation, staleness and heading hold, with the same integer
/// configuration (estimate::EstimatorConfig), in double. It is the estimator of the Tracker's
/// twin (tracker_reference.hpp) and of the studies, so that the fixed-point Tracker and its
/// twin differ only by fixed-point rounding, not by algorithm.
#include <optional>

#include "mdptrack/estimate/estimate_types.hpp"
#include "reference/geometry.hpp"

namespace mdptrack::reference {

/// The double twin of estimate::ObservationNoise: the same probe (third difference of four
/// consecutive fixes), votes, step schedule, outlier rule and bounds, without rounding.
class ObservationNoiseReference {
 public:
  ObservationNoiseReference(int32_t sigma_mm, estimate::ObsNoiseMode mode);
  /// Feeds a fix [m] with no sigma of its own.
  void Observe(const Vec2& z_m);
  /// A step without such a fix: the probe chain restarts.
  void Break() { fixes_ = 0; }
  void Reset();
  /// Per-axis variance, m^2.
  [[nodiscard]] double r_m2() const { return r_m2_; }

 private:
  double prior_m2_;
  estimate::ObsNoiseMode mode_;
  double r_m2_ = 0.0;
  int shift_ = 1;
  int balance_ = 0;
  int votes_ = 0;
  int outlier_run_ = 0;
  int fixes_ = 0;
  Vec2 z_m_[3] = {};
};

/// The twin of estimate::TargetEstimate: what the estimator publishes, in double.
struct TargetEstimateReference {
  bool valid = false;  ///< False until the first observation.
  Vec2 position_m;     ///< World position, m.
  Vec2 velocity_m_s;   ///< World velocity, m/s.
  double speed_m_s = 0.0;
  double course_rad = 0.0;  ///< Held below the hold speed (see estimate_types.hpp).
  bool course_held = true;
  bool fix_accepted = false;   ///< This call's observation was taken (initialised or fused).
  bool position_only = false;  ///< One fix so far: no velocity yet.
  /// The covariance per axis (lib/estimate's MotionCovariance), 0 when not valid or kept by
  /// no filter: P00 m^2, P01 m^2/s, P11 m^2/s^2.
  double pos_var_m2 = 0.0;
  double pos_vel_cov_m2_s = 0.0;
  double vel_var_m2_s2 = 0.0;
};

class CvKalmanReference {
 public:
  explicit CvKalmanReference(const estimate::EstimatorConfig& config);

  /// One call dt_s after the previous one: fuse the observation, or predict when there is
  /// none. The interval is predicted as lib/estimate does: whole steps, then the rest, never
  /// beyond the stale time; a fix later than the stale time restarts the filter.
  /// @param[in] obs_m [m] the observed world position, nullopt on a dropout.
  /// @param[in] dt_s [s] >= 0, the time since the previous call.
  /// @param[in] sigma_m [m] the fix's own noise sigma per axis, 0 = unknown (learned noise).
  TargetEstimateReference Step(const std::optional<Vec2>& obs_m, double dt_s, double sigma_m = 0.0);
  /// One step of step_ms: Step(obs_m, step_ms / 1000).
  TargetEstimateReference Step(const std::optional<Vec2>& obs_m) { return Step(obs_m, dt_s_); }
  /// The learned per-axis noise variance, m^2.
  [[nodiscard]] double learned_r_m2() const { return noise_.r_m2(); }

 private:
  enum class Quality { kNone, kPositionOnly, kTracking, kStale };
  void BreakNoiseChain();
  void Initialise(const Vec2& z);
  void PredictState(double dt_s);
  void PredictFor(double dt_s);
  void CountMissed(double dt_s);
  TargetEstimateReference Publish();
  [[nodiscard]] bool Maneuvering() const;

  estimate::EstimatorConfig config_;
  double dt_s_, r_m2_, q00_, q01_, q11_, gate2_;
  Quality quality_ = Quality::kNone;
  Vec2 p_m_{}, v_m_s_{};
  double p00_ = 0.0, p01_ = 0.0, p11_ = 0.0;
  double nis_mean_ = 1.0;  ///< The manoeuvre detector's running mean NIS per axis.
  ObservationNoiseReference noise_;
  /// The spacing of the fixes in noise_'s chain (from its second fix) and the chain's length
  /// up to 2, as lib/estimate keeps them.
  double noise_dt_s_ = 0.0;
  int noise_chain_fixes_ = 0;
  bool accepted_ = false;     ///< For Publish(): this call took its observation.
  double since_fix_s_ = 0.0;  ///< Time since the last accepted fix, capped at the stale time.
  double stale_s_ = 0.0;
  int rejections_ = 0;
  bool held_ = true;
  double course_rad_ = 0.0;
};

}  // namespace mdptrack::reference
