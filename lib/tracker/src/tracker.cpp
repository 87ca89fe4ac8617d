#include "mdptrack/tracker/tracker.hpp"

namespace mdptrack::tracker {
namespace {

/// What a mode asks of the stages.
struct ModeStages {
  bool known;
  DecisionEngine engine;
  estimate::MotionTrendUse trend;
};

constexpr ModeStages StagesOf(ControllerMode mode) {
  switch (mode) {
    case ControllerMode::kOnline:
      return {true, DecisionEngine::kRollout, estimate::MotionTrendUse::kOn};
    case ControllerMode::kLookup:
      return {true, DecisionEngine::kLookup, estimate::MotionTrendUse::kOff};
    case ControllerMode::kCorridor:
      return {true, DecisionEngine::kCorridor, estimate::MotionTrendUse::kOff};
    case ControllerMode::kRollout:
      return {true, DecisionEngine::kRollout, estimate::MotionTrendUse::kOff};
  }
  return {false, DecisionEngine::kNone, estimate::MotionTrendUse::kOff};
}

constexpr InitStatus FromMotion(estimate::MotionEstimatorStatus status) {
  switch (status) {
    case estimate::MotionEstimatorStatus::kOk:
      return InitStatus::kOk;
    case estimate::MotionEstimatorStatus::kBadEstimatorKind:
      return InitStatus::kBadEstimatorKind;
    case estimate::MotionEstimatorStatus::kBadEstimatorConfig:
      return InitStatus::kBadEstimatorConfig;
    case estimate::MotionEstimatorStatus::kBadTrendConfig:
      return InitStatus::kBadMotionConfig;
  }
  return InitStatus::kBadMotionConfig;
}

constexpr InitStatus FromDecision(DecisionStatus status) {
  switch (status) {
    case DecisionStatus::kOk:
      return InitStatus::kOk;
    case DecisionStatus::kBadEngine:
      return InitStatus::kBadControllerMode;
    case DecisionStatus::kNoCorridorArena:
      return InitStatus::kNoCorridorArena;
    case DecisionStatus::kBadCorridorConfig:
      return InitStatus::kBadCorridorConfig;
    case DecisionStatus::kBadRolloutConfig:
      return InitStatus::kBadRolloutConfig;
  }
  return InitStatus::kBadControllerMode;
}

/// The flags the estimator's step raises.
uint32_t EstimateFlags(estimate::EstimateStatus status, bool has_observation) {
  uint32_t flags = has_observation ? kStatusNone : kStatusNoObservation;
  switch (status) {
    case estimate::EstimateStatus::kRejectedNotFinite:
    case estimate::EstimateStatus::kRejectedOutOfRange:
      flags |= kStatusObservationInvalid;
      break;
    case estimate::EstimateStatus::kRejectedOutlier:
      flags |= kStatusObservationRejected;
      break;
    default:
      break;
  }
  return flags;
}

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
    case InitStatus::kBadCorridorConfig:
      return "bad_corridor_config";
    case InitStatus::kNoCorridorArena:
      return "no_corridor_arena";
    case InitStatus::kBadRolloutConfig:
      return "bad_rollout_config";
    case InitStatus::kBadMotionConfig:
      return "bad_motion_config";
    case InitStatus::kBadEstimatorKind:
      return "bad_estimator_kind";
    case InitStatus::kBadControllerMode:
      return "bad_controller_mode";
  }
  return "unknown";
}

InitStatus Tracker::Init(const table::TableView& table, const TrackerConfig& config,
                         CorridorArena* corridor) {
  initialised_ = false;
  last_ = StepInfo{};
  if (table.speed_count <= 0 || table.heading_count <= 0) return InitStatus::kEmptyTable;
  const ModeStages stages = StagesOf(config.mode);
  if (!stages.known) return InitStatus::kBadControllerMode;
  const InitStatus motion = FromMotion(
      motion_.Init(config.estimator, config.estimator_config, config.motion_trend, stages.trend));
  if (motion != InitStatus::kOk) return motion;
  if (config.estimator_config.step_ms != table.params.step_ms) return InitStatus::kStepMismatch;
  const InitStatus decision = FromDecision(
      decider_.Init(table, stages.engine, config.corridor_config, config.rollout_config, corridor));
  if (decision != InitStatus::kOk) return decision;
  commands_.Init(table.params, table.heading_count);
  config_ = config;
  initialised_ = true;
  return InitStatus::kOk;
}

void Tracker::ResetTarget() { motion_.Reset(); }

Command Tracker::Update(const UpdateInput& input) {
  const OwnState& own = input.own;
  if (!initialised_) return CommandBuilder::HoldHeading(kStatusNotInitialised, own.heading);
  const estimate::Observation* const observation = input.observation;
  // Every field is rewritten (field by field: StepInfo{} would be a temporary on the stack).
  const estimate::MotionStep step = motion_.Step(observation);
  last_.estimate_status = step.estimate_status;
  last_.motion = step.motion;
  last_.air = frame::AirRelativeMotion{};
  last_.frame_state = frame::TargetFrameState{};
  last_.grid_state = frame::GridState{};
  last_.decision.Reset();
  uint32_t status = EstimateFlags(step.estimate_status, observation != nullptr);
  frame::Wind wind{0, 0};
  if (input.wind != nullptr) {
    if (frame::WindInRange(*input.wind)) {
      wind = *input.wind;
    } else {
      status |= kStatusWindInvalid;
    }
  }
  const estimate::GroundMotion& motion = last_.motion;
  if (motion.quality == estimate::EstimateQuality::kNone) {
    return CommandBuilder::HoldHeading(status | kStatusNoTarget, own.heading);
  }
  if (motion.quality == estimate::EstimateQuality::kStale) status |= kStatusEstimateStale;
  if (motion.course_held) status |= kStatusCourseHeld;

  // A velocity the estimator does not know yet (one fix) is not turned into -wind.
  const frame::TargetMotion ground{motion.x_mm, motion.y_mm, motion.course, motion.speed_m_s};
  last_.air = motion.quality == estimate::EstimateQuality::kPositionOnly
                  ? frame::AirRelativeMotion{ground, motion.accel_q16, false}
                  : frame::RelativeToAirMass(ground, motion.accel_q16, wind,
                                             config_.estimator_config.hold_below_speed_mm_s);
  const frame::UavPose pose{own.x_mm, own.y_mm, own.heading};
  const frame::AirRelativeMotion& air = last_.air;
  last_.frame_state = frame::ToTargetFrame(pose, air.motion);
  last_.grid_state = frame::ToGridState(last_.frame_state, decider_.table().params);
  if (last_.grid_state.speed_clamped) status |= kStatusSpeedClamped;
  if (!last_.grid_state.in_grid || last_.frame_state.q16_saturated) {
    return commands_.TurnTowardTarget(motion.x_mm, motion.y_mm, pose, status | kStatusOutsideGrid);
  }

  decider_.Decide(last_.frame_state, last_.grid_state, air.accel_q16, &last_.decision);
  const Decision& decision = last_.decision;
  if (decision.fell_back()) status |= kStatusRefineFallback;
  return commands_.ForAction(decision.action(), own.heading, status,
                             decision.refined() ? CommandSource::kRefine : CommandSource::kLookup);
}

}  // namespace mdptrack::tracker
