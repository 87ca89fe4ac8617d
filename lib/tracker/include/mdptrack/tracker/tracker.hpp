#pragma once
/// The top-level guidance object: observation, own state and wind in, heading command out.
/// It wires four owned stages and owns the timing:
///   1. motion (estimate::MotionEstimator): the target estimator chosen at Init (Kalman by
///      default, or the paper's finite difference) fuses each observation at its time, and
///      predicts over the real interval (any caller rate); in online mode the motion trend
///      adds the acceleration for the rollouts and the velocity lead (estimate/motion_trend.hpp);
///   2. frame (lib/frame): the target's motion relative to the air mass (its ground velocity
///      minus the wind; the UAV's heading is its heading through the air), the UAV in the
///      target frame, quantised to the grid state;
///   3. decision (ActionDecider): the table lookup at the nearest table speed, refined by the
///      mode's engine (lib/refine/README.md);
///   4. command (CommandBuilder): the action becomes heading change, heading setpoint, turn
///      rate, lateral acceleration and bank angle.
///
/// Timing (UpdateInput::time_us, monotonic): decisions happen every ModelParams::step_ms. The
/// first Update() after Init() decides and sets the decision clock; a call at or after the
/// next decision instant (or up to decision_tolerance_ms before it) decides, on the estimate
/// at its own time; the next instant is one step later (or, after a call late by a step or
/// more, one step after that call). A call between instants fuses its observation and
/// returns the command in force (kStatusBetweenDecisions). A call more than a step (plus the
/// tolerance) after the previous one is predicted across (kStatusGapPredicted). A call whose
/// time is not after the previous call's returns the command in force with
/// kStatusTimeNotIncreasing and leaves the estimate untouched. A caller at exactly the
/// model's rate decides at every call with the arithmetic of one step per call.
///
/// Defined safe behaviour instead of failure:
/// - no target estimate yet, or the Tracker not initialised: hold heading (action 0);
/// - the UAV outside the coarse grid: turn toward the estimated target at the largest
///   action that does not overshoot the bearing;
/// - no accepted observation for lost_after_ms: loiter counter-clockwise on the circle of the
///   model's minimum turn radius around the last estimate, which drifts with the wind (a
///   circle flown through the air), kStatusTargetLost; the next valid observation re-acquires;
/// - a speed beyond the table: the nearest table speed, flagged;
/// - refinement that cannot run or runs out of budget: the lookup action, flagged.
///
/// Storage is static: a Tracker holds its stages as members (sizeof(Tracker), about 2 KB; the
/// corridor mode's arena is the caller's); put it in static storage. No heap, no float, every
/// step bounded.
#include <cstdint>

#include "mdptrack/estimate/estimate_types.hpp"
#include "mdptrack/estimate/motion_estimator.hpp"
#include "mdptrack/estimate/motion_trend.hpp"
#include "mdptrack/estimate/observation.hpp"
#include "mdptrack/fixed/angle.hpp"
#include "mdptrack/frame/target_frame.hpp"
#include "mdptrack/refine/corridor.hpp"
#include "mdptrack/refine/rollout.hpp"
#include "mdptrack/table/policy_table.hpp"
#include "mdptrack/tracker/command.hpp"
#include "mdptrack/tracker/decision.hpp"

