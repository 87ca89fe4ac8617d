#pragma once
/// The command stage: an action (a heading change in heading steps) becomes the autopilot's
/// Command (heading change, heading setpoint, turn rate, lateral acceleration, bank angle), plus
/// the two commands that need no decision: hold heading, and turn toward the target when the UAV is
/// outside the grid.
#include <array>
#include <cstdint>

#include "mdptrack/fixed/angle.hpp"
#include "mdptrack/fixed/q.hpp"
#include "mdptrack/frame/target_frame.hpp"
#include "mdptrack/model/model_params.hpp"

namespace mdptrack::tracker {

/// Bits of Command::status. Several may be set.
enum StatusFlag : uint32_t {
  kStatusNone = 0,
  kStatusNotInitialised = 1U << 0,       ///< Init() has not succeeded: heading held.
  kStatusNoTarget = 1U << 1,             ///< No target estimate yet: heading held.
  kStatusNoObservation = 1U << 2,        ///< No observation this step: predicted (dropout).
  kStatusObservationInvalid = 1U << 3,   ///< Observation NaN/inf/out of range: ignored.
  kStatusObservationRejected = 1U << 4,  ///< Observation outside the estimator's gate.
  kStatusEstimateStale = 1U << 5,        ///< Too many missed steps: target frozen (loiter).
  kStatusCourseHeld = 1U << 6,           ///< Slow or new target: the frame's course is held.
  kStatusSpeedClamped = 1U << 7,         ///< Target speed beyond the table: nearest used.
  kStatusOutsideGrid = 1U << 8,          ///< Outside the coarse grid: turning toward target.
  kStatusRefineFallback = 1U << 9,       ///< Refinement did not run: lookup action used.
  /// The call fell between two decision instants: its observation was fused and the command
  /// in force is returned.
  kStatusBetweenDecisions = 1U << 10,
  /// More than one decision step passed since the last call: the estimate was predicted
  /// across the gap.
  kStatusGapPredicted = 1U << 11,
  /// time_us was not after the last call's: the estimate is untouched, the command in force
  /// is returned.
  kStatusTimeNotIncreasing = 1U << 12,
  /// No observation for TrackerConfig::lost_after_ms: loitering around the last estimate.
  kStatusTargetLost = 1U << 13,
  /// The target's speed relative to the air mass is above the table's top speed: chasing.
  kStatusAboveTableSpeed = 1U << 14,
  /// The wind was beyond frame::kMaxWindMmS: ignored (still air assumed).
  kStatusWindInvalid = 1U << 15,
  /// The own state was missing, NaN, inf or out of range (C ABI): heading held.
  kStatusOwnStateInvalid = 1U << 16,
};

/// Where the command's action came from.
enum class CommandSource : uint8_t {
  kHoldHeading = 0,   ///< No usable estimate (or not initialised).
  kLookup = 1,        ///< The coarse table.
  kRefine = 2,        ///< The online refinement.
  kTurnToTarget = 3,  ///< Outside the coarse grid.
  kLoiter = 4,        ///< The target is lost: loitering around its last estimate.
  kChase = 5,         ///< Above the table's top speed: lead pursuit (CommandBuilder::Chase).
};

/// The chase's longest lead time, ms: CommandBuilder::Chase predicts the target at most this
/// far ahead (it bounds the aim point; a minute covers any range the grid holds).
inline constexpr int32_t kChaseLeadMaxMs = 60000;

/// One step's guidance output.
struct Command {
  /// Heading change over the next step in heading steps of 2 pi / heading_count, in
  /// [-(action_count - 1) / 2, +(action_count - 1) / 2]; positive is counter-clockwise.
  int32_t action_steps;
  /// The same as an angle, rad Q16 (action_steps * 2 pi / heading_count, rounded).
  fixed::Q16 heading_change_rad;
  /// Equivalent constant turn rate over the step, rad/s Q16 (heading change / step).
  fixed::Q16 turn_rate_rad_s;
  /// Coordinated-turn bank angle atan(u * turn_rate / g), rad Q16, positive for a left
  /// (counter-clockwise) turn; for the autopilot's lateral loop.
  fixed::Q16 bank_angle_rad;
  /// The heading through the air to reach by the end of the step: the own heading of the
  /// decision plus the heading change (exact BAM32), CCW from world +x.
  fixed::Angle heading_setpoint;
  /// Lateral acceleration u * turn_rate, m/s^2 Q16 (rounded), positive to the left.
  fixed::Q16 lateral_accel_m_s2;
  uint32_t status;  ///< StatusFlag bits.
  CommandSource source;
};

/// The kinematics of one action: action_steps, heading change (exact BAM32 heading, rounded to
/// Q16), turn rate (heading change * 1000 / step_ms, rounded), lateral acceleration (u * turn
/// rate, u = uav_speed_mm_s) and bank angle (atan2(u * turn rate, g), g = 9.80665 m/s^2);
/// heading_setpoint is the change itself (the setpoint from heading 0), status 0, source
/// kHoldHeading. A non-positive heading_count counts as 1 and step_ms as 1000, so the result
/// is defined for any params.
[[nodiscard]] Command ActionKinematics(int32_t action_steps, const model::ModelParams& params,
                                       int32_t heading_count);

/// The per-action command table of one model; the per-step path does no trigonometry.
class CommandBuilder {
 public:
  /// Tabulates ActionKinematics of every action -MaxActionSteps(params)..+MaxActionSteps(params)
  /// (at most model::kMaxActions); heading_count is the table's, > 0.
  void Init(const model::ModelParams& params, int32_t heading_count);

