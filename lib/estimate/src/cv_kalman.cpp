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
      a2_m2_s4_(
          Q16::FromRatio(int64_t{config_.accel_sigma_mm_s2} * config_.accel_sigma_mm_s2, 1000000)),
      step_(TransitionFor(StepUs())),
      r_m2_(VarianceFromSigmaMm(config_.obs_sigma_mm)),
      gate2_(Q16::FromRatio(int64_t{config_.gate_millisigma} * config_.gate_millisigma, 1000000)),
      maneuver_nis_(Q16::FromRatio(config_.maneuver_nis_milli, 1000)),
      noise_(config_.obs_sigma_mm, config_.obs_noise_mode) {
  Reset();
}

void CvKalmanFilter::BreakNoiseChain() {
  noise_.Break();
  noise_chain_fixes_ = 0;
}

CvKalmanFilter::Transition CvKalmanFilter::TransitionFor(int64_t dt_us) const {
  Transition t{};
  // us -> s in Q16: the same rational as step_ms / 1000 at dt = step, so the same rounding.
  t.dt_s = Q16::FromRatio(dt_us, 1000000);
  t.dt2_s2 = t.dt_s * t.dt_s;
  t.q11_m2_s2 = a2_m2_s4_ * t.dt2_s2;
  t.q01_m2_s = Q16::FromRaw(
      fixed::SaturateToInt32(fixed::RoundShiftRight(int64_t{(t.q11_m2_s2 * t.dt_s).raw()}, 1)));
  t.q00_m2 = Q16::FromRaw(
      fixed::SaturateToInt32(fixed::RoundShiftRight(int64_t{(t.q11_m2_s2 * t.dt2_s2).raw()}, 2)));
  return t;
}

void CvKalmanFilter::Reset() {
  origin_x_mm_ = origin_y_mm_ = 0;
  px_m_ = py_m_ = vx_m_s_ = vy_m_s_ = Q16();
  p00_ = p01_ = p11_ = Q16();
  nis_mean_ = Q16::FromInt(1);
  noise_.Reset();
  noise_chain_fixes_ = 0;
  noise_dt_us_ = 0;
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
  estimate_.since_fix_us = 0;
  estimate_.consecutive_rejections = 0;
  Publish();
}

void CvKalmanFilter::TwoPointInitialise(const Observation& obs, int64_t dt_us) {
  // The caller checked LaterThanStale: elapsed <= the stale time (<= 600 s), > 0 unless two
  // fixes share a time (then the velocity saturates, and P with it: the next fix corrects).
  const int64_t elapsed_us = estimate_.since_fix_us + dt_us;
  Q16 zx, zy;
  if (!Offset(obs.x_mm, origin_x_mm_, zx) || !Offset(obs.y_mm, origin_y_mm_, zy)) {
    Initialise(obs);  // jumped beyond 32 km: start again from here
    return;
  }
  // mm * 1000 / us = m / s, one rounding (the rational of mm / ms: the same bits at 1 step).
  vx_m_s_ = Q16::FromRatio((int64_t{obs.x_mm} - origin_x_mm_) * 1000, elapsed_us);
  vy_m_s_ = Q16::FromRatio((int64_t{obs.y_mm} - origin_y_mm_) * 1000, elapsed_us);
  px_m_ = zx;
  py_m_ = zy;
  const Q16 t_s = Q16::FromRatio(elapsed_us, 1000000);
  p00_ = r_m2_;
  p01_ = r_m2_ / t_s;
  p11_ = (r_m2_.MulInt(2) / t_s) / t_s;
  nis_mean_ = Q16::FromInt(1);
  estimate_.quality = EstimateQuality::kTracking;
  estimate_.missed_steps = 0;
  estimate_.since_fix_us = 0;
  estimate_.consecutive_rejections = 0;
  Recentre();
  Publish();
}

void CvKalmanFilter::PredictFor(int64_t dt_us) {
  const int64_t step_us = StepUs();
  int64_t left_us = dt_us;
  // Callers predict at most up to the stale time, stale_after_missed steps: that many whole
  // steps at most (each a check), then the rest.
  for (int32_t i = 0; i < config_.stale_after_missed; ++i) {
    if (left_us >= step_us) {
      PredictState(step_);
      left_us -= step_us;
    }
  }
  if (left_us > 0) PredictState(TransitionFor(left_us));
}

