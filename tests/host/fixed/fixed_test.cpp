// Portable tests of lib/fixed (host under CppUTest, firmware under tests/firmware/unit): Q
// arithmetic (rounding, saturation, division by zero), angles and heading indices, the sin/cos
// tables, atan2 and hypot against exact or double references. Host-only: fixed_host_test.cpp.
#include <CppUTest/TestHarness.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <numbers>
#include <random>

#include "mdptrack/fixed/angle.hpp"
#include "mdptrack/fixed/q.hpp"
#include "mdptrack/fixed/rounding.hpp"
#include "mdptrack/fixed/sqrt.hpp"
#include "mdptrack/fixed/trig.hpp"

namespace {

using mdptrack::fixed::Acc32;
using mdptrack::fixed::Angle;
using mdptrack::fixed::Q16;
using mdptrack::fixed::Q30;
// The exact references below need at most 60 bits (products of two int32 are < 2^62, Q16
// quotients' numerators < 2^48, 32-term sums of products of 28-bit values < 2^59): int64 is
// exact, and it exists on 32-bit targets, where __int128 does not.
using Wide = std::int64_t;

constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr double kBamPerRad = 4294967296.0 / kTwoPi;

// Exact reference: n / 2^shift rounded to nearest, ties away from zero.
Wide RefRoundShift(Wide n, int shift) {
  const Wide half = Wide{1} << (shift - 1);
  return n >= 0 ? (n + half) >> shift : -((-n + half) >> shift);
}
Wide RefRoundDiv(Wide n, Wide d) {
  const bool neg = (n < 0) != (d < 0);
  const Wide an = n < 0 ? -n : n;
  const Wide ad = d < 0 ? -d : d;
  const Wide q = (2 * an + ad) / (2 * ad);  // floor(an/ad + 1/2): ties away from zero
  return neg ? -q : q;
}
int32_t Sat32(Wide v) {
  if (v > std::numeric_limits<int32_t>::max()) return std::numeric_limits<int32_t>::max();
  if (v < std::numeric_limits<int32_t>::min()) return std::numeric_limits<int32_t>::min();
  return static_cast<int32_t>(v);
}
// Wrapped difference of a BAM32 angle and a double angle, in BAM32 units.
double BamError(Angle a, double ref_rad) {
  double e = static_cast<double>(a.raw_bam32()) - ref_rad * kBamPerRad;
  while (e > 2147483648.0) e -= 4294967296.0;
  while (e < -2147483648.0) e += 4294967296.0;
  return std::fabs(e);
}
int32_t RandomRaw(std::mt19937_64& rng) {
  // Mix full-range values with small ones so both saturation and rounding are exercised.
  const uint64_t r = rng();
  const auto v = static_cast<int32_t>(static_cast<uint32_t>(r));
  switch ((r >> 32) % 4) {
    case 0:
      return v;
    case 1:
      return v >> 8;
    case 2:
      return v >> 16;
    default:
      return v >> 24;
  }
}

}  // namespace

TEST_GROUP(FixedQ){};

TEST(FixedQ, MultiplyRoundsToNearestTiesAwayAndSaturates) {
  std::mt19937_64 rng(1);
  for (int i = 0; i < 200000; ++i) {
    const int32_t a = RandomRaw(rng);
    const int32_t b = RandomRaw(rng);
    const int32_t expected = Sat32(RefRoundShift(Wide{a} * b, 16));
    LONGS_EQUAL(expected, (Q16::FromRaw(a) * Q16::FromRaw(b)).raw());
    const int32_t expected30 = Sat32(RefRoundShift(Wide{a} * b, 30));
    LONGS_EQUAL(expected30, (Q30::FromRaw(a) * Q30::FromRaw(b)).raw());
  }
  // Ties: 0.5 LSB goes away from zero on both signs.
  LONGS_EQUAL(1, (Q16::FromRaw(1) * Q16::FromRaw(1 << 15)).raw());
  LONGS_EQUAL(-1, (Q16::FromRaw(-1) * Q16::FromRaw(1 << 15)).raw());
  CHECK(Q16::Max() * Q16::Max() == Q16::Max());
  CHECK(Q16::Min() * Q16::Max() == Q16::Min());
  CHECK(Q16::Min() * Q16::Min() == Q16::Max());
}