namespace mdptrack::tracker {

/// Which controller picks the action: the decision engine, and whether the motion trend is
/// read (only kOnline reads it).
enum class ControllerMode : uint8_t {
  /// Table lookup refined online (default): rollouts of the lookup policy, on the target's
  /// led velocity while it changes, its speed extrapolated by the estimated acceleration
  /// (TrackerConfig::motion_trend).
  kOnline = 0,
  kLookup = 1,    ///< Table lookup only.
  kCorridor = 2,  ///< The fine-grid corridor policy iteration (paper Sec. III-B, Fig. 5);
                  ///< needs a caller-owned CorridorArena (see Tracker::Init).
  kRollout = 3,   ///< Rollouts at the constant estimated speed (the paper's target model).
};

struct TrackerConfig {
  ControllerMode mode = ControllerMode::kOnline;
  estimate::EstimatorKind estimator = estimate::EstimatorKind::kKalman;
  estimate::EstimatorConfig estimator_config{};
  /// The online mode's acceleration and velocity lead (estimate/motion_trend.hpp); validated
  /// in every mode, read only by kOnline (the lookup mode stays the table on the estimate).
  estimate::MotionTrendConfig motion_trend{};
  refine::CorridorConfig corridor_config{};
  refine::RolloutConfig rollout_config{};
  /// After this long without an accepted observation the target counts as lost: the Tracker
  /// stops extrapolating and loiters around the last estimate (kStatusTargetLost). ms,
  /// [1, 3600000]; default 10000.
  int32_t lost_after_ms = 10000;
  /// A call up to this long before a decision instant counts as at it, so a caller at the
  /// model's rate whose timer jitters still decides at every call. ms, [0, step_ms / 4];
  /// default 50.
  int32_t decision_tolerance_ms = 50;
};

/// Online mode, Kalman filter with estimate::DefaultConfig() at the model's step, the default
/// MotionTrendConfig, refine::DefaultCorridorConfig(params) and
/// refine::DefaultRolloutConfig(params).
[[nodiscard]] TrackerConfig DefaultConfig(const model::ModelParams& params);

/// Why Init() refused, by the stage and field that refused. The values are stable; new ones
/// are added at the end.
enum class InitStatus : uint8_t {
  kOk = 0,
  kEmptyTable = 1,          ///< The view was never loaded (table::Load must succeed first).
  kBadEstimatorConfig = 2,  ///< estimate::Validate(estimator_config) failed.
  kStepMismatch = 3,        ///< The estimator's step differs from the model's step.
  kBadCorridorConfig = 4,   ///< The corridor (kCorridor) refused the model or corridor_config.
  kNoCorridorArena = 5,     ///< kCorridor mode without a CorridorArena.
  kBadRolloutConfig = 6,    ///< The rollouts (kOnline, kRollout) refused the model or
                            ///< rollout_config.
  kBadMotionConfig = 7,     ///< estimate::Validate(motion_trend) failed (window, band, lead).
  kBadEstimatorKind = 8,    ///< `estimator` is not an EstimatorKind value.
  kBadControllerMode = 9,   ///< `mode` is not a ControllerMode value.
  kBadTimingConfig = 10,    ///< lost_after_ms or decision_tolerance_ms out of range.
};

/// A short constant name for an InitStatus ("ok", "empty_table", ...).
[[nodiscard]] const char* InitStatusName(InitStatus status);

/// The UAV's own state in the world frame.
struct OwnState {
  int32_t x_mm;  ///< World x, millimetres.
  int32_t y_mm;  ///< World y, millimetres.
  /// Heading through the air (yaw), CCW from world +x; in still air it equals the course over
  /// ground.
  fixed::Angle heading;
};

/// The air mass's velocity over the ground, world frame, mm/s (the autopilot's wind estimate);
/// each component in [-frame::kMaxWindMmS, frame::kMaxWindMmS] (100 m/s).
using Wind = frame::Wind;

/// What one Update() gets.
struct UpdateInput {
  uint64_t time_us = 0;                                ///< Monotonic timestamp, microseconds.
  const estimate::Observation* observation = nullptr;  ///< nullptr: no fix in this call.
  OwnState own{};
  const Wind* wind = nullptr;  ///< nullptr: still air.
};

/// Diagnostics of the last Update(), one field per stage, for tests, logs and the simulator.
/// Every deciding Update() after Init() rewrites all of it: a stage that did not run this step
/// reports its default (e.g. decision.engine() kNone when the heading was held, the UAV
/// turned toward the target or loitered; frame_state and grid_state zero without a target).
/// A call that does not decide rewrites `decided` and `estimate_status` only.
struct StepInfo {
  bool decided = false;  ///< This call decided (false between instants or on a bad time).
  estimate::EstimateStatus estimate_status{};
  /// The motion stage's output: motion.accel_q16 is the acceleration the rollouts get when
  /// they run (0 outside kOnline), motion.velocity_led whether the frame took the led velocity.
  estimate::GroundMotion motion{};
  /// The estimator's covariance after the step (the rollouts' start-state spread).
  estimate::MotionCovariance covariance{};
  /// The motion the frame and the decision used: the ground motion relative to the air mass
  /// (equal to `motion`'s course, speed and acceleration in still air).
  frame::AirRelativeMotion air{};
  frame::TargetFrameState frame_state{};
  frame::GridState grid_state{};
  Decision decision{};
};

class Tracker {
 public:
  Tracker() = default;
  Tracker(const Tracker&) = delete;
  Tracker& operator=(const Tracker&) = delete;

