#pragma once
/// The one interface every guidance law implements, in the simulator and in `mdptrack guide`.
///
/// Every controller sees the same stream: one StepInput per observation (at the decision
/// step's rate by default, faster with `--obs-rate`), each with its timestamp. It answers
/// with the heading change to apply over the next step (radians, CCW positive); only the
/// answer at a decision instant (StepInput::decision) is flown, the calls between fuse
/// observations. The simulator quantises every answer to the nearest of the airframe's
/// actions, so all controllers fly the same plant; continuous laws quantise themselves
/// (QuantiseHeadingChange) as well.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sim/scenario.hpp"
#include "sim/types.hpp"
#include "sim/wind.hpp"

namespace mdptrack::sim {

/// What a controller gets each step.
struct StepInput {
  StepInput() = default;
  /// One observation of the stream at a decision instant, in still air.
  StepInput(double t, std::optional<Vec2> obs, Vec2 uav_position, double uav_heading)
      : t_s(t), obs_m(obs), uav_position_m(uav_position), uav_heading_rad(uav_heading) {}

  double t_s = 0.0;              ///< Time of this step, s (non-decreasing).
  std::optional<Vec2> obs_m;     ///< Noisy target position; nullopt on a dropout.
  Vec2 uav_position_m;           ///< Own position, world frame.
  double uav_heading_rad = 0.0;  ///< Own heading through the air (yaw), CCW from +x.
  /// The autopilot's wind estimate (air mass over ground, world frame, m/s); nullopt: still
  /// air, nothing known.
  std::optional<Vec2> wind_m_s;
  /// The observation's 1-sigma per axis, m; 0: unknown (the estimator decides).
  double obs_sigma_m = 0.0;
  /// True at a decision instant (t = k * step_s): this answer is flown. False between
  /// decisions: the call only fuses the observation (its answer is not flown).
  bool decision = true;
};

/// What a controller is told before a run.
struct ControllerSetup {
  Airframe airframe;
  double noise_variance_m2 = 5.0;  ///< Observation noise per axis, for the estimators.
  /// The true target track (sample k at t = k * step_s). Only the oracle uses it; nullptr
  /// outside the simulator (e.g. `mdptrack guide`).
  const std::vector<TargetSample>* truth = nullptr;
  /// The true wind of the run. Only the oracle uses it; nullptr: still air.
  const WindSeries* wind_truth = nullptr;
};

/// A guidance law.
class Controller {
 public:
  virtual ~Controller() = default;
  /// Short registry name, e.g. "rafi".
  [[nodiscard]] virtual std::string Name() const = 0;
  /// Forgets all state and adopts a new setup; called before every run.
  virtual void Reset(const ControllerSetup& setup) = 0;
  /// Heading change for the next step, rad.
  [[nodiscard]] virtual double Decide(const StepInput& in) = 0;
};

}  // namespace mdptrack::sim
