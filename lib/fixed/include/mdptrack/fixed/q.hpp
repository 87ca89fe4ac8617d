#pragma once
/// The fixed-point vocabulary of mdptrack: Q<F>, a signed 32-bit value with F fractional bits,
/// and Acc<F>, a signed 64-bit accumulator for sums of products.
///
/// Formats used across lib/:
/// - Q16 (= Q<16>, "Q15.16": range [-32768, 32768), resolution 2^-16 = 1.53e-5) for metres,
///   m/s, radians, m^2 and dimensionless values.
/// - Q30 (= Q<30>, "Q1.30": range [-2, 2), resolution 9.3e-10) for sines, cosines and other
///   unit-magnitude quantities.
/// - Acc32 (= Acc<32>, "Q31.32" in an int64) holds exact Q16 * Q16 products and their sums.
///
/// Rules, the same for every operation below unless its comment says otherwise:
/// - Rounding: to nearest, ties away from zero (symmetric: op(-x) == -op(x)).
/// - Saturation: results outside the int32 (Q) or int64 (Acc) range clamp to the nearest end.
///   Nothing wraps, nothing is undefined, for any input.
/// - Everything is constexpr and integer-only; no float or double exists at run time.

#include <compare>
#include <cstdint>

#include "mdptrack/fixed/rounding.hpp"

namespace mdptrack::fixed {

template <int FracBits>
class Q {
  static_assert(FracBits >= 0 && FracBits <= 30, "Q<F>: F must be in [0, 30]");

 public:
  static constexpr int kFracBits = FracBits;
  static constexpr int32_t kOneRaw = int32_t{1} << FracBits;

  /// Zero.
  constexpr Q() = default;

  /// Wraps a raw integer whose value is raw * 2^-F. No conversion, no rounding.
  [[nodiscard]] static constexpr Q FromRaw(int32_t raw) { return Q(raw); }
  /// The raw integer (value * 2^F).
  [[nodiscard]] constexpr int32_t raw() const { return raw_; }

  /// An integer value, saturated to the representable range.
  [[nodiscard]] static constexpr Q FromInt(int64_t value) {
    return Q(SaturateToInt32(SaturatingMul64(value, kOneRaw)));
  }
  /// A value given in thousandths (mm -> m, mm/s -> m/s, mrad -> rad, ppm*1000 ...):
  /// milli / 1000, rounded to nearest (ties away from zero), saturated.
  [[nodiscard]] static constexpr Q FromMilli(int64_t milli) {
    return Q(SaturateToInt32(RoundDiv(SaturatingMul64(milli, kOneRaw), 1000)));
  }
  /// A ratio numerator / denominator, rounded, saturated; denominator 0 saturates by the
  /// sign of the numerator (0 / 0 gives 0).
  [[nodiscard]] static constexpr Q FromRatio(int64_t numerator, int64_t denominator) {
    return Q(SaturateToInt32(RoundDiv(SaturatingMul64(numerator, kOneRaw), denominator)));
  }
  /// The value in thousandths (m -> mm), rounded to nearest, ties away from zero. Exact range:
  /// |result| <= 2^31 * 1000 / 2^F, which fits int64 for every F.
  [[nodiscard]] constexpr int64_t ToMilli() const {
    return RoundShiftRight(int64_t{raw_} * 1000, FracBits);
  }
  /// The value rounded to the nearest integer (ties away from zero).
  [[nodiscard]] constexpr int32_t ToIntRounded() const {
    return static_cast<int32_t>(RoundShiftRight(raw_, FracBits));
  }

  /// Largest and smallest representable values.
  [[nodiscard]] static constexpr Q Max() { return Q(kInt32Max); }
  [[nodiscard]] static constexpr Q Min() { return Q(kInt32Min); }

  /// a + b, saturated. Exact when in range.
  [[nodiscard]] friend constexpr Q operator+(Q a, Q b) {
    return Q(SaturateToInt32(int64_t{a.raw_} + b.raw_));
  }
  /// a - b, saturated. Exact when in range.
  [[nodiscard]] friend constexpr Q operator-(Q a, Q b) {
    return Q(SaturateToInt32(int64_t{a.raw_} - b.raw_));
  }
  /// -a, saturated: -Min() gives Max().
  [[nodiscard]] friend constexpr Q operator-(Q a) { return Q(SaturateToInt32(-int64_t{a.raw_})); }
  /// a * b -> Q<F>: exact 64-bit product, rounded to nearest (ties away from zero) to F
  /// fractional bits, saturated. Error <= 0.5 LSB when in range.
  [[nodiscard]] friend constexpr Q operator*(Q a, Q b) {
    return Q(SaturateToInt32(RoundShiftRight(int64_t{a.raw_} * b.raw_, FracBits)));
  }
  /// a / b -> Q<F>: rounded to nearest (ties away from zero), saturated. b == 0 saturates:
  /// Max() for a > 0, -Max() for a < 0, zero for a == 0. Error <= 0.5 LSB when in range.
  [[nodiscard]] friend constexpr Q operator/(Q a, Q b) {
    if (b.raw_ == 0) return a.raw_ == 0 ? Q() : (a.raw_ > 0 ? Max() : Q(-kInt32Max));
    return Q(SaturateToInt32(RoundDiv(int64_t{a.raw_} * kOneRaw, b.raw_)));
  }
  /// a * n for an integer n, saturated. Exact when in range.
  [[nodiscard]] constexpr Q MulInt(int32_t n) const {
    return Q(SaturateToInt32(int64_t{raw_} * n));
  }
  /// |a|, saturated: Abs(Min()) is Max().
  [[nodiscard]] constexpr Q Abs() const { return raw_ < 0 ? -*this : *this; }

