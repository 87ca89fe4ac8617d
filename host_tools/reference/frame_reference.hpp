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

/// frame::ToTargetFrame then frame::ToGridState, in double. params must pass model::Validate.
/// @param[in] uav_m, target_m [m] world positions; uav_heading_rad, target_course_rad [rad]
/// any value; target_speed_m_s [m/s].
[[nodiscard]] GridStateReference NearestGridState(const model::ModelParams& params, Vec2 uav_m,
                                                  double uav_heading_rad, Vec2 target_m,
                                                  double target_course_rad,
                                                  double target_speed_m_s);

}  // namespace mdptrack::reference
