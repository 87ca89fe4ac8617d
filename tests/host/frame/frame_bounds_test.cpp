// Host tests of lib/frame at the edges of its inputs: each bound of each wind component, and
// a negative ground speed (taken as 0) relative to a wind.
#include <cstdint>

#include "mdptrack/fixed/angle.hpp"
#include "mdptrack/frame/target_frame.hpp"

// CppUTest last: its leak-detector macros redefine new.
#include <CppUTest/TestHarness.h>

namespace frame = mdptrack::frame;
using mdptrack::fixed::Angle;
using mdptrack::fixed::Q16;

TEST_GROUP(FrameBounds){};

TEST(FrameBounds, EachWindComponentBoundIsChecked) {
  const int32_t max = frame::kMaxWindMmS;
  CHECK(frame::WindInRange({max, -max}));
  CHECK(frame::WindInRange({-max, max}));
  CHECK_FALSE(frame::WindInRange({max + 1, 0}));
  CHECK_FALSE(frame::WindInRange({-max - 1, 0}));
  CHECK_FALSE(frame::WindInRange({0, max + 1}));
  CHECK_FALSE(frame::WindInRange({0, -max - 1}));
}

// A negative ground speed is a target at rest: relative to a 5 m/s wind from the west it
// moves west at 5 m/s, exactly as the same target given speed 0.
TEST(FrameBounds, NegativeGroundSpeedIsZero) {
  const frame::Wind wind{5000, 0};
  const frame::TargetMotion negative{1000, 2000, Angle::QuarterTurn(), Q16::FromInt(-3)};
  const frame::TargetMotion at_rest{1000, 2000, Angle::QuarterTurn(), Q16()};
  const frame::AirRelativeMotion a = frame::RelativeToAirMass(negative, 0, wind, 0);
  const frame::AirRelativeMotion b = frame::RelativeToAirMass(at_rest, 0, wind, 0);
  LONGS_EQUAL(b.motion.speed_m_s.raw(), a.motion.speed_m_s.raw());
  LONGS_EQUAL(b.motion.course.raw_bam32(), a.motion.course.raw_bam32());
  LONGS_EQUAL(5 << 16, a.motion.speed_m_s.raw());
  LONGS_EQUAL(Angle::HalfTurn().raw_bam32(), a.motion.course.raw_bam32());
}
