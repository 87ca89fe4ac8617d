#include "mdptrack/estimate/observation.hpp"

#include <bit>

#include "mdptrack/fixed/rounding.hpp"

namespace mdptrack::estimate {
namespace {

// Converts sign * significand * 2^exponent metres to mm; significand < 2^53.
MmResult ScaledToMm(bool negative, uint64_t significand, int exponent) {
  // significand * 1000 < 2^63, exact.
  const uint64_t n = significand * 1000U;
  // A non-negative exponent comes only with a normal number, whose significand is >= 2^23: the
  // value is then >= 2^23 m, beyond the range.
  static_assert(int64_t{kMaxObservationMm} < (int64_t{1} << 23) * 1000);
  if (exponent >= 0) return {ObservationStatus::kOutOfRange, 0};
  uint64_t mm = 0;
  const int shift = -exponent;
  if (shift > 62) {
    mm = 0;  // below 2^-62 * 2^63 / 2 mm: rounds to 0 (n < 2^63)
    if (shift == 63 && n >= (uint64_t{1} << 62)) mm = 1;
  } else {
    mm = (n + (uint64_t{1} << (shift - 1))) >> shift;  // n + half < 2^64
  }
  if (mm > static_cast<uint64_t>(kMaxObservationMm)) return {ObservationStatus::kOutOfRange, 0};
  const auto value = static_cast<int32_t>(mm);
  return {ObservationStatus::kOk, negative ? -value : value};
}

}  // namespace

MmResult MmFromMetres(float value_m) {
  const auto bits = std::bit_cast<uint32_t>(value_m);
  const bool negative = (bits >> 31) != 0;
  const uint32_t biased = (bits >> 23) & 0xFFU;
  const uint32_t fraction = bits & 0x7FFFFFU;
  if (biased == 0xFFU) return {ObservationStatus::kNotFinite, 0};
  if (biased == 0) return ScaledToMm(negative, fraction, -149);  // subnormal or zero
  return ScaledToMm(negative, fraction | 0x800000U, static_cast<int>(biased) - 150);
}

MmResult MmFromMetres(double value_m) {
  const auto bits = std::bit_cast<uint64_t>(value_m);
  const bool negative = (bits >> 63) != 0;
  const auto biased = static_cast<uint32_t>((bits >> 52) & 0x7FFU);
  const uint64_t fraction = bits & ((uint64_t{1} << 52) - 1);
  if (biased == 0x7FFU) return {ObservationStatus::kNotFinite, 0};
  if (biased == 0) return ScaledToMm(negative, fraction, -1074);
  return ScaledToMm(negative, fraction | (uint64_t{1} << 52), static_cast<int>(biased) - 1075);
}

ObservationStatus Check(const Observation& obs) {
  const bool ok = obs.x_mm >= -kMaxObservationMm && obs.x_mm <= kMaxObservationMm &&
                  obs.y_mm >= -kMaxObservationMm && obs.y_mm <= kMaxObservationMm &&
                  obs.sigma_mm >= 0 && obs.sigma_mm <= kMaxObservationSigmaMm;
  return ok ? ObservationStatus::kOk : ObservationStatus::kOutOfRange;
}

namespace {
ObservationResult Combine(MmResult x, MmResult y) {
  if (x.status != ObservationStatus::kOk) return {x.status, {0, 0}};
  if (y.status != ObservationStatus::kOk) return {y.status, {0, 0}};
  return {ObservationStatus::kOk, {x.mm, y.mm}};
}
}  // namespace

ObservationResult ObservationFromMetres(float x_m, float y_m) {
  return Combine(MmFromMetres(x_m), MmFromMetres(y_m));
}
ObservationResult ObservationFromMetres(double x_m, double y_m) {
  return Combine(MmFromMetres(x_m), MmFromMetres(y_m));
}

}  // namespace mdptrack::estimate
