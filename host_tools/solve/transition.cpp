#include "solve/transition.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace mdptrack::solve {
namespace {

int32_t WrapHeading(int32_t heading, int32_t count) {
  const int32_t r = heading % count;
  return r < 0 ? r + count : r;
}

// cos/sin of 2*pi*j/m for j in [0, m/2], evaluated in the first quadrant and extended by
// symmetry; the axis directions are exact.
void HeadingTrig(int32_t j, int32_t m, double* cos_out, double* sin_out) {
  const int32_t quarter = m / 4;
  const bool second_quadrant = j > quarter;
  const int32_t jj = second_quadrant ? m / 2 - j : j;
  double c = 0.0;
  double s = 0.0;
  if (jj == 0) {
    c = 1.0;
  } else if (jj == quarter) {
    s = 1.0;
  } else {
    const double angle_rad =
        2.0 * std::numbers::pi * static_cast<double>(jj) / static_cast<double>(m);
    c = std::cos(angle_rad);
    s = std::sin(angle_rad);
  }
  *cos_out = second_quadrant ? -c : c;
  *sin_out = s;
}

// Eq. (1): inverse-distance weights of the 4 corners of the unit cell for the fractional
// position (fx, fy) in [0, 1)^2; order (0,0), (1,0), (0,1), (1,1).
std::array<double, 4> CellWeights(double fx, double fy, double cell_m, double epsilon_m) {
  std::array<double, 4> inv{};
  double total = 0.0;
  for (int32_t corner = 0; corner < 4; ++corner) {
    const double ex = (fx - static_cast<double>(corner & 1)) * cell_m;
    const double ey = (fy - static_cast<double>(corner >> 1)) * cell_m;
    const double distance_m = std::sqrt(ex * ex + ey * ey) + epsilon_m;
    inv[static_cast<size_t>(corner)] = 1.0 / distance_m;
    total += inv[static_cast<size_t>(corner)];
  }
  for (double& w : inv) w /= total;
  return inv;
}

PositionStencil BuildUpperStencil(double dx_m, double dy_m, double cell_m, double epsilon_m) {
  const double gx = dx_m / cell_m;
  const double gy = dy_m / cell_m;
  const double ox = std::floor(gx);
  const double oy = std::floor(gy);
  const double fx = gx - ox;
  const double fy = gy - oy;
  const auto ix = static_cast<int32_t>(ox);
  const auto iy = static_cast<int32_t>(oy);
  const std::array<double, 4> w = CellWeights(fx, fy, cell_m, epsilon_m);
  PositionStencil s{};
  if (fy != 0.0) {
    s.point_count = 4;
    s.points[0] = {ix, iy, w[0]};
    s.points[1] = {ix + 1, iy, w[1]};
    s.points[2] = {ix, iy + 1, w[2]};
    s.points[3] = {ix + 1, iy + 1, w[3]};
    return s;
  }
  // On a grid line: average of the cell above (weights w) and its mirror image below.
  s.point_count = 6;
  s.points[0] = {ix, iy, w[0]};
  s.points[1] = {ix + 1, iy, w[1]};
  s.points[2] = {ix, iy + 1, 0.5 * w[2]};
  s.points[3] = {ix + 1, iy + 1, 0.5 * w[3]};
  s.points[4] = {ix, iy - 1, 0.5 * w[2]};
  s.points[5] = {ix + 1, iy - 1, 0.5 * w[3]};
  return s;
}

}  // namespace

Transition::Transition(const model::ModelParams& params, int32_t target_speed_mm_s)
    : params_(params),
      target_speed_mm_s_(target_speed_mm_s),
      stencils_(static_cast<size_t>(params.heading_count)),
      discount_(static_cast<double>(params.discount_ppm) * 1e-6),
      heading_keep_(static_cast<double>(params.heading_keep_ppm) * 1e-6),
      heading_side_(0.5 * (1.0 - static_cast<double>(params.heading_keep_ppm) * 1e-6)) {
  const int32_t m = params.heading_count;
  const double u_m_s = static_cast<double>(params.uav_speed_mm_s) * 1e-3;
  const double v_m_s = static_cast<double>(target_speed_mm_s) * 1e-3;
  const double dt_s = static_cast<double>(params.step_ms) * 1e-3;
  const double cell_m = static_cast<double>(params.cell_mm) * 1e-3;
  const double epsilon_m = static_cast<double>(params.distance_epsilon_um) * 1e-6;
  for (int32_t j = 0; j <= m / 2; ++j) {
    double c = 0.0;
    double s = 0.0;
    HeadingTrig(j, m, &c, &s);
    stencils_[static_cast<size_t>(j)] =
        BuildUpperStencil(dt_s * (u_m_s * c - v_m_s), dt_s * u_m_s * s, cell_m, epsilon_m);
  }
  for (int32_t j = m / 2 + 1; j < m; ++j) {
    PositionStencil mirrored = stencils_[static_cast<size_t>(m - j)];
    for (int32_t p = 0; p < mirrored.point_count; ++p) {
      mirrored.points[static_cast<size_t>(p)].dy_cells =
          -mirrored.points[static_cast<size_t>(p)].dy_cells;
    }
    stencils_[static_cast<size_t>(j)] = mirrored;
  }
  for (const PositionStencil& s : stencils_) {
    for (const StencilPoint& p : s.points) {
      reach_cells_ = std::max({reach_cells_, std::abs(p.dx_cells), std::abs(p.dy_cells)});
    }
  }
}

