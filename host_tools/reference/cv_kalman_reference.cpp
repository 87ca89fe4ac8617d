#include "reference/cv_kalman_reference.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <numbers>

namespace mdptrack::reference {
namespace {

using Noise = estimate::ObservationNoise;

double VarianceM2(int32_t sigma_mm) {
  const double s_m = std::clamp(sigma_mm, Noise::kMinSigmaMm, Noise::kMaxSigmaMm) / 1000.0;
  return s_m * s_m;
}

}  // namespace

ObservationNoiseReference::ObservationNoiseReference(int32_t sigma_mm, estimate::ObsNoiseMode mode)
    : prior_m2_(VarianceM2(sigma_mm)), mode_(mode) {
  Reset();
}

void ObservationNoiseReference::Reset() {
  r_m2_ = prior_m2_;
  shift_ = mode_ == estimate::ObsNoiseMode::kLearned ? Noise::kFastestShift : Noise::kSlowestShift;
  balance_ = votes_ = outlier_run_ = fixes_ = 0;
}

void ObservationNoiseReference::Observe(const Vec2& z_m) {
  if (fixes_ == 3 && mode_ != estimate::ObsNoiseMode::kFixed) {
    const Vec2 d = z_m - 3.0 * z_m_[0] + 3.0 * z_m_[1] - z_m_[2];
    const double x_m2 = (d.x * d.x + d.y * d.y) / 40.0;  // exponential with mean R
    const double median_m2 = r_m2_ * std::numbers::ln2;
    if (x_m2 > Noise::kOutlierMedians * median_m2) {
      outlier_run_ = std::min(outlier_run_ + 1, Noise::kOutlierRun);
    } else {
      outlier_run_ = 0;
    }
    if (outlier_run_ == 0 || outlier_run_ >= Noise::kOutlierRun) {
      const bool up = x_m2 > median_m2;
      const double step = std::ldexp(1.0, -shift_);
      r_m2_ = up ? r_m2_ * (1.0 + step) : r_m2_ / (1.0 + step);
      r_m2_ = std::clamp(r_m2_, VarianceM2(Noise::kMinSigmaMm), VarianceM2(Noise::kMaxSigmaMm));
      balance_ += up ? 1 : -1;
      if (++votes_ == Noise::kBlockVotes) {
        const int lean = std::abs(balance_);
        if (lean >= Noise::kFastBalance) shift_ = std::max(shift_ - 1, Noise::kFastestShift);
        if (lean <= Noise::kSlowBalance) shift_ = std::min(shift_ + 1, Noise::kSlowestShift);
        balance_ = votes_ = 0;
      }
    }
  }
  z_m_[2] = z_m_[1];
  z_m_[1] = z_m_[0];
  z_m_[0] = z_m;
  fixes_ = std::min(fixes_ + 1, 3);
}

CvKalmanReference::CvKalmanReference(const estimate::EstimatorConfig& config)
    : config_(config), noise_(config.obs_sigma_mm, config.obs_noise_mode) {
  dt_s_ = config.step_ms / 1000.0;
  const double accel_m_s2 = config.accel_sigma_mm_s2 / 1000.0;
  r_m2_ = noise_.r_m2();
  q11_ = accel_m_s2 * accel_m_s2 * dt_s_ * dt_s_;
  q01_ = q11_ * dt_s_ / 2.0;
  q00_ = q11_ * dt_s_ * dt_s_ / 4.0;
  const double gate = config.gate_millisigma / 1000.0;
  gate2_ = gate * gate;
  stale_s_ = config.stale_after_missed * dt_s_;
}

void CvKalmanReference::BreakNoiseChain() {
  noise_.Break();
  noise_chain_fixes_ = 0;
}

void CvKalmanReference::Initialise(const Vec2& z) {
  p_m_ = z;
  v_m_s_ = {};
  p00_ = r_m2_;
  p01_ = p11_ = 0.0;
  nis_mean_ = 1.0;
  held_ = true;
  course_rad_ = 0.0;
  quality_ = Quality::kPositionOnly;
  since_fix_s_ = 0.0;
  rejections_ = 0;
}

bool CvKalmanReference::Maneuvering() const {
  return config_.maneuver_nis_milli > 0 && nis_mean_ > config_.maneuver_nis_milli / 1000.0;
}

void CvKalmanReference::PredictState(double dt_s) {
  const double scale = Maneuvering() ? config_.maneuver_q_scale : 1.0;
  // Q of this interval: Q of the step scaled by (dt / dT)^2, ^3 and ^4.
  const double r = dt_s / dt_s_;
  p_m_ = p_m_ + dt_s * v_m_s_;
  p00_ = p00_ + 2.0 * dt_s * p01_ + dt_s * dt_s * p11_ + scale * q00_ * r * r * r * r;
  p01_ = p01_ + dt_s * p11_ + scale * q01_ * r * r * r;
  p11_ += scale * q11_ * r * r;
}

void CvKalmanReference::PredictFor(double dt_s) {
  // Whole steps, then the rest (lib/estimate's split; 1e-9 s absorbs the double's rounding).
  double left_s = dt_s;
  while (left_s >= dt_s_ - 1e-9) {
    PredictState(dt_s_);
    left_s -= dt_s_;
  }
  if (left_s > 1e-9) PredictState(left_s);
}

void CvKalmanReference::CountMissed(double dt_s) {
  since_fix_s_ = std::min(since_fix_s_ + dt_s, stale_s_);
  if (since_fix_s_ >= stale_s_ - 1e-9) quality_ = Quality::kStale;
}

TargetEstimateReference CvKalmanReference::Publish() {
  TargetEstimateReference out;
  out.valid = quality_ != Quality::kNone;
  out.position_m = p_m_;
  out.velocity_m_s = v_m_s_;
  out.speed_m_s = std::hypot(v_m_s_.x, v_m_s_.y);
  if (quality_ == Quality::kTracking) {
    const double speed_mm_s = out.speed_m_s * 1000.0;
    if (held_) {
      if (speed_mm_s >= config_.release_above_speed_mm_s && speed_mm_s > 0.0) held_ = false;
    } else if (speed_mm_s < config_.hold_below_speed_mm_s) {
      held_ = true;
    }
    if (!held_) course_rad_ = std::atan2(v_m_s_.y, v_m_s_.x);
  }
  out.course_rad = course_rad_;
  out.course_held = held_;
  out.fix_accepted = accepted_;
  out.position_only = quality_ == Quality::kPositionOnly;
  if (out.valid) {
    out.pos_var_m2 = p00_;
    out.pos_vel_cov_m2_s = p01_;
    out.vel_var_m2_s2 = p11_;
  }
  return out;
}

TargetEstimateReference CvKalmanReference::Step(const std::optional<Vec2>& obs_m, double dt_s,
                                                double sigma_m) {
  dt_s = std::max(dt_s, 0.0);
  accepted_ = false;
  if (!obs_m) {
    BreakNoiseChain();
    if (quality_ == Quality::kTracking) PredictFor(std::min(dt_s, stale_s_ - since_fix_s_));
    if (quality_ == Quality::kTracking || quality_ == Quality::kPositionOnly) CountMissed(dt_s);
    return Publish();
  }
  const Vec2 z = *obs_m;
  if (sigma_m > 0.0) {
    BreakNoiseChain();
    r_m2_ = VarianceM2(static_cast<int32_t>(std::lround(sigma_m * 1000.0)));
  } else {
    // Equally spaced fixes only, as lib/estimate: a change of spacing starts the chain again.
    if (noise_chain_fixes_ >= 2 && std::llround(dt_s * 1e6) != std::llround(noise_dt_s_ * 1e6)) {
      BreakNoiseChain();
    }
    if (noise_chain_fixes_ >= 1) noise_dt_s_ = dt_s;
    noise_.Observe(z);
    if (noise_chain_fixes_ < 2) ++noise_chain_fixes_;
    r_m2_ = noise_.r_m2();
  }
  accepted_ = true;  // Unless the gate refuses it below.
  const bool later_than_stale = since_fix_s_ + dt_s > stale_s_ + 1e-9;
  switch (quality_) {
    case Quality::kNone:
    case Quality::kStale:
      Initialise(z);
      return Publish();
    case Quality::kPositionOnly: {
      if (later_than_stale) {
        Initialise(z);
        return Publish();
      }
      const double elapsed_s = since_fix_s_ + dt_s;
      v_m_s_ = (1.0 / elapsed_s) * (z - p_m_);
      p_m_ = z;
      p00_ = r_m2_;
      p01_ = r_m2_ / elapsed_s;
      p11_ = 2.0 * r_m2_ / (elapsed_s * elapsed_s);
      nis_mean_ = 1.0;
      quality_ = Quality::kTracking;
      since_fix_s_ = 0.0;
      rejections_ = 0;
      return Publish();
    }
    case Quality::kTracking:
      break;
  }
  if (later_than_stale) {
    Initialise(z);
    return Publish();
  }
  PredictFor(dt_s);
  const double s = p00_ + r_m2_;
  const Vec2 nu = z - p_m_;
  if (nu.x * nu.x + nu.y * nu.y > gate2_ * s) {
    ++rejections_;
    if (rejections_ >= config_.reinit_after_rejections) {
      Initialise(z);
      return Publish();
    }
    accepted_ = false;
    CountMissed(dt_s);
    return Publish();
  }
  nis_mean_ = 0.5 * (nis_mean_ + (nu.x * nu.x + nu.y * nu.y) / (2.0 * s));
  p_m_ = p_m_ + (p00_ / s) * nu;
  v_m_s_ = v_m_s_ + (p01_ / s) * nu;
  const double p01_sq_over_s = p01_ * p01_ / s;
  p00_ = p00_ * r_m2_ / s;
  p01_ = p01_ * r_m2_ / s;
  p11_ = std::max(0.0, p11_ - p01_sq_over_s);
  since_fix_s_ = 0.0;
  rejections_ = 0;
  return Publish();
}

}  // namespace mdptrack::reference
