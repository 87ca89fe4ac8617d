// Portable tests of the command stage (host under CppUTest, firmware under tests/firmware/unit):
// the per-action command table against the kinematics in double, the clamp, the hold-heading
// command, and the turn toward the target outside the grid, on the Table I model.
#include <cmath>
#include <cstdint>

#include "mdptrack/fixed/angle.hpp"
#include "mdptrack/model/model_params.hpp"
#include "mdptrack/tracker/command.hpp"
#include "mdptrack/tracker/ned.hpp"

// Last: CppUTest's leak-detection macros redefine new.
#include <CppUTest/TestHarness.h>

namespace {

namespace tracker = mdptrack::tracker;
using mdptrack::fixed::Angle;

constexpr double kPi = 3.14159265358979323846;
constexpr uint32_t kFlags = tracker::kStatusCourseHeld | tracker::kStatusSpeedClamped;

void CheckSameCommand(const tracker::Command& a, const tracker::Command& b) {
  LONGS_EQUAL(a.action_steps, b.action_steps);
  LONGS_EQUAL(a.heading_change_rad.raw(), b.heading_change_rad.raw());
  LONGS_EQUAL(a.turn_rate_rad_s.raw(), b.turn_rate_rad_s.raw());
  LONGS_EQUAL(a.bank_angle_rad.raw(), b.bank_angle_rad.raw());
  LONGS_EQUAL(a.heading_setpoint.raw_bam32(), b.heading_setpoint.raw_bam32());
  LONGS_EQUAL(a.lateral_accel_m_s2.raw(), b.lateral_accel_m_s2.raw());
  LONGS_EQUAL(a.status, b.status);
  CHECK(a.source == b.source);
}

}  // namespace

TEST_GROUP(CommandBuilder) {
  mdptrack::model::ModelParams params = mdptrack::model::Table1Params();
  tracker::CommandBuilder commands;
  void setup() override { commands.Init(params, params.heading_count); }
};

// Table I: 64 headings, 1 s steps, 12 m/s. Each entry is the kinematics of its action; the
// double reference is a * 2 pi / 64, / 1 s, 12 omega, atan(12 omega / g). Tolerance 1e-4 (rad,
// rad/s, m/s^2): the Q16 rounding of each quantity (1.5e-5) plus the Q16 product in the lateral
// acceleration and the bank angle's argument. The heading setpoint is the decision's heading
// plus the change, exactly in BAM32 (checked from a heading near the wrap).
TEST(CommandBuilder, TableIsTheKinematicsOfEveryAction) {
  const int32_t max_steps = mdptrack::model::MaxActionSteps(params);
  LONGS_EQUAL(2, max_steps);
  for (int32_t a = -max_steps; a <= max_steps; ++a) {
    const tracker::Command c =
        commands.ForAction(a, Angle(), kFlags, tracker::CommandSource::kRefine);
    tracker::Command expect = tracker::ActionKinematics(a, params, params.heading_count);
    expect.status = kFlags;
    expect.source = tracker::CommandSource::kRefine;
    CheckSameCommand(expect, c);
    const double heading_change = a * 2.0 * kPi / 64.0;
    const double omega = heading_change / 1.0;
    DOUBLES_EQUAL(heading_change, c.heading_change_rad.raw() / 65536.0, 1e-4);
    DOUBLES_EQUAL(omega, c.turn_rate_rad_s.raw() / 65536.0, 1e-4);
    DOUBLES_EQUAL(std::atan(12.0 * omega / 9.80665), c.bank_angle_rad.raw() / 65536.0, 1e-4);
    DOUBLES_EQUAL(12.0 * omega, c.lateral_accel_m_s2.raw() / 65536.0, 1e-4);
    LONGS_EQUAL(Angle::FromHeadingIndex(a, 64).raw_bam32(), c.heading_setpoint.raw_bam32());
    const Angle near_wrap = Angle::HalfTurn() - Angle::FromHeadingIndex(1, 64);
    const tracker::Command turned =
        commands.ForAction(a, near_wrap, kFlags, tracker::CommandSource::kRefine);
    LONGS_EQUAL(Angle::FromHeadingIndex(31 + a, 64).raw_bam32(),
                turned.heading_setpoint.raw_bam32());
    // Left and right turns are mirror images, exactly.
    const tracker::Command mirror =
        commands.ForAction(-a, Angle(), kFlags, tracker::CommandSource::kRefine);
    LONGS_EQUAL(-c.heading_change_rad.raw(), mirror.heading_change_rad.raw());
    LONGS_EQUAL(-c.turn_rate_rad_s.raw(), mirror.turn_rate_rad_s.raw());
    LONGS_EQUAL(-c.bank_angle_rad.raw(), mirror.bank_angle_rad.raw());
    LONGS_EQUAL(-c.lateral_accel_m_s2.raw(), mirror.lateral_accel_m_s2.raw());
  }
}

