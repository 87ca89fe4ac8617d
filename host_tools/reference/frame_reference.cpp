#include "reference/frame_reference.hpp"

#include <cmath>
#include <numbers>

namespace mdptrack::reference {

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
