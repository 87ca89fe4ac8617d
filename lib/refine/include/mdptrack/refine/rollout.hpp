#pragma once
/// Online refinement by Monte Carlo rollouts of the lookup policy: one policy-improvement
/// step over the coarse lookup policy, evaluated at the *continuous* state (exact position,
/// exact relative heading, estimated continuous target speed) in the paper's model with its
/// heading noise p: the Tracker's default engine (lib/refine/README.md, "The rollouts").
///
/// Per decision, for every first action a: `samples` rollouts of `steps` steps each, all
/// actions on the same noise sequences (common random numbers, a 32-bit LCG from `seed`),
/// each step: fly the intended heading for one step (the target moving +x at the continuous
/// speed extrapolated by the estimated acceleration, see RolloutInput::accel_q16), collect
/// r = C_max - |q| discounted by gamma^t, draw the heading noise
/// (p: none, (1-p)/2: +1, (1-p)/2: -1 index), then take the lookup action at the nearest
/// coarse vertex, heading index and the table speed nearest that step's speed. The first action
/// with the largest summed return wins (ties: the lookup action, then 0, +1, -1, +2, -2, ...).
/// The start's grid state (nearest vertex, heading index, table speed, in-grid flag) is the
/// frame stage's (frame::ToGridState), passed in, not quantised again here.
///
/// Units and formats: positions in micrometres (int32; the rollout clamps them to
/// +-kMaxRolloutPositionUm), displacements per heading precomputed once per decision from the exact
/// heading sine table rotated by the sub-index heading offset (Q30), distances in 8 um units
/// (floor square root), discounts gamma^t in Q30, returns int64 in 8 um * 2^-16 units.
/// No heap, no float; the work is bounded: (2A+1) * samples * steps rollout steps, each with a
/// lookup answered by the decision's memo of the lookup (lookup_memo.hpp) or by the lookup.

#include <array>
#include <cstdint>

#include "mdptrack/fixed/angle.hpp"
#include "mdptrack/frame/target_frame.hpp"
#include "mdptrack/model/model_params.hpp"
#include "mdptrack/refine/coarse_lookup.hpp"

