#pragma once
/// The double-precision reference pipelines of the lib/ Tracker: estimate the target (the
/// double twin of lib/estimate's Kalman filter), transform the UAV into the target frame,
/// take the nearest grid vertex, heading and table speed, and fly that state's action
/// (`lookup`, the reference of `lookup-fx`), or refine it with the double reference of
/// lib/refine (`online-ref`, the reference of `online`).

#include <memory>
#include <string>
#include <vector>

#include "sim/controller.hpp"
#include "sim/estimator.hpp"
#include "sim/lib_twin_estimator.hpp"
#include "sim/policy.hpp"

namespace mdptrack::sim {

/// The target-frame state of the UAV (see lib/model's conventions).
struct GridState {
  bool inside = false;  ///< False when the nearest vertex lies off the grid.
  int32_t ix = 0;
  int32_t iy = 0;
  int32_t heading = 0;     ///< In [0, heading_count).
  size_t speed_index = 0;  ///< Nearest solved target speed.
  Vec2 position_m;         ///< The continuous target-frame position.
};

/// Target frame: origin at the target, +x along its velocity (angle target_heading_rad).
/// Nearest vertex / heading / speed; ties round half away from zero (std::round).
[[nodiscard]] GridState NearestState(const model::ModelParams& params,
                                     const std::vector<SpeedPolicy>& speeds, Vec2 uav_m,
                                     double uav_heading_rad, Vec2 target_m,
                                     double target_heading_rad, double target_speed_m_s);

/// Lookup controller on a DoublePolicy, optionally refined online. Below the estimator's hold
/// speed the target's course is held (lib/estimate's heading hold). Off the grid it turns
/// toward the target (nearest action), the defined safe behaviour.
class LookupController final : public Controller {
 public:
  /// refine: the double twin of the lib/ Tracker's online mode (lib/refine's defaults):
  /// rollouts every step with the Tracker's acceleration and velocity-lead rules.
  explicit LookupController(std::shared_ptr<const DoublePolicy> policy, std::string name = "lookup",
                            bool refine = false);
  [[nodiscard]] std::string Name() const override { return name_; }
  void Reset(const ControllerSetup& setup) override;
  [[nodiscard]] double Decide(const StepInput& in) override;

 private:
  std::shared_ptr<const DoublePolicy> policy_;
  std::string name_;
  bool refine_;
  ControllerSetup setup_;
  LibTwinKalman est_;
  struct Sample {
    double speed_m_s;
    Vec2 velocity_m_s;
  };
  std::vector<Sample> history_;  ///< Every step's estimate (refine only).
};

}  // namespace mdptrack::sim
