// Portable tests of lib/frame (host under CppUTest, firmware under tests/firmware/unit): extreme
// inputs, headings around 0 / 2 pi, grid edges, speeds and invalid parameters. The random
// samples against the double (Eigen) reference are host-only: frame_host_test.cpp.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "mdptrack/frame/target_frame.hpp"
#include "mdptrack/model/model_params.hpp"

// Last: CppUTest's leak-detection macros redefine new.
#include <CppUTest/TestHarness.h>

namespace {

namespace fixed = mdptrack::fixed;
namespace frame = mdptrack::frame;

}  // namespace

TEST_GROUP(TargetFrame){};

TEST(TargetFrame, ExtremeInputsSaturateWithoutOverflow) {
  const int32_t lo = std::numeric_limits<int32_t>::min();
  const int32_t hi = std::numeric_limits<int32_t>::max();
  const int32_t corners[] = {lo, -1, 0, 1, hi};
  for (int32_t ux : corners) {
    for (int32_t ty : corners) {
      for (int32_t k = 0; k < 8; ++k) {
        const frame::UavPose uav{ux, ~ty, fixed::Angle::FromHeadingIndex(k, 8)};
        const frame::TargetMotion target{~ux, ty, fixed::Angle::FromHeadingIndex(3 * k, 8),
                                         fixed::Q16::Max()};
        const frame::TargetFrameState s = frame::ToTargetFrame(uav, target);
        const double dx = static_cast<double>(ux) - static_cast<double>(~ux);
        const double dy = static_cast<double>(~ty) - ty;
        // max(|x|, |y|) >= |d| / sqrt(2): beyond 46.4 km one component exceeds 32768 m.
        if (std::hypot(dx, dy) > 46.4e6) CHECK(s.q16_saturated);
        if (std::hypot(dx, dy) < 32.7e6) CHECK_FALSE(s.q16_saturated);
        // Anything beyond the clamp is still reported far outside every grid (> 1e9 mm).
        if (std::fabs(dx) >= 2147483647.0 || std::fabs(dy) >= 2147483647.0) {
          CHECK(std::fabs(static_cast<double>(s.x_mm)) + std::fabs(static_cast<double>(s.y_mm)) >
                1e9);
        }
      }
    }
  }
  const frame::TargetFrameState parked = frame::ToTargetFrame(
      {5000, 0, fixed::Angle()}, {0, 0, fixed::Angle(), fixed::Q16::FromInt(-3)});
  CHECK(parked.speed_m_s == fixed::Q16());  // negative speed is treated as 0
  LONGS_EQUAL(5000, parked.x_mm);
}

TEST_GROUP(GridState){};

TEST(GridState, GridEdgesAreReportedNotClampedSilently) {
  const mdptrack::model::ModelParams p = mdptrack::model::Table1Params();
  const int32_t half_x = (p.grid_vertices_x - 1) / 2;
  const int32_t edge_mm = half_x * p.cell_mm;  // the last vertex
  const int32_t half_cell = p.cell_mm / 2;
  struct Case {
    int32_t x_mm;
    int32_t y_mm;
    bool in_grid;
    int32_t ix;
  };
  const Case cases[] = {
      {0, 0, true, half_x},
      {edge_mm, 0, true, p.grid_vertices_x - 1},
      {-edge_mm, 0, true, 0},
      {edge_mm + half_cell - 1, 0, true, p.grid_vertices_x - 1},  // still nearest to the edge
      {edge_mm + half_cell, 0, false, p.grid_vertices_x - 1},     // tie rounds away: outside
      {-edge_mm - half_cell, 0, false, 0},
      {0, edge_mm + half_cell, false, half_x},
      {0, -(edge_mm + half_cell - 1), true, half_x},
  };
  for (const Case& c : cases) {
    const frame::GridState g =
        frame::ToGridState(frame::ToTargetFrame({c.x_mm, c.y_mm, fixed::Angle()},
                                                {0, 0, fixed::Angle(), fixed::Q16()}),
                           p);
    CHECK_EQUAL(c.in_grid, g.in_grid);
    LONGS_EQUAL(c.ix, g.ix);
    CHECK(g.iy >= 0 && g.iy < p.grid_vertices_y);
  }
  // A rotated target frame: target heading +y, UAV 100 m north of it is at x = +100 m.
  const frame::GridState g =
      frame::ToGridState(frame::ToTargetFrame({0, 100000, fixed::Angle::QuarterTurn()},
                                              {0, 0, fixed::Angle::QuarterTurn(), fixed::Q16()}),
                         p);
  LONGS_EQUAL(half_x + 8, g.ix);  // 100 m / 12 m = 8.33 -> 8
  LONGS_EQUAL((p.grid_vertices_y - 1) / 2, g.iy);
  LONGS_EQUAL(0, g.heading);
}

