#pragma once
/// Integer square roots and hypot. All exact (floor) or correctly rounded, for every input
/// in their stated range. IsqrtFloor / IsqrtRounded are the digit-by-digit reference (32 fixed
/// iterations); IsqrtRoundedQ17 and IsqrtFloorBelow62 give the same results for a smaller
/// range in a sixth to a tenth of the Cortex-M4 instructions (Newton iterations plus an exact
/// correction), for the refinement's inner loops.

#include <array>
#include <bit>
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

namespace detail {

/// 1/sqrt(x) in Q30 at the midpoints of 48 buckets of x = (k + 16.5) / 64 in [0.25, 1)
/// (generated: round(2^30 / sqrt((k + 16.5) / 64)), k = 0..47): the Newton start of the fast
/// square roots below.
inline constexpr std::array<uint32_t, 48> kInvSqrtQ30 = {
    2114695713U, 2053387115U, 1997119227U, 1945237133U, 1897199172U, 1852552937U, 1810917218U,
    1771968208U, 1735428857U, 1701060526U, 1668656406U, 1638036256U, 1609042172U, 1581535151U,
    1555392273U, 1530504391U, 1506774204U, 1484114654U, 1462447584U, 1441702596U, 1421816090U,
    1402730445U, 1384393311U, 1366757007U, 1349778000U, 1333416450U, 1317635818U, 1302402522U,
    1287685637U, 1273456629U, 1259689126U, 1246358707U, 1233442724U, 1220920139U, 1208771378U,
    1196978204U, 1185523604U, 1174391680U, 1163567563U, 1153037323U, 1142787899U, 1132807028U,
    1123083182U, 1113605518U, 1104363818U, 1095348453U, 1086550331U, 1077960865U,
};

/// sqrt(m / 2^32) in Q30 for m in [2^30, 2^32): three multiply-only Newton steps for 1/sqrt
/// from kInvSqrtQ30 (relative error 1% -> 1e-4 -> 2e-8 -> the Q30 rounding), then m / sqrt(m).
/// Every product stays below 2^64. Error a few LSB of Q30; the callers correct it exactly.
[[nodiscard]] constexpr uint64_t SqrtNormalisedQ30(uint32_t m) {
  uint64_t y = kInvSqrtQ30[(m >> 26) - 16U];
  for (int32_t i = 0; i < 3; ++i) {
    const uint64_t y2 = (y * y) >> 30;
    const uint64_t t = (uint64_t{m} * y2) >> 32;
    y = (y * ((uint64_t{3} << 30) - t)) >> 31;
  }
  return (uint64_t{m} * y) >> 32;
}

}  // namespace detail

/// round(sqrt(n) * 2^17), to nearest (no ties exist), for n < 2^24: the same result as
/// IsqrtRounded(n << 34) in about 60 instead of about 430 Cortex-M4 instructions.
/// Scaling and overflow: n is an integer, the result is sqrt(n) in Q17 (< 2^29), error <= 0.5
/// LSB. n >= 2^24 is clamped to 2^24 - 1. n is normalised by an even shift to [2^30, 2^32),
/// its Q30 root (detail::SqrtNormalisedQ30) is scaled back with rounding to r, and r is
/// corrected exactly to r^2 - r < n 2^34 <= r^2 + r (products < 2^60): for every n of the range
/// the scaled root is the result or one from it (fixed_host_test checks every n), so one step up or
/// one step down, never both.
[[nodiscard]] constexpr uint32_t IsqrtRoundedQ17(uint32_t n_in) {
  const uint32_t n = n_in < (1U << 24) ? n_in : (1U << 24) - 1U;
  if (n == 0) return 0;
  const auto even_shift = static_cast<uint32_t>(std::countl_zero(n)) & ~1U;  // >= 8
  const uint64_t sqrt_x_q30 = detail::SqrtNormalisedQ30(n << even_shift);
  const uint32_t shift = even_shift / 2U - 3U;  // >= 1
  const auto r = static_cast<uint32_t>((sqrt_x_q30 + (uint64_t{1} << (shift - 1))) >> shift);
  const uint64_t big_n = uint64_t{n} << 34;
  if (big_n > uint64_t{r} * r + r) return r + 1U;
  if (big_n <= uint64_t{r} * r - r) return r - 1U;  // then r^2 - r >= 2^34: r > 1
  return r;
}

