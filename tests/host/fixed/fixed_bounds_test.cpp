// Host tests of lib/fixed at the documented edges of each primitive: shifts outside [1, 62],
// zero and negative divisors, saturation at both ends of int64, magnitudes beyond INT64_MAX,
// invalid heading counts, and Abs of a non-negative value. The operands come through a
// volatile so that each call runs the compiled function (not a value folded at compile time).
#include <CppUTest/TestHarness.h>

#include <cstdint>

#include "mdptrack/fixed/angle.hpp"
#include "mdptrack/fixed/q.hpp"
#include "mdptrack/fixed/rounding.hpp"
#include "mdptrack/fixed/trig.hpp"

namespace fixed = mdptrack::fixed;

namespace {

template <typename T>
T Opaque(T value) {
  volatile T v = value;
  return v;
}

}  // namespace

TEST_GROUP(FixedBounds){};

// A shift <= 0 returns the value itself; a shift beyond 62 is 62.
TEST(FixedBounds, RoundShiftRightClampsTheShift) {
  const int64_t v = Opaque<int64_t>(-123456789012345LL);
  CHECK(fixed::RoundShiftRight(v, Opaque(0)) == v);
  CHECK(fixed::RoundShiftRight(v, Opaque(-5)) == v);
  CHECK(fixed::RoundShiftRight(fixed::kInt64Max, Opaque(70)) ==
        fixed::RoundShiftRight(fixed::kInt64Max, 62));
  LONGS_EQUAL(2, fixed::RoundShiftRight(fixed::kInt64Max, Opaque(63)));  // 2^63 / 2^62
}

// A zero denominator saturates by the numerator's sign (0 / 0 is 0); RoundDivInt32 gives 0
// for any denominator <= 0.
TEST(FixedBounds, DivisionByZeroOrNegativeDivisors) {
  CHECK(fixed::RoundDiv(Opaque<int64_t>(-5), Opaque<int64_t>(0)) == -fixed::kInt64Max);
  CHECK(fixed::RoundDiv(Opaque<int64_t>(5), Opaque<int64_t>(0)) == fixed::kInt64Max);
  CHECK(fixed::RoundDiv(Opaque<int64_t>(0), Opaque<int64_t>(0)) == 0);
  LONGS_EQUAL(0, fixed::RoundDivInt32(Opaque(7), Opaque(0)));
  LONGS_EQUAL(0, fixed::RoundDivInt32(Opaque(7), Opaque(-2)));
  LONGS_EQUAL(-4, fixed::RoundDivInt32(Opaque(-7), Opaque(2)));  // -3.5 -> -4
}

// Saturation at both ends of int64, and a magnitude beyond INT64_MAX takes the largest
// magnitude of either sign (INT64_MIN + 1 for negative: the range is symmetric).
TEST(FixedBounds, Int64SaturationAtBothEnds) {
  CHECK(fixed::SaturatingAdd64(Opaque(fixed::kInt64Min), Opaque<int64_t>(-1)) == fixed::kInt64Min);
  CHECK(fixed::SaturatingAdd64(Opaque(fixed::kInt64Max), Opaque<int64_t>(1)) == fixed::kInt64Max);
  CHECK(fixed::SaturatingAdd64(Opaque<int64_t>(-3), Opaque<int64_t>(5)) == 2);
  CHECK(fixed::ApplySign(Opaque(~uint64_t{0}), true) == -fixed::kInt64Max);
  CHECK(fixed::ApplySign(Opaque(uint64_t{1} << 63), false) == fixed::kInt64Max);
  CHECK(fixed::ApplySign(Opaque(uint64_t{7}), true) == -7);
}

// Heading counts <= 0 are invalid: heading 0 (zero angle), and no table read.
TEST(FixedBounds, InvalidHeadingCounts) {
  for (const int32_t m : {0, -64}) {
    LONGS_EQUAL(0, fixed::Angle::FromHeadingIndex(Opaque(3), Opaque(m)).raw_bam32());
    CHECK_FALSE(fixed::IsTableHeadingCount(Opaque(m)));
  }
  CHECK_FALSE(fixed::IsTableHeadingCount(Opaque(512)));  // divides no 256-entry turn
  CHECK_FALSE(fixed::IsTableHeadingCount(Opaque(7)));
  CHECK(fixed::IsTableHeadingCount(Opaque(64)));
  // Counts that do not divide 256 take SinCosQ30 of the heading, exactly.
  for (int32_t k = 0; k < 7; ++k) {
    const auto table = fixed::HeadingSinCosQ30(Opaque(k), Opaque(7));
    const auto direct = fixed::SinCosQ30(fixed::Angle::FromHeadingIndex(k, 7));
    LONGS_EQUAL(direct.sin.raw(), table.sin.raw());
    LONGS_EQUAL(direct.cos.raw(), table.cos.raw());
  }
}

TEST(FixedBounds, AbsOfNonNegativeIsItself) {
  const fixed::Q16 three = fixed::Q16::FromRaw(Opaque(3 << 16));
  LONGS_EQUAL(3 << 16, three.Abs().raw());
  LONGS_EQUAL(0, fixed::Q16::FromRaw(Opaque(0)).Abs().raw());
  LONGS_EQUAL(3 << 16, (-three).Abs().raw());
}
