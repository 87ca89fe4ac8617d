#pragma once
/// The default target estimator: a constant-velocity Kalman filter in fixed point.
///
/// Why a Kalman filter rather than an alpha-beta filter: in steady state they are the same
/// filter (the steady-state Kalman gains are an alpha-beta pair), but the Kalman filter's
/// covariance also gives (1) the right, larger gains right after initialisation and after
/// dropouts, when an alpha-beta filter with fixed gains lags for many steps, and (2) a gate
/// in units of the predicted innovation sigma, which widens by itself after dropouts. The
/// cost is three more multiply-divides per step.
///
/// Model (per axis, x and y independent with identical noise, so one covariance serves both):
///   state (p, v), F = [[1, dT], [0, 1]], H = [1, 0], R = the fix's own sigma^2 when it has
///   one (Observation::sigma_mm), else the learned noise (observation_noise.hpp: every valid
///   fix feeds it, before the gate; obs_noise_mode kFixed keeps R = obs_sigma^2),
///   Q = accel_sigma^2 * [[dT^4/4, dT^3/2], [dT^3/2, dT^2]] (discrete white acceleration).
/// Variable interval: an interval dt is predicted as whole steps of step_ms (F and Q of the
/// step, computed once) and then one rest of dt mod step_ms (F and Q of the rest), never
/// beyond the stale time (so at most kMaxStaleAfterMissed + 1 predictions per call); at
/// dt = step_ms this is exactly one step. Q16 resolves dt to 15 us.
/// Initialisation: the first fix sets the position; the second sets the velocity by finite
/// difference over the elapsed time T and P = [[R, R/T], [R/T, 2R/T^2]].
/// Update: S = P00 + R; gate (nu_x^2 + nu_y^2) <= g^2 S; K = [P00, P01] / S;
///   P00 <- P00 R / S, P01 <- P01 R / S, P11 <- P11 - P01^2 / S (the same as (I - K H) P).
/// Manoeuvre detector: after each accepted update, m <- (m + |nu|^2 / (2 S)) / 2 (the running
/// mean of the per-axis normalised innovation squared, expected 1 on a straight track; Q16,
/// the halving rounds half up). While m > maneuver_nis_milli / 1000 the prediction adds
/// maneuver_q_scale * Q. m restarts at 1 on every (re-)initialisation; rejected fixes leave
/// it unchanged.
///
/// Formats: position as a Q16 metre offset from an integer-mm origin that is re-centred by
/// whole metres (exact) whenever the offset exceeds 1024 m, so the world range is the full
/// observation range at Q16 resolution (1.5e-5 m); velocity Q16 m/s; P00 Q16 m^2, P01 Q16
/// m^2/s, P11 Q16 m^2/s^2 (saturated; Validate keeps Q well inside). Every product is an exact
/// int64 followed by one rounding to nearest (ties away from zero).

#include <cstdint>

#include "mdptrack/estimate/estimate_types.hpp"
#include "mdptrack/estimate/estimator_base.hpp"
#include "mdptrack/estimate/observation.hpp"
#include "mdptrack/estimate/observation_noise.hpp"
#include "mdptrack/fixed/q.hpp"

namespace mdptrack::estimate {

/// StepFromMetres(), estimate() and config_status() come from EstimatorBase.
class CvKalmanFilter : public EstimatorBase<CvKalmanFilter> {
 public:
  /// config must pass Validate(); otherwise the filter uses DefaultConfig() and
  /// config_status() says why.
  explicit CvKalmanFilter(const EstimatorConfig& config);

  /// An observation dt_us (>= 0; negative counts as 0) after the previous call: initialise,
  /// predict and fuse, or reject (see EstimateStatus).
  [[nodiscard]] EstimateStatus Step(const Observation& obs, int64_t dt_us);
  /// No observation for dt_us (>= 0) since the previous call: predict (up to the stale
  /// time), or mark stale.
  [[nodiscard]] EstimateStatus Predict(int64_t dt_us);
  /// One step of step_ms: Step(obs, step_ms * 1000).
  [[nodiscard]] EstimateStatus Step(const Observation& obs) { return Step(obs, StepUs()); }
  /// One step of step_ms: Predict(step_ms * 1000).
  [[nodiscard]] EstimateStatus Predict() { return Predict(StepUs()); }
  /// Forgets everything (back to kNone).
  void Reset();

  /// Covariance per axis (the motion stage publishes it with each step, MotionStep).
  using Covariance = MotionCovariance;
  [[nodiscard]] Covariance covariance() const { return {p00_, p01_, p11_}; }
  /// The learned observation noise (see observation_noise.hpp).
  [[nodiscard]] const ObservationNoise& observation_noise() const { return noise_; }

 private:
  /// F and Q of one prediction interval.
  struct Transition {
    fixed::Q16 dt_s;
    fixed::Q16 dt2_s2;
    fixed::Q16 q00_m2;
    fixed::Q16 q01_m2_s;
    fixed::Q16 q11_m2_s2;
  };
  [[nodiscard]] Transition TransitionFor(int64_t dt_us) const;
  void BreakNoiseChain();
  void Initialise(const Observation& obs);
  void TwoPointInitialise(const Observation& obs, int64_t dt_us);
  void PredictFor(int64_t dt_us);
  void PredictState(const Transition& transition);
  void Recentre();
  void Publish();
  [[nodiscard]] bool Maneuvering() const;
  friend class EstimatorBase<CvKalmanFilter>;

  fixed::Q16 a2_m2_s4_;  // accel_sigma^2
  Transition step_;      // of step_ms
  fixed::Q16 r_m2_;      // R of the current fix: its own sigma^2, or the learned noise
  // The spacing of the fixes in noise_'s current chain (read from its second fix on) and
  // the chain's length up to 2: the learner's probe needs equally spaced fixes.
  int64_t noise_dt_us_ = 0;
  int32_t noise_chain_fixes_ = 0;
  fixed::Q16 gate2_;         // (gate sigma)^2
  fixed::Q16 maneuver_nis_;  // detector threshold; 0: off

  int32_t origin_x_mm_ = 0;
  int32_t origin_y_mm_ = 0;
  fixed::Q16 px_m_, py_m_, vx_m_s_, vy_m_s_;
  fixed::Q16 p00_, p01_, p11_;
  fixed::Q16 nis_mean_;  // running mean NIS per axis (see the class comment)
  ObservationNoise noise_;
};

}  // namespace mdptrack::estimate
