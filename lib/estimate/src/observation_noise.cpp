#include "mdptrack/estimate/observation_noise.hpp"

#include "mdptrack/fixed/rounding.hpp"
#include "mdptrack/fixed/sqrt.hpp"

namespace mdptrack::estimate {
namespace {

using fixed::Q16;

constexpr Q16 kMinR = VarianceFromSigmaMm(ObservationNoise::kMinSigmaMm);
constexpr Q16 kMaxR = VarianceFromSigmaMm(ObservationNoise::kMaxSigmaMm);

// 40 e6 ln 2, rounded: the vote compares (d_x^2 + d_y^2) [mm^2] * 2^16 with R [Q16 m^2] times
// this (X > R ln 2 with X = sum / 40 and 1 m^2 = 1e6 mm^2); relative error 8e-9.
constexpr int64_t kMedianScale = 27725887;
// Keeps the left side of the vote below 2^62: a probe sum above 2^46 mm^2 (8.4 km per axis)
// votes up or is an outlier at any R (R ceiling: 1e4 m^2 * 40 * 24 << 2^46 mm^2).
constexpr uint64_t kSumCapMm2 = uint64_t{1} << 46;

// |d| of one axis's third difference, exact in int64, clamped to 2^31 - 1 mm.
uint64_t ThirdDifferenceMagnitude(int32_t z0, int32_t z1, int32_t z2, int32_t z3) {
  const int64_t d = int64_t{z0} - 3 * int64_t{z1} + 3 * int64_t{z2} - int64_t{z3};
  const uint64_t m = fixed::Magnitude(d);
  return m > uint64_t{fixed::kInt32Max} ? uint64_t{fixed::kInt32Max} : m;
}

}  // namespace

ObservationNoise::ObservationNoise(int32_t sigma_mm, ObsNoiseMode mode)
    : prior_m2_(VarianceFromSigmaMm(sigma_mm)), mode_(mode) {
  Reset();
}

void ObservationNoise::Reset() {
  r_m2_ = prior_m2_;
  shift_ = mode_ == ObsNoiseMode::kLearned ? kFastestShift : kSlowestShift;
  balance_ = votes_ = outlier_run_ = fixes_ = 0;
}

int32_t SigmaMmFromVariance(Q16 r_m2) {
  const int64_t r_mm2 = fixed::RoundShiftRight(int64_t{r_m2.raw()} * 1000000, 16);
  return static_cast<int32_t>(fixed::IsqrtRounded(static_cast<uint64_t>(r_mm2 < 0 ? 0 : r_mm2)));
}

void ObservationNoise::Observe(const Observation& obs) {
  if (fixes_ == 3 && mode_ != ObsNoiseMode::kFixed) {
    const uint64_t dx = ThirdDifferenceMagnitude(obs.x_mm, x_mm_[0], x_mm_[1], x_mm_[2]);
    const uint64_t dy = ThirdDifferenceMagnitude(obs.y_mm, y_mm_[0], y_mm_[1], y_mm_[2]);
    uint64_t sum_mm2 = dx * dx + dy * dy;  // each square < 2^62: no overflow
    if (sum_mm2 > kSumCapMm2) sum_mm2 = kSumCapMm2;
    const uint64_t lhs = sum_mm2 << 16;
    const uint64_t median = static_cast<uint64_t>(int64_t{r_m2_.raw()} * kMedianScale);
    if (lhs > median * kOutlierMedians) {
      if (outlier_run_ < kOutlierRun) ++outlier_run_;
    } else {
      outlier_run_ = 0;
    }
    if (outlier_run_ == 0 || outlier_run_ >= kOutlierRun) Vote(lhs > median);
  }
  // Shift the chain: x_mm_[0] is the newest.
  x_mm_[2] = x_mm_[1];
  x_mm_[1] = x_mm_[0];
  x_mm_[0] = obs.x_mm;
  y_mm_[2] = y_mm_[1];
  y_mm_[1] = y_mm_[0];
  y_mm_[0] = obs.y_mm;
  if (fixes_ < 3) ++fixes_;
}

void ObservationNoise::Vote(bool up) {
  const int64_t r = r_m2_.raw();
  // Up: R (1 + 2^-k); down: R / (1 + 2^-k) = R 2^k / (2^k + 1); each rounded once.
  const int64_t next = up ? r + fixed::RoundShiftRight(r, shift_)
                          : fixed::RoundDiv(r << shift_, (int64_t{1} << shift_) + 1);
  r_m2_ = Q16::FromRaw(static_cast<int32_t>(fixed::Clamp<int64_t>(next, kMinR.raw(), kMaxR.raw())));
  balance_ += up ? 1 : -1;
  if (++votes_ == kBlockVotes) {
    const int32_t lean = balance_ < 0 ? -balance_ : balance_;
    if (lean >= kFastBalance && shift_ > kFastestShift) --shift_;
    if (lean <= kSlowBalance && shift_ < kSlowestShift) ++shift_;
    balance_ = votes_ = 0;
  }
}

}  // namespace mdptrack::estimate
