#pragma once
/// The double twin of the lib/ Tracker's lookup and online modes: the same stages, each by its
/// double twin, with the Tracker's default configuration (tracker::DefaultConfig):
///   estimate   CvKalmanReference (lib/estimate's Kalman filter and heading hold)
///   trend      MotionTrendReference (online only: the rollouts' acceleration, the lead)
///   frame      NearestGridState (lib/frame)
///   decide     the table action at the grid state (lookup), or the rollout refinement's
///              double reference (online: reference/rollout_reference.hpp)
/// Off the grid it turns toward the target (the nearest action), as the Tracker does. So the
/// fixed-point Tracker and its twin differ by fixed-point rounding only, not by algorithm.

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
  /// Forgets the target (estimate and trend).
  void Reset();
  /// One decision step: the action in heading steps, in [-MaxActionSteps, MaxActionSteps];
  /// 0 (fly straight) before the first observation.
  /// @param[in] obs_m [m] the target's observed world position, nullopt on a dropout.
  /// @param[in] uav_m [m], uav_heading_rad [rad, CCW from +x, any value] own state.
  /// @param[in] obs_sigma_m [m] the fix's own noise sigma per axis, 0 = unknown.
  [[nodiscard]] int32_t Update(const std::optional<Vec2>& obs_m, Vec2 uav_m, double uav_heading_rad,
                               double obs_sigma_m = 0.0);

 private:
  model::ModelParams params_;
  TrackerReferenceMode mode_;
  reference::LookupCallback lookup_;
  tracker::TrackerConfig config_;
  CvKalmanReference estimator_;
  MotionTrendReference trend_;
};

}  // namespace mdptrack::reference