  constexpr Q& operator+=(Q other) { return *this = *this + other; }
  constexpr Q& operator-=(Q other) { return *this = *this - other; }

  /// Total order on the raw values (exact).
  friend constexpr auto operator<=>(Q a, Q b) = default;
  friend constexpr bool operator==(Q a, Q b) = default;

 private:
  constexpr explicit Q(int32_t raw) : raw_(raw) {}
  int32_t raw_ = 0;
};

using Q16 = Q<16>;
using Q30 = Q<30>;

static_assert(sizeof(Q16) == 4 && sizeof(Q30) == 4, "Q must be a bare int32");

/// a * b with a result in another format: the exact 64-bit product (FA + FB fractional bits)
/// rounded to nearest (ties away from zero) to FOut bits, saturated. Requires FOut <= FA + FB.
/// Example: MulTo<16>(Q16 distance, Q30 cosine) -> Q16 metres, error <= 0.5 LSB.
template <int FOut, int FA, int FB>
[[nodiscard]] constexpr Q<FOut> MulTo(Q<FA> a, Q<FB> b) {
  static_assert(FOut <= FA + FB, "MulTo: result would need a left shift");
  return Q<FOut>::FromRaw(
      SaturateToInt32(RoundShiftRight(int64_t{a.raw()} * b.raw(), FA + FB - FOut)));
}

/// Changes the number of fractional bits: rounded to nearest (ties away from zero) when bits
/// are dropped, exact when bits are added; saturated.
template <int FOut, int FIn>
[[nodiscard]] constexpr Q<FOut> Convert(Q<FIn> in) {
  if constexpr (FOut >= FIn) {
    return Q<FOut>::FromRaw(SaturateToInt32(int64_t{in.raw()} * (int64_t{1} << (FOut - FIn))));
  } else {
    return Q<FOut>::FromRaw(SaturateToInt32(RoundShiftRight(in.raw(), FIn - FOut)));
  }
}

/// A signed 64-bit accumulator with F fractional bits (Acc32 = Q31.32), for sums of products
/// of Q values whose fractional bits add up to F. Additions are exact and saturate at the
/// int64 range; only the final ToQ rounds (once).
template <int FracBits>
class Acc {
  static_assert(FracBits >= 0 && FracBits <= 60, "Acc<F>: F must be in [0, 60]");

 public:
  static constexpr int kFracBits = FracBits;
  constexpr Acc() = default;
  [[nodiscard]] static constexpr Acc FromRaw(int64_t raw) { return Acc(raw); }
  [[nodiscard]] constexpr int64_t raw() const { return raw_; }

  /// Adds a * b exactly (FA + FB must equal F); saturates at the int64 range.
  template <int FA, int FB>
  constexpr Acc& AddProduct(Q<FA> a, Q<FB> b) {
    static_assert(FA + FB == FracBits, "Acc::AddProduct: formats must add up to F");
    raw_ = SaturatingAdd64(raw_, int64_t{a.raw()} * b.raw());
    return *this;
  }
  /// Subtracts a * b exactly (FA + FB must equal F); saturates at the int64 range.
  template <int FA, int FB>
  constexpr Acc& SubProduct(Q<FA> a, Q<FB> b) {
    static_assert(FA + FB == FracBits, "Acc::SubProduct: formats must add up to F");
    raw_ = SaturatingAdd64(raw_, -(int64_t{a.raw()} * b.raw()));
    return *this;
  }
  /// Adds a Q value (exact; requires FA <= F); saturates.
  template <int FA>
  constexpr Acc& Add(Q<FA> a) {
    static_assert(FA <= FracBits, "Acc::Add: value has more fractional bits than the Acc");
    raw_ = SaturatingAdd64(raw_, SaturatingMul64(a.raw(), int64_t{1} << (FracBits - FA)));
    return *this;
  }
  /// The sum as Q<FOut> (FOut <= F): rounded to nearest (ties away from zero), saturated.
  template <int FOut>
  [[nodiscard]] constexpr Q<FOut> ToQ() const {
    static_assert(FOut <= FracBits, "Acc::ToQ: FOut must be <= F");
    return Q<FOut>::FromRaw(SaturateToInt32(RoundShiftRight(raw_, FracBits - FOut)));
  }

 private:
  constexpr explicit Acc(int64_t raw) : raw_(raw) {}
  int64_t raw_ = 0;
};

using Acc32 = Acc<32>;

// Compile-time checks of the documented rounding and saturation rules.
static_assert(Q16::FromMilli(1000).raw() == 65536);
static_assert(Q16::FromMilli(1).raw() == 66);    // 65.536 -> 66
static_assert(Q16::FromMilli(-1).raw() == -66);  // symmetric
static_assert(Q16::FromInt(40000) == Q16::Max());
static_assert((Q16::Max() + Q16::FromInt(1)) == Q16::Max());
static_assert((Q16::Min() - Q16::FromInt(1)) == Q16::Min());
static_assert(-Q16::Min() == Q16::Max());
static_assert((Q16::FromRaw(3) * Q16::FromRaw(1 << 15)).raw() == 2);    // 1.5 -> 2
static_assert((Q16::FromRaw(-3) * Q16::FromRaw(1 << 15)).raw() == -2);  // -1.5 -> -2
static_assert((Q16::FromInt(1) / Q16::FromInt(3)).raw() == 21845);      // 21845.33
static_assert((Q16::FromInt(2) / Q16::FromInt(3)).raw() == 43691);      // 43690.67
static_assert((Q16::FromInt(1) / Q16{}) == Q16::Max());
static_assert((Q16::FromInt(-1) / Q16{}) == -Q16::Max());
static_assert((Q16{} / Q16{}) == Q16{});
static_assert(Q16::FromMilli(1234).ToMilli() == 1234);

}  // namespace mdptrack::fixed
