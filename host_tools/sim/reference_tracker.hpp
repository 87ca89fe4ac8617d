#pragma once
/// The double twin of the lib/ Tracker (reference/tracker_reference.hpp) behind the
/// simulator's Controller interface, on a DoublePolicy: `lookup` (the twin of `lookup-fx`)
/// and `online-ref` (the twin of `online`). Its fixed-point counterpart is lib_tracker.hpp.

#include <memory>
#include <string>

#include "config/model_config.hpp"
#include "reference/tracker_reference.hpp"
#include "sim/controller.hpp"
#include "sim/policy.hpp"

namespace mdptrack::sim {

class ReferenceTrackerController final : public Controller {
 public:
  /// policy must pass CheckPolicy; mode: the Tracker mode the twin follows.
  /// `noise`: the sensor's stated noise (config::ApplySensorNoise), or none.
  ReferenceTrackerController(std::shared_ptr<const DoublePolicy> policy, std::string name,
                             reference::TrackerReferenceMode mode, config::SensorNoise noise = {});
  [[nodiscard]] std::string Name() const override { return name_; }
  void Reset(const ControllerSetup& setup) override;
  [[nodiscard]] double Decide(const StepInput& in) override;

 private:
  std::shared_ptr<const DoublePolicy> policy_;
  std::string name_;
  reference::TrackerReference twin_;
};

}  // namespace mdptrack::sim