TEST(CommandBuilder, ActionsBeyondTheRangeAreClampedToTheEnds) {
  for (const int32_t beyond : {3, 100, 2147483647}) {
    CheckSameCommand(commands.ForAction(2, Angle(), 0, tracker::CommandSource::kLookup),
                     commands.ForAction(beyond, Angle(), 0, tracker::CommandSource::kLookup));
    CheckSameCommand(commands.ForAction(-2, Angle(), 0, tracker::CommandSource::kLookup),
                     commands.ForAction(-beyond, Angle(), 0, tracker::CommandSource::kLookup));
  }
}

TEST(CommandBuilder, HoldHeadingIsActionZeroAndNeedsNoTable) {
  const tracker::Command hold = tracker::CommandBuilder::HoldHeading(kFlags);
  CheckSameCommand(commands.ForAction(0, Angle(), kFlags, tracker::CommandSource::kHoldHeading),
                   hold);
  // The held heading is the setpoint.
  const Angle heading = Angle::FromHeadingIndex(-7, 64);
  CheckSameCommand(commands.ForAction(0, heading, kFlags, tracker::CommandSource::kHoldHeading),
                   tracker::CommandBuilder::HoldHeading(kFlags, heading));
  LONGS_EQUAL(0, hold.action_steps);
  LONGS_EQUAL(0, hold.heading_change_rad.raw());
  LONGS_EQUAL(0, hold.turn_rate_rad_s.raw());
  LONGS_EQUAL(0, hold.bank_angle_rad.raw());
  // Before Init every action is the hold-heading command.
  const tracker::CommandBuilder empty;
  CheckSameCommand(hold, empty.ForAction(2, Angle(), kFlags, tracker::CommandSource::kHoldHeading));
}

TEST(CommandBuilder, TurnTowardTargetTurnsAtMostTheLargestAction) {
  // Target at the origin, UAV 5 km east. Heading north: the target is to the left (CCW);
  // south: to the right; west: straight ahead; east: behind (the largest turn, to the right:
  // a half-turn error is -2^31 in BAM32).
  const struct {
    Angle heading;
    int32_t action;
  } cases[] = {{Angle::QuarterTurn(), 2},
               {-Angle::QuarterTurn(), -2},
               {Angle::HalfTurn(), 0},
               {Angle(), -2},
               // Heading 1/64 turn left of the bearing: one step right.
               {Angle::HalfTurn() + Angle::FromHeadingIndex(1, 64), -1}};
  for (const auto& c : cases) {
    const tracker::Command command =
        commands.TurnTowardTarget(0, 0, {5000000, 0, c.heading}, kFlags);
    LONGS_EQUAL(c.action, command.action_steps);
    LONGS_EQUAL(kFlags, command.status);
    CHECK(command.source == tracker::CommandSource::kTurnToTarget);
    CheckSameCommand(
        commands.ForAction(c.action, c.heading, kFlags, tracker::CommandSource::kTurnToTarget),
        command);
  }
  // Offsets beyond int32 (the world's opposite corners) keep the bearing: north-east.
  const tracker::Command far = commands.TurnTowardTarget(
      2147483647, 2147483647, {-2147483647 - 1, -2147483647 - 1, Angle::QuarterTurn()}, 0);
  LONGS_EQUAL(-2, far.action_steps);
}

TEST_GROUP(CommandConventions){};

namespace {

constexpr double kDegPerRad = 180.0 / kPi;

double Degrees(Angle a) { return a.ToRadQ16().raw() / 65536.0 * kDegPerRad; }

}  // namespace

// ENU, the Tracker's own frame: heading CCW from east, left turn positive. The UAV heads
// north-east (45 degrees) and turns left by one Table I action (2 pi / 64 = 5.625 degrees in
// 1 s): setpoint 50.625 degrees, turn rate 0.09817 rad/s, lateral acceleration
// 12 m/s * 0.09817 rad/s = 1.178 m/s^2 to the left, bank atan(1.178 / 9.80665) = 6.85 degrees
// left wing down. Tolerances: 1e-3 degrees and 1e-4 in rad, rad/s, m/s^2 (Q16 rounding).
TEST(CommandConventions, EnuLeftTurnIsPositive) {
  const mdptrack::model::ModelParams params = mdptrack::model::Table1Params();
  tracker::CommandBuilder commands;
  commands.Init(params, params.heading_count);
  const tracker::Command c =
      commands.ForAction(1, Angle::FromHeadingIndex(8, 64), 0, tracker::CommandSource::kLookup);
  DOUBLES_EQUAL(50.625, Degrees(c.heading_setpoint), 1e-3);
  DOUBLES_EQUAL(0.098175, c.turn_rate_rad_s.raw() / 65536.0, 1e-4);
  DOUBLES_EQUAL(1.178097, c.lateral_accel_m_s2.raw() / 65536.0, 1e-4);
  DOUBLES_EQUAL(6.8534, c.bank_angle_rad.raw() / 65536.0 * kDegPerRad, 1e-2);
  // A right turn is the mirror image.
  const tracker::Command r =
      commands.ForAction(-1, Angle::FromHeadingIndex(8, 64), 0, tracker::CommandSource::kLookup);
  DOUBLES_EQUAL(39.375, Degrees(r.heading_setpoint), 1e-3);
  CHECK(r.turn_rate_rad_s.raw() < 0 && r.lateral_accel_m_s2.raw() < 0 &&
        r.bank_angle_rad.raw() < 0);
}

