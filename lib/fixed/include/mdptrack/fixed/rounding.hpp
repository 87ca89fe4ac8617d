#pragma once
/// Integer rounding and saturation primitives that every fixed-point operation in mdptrack is
/// built from. One rounding rule everywhere: round to nearest, ties away from zero (so results
/// are symmetric under negation: Round(-x) == -Round(x)). Saturation clamps to the target
/// type's range; nothing here wraps or has undefined behaviour for any input.

#include <cstdint>
#include <limits>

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

/// value / 2^shift, rounded to nearest, ties away from zero. shift in [0, 62]; a shift
/// outside that range is clamped into it. Exact for every int64 input (no overflow).
[[nodiscard]] constexpr int64_t RoundShiftRight(int64_t value, int shift) {
  if (shift <= 0) return value;
  if (shift > 62) shift = 62;
  const uint64_t half = uint64_t{1} << (shift - 1);
  const uint64_t mag = (Magnitude(value) + half) >> shift;
  return ApplySign(mag, value < 0);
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
