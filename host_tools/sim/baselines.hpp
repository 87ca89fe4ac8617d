#pragma once
/// The comparison guidance laws of the paper and of common autopilots, in double precision.
/// Each answers with one of the airframe's actions, at decision instants (between them a
/// call only fuses its observation). Each is wind-aware at its best when it gets a wind
/// estimate: rafi, heuristic and lgvf plan in the air mass's frame (the target's velocity
/// relative to the air), l1 on ground velocities as the autopilots' L1 does, npfg solves for
/// the air heading that makes good its bearing over the ground. Each law's default estimator is the
/// better of the two (BaselineEstimatorKind) on the three paper paths, 5 seeds, mean RMSE:
///   rafi       finite difference 347 m vs Kalman 395 m (sum over the three paths);
///   heuristic  finite difference 349 m vs Kalman 363 m;
///   lgvf       Kalman 505 m vs finite difference 509 m;
///   l1         Kalman (its PD terms amplify the finite difference's noise).

#include <string>

#include "sim/baseline_estimator.hpp"
#include "sim/controller.hpp"

namespace mdptrack::sim {

/// Rafi et al.: steer onto the tangent of the R_min circle around the target predicted one
/// step ahead (the tangent needing the smaller turn); fly straight while inside the circle.
class RafiController final : public Controller {
 public:
  explicit RafiController(
      BaselineEstimatorKind estimator = BaselineEstimatorKind::kFiniteDifference);
  [[nodiscard]] std::string Name() const override { return "rafi"; }
  void Reset(const ControllerSetup& setup) override;
  [[nodiscard]] double Decide(const StepInput& in) override;

 private:
  ControllerSetup setup_;
  BaselineEstimator est_;
};

/// The paper's heuristic: of the actions, take the one whose next UAV position is closest to
/// R_min from the target predicted one step ahead, x_{k+1} = x_k + dT v_k.
class HeuristicController final : public Controller {
 public:
  explicit HeuristicController(
      BaselineEstimatorKind estimator = BaselineEstimatorKind::kFiniteDifference);
  [[nodiscard]] std::string Name() const override { return "heuristic"; }
  void Reset(const ControllerSetup& setup) override;
  [[nodiscard]] double Decide(const StepInput& in) override;

 private:
  ControllerSetup setup_;
  BaselineEstimator est_;
};

/// Lyapunov guidance vector field (Lawrence; Frew, Lawrence & Morris 2008): a counter-
/// clockwise field converging to the R_min circle around the target, evaluated in the
/// target's frame; the moving-target correction adds the target velocity and rescales the
/// field so the commanded ground speed equals the UAV's airspeed.
class LgvfController final : public Controller {
 public:
  explicit LgvfController(BaselineEstimatorKind estimator = BaselineEstimatorKind::kKalman);
  [[nodiscard]] std::string Name() const override { return "lgvf"; }
  void Reset(const ControllerSetup& setup) override;
  [[nodiscard]] double Decide(const StepInput& in) override;

 private:
  ControllerSetup setup_;
  BaselineEstimator est_;
};

/// L1-style loiter around the moving target (the capture / circle logic of ArduPilot's and
/// PX4's L1 loiter, written from its published description), on velocities relative to the
/// target; the lateral acceleration becomes a turn rate a / u over one step.
class L1Controller final : public Controller {
 public:
  /// period_s and damping as the autopilots' L1 period and damping parameters.
  explicit L1Controller(BaselineEstimatorKind estimator = BaselineEstimatorKind::kKalman,
                        double period_s = 12.0, double damping = 0.75);
  [[nodiscard]] std::string Name() const override { return "l1"; }
  void Reset(const ControllerSetup& setup) override;
  [[nodiscard]] double Decide(const StepInput& in) override;

 private:
  ControllerSetup setup_;
  BaselineEstimator est_;
  double period_s_;
  double damping_;
};

/// Nonlinear path following guidance (the idea of Stastny & Siegwart 2019, PX4's NPFG) on
/// the counter-clockwise R_min circle around the moving target, in the target's frame: a
/// bearing that blends the circle's tangent with the direction to the circle by the track
/// error over a boundary proportional to the ground speed, then the air heading whose air
/// velocity plus the flow (wind minus target velocity) lies along that bearing; when the
/// cross flow exceeds the airspeed, it heads against the cross flow. Evaluated half a step
/// ahead, answered with the nearest action.
class NpfgController final : public Controller {
 public:
  /// track_error_time_s: the track-error boundary is this many seconds of ground speed.
  explicit NpfgController(BaselineEstimatorKind estimator = BaselineEstimatorKind::kKalman,
                          double track_error_time_s = 5.0);
  [[nodiscard]] std::string Name() const override { return "npfg"; }
  void Reset(const ControllerSetup& setup) override;
  [[nodiscard]] double Decide(const StepInput& in) override;

 private:
  ControllerSetup setup_;
  BaselineEstimator est_;
  double track_error_time_s_;
};

}  // namespace mdptrack::sim