// Equality and order are those of the raw values: equal, unequal and each order both ways.
TEST(FixedQ, ComparisonsAreThoseOfTheRawValues) {
  std::mt19937_64 rng(3);
  for (int i = 0; i < 1000; ++i) {
    const int32_t a = RandomRaw(rng);
    const int32_t b = (i % 4 == 0) ? a : RandomRaw(rng);
    CHECK_EQUAL(a == b, Q16::FromRaw(a) == Q16::FromRaw(b));
    CHECK_EQUAL(a != b, Q16::FromRaw(a) != Q16::FromRaw(b));
    CHECK_EQUAL(a < b, Q16::FromRaw(a) < Q16::FromRaw(b));
    CHECK_EQUAL(a <= b, Q16::FromRaw(a) <= Q16::FromRaw(b));
    CHECK_EQUAL(a > b, Q16::FromRaw(a) > Q16::FromRaw(b));
  }
}

TEST(FixedQ, DivideRoundsAndDivisionByZeroSaturates) {
  std::mt19937_64 rng(2);
  for (int i = 0; i < 200000; ++i) {
    const int32_t a = RandomRaw(rng);
    const int32_t b = RandomRaw(rng);
    if (b == 0) continue;
    const int32_t expected = Sat32(RefRoundDiv(Wide{a} * 65536, b));
    LONGS_EQUAL(expected, (Q16::FromRaw(a) / Q16::FromRaw(b)).raw());
  }
  CHECK(Q16::FromRaw(1) / Q16() == Q16::Max());
  CHECK(Q16::Min() / Q16() == -Q16::Max());
  CHECK(Q16() / Q16() == Q16());
  CHECK(Q16::Min() / Q16::FromInt(-1) == Q16::Max());  // 32768 does not fit: saturates
  CHECK(Q16::FromInt(1000) / Q16::FromRaw(1) == Q16::Max());
}

TEST(FixedQ, AddSubtractNegateSaturate) {
  std::mt19937_64 rng(3);
  for (int i = 0; i < 100000; ++i) {
    const int32_t a = RandomRaw(rng);
    const int32_t b = RandomRaw(rng);
    LONGS_EQUAL(Sat32(Wide{a} + b), (Q16::FromRaw(a) + Q16::FromRaw(b)).raw());
    LONGS_EQUAL(Sat32(Wide{a} - b), (Q16::FromRaw(a) - Q16::FromRaw(b)).raw());
    LONGS_EQUAL(Sat32(-Wide{a}), (-Q16::FromRaw(a)).raw());
    CHECK((Q16::FromRaw(a) < Q16::FromRaw(b)) == (a < b));
  }
  CHECK(Q16::Max() + Q16::Max() == Q16::Max());
  CHECK(Q16::Min() - Q16::Max() == Q16::Min());
  CHECK(Q16::Min().Abs() == Q16::Max());
}

TEST(FixedQ, MilliConversionsRoundAndRoundTrip) {
  std::mt19937_64 rng(4);
  for (int i = 0; i < 100000; ++i) {
    const int32_t mm = RandomRaw(rng);
    const int32_t expected = Sat32(RefRoundDiv(Wide{mm} * 65536, 1000));
    LONGS_EQUAL(expected, Q16::FromMilli(mm).raw());
    // 1 LSB of Q16 is 0.015 mm < 0.5 mm, so mm -> Q16 -> mm is exact inside the range.
    if (mm > -32767000 && mm < 32767000) LONGS_EQUAL(mm, Q16::FromMilli(mm).ToMilli());
  }
  CHECK(Q16::FromMilli(std::numeric_limits<int64_t>::max()) == Q16::Max());
  CHECK(Q16::FromMilli(std::numeric_limits<int64_t>::min()) == Q16::Min());
  LONGS_EQUAL(3, Q16::FromRatio(5, 2).ToIntRounded());
  LONGS_EQUAL(-3, Q16::FromRatio(-5, 2).ToIntRounded());
  CHECK(Q16::FromRatio(1, 0) == Q16::Max());
}

TEST(FixedQ, AccumulatorSumsProductsExactlyAndRoundsOnce) {
  std::mt19937_64 rng(5);
  for (int trial = 0; trial < 2000; ++trial) {
    Acc32 acc;
    Wide exact = 0;
    for (int i = 0; i < 32; ++i) {
      const int32_t a = RandomRaw(rng) >> 4;
      const int32_t b = RandomRaw(rng) >> 4;
      acc.AddProduct(Q16::FromRaw(a), Q16::FromRaw(b));
      exact += Wide{a} * b;
    }
    LONGS_EQUAL(Sat32(RefRoundShift(exact, 16)), acc.ToQ<16>().raw());
  }
  Acc32 big = Acc32::FromRaw(std::numeric_limits<int64_t>::max());
  big.AddProduct(Q16::Max(), Q16::Max());
  CHECK(big.raw() == std::numeric_limits<int64_t>::max());  // saturates, no wrap
  CHECK(big.ToQ<16>() == Q16::Max());
}

