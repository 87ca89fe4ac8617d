#pragma once
/// The double-precision reference of the table lookup: estimate the target (Kalman filter),
/// transform the UAV into the target frame, take the nearest grid vertex, heading and table
/// speed, and fly that state's action.

#include <memory>
#include <string>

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
};

/// Target frame: origin at the target, +x along its velocity (angle target_heading_rad).
/// Nearest vertex / heading / speed; ties round half away from zero (std::round).
[[nodiscard]] GridState NearestState(const model::ModelParams& params,
                                     const std::vector<SpeedPolicy>& speeds, Vec2 uav_m,
                                     double uav_heading_rad, Vec2 target_m,
                                     double target_heading_rad, double target_speed_m_s);

/// Lookup controller on a DoublePolicy. Below kParkedSpeed the target's heading is held
/// (the last one seen, initially +x), since a parked target has no direction. Off the grid
/// it turns toward the target (nearest action), the defined safe behaviour.
class LookupController final : public Controller {
 public:
  explicit LookupController(std::shared_ptr<const DoublePolicy> policy,
                            std::string name = "lookup");
  [[nodiscard]] std::string Name() const override { return name_; }
  void Reset(const ControllerSetup& setup) override;
  [[nodiscard]] double Decide(const StepInput& in) override;

 private:
  std::shared_ptr<const DoublePolicy> policy_;
  std::string name_;
  ControllerSetup setup_;
  LibTwinKalman est_;
};

}  // namespace mdptrack::sim
