#include "mdptrack/estimate/cv_kalman.hpp"

#include "mdptrack/fixed/rounding.hpp"
#include "mdptrack/fixed/sqrt.hpp"

namespace mdptrack::estimate {
namespace {

using fixed::Q16;

// a * b / c in Q16 with one rounding (exact int64 product); c == 0 saturates.
Q16 MulDiv(Q16 a, Q16 b, Q16 c) {
  return Q16::FromRaw(fixed::SaturateToInt32(fixed::RoundDiv(int64_t{a.raw()} * b.raw(), c.raw())));
}

// Observation offset from the origin in Q16 metres; false if it does not fit.
bool Offset(int32_t z_mm, int32_t origin_mm, Q16& out) {
  const int64_t d_mm = int64_t{z_mm} - origin_mm;
  out = Q16::FromMilli(d_mm);
  return d_mm > -32000000 && d_mm < 32000000;  // inside Q16 metres with margin
}

constexpr int32_t kRecentreLimitRaw = 1024 << 16;  // 1024 m

}  // namespace

// config_ is the base's, set (to DefaultConfig() if `config` fails Validate()) before these.
CvKalmanFilter::CvKalmanFilter(const EstimatorConfig& config)
    : EstimatorBase(config),
      dt_s_(Q16::FromRatio(config_.step_ms, 1000)),
      dt2_s2_(dt_s_ * dt_s_),
      r_m2_(VarianceFromSigmaMm(config_.obs_sigma_mm)),
      gate2_(Q16::FromRatio(int64_t{config_.gate_millisigma} * config_.gate_millisigma, 1000000)),
      maneuver_nis_(Q16::FromRatio(config_.maneuver_nis_milli, 1000)),
      noise_(config_.obs_sigma_mm, config_.obs_noise_mode) {
  const Q16 a2 =
      Q16::FromRatio(int64_t{config_.accel_sigma_mm_s2} * config_.accel_sigma_mm_s2, 1000000);
  q11_m2_s2_ = a2 * dt2_s2_;
  q01_m2_s_ = Q16::FromRaw(
      fixed::SaturateToInt32(fixed::RoundShiftRight(int64_t{(q11_m2_s2_ * dt_s_).raw()}, 1)));
  q00_m2_ = Q16::FromRaw(
      fixed::SaturateToInt32(fixed::RoundShiftRight(int64_t{(q11_m2_s2_ * dt2_s2_).raw()}, 2)));
  Reset();
}

void CvKalmanFilter::Reset() {
  origin_x_mm_ = origin_y_mm_ = 0;
  px_m_ = py_m_ = vx_m_s_ = vy_m_s_ = Q16();
  p00_ = p01_ = p11_ = Q16();
  nis_mean_ = Q16::FromInt(1);
  noise_.Reset();
  r_m2_ = noise_.r_m2();
  ResetEstimate();
}

void CvKalmanFilter::Initialise(const Observation& obs) {
  origin_x_mm_ = obs.x_mm;
  origin_y_mm_ = obs.y_mm;
  px_m_ = py_m_ = vx_m_s_ = vy_m_s_ = Q16();
  p00_ = r_m2_;
  p01_ = p11_ = Q16();
  nis_mean_ = Q16::FromInt(1);
  hold_.Reset();
  estimate_.quality = EstimateQuality::kPositionOnly;
  estimate_.missed_steps = 0;
  estimate_.consecutive_rejections = 0;
  Publish();
}

void CvKalmanFilter::TwoPointInitialise(const Observation& obs) {
  const int64_t elapsed_ms = int64_t{estimate_.missed_steps + 1} * config_.step_ms;
  Q16 zx, zy;
  if (!Offset(obs.x_mm, origin_x_mm_, zx) || !Offset(obs.y_mm, origin_y_mm_, zy)) {
    Initialise(obs);  // jumped beyond 32 km: start again from here
    return;
  }
  // mm / ms = m / s, one rounding.
  vx_m_s_ = Q16::FromRatio(int64_t{obs.x_mm} - origin_x_mm_, elapsed_ms);
  vy_m_s_ = Q16::FromRatio(int64_t{obs.y_mm} - origin_y_mm_, elapsed_ms);
  px_m_ = zx;
  py_m_ = zy;
  const Q16 t_s = Q16::FromRatio(elapsed_ms, 1000);
  p00_ = r_m2_;
  p01_ = r_m2_ / t_s;
  p11_ = (r_m2_.MulInt(2) / t_s) / t_s;
  nis_mean_ = Q16::FromInt(1);
  estimate_.quality = EstimateQuality::kTracking;
  estimate_.missed_steps = 0;
  estimate_.consecutive_rejections = 0;
  Recentre();
  Publish();
}

void CvKalmanFilter::PredictState() {
  px_m_ += vx_m_s_ * dt_s_;
  py_m_ += vy_m_s_ * dt_s_;
  // Q, or maneuver_q_scale * Q while the detector is on (exact: Validate bounds the product).
  const int32_t scale = Maneuvering() ? config_.maneuver_q_scale : 1;
  const Q16 q00 = q00_m2_.MulInt(scale);
  const Q16 q01 = q01_m2_s_.MulInt(scale);
  const Q16 q11 = q11_m2_s2_.MulInt(scale);
  // F P F' + Q, summed exactly in Q32.32 and rounded once.
  fixed::Acc32 a00;
  a00.Add(p00_).AddProduct(dt_s_, p01_).AddProduct(dt_s_, p01_).AddProduct(dt2_s2_, p11_);
  a00.Add(q00);
  fixed::Acc32 a01;
  a01.Add(p01_).AddProduct(dt_s_, p11_).Add(q01);
  p00_ = a00.ToQ<16>();
  p01_ = a01.ToQ<16>();
  p11_ += q11;
  Recentre();
}

void CvKalmanFilter::Recentre() {
  // Moves whole metres from the Q16 offset into the integer-mm origin: exact.
  auto move = [](Q16& p, int32_t& origin_mm) {
    if (p.raw() > kRecentreLimitRaw || p.raw() < -kRecentreLimitRaw) {
      const int32_t metres = p.raw() >> 16;  // floor
      origin_mm = fixed::SaturateToInt32(int64_t{origin_mm} + int64_t{metres} * 1000);
      p = Q16::FromRaw(p.raw() - metres * 65536);
    }
  };
  move(px_m_, origin_x_mm_);
  move(py_m_, origin_y_mm_);
}

void CvKalmanFilter::Publish() {
  estimate_.x_mm = fixed::SaturateToInt32(int64_t{origin_x_mm_} + px_m_.ToMilli());
  estimate_.y_mm = fixed::SaturateToInt32(int64_t{origin_y_mm_} + py_m_.ToMilli());
  estimate_.vx_m_s = vx_m_s_;
  estimate_.vy_m_s = vy_m_s_;
  estimate_.speed_m_s = fixed::HypotQ(vx_m_s_, vy_m_s_);
  PublishCourse(vx_m_s_, vy_m_s_);
  estimate_.maneuver = Maneuvering();
  estimate_.obs_sigma_mm = SigmaMmFromVariance(r_m2_);
}

bool CvKalmanFilter::Maneuvering() const {
  return maneuver_nis_.raw() > 0 && nis_mean_ > maneuver_nis_;
}

EstimateStatus CvKalmanFilter::Step(const Observation& obs) {
  if (Check(obs) != ObservationStatus::kOk) return EstimateStatus::kRejectedOutOfRange;
  // R of this fix. A fix with its own sigma is not a sample of the unknown sensor's noise.
  if (obs.sigma_mm > 0) {
    noise_.Break();
    r_m2_ = VarianceFromSigmaMm(obs.sigma_mm);
  } else {
    noise_.Observe(obs);
    r_m2_ = noise_.r_m2();
  }
  switch (estimate_.quality) {
    case EstimateQuality::kNone:
      Initialise(obs);
      return EstimateStatus::kInitialised;
    case EstimateQuality::kStale:
      Initialise(obs);
      return EstimateStatus::kReinitialised;
    case EstimateQuality::kPositionOnly:
      TwoPointInitialise(obs);
      return EstimateStatus::kUpdated;
    case EstimateQuality::kTracking:
      break;
  }
  PredictState();
  Q16 zx, zy;
  const bool fits = Offset(obs.x_mm, origin_x_mm_, zx) && Offset(obs.y_mm, origin_y_mm_, zy);
  const Q16 s = p00_ + r_m2_;
  const Q16 nx = zx - px_m_;
  const Q16 ny = zy - py_m_;
  // Gate: nu' nu <= g^2 S, compared exactly in Q32 (uint64: each square < 2^62).
  const uint64_t nu2 = fixed::Magnitude(nx.raw()) * fixed::Magnitude(nx.raw()) +
                       fixed::Magnitude(ny.raw()) * fixed::Magnitude(ny.raw());
  const uint64_t limit = static_cast<uint64_t>(int64_t{s.raw()} * gate2_.raw());
  if (!fits || nu2 > limit) return RejectOutlier(obs);
  // Per-axis NIS |nu|^2 / (2 S): Q32 over 2 * Q16 is Q16; an accepted fix has nu2 <= g^2 S,
  // so the quotient is at most g^2 / 2 <= 200 (gate <= 20 sigma).
  const int64_t nis_raw = fixed::RoundDiv(static_cast<int64_t>(nu2), int64_t{s.raw()} * 2);
  nis_mean_ = Q16::FromRaw(fixed::SaturateToInt32((int64_t{nis_mean_.raw()} + nis_raw + 1) >> 1));
  px_m_ += MulDiv(p00_, nx, s);
  py_m_ += MulDiv(p00_, ny, s);
  vx_m_s_ += MulDiv(p01_, nx, s);
  vy_m_s_ += MulDiv(p01_, ny, s);
  const Q16 p01_sq_over_s = MulDiv(p01_, p01_, s);
  p00_ = MulDiv(p00_, r_m2_, s);
  p01_ = MulDiv(p01_, r_m2_, s);
  p11_ -= p01_sq_over_s;
  if (p11_.raw() < 0) p11_ = Q16();  // rounding must not make P indefinite
  estimate_.missed_steps = 0;
  estimate_.consecutive_rejections = 0;
  Recentre();
  Publish();
  return EstimateStatus::kUpdated;
}

EstimateStatus CvKalmanFilter::Predict() {
  noise_.Break();
  switch (estimate_.quality) {
    case EstimateQuality::kNone:
      return EstimateStatus::kNotInitialised;
    case EstimateQuality::kStale:
      return EstimateStatus::kStale;
    case EstimateQuality::kPositionOnly:
      break;
    case EstimateQuality::kTracking:
      PredictState();
      break;
  }
  return CountPrediction();
}

}  // namespace mdptrack::estimate
