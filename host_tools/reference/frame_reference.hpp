#pragma once
/// The double twin of lib/frame: the UAV in the target frame (origin at the target, +x along
/// its course) and the nearest grid vertex, heading index and table speed (lib/model's
/// conventions). Ties round half away from zero (std::round); lib/frame's ties and its
/// rounding of the position to whole millimetres differ only on rounding boundaries.

#include <cstdint>

#include "mdptrack/model/model_params.hpp"
#include "reference/geometry.hpp"

namespace mdptrack::reference {

/// The twin of frame::GridState, with the continuous target-frame position.
struct GridStateReference {
  bool in_grid = false;  ///< False when the nearest vertex lies off the grid.
  int32_t ix = 0;        ///< Nearest vertex; 0 when off the grid.
  int32_t iy = 0;
  int32_t heading = 0;      ///< Nearest heading index, in [0, heading_count).
  int32_t speed_index = 0;  ///< Nearest solved target speed (ties go to the lower one).
  Vec2 position_m;          ///< The UAV in the target frame, continuous, metres.
};

/// The twin of frame::AirRelativeMotion.
struct AirRelativeMotionReference {
  double course_rad = 0.0;  ///< Of v - w, or the ground course when course_kept.
  double speed_m_s = 0.0;   ///< |v - w|.
  double accel_m_s2 = 0.0;  ///< a * cos(ground course - course_rad).
  bool course_kept = false;
};

/// frame::RelativeToAirMass in double: v = speed (cos, sin)(course), the motion of v - wind;
/// below course_floor_m_s the ground course is kept. A zero wind returns the ground motion.
/// @param[in] course_rad [rad], speed_m_s [m/s], accel_m_s2 [m/s^2] the ground motion;
/// wind_m_s [m/s] the air mass's velocity; course_floor_m_s [m/s].
[[nodiscard]] AirRelativeMotionReference RelativeToAirMassReference(
    double course_rad, double speed_m_s, double accel_m_s2, Vec2 wind_m_s, double course_floor_m_s);

/// frame::ToTargetFrame then frame::ToGridState, in double. params must pass model::Validate.
/// @param[in] uav_m, target_m [m] world positions; uav_heading_rad, target_course_rad [rad]
/// any value; target_speed_m_s [m/s].
[[nodiscard]] GridStateReference NearestGridState(const model::ModelParams& params, Vec2 uav_m,
                                                  double uav_heading_rad, Vec2 target_m,
                                                  double target_course_rad,
                                                  double target_speed_m_s);

}  // namespace mdptrack::reference
