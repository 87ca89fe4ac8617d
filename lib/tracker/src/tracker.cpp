#include "mdptrack/tracker/tracker.hpp"

#include <algorithm>
#include <cstddef>

#include "mdptrack/fixed/rounding.hpp"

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
    default:  // MotionEstimator::Init returns only the values above.
      return InitStatus::kBadMotionConfig;
  }
}

// Every known mode has an engine, so the decision stage never refuses the engine of a mode
// that Init() let through (kBadEngine cannot come back from it).
static_assert(StagesOf(ControllerMode::kOnline).engine != DecisionEngine::kNone &&
              StagesOf(ControllerMode::kLookup).engine != DecisionEngine::kNone &&
              StagesOf(ControllerMode::kCorridor).engine != DecisionEngine::kNone &&
              StagesOf(ControllerMode::kRollout).engine != DecisionEngine::kNone);

/// The InitStatus of each DecisionStatus, indexed by its value (kBadEngine's is the mode's,
/// for completeness: it cannot occur, above).
constexpr InitStatus kFromDecision[] = {
    InitStatus::kOk, InitStatus::kBadControllerMode, InitStatus::kNoCorridorArena,
    InitStatus::kBadCorridorConfig, InitStatus::kBadRolloutConfig};
static_assert(static_cast<int>(DecisionStatus::kOk) == 0 &&
              static_cast<int>(DecisionStatus::kBadEngine) == 1 &&
              static_cast<int>(DecisionStatus::kNoCorridorArena) == 2 &&
              static_cast<int>(DecisionStatus::kBadCorridorConfig) == 3 &&
              static_cast<int>(DecisionStatus::kBadRolloutConfig) == 4 &&
              sizeof kFromDecision / sizeof kFromDecision[0] == 5);

constexpr InitStatus FromDecision(DecisionStatus status) {
  return kFromDecision[static_cast<size_t>(status)];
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

/// The estimator took the observation (the target was seen at this time).
constexpr bool Accepted(estimate::EstimateStatus status) {
  return status == estimate::EstimateStatus::kInitialised ||
         status == estimate::EstimateStatus::kUpdated ||
         status == estimate::EstimateStatus::kReinitialised;
}

/// The flags that describe one call rather than the command it returns: a command in force
/// returned by a later call carries that call's instead.
constexpr uint32_t kPerCallFlags =
    kStatusNoObservation | kStatusObservationInvalid | kStatusObservationRejected |
    kStatusBetweenDecisions | kStatusGapPredicted | kStatusTimeNotIncreasing | kStatusWindInvalid;

constexpr int64_t kNmPerMm = 1000000;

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
    case InitStatus::kBadTimingConfig:
      return "bad_timing_config";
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
  if (config.lost_after_ms < 1 || config.lost_after_ms > 3600000 ||
      config.decision_tolerance_ms < 0 || config.decision_tolerance_ms > table.params.step_ms / 4) {
    return InitStatus::kBadTimingConfig;
  }
  const InitStatus decision = FromDecision(
      decider_.Init(table, stages.engine, config.corridor_config, config.rollout_config, corridor));
  if (decision != InitStatus::kOk) return decision;
  commands_.Init(table.params, table.heading_count);
  config_ = config;
  has_clock_ = false;
  next_decision_us_ = last_call_us_ = last_decision_us_ = last_fix_us_ = 0;
  in_force_ = CommandBuilder::HoldHeading(kStatusNone);
  lost_ = false;
  loiter_x_nm_ = loiter_y_nm_ = 0;
  initialised_ = true;
  return InitStatus::kOk;
}

void Tracker::ResetTarget() {
  motion_.Reset();
  lost_ = false;
}

Command Tracker::InForce(uint32_t status) const {
  Command command = in_force_;
  command.status = (in_force_.status & ~kPerCallFlags) | status;
  return command;
}

bool Tracker::Reacquire(const estimate::Observation* observation) {
  if (!lost_ || observation == nullptr ||
      estimate::Check(*observation) != estimate::ObservationStatus::kOk) {
    return false;
  }
  motion_.Reset();  // The first fix after the loss starts a new track.
  lost_ = false;
  return true;
}

Command Tracker::Update(const UpdateInput& input) {
  const OwnState& own = input.own;
  if (!initialised_) return CommandBuilder::HoldHeading(kStatusNotInitialised, own.heading);
  const uint64_t t_us = input.time_us;
  const estimate::Observation* const observation = input.observation;
  const uint32_t no_observation = observation == nullptr ? kStatusNoObservation : kStatusNone;
  last_.decided = false;
  if (has_clock_ && t_us <= last_call_us_) {
    return InForce(kStatusTimeNotIncreasing | no_observation);
  }
  uint32_t status = kStatusNone;
  frame::Wind wind{0, 0};
  if (input.wind != nullptr) {
    if (frame::WindInRange(*input.wind)) {
      wind = *input.wind;
    } else {
      status |= kStatusWindInvalid;
    }
  }
  const auto step_us = static_cast<uint64_t>(decider_.table().params.step_ms) * 1000U;
  const auto tolerance_us = static_cast<uint64_t>(config_.decision_tolerance_ms) * 1000U;
  if (has_clock_ && t_us - last_call_us_ > step_us + tolerance_us) status |= kStatusGapPredicted;
  const bool decide = !has_clock_ || t_us + tolerance_us >= next_decision_us_;
  if (!has_clock_) next_decision_us_ = t_us;
  has_clock_ = true;
  last_call_us_ = t_us;
  if (!decide) {
    status |= kStatusBetweenDecisions;
    if (observation == nullptr) return InForce(status | kStatusNoObservation);
    static_cast<void>(Reacquire(observation));
    last_.estimate_status = motion_.Fuse(*observation, t_us);
    if (Accepted(last_.estimate_status)) last_fix_us_ = t_us;
    return InForce(status | EstimateFlags(last_.estimate_status, true));
  }
  // The next instant one step on; after a call late by a step or more, one step after it.
  next_decision_us_ = t_us + tolerance_us >= next_decision_us_ + step_us
                          ? t_us + step_us
                          : next_decision_us_ + step_us;
  in_force_ = Decide(input, wind, status);
  last_decision_us_ = t_us;
  return in_force_;
}