  /// Binds a validated table (the view is copied; the blob it points to must outlive the
  /// Tracker) and resets all state. `corridor` is needed by, and only used by, the kCorridor
  /// mode (kNoCorridorArena without it); like the blob it must outlive the Tracker, and no
  /// other Tracker may use it. Checks, in this order: the table, the mode, the motion stage
  /// (estimator kind, estimator config, motion trend), the step, the decision engine. On
  /// failure the Tracker stays uninitialised and Update() holds heading with
  /// kStatusNotInitialised.
  [[nodiscard]] InitStatus Init(const table::TableView& table, const TrackerConfig& config,
                                CorridorArena* corridor = nullptr);

  /// One call at input.time_us (see Timing above). input.observation is the target fix at
  /// that time, world frame, or nullptr when there is none; input.wind the air mass's
  /// velocity, or nullptr in still air (a zero wind decides exactly as nullptr does; a wind
  /// beyond kMaxWindMmS is ignored and flagged kStatusWindInvalid). Always returns a defined
  /// command.
  [[nodiscard]] Command Update(const UpdateInput& input);

  /// Forgets the target (estimator and trend history back to no estimate, not lost); keeps
  /// table, config and the decision clock.
  void ResetTarget();

  [[nodiscard]] bool initialised() const { return initialised_; }
  [[nodiscard]] const estimate::TargetEstimate& estimate() const { return motion_.estimate(); }
  [[nodiscard]] const StepInfo& last_step() const { return last_; }
  /// True while the target counts as lost (loitering).
  [[nodiscard]] bool target_lost() const { return lost_; }
  [[nodiscard]] const table::TableView& table() const { return decider_.table(); }
  [[nodiscard]] const TrackerConfig& config() const { return config_; }

 private:
  bool initialised_ = false;
  TrackerConfig config_{};
  estimate::MotionEstimator motion_;
  ActionDecider decider_;
  CommandBuilder commands_;
  StepInfo last_{};

  [[nodiscard]] Command Decide(const UpdateInput& input, const frame::Wind& wind, uint32_t status);
  [[nodiscard]] Command InForce(uint32_t status) const;
  [[nodiscard]] bool Reacquire(const estimate::Observation* observation);

  // The timing (see the class comment).
  bool has_clock_ = false;
  uint64_t next_decision_us_ = 0;
  uint64_t last_call_us_ = 0;
  uint64_t last_decision_us_ = 0;
  uint64_t last_fix_us_ = 0;  ///< The last accepted observation's time (valid with a target).
  Command in_force_{};        ///< The last decision's command.
  bool lost_ = false;
  /// The loiter circle's centre, world nanometres (mm * 10^6: the wind's mm/s times us adds
  /// exactly).
  int64_t loiter_x_nm_ = 0;
  int64_t loiter_y_nm_ = 0;
};

}  // namespace mdptrack::tracker
