#include "mdptrack/tracker/ned.hpp"

#include "mdptrack/fixed/rounding.hpp"

namespace mdptrack::tracker {
namespace {

fixed::Q16 Negated(fixed::Q16 value) {
  return fixed::Q16::FromRaw(fixed::SaturateToInt32(-int64_t{value.raw()}));
}

}  // namespace

fixed::Angle NedYawFromEnuHeading(fixed::Angle heading_enu) {
  return fixed::Angle::QuarterTurn() - heading_enu;
}

fixed::Angle EnuHeadingFromNedYaw(fixed::Angle yaw_ned) {
  return fixed::Angle::QuarterTurn() - yaw_ned;
}

OwnState OwnStateFromNed(int32_t north_mm, int32_t east_mm, fixed::Angle yaw_ned) {
  return {east_mm, north_mm, EnuHeadingFromNedYaw(yaw_ned)};
}

estimate::Observation ObservationFromNed(int32_t north_mm, int32_t east_mm, int32_t sigma_mm) {
  return {east_mm, north_mm, sigma_mm};
}

Wind WindFromNed(int32_t north_mm_s, int32_t east_mm_s) { return {east_mm_s, north_mm_s}; }

NedCommand ToNed(const Command& command) {
  NedCommand out{};
  out.yaw_setpoint = NedYawFromEnuHeading(command.heading_setpoint);
  out.yaw_rate_rad_s = Negated(command.turn_rate_rad_s);
  out.lateral_accel_m_s2 = Negated(command.lateral_accel_m_s2);
  out.roll_rad = Negated(command.bank_angle_rad);
  out.heading_change_rad = Negated(command.heading_change_rad);
  return out;
}

}  // namespace mdptrack::tracker