  /// The command of `action_steps`, clamped to +-MaxActionSteps (every caller's action is in
  /// range; the clamp only keeps the index valid), with `status` and `source`; the heading
  /// setpoint is `heading` plus the change. Before Init() every action is the hold-heading
  /// command.
  [[nodiscard]] Command ForAction(int32_t action_steps, fixed::Angle heading, uint32_t status,
                                  CommandSource source) const;

  /// Outside the grid: the action nearest the bearing error from `uav` to the target
  /// position (world mm), clamped to +-MaxActionSteps (the largest turn that does not
  /// overshoot the bearing), source kTurnToTarget. Needs Init().
  [[nodiscard]] Command TurnTowardTarget(int32_t target_x_mm, int32_t target_y_mm,
                                         const frame::UavPose& uav, uint32_t status) const;

  /// The target is lost: loiter counter-clockwise on the circle of the model's minimum turn
  /// radius around (centre_x_mm, centre_y_mm): the TurnTowardTarget action toward the point
  /// of the circle a lead angle (twice the turn of one step at the airspeed on that circle,
  /// at most a quarter turn) ahead of the UAV's own angle around the centre. From far away
  /// that point lies on the near side of the circle, so the UAV flies to it and then along
  /// it. Source kLoiter. Needs Init().
  [[nodiscard]] Command Loiter(int32_t centre_x_mm, int32_t centre_y_mm, const frame::UavPose& uav,
                               uint32_t status) const;

  /// The target's speed relative to the air mass is above the table's top speed: lead
  /// pursuit in the air mass. The aim point is the target's position (target_x_mm,
  /// target_y_mm, world mm) plus its air-relative velocity (`air`: course and speed, m/s Q16)
  /// times a lead time tau = range / airspeed (the time the UAV needs to fly the present
  /// range, rounded to ms), at most kChaseLeadMaxMs; the command is the TurnTowardTarget action
  /// toward that point, source kChase. The offsets seen from the UAV are the same in the world
  /// and in the air mass at one instant, so no wind enters. Needs Init().
  [[nodiscard]] Command Chase(int32_t target_x_mm, int32_t target_y_mm,
                              const frame::TargetMotion& air, const frame::UavPose& uav,
                              uint32_t status) const;

  /// Action 0, all zero but `status` and the heading setpoint (`heading`), source
  /// kHoldHeading: the only command that needs no table (the same as ForAction(0, heading,
  /// ...) of any model, whose action 0 changes nothing).
  [[nodiscard]] static Command HoldHeading(uint32_t status, fixed::Angle heading = {});

 private:
  int32_t heading_count_ = 1;
  int32_t max_steps_ = 0;
  int32_t loiter_radius_mm_ = 0;
  int32_t uav_speed_mm_s_ = 1;

  /// The action nearest the bearing error from the UAV's heading to `bearing`, clamped to
  /// +-MaxActionSteps, with `status` and `source`.
  [[nodiscard]] Command TurnToBearing(fixed::Angle bearing, const frame::UavPose& uav,
                                      uint32_t status, CommandSource source) const;
  fixed::Angle loiter_lead_;
  /// ActionKinematics at index action + max_steps_; all zero (= action 0) before Init().
  std::array<Command, model::kMaxActions> by_action_{};
};

}  // namespace mdptrack::tracker