namespace detail {

/// floor(sqrt(a)) for a in [2^30, 2^32), exact: the Q30 reciprocal root of kInvSqrtQ30 gives
/// sqrt(a) to 1.6%, two Newton steps s = (s + a / s) / 2 with 32-bit divisions bring it to
/// floor(sqrt(a)) or one above (an integer Newton step from any start lands at or above the
/// floor, and the error goes 1070 -> 9 -> 0.001), and one exact test removes the excess.
/// Every sum and quotient stays below 2^18.
[[nodiscard]] constexpr uint32_t IsqrtFloorNormalised32(uint32_t a) {
  auto s = static_cast<uint32_t>((uint64_t{a} * kInvSqrtQ30[(a >> 26) - 16U]) >> 46);
  s = (s + a / s) >> 1;
  s = (s + a / s) >> 1;
  return s > a / s ? s - 1U : s;  // s * s > a, without the 2^32 overflow of s * s.
}

}  // namespace detail

/// floor(sqrt(n)) for 0 < n < 2^62 (undefined outside it: no clamp, no zero test), for inner
/// loops whose squares are bounded (the rollouts': below 2^57); IsqrtFloorBelow62 is the
/// checked form. About 45 Cortex-M4 instructions.
/// Scaling and overflow: integer in, integer out (< 2^31). n is normalised by an even shift 2 h
/// to m = a 2^32 + b in [2^62, 2^64); with s = floor(sqrt(a)) (detail::IsqrtFloorNormalised32)
/// and rem = a - s^2 <= 2 s, one step of the Karatsuba square root, K = s 2^16 + q with q = (rem
/// 2^15 + b / 2^17) / s (a 32-bit division: the dividend is below 2^32), is within
/// (sqrt(m) - 1, sqrt(m) + 2): the tangent s 2^16 + (m - s^2 2^32) / (s 2^17) is at least
/// sqrt(m) and exceeds it by at most (2^16 + 2)^2 / 2^32 < 2 (rem <= 2 s, s >= 2^15), and the
/// two truncations (of b / 2^17, then of the quotient) take less than 1 off it together.
/// Scaled back in 32 bits, r = (s 2^15 + q / 2) / 2^(h - 1) = floor(K / 2^h) (below 2^31 +
/// 2^15; h >= 1) is floor(sqrt(n)) or one above: K is an integer above sqrt(m) - 1, so at least
/// floor(sqrt(n)) 2^h, and below sqrt(m) + 2 <= (floor(sqrt(n)) + 2) 2^h. One exact test (a
/// product of 32-bit factors) corrects it.
[[nodiscard]] constexpr uint32_t IsqrtFloorPositiveBelow62(uint64_t n) {
  const auto even_shift = static_cast<uint32_t>(std::countl_zero(n)) & ~1U;  // >= 2
  const uint64_t m = n << even_shift;
  const auto a = static_cast<uint32_t>(m >> 32);  // in [2^30, 2^32)
  const uint32_t s = detail::IsqrtFloorNormalised32(a);
  const uint32_t rem = a - s * s;  // <= 2 s < 2^17
  const uint32_t q = ((rem << 15) + (static_cast<uint32_t>(m) >> 17)) / s;
  const uint32_t r = ((s << 15) + (q >> 1)) >> (even_shift / 2U - 1U);
  return uint64_t{r} * r > n ? r - 1U : r;
}

/// floor(sqrt(n)) for n < 2^62: the same result as IsqrtFloor there in about 55 instead of
/// about 450 Cortex-M4 instructions. n >= 2^62 is clamped to 2^62 - 1; 0 gives 0; the rest is
/// IsqrtFloorPositiveBelow62.
[[nodiscard]] constexpr uint64_t IsqrtFloorBelow62(uint64_t n_in) {
  const uint64_t n = n_in < (uint64_t{1} << 62) ? n_in : (uint64_t{1} << 62) - 1U;
  return n == 0 ? 0 : IsqrtFloorPositiveBelow62(n);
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
static_assert(IsqrtRoundedQ17(0) == 0 && IsqrtRoundedQ17(1) == (1U << 17));
static_assert(IsqrtRoundedQ17(4) == (2U << 17));
static_assert(IsqrtRoundedQ17((1U << 24) - 1) == IsqrtRounded(uint64_t{(1U << 24) - 1} << 34));
static_assert(IsqrtFloorBelow62(0) == 0 && IsqrtFloorBelow62(1) == 1 && IsqrtFloorBelow62(99) == 9);
static_assert(IsqrtFloorBelow62((uint64_t{1} << 62) - 1) == (uint64_t{1} << 31) - 1);
static_assert(IsqrtFloorPositiveBelow62(1) == 1 && IsqrtFloorPositiveBelow62(99) == 9);

}  // namespace mdptrack::fixed