TEST(FixedQ, RoundingShiftsAndDivisionsRoundTiesAwayFromZero) {
  std::mt19937_64 rng(13);
  for (int i = 0; i < 200000; ++i) {
    const auto v = static_cast<int64_t>(rng()) >> (rng() % 63);
    const int shift = 1 + static_cast<int>(rng() % 62);
    // Reference: the magnitude rounded half up, the sign applied (ties away from zero).
    const uint64_t mag = mdptrack::fixed::Magnitude(v);
    const auto want_mag = static_cast<int64_t>((mag >> shift) + ((mag >> (shift - 1)) & 1U));
    const int64_t want = v < 0 ? -want_mag : want_mag;
    if (mdptrack::fixed::RoundShiftRight(v, shift) != want) FAIL("RoundShiftRight");
    if (mag < (uint64_t{1} << 62) && mdptrack::fixed::RoundShiftRightBelow62(v, shift) != want) {
      FAIL("RoundShiftRightBelow62");
    }
    const auto a = static_cast<int32_t>(rng());
    const auto b = static_cast<int32_t>(1 + rng() % 100000);
    if (mdptrack::fixed::RoundDivInt32(a, b) != mdptrack::fixed::RoundDiv(a, b)) {
      FAIL("RoundDivInt32");
    }
  }
  LONGS_EQUAL(-2, mdptrack::fixed::RoundShiftRight(-3, 1));  // -1.5 -> -2
  LONGS_EQUAL(2, mdptrack::fixed::RoundShiftRight(3, 1));
  LONGS_EQUAL(3, mdptrack::fixed::Clamp(7, -3, 3));
}

TEST_GROUP(FixedAngle){};

TEST(FixedAngle, HeadingIndexRoundTripsForEveryValidHeadingCount) {
  for (int32_t m = 4; m <= 256; m += 4) {
    for (int32_t k = -m; k < 2 * m; ++k) {
      const int32_t k_mod = ((k % m) + m) % m;
      LONGS_EQUAL(k_mod, Angle::FromHeadingIndex(k, m).NearestHeadingIndex(m));
    }
  }
}

// Angles are equal when they are the same modulo 2 pi (heading k and k + m), unequal otherwise.
TEST(FixedAngle, EqualityIsModuloAFullTurn) {
  for (int32_t k = -64; k < 128; ++k) {
    CHECK(Angle::FromHeadingIndex(k, 64) == Angle::FromHeadingIndex(k + 64, 64));
    CHECK_FALSE(Angle::FromHeadingIndex(k, 64) == Angle::FromHeadingIndex(k + 1, 64));
    CHECK(Angle::FromHeadingIndex(k, 64) != Angle::FromHeadingIndex(k + 32, 64));
  }
}

TEST(FixedAngle, NearestHeadingIndexIsExactIncludingAroundZeroAndTwoPi) {
  std::mt19937_64 rng(6);
  for (int i = 0; i < 200000; ++i) {
    const auto u = static_cast<uint32_t>(rng());
    const int32_t m = 4 * static_cast<int32_t>(1 + rng() % 64);
    // Exact: u * m / 2^32 is exact in 128-bit integers; round half up, modulo m.
    const auto k_ref = static_cast<int32_t>(((Wide{u} * m + (Wide{1} << 31)) >> 32) % m);
    LONGS_EQUAL(k_ref, Angle::FromBam32(static_cast<int32_t>(u)).NearestHeadingIndex(m));
  }
  // Around 0 / 2 pi: half a heading either side of 0 maps to 0, beyond it to 1 or m-1.
  const int32_t half_step = (1 << 26) / 2;  // half of 2^32 / 64
  LONGS_EQUAL(0, Angle::FromBam32(half_step - 1).NearestHeadingIndex(64));
  LONGS_EQUAL(1, Angle::FromBam32(half_step).NearestHeadingIndex(64));  // tie: CCW
  LONGS_EQUAL(0, Angle::FromBam32(-half_step).NearestHeadingIndex(64));
  LONGS_EQUAL(63, Angle::FromBam32(-half_step - 1).NearestHeadingIndex(64));
  LONGS_EQUAL(32, Angle::HalfTurn().NearestHeadingIndex(64));
  LONGS_EQUAL(0, Angle().NearestHeadingIndex(0));  // invalid m: defined result
}

