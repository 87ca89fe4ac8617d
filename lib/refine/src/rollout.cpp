#include "mdptrack/refine/rollout.hpp"

#include <algorithm>

#include "mdptrack/fixed/trig.hpp"
#include "mdptrack/refine/refine_math.hpp"

namespace mdptrack::refine {
namespace {

using detail::CosQ30;
using detail::IsqrtBelow62;
using detail::RoundShift;
using detail::SinQ30;

constexpr int32_t Clamp(int32_t v, int32_t lo, int32_t hi) {
  return v < lo ? lo : (v > hi ? hi : v);
}
constexpr int32_t Wrap(int32_t k, int32_t m) { return ((k % m) + m) % m; }

// round(a / b) for b > 0, halves away from zero (the convention of lib/frame's grid state).
constexpr int32_t RoundDivAway(int32_t a, int32_t b) {
  const int32_t half = b / 2;
  return a >= 0 ? (a + half) / b : -((-a + half) / b);
}

// Nearest coarse index of a position (um) on an axis of n vertices, clamped into the grid.
constexpr int32_t NearestIndex(int32_t pos_um, int32_t cell_um, int32_t n) {
  return Clamp(RoundDivAway(pos_um, cell_um) + (n - 1) / 2, 0, n - 1);
}

constexpr uint32_t NextRandom(uint32_t state) { return state * 1664525U + 1013904223U; }

// The table speed nearest speed_q16 (see detail::NearestSpeedIndex).
int32_t NearestSpeedIndex(const model::ModelParams& p, int64_t speed_q16) {
  return detail::NearestSpeedIndex(p.target_speed_mm_s, p.target_speed_count, speed_q16);
}

}  // namespace

RolloutConfig DefaultRolloutConfig(const model::ModelParams& params) {
  RolloutConfig c{};
  c.samples = 16;
  c.steps = 40;
  c.seed = 12345U;
  c.max_speed_q16 = static_cast<int32_t>(std::clamp<int64_t>(
      detail::RoundDivUp(int64_t{params.uav_speed_mm_s} << 17, 1000), 0, int64_t{100} << 16));
  c.accel_horizon_steps = 20;
  return c;
}

RefineStatus RolloutRefiner::Init(const model::ModelParams& p, const RolloutConfig& config) {
  initialised_ = false;
  if (model::Validate(p) != model::ModelStatus::kOk) return RefineStatus::kBadModel;
  if (256 % p.heading_count != 0) return RefineStatus::kBadModel;
  if (model::MaxActionSteps(p) > (kMaxActionsRefine - 1) / 2) return RefineStatus::kBadModel;
  const int64_t u_step_um = int64_t{p.uav_speed_mm_s} * p.step_ms;
  const int64_t cell_um = int64_t{p.cell_mm} * 1000;
  if (u_step_um <= 0 || u_step_um > 100'000'000 || cell_um <= 0 || cell_um > 100'000'000) {
    return RefineStatus::kBadModel;  // > 100 m per step or per cell: outside the um ranges.
  }
  // A sensor range above 10 km could overflow reward * gamma^t (int64, 8 um * Q30); the
  // rollout positions are clamped to +-1.5 km anyway.
  if (p.c_max_mm > 10'000'000) return RefineStatus::kBadModel;
  if (config.samples < 1 || config.samples > kMaxRolloutSamples || config.steps < 1 ||
      config.steps > kMaxRolloutSteps || config.max_speed_q16 < 0 ||
      config.max_speed_q16 > (100 << 16) || config.accel_horizon_steps < 0 ||
      config.accel_horizon_steps > kMaxRolloutSteps) {
    return RefineStatus::kBadConfig;
  }
  params_ = p;
  config_ = config;
  if (config_.max_speed_q16 == 0) config_.max_speed_q16 = DefaultRolloutConfig(p).max_speed_q16;
  u_step_um_ = static_cast<int32_t>(u_step_um);
  cell_um_ = static_cast<int32_t>(cell_um);
  c_max_8um_ = int64_t{p.c_max_mm} * 125;
  // Thresholds on a 24-bit draw: keep with probability p, then +1 and -1 with (1-p)/2 each.
  const uint64_t keep = (uint64_t{static_cast<uint32_t>(p.heading_keep_ppm)} << 24) / 1'000'000U;
  keep_threshold_ = static_cast<uint32_t>(keep);
  plus_threshold_ = static_cast<uint32_t>(keep + (((uint64_t{1} << 24) - keep) >> 1));
  // gamma^t in Q30, t = 0..steps-1 (each product rounded once).
  const int64_t gamma_q30 = (int64_t{p.discount_ppm} << 30) / 1'000'000;
  int64_t d = int64_t{1} << 30;
  for (int32_t t = 0; t < kMaxRolloutSteps; ++t) {
    discount_q30_[static_cast<size_t>(t)] = static_cast<int32_t>(d);
    d = RoundShift(d * gamma_q30, 30);
  }
  initialised_ = true;
  return RefineStatus::kOk;
}

RolloutResult RolloutRefiner::Decide(const RolloutInput& in, const CoarseLookup& lookup) const {
  RolloutResult r;
  if (!initialised_) return r;
  if (lookup.fn == nullptr) {
    r.status = RefineStatus::kNoLookup;
    return r;
  }
  const model::ModelParams& p = params_;
  const int32_t m = p.heading_count;
  const int32_t amax = model::MaxActionSteps(p);
  const auto look = [&](int32_t speed_index, int32_t ix, int32_t iy, int32_t k) {
    const int32_t a = lookup.fn(lookup.context, speed_index, ix, iy, Wrap(k, m));
    if (a < -amax || a > amax) r.flags |= kFlagLookupClamped;
    return Clamp(a, -amax, amax);
  };

  int32_t speed_q16 = in.speed_q16;
  if (speed_q16 < 0 || speed_q16 > config_.max_speed_q16) {
    speed_q16 = Clamp(speed_q16, 0, config_.max_speed_q16);
    r.flags |= kFlagSpeedClamped;
  }
  r.speed_index = NearestSpeedIndex(p, speed_q16);
  int32_t accel_q16 = in.accel_q16;
  if (accel_q16 < -kMaxRolloutAccelQ16 || accel_q16 > kMaxRolloutAccelQ16) {
    accel_q16 = Clamp(accel_q16, -kMaxRolloutAccelQ16, kMaxRolloutAccelQ16);
    r.flags |= kFlagSpeedClamped;
  }

  // Heading: the nearest lattice index k0 and the exact sub-index offset delta.
  // m divides 256, so a heading step is 2^(32 - log2 m) BAM32: round by shifting (mod 2^32).
  const auto shift = static_cast<uint32_t>(32 - detail::BitLength(static_cast<uint64_t>(m)) + 1);
  const auto theta_bam = static_cast<uint32_t>(in.theta.raw_bam32());
  const auto k0 =
      static_cast<int32_t>(((theta_bam + (1U << (shift - 1))) >> shift) % static_cast<uint32_t>(m));
  r.start_heading = k0;
  const fixed::Angle delta = in.theta - fixed::Angle::FromHeadingIndex(k0, m);
  const fixed::SinCos<30> sc_delta = fixed::SinCosQ30(delta);
  const int64_t cos_d = sc_delta.cos.raw();
  const int64_t sin_d = sc_delta.sin.raw();

  // Start position in um (Q16 m * 10^6 / 2^16 = * 15625 / 1024, rounded). The grid test uses
  // the exact value (|x| < 2^31 * 15625 / 1024 fits int64); the rollouts start clamped.
  const int64_t x0_um = RoundShift(int64_t{in.x_q16} * 15625, 10);
  const int64_t y0_um = RoundShift(int64_t{in.y_q16} * 15625, 10);
  const auto clamp_um = [](int64_t um) {
    return static_cast<int32_t>(std::clamp<int64_t>(um, -kMaxPositionUm, kMaxPositionUm));
  };
  const int32_t x0 = clamp_um(x0_um);
  const int32_t y0 = clamp_um(y0_um);
  const int32_t half_x = (p.grid_vertices_x - 1) / 2;
  const int32_t half_y = (p.grid_vertices_y - 1) / 2;
  // Nearest start vertex from the unclamped position (halves away from zero), saturated far
  // outside any grid so the index stays in int32.
  const auto start_index = [&](int64_t um, int32_t half) {
    const int64_t a = um < 0 ? -um : um;
    const int64_t q = (a + cell_um_ / 2) / cell_um_;
    const int64_t idx = (um < 0 ? -q : q) + half;
    return static_cast<int32_t>(std::clamp<int64_t>(idx, -1, int64_t{1} << 30));
  };
  const int32_t ix0 = start_index(x0_um, half_x);
  const int32_t iy0 = start_index(y0_um, half_y);
  const bool outside = ix0 < 0 || ix0 >= p.grid_vertices_x || iy0 < 0 || iy0 >= p.grid_vertices_y;
  r.lookup_action = look(r.speed_index, Clamp(ix0, 0, p.grid_vertices_x - 1),
                         Clamp(iy0, 0, p.grid_vertices_y - 1), k0);
  r.action = r.lookup_action;
  if (outside) {
    r.status = RefineStatus::kOutsideGrid;
    return r;
  }

  // Displacement per lattice heading j (angle j * 2 pi / m + delta), um per step:
  // u * (cos, sin)(j + delta) - (v dt, 0), with the angle sum from the exact table.
  const int64_t v_step_um = RoundShift(int64_t{speed_q16} * p.step_ms * 1000, 16);
  std::array<int32_t, model::kMaxHeadings> dx_um{};
  std::array<int32_t, model::kMaxHeadings> dy_um{};
  for (int32_t j = 0; j < m; ++j) {
    const int64_t cj = CosQ30(j, m);
    const int64_t sj = SinQ30(j, m);
    const int64_t cos_q30 = RoundShift(cj * cos_d - sj * sin_d, 30);
    const int64_t sin_q30 = RoundShift(sj * cos_d + cj * sin_d, 30);
    dx_um[static_cast<size_t>(j)] =
        static_cast<int32_t>(RoundShift(cos_q30 * u_step_um_, 30) - v_step_um);
    dy_um[static_cast<size_t>(j)] = static_cast<int32_t>(RoundShift(sin_q30 * u_step_um_, 30));
  }

  const int32_t samples = config_.samples;
  const int32_t steps = config_.steps;
  // Per step t: the target's extra travel against the start speed (um, subtracted from x) and
  // the table speed of the lookups, from v(t) = clamp(v + a min(t + 1, T), 0, max).
  std::array<int32_t, kMaxRolloutSteps> extra_travel_um{};
  std::array<int32_t, kMaxRolloutSteps> step_speed_index{};
  for (int32_t t = 0; t < steps; ++t) {
    const int64_t ramp_steps = std::min(t + 1, config_.accel_horizon_steps);
    const int64_t v_q16 = std::clamp<int64_t>(int64_t{speed_q16} + int64_t{accel_q16} * ramp_steps,
                                              0, config_.max_speed_q16);
    extra_travel_um[static_cast<size_t>(t)] =
        static_cast<int32_t>(RoundShift(v_q16 * p.step_ms * 1000, 16) - v_step_um);
    step_speed_index[static_cast<size_t>(t)] =
        accel_q16 == 0 ? r.speed_index : NearestSpeedIndex(p, v_q16);
  }
  for (int32_t a = -amax; a <= amax; ++a) {
    int64_t total = 0;
    uint32_t rng = config_.seed;  // Common random numbers: every action sees the same draws.
    for (int32_t s = 0; s < samples; ++s) {
      int32_t x = x0;
      int32_t y = y0;
      int32_t k = Wrap(k0 + a, m);
      for (int32_t t = 0; t < steps; ++t) {
        x = static_cast<int32_t>(std::clamp<int64_t>(
            int64_t{x} + dx_um[static_cast<size_t>(k)] - extra_travel_um[static_cast<size_t>(t)],
            -kMaxPositionUm, kMaxPositionUm));
        y = static_cast<int32_t>(std::clamp<int64_t>(int64_t{y} + dy_um[static_cast<size_t>(k)],
                                                     -kMaxPositionUm, kMaxPositionUm));
        const int64_t x8 = x / 8;
        const int64_t y8 = y / 8;
        const auto dist_8um = static_cast<int64_t>(
            IsqrtBelow62(static_cast<uint64_t>(x8 * x8) + static_cast<uint64_t>(y8 * y8)));
        total += (c_max_8um_ - dist_8um) * discount_q30_[static_cast<size_t>(t)] >> 14;
        rng = NextRandom(rng);
        const uint32_t draw = rng >> 8;
        if (draw >= keep_threshold_) k += draw < plus_threshold_ ? 1 : -1;
        k = Wrap(k + look(step_speed_index[static_cast<size_t>(t)],
                          NearestIndex(x, cell_um_, p.grid_vertices_x),
                          NearestIndex(y, cell_um_, p.grid_vertices_y), k),
                 m);
      }
    }
    r.return_sum[static_cast<size_t>(a + amax)] = total;
  }

  // Largest return; ties keep the lookup action, then 0, +1, -1, +2, -2, ...
  r.action = detail::ArgmaxActionTiesToLookup(r.return_sum, amax, r.lookup_action);
  r.status = RefineStatus::kOk;
  return r;
}

}  // namespace mdptrack::refine
