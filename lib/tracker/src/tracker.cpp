#include "mdptrack/tracker/tracker.hpp"

#include "mdptrack/fixed/rounding.hpp"
#include "mdptrack/fixed/sqrt.hpp"
#include "mdptrack/fixed/trig.hpp"

namespace mdptrack::tracker {
namespace {

/// Standard gravity, m/s^2 Q16 (9.80665 * 2^16 rounded).
constexpr fixed::Q16 kGravityM_s2 = fixed::Q16::FromRaw(642689);

using fixed::Clamp;

}  // namespace

TrackerConfig DefaultConfig(const model::ModelParams& params) {
  TrackerConfig config;
  config.estimator_config = estimate::DefaultConfig();
  config.estimator_config.step_ms = params.step_ms;
  config.corridor_config = refine::DefaultCorridorConfig(params);
  config.rollout_config = refine::DefaultRolloutConfig(params);
  return config;
}

const char* InitStatusName(InitStatus status) {
  switch (status) {
    case InitStatus::kOk:
      return "ok";
    case InitStatus::kEmptyTable:
      return "empty_table";
    case InitStatus::kBadEstimatorConfig:
      return "bad_estimator_config";
    case InitStatus::kStepMismatch:
      return "step_mismatch";
    case InitStatus::kBadRefineConfig:
      return "bad_refine_config";
    case InitStatus::kNoCorridorArena:
      return "no_corridor_arena";
  }
  return "unknown";
}

Tracker::Tracker()
    : kalman_(estimate::DefaultConfig()), finite_difference_(estimate::DefaultConfig()) {}

InitStatus Tracker::Init(const table::TableView& table, const TrackerConfig& config,
                         CorridorArena* corridor) {
  initialised_ = false;
  corridor_ = nullptr;
  last_ = StepInfo{};
  if (table.speed_count <= 0 || table.heading_count <= 0) return InitStatus::kEmptyTable;
  if (estimate::Validate(config.estimator_config) != estimate::ConfigStatus::kOk) {
    return InitStatus::kBadEstimatorConfig;
  }
  if (config.estimator_config.step_ms != table.params.step_ms) return InitStatus::kStepMismatch;
  const bool use_corridor = config.mode == ControllerMode::kCorridor;
  const bool rollout =
      config.mode == ControllerMode::kOnline || config.mode == ControllerMode::kRollout;
  if (use_corridor && corridor == nullptr) return InitStatus::kNoCorridorArena;
  if (use_corridor &&
      corridor->Init(table.params, config.corridor_config) != refine::CorridorStatus::kOk) {
    return InitStatus::kBadRefineConfig;
  }
  if (rollout && rollout_.Init(table.params, config.rollout_config) != refine::RolloutStatus::kOk) {
    return InitStatus::kBadRefineConfig;
  }
  if (config.steady_window_steps < 1 || config.steady_window_steps > kMaxSteadyWindow ||
      config.steady_speed_change_q16 < 0 || config.velocity_lead_steps < 0 ||
      config.velocity_lead_steps > kMaxSteadyWindow) {
    return InitStatus::kBadRefineConfig;
  }
  history_count_ = 0;
  history_next_ = 0;
  corridor_ = use_corridor ? corridor : nullptr;
  table_ = table;
  config_ = config;
  const int32_t max_steps = model::MaxActionSteps(table.params);
  for (int32_t a = -max_steps; a <= max_steps; ++a) {
    command_by_action_[static_cast<size_t>(a + max_steps)] = ComputeActionCommand(a);
  }
  kalman_ = estimate::CvKalmanFilter(config.estimator_config);
  finite_difference_ = estimate::FiniteDifferenceEstimator(config.estimator_config);
  initialised_ = true;
  return InitStatus::kOk;
}

void Tracker::ResetTarget() {
  kalman_.Reset();
  finite_difference_.Reset();
  history_count_ = 0;
  history_next_ = 0;
}

Tracker::MotionTrend Tracker::PushEstimateAndReadTrend(const estimate::TargetEstimate& target) {
  constexpr int32_t kSlots = kMaxSteadyWindow + 1;
  const MotionSample now{target.speed_m_s.raw(), target.vx_m_s.raw(), target.vy_m_s.raw()};
  history_[static_cast<size_t>(history_next_)] = now;
  history_next_ = (history_next_ + 1) % kSlots;
  if (history_count_ < kSlots) ++history_count_;
  MotionTrend trend{};
  const int32_t window = config_.steady_window_steps;
  if (history_count_ <= window) return trend;  // Not enough history yet: steady.
  const MotionSample& past =
      history_[static_cast<size_t>((history_next_ - 1 - window + 2 * kSlots) % kSlots)];
  const int64_t band = config_.steady_speed_change_q16;
  const int64_t change = int64_t{now.speed_q16} - past.speed_q16;
  if (fixed::Magnitude(change) > static_cast<uint64_t>(band)) {
    trend.accel_q16 = fixed::SaturateToInt32(fixed::RoundDiv(change, window));
  }
  // dv saturated to int32 (32768 m/s, far above any target), so each square is <= 2^62 and
  // |dv|^2 > band^2 is exact in uint64 (no square root on the per-step path).
  trend.dvx_q16 = fixed::SaturateToInt32(int64_t{now.vx_q16} - past.vx_q16);
  trend.dvy_q16 = fixed::SaturateToInt32(int64_t{now.vy_q16} - past.vy_q16);
  const uint64_t dvx = fixed::Magnitude(trend.dvx_q16);
  const uint64_t dvy = fixed::Magnitude(trend.dvy_q16);
  trend.velocity_changed =
      dvx * dvx + dvy * dvy > static_cast<uint64_t>(band) * static_cast<uint64_t>(band);
  return trend;
}

frame::TargetMotion Tracker::MotionForFrame(const estimate::TargetEstimate& target,
                                            const MotionTrend& trend, bool* led) const {
  frame::TargetMotion motion{target.x_mm, target.y_mm, target.course, target.speed_m_s};
  *led = false;
  const int32_t lead = config_.velocity_lead_steps;
  // No lead while the estimator holds the course: the velocity's direction is not trusted then.
  if (lead == 0 || !trend.velocity_changed || target.course_held) {
    return motion;
  }
  const int32_t window = config_.steady_window_steps;
  const int32_t vx = fixed::SaturateToInt32(int64_t{target.vx_m_s.raw()} +
                                            fixed::RoundDiv(int64_t{trend.dvx_q16} * lead, window));
  const int32_t vy = fixed::SaturateToInt32(int64_t{target.vy_m_s.raw()} +
                                            fixed::RoundDiv(int64_t{trend.dvy_q16} * lead, window));
  motion.speed_m_s = fixed::HypotQ(fixed::Q16::FromRaw(vx), fixed::Q16::FromRaw(vy));
  *led = true;
  const int64_t speed_mm_s = motion.speed_m_s.ToMilli();
  if (speed_mm_s > 0 && speed_mm_s >= config_.estimator_config.hold_below_speed_mm_s) {
    motion.course = fixed::Atan2(vy, vx);
  }
  return motion;
}

const estimate::TargetEstimate& Tracker::estimate() const {
  return config_.estimator == EstimatorKind::kKalman ? kalman_.estimate()
                                                     : finite_difference_.estimate();
}

estimate::EstimateStatus Tracker::StepEstimator(const estimate::Observation* observation) {
  const bool kalman = config_.estimator == EstimatorKind::kKalman;
  if (observation != nullptr) {
    const estimate::EstimateStatus status =
        kalman ? kalman_.Step(*observation) : finite_difference_.Step(*observation);
    // A refused observation leaves the estimate and the clock alone; the step still passes.
    if (status != estimate::EstimateStatus::kRejectedNotFinite &&
        status != estimate::EstimateStatus::kRejectedOutOfRange) {
      return status;
    }
    const estimate::EstimateStatus predicted =
        kalman ? kalman_.Predict() : finite_difference_.Predict();
    (void)predicted;  // The refusal is what the caller must see; the flags say the rest.
    return status;
  }
  return kalman ? kalman_.Predict() : finite_difference_.Predict();
}

Command Tracker::ComputeActionCommand(int32_t action_steps) const {
  Command command{};
  command.action_steps = action_steps;
  const int32_t m = table_.heading_count > 0 ? table_.heading_count : 1;
  command.heading_change_rad = fixed::Angle::FromHeadingIndex(action_steps, m).ToRadQ16();
  const int32_t step_ms = table_.params.step_ms > 0 ? table_.params.step_ms : 1000;
  // rad / s = rad * 1000 / step_ms, rounded to nearest.
  command.turn_rate_rad_s = fixed::Q16::FromRaw(fixed::SaturateToInt32(
      fixed::RoundDiv(int64_t{command.heading_change_rad.raw()} * 1000, step_ms)));
  // tan(bank) = u * omega / g: the angle of the vector (g, u * omega).
  const fixed::Q16 uav_speed_m_s = fixed::Q16::FromMilli(table_.params.uav_speed_mm_s);
  const fixed::Q16 lateral_m_s2 = uav_speed_m_s * command.turn_rate_rad_s;
  command.bank_angle_rad = fixed::Atan2(lateral_m_s2.raw(), kGravityM_s2.raw()).ToRadQ16();
  return command;
}

Command Tracker::MakeCommand(int32_t action_steps, uint16_t status, CommandSource source) const {
  // Actions come from the table, the refiner or TurnTowardTarget, all within +-max steps;
  // the clamp only keeps the index in range if that ever changed.
  Command command{};  // Hold heading: all zero, the only command without a valid table.
  if (initialised_) {
    const int32_t max_steps = model::MaxActionSteps(table_.params);
    const int32_t index = Clamp(action_steps, -max_steps, max_steps) + max_steps;
    command = command_by_action_[static_cast<size_t>(index)];
  }
  command.status = status;
  command.source = source;
  return command;
}

int32_t Tracker::TurnTowardTarget(const estimate::TargetEstimate& target,
                                  const OwnState& own) const {
  int64_t dx_mm = int64_t{target.x_mm} - own.x_mm;
  int64_t dy_mm = int64_t{target.y_mm} - own.y_mm;
  // Atan2 takes int32: halve both until they fit (the angle is unchanged). At most 1 pass.
  for (int i = 0;
       i < 2 && (fixed::Magnitude(dx_mm) > 0x3fffffffU || fixed::Magnitude(dy_mm) > 0x3fffffffU);
       ++i) {
    dx_mm /= 2;
    dy_mm /= 2;
  }
  const fixed::Angle bearing =
      fixed::Atan2(static_cast<int32_t>(dy_mm), static_cast<int32_t>(dx_mm));
  const fixed::Angle error = bearing - own.heading;
  const int64_t step_bam32 = (int64_t{1} << 32) / table_.heading_count;
  const auto steps = static_cast<int32_t>(fixed::RoundDiv(error.raw_bam32(), step_bam32));
  const int32_t max_steps = model::MaxActionSteps(table_.params);
  return Clamp(steps, -max_steps, max_steps);
}

Command Tracker::Update(const estimate::Observation* observation, const OwnState& own) {
  if (!initialised_) {
    return MakeCommand(0, kStatusNotInitialised, CommandSource::kHoldHeading);
  }
  uint16_t status = kStatusNone;
  last_.rollout_ran = false;  // Set again below only when the rollouts run this step.
  last_.accel_q16 = 0;
  last_.velocity_led = false;
  last_.estimate_status = StepEstimator(observation);
  switch (last_.estimate_status) {
    case estimate::EstimateStatus::kRejectedNotFinite:
    case estimate::EstimateStatus::kRejectedOutOfRange:
      status |= kStatusObservationInvalid;
      break;
    case estimate::EstimateStatus::kRejectedOutlier:
      status |= kStatusObservationRejected;
      break;
    default:
      break;
  }
  if (observation == nullptr) status |= kStatusNoObservation;

  const estimate::TargetEstimate& target = estimate();
  if (target.quality == estimate::EstimateQuality::kNone) {
    return MakeCommand(0, static_cast<uint16_t>(status | kStatusNoTarget),
                       CommandSource::kHoldHeading);
  }
  if (target.quality == estimate::EstimateQuality::kStale) status |= kStatusEstimateStale;
  if (target.course_held) status |= kStatusCourseHeld;

  // Only the online mode reads the estimate history (acceleration and lead): there every step
  // with an estimate enters it, whatever happens below; the other modes see a steady trend.
  const MotionTrend trend =
      config_.mode == ControllerMode::kOnline ? PushEstimateAndReadTrend(target) : MotionTrend{};

  const frame::UavPose pose{own.x_mm, own.y_mm, own.heading};
  const frame::TargetMotion motion = MotionForFrame(target, trend, &last_.velocity_led);
  last_.frame_state = frame::ToTargetFrame(pose, motion);
  last_.grid_state = frame::ToGridState(last_.frame_state, table_.params);
  const frame::GridState& grid = last_.grid_state;
  if (grid.speed_clamped) status |= kStatusSpeedClamped;
  if (!grid.in_grid || last_.frame_state.q16_saturated) {
    last_.lookup_action = 0;
    return MakeCommand(TurnTowardTarget(target, own),
                       static_cast<uint16_t>(status | kStatusOutsideGrid),
                       CommandSource::kTurnToTarget);
  }
  last_.lookup_action = table::Action(table_, grid.speed_index, grid.ix, grid.iy, grid.heading);
  if (config_.mode == ControllerMode::kLookup) {
    return MakeCommand(last_.lookup_action, status, CommandSource::kLookup);
  }

  const bool use_rollout =
      config_.mode == ControllerMode::kRollout || config_.mode == ControllerMode::kOnline;
  last_.rollout_ran = use_rollout;
  if (use_rollout) {
    refine::RolloutInput rollout_input;
    rollout_input.x_q16 = last_.frame_state.x_m.raw();
    rollout_input.y_q16 = last_.frame_state.y_m.raw();
    rollout_input.theta = last_.frame_state.theta;
    rollout_input.speed_q16 = last_.frame_state.speed_m_s.raw();
    rollout_input.accel_q16 = trend.accel_q16;  // 0 outside the online mode (steady trend).
    rollout_input.grid = grid;  // The frame stage's grid state, not quantised again.
    last_.accel_q16 = rollout_input.accel_q16;
    last_.rollout = rollout_.Decide(rollout_input, refine::CoarseLookup{&table::ActionOf, &table_});
    if (last_.rollout.status != refine::RolloutStatus::kOk) {
      return MakeCommand(last_.lookup_action, static_cast<uint16_t>(status | kStatusRefineFallback),
                         CommandSource::kLookup);
    }
    return MakeCommand(last_.rollout.action, status, CommandSource::kRefine);
  }

  refine::CorridorInput input;
  input.x_q16 = last_.frame_state.x_m.raw();
  input.y_q16 = last_.frame_state.y_m.raw();
  input.heading_index = grid.heading;
  input.speed_q16 = last_.frame_state.speed_m_s.raw();
  // Only kCorridor gets here, and Init() refused it without an arena; defined anyway.
  if (corridor_ == nullptr) {
    return MakeCommand(last_.lookup_action, static_cast<uint16_t>(status | kStatusRefineFallback),
                       CommandSource::kLookup);
  }
  last_.corridor = corridor_->Decide(input, refine::CoarseLookup{&table::ActionOf, &table_});
  if (last_.corridor.status != refine::CorridorStatus::kOk) {
    return MakeCommand(last_.lookup_action, static_cast<uint16_t>(status | kStatusRefineFallback),
                       CommandSource::kLookup);
  }
  return MakeCommand(last_.corridor.action, status, CommandSource::kRefine);
}

}  // namespace mdptrack::tracker
