#include "mdptrack/refine/rollout.hpp"

#include <algorithm>

#include "mdptrack/fixed/q.hpp"
#include "mdptrack/fixed/rounding.hpp"
#include "mdptrack/fixed/sqrt.hpp"
#include "mdptrack/fixed/trig.hpp"
#include "mdptrack/refine/lookup_memo.hpp"

namespace mdptrack::refine {
namespace {

using fixed::Clamp;
using fixed::RoundShiftRight;

// Nearest coarse index of a position (um) on an axis whose centre vertex is `center` and last
// vertex `last`, clamped into the grid; ties away from zero, the rule of lib/frame's grid state.
// cell_um >= 1: Init accepts only cells of 0.1 m and more (model::Validate).
constexpr int32_t NearestIndex(int32_t pos_um, int32_t cell_um, int32_t center, int32_t last) {
  const int32_t index = fixed::RoundDivPositiveInt32(pos_um, cell_um) + center;
  if (static_cast<uint32_t>(index) <= static_cast<uint32_t>(last)) return index;  // Inside.
  return index < 0 ? 0 : last;
}

// value / 8 (truncated toward zero, as C++ divides) without a branch on the sign: a negative
// value is biased by 7 before the arithmetic shift.
constexpr int32_t DivideBy8(int32_t value) {
  const uint32_t bias = (0U - (static_cast<uint32_t>(value) >> 31)) >> 29;  // 7 or 0
  return (value + static_cast<int32_t>(bias)) >> 3;
}
static_assert(DivideBy8(-9) == -1 && DivideBy8(-8) == -1 && DivideBy8(-7) == 0 &&
              DivideBy8(15) == 1 && DivideBy8(fixed::kInt32Min) == fixed::kInt32Min / 8);

// pos_um + step_um clamped to +-kMaxRolloutPositionUm, the same as the int64 sum clamped: a sum
// beyond int32 is beyond the clamp on the side of the step's sign, so it saturates there
// (INT32_MAX + 1 wraps to INT32_MIN for a negative step, INT32_MAX otherwise: the sign without
// a branch) and is clamped with the rest.
constexpr int32_t ClampedSumUm(int32_t pos_um, int32_t step_um) {
  int32_t sum = 0;
  if (__builtin_add_overflow(pos_um, step_um, &sum)) {
    sum = static_cast<int32_t>(static_cast<uint32_t>(fixed::kInt32Max) +
                               (static_cast<uint32_t>(step_um) >> 31));
  }
  // Inside the clamp (the usual case) in one unsigned comparison.
  constexpr auto kSpanUm = static_cast<uint32_t>(kMaxRolloutPositionUm) * 2U;
  if (static_cast<uint32_t>(sum) + static_cast<uint32_t>(kMaxRolloutPositionUm) <= kSpanUm) {
    return sum;
  }
  return sum < 0 ? -kMaxRolloutPositionUm : kMaxRolloutPositionUm;
}
static_assert(ClampedSumUm(kMaxRolloutPositionUm, fixed::kInt32Max) == kMaxRolloutPositionUm &&
              ClampedSumUm(-kMaxRolloutPositionUm, fixed::kInt32Min) == -kMaxRolloutPositionUm &&
              ClampedSumUm(kMaxRolloutPositionUm, 1) == kMaxRolloutPositionUm &&
              ClampedSumUm(-kMaxRolloutPositionUm, -1) == -kMaxRolloutPositionUm &&
              ClampedSumUm(kMaxRolloutPositionUm, fixed::kInt32Min) ==
                  kMaxRolloutPositionUm + fixed::kInt32Min &&
              ClampedSumUm(-5, 3) == -2);

constexpr uint32_t NextRandom(uint32_t state) { return state * 1664525U + 1013904223U; }

// The centre of the sum of four 16-bit uniforms, and so its largest distance from it.
constexpr int64_t kStartNormalCentre = 131070;
// The largest UAV step Init accepts, um (100 m), and the speed clamp's largest value (100 m/s).
constexpr int64_t kMaxUavStepUm = 100'000'000;
constexpr int32_t kMaxRolloutSpeedQ16 = 100 << 16;
// The largest |step| of each term of a sample's x sum, um (the y sum has no travel): the UAV's,
// the target's travel at the speed clamp over the longest step, and the velocity error of the
// largest draws (|z| <= 3.47, both factors at their clamp) over that step, each rounding up.
// Their sum fits int32, so that every step of every sample sums in 32 bits.
constexpr int64_t kMaxTravelUm = (int64_t{kMaxRolloutSpeedQ16} * kMaxRolloutStepMs * 1000) >> 16;
constexpr int64_t kMaxDriftQ24 = ((2 * (int64_t{kMaxStartVelocitySigmaQ16} << 8) *
                                   (kStartNormalCentre * kStartNormalScaleQ16)) >>
                                  32) +
                                 1;
constexpr int64_t kMaxDriftUm = ((kMaxDriftQ24 * kMaxRolloutStepMs * 1000) >> 24) + 1;
static_assert(kMaxUavStepUm + kMaxTravelUm + kMaxDriftUm <= fixed::kInt32Max);

// One bounded normal draw of the start-state stream, raw: the sum of four 16-bit uniforms,
// centred (variance 4 (2^32 - 1) / 12 in 2^-32 units), so z = raw * kStartNormalScaleQ16 /
// 2^32 has unit variance and |z| <= 2 * 113512 / 65536 = 3.46.
int64_t StartNormalRaw(uint32_t* state) {
  int64_t sum = 0;
  for (int32_t i = 0; i < 4; ++i) {
    *state = NextRandom(*state);
    sum += *state >> 16;
  }
  return sum - kStartNormalCentre;
}

// The table speed nearest speed_q16: lib/frame's one rule.
int32_t NearestSpeedIndex(const model::ModelParams& p, int64_t speed_q16) {
  return frame::NearestSpeedIndex(fixed::Q16::FromRaw(static_cast<int32_t>(speed_q16)), p).index;
}

int32_t ClampPositionUm(int64_t um) {
  return static_cast<int32_t>(Clamp<int64_t>(um, -kMaxRolloutPositionUm, kMaxRolloutPositionUm));
}

// The Cholesky factor of one axis' covariance, clamped and scaled: the position sigma in
// Q20 m, the velocity factors in Q24 m/s (fine formats, computed from a Q24 sigma and the exact
// Q48 rest P11 - l10^2, so that the start and the drift per step stay within a few um of the
// double twin's).
struct StartSpread {
  int64_t pos_sigma_q20 = 0;  // sqrt(P00), m
  int64_t l10_q24 = 0;        // P01 / sqrt(P00), m/s
  int64_t l11_q24 = 0;        // sqrt(P11 - l10^2), m/s
};

StartSpread SpreadOf(const RolloutInput& in, int32_t scale_q16, int32_t min_sigma_q16) {
  // Q16 variances below 2^31: sqrt(v << 32) is Q24 and v << 32 stays below 2^63.
  const auto root_q24 = [](int64_t var_q48) {
    return static_cast<int64_t>(
        fixed::IsqrtRounded(static_cast<uint64_t>(std::max<int64_t>(var_q48, 0))));
  };
  constexpr int64_t kMaxPosQ24 = int64_t{kMaxStartPositionSigmaQ16} << 8;
  constexpr int64_t kMaxVelQ24 = int64_t{kMaxStartVelocitySigmaQ16} << 8;
  const int64_t sp_q24 =
      std::min<int64_t>(root_q24(int64_t{std::max<int32_t>(in.pos_var_q16, 0)} << 32), kMaxPosQ24);
  // P01 Q16 << 32 / sigma Q24 = Q24.
  const int64_t l10_q24 =
      sp_q24 == 0 ? 0
                  : Clamp<int64_t>(fixed::RoundDiv(int64_t{in.pos_vel_cov_q16} << 32, sp_q24),
                                   -kMaxVelQ24, kMaxVelQ24);
  // P11 - l10^2 exactly, in Q48.
  const int64_t rest_q48 =
      (int64_t{std::max<int32_t>(in.vel_var_q16, 0)} << 32) - l10_q24 * l10_q24;
  const int64_t l11_q24 = std::min<int64_t>(root_q24(rest_q48), kMaxVelQ24);
  // The blend by covariance size: w = (sigma - min) / min in Q16, within [0, 1].
  if (min_sigma_q16 > 0) {
    const int64_t min_q24 = int64_t{min_sigma_q16} << 8;
    const int64_t w_q16 =
        Clamp<int64_t>(fixed::RoundDiv((sp_q24 - min_q24) << 16, min_q24), 0, int64_t{1} << 16);
    scale_q16 = static_cast<int32_t>(RoundShiftRight(int64_t{scale_q16} * w_q16, 16));
  }
  StartSpread sp;
  sp.pos_sigma_q20 = RoundShiftRight(sp_q24 * scale_q16, 20);
  sp.l10_q24 = RoundShiftRight(l10_q24 * scale_q16, 16);
  sp.l11_q24 = RoundShiftRight(l11_q24 * scale_q16, 16);
  return sp;
}

struct StartOffset {
  int64_t x_um = 0;
  int64_t y_um = 0;
  int64_t vx_um_step = 0;
  int64_t vy_um_step = 0;
};

// One sample's target error: per axis z1, z2 (in this order, x then y), position sp z1,
// velocity l10 z1 + l11 z2; positions in um, velocities in um per step of step_ms. Products
// stay below 2^63: 50 m Q20 * 2^17 * 113512 < 2^60, 10 m/s Q24 * 2^17 * 113512 < 2^62 (and
// the sum of two below 2^63).
StartOffset DrawStartOffset(const StartSpread& sp, int32_t step_ms, uint32_t* state) {
  StartOffset o;
  const auto axis = [&](int64_t* pos_um, int64_t* vel_um_step) {
    const int64_t z1 = StartNormalRaw(state) * kStartNormalScaleQ16;  // z * 2^32
    const int64_t z2 = StartNormalRaw(state) * kStartNormalScaleQ16;
    // sigma Q20 * z 2^32 >> 16 = Q36 m; * 10^6 / 2^36 = * 15625 / 2^30 um.
    *pos_um = RoundShiftRight(RoundShiftRight(sp.pos_sigma_q20 * z1, 16) * 15625, 30);
    // (l10 z1 + l11 z2) Q24 * 2^32 >> 32 = Q24 m/s; * step_ms * 1000 / 2^24 um per step.
    const int64_t v_q24 = RoundShiftRight(sp.l10_q24 * z1 + sp.l11_q24 * z2, 32);
    *vel_um_step = RoundShiftRight(v_q24 * step_ms * 1000, 24);
  };
  axis(&o.x_um, &o.vx_um_step);
  axis(&o.y_um, &o.vy_um_step);
  return o;
}

}  // namespace

uint32_t RolloutStartSeed(uint32_t seed) { return seed ^ 0x9E3779B9U; }

RolloutInput RolloutInputFromTargetFrame(int32_t x_q16, int32_t y_q16, fixed::Angle theta,
                                         int32_t speed_q16, int32_t accel_q16,
                                         const model::ModelParams& params) {
  RolloutInput in;
  in.x_q16 = x_q16;
  in.y_q16 = y_q16;
  in.theta = theta;
  in.speed_q16 = speed_q16;
  in.accel_q16 = accel_q16;
  in.grid = frame::ToGridState(
      frame::TargetFrameFromMetres(fixed::Q16::FromRaw(x_q16), fixed::Q16::FromRaw(y_q16), theta,
                                   fixed::Q16::FromRaw(speed_q16)),
      params);
  return in;
}

RolloutConfig DefaultRolloutConfig(const model::ModelParams& params) {
  RolloutConfig c{};
  c.samples = 16;
  c.steps = 40;
  c.seed = 12345U;
  c.max_speed_q16 = static_cast<int32_t>(Clamp<int64_t>(
      fixed::RoundDiv(int64_t{params.uav_speed_mm_s} << 17, 1000), 0, kMaxRolloutSpeedQ16));
  c.accel_horizon_steps = 20;
  c.posterior_scale_q16 = 1 << 15;
  c.posterior_min_sigma_q16 = 2 << 16;
  return c;
}

RolloutStatus RolloutRefiner::Init(const model::ModelParams& p, const RolloutConfig& config) {
  initialised_ = false;
  if (model::Validate(p) != model::ModelStatus::kOk) return RolloutStatus::kBadModel;
  if (256 % p.heading_count != 0) return RolloutStatus::kBadModel;
  // A valid model has at most kMaxActions actions, which the rollouts' arrays hold; and a
  // positive UAV step and cell (model::Validate: speed >= 1 m/s, step >= 10 ms, cell >= 0.1 m).
  static_assert(kMaxActionsRefine == model::kMaxActions);
  const int64_t u_step_um = int64_t{p.uav_speed_mm_s} * p.step_ms;
  const int64_t cell_um = int64_t{p.cell_mm} * 1000;
  if (u_step_um > kMaxUavStepUm || cell_um > 100'000'000) {
    return RolloutStatus::kBadModel;  // > 100 m per step or per cell: outside the um ranges.
  }
  // A sensor range above 10 km could overflow reward * gamma^t (int64, 8 um * Q30); the
  // rollout positions are clamped to +-1.5 km anyway.
  if (p.c_max_mm > 10'000'000) return RolloutStatus::kBadModel;
  if (config.samples < 1 || config.samples > kMaxRolloutSamples || config.steps < 1 ||
      config.steps > kMaxRolloutSteps || config.max_speed_q16 < 0 ||
      config.max_speed_q16 > kMaxRolloutSpeedQ16 || config.accel_horizon_steps < 0 ||
      config.accel_horizon_steps > kMaxRolloutSteps || config.posterior_scale_q16 < 0 ||
      config.posterior_scale_q16 > (1 << 16) || config.posterior_min_sigma_q16 < 0 ||
      config.posterior_min_sigma_q16 > kMaxStartPositionSigmaQ16) {
    return RolloutStatus::kBadConfig;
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
    d = RoundShiftRight(d * gamma_q30, 30);
  }
  initialised_ = true;
  return RolloutStatus::kOk;
}

RolloutResult RolloutRefiner::Decide(const RolloutInput& in, const CoarseLookup& lookup) const {
  RolloutResult r;
  if (!ReadyToDecide(initialised_, lookup, &r)) return r;
  const model::ModelParams& p = params_;
  const int32_t m = p.heading_count;
  const int32_t amax = model::MaxActionSteps(p);
  const auto look = [&](int32_t speed_index, int32_t ix, int32_t iy, int32_t k) {
    return ClampedLookupAction(lookup, speed_index, ix, iy, k, m, amax, &r.flags);
  };

  const int32_t speed_q16 = ClampFlagged(in.speed_q16, 0, config_.max_speed_q16, &r.flags);
  const int32_t accel_q16 =
      ClampFlagged(in.accel_q16, -kMaxRolloutAccelQ16, kMaxRolloutAccelQ16, &r.flags);

  // The start's grid state comes from the frame stage (clamped into range, so a state of
  // other params cannot index out of bounds): the start lookup, heading index and table speed.
  const frame::GridState& g = in.grid;
  r.speed_index = Clamp(g.speed_index, 0, p.target_speed_count - 1);
  const int32_t k0 = WrapHeadingIndex(g.heading, m);
  r.start_heading = k0;
  r.lookup_action = look(r.speed_index, Clamp(g.ix, 0, p.grid_vertices_x - 1),
                         Clamp(g.iy, 0, p.grid_vertices_y - 1), k0);
  r.action = r.lookup_action;
  if (!g.in_grid) {
    r.status = RolloutStatus::kOutsideGrid;
    return r;
  }
  // The exact sub-index heading offset delta of theta from heading k0.
  const fixed::Angle delta = in.theta - fixed::Angle::FromHeadingIndex(k0, m);
  const fixed::SinCos<30> sc_delta = fixed::SinCosQ30(delta);
  const int64_t cos_d = sc_delta.cos.raw();
  const int64_t sin_d = sc_delta.sin.raw();
  // Start position in um (Q16 m * 10^6 / 2^16 = * 15625 / 1024, rounded), clamped.
  const auto start_um = [](int32_t q16) {
    return static_cast<int32_t>(Clamp<int64_t>(RoundShiftRight(int64_t{q16} * 15625, 10),
                                               -kMaxRolloutPositionUm, kMaxRolloutPositionUm));
  };
  const int32_t x0 = start_um(in.x_q16);
  const int32_t y0 = start_um(in.y_q16);
  // The start-state spread per axis, Cholesky factor of [[P00, P01], [P01, P11]] (Q16):
  // position error sp z1, velocity error l10 z1 + l11 z2, each scaled by posterior_scale.
  const StartSpread spread =
      SpreadOf(in, config_.posterior_scale_q16, config_.posterior_min_sigma_q16);

  // UAV displacement per lattice heading j (angle j * 2 pi / m + delta), um per step, with the
  // angle sum from the exact table: y is u sin(j + delta), x is u cos(j + delta) = u sin(j + m/4
  // + delta), the same number (the table's sin at j + m/4 is its cos at j, and its cos at j +
  // m/4 is minus its sin at j, exactly: both are the rounded value; the rounding is odd). So one
  // array of u sin gives both steps: the y step at k, the x step at k + m/4, read straight from
  // the array when its first m/4 entries fit again after the m (every m but 256), else at
  // (k + m/4) mod m.
  std::array<int32_t, model::kMaxHeadings> u_sin_um{};
  for (int32_t j = 0; j < m; ++j) {
    const fixed::SinCos<30> sc_j = fixed::HeadingSinCosQ30(j, m);
    const int64_t cj = sc_j.cos.raw();
    const int64_t sj = sc_j.sin.raw();
    const int64_t sin_q30 = RoundShiftRight(sj * cos_d + cj * sin_d, 30);
    u_sin_um[static_cast<size_t>(j)] =
        static_cast<int32_t>(RoundShiftRight(sin_q30 * u_step_um_, 30));
  }
  const int32_t quarter_turn = m / 4;  // Validate: m is a multiple of 4.
  const bool cos_follows_sin = m + quarter_turn <= model::kMaxHeadings;
  if (cos_follows_sin) std::copy_n(u_sin_um.begin(), quarter_turn, u_sin_um.begin() + m);
  const int32_t* const dy_um = u_sin_um.data();
  const int32_t* const dx_um = u_sin_um.data() + quarter_turn;  // cos_follows_sin

  const int32_t samples = config_.samples;
  const int32_t steps = config_.steps;
  // Per step t: the target's travel (um, subtracted from x) and the table speed of the lookups
  // from v(t) = clamp(v + a min(t + 1, T), 0, max).
  std::array<int32_t, kMaxRolloutSteps> travel_um{};
  std::array<uint8_t, kMaxRolloutSteps> step_speed_index{};  // < kMaxTargetSpeeds
  for (int32_t t = 0; t < steps; ++t) {
    const int64_t ramp_steps = std::min(t + 1, config_.accel_horizon_steps);
    const int64_t v_q16 = Clamp<int64_t>(int64_t{speed_q16} + int64_t{accel_q16} * ramp_steps, 0,
                                         config_.max_speed_q16);
    travel_um[static_cast<size_t>(t)] =
        static_cast<int32_t>(RoundShiftRight(v_q16 * p.step_ms * 1000, 16));
    step_speed_index[static_cast<size_t>(t)] =
        static_cast<uint8_t>(accel_q16 == 0 ? r.speed_index : NearestSpeedIndex(p, v_q16));
  }
  LookupMemo memo(p.grid_vertices_x, p.grid_vertices_y, m, p.target_speed_count, amax);
  // Per-decision invariants of the inner loop, in registers rather than reloaded per step.
  // Init accepts only heading counts dividing 256, powers of two: k mod m is k & (m - 1).
  const int32_t heading_mask = m - 1;
  const int32_t cell_um = cell_um_;
  const int32_t center_x = (p.grid_vertices_x - 1) / 2;
  const int32_t center_y = (p.grid_vertices_y - 1) / 2;
  const int32_t last_x = p.grid_vertices_x - 1;
  const int32_t last_y = p.grid_vertices_y - 1;
  const auto c_max_8um = static_cast<int32_t>(c_max_8um_);  // <= 1.25e9 (Init: C_max <= 10 km)
  const uint32_t keep_threshold = keep_threshold_;
  const uint32_t plus_threshold = plus_threshold_;
  for (int32_t a = -amax; a <= amax; ++a) {
    int64_t total = 0;
    uint32_t rng = config_.seed;  // Common random numbers: every action sees the same draws.
    uint32_t start_rng = RolloutStartSeed(config_.seed);
    for (int32_t s = 0; s < samples; ++s) {
      // This sample's target error (position um, velocity um per step), the UAV relative to
      // the drawn target: the start moves by -error, every step by -velocity error.
      const StartOffset off = DrawStartOffset(spread, p.step_ms, &start_rng);
      int32_t x = ClampPositionUm(int64_t{x0} - off.x_um);
      int32_t y = ClampPositionUm(int64_t{y0} - off.y_um);
      int32_t k = WrapHeadingIndex(k0 + a, m);
      // The rest of step t once the UAV has moved: the reward, the heading noise and the lookup.
      const auto reward_noise_lookup = [&](int32_t t) __attribute__((always_inline)) {
        const int32_t x8 = DivideBy8(x);
        const int32_t y8 = DivideBy8(y);
        // |x8|, |y8| <= 1.875e8: the square is below 2^57.
        const uint64_t dist2_64um2 =
            static_cast<uint64_t>(int64_t{x8} * x8) + static_cast<uint64_t>(int64_t{y8} * y8);
        const auto dist_8um = static_cast<int32_t>(
            dist2_64um2 == 0 ? 0U : fixed::IsqrtFloorPositiveBelow62(dist2_64um2));
        // C_max - |q| is within int32 (|q| <= 2.7e8 at the position clamp): one 32x32 product.
        total += int64_t{c_max_8um - dist_8um} * discount_q30_[static_cast<size_t>(t)] >> 14;
        rng = NextRandom(rng);
        const uint32_t draw = rng >> 8;
        if (draw >= keep_threshold) k += draw < plus_threshold ? 1 : -1;
        k &= heading_mask;
        const int32_t ix = NearestIndex(x, cell_um, center_x, last_x);
        const int32_t iy = NearestIndex(y, cell_um, center_y, last_y);
        k = (k + memo.Action(lookup, step_speed_index[static_cast<size_t>(t)], ix, iy, k, amax,
                             &r.flags)) &
            heading_mask;
      };
      if (cos_follows_sin) {
        // Every step's x and y displacement, drift included, is within int32 (kMaxDriftUm): the
        // sums in 32 bits, no partial sum overflowing (each is bounded by the whole's bound).
        const auto vx_um = static_cast<int32_t>(off.vx_um_step);
        const auto vy_um = static_cast<int32_t>(off.vy_um_step);
        for (int32_t t = 0; t < steps; ++t) {
          // The sums are clamped exactly as in int64.
          x = ClampedSumUm(x, dx_um[k] - travel_um[static_cast<size_t>(t)] - vx_um);
          y = ClampedSumUm(y, dy_um[k] - vy_um);
          reward_noise_lookup(t);
        }
      } else {
        for (int32_t t = 0; t < steps; ++t) {
          // m = 256: the x step at the wrapped index, the sums in int64, the same clamp.
          x = ClampPositionUm(int64_t{x} + dy_um[(k + quarter_turn) & heading_mask] -
                              travel_um[static_cast<size_t>(t)] - off.vx_um_step);
          y = ClampPositionUm(int64_t{y} + dy_um[k] - off.vy_um_step);
          reward_noise_lookup(t);
        }
      }
    }
    r.return_sum[static_cast<size_t>(a + amax)] = total;
  }

  // Largest return; ties keep the lookup action, then 0, +1, -1, +2, -2, ...
  r.action = ArgmaxActionTiesToLookup(r.return_sum, amax, r.lookup_action);
  r.status = RolloutStatus::kOk;
  return r;
}

}  // namespace mdptrack::refine
