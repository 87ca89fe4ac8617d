#pragma once
/// The double twin of the lib/ Tracker's lookup and online modes: the same stages, each by its
/// double twin, with the Tracker's default configuration (tracker::DefaultConfig):
///   estimate   CvKalmanReference (lib/estimate's Kalman filter and heading hold)
///   trend      MotionTrendReference (online only: the rollouts' acceleration, the lead)
///   frame      NearestGridState (lib/frame)
///   decide     the table action at the grid state (lookup), or the rollout refinement's
///              double reference (online: reference/rollout_reference.hpp)
/// Off the grid it turns toward the target (the nearest action), and above the table's top
/// speed it chases (lead pursuit, tracker::CommandBuilder::Chase), as the Tracker does; the frame
/// takes the target's motion relative to the air mass (RelativeToAirMassReference); the timing
/// is the Tracker's (decision instants, calls between them, gaps, time not increasing, the
/// lost target's loiter). So the fixed-point Tracker and its twin differ by fixed-point
/// rounding only, not by algorithm.

#include <optional>

#include "mdptrack/model/model_params.hpp"
#include "mdptrack/tracker/tracker.hpp"
#include "reference/cv_kalman_reference.hpp"
#include "reference/frame_reference.hpp"
#include "reference/geometry.hpp"
#include "reference/motion_trend_reference.hpp"
#include "reference/rollout_reference.hpp"

namespace mdptrack::reference {

/// The Tracker modes this twin follows.
enum class TrackerReferenceMode : uint8_t {
  kLookup,  ///< tracker::ControllerMode::kLookup: the table action at the estimate.
  kOnline,  ///< tracker::ControllerMode::kOnline: rollouts with the trend and the lead.
};

class TrackerReference {
 public:
  /// params must pass model::Validate; `lookup` answers the table action of a grid state
  /// (speed index, ix, iy, heading) and must stay valid while the twin runs.
  /// `estimator`: the estimator config (the Tracker's default when nullptr).
  TrackerReference(const model::ModelParams& params, TrackerReferenceMode mode,
                   reference::LookupCallback lookup,
                   const estimate::EstimatorConfig* estimator = nullptr);
  /// Forgets the target (estimate and trend) and the clock: a new run.
  void Reset();
  /// What one call did.
  struct Step {
    int32_t action = 0;    ///< The action in force after the call, heading steps.
    bool decided = false;  ///< The call decided (false between instants, on a bad time).
    bool lost = false;     ///< The target counts as lost (loitering).
  };
  /// One call at time_s, with the lib Tracker's timing (tracker.hpp): the action in heading
  /// steps, in [-MaxActionSteps, MaxActionSteps]; 0 (fly straight) before the first
  /// observation.
  /// @param[in] time_s [s] the call's time; obs_m [m] the target's observed world position,
  /// nullopt when there is none; uav_m [m], uav_heading_rad [rad, CCW from +x, any value,
  /// through the air] own state; wind_m_s [m/s] the air mass's velocity; obs_sigma_m [m] the
  /// fix's own noise sigma per axis, 0 = unknown.
  [[nodiscard]] Step Update(double time_s, const std::optional<Vec2>& obs_m, Vec2 uav_m,
                            double uav_heading_rad, Vec2 wind_m_s, double obs_sigma_m = 0.0);
  /// One decision step of step_ms after the previous call (the first at time 0), still air.
  [[nodiscard]] int32_t Update(const std::optional<Vec2>& obs_m, Vec2 uav_m,
                               double uav_heading_rad);

 private:
  model::ModelParams params_;
  TrackerReferenceMode mode_;
  reference::LookupCallback lookup_;
  tracker::TrackerConfig config_;
  CvKalmanReference estimator_;
  MotionTrendReference trend_;

  [[nodiscard]] int32_t Decide(double time_s, const std::optional<Vec2>& obs_m, Vec2 uav_m,
                               double uav_heading_rad, Vec2 wind_m_s, double obs_sigma_m);
  /// Forgets the target (estimate, trend, lost), keeps the clock (the Tracker's ResetTarget).
  void ForgetTarget();
  [[nodiscard]] int32_t TurnToward(Vec2 point_m, Vec2 uav_m, double uav_heading_rad) const;
  /// The estimator stepped to time_s (the interval from its previous call).
  TargetEstimateReference StepEstimator(double time_s, const std::optional<Vec2>& obs_m,
                                        double obs_sigma_m);

  bool has_clock_ = false;
  double next_decision_s_ = 0.0;
  double last_call_s_ = 0.0;
  double last_decision_s_ = 0.0;
  double last_fix_s_ = 0.0;
  bool estimator_has_time_ = false;
  double estimator_time_s_ = 0.0;
  int32_t in_force_ = 0;
  bool lost_ = false;
  Vec2 loiter_centre_m_{};
};

}  // namespace mdptrack::reference
