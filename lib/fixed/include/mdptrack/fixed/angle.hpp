#pragma once
/// Angles as 32-bit binary angles (BAM32): raw r means r * 2*pi / 2^32 radians, so the int32
/// range is exactly [-pi, pi) and every sum or difference wraps into it for free (modular
/// arithmetic on uint32, no branches, no drift). Resolution 2^-32 turn = 1.46e-9 rad.
///
/// Heading indices follow lib/model: index k of m headings means theta = k * 2*pi / m,
/// counter-clockwise from +x. The mapping both ways is exact integer arithmetic for any m.

#include <cstdint>

#include "mdptrack/fixed/q.hpp"
#include "mdptrack/fixed/rounding.hpp"

namespace mdptrack::fixed {

/// round(pi * 2^29): pi in Q29 (relative error < 1.2e-10).
inline constexpr int64_t kPiQ29 = 1686629713;
/// round(2^47 / pi): the radians-to-BAM32 scale 2^32 / (2 pi) applied to a Q16 raw value,
/// i.e. 2^15 / pi, kept in Q32 (relative error < 1.2e-14).
inline constexpr uint64_t kBam32PerRawQ16Q32 = 44798133900177ULL;

class Angle {
 public:
  /// Zero (the +x direction).
  constexpr Angle() = default;

  /// From a raw BAM32 value (raw * 2*pi / 2^32 rad). Every int32 is a valid angle.
  [[nodiscard]] static constexpr Angle FromBam32(int32_t raw_bam32) { return Angle(raw_bam32); }
  /// The raw BAM32 value, in [-2^31, 2^31) <=> [-pi, pi).
  [[nodiscard]] constexpr int32_t raw_bam32() const { return raw_; }

  /// From Q16 radians (any value; wrapped into [-pi, pi)). Rounded to nearest BAM32 (ties
  /// away from zero) after scaling by 2^32 / (2 pi) in a 128-bit product; |error| <= 0.75
  /// BAM32 over the whole Q16 range (0.5 rounding + scale error <= 0.25 at |x| = 32768 rad).
  [[nodiscard]] static constexpr Angle FromRadQ16(Q16 angle_rad) {
    const uint64_t mag = Magnitude(angle_rad.raw());
    const detail::U128 p = detail::MulFull(mag, kBam32PerRawQ16Q32);
    // Only the result modulo 2^32 matters (the wrap), i.e. bits [32, 64) of p + 2^31.
    const auto bam = static_cast<uint32_t>((p.lo + (uint64_t{1} << 31)) >> 32);
    return Angle(Wrap(angle_rad.raw() < 0 ? uint64_t{0U - bam} : uint64_t{bam}));
  }
  /// In Q16 radians, in [-pi, pi]; rounded to nearest (ties away from zero), error <= 0.5 LSB
  /// plus the Q29 pi error (< 4e-10 rad).
  [[nodiscard]] constexpr Q16 ToRadQ16() const {
    return Q16::FromRaw(
        static_cast<int32_t>(RoundShiftRight(int64_t{raw_} * kPiQ29, 31 + 29 - 16)));
  }

  /// Heading k of m (any k, taken modulo m, so negative k and k >= m are fine): the angle
  /// k * 2^32 / m BAM32 rounded to nearest, wrapped into [-pi, pi). Exact when m divides 2^32.
  /// m <= 0 is invalid and gives zero.
  [[nodiscard]] static constexpr Angle FromHeadingIndex(int32_t k, int32_t m) {
    if (m <= 0) return Angle();
    const int64_t k_mod = ((int64_t{k} % m) + m) % m;
    const int64_t bam = RoundDiv(k_mod << 32, m);
    return Angle(Wrap(static_cast<uint64_t>(bam)));
  }
  /// The nearest of m headings, in [0, m): exactly round(this / (2*pi / m)) mod m, with a tie
  /// between two headings going to the counter-clockwise one. m <= 0 is invalid and gives 0.
  [[nodiscard]] constexpr int32_t NearestHeadingIndex(int32_t m) const {
    if (m <= 0) return 0;
    const uint64_t turn_fraction = static_cast<uint32_t>(raw_);  // [0, 2^32) <=> [0, 2pi)
    const uint64_t k = (turn_fraction * static_cast<uint64_t>(m) + (uint64_t{1} << 31)) >> 32;
    return k >= static_cast<uint64_t>(m) ? 0 : static_cast<int32_t>(k);
  }

  /// Wrapping sum and difference: exact modulo 2*pi, result in [-pi, pi).
  [[nodiscard]] friend constexpr Angle operator+(Angle a, Angle b) {
    return Angle(
        Wrap(static_cast<uint64_t>(static_cast<uint32_t>(a.raw_)) + static_cast<uint32_t>(b.raw_)));
  }
  [[nodiscard]] friend constexpr Angle operator-(Angle a, Angle b) {
    return Angle(
        Wrap(static_cast<uint64_t>(static_cast<uint32_t>(a.raw_)) - static_cast<uint32_t>(b.raw_)));
  }
  /// Wrapping negation: -(-pi) is -pi (the only angle equal to its own negative besides 0).
  [[nodiscard]] friend constexpr Angle operator-(Angle a) { return Angle() - a; }

  friend constexpr bool operator==(Angle a, Angle b) = default;

  /// A half turn, -pi (== +pi modulo 2 pi).
  [[nodiscard]] static constexpr Angle HalfTurn() { return Angle(kInt32Min); }
  /// A quarter turn, +pi/2.
  [[nodiscard]] static constexpr Angle QuarterTurn() { return Angle(int32_t{1} << 30); }

 private:
  constexpr explicit Angle(int32_t raw) : raw_(raw) {}
  // Low 32 bits of a two's-complement value as int32 (C++20: modular conversion).
  static constexpr int32_t Wrap(uint64_t value) {
    return static_cast<int32_t>(static_cast<uint32_t>(value));
  }
  int32_t raw_ = 0;
};

static_assert(Angle::FromHeadingIndex(16, 64) == Angle::QuarterTurn());
static_assert(Angle::FromHeadingIndex(32, 64) == Angle::HalfTurn());
static_assert(Angle::FromHeadingIndex(-1, 64) == Angle::FromHeadingIndex(63, 64));
static_assert(Angle::HalfTurn().NearestHeadingIndex(64) == 32);
static_assert(Angle::FromBam32(-1).NearestHeadingIndex(64) == 0);  // just below 0 wraps to 0
static_assert((Angle::HalfTurn() + Angle::HalfTurn()) == Angle());
// round(pi/2 * 2^16) = 102944 is 4.46e-6 rad (3044.9 BAM32) above a quarter turn.
static_assert((Angle::FromRadQ16(Q16::FromRaw(102944)) - Angle::QuarterTurn()).raw_bam32() == 3045);
static_assert(Angle::QuarterTurn().ToRadQ16().raw() == 102944);  // round(pi/2 * 2^16)

}  // namespace mdptrack::fixed
