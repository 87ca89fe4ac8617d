#include "reference/corridor_reference.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "mdptrack/fixed/rounding.hpp"
#include "mdptrack/refine/coarse_lookup.hpp"

namespace mdptrack::reference {
namespace {

using fixed::Clamp;
using refine::WrapHeadingIndex;
constexpr size_t Idx(int32_t i) { return static_cast<size_t>(i); }

struct Stencil {
  double dx = 0.0;  // displacement, fine cells
  double dy = 0.0;
  int32_t floor_x = 0;
  int32_t floor_y = 0;
  std::array<double, 4> w{};
};

// Runs the fixed-point Init() checks on a throw-away arena, so both refuse the same inputs;
// on success *effective is the config the fixed-point engine uses (its defaults filled in).
refine::CorridorStatus Check(const model::ModelParams& params, const refine::CorridorConfig& config,
                             const refine::CorridorShape& s, refine::CorridorConfig* effective) {
  if (s.horizon_steps < 1 || s.horizon_steps > 64 || s.half_width_cells < 1 ||
      s.half_width_cells > 32 || s.half_band_headings < 1 || s.half_band_headings > 32 ||
      s.max_action_steps < 0 || 2 * s.max_action_steps + 1 > model::kMaxActions) {
    return refine::CorridorStatus::kBadConfig;
  }
  const auto cells = Idx((2 * s.half_width_cells + 1) * (2 * s.half_width_cells + 1));
  const auto band = Idx(2 * s.half_band_headings + 1);
  const auto layers = Idx(s.horizon_steps + 1);
  const auto padded = Idx((2 * s.half_width_cells + 3) * (2 * s.half_width_cells + 3));
  std::vector<int32_t> value(band * cells), blur((band + 2) * padded), tail(cells),
      spread((band + Idx(2 * s.max_action_steps)) * cells), reward(cells), cx(layers), cy(layers),
      hd(layers), ac(layers);
  std::vector<refine::HeadingStencil> st(Idx(model::kMaxHeadings));
  std::vector<uint8_t> valid(Idx(model::kMaxHeadings));
  refine::CorridorRefiner refiner(
      s, refine::CorridorArenaView{value, blur, spread, reward, tail, cx, cy, hd, ac, st, valid});
  const refine::CorridorStatus status = refiner.Init(params, config);
  *effective = refiner.config();
  return status;
}

}  // namespace

CorridorReferenceInput FromFixed(const refine::CorridorInput& input) {
  return CorridorReferenceInput{input.x_q16 / 65536.0, input.y_q16 / 65536.0, input.heading_index,
                                input.speed_q16 / 65536.0};
}

std::array<double, 4> StencilWeights(double fx, double fy, double eps) {
  const std::array<double, 4> dx{fx, 1.0 - fx, fx, 1.0 - fx};
  const std::array<double, 4> dy{fy, fy, 1.0 - fy, 1.0 - fy};
  std::array<double, 4> w{};
  double sum = 0.0;
  for (size_t c = 0; c < 4; ++c) {
    w[c] = 1.0 / (std::sqrt(dx[c] * dx[c] + dy[c] * dy[c]) + eps);
    sum += w[c];
  }
  for (double& x : w) x /= sum;
  return w;
}

CorridorReferenceResult CorridorReference(const model::ModelParams& p,
                                          const refine::CorridorConfig& config_in,
                                          const refine::CorridorShape& shape,
                                          const CorridorReferenceInput& input,
                                          const LookupCallback& lookup,
                                          const TerminalValueFn* terminal) {
  CorridorReferenceResult result;
  refine::CorridorConfig config;
  const refine::CorridorStatus init = Check(p, config_in, shape, &config);
  if (init != refine::CorridorStatus::kOk) {
    result.status = init;
    return result;
  }
  if (!lookup) {
    result.status = refine::CorridorStatus::kNoLookup;
    return result;
  }

  const int32_t m = p.heading_count;
  const int32_t amax = model::MaxActionSteps(p);
  const int32_t horizon = shape.horizon_steps;
  const int32_t hw = shape.half_width_cells;
  const int32_t width = 2 * hw + 1;
  const int32_t hb = shape.half_band_headings;
  const int32_t band = 2 * hb + 1;
  const auto cells = Idx(width * width);
  const double fine_m = config.fine_cell_mm / 1000.0;
  const double cell_m = p.cell_mm / 1000.0;
  const double u_step_m = p.uav_speed_mm_s / 1000.0 * (p.step_ms / 1000.0);
  const double dt_s = p.step_ms / 1000.0;
  const double eps_cells = p.distance_epsilon_um / 1e6 / fine_m;
  const double keep = p.heading_keep_ppm / 1e6;
  const double side = (1.0 - keep) / 2.0;
  const double gamma = p.discount_ppm / 1e6;
  const double c_max_m = p.c_max_mm / 1000.0;
  const double goal_m = config.goal_reward_q16 / 65536.0;

  const int32_t k0 = WrapHeadingIndex(input.heading_index, m);
  const double v = ClampSpeed(input.speed_m_s, config.max_speed_q16, &result.flags);
  const int32_t speed_index = NearestSpeedIndex(v, p);
  result.speed_index = speed_index;

  std::vector<Stencil> stencils(Idx(m));
  for (int32_t k = 0; k < m; ++k) {
    // Exact zeros at the cardinal headings (as the fixed-point table has): otherwise
    // cos(pi/2) = 6e-17 can move floor() across a vertex and change the stencil's far corners.
    const int32_t quarter = m / 4;
    const double phi = 2.0 * std::numbers::pi * (k % quarter) / m;
    const std::array<double, 4> c{std::cos(phi), -std::sin(phi), -std::cos(phi), std::sin(phi)};
    const std::array<double, 4> sn{std::sin(phi), std::cos(phi), -std::sin(phi), -std::cos(phi)};
    const auto quadrant = Idx(k / quarter);
    const double cos_phi =
        (k % quarter == 0) ? std::array<double, 4>{1, 0, -1, 0}[quadrant] : c[quadrant];
    const double sin_phi =
        (k % quarter == 0) ? std::array<double, 4>{0, 1, 0, -1}[quadrant] : sn[quadrant];
    Stencil& st = stencils[Idx(k)];
    st.dx = (u_step_m * cos_phi - v * dt_s) / fine_m;
    st.dy = u_step_m * sin_phi / fine_m;
    st.floor_x = static_cast<int32_t>(std::floor(st.dx));
    st.floor_y = static_cast<int32_t>(std::floor(st.dy));
    st.w = StencilWeights(st.dx - st.floor_x, st.dy - st.floor_y, eps_cells);
  }
  const auto stencil = [&](int32_t k) -> const Stencil& {
    return stencils[Idx(WrapHeadingIndex(k, m))];
  };

  const double x0 = input.x_m / fine_m;
  const double y0 = input.y_m / fine_m;
  const auto coarse_index = [&](double pos_cells, int32_t vertices) {
    const double rel = std::round(pos_cells * fine_m / cell_m);  // ties away, as lib/frame
    const double half = (vertices - 1) / 2;
    return static_cast<int32_t>(std::clamp(rel + half, 0.0, vertices - 1.0));
  };
  const auto lookup_action = [&](double px, double py, int32_t heading) {
    const int32_t a = lookup(speed_index, coarse_index(px, p.grid_vertices_x),
                             coarse_index(py, p.grid_vertices_y), WrapHeadingIndex(heading, m));
    if (a < -amax || a > amax) result.flags |= refine::kFlagLookupClamped;
    return Clamp(a, -amax, amax);
  };
  if (std::fabs(input.x_m) > p.grid_vertices_x * cell_m / 2 ||
      std::fabs(input.y_m) > p.grid_vertices_y * cell_m / 2) {
    result.status = refine::CorridorStatus::kOutsideGrid;
    result.lookup_action = lookup_action(x0, y0, k0);
    result.action = result.lookup_action;
    return result;
  }
  if (config.refine_max_speed_q16 > 0 && v > config.refine_max_speed_q16 / 65536.0) {
    result.status = refine::CorridorStatus::kSpeedGated;
    result.lookup_action = lookup_action(x0, y0, k0);
    result.action = result.lookup_action;
    return result;
  }

  result.center_x.resize(Idx(horizon + 1));
  result.center_y.resize(Idx(horizon + 1));
  result.heading.resize(Idx(horizon + 1));
  result.path_action.assign(Idx(horizon + 1), 0);
  double px = x0;
  double py = y0;
  int32_t k = k0;
  for (int32_t t = 0; t <= horizon; ++t) {
    result.center_x[Idx(t)] = static_cast<int32_t>(std::round(px));  // ties away from zero
    result.center_y[Idx(t)] = static_cast<int32_t>(std::round(py));
    result.heading[Idx(t)] = k;
    if (t == horizon) break;
    const int32_t a = lookup_action(px, py, k);
    result.path_action[Idx(t)] = a;
    px += stencil(k + a).dx;
    py += stencil(k + a).dy;
    k = WrapHeadingIndex(k + a, m);
  }
  const int32_t a0 = result.path_action[0];
  result.lookup_action = a0;
  result.action = a0;

  std::vector<double> reward(cells);
  std::vector<double> tail(cells);
  const auto reward_layer = [&](int32_t t) {
    for (int32_t iy = 0; iy < width; ++iy) {
      for (int32_t ix = 0; ix < width; ++ix) {
        const double gx = result.center_x[Idx(t)] - hw + ix;
        const double gy = result.center_y[Idx(t)] - hw + iy;
        reward[Idx(iy * width + ix)] = c_max_m - fine_m * std::sqrt(gx * gx + gy * gy);
      }
    }
  };
  std::vector<double> value(Idx(band) * cells);
  const int32_t padded_width = width + 2;
  const auto padded = Idx(padded_width * padded_width);
  std::vector<double> blur(Idx(band + 2) * padded);
  const auto tail_from_reward = [&]() {
    for (size_t c = 0; c < cells; ++c) tail[c] = reward[c] / (1.0 - gamma);
  };
  std::vector<double> spread(Idx(band + 2 * amax) * cells);
  // Padded planes: window plus a one-vertex ring; off the band and on the ring the value is
  // the exit value (tail) of the nearest window vertex.
  // With a terminal hook the exit value is instead the hook's value at the exit state itself
  // (the ring vertex's own position; for off-band planes the heading mix of the hook).
  int32_t value_layer = horizon;  // The corridor layer whose values `value` holds.
  const auto terminal_at = [&](int32_t t, int32_t wx, int32_t wy, int32_t heading_rel) {
    const double gx = result.center_x[Idx(t)] - hw + wx;
    const double gy = result.center_y[Idx(t)] - hw + wy;
    return (*terminal)(gx * fine_m, gy * fine_m, result.heading[Idx(t)] + heading_rel, v);
  };
  const auto blur_layer = [&]() {
    for (int32_t plane = 0; plane < band + 2; ++plane) {
      const bool off_band = plane == 0 || plane == band + 1;
      const int32_t centre = plane - 1;
      for (int32_t qy = 0; qy < padded_width; ++qy) {
        for (int32_t qx = 0; qx < padded_width; ++qx) {
          const size_t c = Idx(Clamp(qy - 1, 0, width - 1) * width + Clamp(qx - 1, 0, width - 1));
          const bool inside =
              !off_band && qy > 0 && qx > 0 && qy < padded_width - 1 && qx < padded_width - 1;
          double out = 0.0;
          if (terminal == nullptr) {
            out = tail[c];
            if (inside) {
              const double v_minus = centre - 1 >= 0 ? value[Idx(centre - 1) * cells + c] : tail[c];
              const double v_plus =
                  centre + 1 < band ? value[Idx(centre + 1) * cells + c] : tail[c];
              out = keep * value[Idx(centre) * cells + c] + side * (v_minus + v_plus);
            }
          } else {
            const int32_t h = centre - hb;
            const auto term = [&](int32_t dh) {
              return terminal_at(value_layer, qx - 1, qy - 1, h + dh);
            };
            if (inside) {
              const double v_minus =
                  centre - 1 >= 0 ? value[Idx(centre - 1) * cells + c] : term(-1);
              const double v_plus =
                  centre + 1 < band ? value[Idx(centre + 1) * cells + c] : term(1);
              out = keep * value[Idx(centre) * cells + c] + side * (v_minus + v_plus);
            } else {
              out = keep * term(0) + side * (term(-1) + term(1));
            }
          }
          blur[Idx(plane) * padded + Idx(qy * padded_width + qx)] = out;
        }
      }
    }
  };

  reward_layer(horizon);
  tail_from_reward();
  for (int32_t b = 0; b < band; ++b) {
    for (size_t c = 0; c < cells; ++c) {
      const auto wx = static_cast<int32_t>(c % Idx(width));
      const auto wy = static_cast<int32_t>(c / Idx(width));
      const double exit_m = terminal ? terminal_at(horizon, wx, wy, b - hb) : tail[c];
      value[Idx(b) * cells + c] = exit_m + goal_m;
    }
  }
  const int32_t budget = config.max_layer_backups > 0 ? config.max_layer_backups : horizon;
  for (int32_t t = horizon - 1; t >= 1; --t) {
    if (result.layers_done >= budget) {
      result.status = refine::CorridorStatus::kBudgetExhausted;
      return result;
    }
    blur_layer();
    reward_layer(t);
    const int32_t dcx = result.center_x[Idx(t)] - result.center_x[Idx(t + 1)];
    const int32_t dcy = result.center_y[Idx(t)] - result.center_y[Idx(t + 1)];
    const int32_t a_t = result.path_action[Idx(t)];
    const int32_t k_t = result.heading[Idx(t)];
    for (int32_t q = 0; q < band + 2 * amax; ++q) {
      const int32_t phi_rel = q - hb - amax;
      const Stencil& st = stencil(k_t + phi_rel);
      const size_t plane = Idx(Clamp(phi_rel - a_t + hb + 1, 0, band + 1)) * padded;
      const int32_t ox = dcx + st.floor_x + 1;
      const int32_t oy = dcy + st.floor_y + 1;
      for (int32_t iy = 0; iy < width; ++iy) {
        const size_t r0 = Idx(Clamp(iy + oy, 0, padded_width - 1) * padded_width);
        const size_t r1 = Idx(Clamp(iy + oy + 1, 0, padded_width - 1) * padded_width);
        for (int32_t ix = 0; ix < width; ++ix) {
          const size_t c0 = Idx(Clamp(ix + ox, 0, padded_width - 1));
          const size_t c1 = Idx(Clamp(ix + ox + 1, 0, padded_width - 1));
          spread[Idx(q) * cells + Idx(iy * width + ix)] =
              st.w[0] * blur[plane + r0 + c0] + st.w[1] * blur[plane + r0 + c1] +
              st.w[2] * blur[plane + r1 + c0] + st.w[3] * blur[plane + r1 + c1];
        }
      }
    }
    for (int32_t b = 0; b < band; ++b) {
      for (size_t c = 0; c < cells; ++c) {
        double best = spread[Idx(b) * cells + c];
        for (int32_t a = 1; a <= 2 * amax; ++a) {
          best = std::max(best, spread[Idx(b + a) * cells + c]);
        }
        value[Idx(b) * cells + c] = reward[c] + gamma * best;
      }
    }
    tail_from_reward();
    value_layer = t;
    ++result.layers_done;
  }
  blur_layer();

  const double r0 = c_max_m - std::hypot(input.x_m, input.y_m);
  const double origin_x = result.center_x[1] - hw;
  const double origin_y = result.center_y[1] - hw;
  result.q_m.assign(Idx(2 * amax + 1), 0.0);
  for (int32_t a = -amax; a <= amax; ++a) {
    const Stencil& st = stencil(k0 + a);
    const double rel_x = x0 + st.dx - origin_x;
    const double rel_y = y0 + st.dy - origin_y;
    const double fl_x = std::floor(rel_x);
    const double fl_y = std::floor(rel_y);
    const std::array<double, 4> w = StencilWeights(rel_x - fl_x, rel_y - fl_y, eps_cells);
    const auto clampw = [&](double i) {  // Window index -> padded index, ring-clamped.
      return Idx(static_cast<int32_t>(std::clamp(i + 1.0, 0.0, width + 1.0)));
    };
    const size_t c0 = clampw(fl_x);
    const size_t c1 = clampw(fl_x + 1);
    const size_t w0 = clampw(fl_y) * Idx(padded_width);
    const size_t w1 = clampw(fl_y + 1) * Idx(padded_width);
    const size_t plane = Idx(Clamp(a - a0 + hb + 1, 0, band + 1)) * padded;
    const double s = w[0] * blur[plane + w0 + c0] + w[1] * blur[plane + w0 + c1] +
                     w[2] * blur[plane + w1 + c0] + w[3] * blur[plane + w1 + c1];
    result.q_m[Idx(a + amax)] = r0 + gamma * s;
  }
  result.action = refine::ArgmaxActionTiesToLookup(result.q_m, amax, a0);
  result.status = refine::CorridorStatus::kOk;
  return result;
}

int32_t CorridorFirstAction(const model::ModelParams& params, const refine::CorridorConfig& config,
                            const refine::CorridorShape& shape, const CorridorReferenceInput& input,
                            const LookupCallback& lookup) {
  return CorridorReference(params, config, shape, input, lookup).action;
}

}  // namespace mdptrack::reference
