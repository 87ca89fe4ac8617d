// Host-only tests of lib/fixed: the integer square roots checked in 128-bit arithmetic
// (unsigned __int128 has no 32-bit target equivalent). Portable tests: fixed_test.cpp.
#include <CppUTest/TestHarness.h>

#include <cstdint>
#include <cstdlib>
#include <random>
#include <string>

#include "mdptrack/fixed/decimal.hpp"
#include "mdptrack/fixed/sqrt.hpp"

TEST_GROUP(FixedSqrtHost){};

// IsqrtRoundedQ17 is round(sqrt(n) * 2^17), r^2 - r < n 2^34 <= r^2 + r, for every n of its
// range: its single correction step (one up or one down) relies on it.
TEST(FixedSqrtHost, IsqrtRoundedQ17IsTheRoundedRootForEveryN) {
  for (uint32_t n = 1; n < (1U << 24); ++n) {
    const uint64_t r = mdptrack::fixed::IsqrtRoundedQ17(n);
    const uint64_t big_n = uint64_t{n} << 34;
    if (big_n <= r * r - r || big_n > r * r + r) FAIL("IsqrtRoundedQ17 is not the rounded root");
  }
}

TEST(FixedSqrtHost, IsqrtFloorAndRoundedAreExact) {
  std::mt19937_64 rng(10);
  auto check = [](uint64_t n) {
    const uint64_t r = mdptrack::fixed::IsqrtFloor(n);
    CHECK(static_cast<unsigned __int128>(r) * r <= n);
    CHECK(static_cast<unsigned __int128>(r + 1) * (r + 1) > n);
    const uint64_t rr = mdptrack::fixed::IsqrtRounded(n);
    // |rr - sqrt(n)| <= 1/2  <=>  (2 rr - 1)^2 <= 4 n <= (2 rr + 1)^2.
    const unsigned __int128 four_n = static_cast<unsigned __int128>(n) * 4;
    const unsigned __int128 lo = rr == 0 ? 0 : static_cast<unsigned __int128>(2 * rr - 1);
    CHECK(lo * lo <= four_n);
    CHECK(static_cast<unsigned __int128>(2 * rr + 1) * (2 * rr + 1) >= four_n);
  };
  for (int i = 0; i < 200000; ++i) {
    const uint64_t n = rng() >> (rng() % 64);
    check(n);
  }
  for (uint64_t s = 0; s < 70000; s += 7) {  // perfect squares and neighbours
    check(s * s);
    check(s * s + 1);
    if (s > 0) check(s * s - 1);
  }
  check(0);
  check(~uint64_t{0});
  check(~uint64_t{0} - 1);
}

TEST_GROUP(FixedDecimal){};

// The exact decimal of a Q16 value: long double (64-bit mantissa on the host) holds every
// Q16 value and every 16-digit decimal of one exactly, so the text must read back as the value.
TEST(FixedDecimal, EveryQ16ReadsBackExactlyAndTheEdgesAreSpelledOut) {
  char buf[mdptrack::fixed::kQ16DecimalMaxBytes];
  const auto text = [&](int32_t v) {
    const size_t n = mdptrack::fixed::FormatQ16Decimal(v, buf, sizeof buf);
    return std::string(buf, n);
  };
  STRCMP_EQUAL("0.0", text(0).c_str());
  STRCMP_EQUAL("1.0", text(65536).c_str());
  STRCMP_EQUAL("-0.0000152587890625", text(-1).c_str());
  STRCMP_EQUAL("32767.9999847412109375", text(INT32_MAX).c_str());
  STRCMP_EQUAL("-32768.0", text(INT32_MIN).c_str());
  STRCMP_EQUAL("0.19635009765625", text(12868).c_str());  // 2 actions of 2 pi / 64
  // Only leading zeros of the integer part are dropped.
  STRCMP_EQUAL("100.5", text(100 * 65536 + 32768).c_str());
  STRCMP_EQUAL("-7.25", text(-(7 * 65536 + 16384)).c_str());
  std::mt19937 rng(5);
  for (int i = 0; i < 20000; ++i) {
    const auto v = static_cast<int32_t>(rng());
    const std::string s = text(v);
    CHECK(s.size() <= mdptrack::fixed::kQ16DecimalMaxBytes);
    CHECK(std::strtold(s.c_str(), nullptr) == static_cast<long double>(v) / 65536.0L);
  }
  LONGS_EQUAL(0,
              mdptrack::fixed::FormatQ16Decimal(1, buf, mdptrack::fixed::kQ16DecimalMaxBytes - 1));
  LONGS_EQUAL(0, mdptrack::fixed::FormatQ16Decimal(1, nullptr, sizeof buf));
}