TEST(FixedAngle, RadianConversionsWrapAndMatchDouble) {
  std::mt19937_64 rng(7);
  for (int i = 0; i < 100000; ++i) {
    const int32_t rad_q16 = RandomRaw(rng);
    const double rad = rad_q16 / 65536.0;
    // Documented 0.75 BAM32 (0.5 rounding + <= 0.25 from the Q32 scale at 32768 rad); the
    // double reference itself is good to 0.005 BAM32 at 2.2e13 BAM32 (53-bit mantissa).
    CHECK(BamError(Angle::FromRadQ16(Q16::FromRaw(rad_q16)), rad) <= 0.76);
    const Angle a = Angle::FromBam32(static_cast<int32_t>(rng()));
    const double a_rad = a.raw_bam32() / kBamPerRad;
    // 0.5 LSB rounding plus pi's Q29 error (< 1e-9 * pi) = 0.5 + 1e-4 LSB.
    CHECK(std::fabs(a.ToRadQ16().raw() - a_rad * 65536.0) <= 0.5001);
  }
  // Wrap: 3 pi / 2 is -pi / 2.
  const Angle three_quarter = Angle::FromRadQ16(Q16::FromRaw(308831));  // 4.71239 rad
  // 308831 / 2^16 rad is 1296 BAM32 below 3 pi / 2 (Q16 input step); conversion adds <= 0.75.
  CHECK(BamError(three_quarter, -std::numbers::pi / 2) < 1296.0 + 0.76);
  CHECK(BamError(three_quarter, -std::numbers::pi / 2) > 1296.0 - 0.76);
  CHECK(Angle::HalfTurn() + Angle::QuarterTurn() == -Angle::QuarterTurn());
  CHECK(-Angle::HalfTurn() == Angle::HalfTurn());
}

TEST_GROUP(FixedTrig){};

TEST(FixedTrig, HeadingTableIsCorrectlyRoundedForEveryCountDividing256) {
  for (int32_t m = 4; m <= 256; m *= 2) {
    CHECK(mdptrack::fixed::IsTableHeadingCount(m));
    for (int32_t k = -m; k < 2 * m; ++k) {
      const auto sc = mdptrack::fixed::HeadingSinCosQ16(k, m);
      const double th = kTwoPi * k / m;
      // Correct rounding: |table - exact| <= 0.5 LSB; 1e-9 LSB covers std::sin's own error.
      CHECK(std::fabs(sc.sin.raw() - std::sin(th) * 65536.0) <= 0.5 + 1e-9);
      CHECK(std::fabs(sc.cos.raw() - std::cos(th) * 65536.0) <= 0.5 + 1e-9);
      LONGS_EQUAL(std::lround(std::sin(th) * 65536.0), sc.sin.raw());
    }
  }
  LONGS_EQUAL(0, mdptrack::fixed::HeadingSinCosQ16(32, 64).sin.raw());
  LONGS_EQUAL(-65536, mdptrack::fixed::HeadingSinCosQ16(48, 64).sin.raw());
}

TEST(FixedTrig, HeadingSinCosQ30IsCorrectlyRoundedForEveryCountDividing256) {
  for (int32_t m = 4; m <= 256; m *= 2) {
    for (int32_t k = -m; k < 2 * m; ++k) {
      const auto sc = mdptrack::fixed::HeadingSinCosQ30(k, m);
      const double th = kTwoPi * k / m;
      // Correct rounding: |table - exact| <= 0.5 LSB; 1e-6 LSB covers std::sin's own error.
      CHECK(std::fabs(sc.sin.raw() - std::sin(th) * 1073741824.0) <= 0.5 + 1e-6);
      CHECK(std::fabs(sc.cos.raw() - std::cos(th) * 1073741824.0) <= 0.5 + 1e-6);
    }
  }
  LONGS_EQUAL(1 << 30, mdptrack::fixed::HeadingSinCosQ30(16, 64).sin.raw());
  LONGS_EQUAL(-(1 << 30), mdptrack::fixed::HeadingSinCosQ30(32, 64).cos.raw());
  // Other counts: SinCosQ30 of the heading, within its documented bound.
  const auto sc = mdptrack::fixed::HeadingSinCosQ30(1, 12);
  CHECK(std::fabs(sc.sin.raw() - 0.5 * 1073741824.0) <= mdptrack::fixed::kSinCosQ30MaxErrorLsb);
}

