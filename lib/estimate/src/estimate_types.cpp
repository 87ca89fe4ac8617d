#include "mdptrack/estimate/estimate_types.hpp"

#include <algorithm>

#include "mdptrack/fixed/rounding.hpp"
#include "mdptrack/fixed/trig.hpp"

namespace mdptrack::estimate {
namespace {
constexpr bool InRange(int32_t v, int32_t lo, int32_t hi) { return v >= lo && v <= hi; }
}  // namespace

ConfigStatus Validate(const EstimatorConfig& c) {
  if (!InRange(c.step_ms, 10, 10000)) return ConfigStatus::kBadStep;
  if (!InRange(c.obs_sigma_mm, 100, 100000)) return ConfigStatus::kBadObsSigma;
  if (!InRange(c.accel_sigma_mm_s2, 1, 20000)) return ConfigStatus::kBadAccelSigma;
  // The process noise Q00 = a^2 dT^4 / 4 must stay well inside Q16 m^2 (saturating ops).
  const fixed::Q16 dt_s = fixed::Q16::FromRatio(c.step_ms, 1000);
  const fixed::Q16 dt2_s2 = dt_s * dt_s;
  const fixed::Q16 a2 =
      fixed::Q16::FromRatio(int64_t{c.accel_sigma_mm_s2} * c.accel_sigma_mm_s2, 1000000);
  const fixed::Q16 q_scale_1 = a2 * dt2_s2 * dt2_s2;
  if (q_scale_1 > fixed::Q16::FromInt(4000)) return ConfigStatus::kBadAccelSigma;
  if (!InRange(c.gate_millisigma, 1000, 20000) || !InRange(c.gate_distance_mm, 1, 100000000)) {
    return ConfigStatus::kBadGate;
  }
  if (!InRange(c.reinit_after_rejections, 1, 1000)) return ConfigStatus::kBadReinit;
  if (!InRange(c.stale_after_missed, 1, kMaxStaleAfterMissed)) return ConfigStatus::kBadStale;
  if (!InRange(c.hold_below_speed_mm_s, 0, 100000) ||
      !InRange(c.release_above_speed_mm_s, c.hold_below_speed_mm_s, 100000)) {
    return ConfigStatus::kBadHold;
  }
  if (!InRange(c.maneuver_nis_milli, 0, 1000000) || !InRange(c.maneuver_q_scale, 1, 1000)) {
    return ConfigStatus::kBadManeuver;
  }
  // Exact: q_scale_1 <= 4000 m^2 in Q16 times at most 1000 fits int64.
  if (int64_t{q_scale_1.raw()} * c.maneuver_q_scale > (int64_t{4000} << 16)) {
    return ConfigStatus::kBadManeuver;
  }
  if (static_cast<uint8_t>(c.obs_noise_mode) > static_cast<uint8_t>(ObsNoiseMode::kFixed)) {
    return ConfigStatus::kBadObsNoiseMode;
  }
  return ConfigStatus::kOk;
}

EstimatorConfig DefaultConfig() {
  EstimatorConfig c{};
  c.step_ms = 1000;
  c.obs_sigma_mm = 2236;
  c.accel_sigma_mm_s2 = 500;
  c.gate_millisigma = 8000;
  c.gate_distance_mm = 50000;
  c.reinit_after_rejections = 3;
  c.stale_after_missed = 10;
  c.hold_below_speed_mm_s = 1500;
  c.release_above_speed_mm_s = 2500;
  c.maneuver_nis_milli = 3000;
  c.maneuver_q_scale = 50;
  c.obs_noise_mode = ObsNoiseMode::kLearned;
  return c;
}

EstimateStatus RejectionStatus(ObservationStatus status) {
  return status == ObservationStatus::kNotFinite ? EstimateStatus::kRejectedNotFinite
                                                 : EstimateStatus::kRejectedOutOfRange;
}

int64_t StaleAfterUs(const EstimatorConfig& config) {
  return int64_t{config.stale_after_missed} * config.step_ms * 1000;
}

void CountMissedTime(const EstimatorConfig& config, int64_t dt_us, TargetEstimate* estimate) {
  if (estimate->missed_steps < fixed::kInt32Max) ++estimate->missed_steps;
  const int64_t stale_us = StaleAfterUs(config);
  // Both terms are at most the stale time (callers pass dt_us >= 0): no overflow.
  estimate->since_fix_us = std::min(estimate->since_fix_us + std::min(dt_us, stale_us), stale_us);
  if (estimate->since_fix_us >= stale_us) estimate->quality = EstimateQuality::kStale;
}

void CountRejection(TargetEstimate* estimate) {
  if (estimate->rejected_total < UINT32_MAX) ++estimate->rejected_total;
  ++estimate->consecutive_rejections;
}

fixed::Angle CourseHold::Update(fixed::Q16 vx_m_s, fixed::Q16 vy_m_s, fixed::Q16 speed_m_s,
                                const EstimatorConfig& config) {
  const int64_t speed_mm_s = speed_m_s.ToMilli();
  if (held_) {
    if (speed_mm_s >= config.release_above_speed_mm_s && speed_mm_s > 0) held_ = false;
  } else if (speed_mm_s < config.hold_below_speed_mm_s) {
    held_ = true;
  }
  if (!held_) course_ = fixed::Atan2(vy_m_s.raw(), vx_m_s.raw());
  return course_;
}

}  // namespace mdptrack::estimate
