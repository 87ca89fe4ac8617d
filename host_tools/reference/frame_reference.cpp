#include "reference/frame_reference.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace mdptrack::reference {

AirRelativeMotionReference RelativeToAirMassReference(double course_rad, double speed_m_s,
                                                      double accel_m_s2, Vec2 wind_m_s,
                                                      double course_floor_m_s) {
  AirRelativeMotionReference out{course_rad, speed_m_s, accel_m_s2, false};
  if (wind_m_s.x == 0.0 && wind_m_s.y == 0.0) return out;
  const Vec2 relative = std::max(speed_m_s, 0.0) * UnitFromAngle(course_rad) - wind_m_s;
  out.speed_m_s = Norm(relative);
  out.course_kept = out.speed_m_s < course_floor_m_s;
  if (!out.course_kept) out.course_rad = std::atan2(relative.y, relative.x);
  out.accel_m_s2 = accel_m_s2 * std::cos(course_rad - out.course_rad);
  return out;
}

GridStateReference NearestGridState(const model::ModelParams& p, Vec2 uav_m, double uav_heading_rad,
                                    Vec2 target_m, double target_course_rad,
                                    double target_speed_m_s) {
  GridStateReference s;
  const Vec2 d = uav_m - target_m;
  const double c = std::cos(target_course_rad);
  const double sn = std::sin(target_course_rad);
  const Vec2 rel{c * d.x + sn * d.y, -sn * d.x + c * d.y};
  const double cell_m = 1e-3 * p.cell_mm;
  const double fx = std::round(rel.x / cell_m) + (p.grid_vertices_x - 1) / 2;
  const double fy = std::round(rel.y / cell_m) + (p.grid_vertices_y - 1) / 2;
  s.position_m = rel;
  s.in_grid = fx >= 0.0 && fx < p.grid_vertices_x && fy >= 0.0 && fy < p.grid_vertices_y;
  if (s.in_grid) {
    s.ix = static_cast<int32_t>(fx);
    s.iy = static_cast<int32_t>(fy);
  }
  const double step = 2.0 * std::numbers::pi / p.heading_count;
  const double theta = WrapPi(uav_heading_rad - target_course_rad);
  auto k = static_cast<int32_t>(std::round(theta / step)) % p.heading_count;
  if (k < 0) k += p.heading_count;
  s.heading = k;
  double best = 1e300;
  for (int32_t i = 0; i < p.target_speed_count; ++i) {
    const double err = std::abs(1e-3 * p.target_speed_mm_s[i] - target_speed_m_s);
    if (err < best) {
      best = err;
      s.speed_index = i;
    }
  }
  return s;
}

}  // namespace mdptrack::reference