TEST(FixedTrig, HeadingSinCosForOtherCountsWithinDocumentedBound) {
  for (int32_t m = 12; m <= 252; m += 8) {  // 12, 20, 28, ...: none divides 256
    CHECK_FALSE(mdptrack::fixed::IsTableHeadingCount(m));
    for (int32_t k = 0; k < m; ++k) {
      const auto sc = mdptrack::fixed::HeadingSinCosQ16(k, m);
      const double th = kTwoPi * k / m;
      // 0.5 LSB rounding + the Q30 error (3 LSB of Q30 = 0.0002 LSB of Q16): 0.51 documented.
      CHECK(std::fabs(sc.sin.raw() - std::sin(th) * 65536.0) <= 0.51);
      CHECK(std::fabs(sc.cos.raw() - std::cos(th) * 65536.0) <= 0.51);
    }
  }
}

TEST(FixedTrig, SinCosQ30MaxErrorOnRandomAndEdgeAngles) {
  std::mt19937_64 rng(8);
  double max_err = 0.0;
  auto check = [&](int32_t bam) {
    const auto sc = mdptrack::fixed::SinCosQ30(Angle::FromBam32(bam));
    const double th = bam / kBamPerRad;
    const double es = std::fabs(sc.sin.raw() - std::sin(th) * 1073741824.0);
    const double ec = std::fabs(sc.cos.raw() - std::cos(th) * 1073741824.0);
    max_err = std::max(max_err, std::max(es, ec));
  };
  for (int i = 0; i < 300000; ++i) check(static_cast<int32_t>(rng()));
  for (int32_t k = 0; k < 256; ++k) {  // table points and the midpoints between them
    const uint32_t bam = static_cast<uint32_t>(k) << 24;  // wrap in uint32: no overflow
    check(static_cast<int32_t>(bam));
    check(static_cast<int32_t>(bam + (1U << 23)));
    check(static_cast<int32_t>(bam + (1U << 23) - 1));
    check(static_cast<int32_t>(bam - 1));
  }
  check(std::numeric_limits<int32_t>::min());
  check(std::numeric_limits<int32_t>::max());
  std::printf("\nsincos_q30_max_error_lsb: %.3f\n", max_err);
  // The documented bound (kSinCosQ30MaxErrorLsb = 3); the double reference adds < 1e-6 LSB.
  CHECK(max_err <= mdptrack::fixed::kSinCosQ30MaxErrorLsb);
}

TEST(FixedTrig, Atan2MaxErrorOnRandomTinyHugeAndAxes) {
  std::mt19937_64 rng(9);
  double max_err = 0.0;
  auto check = [&](int32_t y, int32_t x) {
    const double ref =
        (x == 0 && y == 0) ? 0.0 : std::atan2(static_cast<double>(y), static_cast<double>(x));
    max_err = std::max(max_err, BamError(mdptrack::fixed::Atan2(y, x), ref));
  };
  for (int i = 0; i < 200000; ++i) check(RandomRaw(rng), RandomRaw(rng));
  for (int32_t y = -12; y <= 12; ++y) {
    for (int32_t x = -12; x <= 12; ++x) check(y, x);  // tiny
  }
  const int32_t big = std::numeric_limits<int32_t>::max();
  const int32_t low = std::numeric_limits<int32_t>::min();
  const int32_t edge[] = {low, low + 1, -1, 0, 1, big - 1, big};
  for (int32_t y : edge) {
    for (int32_t x : edge) check(y, x);
  }
  std::printf("\natan2_max_error_bam32: %.3f\n", max_err);
  // Documented bound kAtan2MaxErrorBam32 = 1 (1.46e-9 rad): 0.5 rounding + CORDIC residual
  // atan(2^-33) = 0.08 BAM32; std::atan2 adds < 1e-6 BAM32.
  CHECK(max_err <= mdptrack::fixed::kAtan2MaxErrorBam32);
  CHECK(mdptrack::fixed::Atan2(0, 0) == Angle());
  CHECK(mdptrack::fixed::Atan2(0, -1) == Angle::HalfTurn());
  CHECK(mdptrack::fixed::Atan2(5, 0) == Angle::QuarterTurn());
}

TEST_GROUP(FixedSqrt){};

