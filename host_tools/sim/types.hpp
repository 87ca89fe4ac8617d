#pragma once
/// Plain double-precision types shared by the simulator, the baselines and the guide command.
///
/// World frame: x east, y north, metres; headings counter-clockwise from +x, radians.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>

#include "mdptrack/model/model_params.hpp"
#include "reference/geometry.hpp"

namespace mdptrack::sim {

// The simulator speaks the references' double vocabulary (reference/geometry.hpp).
using reference::Cross;
using reference::Dot;
using reference::Norm;
using reference::UnitFromAngle;
using reference::Vec2;
using reference::WrapPi;

/// The UAV's state in the world frame.
struct UavState {
  Vec2 position_m;
  double heading_rad = 0.0;  ///< Heading through the air (yaw), CCW from +x, not wrapped.
};

/// The airframe as the simulator and every controller see it, in doubles, derived from the
/// shared integer model (lib/model).
struct Airframe {
  double uav_speed_m_s = 12.0;      ///< Constant airspeed u.
  double min_turn_radius_m = 60.0;  ///< R_min, the orbit radius of the baselines.
  double step_s = 1.0;              ///< Decision step Delta_T.
  double heading_step_rad = 2.0 * std::numbers::pi / 64.0;  ///< 2*pi / heading_count.
  int32_t max_action_steps = 2;  ///< Actions are {-n..n} * heading_step_rad.
  double c_max_m = 300.0;        ///< Camera range C_max.
};

/// Airframe of a validated model.
[[nodiscard]] inline Airframe AirframeFromModel(const model::ModelParams& p) {
  Airframe a;
  a.uav_speed_m_s = 1e-3 * p.uav_speed_mm_s;
  a.min_turn_radius_m = 1e-3 * p.min_turn_radius_mm;
  a.step_s = 1e-3 * p.step_ms;
  a.heading_step_rad = 2.0 * std::numbers::pi / p.heading_count;
  a.max_action_steps = model::MaxActionSteps(p);
  a.c_max_m = 1e-3 * p.c_max_mm;
  return a;
}

/// The paper's transition: apply the heading change, then fly straight through the air for
/// one step. In wind the air mass carries the UAV by `wind_displacement_m` over the step
/// (WindSeries::Displacement), so its ground velocity is its air velocity plus the wind.
[[nodiscard]] inline UavState StepUav(const UavState& s, double heading_change_rad,
                                      const Airframe& a, Vec2 wind_displacement_m = {}) {
  UavState next;
  next.heading_rad = s.heading_rad + heading_change_rad;
  next.position_m = s.position_m + (a.uav_speed_m_s * a.step_s) * UnitFromAngle(next.heading_rad);
  if (wind_displacement_m.x != 0.0 || wind_displacement_m.y != 0.0) {
    next.position_m = next.position_m + wind_displacement_m;
  }
  return next;
}

/// Index of the action nearest to a desired heading change, clamped to the airframe's
/// limit: an integer in [-max_action_steps, max_action_steps]. NaN maps to 0 (fly straight).
[[nodiscard]] inline int32_t NearestActionSteps(double desired_change_rad, const Airframe& a) {
  if (!std::isfinite(desired_change_rad)) return 0;
  const double steps = std::round(WrapPi(desired_change_rad) / a.heading_step_rad);
  const double lim = static_cast<double>(a.max_action_steps);
  return static_cast<int32_t>(std::clamp(steps, -lim, lim));
}

/// The heading change of the action nearest to a desired change (see NearestActionSteps).
[[nodiscard]] inline double QuantiseHeadingChange(double desired_change_rad, const Airframe& a) {
  return NearestActionSteps(desired_change_rad, a) * a.heading_step_rad;
}

}  // namespace mdptrack::sim
