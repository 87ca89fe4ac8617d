#include "sim/baselines.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace mdptrack::sim {
namespace {

/// The target estimate after this observation; invalid between decision instants (the call
/// only fuses) and before the first observation (fly straight).
BaselineEstimate Estimate(BaselineEstimator& est, const StepInput& in) {
  BaselineEstimate e = est.Update(in.t_s, in.obs_m, in.decision);
  if (!in.decision) e.valid = false;
  return e;
}

/// The wind estimate, zero in still air.
Vec2 WindOf(const StepInput& in) { return in.wind_m_s.value_or(Vec2{}); }

}  // namespace

RafiController::RafiController(BaselineEstimatorKind estimator) : est_(estimator, 5.0) {}

void RafiController::Reset(const ControllerSetup& setup) {
  setup_ = setup;
  est_ = BaselineEstimator(est_.kind(), setup.noise_variance_m2);
}

double RafiController::Decide(const StepInput& in) {
  const BaselineEstimate e = Estimate(est_, in);
  if (!e.valid) return 0.0;
  const Airframe& a = setup_.airframe;
  // In the air mass's frame the UAV flies the still-air plant and the target moves at its
  // velocity relative to the air.
  const Vec2 predicted = e.position_m + a.step_s * (e.velocity_m_s - WindOf(in));
  const Vec2 to_target = predicted - in.uav_position_m;
  const double d = Norm(to_target);
  if (d <= a.min_turn_radius_m) return 0.0;
  const double bearing = std::atan2(to_target.y, to_target.x);
  const double offset = std::asin(a.min_turn_radius_m / d);
  const double left = WrapPi(bearing + offset - in.uav_heading_rad);
  const double right = WrapPi(bearing - offset - in.uav_heading_rad);
  return QuantiseHeadingChange(std::abs(left) < std::abs(right) ? left : right, a);
}

HeuristicController::HeuristicController(BaselineEstimatorKind estimator) : est_(estimator, 5.0) {}

void HeuristicController::Reset(const ControllerSetup& setup) {
  setup_ = setup;
  est_ = BaselineEstimator(est_.kind(), setup.noise_variance_m2);
}

double HeuristicController::Decide(const StepInput& in) {
  const BaselineEstimate e = Estimate(est_, in);
  if (!e.valid) return 0.0;
  const Airframe& a = setup_.airframe;
  // Air-mass frame, as rafi.
  const Vec2 predicted = e.position_m + a.step_s * (e.velocity_m_s - WindOf(in));
  double best_change = 0.0;
  double best_err = std::numeric_limits<double>::infinity();
  // Ties go to the smaller turn: actions are visited 0, -1, +1, -2, +2, ...
  for (int32_t i = 0; i <= 2 * a.max_action_steps; ++i) {
    const int32_t steps = (i % 2 == 0 ? 1 : -1) * ((i + 1) / 2);
    const double change = steps * a.heading_step_rad;
    const UavState next = StepUav({in.uav_position_m, in.uav_heading_rad}, change, a);
    const double err = std::abs(Norm(next.position_m - predicted) - a.min_turn_radius_m);
    if (err < best_err) {
      best_err = err;
      best_change = change;
    }
  }
  return best_change;
}

LgvfController::LgvfController(BaselineEstimatorKind estimator) : est_(estimator, 5.0) {}

void LgvfController::Reset(const ControllerSetup& setup) {
  setup_ = setup;
  est_ = BaselineEstimator(est_.kind(), setup.noise_variance_m2);
}

