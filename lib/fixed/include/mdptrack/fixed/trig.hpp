#pragma once
/// Integer-only trigonometry on Angle (BAM32).
///
/// Tables are built at compile time by integer arithmetic (a Q62 Taylor series in consteval
/// code), so there is no float anywhere, at compile time or run time.
///
/// What is supported, and how exact it is (the host tests verify each bound against double):
/// - HeadingSinCosQ16(k, m), HeadingSinCosQ30(k, m): exactly round(sin/cos(2 pi k / m) * 2^F)
///   (nearest) for every m that divides 256 (4, 8, ..., 64, ..., 256), straight from a
///   65-entry quarter-wave table. For other m (e.g. 12, 36) they fall back to SinCosQ30
///   (error <= 0.51 LSB of Q16, kSinCosQ30MaxErrorLsb of Q30).
/// - SinCosQ30(angle): any angle, |error| <= kSinCosQ30MaxErrorLsb LSB of Q30 (~2.8e-9), from
///   the quarter-wave Q30 table plus a second-order correction for the offset to the nearest
///   entry (|offset| <= pi/256).
/// - Atan2(y, x): any int32 pair, |error| <= kAtan2MaxErrorBam32 BAM32 (1.5e-9 rad); 34 CORDIC
///   vectoring iterations on inputs normalised to 2^58, angles accumulated in 2^-62 turn.

#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>

#include "mdptrack/fixed/angle.hpp"
#include "mdptrack/fixed/q.hpp"
#include "mdptrack/fixed/rounding.hpp"

