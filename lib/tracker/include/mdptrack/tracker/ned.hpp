#pragma once
/// The Tracker's world frame is ENU: x east, y north, headings counter-clockwise from +x
/// (east), a left turn positive (heading change, turn rate, lateral acceleration and bank).
/// PX4 and ArduPilot work in NED: x north, y east (z down), yaw clockwise from north, a right
/// turn positive (yaw rate, lateral acceleration to the right, roll right wing down). These
/// helpers convert exactly between the two (fixed point, no rounding but the heading's Q16):
///   east = x, north = y;  heading_enu = pi/2 - yaw_ned;  rate, accel, bank: sign flipped.
/// Worked example (tests/host/tracker/command_test.cpp): a UAV 100 m north and 200 m east of
/// the origin with yaw 30 degrees (NED) is at x = 200 m, y = 100 m with heading 60 degrees
/// (ENU); a left turn of one Table I action (+5.625 degrees, 0.0982 rad/s over 1 s) has the
/// ENU setpoint 65.625 degrees, i.e. the NED yaw setpoint 24.375 degrees, yaw rate
/// -0.0982 rad/s, lateral acceleration -1.18 m/s^2 and roll -6.85 degrees.
#include <cstdint>

#include "mdptrack/estimate/observation.hpp"
#include "mdptrack/fixed/angle.hpp"
#include "mdptrack/fixed/q.hpp"
#include "mdptrack/tracker/command.hpp"
#include "mdptrack/tracker/tracker.hpp"

namespace mdptrack::tracker {

/// An ENU heading (CCW from east) as a NED yaw (CW from north), and back: pi/2 - angle, exact
/// in BAM32 (the map is its own inverse).
[[nodiscard]] fixed::Angle NedYawFromEnuHeading(fixed::Angle heading_enu);
[[nodiscard]] fixed::Angle EnuHeadingFromNedYaw(fixed::Angle yaw_ned);

/// The UAV's state from NED: position north/east mm, yaw through the air (CW from north).
[[nodiscard]] OwnState OwnStateFromNed(int32_t north_mm, int32_t east_mm, fixed::Angle yaw_ned);
/// A target fix from NED (north/east mm, sigma unchanged).
[[nodiscard]] estimate::Observation ObservationFromNed(int32_t north_mm, int32_t east_mm,
                                                       int32_t sigma_mm = 0);
/// The wind from NED (the air mass's velocity north/east, mm/s).
[[nodiscard]] Wind WindFromNed(int32_t north_mm_s, int32_t east_mm_s);

/// A Command in NED terms, right turn positive.
struct NedCommand {
  fixed::Angle yaw_setpoint;      ///< CW from north (ToRadQ16: [-pi, pi)).
  fixed::Q16 yaw_rate_rad_s;      ///< Positive clockwise (right turn).
  fixed::Q16 lateral_accel_m_s2;  ///< Positive to the right.
  fixed::Q16 roll_rad;            ///< Positive right wing down.
  fixed::Q16 heading_change_rad;  ///< Yaw change over the step, positive clockwise.
};
/// The NED form of a Command (status, source and action_steps stay on the Command).
/// Negating a Q16 saturates -2^31 to 2^31 - 1; no command value reaches it.
[[nodiscard]] NedCommand ToNed(const Command& command);

}  // namespace mdptrack::tracker
