#pragma once
/// The few integer helpers lib/refine needs, kept local so the refinement does not depend on
/// how lib/fixed evolves (see lib/refine/README.md). Everything is exact integer arithmetic:
/// the same inputs give bit-identical results on the host and on the MCU.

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

static_assert(Isqrt64(0) == 0 && Isqrt64(15) == 3 && Isqrt64(16) == 4);
static_assert(Isqrt64(UINT64_MAX) == 0xffffffffULL);
static_assert(FloorDiv(-1, 3) == -1 && FloorDiv(-3, 3) == -1 && FloorDiv(4, 3) == 1);
static_assert(RoundDivUp(5, 2) == 3 && RoundDivUp(-5, 2) == -2 && RoundDivUp(4, 3) == 1);
static_assert(RoundShift(3, 1) == 2 && RoundShift(-3, 1) == -1);
static_assert(CosQ30(0, 64) == (1 << 30) && SinQ30(16, 64) == (1 << 30));

}  // namespace mdptrack::refine::detail
