// Host-only tests of lib/fixed: the integer square roots checked in 128-bit arithmetic
// (unsigned __int128 has no 32-bit target equivalent). Portable tests: fixed_test.cpp.
#include <CppUTest/TestHarness.h>

#include <cstdint>
#include <random>

#include "mdptrack/fixed/sqrt.hpp"

TEST_GROUP(FixedSqrtHost){};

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
