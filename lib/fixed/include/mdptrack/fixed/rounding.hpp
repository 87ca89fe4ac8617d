#pragma once
/// Integer rounding and saturation primitives that every fixed-point operation in mdptrack is
/// built from. One rounding rule everywhere: round to nearest, ties away from zero (so results
/// are symmetric under negation: Round(-x) == -Round(x)). Saturation clamps to the target
/// type's range; nothing here wraps or has undefined behaviour for any input.

#include <cstdint>
#include <limits>
#include <type_traits>

namespace mdptrack::fixed {

inline constexpr int32_t kInt32Max = std::numeric_limits<int32_t>::max();
inline constexpr int32_t kInt32Min = std::numeric_limits<int32_t>::min();
inline constexpr int64_t kInt64Max = std::numeric_limits<int64_t>::max();
inline constexpr int64_t kInt64Min = std::numeric_limits<int64_t>::min();

/// Clamps a 64-bit value to the int32 range.
[[nodiscard]] constexpr int32_t SaturateToInt32(int64_t value) {
  if (value > kInt32Max) return kInt32Max;
  if (value < kInt32Min) return kInt32Min;
  return static_cast<int32_t>(value);
}

/// |value| as uint64; exact for every int64 including INT64_MIN.
[[nodiscard]] constexpr uint64_t Magnitude(int64_t value) {
  return value < 0 ? 0U - static_cast<uint64_t>(value) : static_cast<uint64_t>(value);
}

/// Applies a sign to a magnitude, saturating to [INT64_MIN + 1, INT64_MAX].
[[nodiscard]] constexpr int64_t ApplySign(uint64_t magnitude, bool negative) {
  const uint64_t limit = static_cast<uint64_t>(kInt64Max);
  const int64_t m = magnitude > limit ? kInt64Max : static_cast<int64_t>(magnitude);
  return negative ? -m : m;
}

/// value / 2^shift for |value| < 2^62, rounded to nearest, ties away from zero: the result of
/// RoundShiftRight without its overflow guard, for inner loops whose sums are bounded (the
/// refinement's). shift in [1, 62].
/// Scaling and overflow: floor((value + bias) / 2^shift) with bias = 2^(shift-1), one less for
/// a negative value (so a tie rounds away from zero); value + bias cannot overflow for
/// |value| < 2^62. Outside that range the result is undefined: use RoundShiftRight.
[[nodiscard]] constexpr int64_t RoundShiftRightBelow62(int64_t value, int shift) {
  const auto negative = static_cast<int64_t>(static_cast<uint64_t>(value) >> 63);  // 0 or 1
  return (value + ((int64_t{1} << (shift - 1)) - negative)) >> shift;
}

/// value / 2^shift, rounded to nearest, ties away from zero. shift in [0, 62]; a shift
/// outside that range is clamped into it.
/// Scaling and overflow: exact for every int64 input; |result| <= 2^(63 - shift). As
/// RoundShiftRightBelow62, except within 2^(shift-1) of INT64_MAX, where the same value comes
/// from floor((value - 2^(shift-1)) / 2^shift) + 1 without the overflow.
[[nodiscard]] constexpr int64_t RoundShiftRight(int64_t value, int shift) {
  if (shift <= 0) return value;
  if (shift > 62) shift = 62;
  const int64_t half = int64_t{1} << (shift - 1);
  if (value > kInt64Max - half) return ((value - half) >> shift) + 1;
  const auto negative = static_cast<int64_t>(static_cast<uint64_t>(value) >> 63);  // 0 or 1
  return (value + (half - negative)) >> shift;
}

/// numerator / denominator rounded to nearest, ties away from zero. A zero denominator
/// saturates: +INT64_MAX for numerator > 0, -INT64_MAX for numerator < 0, 0 for 0 / 0.
[[nodiscard]] constexpr int64_t RoundDiv(int64_t numerator, int64_t denominator) {
  const bool negative = (numerator < 0) != (denominator < 0);
  if (denominator == 0) {
    if (numerator == 0) return 0;
    return numerator > 0 ? kInt64Max : -kInt64Max;
  }
  const uint64_t n = Magnitude(numerator);
  const uint64_t d = Magnitude(denominator);
  uint64_t q = n / d;
  const uint64_t r = n % d;
  // r >= d - r  <=>  remainder at least half of the divisor (ties away from zero).
  if (r >= d - r) ++q;
  return ApplySign(q, negative);
}

/// numerator / denominator rounded to nearest, ties away from zero (RoundDiv's rule) in int32
/// arithmetic, for a hot loop on a 32-bit MCU (one hardware division, no 64-bit helper), for a
/// denominator >= 1 (undefined otherwise: no test, for loops whose divisor is checked once;
/// RoundDivInt32 is the checked form). Exact for every int32 numerator.
[[nodiscard]] constexpr int32_t RoundDivPositiveInt32(int32_t numerator, int32_t denominator) {
  // The magnitude rounded half up, in uint32: |numerator| <= 2^31 and denominator / 2 < 2^30.
  const auto d = static_cast<uint32_t>(denominator);
  const uint32_t mag =
      numerator < 0 ? 0U - static_cast<uint32_t>(numerator) : static_cast<uint32_t>(numerator);
  const uint32_t q = (mag + d / 2U) / d;
  return numerator < 0 ? static_cast<int32_t>(0U - q) : static_cast<int32_t>(q);
}

/// RoundDivPositiveInt32 for any denominator: a denominator <= 0 is invalid and gives 0.
[[nodiscard]] constexpr int32_t RoundDivInt32(int32_t numerator, int32_t denominator) {
  return denominator <= 0 ? 0 : RoundDivPositiveInt32(numerator, denominator);
}

/// value clamped into [lo, hi] (lo <= hi), for any integer type (the type of value; the bounds
/// convert to it). The one clamp of lib/.
template <typename T>
[[nodiscard]] constexpr T Clamp(T value, std::type_identity_t<T> lo, std::type_identity_t<T> hi) {
  return value < lo ? lo : (value > hi ? hi : value);
}

/// a + b saturated to the int64 range.
[[nodiscard]] constexpr int64_t SaturatingAdd64(int64_t a, int64_t b) {
  int64_t out = 0;
  if (__builtin_add_overflow(a, b, &out)) return a < 0 ? kInt64Min : kInt64Max;
  return out;
}

/// a * b saturated to the int64 range.
[[nodiscard]] constexpr int64_t SaturatingMul64(int64_t a, int64_t b) {
  int64_t out = 0;
  if (__builtin_mul_overflow(a, b, &out)) return ((a < 0) != (b < 0)) ? kInt64Min : kInt64Max;
  return out;
}

static_assert(RoundShiftRight(3, 1) == 2 && RoundShiftRight(-3, 1) == -2);  // ties away
static_assert(RoundShiftRightBelow62(-3, 1) == -2 && RoundShiftRightBelow62(-5, 2) == -1);
static_assert(RoundShiftRight(-5, 2) == -1 && RoundShiftRight(-7, 2) == -2);
static_assert(RoundShiftRight(-1, 1) == -1 && RoundShiftRight(1, 1) == 1);
static_assert(RoundShiftRight(kInt64Max, 1) == (int64_t{1} << 62));
static_assert(RoundShiftRight(kInt64Max - 1, 1) == (int64_t{1} << 62) - 1);
static_assert(RoundShiftRight(kInt64Min, 1) == -(int64_t{1} << 62));
static_assert(RoundShiftRight(kInt64Min, 62) == -2 && RoundShiftRight(kInt64Max, 62) == 2);
static_assert(RoundDiv(5, 2) == 3 && RoundDiv(-5, 2) == -3 && RoundDiv(4, 3) == 1);
static_assert(RoundDivInt32(5, 2) == 3 && RoundDivInt32(-5, 2) == -3 && RoundDivInt32(-4, 3) == -1);
static_assert(RoundDivInt32(kInt32Min, 1) == kInt32Min && RoundDivInt32(kInt32Max, 2) == (1 << 30));
static_assert(Clamp(5, 0, 3) == 3 && Clamp(-1, 0, 3) == 0 && Clamp<int64_t>(2, 0, 3) == 2);

namespace detail {

/// The full 128-bit product of two uint64 as {hi, lo} words (portable: no __int128 on Arm).
struct U128 {
  uint64_t hi;
  uint64_t lo;
};
constexpr U128 MulFull(uint64_t a, uint64_t b) {
  const uint64_t a_lo = a & 0xffffffffU, a_hi = a >> 32;
  const uint64_t b_lo = b & 0xffffffffU, b_hi = b >> 32;
  const uint64_t p0 = a_lo * b_lo, p1 = a_lo * b_hi, p2 = a_hi * b_lo, p3 = a_hi * b_hi;
  const uint64_t mid = (p0 >> 32) + (p1 & 0xffffffffU) + (p2 & 0xffffffffU);
  return {p3 + (p1 >> 32) + (p2 >> 32) + (mid >> 32), (p0 & 0xffffffffU) | (mid << 32)};
}
}  // namespace detail

}  // namespace mdptrack::fixed
