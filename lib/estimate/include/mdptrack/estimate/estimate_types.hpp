#pragma once
/// What both target estimators share: their configuration, their per-step status and the
/// estimate they publish (which lib/frame's TargetMotion takes as x_mm, y_mm, course, speed).
///
/// Time: Step(obs, dt_us) and Predict(dt_us) cover dt_us since the estimator's previous call
/// (any interval: a 50 Hz or a 0.2 Hz caller); Step(obs) and Predict() cover one step of
/// EstimatorConfig::step_ms, and at dt_us = step_ms * 1000 both compute the same bits. The
/// estimate turns stale once stale_after_missed * step_ms pass without an accepted observation.
/// Heading hold: when the speed estimate falls below hold_below_speed_mm_s the published
/// course freezes at the last good course (course_held = true) until the speed rises to
/// release_above_speed_mm_s (hysteresis, so a parked target's noise cannot spin the target
/// frame). Before any good course exists the course is 0 (world +x) and held.

#include <cstdint>

#include "mdptrack/estimate/observation.hpp"
#include "mdptrack/estimate/observation_noise.hpp"
#include "mdptrack/fixed/angle.hpp"
#include "mdptrack/fixed/q.hpp"

namespace mdptrack::estimate {

/// Largest EstimatorConfig::stale_after_missed: it bounds every prediction to 60 steps.
inline constexpr int32_t kMaxStaleAfterMissed = 60;

struct EstimatorConfig {
  int32_t step_ms;  ///< Step Delta_T, [10, 10000] ms.
  /// Observation noise sigma per axis (Kalman), [100, 100000] mm: the prior of the learned
  /// noise, the sensor's stated sigma, or the fixed sigma (obs_noise_mode).
  int32_t obs_sigma_mm;
  int32_t accel_sigma_mm_s2;        ///< White-acceleration sigma (Kalman), [1, 20000] mm/s^2.
  int32_t gate_millisigma;          ///< Kalman gate on the innovation, sigma * 1000, [1000, 20000].
  int32_t gate_distance_mm;         ///< Finite-difference gate on |z - prediction|, [1, 1e8] mm.
  int32_t reinit_after_rejections;  ///< Consecutive rejections that re-initialise, [1, 1000].
  /// The estimate turns stale after stale_after_missed * step_ms without an accepted
  /// observation, [1, kMaxStaleAfterMissed].
  int32_t stale_after_missed;
  int32_t hold_below_speed_mm_s;     ///< Heading hold engages below this speed, [0, 100000].
  int32_t release_above_speed_mm_s;  ///< ... and releases at or above this, >= hold_below.
  /// Manoeuvre detector (Kalman): when the running mean of the per-axis normalised innovation
  /// squared exceeds maneuver_nis_milli / 1000, the next prediction adds maneuver_q_scale * Q
  /// instead of Q. [0, 1000000]; 0 turns the detector off.
  int32_t maneuver_nis_milli;
  int32_t maneuver_q_scale;  ///< Process-noise multiplier while manoeuvring, [1, 1000].
  /// How obs_sigma_mm is used (estimate/observation_noise.hpp); default kLearned. A fix with
  /// its own Observation::sigma_mm is fused with that sigma in every mode.
  ObsNoiseMode obs_noise_mode = ObsNoiseMode::kLearned;
};

enum class ConfigStatus : uint8_t {
  kOk = 0,
  kBadStep,
  kBadObsSigma,
  kBadAccelSigma,
  kBadGate,
  kBadReinit,
  kBadStale,
  kBadHold,
  kBadManeuver,
  kBadObsNoiseMode,
};

/// Checks every field against the ranges above (which keep every fixed-point product in range),
/// and that accel_sigma^2 * dT^4 * maneuver_q_scale <= 4000 m^2 (so the largest Q00, 1000 m^2,
/// stays well inside Q16; a violation with maneuver_q_scale 1 is kBadAccelSigma, otherwise
/// kBadManeuver).
[[nodiscard]] ConfigStatus Validate(const EstimatorConfig& config);

/// 1 s steps, observation sigma learned from the prior 2.236 m (the paper's noise: variance
/// 5 m^2 per axis; observation_noise.hpp learns any sigma in [0.1, 100] m), acceleration sigma 0.5
/// m/s^2 (a ground vehicle on a straight road), 8-sigma / 50 m gates, re-initialise after 3
/// rejections in a row, stale after 10 missed steps, hold below 1.5 m/s and release at 2.5 m/s,
/// manoeuvre detector at a mean NIS of 3 with a 50x process noise (sigma 3.5 m/s^2). Why 8 sigma
/// and the detector: a 90-degree turn at 10.5 m/s (the zigzag) puts the next fix 15 m off the
/// straight-line prediction. A 4-sigma gate (10 m) rejected it, the filter coasted on the old
/// course for two steps and then re-initialised from one-step differences (velocity sigma 3.2 m/s);
/// an 8-sigma gate with a manoeuvre boost follows the turn in a few steps and keeps 0.5 m/s^2 on
/// straight roads. Measured in closed loop (lib/refine/README.md): the zigzag's online RMSE is
/// about 70 m with a 4-sigma gate and 61 m with this configuration, and the straight lines do not
/// change. The hold thresholds sit above the parked-target speed noise of this filter (per-axis
/// velocity sigma < 1 m/s), and holding costs little there: for slow targets the optimal path is a
/// near-circular orbit, nearly insensitive to the rotation of the target frame (paper Sec. IV,
/// Fig. 6a).
[[nodiscard]] EstimatorConfig DefaultConfig();

/// How much the estimate can be trusted.
enum class EstimateQuality : uint8_t {
  kNone = 0,      ///< No observation yet: nothing is valid.
  kPositionOnly,  ///< One observation: position valid, velocity 0 and course held.
  kTracking,      ///< Position and velocity valid.
  kStale,         ///< No accepted observation for the stale time: frozen at the last
                  ///< prediction; the next valid observation re-initialises.
};

/// What one Step() or Predict() did. Values below kRejectedNotFinite changed the estimate;
/// from kRejectedNotFinite on the estimate is unchanged.
enum class EstimateStatus : uint8_t {
  kInitialised = 0,     ///< First observation (or after stale/reset): position set.
  kUpdated,             ///< Observation accepted and fused.
  kPredicted,           ///< No observation: predicted over the interval.
  kRejectedOutlier,     ///< Observation outside the gate: counted, predicted instead.
  kReinitialised,       ///< Too many consecutive rejections, or stale (also: this fix came
                        ///< later than the stale time): restarted from this fix.
  kStale,               ///< No observation and the estimate is (now) stale; not predicted.
  kRejectedNotFinite,   ///< NaN/inf input: estimate unchanged, time not advanced.
  kRejectedOutOfRange,  ///< Input beyond kMaxObservationMm: unchanged, time not advanced.
  kNotInitialised,      ///< Predict() before any observation: nothing to predict.
};

/// The status of refusing an observation that failed its check: kRejectedNotFinite for
/// ObservationStatus::kNotFinite, kRejectedOutOfRange otherwise (kOk is not a refusal).
[[nodiscard]] EstimateStatus RejectionStatus(ObservationStatus status);

/// The published estimate (world frame).
struct TargetEstimate {
  int32_t x_mm;  ///< Position, mm, rounded to nearest.
  int32_t y_mm;
  fixed::Q16 vx_m_s;  ///< Velocity, m/s.
  fixed::Q16 vy_m_s;
  fixed::Q16 speed_m_s;  ///< |v|, m/s, rounded (error <= 0.5 LSB).
  fixed::Angle course;   ///< atan2(vy, vx), or the held course (see course_held).
  bool course_held;      ///< True when the course is held (slow or no velocity yet).
  EstimateQuality quality;
  int32_t missed_steps;  ///< Calls since the last accepted observation.
  /// Time since the last accepted observation, microseconds, capped at the stale time.
  int64_t since_fix_us;
  int32_t consecutive_rejections;  ///< Gate rejections in a row.
  uint32_t rejected_total;         ///< All gate rejections since construction (saturating).
  bool maneuver;  ///< Kalman: the manoeuvre detector is on (the next prediction is boosted).
  /// Kalman: the observation sigma per axis of the last fused or gated fix (the learned
  /// noise, or the fix's own sigma), mm; the finite difference leaves 0.
  int32_t obs_sigma_mm;
};

/// The estimate's covariance per axis (x and y independent with the same covariance, so it is
/// isotropic and the same in any rotated frame): position variance, position-velocity
/// covariance and velocity variance. The Kalman filter's P; all zero from an estimator that
/// keeps none (the finite difference): a point estimate.
struct MotionCovariance {
  fixed::Q16 p00_m2;
  fixed::Q16 p01_m2_s;
  fixed::Q16 p11_m2_s2;
};

/// The stale time, microseconds: stale_after_missed * step_ms * 1000.
[[nodiscard]] int64_t StaleAfterUs(const EstimatorConfig& config);

/// One call of dt_us (>= 0) without an accepted observation, shared by both estimators:
/// missed_steps + 1 (saturating), since_fix_us + dt_us (capped at the stale time), and the
/// estimate turns stale when since_fix_us reaches the stale time.
void CountMissedTime(const EstimatorConfig& config, int64_t dt_us, TargetEstimate* estimate);

/// One gate rejection, shared by both estimators: rejected_total + 1 (saturating at
/// UINT32_MAX) and consecutive_rejections + 1.
void CountRejection(TargetEstimate* estimate);

/// The heading-hold state machine shared by both estimators.
class CourseHold {
 public:
  /// Feeds a new velocity; returns the course to publish and sets held().
  fixed::Angle Update(fixed::Q16 vx_m_s, fixed::Q16 vy_m_s, fixed::Q16 speed_m_s,
                      const EstimatorConfig& config);
  /// Forgets the course (back to 0, held).
  void Reset() { *this = CourseHold(); }
  [[nodiscard]] bool held() const { return held_; }
  [[nodiscard]] fixed::Angle course() const { return course_; }

 private:
  fixed::Angle course_;
  bool held_ = true;
};

}  // namespace mdptrack::estimate