void CvKalmanFilter::PredictState(const Transition& t) {
  px_m_ += vx_m_s_ * t.dt_s;
  py_m_ += vy_m_s_ * t.dt_s;
  // Q, or maneuver_q_scale * Q while the detector is on (exact: Validate bounds the product).
  const int32_t scale = Maneuvering() ? config_.maneuver_q_scale : 1;
  const Q16 q00 = t.q00_m2.MulInt(scale);
  const Q16 q01 = t.q01_m2_s.MulInt(scale);
  const Q16 q11 = t.q11_m2_s2.MulInt(scale);
  // F P F' + Q, summed exactly in Q32.32 and rounded once.
  fixed::Acc32 a00;
  a00.Add(p00_).AddProduct(t.dt_s, p01_).AddProduct(t.dt_s, p01_).AddProduct(t.dt2_s2, p11_);
  a00.Add(q00);
  fixed::Acc32 a01;
  a01.Add(p01_).AddProduct(t.dt_s, p11_).Add(q01);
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

EstimateStatus CvKalmanFilter::Step(const Observation& obs, int64_t dt_us) {
  if (Check(obs) != ObservationStatus::kOk) return EstimateStatus::kRejectedOutOfRange;
  if (dt_us < 0) dt_us = 0;
  // R of this fix. A fix with its own sigma is not a sample of the unknown sensor's noise.
  if (obs.sigma_mm > 0) {
    BreakNoiseChain();
    r_m2_ = VarianceFromSigmaMm(obs.sigma_mm);
  } else {
    // The learner's probe needs equally spaced fixes: a change of spacing within the chain
    // starts it again (a 1 Hz caller never changes it).
    if (noise_chain_fixes_ >= 2 && dt_us != noise_dt_us_) BreakNoiseChain();
    if (noise_chain_fixes_ >= 1) noise_dt_us_ = dt_us;
    noise_.Observe(obs);
    if (noise_chain_fixes_ < 2) ++noise_chain_fixes_;
    r_m2_ = noise_.r_m2();
  }
  if (estimate_.quality == EstimateQuality::kNone) {
    Initialise(obs);
    return EstimateStatus::kInitialised;
  }
  // A stale estimate, or one (position only or tracking) that this fix comes too late for.
  if (estimate_.quality == EstimateQuality::kStale || LaterThanStale(dt_us)) {
    Initialise(obs);
    return EstimateStatus::kReinitialised;
  }
  if (estimate_.quality == EstimateQuality::kPositionOnly) {
    TwoPointInitialise(obs, dt_us);
    return EstimateStatus::kUpdated;
  }
  // Tracking.
  PredictFor(dt_us);
  Q16 zx, zy;
  const bool fits = Offset(obs.x_mm, origin_x_mm_, zx) && Offset(obs.y_mm, origin_y_mm_, zy);
  const Q16 s = p00_ + r_m2_;
  const Q16 nx = zx - px_m_;
  const Q16 ny = zy - py_m_;
  // Gate: nu' nu <= g^2 S, compared exactly in Q32 (uint64: each square < 2^62).
  const uint64_t nu2 = fixed::Magnitude(nx.raw()) * fixed::Magnitude(nx.raw()) +
                       fixed::Magnitude(ny.raw()) * fixed::Magnitude(ny.raw());
  const uint64_t limit = static_cast<uint64_t>(int64_t{s.raw()} * gate2_.raw());
  if (!fits || nu2 > limit) return RejectOutlier(obs, dt_us);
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
  estimate_.since_fix_us = 0;
  estimate_.consecutive_rejections = 0;
  Recentre();
  Publish();
  return EstimateStatus::kUpdated;
}

EstimateStatus CvKalmanFilter::Predict(int64_t dt_us) {
  if (dt_us < 0) dt_us = 0;
  BreakNoiseChain();
  if (estimate_.quality == EstimateQuality::kNone) return EstimateStatus::kNotInitialised;
  if (estimate_.quality == EstimateQuality::kStale) return EstimateStatus::kStale;
  // A position-only estimate has no velocity to predict with; its time counts all the same.
  if (estimate_.quality == EstimateQuality::kTracking) PredictFor(PredictableUs(dt_us));
  return CountPrediction(dt_us);
}

}  // namespace mdptrack::estimate
