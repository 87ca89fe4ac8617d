#include "mdptrack/tracker/command.hpp"

#include <algorithm>
#include <bit>

#include "mdptrack/fixed/rounding.hpp"
#include "mdptrack/fixed/sqrt.hpp"
#include "mdptrack/fixed/trig.hpp"

namespace mdptrack::tracker {
namespace {

/// Standard gravity, m/s^2 Q16 (9.80665 * 2^16 rounded).
constexpr fixed::Q16 kGravityM_s2 = fixed::Q16::FromRaw(642689);

// The bearing of the offset (dx, dy) mm, any int64 pair: Atan2 takes int32, so both are divided
// by the power of two that brings the larger magnitude to at most 2^30 - 1 (truncating, the same
// as halving both step by step; the angle is unchanged up to that truncation). The chase's aim,
// an offset below 2^32 plus a lead below 2^32, needs a shift of at most 3.
fixed::Angle BearingOf(int64_t dx_mm, int64_t dy_mm) {
  const uint64_t larger = std::max(fixed::Magnitude(dx_mm), fixed::Magnitude(dy_mm));
  const int32_t shift = std::max<int32_t>(0, static_cast<int32_t>(std::bit_width(larger)) - 30);
  const int64_t divisor = int64_t{1} << shift;  // shift <= 34: magnitudes are at most 2^63
  return fixed::Atan2(static_cast<int32_t>(dy_mm / divisor), static_cast<int32_t>(dx_mm / divisor));
}

}  // namespace

Command ActionKinematics(int32_t action_steps, const model::ModelParams& params,
                         int32_t heading_count) {
  Command command{};
  command.action_steps = action_steps;
  const int32_t m = heading_count > 0 ? heading_count : 1;
  command.heading_setpoint = fixed::Angle::FromHeadingIndex(action_steps, m);
  command.heading_change_rad = command.heading_setpoint.ToRadQ16();
  const int32_t step_ms = params.step_ms > 0 ? params.step_ms : 1000;
  // rad / s = rad * 1000 / step_ms, rounded to nearest.
  command.turn_rate_rad_s = fixed::Q16::FromRaw(fixed::SaturateToInt32(
      fixed::RoundDiv(int64_t{command.heading_change_rad.raw()} * 1000, step_ms)));
  // tan(bank) = u * omega / g: the angle of the vector (g, u * omega).
  const fixed::Q16 uav_speed_m_s = fixed::Q16::FromMilli(params.uav_speed_mm_s);
  command.lateral_accel_m_s2 = uav_speed_m_s * command.turn_rate_rad_s;
  command.bank_angle_rad =
      fixed::Atan2(command.lateral_accel_m_s2.raw(), kGravityM_s2.raw()).ToRadQ16();
  command.status = kStatusNone;
  command.source = CommandSource::kHoldHeading;
  return command;
}

void CommandBuilder::Init(const model::ModelParams& params, int32_t heading_count) {
  heading_count_ = heading_count > 0 ? heading_count : 1;
  loiter_radius_mm_ = params.min_turn_radius_mm > 0 ? params.min_turn_radius_mm : 1;
  uav_speed_mm_s_ = params.uav_speed_mm_s > 0 ? params.uav_speed_mm_s : 1;
  // Twice the turn of one step on the circle, u * dT / R rad, at most a quarter turn.
  const int64_t step_ms = params.step_ms > 0 ? params.step_ms : 1000;
  const fixed::Q16 lead_rad = fixed::Q16::FromRatio(2 * int64_t{params.uav_speed_mm_s} * step_ms,
                                                    int64_t{loiter_radius_mm_} * 1000);
  const fixed::Angle quarter = fixed::Angle::QuarterTurn();
  loiter_lead_ = lead_rad > quarter.ToRadQ16() ? quarter : fixed::Angle::FromRadQ16(lead_rad);
  max_steps_ = std::clamp(model::MaxActionSteps(params), int32_t{0}, (model::kMaxActions - 1) / 2);
  by_action_ = {};
  for (int32_t a = -max_steps_; a <= max_steps_; ++a) {
    by_action_[static_cast<size_t>(a + max_steps_)] = ActionKinematics(a, params, heading_count_);
  }
}

Command CommandBuilder::ForAction(int32_t action_steps, fixed::Angle heading, uint32_t status,
                                  CommandSource source) const {
  Command command = by_action_[static_cast<size_t>(
      std::clamp(action_steps, -max_steps_, max_steps_) + max_steps_)];
  command.heading_setpoint = heading + command.heading_setpoint;
  command.status = status;
  command.source = source;
  return command;
}

Command CommandBuilder::TurnTowardTarget(int32_t target_x_mm, int32_t target_y_mm,
                                         const frame::UavPose& uav, uint32_t status) const {
  return TurnToBearing(BearingOf(int64_t{target_x_mm} - uav.x_mm, int64_t{target_y_mm} - uav.y_mm),
                       uav, status, CommandSource::kTurnToTarget);
}

Command CommandBuilder::TurnToBearing(fixed::Angle bearing, const frame::UavPose& uav,
                                      uint32_t status, CommandSource source) const {
  const fixed::Angle error = bearing - uav.heading;
  const int64_t step_bam32 = (int64_t{1} << 32) / heading_count_;
  const auto steps = static_cast<int32_t>(fixed::RoundDiv(error.raw_bam32(), step_bam32));
  return ForAction(std::clamp(steps, -max_steps_, max_steps_), uav.heading, status, source);
}

Command CommandBuilder::Chase(int32_t target_x_mm, int32_t target_y_mm,
                              const frame::TargetMotion& air, const frame::UavPose& uav,
                              uint32_t status) const {
  const int64_t dx_mm = int64_t{target_x_mm} - uav.x_mm;  // |d| < 2^32
  const int64_t dy_mm = int64_t{target_y_mm} - uav.y_mm;
  const uint32_t range_mm =
      fixed::Hypot(fixed::SaturateToInt32(dx_mm), fixed::SaturateToInt32(dy_mm));
  const int64_t lead_ms = std::min<int64_t>(
      fixed::RoundDiv(int64_t{range_mm} * 1000, uav_speed_mm_s_), kChaseLeadMaxMs);
  // speed <= 2^15 m/s = 2^25 mm/s; times lead_ms <= 60000 < 2^41, so the lead < 2^32 mm and
  // each rotated product < 2^62.
  const int64_t speed_mm_s = std::max<int64_t>(air.speed_m_s.ToMilli(), 0);
  const int64_t lead_mm = fixed::RoundDiv(speed_mm_s * lead_ms, 1000);
  const fixed::SinCos<30> course = fixed::SinCosQ30(air.course);
  const int64_t aim_x_mm = dx_mm + fixed::RoundShiftRight(lead_mm * course.cos.raw(), 30);
  const int64_t aim_y_mm = dy_mm + fixed::RoundShiftRight(lead_mm * course.sin.raw(), 30);
  return TurnToBearing(BearingOf(aim_x_mm, aim_y_mm), uav, status, CommandSource::kChase);
}

Command CommandBuilder::Loiter(int32_t centre_x_mm, int32_t centre_y_mm, const frame::UavPose& uav,
                               uint32_t status) const {
  const fixed::Angle around =
      BearingOf(int64_t{uav.x_mm} - centre_x_mm, int64_t{uav.y_mm} - centre_y_mm);
  const fixed::SinCos<30> aim = fixed::SinCosQ30(around + loiter_lead_);
  const auto on_circle = [this](int32_t centre_mm, fixed::Q30 unit) {
    return fixed::SaturateToInt32(
        centre_mm + fixed::RoundShiftRight(int64_t{loiter_radius_mm_} * unit.raw(), 30));
  };
  Command command = TurnTowardTarget(on_circle(centre_x_mm, aim.cos),
                                     on_circle(centre_y_mm, aim.sin), uav, status);
  command.source = CommandSource::kLoiter;
  return command;
}

Command CommandBuilder::HoldHeading(uint32_t status, fixed::Angle heading) {
  Command command{};
  command.heading_setpoint = heading;
  command.status = status;
  command.source = CommandSource::kHoldHeading;
  return command;
}

}  // namespace mdptrack::tracker
