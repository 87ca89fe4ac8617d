#pragma once
/// Integer square roots and hypot. All exact (floor) or correctly rounded, for every input.

#include <cstdint>

#include "mdptrack/fixed/q.hpp"
#include "mdptrack/fixed/rounding.hpp"

namespace mdptrack::fixed {

/// floor(sqrt(n)), exact for every uint64 (digit-by-digit method, 32 iterations).
[[nodiscard]] constexpr uint32_t IsqrtFloor(uint64_t n) {
  uint64_t result = 0;
  uint64_t bit = uint64_t{1} << 62;
  for (int i = 0; i < 32; ++i) {
    if (n >= result + bit) {
      n -= result + bit;
      result = (result >> 1) + bit;
    } else {
      result >>= 1;
    }
    bit >>= 2;
  }
  return static_cast<uint32_t>(result);
}

/// round(sqrt(n)) to nearest, exact for every uint64 (there are no ties for integer n);
/// the result can be 2^32, hence uint64.
[[nodiscard]] constexpr uint64_t IsqrtRounded(uint64_t n) {
  const uint64_t r = IsqrtFloor(n);
  // sqrt(n) >= r + 1/2  <=>  n >= r^2 + r + 1/4  <=>  n - r^2 > r (integers).
  return (n - r * r > r) ? r + 1 : r;
}

/// round(sqrt(x^2 + y^2)) for any int32 pair in the same unit: exact integer arithmetic, no
/// overflow (x^2 + y^2 <= 2^63), |error| <= 0.5 unit; the result is below 3.04e9.
[[nodiscard]] constexpr uint32_t Hypot(int32_t x, int32_t y) {
  const uint64_t xx = Magnitude(x) * Magnitude(x);
  const uint64_t yy = Magnitude(y) * Magnitude(y);
  return static_cast<uint32_t>(IsqrtRounded(xx + yy));
}

/// sqrt(x^2 + y^2) in the same Q format, |error| <= 0.5 LSB, saturated to Max().
template <int F>
[[nodiscard]] constexpr Q<F> HypotQ(Q<F> x, Q<F> y) {
  return Q<F>::FromRaw(SaturateToInt32(Hypot(x.raw(), y.raw())));
}

/// sqrt(x) in the same Q format (F even or odd), rounded to nearest, |error| <= 0.5 LSB.
/// x <= 0 gives 0 (defined result for negative input).
template <int F>
[[nodiscard]] constexpr Q<F> SqrtQ(Q<F> x) {
  if (x.raw() <= 0) return Q<F>();
  // sqrt(raw * 2^-F) * 2^F = sqrt(raw * 2^F).
  return Q<F>::FromRaw(
      SaturateToInt32(static_cast<int64_t>(IsqrtRounded(static_cast<uint64_t>(x.raw()) << F))));
}

static_assert(IsqrtFloor(0) == 0 && IsqrtFloor(1) == 1 && IsqrtFloor(3) == 1 && IsqrtFloor(4) == 2);
static_assert(IsqrtFloor(~uint64_t{0}) == 0xFFFFFFFFU);
static_assert(IsqrtRounded(~uint64_t{0}) == (uint64_t{1} << 32));
static_assert(IsqrtRounded(2) == 1 && IsqrtRounded(3) == 2 && IsqrtRounded(6) == 2);
static_assert(Hypot(3, 4) == 5 && Hypot(kInt32Min, kInt32Min) == 3037000500U);
static_assert(SqrtQ(Q16::FromInt(2)).raw() == 92682);  // sqrt(2) * 2^16 = 92681.9
static_assert(HypotQ(Q16::Max(), Q16::Max()) == Q16::Max());

}  // namespace mdptrack::fixed