Command Tracker::Decide(const UpdateInput& input, const frame::Wind& wind, uint32_t status) {
  const OwnState& own = input.own;
  const estimate::Observation* const observation = input.observation;
  const uint64_t t_us = input.time_us;
  const bool reacquired = Reacquire(observation);
  // Every field is rewritten (field by field: StepInfo{} would be a temporary on the stack).
  const estimate::MotionStep step = motion_.Step(observation, t_us);
  last_.decided = true;
  last_.estimate_status = step.estimate_status;
  last_.motion = step.motion;
  last_.covariance = step.covariance;
  last_.air = frame::AirRelativeMotion{};
  last_.frame_state = frame::TargetFrameState{};
  last_.grid_state = frame::GridState{};
  last_.decision.Reset();
  status |= EstimateFlags(step.estimate_status, observation != nullptr);
  if (Accepted(step.estimate_status)) last_fix_us_ = t_us;
  const estimate::GroundMotion& motion = last_.motion;
  if (motion.quality == estimate::EstimateQuality::kNone) {
    return CommandBuilder::HoldHeading(status | kStatusNoTarget, own.heading);
  }
  const frame::UavPose pose{own.x_mm, own.y_mm, own.heading};
  if (!reacquired && !lost_ &&
      t_us - last_fix_us_ > static_cast<uint64_t>(config_.lost_after_ms) * 1000U) {
    // Lost: the circle stops at the last estimate and drifts with the air from here on.
    lost_ = true;
    loiter_x_nm_ = int64_t{motion.x_mm} * kNmPerMm;
    loiter_y_nm_ = int64_t{motion.y_mm} * kNmPerMm;
  } else if (lost_) {  // Still lost since an earlier call (only the branch above sets lost_).
    // mm/s * us = nm, exact; the interval is below 2^42 us (an hour between decisions at most
    // matters: the centre saturates far outside any mission long before that).
    const auto dt_us =
        static_cast<int64_t>(std::min<uint64_t>(t_us - last_decision_us_, 1ULL << 40));
    loiter_x_nm_ += int64_t{wind.x_mm_s} * dt_us;
    loiter_y_nm_ += int64_t{wind.y_mm_s} * dt_us;
  }
  if (lost_) {
    return commands_.Loiter(fixed::SaturateToInt32(loiter_x_nm_ / kNmPerMm),
                            fixed::SaturateToInt32(loiter_y_nm_ / kNmPerMm), pose,
                            status | kStatusTargetLost);
  }
  if (motion.quality == estimate::EstimateQuality::kStale) status |= kStatusEstimateStale;
  if (motion.course_held) status |= kStatusCourseHeld;

  // A velocity the estimator does not know yet (one fix) is not turned into -wind.
  const frame::TargetMotion ground{motion.x_mm, motion.y_mm, motion.course, motion.speed_m_s};
  last_.air = motion.quality == estimate::EstimateQuality::kPositionOnly
                  ? frame::AirRelativeMotion{ground, motion.accel_q16, false}
                  : frame::RelativeToAirMass(ground, motion.accel_q16, wind,
                                             config_.estimator_config.hold_below_speed_mm_s);
  const frame::AirRelativeMotion& air = last_.air;
  last_.frame_state = frame::ToTargetFrame(pose, air.motion);
  last_.grid_state = frame::ToGridState(last_.frame_state, decider_.table().params);
  if (last_.grid_state.speed_clamped) status |= kStatusSpeedClamped;
  if (frame::AboveTableSpeed(air.motion.speed_m_s, decider_.table().params)) {
    // No table speed serves it, on the grid or off it: lead pursuit in the air mass.
    return commands_.Chase(motion.x_mm, motion.y_mm, air.motion, pose,
                           status | kStatusAboveTableSpeed);
  }
  if (!last_.grid_state.in_grid || last_.frame_state.q16_saturated) {
    return commands_.TurnTowardTarget(motion.x_mm, motion.y_mm, pose, status | kStatusOutsideGrid);
  }

  decider_.Decide(last_.frame_state, last_.grid_state, air.accel_q16, last_.covariance,
                  &last_.decision);
  const Decision& decision = last_.decision;
  if (decision.fell_back()) status |= kStatusRefineFallback;
  return commands_.ForAction(decision.action(), own.heading, status,
                             decision.refined() ? CommandSource::kRefine : CommandSource::kLookup);
}

}  // namespace mdptrack::tracker
