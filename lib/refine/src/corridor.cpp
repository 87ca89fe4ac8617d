#include "mdptrack/refine/corridor.hpp"

#include <algorithm>
#include <bit>

#include "mdptrack/fixed/q.hpp"
#include "mdptrack/fixed/rounding.hpp"
#include "mdptrack/fixed/sqrt.hpp"
#include "mdptrack/fixed/trig.hpp"
#include "mdptrack/frame/target_frame.hpp"

namespace mdptrack::refine {
namespace {

using fixed::Clamp;
using fixed::RoundDiv;
// Every rounded sum below is bounded by Init() (values below 30000 m in Q16, weights summing
// to 2^30), far below 2^62: the guard-free rounding shift of lib/fixed applies.
using fixed::RoundShiftRightBelow62;
using fixed::SaturateToInt32;

constexpr int32_t kQ30Shift = 30;
constexpr int64_t kQ30One = int64_t{1} << kQ30Shift;
constexpr int64_t kPpm = 1000000;
constexpr int32_t kQ17Shift = 17;
// Corridor windows are at most 65 vertices wide (half width <= 32).
constexpr int32_t kMaxWidth = 65;
// Values must stay inside Q16 int32 (+-32768 m) with margin for rounding.
constexpr int64_t kMaxValueMm = 30000000;

constexpr size_t Idx(int32_t i) { return static_cast<size_t>(i); }

}  // namespace

std::array<int32_t, 4> StencilWeightsQ30(int64_t fx_q30, int64_t fy_q30, int64_t eps_q30) {
  const int64_t fx = Clamp<int64_t>(fx_q30, 0, kQ30One);
  const int64_t fy = Clamp<int64_t>(fy_q30, 0, kQ30One);
  const uint64_t eps = static_cast<uint64_t>(std::max<int64_t>(eps_q30, 1));
  const std::array<int64_t, 4> dx{fx, kQ30One - fx, fx, kQ30One - fx};
  const std::array<int64_t, 4> dy{fy, fy, kQ30One - fy, kQ30One - fy};
  std::array<uint64_t, 4> inv{};
  uint64_t sum = 0;
  for (size_t c = 0; c < 4; ++c) {
    const auto d2 = static_cast<uint64_t>(dx[c] * dx[c]) + static_cast<uint64_t>(dy[c] * dy[c]);
    inv[c] = (uint64_t{1} << 62) / (fixed::IsqrtFloorBelow62(d2) + eps);  // d + eps >= 1.
    sum += inv[c];
  }
  // Scale so the normaliser fits 32 bits; the quotient (inv << 30) / sum then fits 62.
  const int32_t shift = std::max<int32_t>(0, static_cast<int32_t>(std::bit_width(sum)) - 32);
  uint64_t sum_scaled = 0;
  for (size_t c = 0; c < 4; ++c) {
    inv[c] >>= shift;
    sum_scaled += inv[c];
  }
  std::array<int32_t, 4> w{};
  int64_t total = 0;
  size_t largest = 0;
  for (size_t c = 0; c < 4; ++c) {
    w[c] = static_cast<int32_t>((inv[c] << 30) / sum_scaled);
    total += w[c];
    if (w[c] > w[largest]) largest = c;
  }
  w[largest] += static_cast<int32_t>(kQ30One - total);
  return w;
}

CorridorConfig DefaultCorridorConfig(const model::ModelParams& params) {
  CorridorConfig c{};
  c.fine_cell_mm = 3000;
  c.goal_reward_q16 = static_cast<int32_t>(
      Clamp<int64_t>(RoundDiv(int64_t{params.c_max_mm} * 10 << 16, 1000), 0, 10000 << 16));
  c.max_layer_backups = 0;
  int32_t fastest_mm_s = params.uav_speed_mm_s;
  if (params.target_speed_count >= 1 && params.target_speed_count <= model::kMaxTargetSpeeds) {
    fastest_mm_s = std::max(fastest_mm_s, params.target_speed_mm_s[params.target_speed_count - 1]);
  }
  c.max_speed_q16 = static_cast<int32_t>(
      Clamp<int64_t>(RoundDiv(int64_t{fastest_mm_s} << 16, 1000), 0, INT32_MAX));
  // Half the UAV speed: above it refinement lost to the lookup in the closed loop (README).
  c.refine_max_speed_q16 = static_cast<int32_t>(
      Clamp<int64_t>(RoundDiv(int64_t{params.uav_speed_mm_s} << 15, 1000), 0, 100 << 16));
  return c;
}

CorridorStatus CorridorRefiner::Init(const model::ModelParams& p, const CorridorConfig& config) {
  initialised_ = false;
  if (model::Validate(p) != model::ModelStatus::kOk) return CorridorStatus::kBadModel;
  if (256 % p.heading_count != 0) return CorridorStatus::kBadModel;
  // Every valid model has MaxActionSteps >= 0, so a negative shape max_action_steps is
  // refused here too.
  if (model::MaxActionSteps(p) > shape_.max_action_steps) return CorridorStatus::kBadModel;
  const CorridorShape& s = shape_;
  if (s.horizon_steps < 1 || s.horizon_steps > 64 || s.half_width_cells < 1 ||
      s.half_width_cells > 32 || s.half_band_headings < 1 || s.half_band_headings > 32) {
    return CorridorStatus::kBadConfig;
  }
  const auto cells = Idx((2 * s.half_width_cells + 1) * (2 * s.half_width_cells + 1));
  const auto band = Idx(2 * s.half_band_headings + 1);
  const auto layers = Idx(s.horizon_steps + 1);
  const auto padded = Idx((2 * s.half_width_cells + 3) * (2 * s.half_width_cells + 3));
  if (arena_.value.size() < band * cells || arena_.blur.size() < (band + 2) * padded ||
      arena_.tail.size() < cells ||
      arena_.spread.size() < (band + Idx(2 * s.max_action_steps)) * cells ||
      arena_.reward.size() < cells || arena_.center_x.size() < layers ||
      arena_.center_y.size() < layers || arena_.heading.size() < layers ||
      arena_.action.size() < layers || arena_.stencil.size() < Idx(p.heading_count) ||
      arena_.stencil_valid.size() < Idx(p.heading_count)) {
    return CorridorStatus::kBadConfig;
  }
  if (config.fine_cell_mm < 500 || config.fine_cell_mm > p.cell_mm) {
    return CorridorStatus::kBadConfig;
  }
  if (config.goal_reward_q16 < 0 || config.goal_reward_q16 > (10000 << 16)) {
    return CorridorStatus::kBadConfig;
  }
  if (config.max_layer_backups < 0 || config.max_speed_q16 < 0 ||
      config.max_speed_q16 > (100 << 16) || config.refine_max_speed_q16 < 0 ||
      config.refine_max_speed_q16 > (100 << 16)) {
    return CorridorStatus::kBadConfig;
  }
  // Largest distance any corridor vertex can have from the target: the start (inside the
  // coarse grid, diagonal), plus H steps of relative motion, plus the window.
  const int64_t half_grid_mm =
      int64_t{std::max(p.grid_vertices_x, p.grid_vertices_y) / 2 + 1} * p.cell_mm;
  const int64_t v_max_mm_s = RoundDiv(int64_t{config.max_speed_q16} * 1000, 1 << 16);
  const int64_t reach_mm =
      half_grid_mm * 3 / 2 +
      int64_t{s.horizon_steps} * (p.uav_speed_mm_s + v_max_mm_s) * p.step_ms / 1000 +
      int64_t{config.fine_cell_mm} * (s.half_width_cells + 2) * 2;
  const int64_t value_bound_mm = (int64_t{p.c_max_mm} + reach_mm) * kPpm / (kPpm - p.discount_ppm) +
                                 RoundDiv(int64_t{config.goal_reward_q16} * 1000, 1 << 16);
  if (value_bound_mm >= kMaxValueMm) return CorridorStatus::kBadModel;
  // Squared fine-vertex distances must fit fixed::IsqrtRoundedQ17 (n = gx^2 + gy^2 < 2^23).
  if (reach_mm / config.fine_cell_mm + 2 >= (1 << 11)) return CorridorStatus::kBadModel;

  params_ = p;
  config_ = config;
  if (config_.max_speed_q16 == 0) config_.max_speed_q16 = DefaultCorridorConfig(p).max_speed_q16;
  u_step_um_ = int64_t{p.uav_speed_mm_s} * p.step_ms;
  fine_um_ = int64_t{config.fine_cell_mm} * 1000;
  eps_q30_ = std::max<int64_t>(1, RoundDiv(int64_t{p.distance_epsilon_um} << 30, fine_um_));
  side_q30_ = RoundDiv((kPpm - p.heading_keep_ppm) << 29, kPpm);
  keep_q30_ = kQ30One - 2 * side_q30_;
  discount_q30_ = RoundDiv(int64_t{p.discount_ppm} << 30, kPpm);
  c_max_q16_ = RoundDiv(int64_t{p.c_max_mm} << 16, 1000);
  fine_m_q16_ = RoundDiv(int64_t{config.fine_cell_mm} << 16, 1000);
  inv_one_minus_gamma_q30_ = RoundDiv(kPpm << 30, kPpm - p.discount_ppm);
  initialised_ = true;
  return CorridorStatus::kOk;
}

const HeadingStencil& CorridorRefiner::Stencil(int32_t heading) {
  const size_t k = Idx(WrapHeadingIndex(heading, params_.heading_count));
  HeadingStencil& st = arena_.stencil[k];
  if (arena_.stencil_valid[k] != 0U) return st;
  const int32_t kk = static_cast<int32_t>(k);
  const fixed::SinCos<30> sc = fixed::HeadingSinCosQ30(kk, params_.heading_count);
  const int64_t cos_q30 = sc.cos.raw();
  const int64_t sin_q30 = sc.sin.raw();
  // Displacement (u cos(phi) - v, u sin(phi)) * dt in um Q30, then in fine cells Q30.
  st.dx_q30 = RoundDiv(u_step_um_ * cos_q30 - v_step_um_q16_ * (int64_t{1} << 14), fine_um_);
  st.dy_q30 = RoundDiv(u_step_um_ * sin_q30, fine_um_);
  st.floor_x = static_cast<int32_t>(st.dx_q30 >> kQ30Shift);
  st.floor_y = static_cast<int32_t>(st.dy_q30 >> kQ30Shift);
  st.w_q30 = StencilWeightsQ30(st.dx_q30 - (int64_t{st.floor_x} << kQ30Shift),
                               st.dy_q30 - (int64_t{st.floor_y} << kQ30Shift), eps_q30_);
  arena_.stencil_valid[k] = 1U;
  return st;
}

void CorridorRefiner::RewardLayer(int32_t t) {
  const int32_t hw = shape_.half_width_cells;
  const int32_t width = 2 * hw + 1;
  const int64_t gx0 = int64_t{arena_.center_x[Idx(t)]} - hw;
  const int64_t gy0 = int64_t{arena_.center_y[Idx(t)]} - hw;
  for (int32_t iy = 0; iy < width; ++iy) {
    const int64_t gy = gy0 + iy;
    for (int32_t ix = 0; ix < width; ++ix) {
      const int64_t gx = gx0 + ix;
      // |g| in cells Q17 (n < 2^23 by Init), then metres Q16.
      const auto n = static_cast<uint32_t>(gx * gx + gy * gy);
      const auto dist_q17 = static_cast<int64_t>(fixed::IsqrtRoundedQ17(n));
      const int64_t dist_q16 = RoundShiftRightBelow62(dist_q17 * fine_m_q16_, kQ17Shift);
      arena_.reward[Idx(iy * width + ix)] = SaturateToInt32(c_max_q16_ - dist_q16);
    }
  }
}

void CorridorRefiner::TailFromReward() {
  const auto cells = Idx((2 * shape_.half_width_cells + 1) * (2 * shape_.half_width_cells + 1));
  const int32_t* reward = arena_.reward.data();
  int32_t* tail = arena_.tail.data();
  for (size_t c = 0; c < cells; ++c) {
    const int64_t exit_q16 =
        RoundShiftRightBelow62(int64_t{reward[c]} * inv_one_minus_gamma_q30_, kQ30Shift);
    tail[c] = static_cast<int32_t>(exit_q16);
  }
}

void CorridorRefiner::BlurLayer() {
  const int32_t width = 2 * shape_.half_width_cells + 1;
  const int32_t padded_width = width + 2;
  const auto cells = Idx(width * width);
  const auto padded = Idx(padded_width * padded_width);
  const int32_t band = 2 * shape_.half_band_headings + 1;
  const int32_t* tail = arena_.tail.data();
  for (int32_t plane = 0; plane < band + 2; ++plane) {
    // Plane p holds next-layer relative heading p - b - 1, on the window plus a one-vertex
    // ring. Off the band (p = 0, band + 1) and on the ring the value is the exit value
    // (tail) of the nearest window vertex: leaving the corridor ends the corridor MDP.
    int32_t* out = &arena_.blur[Idx(plane) * padded];
    const bool off_band = plane == 0 || plane == band + 1;
    const int32_t centre = plane - 1;
    const int32_t* v_keep = off_band ? tail : &arena_.value[Idx(centre) * cells];
    const int32_t* v_minus =
        centre - 1 >= 0 && !off_band ? &arena_.value[Idx(centre - 1) * cells] : tail;
    const int32_t* v_plus =
        centre + 1 < band && !off_band ? &arena_.value[Idx(centre + 1) * cells] : tail;
    // The ring (and whole off-band planes): the tail of the nearest window vertex. Plane 0
    // is built first and is the template for the others' rings.
    const int32_t* tail_plane = arena_.blur.data();
    if (plane == 0) {
      for (int32_t py = 0; py < padded_width; ++py) {
        const int32_t* tail_row = tail + Clamp(py - 1, 0, width - 1) * width;
        int32_t* out_row = out + py * padded_width;
        out_row[0] = tail_row[0];
        std::copy_n(tail_row, width, out_row + 1);
        out_row[padded_width - 1] = tail_row[width - 1];
      }
      continue;
    }
    if (off_band) {
      std::copy_n(tail_plane, padded, out);
      continue;
    }
    std::copy_n(tail_plane, padded_width, out);
    std::copy_n(tail_plane + padded - Idx(padded_width), padded_width, out + padded - padded_width);
    for (int32_t iy = 0; iy < width; ++iy) {
      int32_t* out_row = out + (iy + 1) * padded_width + 1;
      const size_t row = Idx(iy * width);
      out_row[-1] = tail[row];
      out_row[width] = tail[row + Idx(width) - 1];
      for (int32_t ix = 0; ix < width; ++ix) {
        const size_t c = row + Idx(ix);
        const int64_t acc =
            keep_q30_ * v_keep[c] + side_q30_ * (int64_t{v_minus[c]} + int64_t{v_plus[c]});
        out_row[ix] = static_cast<int32_t>(RoundShiftRightBelow62(acc, kQ30Shift));
      }
    }
  }
}

void CorridorRefiner::BackupLayer(int32_t t) {
  const int32_t hw = shape_.half_width_cells;
  const int32_t width = 2 * hw + 1;
  const auto cells = Idx(width * width);
  const int32_t hb = shape_.half_band_headings;
  const int32_t band = 2 * hb + 1;
  const int32_t amax = model::MaxActionSteps(params_);
  const int32_t planes = band + 2 * amax;
  const int32_t padded_width = width + 2;
  const auto padded = Idx(padded_width * padded_width);
  const int32_t dcx = arena_.center_x[Idx(t)] - arena_.center_x[Idx(t + 1)];
  const int32_t dcy = arena_.center_y[Idx(t)] - arena_.center_y[Idx(t + 1)];
  const int32_t a_t = arena_.action[Idx(t)];
  const int32_t k_t = arena_.heading[Idx(t)];
  std::array<int32_t, kMaxWidth> xs0{};
  std::array<int32_t, kMaxWidth> xs1{};
  // Position spread S(phi) for every intended heading phi = k_t + q - b - amax.
  for (int32_t q = 0; q < planes; ++q) {
    const int32_t phi_rel = q - hb - amax;
    const HeadingStencil& st = Stencil(k_t + phi_rel);
    const int32_t plane = Clamp(phi_rel - a_t + hb + 1, 0, band + 1);
    const int32_t* blur = &arena_.blur[Idx(plane) * padded];
    // Window index i lands on padded index i + o + 1; beyond the ring it clamps to the ring.
    const int32_t ox = dcx + st.floor_x + 1;
    const int32_t oy = dcy + st.floor_y + 1;
    for (int32_t i = 0; i < width; ++i) {
      xs0[Idx(i)] = Clamp(i + ox, 0, padded_width - 1);
      xs1[Idx(i)] = Clamp(i + ox + 1, 0, padded_width - 1);
    }
    const int64_t w0 = st.w_q30[0];
    const int64_t w1 = st.w_q30[1];
    const int64_t w2 = st.w_q30[2];
    const int64_t w3 = st.w_q30[3];
    int32_t* out = &arena_.spread[Idx(q) * cells];
    for (int32_t iy = 0; iy < width; ++iy) {
      const int32_t* row0 = blur + Clamp(iy + oy, 0, padded_width - 1) * padded_width;
      const int32_t* row1 = blur + Clamp(iy + oy + 1, 0, padded_width - 1) * padded_width;
      for (int32_t ix = 0; ix < width; ++ix) {
        const size_t x0 = Idx(xs0[Idx(ix)]);
        const size_t x1 = Idx(xs1[Idx(ix)]);
        const int64_t acc = w0 * row0[x0] + w1 * row0[x1] + w2 * row1[x0] + w3 * row1[x1];
        out[Idx(iy * width + ix)] = static_cast<int32_t>(RoundShiftRightBelow62(acc, kQ30Shift));
      }
    }
  }
  // Greedy backup: V(b) = r + gamma * max_a S(b + a). No saturation needed: Init() bounds
  // |r| + gamma |V'| below 30000 m, and V is r plus gamma times a convex combination of V'.
  const int32_t* reward = arena_.reward.data();
  for (int32_t b = 0; b < band; ++b) {
    int32_t* v = &arena_.value[Idx(b) * cells];
    const int32_t* s0 = &arena_.spread[Idx(b) * cells];
    if (amax == 2) {  // Table I: 5 actions, unrolled.
      const int32_t* s1 = s0 + cells;
      const int32_t* s2 = s1 + cells;
      const int32_t* s3 = s2 + cells;
      const int32_t* s4 = s3 + cells;
      for (size_t c = 0; c < cells; ++c) {
        const int32_t best =
            std::max(std::max(std::max(s0[c], s1[c]), std::max(s2[c], s3[c])), s4[c]);
        v[c] = static_cast<int32_t>(reward[c] +
                                    RoundShiftRightBelow62(discount_q30_ * best, kQ30Shift));
      }
      continue;
    }
    for (size_t c = 0; c < cells; ++c) {
      int32_t best = s0[c];
      for (int32_t a = 1; a <= 2 * amax; ++a) best = std::max(best, s0[Idx(a) * cells + c]);
      v[c] =
          static_cast<int32_t>(reward[c] + RoundShiftRightBelow62(discount_q30_ * best, kQ30Shift));
    }
  }
}

CorridorResult CorridorRefiner::Decide(const CorridorInput& input, const CoarseLookup& lookup) {
  CorridorResult result{};
  if (!ReadyToDecide(initialised_, lookup, &result)) return result;
  const model::ModelParams& p = params_;
  const int32_t m = p.heading_count;
  const int32_t amax = model::MaxActionSteps(p);
  const int32_t horizon = shape_.horizon_steps;
  const int32_t hw = shape_.half_width_cells;
  const int32_t width = 2 * hw + 1;
  const int32_t hb = shape_.half_band_headings;
  const int32_t band = 2 * hb + 1;
  const auto cells = Idx(width * width);

  const int32_t k0 = WrapHeadingIndex(input.heading_index, m);
  const int32_t v_q16 = ClampFlagged(input.speed_q16, 0, config_.max_speed_q16, &result.flags);
  // The table speed of the lookups: lib/frame's one rule (nearest, ties to the slower one).
  const int32_t speed_index = frame::NearestSpeedIndex(fixed::Q16::FromRaw(v_q16), p).index;
  result.speed_index = speed_index;
  v_step_um_q16_ = int64_t{v_q16} * p.step_ms * 1000;
  for (int32_t k = 0; k < m; ++k) arena_.stencil_valid[Idx(k)] = 0U;

  // Start position in fine cells Q30; the start must lie in the coarse grid's capture area.
  const int64_t x0_q30 =
      RoundDiv(int64_t{input.x_q16} * 1000 * (int64_t{1} << 14), config_.fine_cell_mm);
  const int64_t y0_q30 =
      RoundDiv(int64_t{input.y_q16} * 1000 * (int64_t{1} << 14), config_.fine_cell_mm);
  const auto coarse_index = [&](int64_t pos_q30, int32_t vertices) {
    const int64_t den = int64_t{p.cell_mm} << kQ30Shift;
    const int64_t rel = RoundDiv(pos_q30 * config_.fine_cell_mm, den);  // as lib/frame rounds
    const int64_t half = (vertices - 1) / 2;
    return static_cast<int32_t>(Clamp<int64_t>(rel + half, 0, vertices - 1));
  };
  const auto lookup_action = [&](int64_t px, int64_t py, int32_t heading) {
    return ClampedLookupAction(lookup, speed_index, coarse_index(px, p.grid_vertices_x),
                               coarse_index(py, p.grid_vertices_y), heading, m, amax,
                               &result.flags);
  };
  // The coarse grid's capture area: every point whose nearest vertex is in the grid.
  const int64_t half_x_q16 = RoundDiv(int64_t{p.grid_vertices_x} * p.cell_mm << 15, 1000);
  const int64_t half_y_q16 = RoundDiv(int64_t{p.grid_vertices_y} * p.cell_mm << 15, 1000);
  const int64_t ax = input.x_q16 < 0 ? -int64_t{input.x_q16} : int64_t{input.x_q16};
  const int64_t ay = input.y_q16 < 0 ? -int64_t{input.y_q16} : int64_t{input.y_q16};
  if (ax > half_x_q16 || ay > half_y_q16) {
    result.status = CorridorStatus::kOutsideGrid;
    result.lookup_action = lookup_action(x0_q30, y0_q30, k0);  // Clamped to the grid edge.
    result.action = result.lookup_action;
    return result;
  }
  if (config_.refine_max_speed_q16 > 0 && v_q16 > config_.refine_max_speed_q16) {
    result.status = CorridorStatus::kSpeedGated;
    result.lookup_action = lookup_action(x0_q30, y0_q30, k0);
    result.action = result.lookup_action;
    return result;
  }

  // Roll the lookup policy forward: expected positions, nearest coarse vertex, H steps.
  int64_t px = x0_q30;
  int64_t py = y0_q30;
  int32_t k = k0;
  // Vertex t of the corridor's centre line: the expected position and heading at step t.
  const auto centre = [&](int32_t t) {
    arena_.center_x[Idx(t)] = static_cast<int32_t>(RoundShiftRightBelow62(px, kQ30Shift));
    arena_.center_y[Idx(t)] = static_cast<int32_t>(RoundShiftRightBelow62(py, kQ30Shift));
    arena_.heading[Idx(t)] = k;
  };
  for (int32_t t = 0; t < horizon; ++t) {
    centre(t);
    const int32_t a = lookup_action(px, py, k);
    arena_.action[Idx(t)] = a;
    const HeadingStencil& st = Stencil(k + a);
    px += st.dx_q30;
    py += st.dy_q30;
    k = WrapHeadingIndex(k + a, m);
  }
  centre(horizon);
  arena_.action[Idx(horizon)] = 0;
  const int32_t a0 = arena_.action[0];
  result.lookup_action = a0;
  result.action = a0;

  // Goal layer H: exit value r / (1 - gamma) plus the goal reward, inside the corridor.
  RewardLayer(horizon);
  TailFromReward();
  for (size_t c = 0; c < cells; ++c) arena_.reward[c] = arena_.tail[c] + config_.goal_reward_q16;
  for (int32_t b = 0; b < band; ++b) {
    std::copy_n(arena_.reward.begin(), cells,
                arena_.value.begin() + static_cast<ptrdiff_t>(Idx(b) * cells));
  }
  // One backward sweep over layers H-1 .. 1: exact for the layered corridor.
  const int32_t budget = config_.max_layer_backups > 0 ? config_.max_layer_backups : horizon;
  for (int32_t t = horizon - 1; t >= 1; --t) {
    if (result.layers_done >= budget) {
      result.status = CorridorStatus::kBudgetExhausted;
      return result;
    }
    BlurLayer();
    RewardLayer(t);
    BackupLayer(t);
    TailFromReward();
    ++result.layers_done;
  }
  BlurLayer();

  // Layer 0: the continuous start state, each action's own stencil into layer 1's window.
  const uint64_t r2 = static_cast<uint64_t>(int64_t{input.x_q16} * input.x_q16) +
                      static_cast<uint64_t>(int64_t{input.y_q16} * input.y_q16);
  const int64_t r0_q16 = c_max_q16_ - static_cast<int64_t>(fixed::IsqrtFloor(r2));
  const int64_t origin_x = (int64_t{arena_.center_x[1]} - hw) << kQ30Shift;
  const int64_t origin_y = (int64_t{arena_.center_y[1]} - hw) << kQ30Shift;
  for (int32_t a = -amax; a <= amax; ++a) {
    const HeadingStencil& st = Stencil(k0 + a);
    const int64_t rel_x = x0_q30 + st.dx_q30 - origin_x;
    const int64_t rel_y = y0_q30 + st.dy_q30 - origin_y;
    const int64_t fl_x = rel_x >> kQ30Shift;
    const int64_t fl_y = rel_y >> kQ30Shift;
    const std::array<int32_t, 4> w =
        StencilWeightsQ30(rel_x - (fl_x << kQ30Shift), rel_y - (fl_y << kQ30Shift), eps_q30_);
    const auto clampw = [&](int64_t i) {  // Window index -> padded index, ring-clamped.
      return Idx(static_cast<int32_t>(Clamp<int64_t>(i + 1, 0, width + 1)));
    };
    const size_t x0 = clampw(fl_x);
    const size_t x1 = clampw(fl_x + 1);
    const size_t y0 = clampw(fl_y) * Idx(width + 2);
    const size_t y1 = clampw(fl_y + 1) * Idx(width + 2);
    const int32_t plane = Clamp(a - a0 + hb + 1, 0, band + 1);
    const int32_t* blur = &arena_.blur[Idx(plane) * Idx((width + 2) * (width + 2))];
    const int64_t acc = int64_t{w[0]} * blur[y0 + x0] + int64_t{w[1]} * blur[y0 + x1] +
                        int64_t{w[2]} * blur[y1 + x0] + int64_t{w[3]} * blur[y1 + x1];
    const int64_t spread = RoundShiftRightBelow62(acc, kQ30Shift);
    result.q_q16[Idx(a + amax)] =
        SaturateToInt32(r0_q16 + RoundShiftRightBelow62(discount_q30_ * spread, kQ30Shift));
  }
  // Argmax; ties keep the lookup action, then prefer smaller |a|, then a > 0.
  result.action = ArgmaxActionTiesToLookup(result.q_q16, amax, a0);
  result.status = CorridorStatus::kOk;
  return result;
}

CorridorView CorridorRefiner::corridor() const {
  const auto n = Idx(shape_.horizon_steps + 1);
  return CorridorView{shape_.horizon_steps, arena_.center_x.first(n), arena_.center_y.first(n),
                      arena_.heading.first(n), arena_.action.first(n)};
}

}  // namespace mdptrack::refine
