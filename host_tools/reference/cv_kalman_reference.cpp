#include "reference/cv_kalman_reference.hpp"

#include <algorithm>
#include <cmath>

namespace mdptrack::reference {

CvKalmanReference::CvKalmanReference(const estimate::EstimatorConfig& config) : config_(config) {
  dt_s_ = config.step_ms / 1000.0;
  const double sigma_m = config.obs_sigma_mm / 1000.0;
  const double accel_m_s2 = config.accel_sigma_mm_s2 / 1000.0;
  r_m2_ = sigma_m * sigma_m;
  q11_ = accel_m_s2 * accel_m_s2 * dt_s_ * dt_s_;
  q01_ = q11_ * dt_s_ / 2.0;
  q00_ = q11_ * dt_s_ * dt_s_ / 4.0;
  const double gate = config.gate_millisigma / 1000.0;
  gate2_ = gate * gate;
  stale_s_ = config.stale_after_missed * dt_s_;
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
  return out;
}

TargetEstimateReference CvKalmanReference::Step(const std::optional<Vec2>& obs_m, double dt_s) {
  dt_s = std::max(dt_s, 0.0);
  accepted_ = false;
  if (!obs_m) {
    if (quality_ == Quality::kTracking) PredictFor(std::min(dt_s, stale_s_ - since_fix_s_));
    if (quality_ == Quality::kTracking || quality_ == Quality::kPositionOnly) CountMissed(dt_s);
    return Publish();
  }
  const Vec2 z = *obs_m;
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