TEST(FixedSqrt, FloorAndFastRootsAreExact) {
  std::mt19937_64 rng(7);
  for (int i = 0; i < 20000; ++i) {
    const uint64_t n = rng() >> (rng() % 64);
    const uint64_t r = mdptrack::fixed::IsqrtFloor(n);
    // floor(sqrt(n)): r^2 <= n < (r+1)^2 = r^2 + 2r + 1 (r < 2^32: no overflow).
    CHECK(r * r <= n);
    CHECK(n - r * r <= 2 * r);
  }
  // IsqrtRoundedQ17 is round(sqrt(n) * 2^17) = IsqrtRounded(n * 2^34) (every n on the host:
  // fixed_host_test; here every 61st n, plus the ends, to stay fast under QEMU).
  for (uint32_t n = 0; n < (1U << 24); n += 61U) {
    if (mdptrack::fixed::IsqrtRoundedQ17(n) != mdptrack::fixed::IsqrtRounded(uint64_t{n} << 34)) {
      FAIL("IsqrtRoundedQ17 differs");
    }
  }
  LONGS_EQUAL(mdptrack::fixed::IsqrtRounded(uint64_t{(1U << 24) - 1} << 34),
              mdptrack::fixed::IsqrtRoundedQ17((1U << 24) - 1));
  LONGS_EQUAL(mdptrack::fixed::IsqrtRoundedQ17((1U << 24) - 1),
              mdptrack::fixed::IsqrtRoundedQ17(0xFFFFFFFFU));  // clamped
  // IsqrtFloorBelow62 is IsqrtFloor below 2^62, on random magnitudes and around squares.
  for (int i = 0; i < 20000; ++i) {
    const uint64_t root = rng() >> 33;
    const uint64_t n = (i % 2 == 0) ? (rng() >> 2) >> (rng() % 62) : root * root - (i % 4 == 1);
    CHECK(mdptrack::fixed::IsqrtFloor(n) == mdptrack::fixed::IsqrtFloorBelow62(n));
    // The unchecked form is the same in its range (n > 0).
    if (n > 0)
      CHECK(mdptrack::fixed::IsqrtFloor(n) == mdptrack::fixed::IsqrtFloorPositiveBelow62(n));
  }
  // Its one correction step assumes the scaled estimate is the floor or one above; the tightest
  // cases are the squares and their neighbours, at every normalising shift (roots from 1 to
  // 2^31 - 1, each power of two and its ends).
  for (int bits = 1; bits <= 31; ++bits) {
    const uint64_t lo = uint64_t{1} << (bits - 1);
    const uint64_t hi = (uint64_t{1} << bits) - 1U;
    for (const uint64_t root : {lo, lo + 1U, (lo + hi) / 2U, hi - 1U, hi}) {
      for (const uint64_t n : {root * root - 1U, root * root, root * root + 1U,
                               root * root + 2U * root, (root + 1U) * (root + 1U) - 1U}) {
        if (n == 0 || n >= (uint64_t{1} << 62)) continue;
        CHECK(mdptrack::fixed::IsqrtFloor(n) == mdptrack::fixed::IsqrtFloorPositiveBelow62(n));
      }
    }
  }
}

TEST(FixedSqrt, HypotMaxErrorHalfUnitWithoutOverflow) {
  std::mt19937_64 rng(11);
  double max_err = 0.0;
  auto check = [&](int32_t x, int32_t y) {
    const uint32_t h = mdptrack::fixed::Hypot(x, y);
    max_err = std::max(max_err,
                       std::fabs(h - std::hypot(static_cast<double>(x), static_cast<double>(y))));
  };
  for (int i = 0; i < 200000; ++i) check(RandomRaw(rng), RandomRaw(rng));
  const int32_t edge[] = {std::numeric_limits<int32_t>::min(), -1, 0, 1,
                          std::numeric_limits<int32_t>::max()};
  for (int32_t x : edge) {
    for (int32_t y : edge) check(x, y);
  }
  std::printf("\nhypot_max_error_units: %.6f\n", max_err);
  // Correct rounding: 0.5 unit; std::hypot on values up to 3e9 is exact to ~1e-6 units.
  CHECK(max_err <= 0.5 + 1e-6);
  LONGS_EQUAL(3037000500, mdptrack::fixed::Hypot(std::numeric_limits<int32_t>::min(),
                                                 std::numeric_limits<int32_t>::min()));
  CHECK(mdptrack::fixed::HypotQ(Q16::Max(), Q16::Max()) == Q16::Max());  // saturates
  CHECK(mdptrack::fixed::SqrtQ(Q16::FromInt(-4)) == Q16());              // defined for < 0
  LONGS_EQUAL(131072, mdptrack::fixed::SqrtQ(Q16::FromInt(4)).raw());
}