double LgvfController::Decide(const StepInput& in) {
  const BaselineEstimate e = Estimate(est_, in);
  if (!e.valid) return 0.0;
  const Airframe& a = setup_.airframe;
  // Evaluate the field half a step ahead: the heading is held for the whole step.
  const double lead_s = 0.5 * a.step_s;
  // Air-mass frame: the field is flown with the target's velocity relative to the air, so
  // the commanded air velocity plus the wind is the field's ground velocity (Frew, Lawrence
  // & Morris 2008, the wind term).
  const Vec2 vt = e.velocity_m_s - WindOf(in);
  const Vec2 target = e.position_m + lead_s * vt;
  const Vec2 uav =
      in.uav_position_m + (a.uav_speed_m_s * lead_s) * UnitFromAngle(in.uav_heading_rad);
  const Vec2 r = uav - target;
  const double rho = std::max(Norm(r), 1e-6);
  const double rd = a.min_turn_radius_m;
  const double k = -1.0 / (rho * (rho * rho + rd * rd));
  const Vec2 field{k * (r.x * (rho * rho - rd * rd) + r.y * (2.0 * rho * rd)),
                   k * (r.y * (rho * rho - rd * rd) - r.x * (2.0 * rho * rd))};
  const double fn = Norm(field);
  const Vec2 dir = fn > 0.0 ? (1.0 / fn) * field : Vec2{-r.x / rho, -r.y / rho};
  // Air velocity alpha * dir + v_t with |.| = u: alpha = -dir.v + sqrt((dir.v)^2 - |v|^2 + u^2).
  const double dv = Dot(dir, vt);
  const double disc = dv * dv - Dot(vt, vt) + a.uav_speed_m_s * a.uav_speed_m_s;
  const double alpha = std::max(0.0, -dv + std::sqrt(std::max(0.0, disc)));
  const Vec2 cmd = alpha * dir + vt;
  const double desired = std::atan2(cmd.y, cmd.x);
  return QuantiseHeadingChange(WrapPi(desired - in.uav_heading_rad), a);
}

L1Controller::L1Controller(BaselineEstimatorKind estimator, double period_s, double damping)
    : est_(estimator, 5.0), period_s_(period_s), damping_(damping) {}

void L1Controller::Reset(const ControllerSetup& setup) {
  setup_ = setup;
  est_ = BaselineEstimator(est_.kind(), setup.noise_variance_m2);
}

double L1Controller::Decide(const StepInput& in) {
  const BaselineEstimate e = Estimate(est_, in);
  if (!e.valid) return 0.0;
  const Airframe& a = setup_.airframe;
  constexpr double kDirection = 1.0;  // counter-clockwise loiter
  const Vec2 rel_pos = in.uav_position_m - e.position_m;
  // Ground-speed based, as the autopilots' L1 flies in wind: the UAV's ground velocity (air
  // velocity plus the wind) relative to the target.
  const Vec2 rel_vel =
      a.uav_speed_m_s * UnitFromAngle(in.uav_heading_rad) + WindOf(in) - e.velocity_m_s;
  const double speed = std::max(Norm(rel_vel), 0.1);
  const double range = std::max(Norm(rel_pos), 1e-6);
  const Vec2 out_unit = (1.0 / range) * rel_pos;  // from the target to the UAV
  const double radius = a.min_turn_radius_m;
  const double omega = 2.0 * std::numbers::pi / period_s_;
  const double l1_m = damping_ * period_s_ * speed / std::numbers::pi;
  const double k_l1 = 4.0 * damping_ * damping_;
  // Capture: L1 pursuit of the centre; Nu is the angle from the velocity to the centre.
  const double cross_v = Cross(out_unit, rel_vel);  // tangential speed, CCW positive
  const double radial_v = Dot(out_unit, rel_vel);   // outward speed
  const double nu =
      std::clamp(std::atan2(cross_v, -radial_v), -std::numbers::pi / 2.0, std::numbers::pi / 2.0);
  // Signs: a positive lateral acceleration turns left (CCW). The centre lies to the left of
  // the velocity when cross(v, -e) > 0, i.e. when cross(e, v) > 0.
  const double acc_capture = k_l1 * speed * speed / l1_m * std::sin(nu);
  // Circle: PD on the radial error plus the centripetal term.
  const double err = range - radius;
  double pd = err * omega * omega + radial_v * 2.0 * damping_ * omega;
  const double v_tangent = cross_v * kDirection;
  // Moving outward on the wrong side of the orbit: never push further out.
  if (radial_v > 0.0 && v_tangent < 0.0) pd = std::max(pd, 0.0);
  const double centripetal = v_tangent * v_tangent / std::max(0.5 * radius, radius + err);
  const double acc_circle = kDirection * (pd + centripetal);
  const bool capture = err > 0.0 && kDirection * acc_capture < kDirection * acc_circle;
  const double acc = capture ? acc_capture : acc_circle;
  const double turn = acc / a.uav_speed_m_s * a.step_s;
  return QuantiseHeadingChange(turn, a);
}