// NED (PX4, ArduPilot): yaw CW from north, right turn positive. A UAV 100 m north and 200 m
// east with yaw 30 degrees is at ENU (200 m, 100 m) heading 60 degrees; the wind 3 m/s from
// the north (blowing south) and 1 m/s east is ENU (1, -3) m/s. The same left turn (+1 action)
// is, in NED, the yaw setpoint 30 - 5.625 = 24.375 degrees, yaw rate -0.09817 rad/s, lateral
// acceleration -1.178 m/s^2 and roll -6.85 degrees. Yaw 0 (north) is ENU 90 degrees, yaw 90
// (east) ENU 0, yaw 180 (south) ENU -90, yaw -90 (west) ENU 180 (-180: the BAM32 range).
TEST(CommandConventions, NedRightTurnIsPositive) {
  const Angle yaw_30 = Angle::FromHeadingIndex(1, 12);  // 30 degrees
  const tracker::OwnState own = tracker::OwnStateFromNed(100000, 200000, yaw_30);
  LONGS_EQUAL(200000, own.x_mm);
  LONGS_EQUAL(100000, own.y_mm);
  DOUBLES_EQUAL(60.0, Degrees(own.heading), 1e-3);
  const tracker::Wind wind = tracker::WindFromNed(-3000, 1000);
  LONGS_EQUAL(1000, wind.x_mm_s);
  LONGS_EQUAL(-3000, wind.y_mm_s);
  const mdptrack::estimate::Observation obs = tracker::ObservationFromNed(-5000, 7000, 2500);
  LONGS_EQUAL(7000, obs.x_mm);
  LONGS_EQUAL(-5000, obs.y_mm);
  LONGS_EQUAL(2500, obs.sigma_mm);

  const mdptrack::model::ModelParams params = mdptrack::model::Table1Params();
  tracker::CommandBuilder commands;
  commands.Init(params, params.heading_count);
  const tracker::Command c = commands.ForAction(1, own.heading, 0, tracker::CommandSource::kLookup);
  const tracker::NedCommand ned = tracker::ToNed(c);
  DOUBLES_EQUAL(24.375, Degrees(ned.yaw_setpoint), 1e-3);
  DOUBLES_EQUAL(-0.098175, ned.yaw_rate_rad_s.raw() / 65536.0, 1e-4);
  DOUBLES_EQUAL(-0.098175, ned.heading_change_rad.raw() / 65536.0, 1e-4);
  DOUBLES_EQUAL(-1.178097, ned.lateral_accel_m_s2.raw() / 65536.0, 1e-4);
  DOUBLES_EQUAL(-6.8534, ned.roll_rad.raw() / 65536.0 * kDegPerRad, 1e-2);
  // The cardinal directions, exactly.
  LONGS_EQUAL(Angle::QuarterTurn().raw_bam32(), tracker::EnuHeadingFromNedYaw(Angle()).raw_bam32());
  LONGS_EQUAL(0, tracker::EnuHeadingFromNedYaw(Angle::QuarterTurn()).raw_bam32());
  LONGS_EQUAL((-Angle::QuarterTurn()).raw_bam32(),
              tracker::EnuHeadingFromNedYaw(Angle::HalfTurn()).raw_bam32());
  LONGS_EQUAL(Angle::HalfTurn().raw_bam32(),
              tracker::EnuHeadingFromNedYaw(-Angle::QuarterTurn()).raw_bam32());
  // The map is its own inverse.
  for (int32_t k = -32; k < 32; ++k) {
    const Angle a = Angle::FromHeadingIndex(k, 64);
    LONGS_EQUAL(a.raw_bam32(),
                tracker::NedYawFromEnuHeading(tracker::EnuHeadingFromNedYaw(a)).raw_bam32());
  }
}
