// The shim's canary: two deliberately failing checks and one passing test. fw.unit.canary
// (WILL_FAIL) proves a failing check fails the image; fw.unit.canary_report proves the
// failure lines name the expression and values, that a failed check ends its test, and that
// the summary counts it.
#include <CppUTest/TestHarness.h>

#include <cstdio>

namespace {
// Not a constant the compiler could fold into a static_assert-like warning.
volatile int g_two = 2;
}  // namespace

TEST_GROUP(Canary){};

TEST(Canary, FailingCheckEndsTheTest) {
  const int two = g_two;
  CHECK(two + 2 == 5);
  std::printf("canary: still running after a failed check\n");
}

TEST(Canary, FailingLongsEqualShowsBothValues) {
  const int two = g_two;
  LONGS_EQUAL(5, two + 2);
}

TEST(Canary, PassingTestStillRuns) {
  const int two = g_two;
  LONGS_EQUAL(4, two + 2);
}