double Transition::Reward(int32_t ix, int32_t iy) const {
  const double cell_m = static_cast<double>(params_.cell_mm) * 1e-3;
  const double x_m = static_cast<double>(ix - (params_.grid_vertices_x - 1) / 2) * cell_m;
  const double y_m = static_cast<double>(iy - (params_.grid_vertices_y - 1) / 2) * cell_m;
  return static_cast<double>(params_.c_max_mm) * 1e-3 - std::sqrt(x_m * x_m + y_m * y_m);
}

void QValues(const Transition& transition, std::span<const double> value, int32_t ix, int32_t iy,
             int32_t heading, std::span<double> q_out) {
  const model::ModelParams& p = transition.params();
  const int32_t nx = p.grid_vertices_x;
  const int32_t ny = p.grid_vertices_y;
  const int32_t m = p.heading_count;
  const int32_t half = model::MaxActionSteps(p);
  ix = std::clamp(ix, 0, nx - 1);
  iy = std::clamp(iy, 0, ny - 1);
  heading = WrapHeading(heading, m);
  const size_t count = std::min(q_out.size(), static_cast<size_t>(p.action_count));
  if (value.size() < model::StatesPerSpeed(p)) {
    for (size_t i = 0; i < count; ++i) q_out[i] = std::numeric_limits<double>::quiet_NaN();
    return;
  }
  const double reward = transition.Reward(ix, iy);
  for (size_t slot = 0; slot < count; ++slot) {
    const int32_t action = static_cast<int32_t>(slot) - half;
    const int32_t j = WrapHeading(heading + action, m);
    const int32_t j_minus = WrapHeading(j - 1, m);
    const int32_t j_plus = WrapHeading(j + 1, m);
    const PositionStencil& s = transition.stencil(j);
    double acc = 0.0;
    for (const StencilPoint& point : s.points) {
      const int32_t vx = std::clamp(ix + point.dx_cells, 0, nx - 1);
      const int32_t vy = std::clamp(iy + point.dy_cells, 0, ny - 1);
      const double w = HeadingMix(transition.heading_keep(), transition.heading_side(),
                                  value[model::StateIndex(p, vx, vy, j)],
                                  value[model::StateIndex(p, vx, vy, j_minus)],
                                  value[model::StateIndex(p, vx, vy, j_plus)]);
      acc += point.weight * w;
    }
    q_out[slot] = reward + transition.discount() * acc;
  }
}

void QValues(const model::ModelParams& params, int32_t target_speed_mm_s,
             std::span<const double> value, int32_t ix, int32_t iy, int32_t heading,
             std::span<double> q_out) {
  const Transition transition(params, target_speed_mm_s);
  QValues(transition, value, ix, iy, heading, q_out);
}

std::vector<RowEntry> TransitionRow(const Transition& transition, int32_t ix, int32_t iy,
                                    int32_t heading, int32_t action) {
  const model::ModelParams& p = transition.params();
  const int32_t m = p.heading_count;
  const int32_t j = WrapHeading(heading + action, m);
  const PositionStencil& s = transition.stencil(j);
  const int32_t next_headings[3] = {j, WrapHeading(j - 1, m), WrapHeading(j + 1, m)};
  const double heading_prob[3] = {transition.heading_keep(), transition.heading_side(),
                                  transition.heading_side()};
  std::vector<RowEntry> row;
  for (int32_t h = 0; h < 3; ++h) {
    for (int32_t k = 0; k < s.point_count; ++k) {
      const StencilPoint& point = s.points[static_cast<size_t>(k)];
      const int32_t vx = std::clamp(ix + point.dx_cells, 0, p.grid_vertices_x - 1);
      const int32_t vy = std::clamp(iy + point.dy_cells, 0, p.grid_vertices_y - 1);
      row.push_back(
          {model::StateIndex(p, vx, vy, next_headings[h]), heading_prob[h] * point.weight});
    }
  }
  std::sort(row.begin(), row.end(),
            [](const RowEntry& a, const RowEntry& b) { return a.state < b.state; });
  std::vector<RowEntry> merged;
  for (const RowEntry& e : row) {
    if (e.probability == 0.0) continue;
    if (!merged.empty() && merged.back().state == e.state) {
      merged.back().probability += e.probability;
    } else {
      merged.push_back(e);
    }
  }
  return merged;
}

}  // namespace mdptrack::solve
