#pragma once
/// The top-level guidance object: observation in, heading command out, once per step.
///
/// Per Update() (one decision step of ModelParams::step_ms):
///   1. the target estimator (Kalman by default, or the paper's finite difference) fuses the
///      observation, or predicts through a dropout or a rejected observation;
///   2. lib/frame moves the UAV into the target frame and quantises it to the grid state;
///   3. lib/table looks the action up at the nearest table speed;
///   4. in online mode (the default) lib/refine refines it by Monte Carlo rollouts of the
///      lookup policy, with the target's speed extrapolated by its estimated acceleration
///      while the speed is changing (lib/refine/README.md, "Which refinement when");
///   5. the action becomes a Command: heading change, turn rate and bank angle.
///
/// Defined safe behaviour instead of failure:
/// - no target estimate yet, or the Tracker not initialised: hold heading (action 0);
/// - the UAV outside the coarse grid: turn toward the estimated target at the largest
///   action that does not overshoot the bearing;
/// - a speed beyond the table: the nearest table speed, flagged;
/// - refinement that cannot run or runs out of budget: the lookup action, flagged.
///
/// Storage is static: a Tracker holds the estimators and the refinement arena as members
/// (sizeof(Tracker) bytes, about 30 KB with the default corridor); put it in static storage.
/// No heap, no float, every step bounded.
#include <array>
#include <cstdint>

#include "mdptrack/estimate/cv_kalman.hpp"
#include "mdptrack/estimate/estimate_types.hpp"
#include "mdptrack/estimate/finite_difference.hpp"
#include "mdptrack/estimate/observation.hpp"
#include "mdptrack/fixed/angle.hpp"
#include "mdptrack/fixed/q.hpp"
#include "mdptrack/frame/target_frame.hpp"
#include "mdptrack/refine/corridor.hpp"
#include "mdptrack/refine/rollout.hpp"
#include "mdptrack/table/policy_table.hpp"

namespace mdptrack::tracker {

/// Which controller picks the action.
enum class ControllerMode : uint8_t {
  /// Table lookup refined online (default): rollouts of the lookup policy, on the target's
  /// led velocity while it changes, its speed extrapolated by the estimated acceleration
  /// (see TrackerConfig).
  kOnline = 0,
  kLookup = 1,    ///< Table lookup only.
  kCorridor = 2,  ///< The fine-grid corridor policy iteration (paper Sec. III-B, Fig. 5);
                  ///< needs a caller-owned CorridorArena (see Tracker::Init).
  kRollout = 3,   ///< Rollouts at the constant estimated speed (the paper's target model).
};

/// Which target estimator feeds the frame transform.
enum class EstimatorKind : uint8_t {
  kKalman = 0,            ///< Constant-velocity Kalman filter (default).
  kFiniteDifference = 1,  ///< The paper's finite difference, for reproduction.
};

struct TrackerConfig {
  ControllerMode mode = ControllerMode::kOnline;
  EstimatorKind estimator = EstimatorKind::kKalman;
  estimate::EstimatorConfig estimator_config{};
  refine::CorridorConfig corridor_config{};
  refine::RolloutConfig rollout_config{};
  /// Online mode: the acceleration given to the rollouts is dv / W, where dv is the change of
  /// the speed estimate over the last W = steady_window_steps steps (rounded to nearest), when
  /// |dv| exceeds steady_speed_change_q16 (m/s Q16); otherwise, or with less than W steps of
  /// history, the speed counts as steady and the acceleration is 0 (so speed noise is not
  /// extrapolated). Window 1..kMaxSteadyWindow.
  int32_t steady_speed_change_q16 = 3 << 15;  ///< 1.5 m/s.
  int32_t steady_window_steps = 8;
  /// Online mode: when the velocity estimate changed, as a vector, by more than
  /// steady_speed_change_q16 over the last W = steady_window_steps steps, and the estimator
  /// does not hold the course, the target is predicted with the led velocity v + L dv / W
  /// (L = velocity_lead_steps, rounded to nearest, saturated) instead of v: its speed, and its
  /// course unless the led speed is below the estimator's hold speed, set the target frame, the
  /// lookup and the rollouts. Why: a constant-velocity filter trails a constant acceleration
  /// a by a fixed lag; at estimate::DefaultConfig() the Kalman filter's speed trails by
  /// 2.53 steps * a (tracker_test DefaultLeadIsTheKalmanLagOnARamp), so L = 3. No lead while
  /// the course is held: its direction is not trusted then (near a cycloid's cusp the held
  /// course points back the way the target came). 0 disables it; range 0..kMaxSteadyWindow.
  /// The lookup mode never leads (it stays the table on the estimate).
  int32_t velocity_lead_steps = 3;
};

inline constexpr int32_t kMaxSteadyWindow = 32;

/// Online mode, Kalman filter with estimate::DefaultConfig() at the model's step,
/// refine::DefaultCorridorConfig(params) and refine::DefaultRolloutConfig(params).
[[nodiscard]] TrackerConfig DefaultConfig(const model::ModelParams& params);

/// Why Init() refused.
enum class InitStatus : uint8_t {
  kOk = 0,
  kEmptyTable,          ///< The view was never loaded (table::Load must succeed first).
  kBadEstimatorConfig,  ///< estimate::Validate failed.
  kStepMismatch,        ///< The estimator's step differs from the model's step.
  kBadRefineConfig,     ///< A refinement refused the model or its config, or a bad window.
  kNoCorridorArena,     ///< kCorridor mode without a CorridorArena.
};

/// The corridor refinement's static arena (about 30 KB for the default shape). Only the
/// kCorridor mode uses it, so the Tracker does not hold one: a caller that wants that mode
/// gives Init() one in static storage, one per Tracker.
using CorridorArena = refine::StaticCorridorRefiner<>;

/// A short constant name for an InitStatus ("ok", "empty_table", ...).
[[nodiscard]] const char* InitStatusName(InitStatus status);

/// Bits of Command::status. Several may be set.
enum StatusFlag : uint16_t {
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
};

/// Where the command's action came from.
enum class CommandSource : uint8_t {
  kHoldHeading = 0,   ///< No usable estimate (or not initialised).
  kLookup = 1,        ///< The coarse table.
  kRefine = 2,        ///< The online refinement.
  kTurnToTarget = 3,  ///< Outside the coarse grid.
};

/// The UAV's own state in the world frame.
struct OwnState {
  int32_t x_mm;          ///< World x, millimetres.
  int32_t y_mm;          ///< World y, millimetres.
  fixed::Angle heading;  ///< Course over ground, CCW from world +x.
};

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
  uint16_t status;  ///< StatusFlag bits.
  CommandSource source;
};