namespace mdptrack::refine {

inline constexpr int32_t kMaxRolloutSamples = 64;
inline constexpr int32_t kMaxRolloutSteps = 64;
/// Rollout positions are clamped to +-1500 m from the target (far outside Table I's grid, so
/// the lookup there is the edge vertex's either way); squares stay below 2^62 in 8 um units.
inline constexpr int32_t kMaxRolloutPositionUm = 1'500'000'000;
/// Accelerations beyond +-10 m/s^2 (1 g; no ground vehicle) are clamped.
inline constexpr int32_t kMaxRolloutAccelQ16 = 10 << 16;
/// The start-state spread: position sigmas above 50 m and velocity sigmas above 10 m/s (from
/// the estimate's covariance, RolloutInput) are clamped; so a start moves at most 3.47 sigma =
/// 174 m and a rollout's velocity offset at most 35 m/s.
inline constexpr int32_t kMaxStartPositionSigmaQ16 = 50 << 16;
inline constexpr int32_t kMaxStartVelocitySigmaQ16 = 10 << 16;
/// The longest model step the rollouts' 32-bit steps are sized for, ms: model::Validate's
/// longest (10 s).
inline constexpr int32_t kMaxRolloutStepMs = 10'000;

/// Why the rollouts did not run. On anything but kOk the result's action is the lookup action
/// (the defined fallback), or 0 if even the lookup was impossible.
enum class RolloutStatus : uint8_t {
  kOk = 0,
  kNotInitialised,  ///< Decide() before a successful Init().
  kBadModel,        ///< ModelParams invalid or outside what the fixed-point ranges allow.
  kBadConfig,       ///< RolloutConfig out of range.
  kNoLookup,        ///< CoarseLookup without a function: action 0.
  kOutsideGrid,     ///< Start outside the coarse grid: lookup action at the clamped vertex.
};

/// Run-time settings; DefaultRolloutConfig() gives the documented defaults.
struct RolloutConfig {
  int32_t samples = 16;    ///< Rollouts per first action, 1..kMaxRolloutSamples.
  int32_t steps = 40;      ///< Steps per rollout, 1..kMaxRolloutSteps.
  uint32_t seed = 12345U;  ///< LCG seed, the same every decision (deterministic).
  /// Speeds above this (m/s Q16) are clamped (flagged); DefaultRolloutConfig: 2 u.
  int32_t max_speed_q16 = 0;
  /// The rollouts extrapolate the speed by the input acceleration for this many steps, then
  /// hold it, 0..kMaxRolloutSteps (0: constant speed, the paper's model).
  int32_t accel_horizon_steps = 20;
  /// How much of the estimate's covariance the start states are drawn from, Q16, 0..1 << 16:
  /// 0 starts every rollout at the point estimate; 1 << 16 draws them from the posterior.
  int32_t posterior_scale_q16 = 1 << 15;
  /// The blend by covariance size, m Q16, 0..kMaxStartPositionSigmaQ16: at a position sigma
  /// sqrt(P00) at or below it every rollout starts at the point estimate; above it the
  /// weight w = (sigma - min) / min (Q16, rounded, at most 1) multiplies posterior_scale, so
  /// the full scale applies from twice it on. 0: w = 1 always.
  int32_t posterior_min_sigma_q16 = 2 << 16;
};

/// 16 samples of 40 steps (1 - gamma^40 = 87% of the discounted horizon for gamma 0.95),
/// speed clamp 2 u, acceleration extrapolated for 20 steps, start states drawn from half the
/// posterior's sigmas once the position sigma is above 2 m (full from 4 m; the Kalman filter's
/// steady sigma is 1.6 m at the paper's noise, variance 5 m^2, and 5.2 m at 100 m^2). Chosen
/// with host_tools/study/refine_study and `mdptrack sim`.
[[nodiscard]] RolloutConfig DefaultRolloutConfig(const model::ModelParams& params);

/// sqrt(3) in Q16 (113511.68 rounded): the scale of the start-state draws, part of the
/// algorithm (the double twin uses the same value).
inline constexpr int64_t kStartNormalScaleQ16 = 113512;

/// The seed of the start-state stream (a second LCG, restarted at every first action so that
/// sample s of each action starts from the same draw). Per sample it draws, for x then y,
/// z1 and z2, each the sum of four 16-bit uniforms (the LCG state's top 16 bits) minus 131070,
/// times kStartNormalScaleQ16 / 2^32: a bounded (|z| <= 3.46) unit-variance normal. The
/// target's error on that axis is position sp z1 and velocity l10 z1 + l11 z2, with
/// sp = sqrt(P00), l10 = P01 / sp, l11 = sqrt(P11 - l10^2) (the Cholesky factor, clamped,
/// times posterior_scale and the blend weight); the rollout starts at the UAV's position minus the
/// position error and every step moves the UAV by minus the velocity error times the step as well.
[[nodiscard]] uint32_t RolloutStartSeed(uint32_t seed);

/// One decision's input: the continuous target-frame state.
struct RolloutInput {
  int32_t x_q16 = 0;      ///< UAV x in the target frame (target at origin, moving +x), m.
  int32_t y_q16 = 0;      ///< UAV y, m.
  fixed::Angle theta{};   ///< UAV heading relative to the target course (exact).
  int32_t speed_q16 = 0;  ///< Estimated continuous target speed, m/s (clamped).
  /// Estimated along-track acceleration, m/s^2 Q16, clamped to +-kMaxRolloutAccelQ16 (flagged).
  /// Step t (0-based) of a rollout moves the target at v(t) = clamp(v + a * min(t + 1, T), 0,
  /// max_speed) with T = accel_horizon_steps, and looks up the table speed nearest v(t).
  int32_t accel_q16 = 0;
  /// The start's grid state, frame::ToGridState of the same target-frame state: the start
  /// lookup's vertex (ix, iy), heading index and table speed, and in_grid (false: kOutsideGrid).
  /// The value-initialised default is outside the grid.
  frame::GridState grid{};
  /// The target estimate's covariance per axis (estimate::MotionCovariance, isotropic, so the
  /// same in the target frame): position variance m^2, position-velocity covariance m^2/s,
  /// velocity variance m^2/s^2, all Q16. Sample s of every first action starts from the same
  /// draw of the target's position and velocity error (see RolloutRefiner::Decide); all zero
  /// (the default) is the point estimate. Negative variances count as 0; the sigmas are
  /// clamped to kMaxStartPositionSigmaQ16 and kMaxStartVelocitySigmaQ16.
  int32_t pos_var_q16 = 0;
  int32_t pos_vel_cov_q16 = 0;
  int32_t vel_var_q16 = 0;
};

/// The input for a target-frame state given directly (benchmarks, tests, generators, studies:
/// no frame stage upstream): the grid state is frame::ToGridState of
/// frame::TargetFrameFromMetres(x, y, theta, speed), as the Tracker's frame stage would give.
[[nodiscard]] RolloutInput RolloutInputFromTargetFrame(int32_t x_q16, int32_t y_q16,
                                                       fixed::Angle theta, int32_t speed_q16,
                                                       int32_t accel_q16,
                                                       const model::ModelParams& params);

/// One decision's output. status is kOk, kNotInitialised, kNoLookup or kOutsideGrid (start
/// outside the coarse grid: the lookup action at the clamped vertex, no rollouts).
struct RolloutResult {
  int32_t action = 0;         ///< Chosen heading change, in [-(A-1)/2, (A-1)/2].
  int32_t lookup_action = 0;  ///< The coarse lookup action at the start state.
  RolloutStatus status = RolloutStatus::kNotInitialised;
  uint8_t flags = kFlagNone;
  int32_t speed_index =
      0;  ///< The grid state's table speed (the start and constant-speed lookups).
  int32_t start_heading = 0;  ///< The grid state's heading index, [0, heading_count).
  /// Return per first action summed over the samples, index a + (A-1)/2, in units of
  /// 8 um * 2^-16 (kRolloutReturnUnitsPerMetre per metre); valid when status == kOk.
  std::array<int64_t, kMaxActionsRefine> return_sum{};
};

/// Units of RolloutResult::return_sum per metre of summed discounted reward.
inline constexpr int64_t kRolloutReturnUnitsPerMetre = int64_t{125'000} * 65536;

/// The rollout engine: model and config, no per-decision state kept between calls.
class RolloutRefiner {
 public:
  /// kBadModel if model::Validate fails or the headings do not divide 256; kBadConfig for a
  /// config outside the documented ranges.
  [[nodiscard]] RolloutStatus Init(const model::ModelParams& params, const RolloutConfig& config);

  /// One decision; always a defined action (see RolloutResult). At most
  /// 1 + (2A+1) * samples * steps lookups (fewer: repeated argument sets come from the memo).
  [[nodiscard]] RolloutResult Decide(const RolloutInput& input, const CoarseLookup& lookup) const;

  /// The config in use after a successful Init() (max_speed_q16 0 replaced by its default).
  [[nodiscard]] const RolloutConfig& config() const { return config_; }

 private:
  bool initialised_ = false;
  model::ModelParams params_{};
  RolloutConfig config_{};
  int32_t u_step_um_ = 0;        ///< UAV travel per step, micrometres.
  int32_t cell_um_ = 0;          ///< Coarse cell, micrometres.
  int64_t c_max_8um_ = 0;        ///< C_max in 8 um units.
  uint32_t keep_threshold_ = 0;  ///< p * 2^24: a 24-bit draw below it keeps the heading.
  uint32_t plus_threshold_ = 0;  ///< p + (1-p)/2, * 2^24: below it (and >= keep) +1, else -1.
  std::array<int32_t, kMaxRolloutSteps> discount_q30_{};  ///< gamma^t, t = 0..steps-1.
};

}  // namespace mdptrack::refine