TEST(GridState, HeadingsAroundZeroAndTwoPi) {
  const mdptrack::model::ModelParams p = mdptrack::model::Table1Params();
  const int32_t step = (1 << 26);  // one heading of 64 in BAM32
  struct Case {
    int32_t heading_bam32;
    int32_t course_bam32;
    int32_t expected;
  };
  const Case cases[] = {
      {0, 0, 0},
      {step / 2 - 1, 0, 0},
      {step / 2, 0, 1},   // tie: counter-clockwise
      {-step / 2, 0, 0},  // tie at -half step: CCW is heading 0
      {-step / 2 - 1, 0, 63},
      {-1, 0, 0},  // just below 2 pi
      {0, 1, 0},   // course a hair CCW of the heading
      {std::numeric_limits<int32_t>::min(), 0, 32},
      {std::numeric_limits<int32_t>::max(), std::numeric_limits<int32_t>::min(), 0},
      {5 * step, -3 * step, 8},
      {-30 * step, 30 * step, 4},  // -60 headings == +4
  };
  for (const Case& c : cases) {
    const frame::GridState g = frame::ToGridState(
        frame::ToTargetFrame({0, 0, fixed::Angle::FromBam32(c.heading_bam32)},
                             {0, 0, fixed::Angle::FromBam32(c.course_bam32), fixed::Q16()}),
        p);
    LONGS_EQUAL(c.expected, g.heading);
  }
}

TEST(GridState, SpeedsAtZeroBetweenAndBeyondTheTable) {
  // The default set: 0..12 m/s every 1 m/s, then 14, 17, 20 m/s.
  const mdptrack::model::ModelParams p = mdptrack::model::TableWindParams();
  const int32_t last = p.target_speed_count - 1;
  LONGS_EQUAL(15, last);
  struct Case {
    int32_t speed_q16;
    int32_t index;
    bool clamped;
    bool above;  // frame::AboveTableSpeed
  };
  const Case cases[] = {
      {0, 0, false, false},
      {-1, 0, true, false},
      {32767, 0, false, false},  // 0.49998 m/s
      {32768, 0, false, false},  // 0.5 m/s exactly: tie, lower speed
      {32769, 1, false, false},
      {32794, 1, false, false},  // 0.5004 m/s: nearer 1 m/s (compared exactly, not in whole mm/s)
      {fixed::Q16::FromMilli(6400).raw(), 6, false, false},
      {12 << 16, 12, false, false},
      {(12 << 16) + 1, 12, false, false},
      {13 << 16, 12, false, false},  // tie between 12 and 14 m/s: the slower, as before 14 existed
      {(13 << 16) + 1, 13, false, false},
      {fixed::Q16::FromMilli(15500).raw(), 13, false, false},  // tie between 14 and 17 m/s
      {fixed::Q16::FromMilli(15501).raw(), 14, false, false},
      {fixed::Q16::FromMilli(18500).raw(), 14, false, false},  // tie between 17 and 20 m/s
      {20 << 16, last, false, false},
      {(20 << 16) + 1, last, true, true},
      {40 << 16, last, true, true},
      {fixed::Q16::Max().raw(), last, true, true},
      {fixed::Q16::Min().raw(), 0, true, false},
  };
  for (const Case& c : cases) {
    const frame::SpeedIndex s = frame::NearestSpeedIndex(fixed::Q16::FromRaw(c.speed_q16), p);
    LONGS_EQUAL(c.index, s.index);
    CHECK_EQUAL(c.clamped, s.clamped);
    CHECK_EQUAL(c.above, frame::AboveTableSpeed(fixed::Q16::FromRaw(c.speed_q16), p));
  }
  // An empty table serves no speed, and none is above it.
  mdptrack::model::ModelParams empty = p;
  empty.target_speed_count = 0;
  CHECK_FALSE(frame::AboveTableSpeed(fixed::Q16::FromInt(30), empty));
  // Through ToGridState with a Q16 speed.
  const frame::GridState g = frame::ToGridState(
      frame::ToTargetFrame({0, 0, fixed::Angle()}, {0, 0, fixed::Angle(), fixed::Q16::FromInt(30)}),
      p);
  LONGS_EQUAL(last, g.speed_index);
  CHECK(g.speed_clamped);
}

