#include "sim/baseline_estimator.hpp"

#include <algorithm>

namespace mdptrack::sim {

BaselineKalman::BaselineKalman(double accel_psd_m2_s3, double noise_variance_m2)
    : q_(accel_psd_m2_s3), r_(std::max(noise_variance_m2, 1e-6)) {}

void BaselineKalman::Reset() { init_ = false; }

BaselineEstimate BaselineKalman::Update(double t_s, const std::optional<Vec2>& obs_m) {
  if (!init_) {
    if (!obs_m) return {};
    init_ = true;
    t_s_ = t_s;
    x_ = {obs_m->x, obs_m->y, 0.0, 0.0};
    p_ = {};
    // Unknown velocity: a generous prior (20 m/s standard deviation).
    p_[0][0] = p_[1][1] = r_;
    p_[2][2] = p_[3][3] = 400.0;
    return {true, *obs_m, {0.0, 0.0}};
  }
  const double dt = std::max(0.0, t_s - t_s_);
  t_s_ = std::max(t_s_, t_s);
  // Predict: F = [I dt*I; 0 I], Q from white acceleration of density q.
  for (int i = 0; i < 2; ++i) x_[static_cast<size_t>(i)] += dt * x_[static_cast<size_t>(i + 2)];
  std::array<std::array<double, 4>, 4> fp{};
  for (size_t i = 0; i < 4; ++i) {
    for (size_t j = 0; j < 4; ++j) fp[i][j] = p_[i][j] + (i < 2 ? dt * p_[i + 2][j] : 0.0);
  }
  for (size_t i = 0; i < 4; ++i) {
    for (size_t j = 0; j < 4; ++j) p_[i][j] = fp[i][j] + (j < 2 ? dt * fp[i][j + 2] : 0.0);
  }
  const double dt2 = dt * dt;
  for (size_t a = 0; a < 2; ++a) {
    p_[a][a] += q_ * dt2 * dt / 3.0;
    p_[a][a + 2] += q_ * dt2 / 2.0;
    p_[a + 2][a] += q_ * dt2 / 2.0;
    p_[a + 2][a + 2] += q_ * dt;
  }
  if (obs_m) {
    // H = [I 0]: S = P[0:2,0:2] + R, K = P[:,0:2] S^-1.
    const double s00 = p_[0][0] + r_, s01 = p_[0][1], s10 = p_[1][0], s11 = p_[1][1] + r_;
    const double det = s00 * s11 - s01 * s10;
    const double i00 = s11 / det, i01 = -s01 / det, i10 = -s10 / det, i11 = s00 / det;
    const double y0 = obs_m->x - x_[0], y1 = obs_m->y - x_[1];
    std::array<std::array<double, 2>, 4> k{};
    for (size_t i = 0; i < 4; ++i) {
      k[i][0] = p_[i][0] * i00 + p_[i][1] * i10;
      k[i][1] = p_[i][0] * i01 + p_[i][1] * i11;
    }
    for (size_t i = 0; i < 4; ++i) x_[i] += k[i][0] * y0 + k[i][1] * y1;
    std::array<std::array<double, 4>, 4> np{};
    for (size_t i = 0; i < 4; ++i) {
      for (size_t j = 0; j < 4; ++j) np[i][j] = p_[i][j] - k[i][0] * p_[0][j] - k[i][1] * p_[1][j];
    }
    p_ = np;
  }
  return {true, {x_[0], x_[1]}, {x_[2], x_[3]}};
}

void BaselineFiniteDifference::Reset() {
  have_ = false;
  bin_sum_m_ = {};
  bin_t_sum_s_ = 0.0;
  bin_count_ = 0;
}

BaselineEstimate BaselineFiniteDifference::Update(double t_s, const std::optional<Vec2>& obs_m,
                                                  bool closes_step) {
  if (obs_m) {
    bin_sum_m_ = bin_sum_m_ + *obs_m;
    bin_t_sum_s_ += t_s;
    ++bin_count_;
  }
  if (!closes_step) return {have_, pos_m_, vel_m_s_};
  // The step's observations as one: their mean at their mean time (the observation itself
  // at one observation per step).
  std::optional<Vec2> mean_m;
  double mean_t_s = t_s;
  if (bin_count_ > 0) {
    const double n = static_cast<double>(bin_count_);
    mean_m = bin_count_ == 1 ? bin_sum_m_ : (1.0 / n) * bin_sum_m_;
    mean_t_s = bin_count_ == 1 ? bin_t_sum_s_ : bin_t_sum_s_ / n;
  }
  bin_sum_m_ = {};
  bin_t_sum_s_ = 0.0;
  bin_count_ = 0;
  if (!have_) {
    if (!mean_m) return {};
    have_ = true;
    t_s_ = mean_t_s;
    pos_m_ = *mean_m;
    vel_m_s_ = {};
  } else {
    const double dt = mean_t_s - t_s_;
    if (mean_m) {
      if (dt > 0.0) vel_m_s_ = (1.0 / dt) * (*mean_m - pos_m_);
      pos_m_ = *mean_m;
    } else if (dt > 0.0) {
      pos_m_ = pos_m_ + dt * vel_m_s_;
    }
    t_s_ = std::max(t_s_, mean_t_s);
  }
  if (t_s > t_s_) return {true, pos_m_ + (t_s - t_s_) * vel_m_s_, vel_m_s_};
  return {true, pos_m_, vel_m_s_};
}

BaselineEstimator::BaselineEstimator(BaselineEstimatorKind kind, double noise_variance_m2)
    : kind_(kind), kf_(kAccelPsd, noise_variance_m2) {}

void BaselineEstimator::Reset() {
  kf_.Reset();
  fd_.Reset();
}

BaselineEstimate BaselineEstimator::Update(double t_s, const std::optional<Vec2>& obs_m,
                                           bool closes_step) {
  return kind_ == BaselineEstimatorKind::kKalman ? kf_.Update(t_s, obs_m)
                                                 : fd_.Update(t_s, obs_m, closes_step);
}

}  // namespace mdptrack::sim
