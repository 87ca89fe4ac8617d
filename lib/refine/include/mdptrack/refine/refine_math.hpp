#pragma once
/// The few integer helpers lib/refine needs, kept local so the refinement does not depend on
/// how lib/fixed evolves (see lib/refine/README.md). Everything is exact integer arithmetic:
/// the same inputs give bit-identical results on the host and on the MCU.

#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>

#include "mdptrack/refine/sin_table_q30.hpp"

namespace mdptrack::refine::detail {

inline constexpr int32_t kQ30Shift = 30;
inline constexpr int64_t kQ30One = int64_t{1} << kQ30Shift;
inline constexpr int32_t kQ16Shift = 16;
inline constexpr int64_t kQ16One = int64_t{1} << kQ16Shift;

/// floor(sqrt(n)) for any uint64; at most 32 iterations of each loop.
[[nodiscard]] constexpr uint64_t Isqrt64(uint64_t n) {
  uint64_t root = 0;
  uint64_t bit = uint64_t{1} << 62;
  while (bit > n) bit >>= 2;
  while (bit != 0) {
    if (n >= root + bit) {
      n -= root + bit;
      root = (root >> 1) + bit;
    } else {
      root >>= 1;
    }
    bit >>= 2;
  }
  return root;
}

/// round(sqrt(n) * 2^17) for n < 2^24, to nearest (error <= 0.5 * 2^-17), in 32-bit
/// arithmetic: the digit-by-digit square root over n's 12 bit pairs and 17 zero pairs.
/// The remainder stays below 2 * root + 1 < 2^30, so every shift fits. 29 iterations.
[[nodiscard]] constexpr uint32_t SqrtQ17Bitwise(uint32_t n) {
  uint32_t rem = 0;
  uint32_t root = 0;
  for (int32_t i = 0; i < 12 + 17; ++i) {
    const uint32_t pair = i < 12 ? (n >> (22 - 2 * i)) & 3U : 0U;
    rem = (rem << 2) | pair;
    root <<= 1;
    const uint32_t test = (root << 1) | 1U;
    if (rem >= test) {
      rem -= test;
      root |= 1U;
    }
  }
  return rem > root ? root + 1U : root;  // sqrt >= root + 1/2  <=>  rem >= root + 1.
}

/// 1/sqrt(x) in Q30 at the midpoints of 48 buckets of x = (k + 16.5) / 64 in [0.25, 1)
/// (generated: round(2^30 / sqrt((k + 16.5) / 64)), k = 0..47): the Newton start of SqrtQ17.
inline constexpr std::array<uint32_t, 48> kInvSqrtQ30 = {
    2114695713U, 2053387115U, 1997119227U, 1945237133U, 1897199172U, 1852552937U, 1810917218U,
    1771968208U, 1735428857U, 1701060526U, 1668656406U, 1638036256U, 1609042172U, 1581535151U,
    1555392273U, 1530504391U, 1506774204U, 1484114654U, 1462447584U, 1441702596U, 1421816090U,
    1402730445U, 1384393311U, 1366757007U, 1349778000U, 1333416450U, 1317635818U, 1302402522U,
    1287685637U, 1273456629U, 1259689126U, 1246358707U, 1233442724U, 1220920139U, 1208771378U,
    1196978204U, 1185523604U, 1174391680U, 1163567563U, 1153037323U, 1142787899U, 1132807028U,
    1123083182U, 1113605518U, 1104363818U, 1095348453U, 1086550331U, 1077960865U,
};

/// Same result as SqrtQ17Bitwise (round(sqrt(n) * 2^17), n < 2^24), in about 60 instead of
/// about 430 Cortex-M4 instructions: normalise n by an even shift to m in [2^30, 2^32), three
/// multiply-only Newton steps for 1/sqrt from kInvSqrtQ30 (error 1% -> 1e-4 -> 2e-8 -> Q30
/// rounding), sqrt = m / sqrt(m), then an exact integer correction to round-to-nearest
/// (at most 4 steps each way; two or fewer in practice). n >= 2^24 is clamped to 2^24 - 1.
[[nodiscard]] constexpr uint32_t SqrtQ17(uint32_t n_in) {
  const uint32_t n = n_in < (1U << 24) ? n_in : (1U << 24) - 1U;
  if (n == 0) return 0;
  const auto even_shift = static_cast<uint32_t>(std::countl_zero(n)) & ~1U;  // >= 8
  const uint32_t m = n << even_shift;
  uint64_t y = kInvSqrtQ30[(m >> 26) - 16U];
  for (int32_t i = 0; i < 3; ++i) {
    const uint64_t y2 = (y * y) >> 30;
    const uint64_t t = (uint64_t{m} * y2) >> 32;
    y = (y * ((uint64_t{3} << 30) - t)) >> 31;
  }
  const uint64_t sqrt_x_q30 = (uint64_t{m} * y) >> 32;
  const uint32_t shift = even_shift / 2U - 3U;  // >= 1
  auto r = static_cast<uint32_t>((sqrt_x_q30 + (uint64_t{1} << (shift - 1))) >> shift);
  // Exact round-to-nearest: r*r - r < N <= r*r + r with N = n * 2^34.
  const uint64_t big_n = uint64_t{n} << 34;
  for (int32_t i = 0; i < 4 && big_n > uint64_t{r} * r + r; ++i) ++r;
  for (int32_t i = 0; i < 4 && r > 0 && big_n <= uint64_t{r} * r - r; ++i) --r;
  return r;
}

/// floor(sqrt(n)) for n < 2^62 (larger n are clamped), equal to Isqrt64 there, in about 70
/// instead of about 450 Cortex-M4 instructions: the 32-bit Newton of SqrtQ17 on the top word
/// of the even-normalised n, then an exact integer correction (at most 8 steps each way).
[[nodiscard]] constexpr uint64_t IsqrtBelow62(uint64_t n_in) {
  const uint64_t n = n_in < (uint64_t{1} << 62) ? n_in : (uint64_t{1} << 62) - 1U;
  if (n == 0) return 0;
  const auto even_shift = static_cast<uint32_t>(std::countl_zero(n)) & ~1U;  // >= 2
  const auto top = static_cast<uint32_t>((n << even_shift) >> 32);           // in [2^30, 2^32)
  uint64_t y = kInvSqrtQ30[(top >> 26) - 16U];
  for (int32_t i = 0; i < 3; ++i) {
    const uint64_t y2 = (y * y) >> 30;
    const uint64_t t = (uint64_t{top} * y2) >> 32;
    y = (y * ((uint64_t{3} << 30) - t)) >> 31;
  }
  const uint64_t sqrt_x_q30 = (uint64_t{top} * y) >> 32;  // sqrt(top / 2^32) in Q30
  uint64_t r = (sqrt_x_q30 << 2) >> (even_shift / 2U);
  for (int32_t i = 0; i < 8 && (r + 1) * (r + 1) <= n; ++i) ++r;
  for (int32_t i = 0; i < 8 && r * r > n; ++i) --r;
  return r;
}

/// floor(a / b) for b > 0 (C++ division truncates toward zero).
[[nodiscard]] constexpr int64_t FloorDiv(int64_t a, int64_t b) {
  const int64_t q = a / b;
  return (a % b != 0 && a < 0) ? q - 1 : q;
}

/// round(a / b), halves rounded up (toward +inf), for b > 0.
[[nodiscard]] constexpr int64_t RoundDivUp(int64_t a, int64_t b) {
  return FloorDiv(2 * a + b, 2 * b);
}

/// (value + 2^(shift-1)) >> shift: round to nearest, halves up. Arithmetic shift (C++20).
[[nodiscard]] constexpr int64_t RoundShift(int64_t value, int32_t shift) {
  return (value + (int64_t{1} << (shift - 1))) >> shift;
}

/// Saturates an int64 to int32.
[[nodiscard]] constexpr int32_t SaturateInt32(int64_t v) {
  if (v > INT32_MAX) return INT32_MAX;
  if (v < INT32_MIN) return INT32_MIN;
  return static_cast<int32_t>(v);
}

/// Number of significant bits of v (0 for v == 0); at most 64 iterations.
[[nodiscard]] constexpr int32_t BitLength(uint64_t v) {
  int32_t n = 0;
  while (v != 0) {
    v >>= 1;
    ++n;
  }
  return n;
}

/// sin and cos of heading k of m (m divides 256), Q30, from the exact table.
[[nodiscard]] constexpr int32_t SinQ30(int32_t k, int32_t m) {
  const int32_t idx = ((k % m + m) % m) * (256 / m);
  return kSin256Q30[static_cast<uint32_t>(idx) & 255U];
}
[[nodiscard]] constexpr int32_t CosQ30(int32_t k, int32_t m) {
  const int32_t idx = ((k % m + m) % m) * (256 / m) + 64;
  return kSin256Q30[static_cast<uint32_t>(idx) & 255U];
}

/// Index of the table speed nearest speed_q16 (m/s Q16), compared exactly in mm/s * 2^16 / 1000;
/// ties go to the lower index (the slower speed when the table is ascending). count >= 1.
[[nodiscard]] constexpr int32_t NearestSpeedIndex(const int32_t* speeds_mm_s, int32_t count,
                                                  int64_t speed_q16) {
  int64_t best_gap = INT64_MAX;
  int32_t best = 0;
  for (int32_t i = 0; i < count; ++i) {
    const int64_t gap = speed_q16 * 1000 - (int64_t{speeds_mm_s[i]} << 16);
    const int64_t mag = gap < 0 ? -gap : gap;
    if (mag < best_gap) {
      best_gap = mag;
      best = i;
    }
  }
  return best;
}

/// The first action with the largest value, values[a + amax] for a in [-amax, amax]; ties keep
/// lookup_action, then prefer 0, +1, -1, +2, -2, ... The rule of both refinements and of their
/// double references (any indexable container of comparable values).
template <typename Values>
[[nodiscard]] constexpr int32_t ArgmaxActionTiesToLookup(const Values& values, int32_t amax,
                                                         int32_t lookup_action) {
  const auto at = [&](int32_t a) { return values[static_cast<size_t>(a + amax)]; };
  int32_t best = lookup_action;
  for (int32_t mag = 0; mag <= amax; ++mag) {
    for (int32_t sign = 1; sign >= -1; sign -= 2) {
      const int32_t a = sign * mag;
      if (at(a) > at(best)) best = a;
      if (mag == 0) break;
    }
  }
  return best;
}

static_assert(Isqrt64(0) == 0 && Isqrt64(15) == 3 && Isqrt64(16) == 4);
static_assert(Isqrt64(UINT64_MAX) == 0xffffffffULL);
static_assert(SqrtQ17Bitwise(0) == 0 && SqrtQ17Bitwise((1U << 24) - 1) == 536870896U);
static_assert(SqrtQ17(0) == 0 && SqrtQ17(1) == (1U << 17) && SqrtQ17(4) == (2U << 17));
static_assert(SqrtQ17((1U << 24) - 1) == 536870896U);  // 4095.999878 * 2^17, rounded.
static_assert(IsqrtBelow62(0) == 0 && IsqrtBelow62(1) == 1 && IsqrtBelow62(99) == 9);
static_assert(IsqrtBelow62((uint64_t{1} << 62) - 1) == (uint64_t{1} << 31) - 1);
static_assert(FloorDiv(-1, 3) == -1 && FloorDiv(-3, 3) == -1 && FloorDiv(4, 3) == 1);
static_assert(RoundDivUp(5, 2) == 3 && RoundDivUp(-5, 2) == -2 && RoundDivUp(4, 3) == 1);
static_assert(RoundShift(3, 1) == 2 && RoundShift(-3, 1) == -1);
static_assert(CosQ30(0, 64) == (1 << 30) && SinQ30(16, 64) == (1 << 30));
static_assert(ArgmaxActionTiesToLookup(std::array<int32_t, 5>{1, 3, 3, 3, 1}, 2, 1) == 1);
static_assert(ArgmaxActionTiesToLookup(std::array<int32_t, 5>{1, 3, 3, 3, 1}, 2, 2) == 0);
static_assert(ArgmaxActionTiesToLookup(std::array<int32_t, 5>{1, 3, 2, 3, 1}, 2, 0) == 1);

}  // namespace mdptrack::refine::detail