TEST(GridState, InvalidParamsGiveDefinedResults) {
  mdptrack::model::ModelParams p = mdptrack::model::Table1Params();
  p.cell_mm = 0;
  p.heading_count = 0;
  p.target_speed_count = 0;
  p.grid_vertices_x = -5;
  const frame::GridState g = frame::ToGridState(
      frame::ToTargetFrame({1000, 0, fixed::Angle()}, {0, 0, fixed::Angle(), fixed::Q16()}), p);
  CHECK_FALSE(g.in_grid);
  LONGS_EQUAL(0, g.heading);
  LONGS_EQUAL(0, g.speed_index);
  CHECK(g.speed_clamped);
  p = mdptrack::model::Table1Params();
  p.target_speed_count = 1000;  // beyond kMaxTargetSpeeds: clamped, no out-of-range read
  const frame::GridState g2 = frame::ToGridState(
      frame::ToTargetFrame({0, 0, fixed::Angle()}, {0, 0, fixed::Angle(), fixed::Q16::FromInt(5)}),
      p);
  CHECK(g2.speed_index < mdptrack::model::kMaxTargetSpeeds);
  // A grid beyond kMaxGridVertices on either axis is clamped to it: a UAV 10 km out on each
  // axis (beyond the clamped grid's 6.1 km half extent) is outside, at the last vertex.
  for (const bool along_x : {true, false}) {
    p = mdptrack::model::Table1Params();
    (along_x ? p.grid_vertices_x : p.grid_vertices_y) = 5001;
    const frame::GridState g3 =
        frame::ToGridState(frame::ToTargetFrame({10000000, 10000000, fixed::Angle()},
                                                {0, 0, fixed::Angle(), fixed::Q16()}),
                           p);
    CHECK_FALSE(g3.in_grid);
    LONGS_EQUAL(along_x ? mdptrack::model::kMaxGridVertices - 1 : p.grid_vertices_x - 1, g3.ix);
    LONGS_EQUAL(along_x ? p.grid_vertices_y - 1 : mdptrack::model::kMaxGridVertices - 1, g3.iy);
  }
}

TEST_GROUP(AirRelativeMotion){};

// Still air changes nothing, bit for bit: position, course, speed, acceleration.
TEST(AirRelativeMotion, ZeroWindIsTheGroundMotionUnchanged) {
  const frame::TargetMotion ground{1234567, -7654321, fixed::Angle::FromBam32(123456789),
                                   fixed::Q16::FromRaw(654321)};
  const frame::AirRelativeMotion air = frame::RelativeToAirMass(ground, -4321, {0, 0}, 1500);
  LONGS_EQUAL(ground.x_mm, air.motion.x_mm);
  LONGS_EQUAL(ground.y_mm, air.motion.y_mm);
  LONGS_EQUAL(ground.course.raw_bam32(), air.motion.course.raw_bam32());
  LONGS_EQUAL(ground.speed_m_s.raw(), air.motion.speed_m_s.raw());
  LONGS_EQUAL(-4321, air.accel_q16);
  CHECK_FALSE(air.course_kept);
}

