#pragma once
/// `oracle`: the physical floor. It knows the target's true future (ControllerSetup::truth)
/// and the UAV's exact state, and at every step searches the next `horizon` actions by beam
/// search, minimising the sum of squared UAV-target distances over the horizon plus a
/// terminal cost; it flies the first action of the best sequence (receding horizon). States
/// that fall in the same merge cell (position on a `merge_cell_m` grid, exact heading index)
/// keep the one with the least cost so far. The beam keeps the states with the least cost
/// so far plus a cost-to-come estimate: the squared distances of a `tail_steps` rollout of
/// quantised pure pursuit (a feasible continuation that sees the UAV's heading); the same
/// rollout after the last action is the terminal cost, which stops plans from ending
/// wherever the horizon cuts them. The previous step's plan, shifted and extended greedily,
/// competes with the beam's best (warm start), so the plan in force is never lost to pruning.

#include <cstdint>
#include <string>
#include <vector>

#include "sim/controller.hpp"

namespace mdptrack::sim {

/// Search settings of the oracle.
struct OracleOptions {
  int32_t horizon_steps = 32;  ///< H, actions searched ahead (>= 1).
  int32_t beam_width = 128;    ///< States kept per depth (>= 1).
  double merge_cell_m = 8.0;   ///< Merge grid (> 0); coarse cells keep the beam diverse.
  int32_t tail_steps = 24;     ///< Pursuit rollout after each state (>= 0): cost-to-come estimate.
};

class OracleController final : public Controller {
 public:
  explicit OracleController(OracleOptions options = {});
  [[nodiscard]] std::string Name() const override { return "oracle"; }
  void Reset(const ControllerSetup& setup) override;
  /// Without truth (setup.truth == nullptr) it flies straight.
  [[nodiscard]] double Decide(const StepInput& in) override;

 private:
  OracleOptions options_;
  ControllerSetup setup_;
  std::vector<int32_t> plan_;  ///< Best action sequence found at plan_step_.
  int64_t plan_step_ = -2;
};

}  // namespace mdptrack::sim
