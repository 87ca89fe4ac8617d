#pragma once
/// The observation-noise estimate of the Kalman filter: the sensor's per-axis variance R,
/// learned online from the fixes themselves, in fixed point.
///
/// Probe: the third difference of four fixes at consecutive steps,
///   d = z_k - 3 z_{k-1} + 3 z_{k-2} - z_{k-3},
/// cancels any constant-acceleration motion exactly, so on a target that is parked, moving
/// straight, speeding up or turning gently it is pure noise with variance 20 R per axis (a
/// turn at speed v and rate w leaves v w^2 dT^3, 0.4 m for 10 m/s on a 50 m radius). The
/// sample X = (d_x^2 + d_y^2) / 40 is then exponential with mean R: its median is R ln 2.
///
/// Estimator: a sign-only tracker of that median in the log domain. Each sample votes up
/// (X > R ln 2) or down, and R moves by the factor (1 + 2^-k) up or 1 / (1 + 2^-k) down
/// (exactly symmetric in log, so the fixed point is the median, i.e. R itself). A sample's
/// size never enters beyond its vote, so an outlier moves R by one step at most (each fix
/// is in four probes). The rate adapts per block of kBlockVotes votes: a block of
/// kFastBalance or more votes one way speeds up (k - 1, down to kFastestShift), a balanced
/// block (|ups - downs| <= kSlowBalance) slows down (k + 1, up to kSlowestShift). Far from
/// the truth the blocks are one-sided and R moves by up to x1.5 per step; at the truth the
/// steps shrink to 2^-7 and the estimate's spread is about 5% in sigma.
/// A probe above kOutlierMedians medians is an outlier and does not vote, unless
/// kOutlierRun such probes come in a row (then R is far too small, and they vote up).
/// R stays within [kMinSigmaMm, kMaxSigmaMm]^2.
///
/// Prior: ObsNoiseMode::kLearned starts at the configured sigma at the fastest rate (the
/// configured sigma is a guess; 2.236 m by default); kStated starts there at the slowest
/// rate (the sensor's data sheet; a wrong stated sigma is still left within about 60 steps);
/// kFixed never adapts (R = sigma^2, the filter of a sensor whose noise is exactly known).
///
/// Formats: R in Q16 m^2; the probe in exact int64 mm (|d| clamped to 2^31 - 1 mm before
/// squaring, far above any voting range); the vote compares X with R ln 2 exactly in
/// integers. Bounded work: a constant number of integer operations per fix.

#include <cstdint>

#include "mdptrack/estimate/observation.hpp"
#include "mdptrack/fixed/q.hpp"

namespace mdptrack::estimate {

/// How the Kalman filter sets its observation noise (EstimatorConfig::obs_noise_mode).
enum class ObsNoiseMode : uint8_t {
  kLearned = 0,  ///< Unknown sensor: obs_sigma_mm is a weak prior, learned at the fastest rate.
  kStated = 1,   ///< The sensor's stated sigma: learned from the slowest rate.
  kFixed = 2,    ///< R = obs_sigma_mm^2 always.
};

/// sigma^2 in Q16 m^2 for sigma in mm (one rounding), sigma clamped to [100, 100000] mm.
[[nodiscard]] constexpr fixed::Q16 VarianceFromSigmaMm(int32_t sigma_mm) {
  const int64_t s = sigma_mm < 100 ? 100 : (sigma_mm > 100000 ? 100000 : sigma_mm);
  return fixed::Q16::FromRatio(s * s, 1000000);
}

/// sqrt(r_m2) in mm, rounded to nearest (r_m2 >= 0).
[[nodiscard]] int32_t SigmaMmFromVariance(fixed::Q16 r_m2);

class ObservationNoise {
 public:
  static constexpr int32_t kMinSigmaMm = 100;     ///< R floor: (0.1 m)^2 (VarianceFromSigmaMm).
  static constexpr int32_t kMaxSigmaMm = 100000;  ///< R ceiling: (100 m)^2.
  static constexpr int32_t kFastestShift = 1;     ///< Largest step: x1.5 in R.
  static constexpr int32_t kSlowestShift = 7;     ///< Smallest step: x(1 + 1/128) in R.
  static constexpr int32_t kBlockVotes = 8;
  static constexpr int32_t kFastBalance = 6;      ///< |ups - downs| >= 6 of 8: speed up.
  static constexpr int32_t kSlowBalance = 2;      ///< |ups - downs| <= 2 of 8: slow down.
  static constexpr int32_t kOutlierMedians = 24;  ///< P(X > 24 medians) = 2^-24 for noise.
  static constexpr int32_t kOutlierRun = 5;       ///< An isolated outlier spoils 4 probes in a row.

  /// sigma_mm in [kMinSigmaMm, kMaxSigmaMm] (clamped), the prior (see the file comment).
  ObservationNoise(int32_t sigma_mm, ObsNoiseMode mode);

  /// Feeds the fix of this step (the probe chain holds the fixes fed since the last Break()).
  void Observe(const Observation& obs);
  /// A step without a fix for this estimate (dropout, or a fix with its own sigma): the
  /// probe chain restarts; R is kept.
  void Break() { fixes_ = 0; }
  /// Back to the prior (a new target).
  void Reset();

  /// The current per-axis variance, Q16 m^2.
  [[nodiscard]] fixed::Q16 r_m2() const { return r_m2_; }
  /// sqrt(R) in mm, rounded to nearest.
  [[nodiscard]] int32_t sigma_mm() const { return SigmaMmFromVariance(r_m2_); }
  /// The current step exponent k (R moves by 2^-k per vote).
  [[nodiscard]] int32_t shift() const { return shift_; }

 private:
  void Vote(bool up);

  fixed::Q16 prior_m2_;
  ObsNoiseMode mode_;
  fixed::Q16 r_m2_;
  int32_t shift_ = kFastestShift;
  int32_t balance_ = 0;
  int32_t votes_ = 0;
  int32_t outlier_run_ = 0;
  int32_t fixes_ = 0;  ///< Consecutive fixes held in x_mm_/y_mm_ (0..3).
  int32_t x_mm_[3] = {};
  int32_t y_mm_[3] = {};
};

}  // namespace mdptrack::estimate