// A worked example: a target driving east at 10 m/s under a 6 m/s wind blowing toward the
// north. Through the air it moves at (10, -6) m/s: speed sqrt(136) = 11.6619 m/s, course
// atan2(-6, 10) = -0.5404 rad (30.96 degrees right of east); an acceleration of 1 m/s^2 along
// its course is cos(0.5404) = 0.8575 m/s^2 along the relative course. Tolerances: 3 LSB of Q16
// for the speed and the acceleration (the velocity components' roundings), 1e-5 rad for the
// course (those LSBs over 11.7 m/s, plus the CORDIC's 1.5e-9 rad).
TEST(AirRelativeMotion, WorkedExampleCrossWind) {
  const frame::TargetMotion ground{5000, 7000, fixed::Angle(), fixed::Q16::FromInt(10)};
  const frame::AirRelativeMotion air =
      frame::RelativeToAirMass(ground, fixed::Q16::FromInt(1).raw(), {0, 6000}, 1500);
  LONGS_EQUAL(5000, air.motion.x_mm);
  LONGS_EQUAL(7000, air.motion.y_mm);
  DOUBLES_EQUAL(11.661904, air.motion.speed_m_s.raw() / 65536.0, 3.0 / 65536.0);
  const double course_rad =
      air.motion.course.raw_bam32() * (2.0 * 3.14159265358979323846) / 4294967296.0;
  DOUBLES_EQUAL(-0.5404195, course_rad, 1e-5);
  DOUBLES_EQUAL(0.8574929, air.accel_q16 / 65536.0, 3.0 / 65536.0);
  CHECK_FALSE(air.course_kept);
  // A wind from behind at the target's own speed: it stands still in the air; the course
  // below the floor is the ground course, the projection of the acceleration is all of it.
  const frame::AirRelativeMotion drifting =
      frame::RelativeToAirMass(ground, fixed::Q16::FromInt(1).raw(), {10000, 0}, 1500);
  LONGS_EQUAL(0, drifting.motion.speed_m_s.raw());
  CHECK(drifting.course_kept);
  LONGS_EQUAL(0, drifting.motion.course.raw_bam32());
  LONGS_EQUAL(65536, drifting.accel_q16);
  // A head wind: faster through the air, same course.
  const frame::AirRelativeMotion head = frame::RelativeToAirMass(ground, 0, {-8000, 0}, 1500);
  LONGS_EQUAL(18 * 65536, head.motion.speed_m_s.raw());
  LONGS_EQUAL(0, head.motion.course.raw_bam32());
}

TEST(AirRelativeMotion, WindRangeIsChecked) {
  CHECK(frame::WindInRange({frame::kMaxWindMmS, -frame::kMaxWindMmS}));
  CHECK_FALSE(frame::WindInRange({frame::kMaxWindMmS + 1, 0}));
  CHECK_FALSE(frame::WindInRange({0, -frame::kMaxWindMmS - 1}));
  CHECK_FALSE(frame::WindInRange({std::numeric_limits<int32_t>::min(), 0}));
  // Outside the range the components are clamped: still a defined motion.
  const frame::TargetMotion ground{0, 0, fixed::Angle(), fixed::Q16::FromInt(5)};
  const frame::AirRelativeMotion air =
      frame::RelativeToAirMass(ground, 0, {std::numeric_limits<int32_t>::max(), 0}, 1500);
  LONGS_EQUAL(95 * 65536, air.motion.speed_m_s.raw());
}