namespace mdptrack::fixed {

/// Quarter-wave table resolution: entries at k * (pi/2) / 64, i.e. 256 headings per turn.
inline constexpr int32_t kTableHeadingsPerTurn = 256;
inline constexpr int32_t kQuarterEntries = kTableHeadingsPerTurn / 4;  // 64 steps, 65 entries
/// Documented maximum errors (verified by tests/host/fixed).
inline constexpr int32_t kSinCosQ30MaxErrorLsb = 3;
inline constexpr int32_t kAtan2MaxErrorBam32 = 1;
inline constexpr int kCordicIterations = 34;

namespace detail {

/// floor(a * b / 2^62) for Q62 operands whose product is below 4 * 2^62.
constexpr uint64_t MulQ62(uint64_t a, uint64_t b) {
  const U128 p = MulFull(a, b);
  return (p.hi << 2) | (p.lo >> 62);
}
/// floor(a * b / 2^64).
constexpr uint64_t MulHi(uint64_t a, uint64_t b) { return MulFull(a, b).hi; }

/// pi * 2^61 (truncated) = pi/2 in Q62.
inline constexpr uint64_t kPiQ61 = 0x6487ED5110B4611AULL;
/// round(2^64 / (2 pi)).
inline constexpr uint64_t kInvTwoPiQ64 = 0x28BE60DB9391054AULL;

/// sin(x) in Q62 for x in [0, pi/2] in Q62; Taylor series to x^31 (error < 1e-17).
constexpr uint64_t SinQ62(uint64_t x) {
  const uint64_t x2 = MulQ62(x, x);
  uint64_t term = x;
  uint64_t sum = x;
  for (uint64_t n = 1; n <= 15; ++n) {
    term = MulQ62(term, x2) / ((2 * n) * (2 * n + 1));
    sum = (n % 2 == 1) ? sum - term : sum + term;
  }
  return sum;
}

/// sin(i * (pi/2) / 64) in Q62, i in [0, 64].
constexpr uint64_t QuarterSinQ62(uint64_t i) {
  const uint64_t x = (kPiQ61 >> 6) * i + (((kPiQ61 & 63U) * i) >> 6);  // i * pi / 128, Q62
  return SinQ62(x);
}

template <int Frac>
consteval std::array<int32_t, kQuarterEntries + 1> MakeQuarterSinTable() {
  std::array<int32_t, kQuarterEntries + 1> table{};
  for (size_t i = 0; i <= static_cast<size_t>(kQuarterEntries); ++i) {
    const int shift = 62 - Frac;
    table[i] =
        static_cast<int32_t>((QuarterSinQ62(uint64_t{i}) + (uint64_t{1} << (shift - 1))) >> shift);
  }
  return table;
}

/// atan(2^-i) in units of 2^-62 turn, i in [0, kCordicIterations).
consteval std::array<int64_t, kCordicIterations> MakeAtanTable() {
  std::array<int64_t, kCordicIterations> table{};
  table[0] = int64_t{1} << 59;  // atan(1) = 1/8 turn, exactly
  for (int i = 1; i < kCordicIterations; ++i) {
    // atan(t) = t - t^3/3 + t^5/5 - ..., t = 2^-i <= 1/2; 40 terms reach 2^-81.
    uint64_t power = uint64_t{1} << (62 - i);
    uint64_t rad_q62 = power;
    for (uint64_t n = 1; n <= 40 && power != 0; ++n) {
      power = (2 * i >= 64) ? 0 : power >> (2 * i);
      const uint64_t term = power / (2 * n + 1);
      rad_q62 = (n % 2 == 1) ? rad_q62 - term : rad_q62 + term;
    }
    table[static_cast<size_t>(i)] = static_cast<int64_t>(MulHi(rad_q62, kInvTwoPiQ64));
  }
  return table;
}

}  // namespace detail

/// sin(i * (pi/2) / 64), i in [0, 64], rounded to nearest Q30 / Q16. cos(i) is entry 64 - i.
inline constexpr std::array<int32_t, kQuarterEntries + 1> kQuarterSinQ30 =
    detail::MakeQuarterSinTable<30>();
inline constexpr std::array<int32_t, kQuarterEntries + 1> kQuarterSinQ16 =
    detail::MakeQuarterSinTable<16>();
/// CORDIC angles atan(2^-i), in 2^-62 turn.
inline constexpr std::array<int64_t, kCordicIterations> kCordicAtanTurnQ62 =
    detail::MakeAtanTable();

static_assert(kQuarterSinQ30[0] == 0 && kQuarterSinQ30[kQuarterEntries] == (1 << 30));
static_assert(kQuarterSinQ16[0] == 0 && kQuarterSinQ16[kQuarterEntries] == (1 << 16));
static_assert(kQuarterSinQ16[32] == 46341);      // round(sqrt(1/2) * 2^16) = 46340.95
static_assert(kQuarterSinQ30[32] == 759250125);  // round(sqrt(1/2) * 2^30) = 759250124.99
static_assert(kQuarterSinQ16[1] == 1608);        // round(sin(pi/128) * 2^16) = 1608.4
static_assert(kCordicAtanTurnQ62[0] == (int64_t{1} << 59));  // atan(1) = 1/8 turn
consteval bool QuarterTablesAreMonotonicAndPythagorean() {
  for (int i = 0; i < kQuarterEntries; ++i) {
    if (kQuarterSinQ30[static_cast<size_t>(i)] >= kQuarterSinQ30[static_cast<size_t>(i) + 1]) {
      return false;
    }
    // sin^2 + cos^2 = 1 within the rounding of two entries: |e| <= 2 * 0.5 LSB * 2 * 2^30.
    const int64_t s = kQuarterSinQ30[static_cast<size_t>(i)];
    const int64_t c = kQuarterSinQ30[static_cast<size_t>(kQuarterEntries - i)];
    const int64_t e = s * s + c * c - (int64_t{1} << 60);
    if (e > (int64_t{2} << 30) || e < -(int64_t{2} << 30)) return false;
  }
  return true;
}
static_assert(QuarterTablesAreMonotonicAndPythagorean());

/// A sine and cosine pair.
template <int F>
struct SinCos {
  Q<F> sin;
  Q<F> cos;
};

namespace detail {

/// (sin, cos) of (quadrant * pi/2 + x) from s = sin(x), c = cos(x); quadrant in [0, 4).
template <int F>
[[nodiscard]] constexpr SinCos<F> RotateByQuadrant(int32_t s, int32_t c, uint32_t quadrant) {
  switch (quadrant & 3U) {
    case 0:
      return {Q<F>::FromRaw(s), Q<F>::FromRaw(c)};
    case 1:
      return {Q<F>::FromRaw(c), Q<F>::FromRaw(-s)};
    case 2:
      return {Q<F>::FromRaw(-s), Q<F>::FromRaw(-c)};
    default:
      return {Q<F>::FromRaw(-c), Q<F>::FromRaw(s)};
  }
}

/// The quarter-wave table read of heading k of m (k taken modulo m) for a heading count m
/// that divides 256: exact (nearest) table values of the given format.
template <int F>
[[nodiscard]] constexpr SinCos<F> TableHeadingSinCos(
    int32_t k, int32_t m, const std::array<int32_t, kQuarterEntries + 1>& quarter) {
  const int32_t k_mod = ((k % m) + m) % m;
  const int32_t i = k_mod * (kTableHeadingsPerTurn / m);  // [0, 256)
  const auto j = static_cast<size_t>(i % kQuarterEntries);
  return RotateByQuadrant<F>(quarter[j], quarter[static_cast<size_t>(kQuarterEntries) - j],
                             static_cast<uint32_t>(i / kQuarterEntries));
}

}  // namespace detail

/// True when HeadingSinCosQ16 is an exact table read for m headings (m divides 256).
[[nodiscard]] constexpr bool IsTableHeadingCount(int32_t m) {
  return m > 0 && m <= kTableHeadingsPerTurn && kTableHeadingsPerTurn % m == 0;
}

/// sin and cos of any angle in Q30; |error| <= kSinCosQ30MaxErrorLsb LSB. sin^2 + cos^2 may
/// exceed 1 by that error; values are within [-2^30, 2^30].
[[nodiscard]] constexpr SinCos<30> SinCosQ30(Angle angle) {
  const uint32_t u = static_cast<uint32_t>(angle.raw_bam32());
  const uint32_t quadrant = u >> 30;
  const uint32_t r = u & 0x3FFFFFFFU;                         // [0, pi/2) in BAM32
  const uint32_t idx = (r + (uint32_t{1} << 23)) >> 24;       // nearest entry, [0, 64]
  const int64_t d_bam = int64_t{r} - (int64_t{idx} << 24);    // |d| <= 2^23 BAM32 = pi/256
  const int64_t delta = RoundShiftRight(d_bam * kPiQ29, 30);  // d * 2 pi / 2^32 rad, Q30
  const int64_t delta2 = RoundShiftRight(delta * delta, 30);
  // cos(d) - 1 = -d^2/2 + d^4/24 (next term < 2e-13); sin(d) = d - d^3/6 (next < 3e-12).
  const int64_t cos_m1 = -RoundDiv(delta2, 2) + RoundDiv(RoundShiftRight(delta2 * delta2, 30), 24);
  const int64_t sin_d = delta - RoundDiv(RoundShiftRight(delta * delta2, 30), 6);
  const int64_t s0 = kQuarterSinQ30[idx];
  const int64_t c0 = kQuarterSinQ30[static_cast<uint32_t>(kQuarterEntries) - idx];
  const auto s = static_cast<int32_t>(RoundShiftRight((s0 << 30) + s0 * cos_m1 + c0 * sin_d, 30));
  const auto c = static_cast<int32_t>(RoundShiftRight((c0 << 30) + c0 * cos_m1 - s0 * sin_d, 30));
  return detail::RotateByQuadrant<30>(s, c, quadrant);
}

/// sin and cos of heading k of m (k taken modulo m) in Q16; exact (nearest) table values when
/// IsTableHeadingCount(m), otherwise SinCosQ30 rounded to Q16 (|error| <= 0.51 LSB).
[[nodiscard]] constexpr SinCos<16> HeadingSinCosQ16(int32_t k, int32_t m) {
  if (!IsTableHeadingCount(m)) {
    const SinCos<30> sc = SinCosQ30(Angle::FromHeadingIndex(k, m));
    return {Convert<16>(sc.sin), Convert<16>(sc.cos)};
  }
  return detail::TableHeadingSinCos<16>(k, m, kQuarterSinQ16);
}

/// sin and cos of heading k of m (k taken modulo m) in Q30: exactly round(sin/cos(2 pi k / m)
/// * 2^30) when IsTableHeadingCount(m) (the table the refinement rotates its displacements
/// by), otherwise SinCosQ30 (|error| <= kSinCosQ30MaxErrorLsb LSB).
[[nodiscard]] constexpr SinCos<30> HeadingSinCosQ30(int32_t k, int32_t m) {
  if (!IsTableHeadingCount(m)) return SinCosQ30(Angle::FromHeadingIndex(k, m));
  return detail::TableHeadingSinCos<30>(k, m, kQuarterSinQ30);
}

/// The angle of the vector (x, y), both in the same (any) unit, in [-pi, pi); |error| <=
/// kAtan2MaxErrorBam32. Exact on the axes; Atan2(0, 0) is 0 (defined); the negative x axis
/// gives -pi.
[[nodiscard]] constexpr Angle Atan2(int32_t y, int32_t x) {
  // The axes exactly (CORDIC would land within its error bound of them).
  if (y == 0) return x >= 0 ? Angle() : Angle::HalfTurn();
  if (x == 0) return y > 0 ? Angle::QuarterTurn() : -Angle::QuarterTurn();
  int64_t vx = x;
  int64_t vy = y;
  uint32_t offset_bam = 0;
  if (vx < 0) {  // rotate by pi into the right half-plane, where CORDIC converges
    vx = -vx;
    vy = -vy;
    offset_bam = uint32_t{1} << 31;
  }
  const uint64_t larger = Magnitude(vx) > Magnitude(vy) ? Magnitude(vx) : Magnitude(vy);
  const int shift = std::countl_zero(larger) - 5;  // larger << shift in [2^58, 2^59)
  vx <<= shift;  // exact: |v| <= 2^31, shift >= 27 keeps it below 2^59
  vy *= int64_t{1} << shift;
  int64_t z_turn_q62 = 0;
  for (int i = 0; i < kCordicIterations; ++i) {
    const int64_t dx = vy >> i;  // arithmetic shift (C++20)
    const int64_t dy = vx >> i;
    if (vy > 0) {
      vx += dx;
      vy -= dy;
      z_turn_q62 += kCordicAtanTurnQ62[static_cast<size_t>(i)];
    } else {
      vx -= dx;
      vy += dy;
      z_turn_q62 -= kCordicAtanTurnQ62[static_cast<size_t>(i)];
    }
  }
  const auto z_bam = static_cast<uint32_t>(static_cast<uint64_t>(RoundShiftRight(z_turn_q62, 30)));
  return Angle::FromBam32(static_cast<int32_t>(z_bam + offset_bam));
}

}  // namespace mdptrack::fixed
