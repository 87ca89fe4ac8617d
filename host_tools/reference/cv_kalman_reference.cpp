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
  missed_ = 0;
  rejections_ = 0;
}

bool CvKalmanReference::Maneuvering() const {
  return config_.maneuver_nis_milli > 0 && nis_mean_ > config_.maneuver_nis_milli / 1000.0;
}

void CvKalmanReference::PredictState() {
  const double scale = Maneuvering() ? config_.maneuver_q_scale : 1.0;
  p_m_ = p_m_ + dt_s_ * v_m_s_;
  p00_ = p00_ + 2.0 * dt_s_ * p01_ + dt_s_ * dt_s_ * p11_ + scale * q00_;
  p01_ = p01_ + dt_s_ * p11_ + scale * q01_;
  p11_ += scale * q11_;
}

void CvKalmanReference::CountMissed() {
  ++missed_;
  if (missed_ >= config_.stale_after_missed) quality_ = Quality::kStale;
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
  return out;
}

TargetEstimateReference CvKalmanReference::Step(const std::optional<Vec2>& obs_m) {
  if (!obs_m) {
    if (quality_ == Quality::kTracking) PredictState();
    if (quality_ == Quality::kTracking || quality_ == Quality::kPositionOnly) CountMissed();
    return Publish();
  }
  const Vec2 z = *obs_m;
  switch (quality_) {
    case Quality::kNone:
    case Quality::kStale:
      Initialise(z);
      return Publish();
    case Quality::kPositionOnly: {
      const double elapsed_s = (missed_ + 1) * dt_s_;
      v_m_s_ = (1.0 / elapsed_s) * (z - p_m_);
      p_m_ = z;
      p00_ = r_m2_;
      p01_ = r_m2_ / elapsed_s;
      p11_ = 2.0 * r_m2_ / (elapsed_s * elapsed_s);
      nis_mean_ = 1.0;
      quality_ = Quality::kTracking;
      missed_ = 0;
      rejections_ = 0;
      return Publish();
    }
    case Quality::kTracking:
      break;
  }
  PredictState();
  const double s = p00_ + r_m2_;
  const Vec2 nu = z - p_m_;
  if (nu.x * nu.x + nu.y * nu.y > gate2_ * s) {
    ++rejections_;
    if (rejections_ >= config_.reinit_after_rejections) {
      Initialise(z);
      return Publish();
    }
    CountMissed();
    return Publish();
  }
  nis_mean_ = 0.5 * (nis_mean_ + (nu.x * nu.x + nu.y * nu.y) / (2.0 * s));
  p_m_ = p_m_ + (p00_ / s) * nu;
  v_m_s_ = v_m_s_ + (p01_ / s) * nu;
  const double p01_sq_over_s = p01_ * p01_ / s;
  p00_ = p00_ * r_m2_ / s;
  p01_ = p01_ * r_m2_ / s;
  p11_ = std::max(0.0, p11_ - p01_sq_over_s);
  missed_ = 0;
  rejections_ = 0;
  return Publish();
}

}  // namespace mdptrack::reference