/// Diagnostics of the last Update(), for tests, logs and the simulator.
struct StepInfo {
  estimate::EstimateStatus estimate_status;
  frame::TargetFrameState frame_state;
  frame::GridState grid_state;
  int32_t lookup_action;
  refine::CorridorResult corridor;  ///< Valid when the corridor ran this step.
  refine::RolloutResult rollout;    ///< Valid when the rollouts ran this step.
  bool rollout_ran;                 ///< Which of the two ran (online / corridor / rollout modes).
  int32_t accel_q16;                ///< Acceleration given to the rollouts, m/s^2 Q16.
  bool velocity_led;  ///< Online mode: the frame used the led velocity (velocity_lead_steps).
};

class Tracker {
 public:
  Tracker();
  Tracker(const Tracker&) = delete;
  Tracker& operator=(const Tracker&) = delete;

  /// Binds a validated table (the view is copied; the blob it points to must outlive the
  /// Tracker) and resets all state. `corridor` is needed by, and only used by, the kCorridor
  /// mode (kNoCorridorArena without it); like the blob it must outlive the Tracker, and no
  /// other Tracker may use it. On failure the Tracker stays uninitialised and Update() holds
  /// heading with kStatusNotInitialised.
  [[nodiscard]] InitStatus Init(const table::TableView& table, const TrackerConfig& config,
                                CorridorArena* corridor = nullptr);

  /// One decision step. `observation` is the target fix of this step, world frame, or
  /// nullptr when there is none (dropout). Always returns a defined command.
  [[nodiscard]] Command Update(const estimate::Observation* observation, const OwnState& own);

  /// Forgets the target (estimators back to no estimate); keeps table and config.
  void ResetTarget();

  [[nodiscard]] bool initialised() const { return initialised_; }
  [[nodiscard]] const estimate::TargetEstimate& estimate() const;
  [[nodiscard]] const StepInfo& last_step() const { return last_; }
  [[nodiscard]] const table::TableView& table() const { return table_; }
  [[nodiscard]] const TrackerConfig& config() const { return config_; }

 private:
  [[nodiscard]] estimate::EstimateStatus StepEstimator(const estimate::Observation* observation);
  [[nodiscard]] Command MakeCommand(int32_t action_steps, uint16_t status,
                                    CommandSource source) const;
  /// The action-dependent part of a Command (heading change, turn rate, bank angle).
  [[nodiscard]] Command ComputeActionCommand(int32_t action_steps) const;
  [[nodiscard]] int32_t TurnTowardTarget(const estimate::TargetEstimate& target,
                                         const OwnState& own) const;
  /// What the online mode reads from the estimate history (see TrackerConfig); default: steady.
  struct MotionTrend {
    int32_t accel_q16 = 0;          ///< Acceleration for the rollouts, m/s^2 Q16 (0 when steady).
    bool velocity_changed = false;  ///< |v - v(W steps ago)| > steady_speed_change_q16.
    int32_t dvx_q16 = 0;            ///< v - v(W steps ago), m/s Q16, saturated.
    int32_t dvy_q16 = 0;
  };
  /// Records this step's estimate and reads the trend over the last steady_window_steps.
  [[nodiscard]] MotionTrend PushEstimateAndReadTrend(const estimate::TargetEstimate& target);
  /// The target's motion for the frame: the estimate, or its led velocity (*led says which;
  /// only the online mode's trend can ask for the lead).
  [[nodiscard]] frame::TargetMotion MotionForFrame(const estimate::TargetEstimate& target,
                                                   const MotionTrend& trend, bool* led) const;

  bool initialised_ = false;
  table::TableView table_{};
  TrackerConfig config_{};
  estimate::CvKalmanFilter kalman_;
  estimate::FiniteDifferenceEstimator finite_difference_;
  CorridorArena* corridor_ = nullptr;  ///< Caller-owned, kCorridor mode only.
  refine::RolloutRefiner rollout_;
  /// One step of estimate history, m/s Q16.
  struct MotionSample {
    int32_t speed_q16;
    int32_t vx_q16;
    int32_t vy_q16;
  };
  /// The last steady_window_steps + 1 estimates (ring), for the online mode's trend.
  std::array<MotionSample, kMaxSteadyWindow + 1> history_{};
  int32_t history_count_ = 0;
  int32_t history_next_ = 0;
  /// ComputeActionCommand of every action, index action + max steps, filled by Init(): the
  /// per-step path does no trigonometry. All zero (= the action-0 command) before Init().
  std::array<Command, model::kMaxActions> command_by_action_{};
  StepInfo last_{};
};

}  // namespace mdptrack::tracker