NpfgController::NpfgController(BaselineEstimatorKind estimator, double track_error_time_s)
    : est_(estimator, 5.0), track_error_time_s_(track_error_time_s) {}

void NpfgController::Reset(const ControllerSetup& setup) {
  setup_ = setup;
  est_ = BaselineEstimator(est_.kind(), setup.noise_variance_m2);
}

double NpfgController::Decide(const StepInput& in) {
  const BaselineEstimate e = Estimate(est_, in);
  if (!e.valid) return 0.0;
  const Airframe& a = setup_.airframe;
  const double u = a.uav_speed_m_s;
  // The target's frame: the path is the R_min circle (counter-clockwise) around the target,
  // and the air mass moves over it at the wind minus the target's velocity.
  const Vec2 flow = WindOf(in) - e.velocity_m_s;
  // Evaluate half a step ahead, as lgvf: the heading is held for the whole step.
  const double lead_s = 0.5 * a.step_s;
  const Vec2 rel = in.uav_position_m + (lead_s * u) * UnitFromAngle(in.uav_heading_rad) +
                   lead_s * flow - e.position_m;
  const double range = std::max(Norm(rel), 1e-6);
  const Vec2 out_unit = (1.0 / range) * rel;
  const Vec2 tangent{-out_unit.y, out_unit.x};
  const double track_error_m = range - a.min_turn_radius_m;  // > 0 outside the circle
  const Vec2 to_path = track_error_m > 0.0 ? -1.0 * out_unit : out_unit;
  // Track-error boundary from the ground speed along the path, so the approach is as steep
  // as the speed allows; bearing: along the tangent on the path, straight at the path beyond
  // the boundary, blended by the square of the remaining normalised distance.
  const Vec2 ground = u * UnitFromAngle(in.uav_heading_rad) + flow;
  const double boundary_m = std::max(track_error_time_s_ * std::max(Norm(ground), 1.0), 1.0);
  const double normalised = std::min(std::abs(track_error_m) / boundary_m, 1.0);
  const double look_ahead_rad = 0.5 * std::numbers::pi * (normalised - 1.0) * (normalised - 1.0);
  const Vec2 bearing = std::cos(look_ahead_rad) * to_path + std::sin(look_ahead_rad) * tangent;
  // The air velocity whose sum with the flow lies along the bearing: cancel the flow across
  // the bearing, the rest of the airspeed along it. When the flow across the bearing exceeds
  // the airspeed no heading reaches the bearing; head straight against the cross flow, the
  // least drift away from it (the run-away prevention of the method).
  const Vec2 normal{-bearing.y, bearing.x};
  const double cross_flow = Dot(flow, normal);
  Vec2 air;
  if (std::abs(cross_flow) < u) {
    const double across = -cross_flow / u;
    air = std::sqrt(1.0 - across * across) * bearing + across * normal;
  } else {
    air = (cross_flow > 0.0 ? -1.0 : 1.0) * normal;
  }
  const double desired = std::atan2(air.y, air.x);
  return QuantiseHeadingChange(WrapPi(desired - in.uav_heading_rad), a);
}

}  // namespace mdptrack::sim
