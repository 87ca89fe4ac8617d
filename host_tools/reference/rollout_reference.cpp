#include "reference/rollout_reference.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "mdptrack/fixed/rounding.hpp"
#include "mdptrack/refine/coarse_lookup.hpp"

namespace mdptrack::reference {
using refine::WrapHeadingIndex;

RolloutReferenceInput FromFixed(const refine::RolloutInput& input) {
  const double turn =
      static_cast<double>(static_cast<uint32_t>(input.theta.raw_bam32())) / 4294967296.0;
  return RolloutReferenceInput{input.x_q16 / 65536.0,           input.y_q16 / 65536.0,
                               turn * 2.0 * std::numbers::pi,   input.speed_q16 / 65536.0,
                               input.accel_q16 / 65536.0,       input.pos_var_q16 / 65536.0,
                               input.pos_vel_cov_q16 / 65536.0, input.vel_var_q16 / 65536.0};
}

namespace {

// The start-state spread of one axis: the Cholesky factor of [[P00, P01], [P01, P11]],
// clamped as lib/refine clamps it, times the posterior scale.
struct StartSpreadReference {
  double pos_sigma_m = 0.0;
  double l10_m_s = 0.0;
  double l11_m_s = 0.0;
};

// scale_q16: the posterior scale in Q16 units (an integer); min_sigma_m: the blend's minimum.
StartSpreadReference SpreadOf(const RolloutReferenceInput& in, double scale_q16,
                              double min_sigma_m) {
  const double max_pos = refine::kMaxStartPositionSigmaQ16 / 65536.0;
  const double max_vel = refine::kMaxStartVelocitySigmaQ16 / 65536.0;
  const auto root = [](double var) {
    return std::isfinite(var) ? std::sqrt(std::max(var, 0.0)) : 0.0;
  };
  const double sp = std::min(root(in.pos_var_m2), max_pos);
  const double l10 = sp == 0.0 || !std::isfinite(in.pos_vel_cov_m2_s)
                         ? 0.0
                         : std::clamp(in.pos_vel_cov_m2_s / sp, -max_vel, max_vel);
  const double l11 = std::min(root(in.vel_var_m2_s2 - l10 * l10), max_vel);
  if (min_sigma_m > 0.0) {
    // The blend weight and the weighted scale, each rounded to Q16 as lib/refine rounds them
    // (part of the algorithm).
    const double w_q16 =
        std::clamp(std::round((sp - min_sigma_m) / min_sigma_m * 65536.0), 0.0, 65536.0);
    scale_q16 = std::round(scale_q16 * w_q16 / 65536.0);
  }
  const double scale = scale_q16 / 65536.0;
  return {sp * scale, l10 * scale, l11 * scale};
}

// lib/refine's bounded normal draw, exactly: four 16-bit uniforms, centred, times sqrt(3)
// as Q16 (refine::kStartNormalScaleQ16).
double StartNormal(uint32_t* state) {
  int64_t sum = 0;
  for (int32_t i = 0; i < 4; ++i) {
    *state = *state * 1664525U + 1013904223U;
    sum += *state >> 16;
  }
  return static_cast<double>(sum - 131070) * static_cast<double>(refine::kStartNormalScaleQ16) /
         4294967296.0;
}

}  // namespace

RolloutReferenceResult RolloutReference(const model::ModelParams& p,
                                        const refine::RolloutConfig& config_in,
                                        const RolloutReferenceInput& in,
                                        const LookupCallback& lookup) {
  RolloutReferenceResult r;
  refine::RolloutRefiner check;
  r.status = check.Init(p, config_in);
  if (r.status != refine::RolloutStatus::kOk) return r;
  if (!lookup) {
    r.status = refine::RolloutStatus::kNoLookup;
    return r;
  }
  const refine::RolloutConfig& config = check.config();  // Defaults filled in.
  const int32_t m = p.heading_count;
  const int32_t amax = model::MaxActionSteps(p);
  const double step_rad = 2.0 * std::numbers::pi / m;
  const double cell_m = p.cell_mm / 1000.0;
  const double u_m = p.uav_speed_mm_s / 1000.0 * (p.step_ms / 1000.0);
  const double gamma = p.discount_ppm / 1e6;
  const double c_max_m = p.c_max_mm / 1000.0;
  const double limit_m = refine::kMaxRolloutPositionUm / 1e6;

  uint8_t flags = 0;  // The double reference reports no flags.
  const double v = ClampSpeed(in.speed_m_s, config.max_speed_q16, &flags);
  const double v_max = config.max_speed_q16 / 65536.0;
  const auto nearest_speed = [&p](double speed_m_s) { return NearestSpeedIndex(speed_m_s, p); };
  r.speed_index = nearest_speed(v);
  const double a_max = refine::kMaxRolloutAccelQ16 / 65536.0;
  const double accel = std::isnan(in.accel_m_s2) ? 0.0 : std::clamp(in.accel_m_s2, -a_max, a_max);
  // Per step: the target speed v(t) = clamp(v + a min(t + 1, T), 0, v_max) and its table speed.
  std::vector<double> step_speed(static_cast<size_t>(config.steps));
  std::vector<int32_t> step_speed_index(static_cast<size_t>(config.steps));
  for (int32_t t = 0; t < config.steps; ++t) {
    const double ramp = std::min(t + 1, config.accel_horizon_steps);
    const double vt = std::clamp(v + accel * ramp, 0.0, v_max);
    step_speed[static_cast<size_t>(t)] = vt;
    step_speed_index[static_cast<size_t>(t)] = accel == 0.0 ? r.speed_index : nearest_speed(vt);
  }
  // Nearest index, halves away from zero, and the margin to the rounding boundary.
  const auto nearest = [&](double pos_m, int32_t n) {
    const double q = pos_m / cell_m;
    const double margin = std::fabs(std::fabs(q - std::trunc(q)) - 0.5) * cell_m;
    r.min_boundary_margin_m = std::min(r.min_boundary_margin_m, margin);
    return std::clamp(static_cast<int32_t>(std::round(q)) + (n - 1) / 2, 0, n - 1);
  };
  const auto look = [&](int32_t speed_index, double x, double y, int32_t k) {
    return std::clamp(lookup(speed_index, nearest(x, p.grid_vertices_x),
                             nearest(y, p.grid_vertices_y), WrapHeadingIndex(k, m)),
                      -amax, amax);
  };
  const double theta = std::remainder(in.theta_rad, 2.0 * std::numbers::pi);
  const int32_t k0 = WrapHeadingIndex(static_cast<int32_t>(std::floor(theta / step_rad + 0.5)), m);
  r.start_heading = k0;
  const double delta = std::remainder(theta - k0 * step_rad, 2.0 * std::numbers::pi);
  const double half_x = (p.grid_vertices_x - 1) / 2;
  const double half_y = (p.grid_vertices_y - 1) / 2;
  const double gx = std::round(in.x_m / cell_m) + half_x;
  const double gy = std::round(in.y_m / cell_m) + half_y;
  const bool outside = gx < 0 || gx >= p.grid_vertices_x || gy < 0 || gy >= p.grid_vertices_y;
  r.lookup_action = look(r.speed_index, in.x_m, in.y_m, k0);
  r.action = r.lookup_action;
  if (outside) {
    r.status = refine::RolloutStatus::kOutsideGrid;
    return r;
  }
  r.return_m.assign(static_cast<size_t>(2 * amax + 1), 0.0);
  const StartSpreadReference spread = SpreadOf(in, static_cast<double>(config.posterior_scale_q16),
                                               config.posterior_min_sigma_q16 / 65536.0);
  const uint64_t keep_threshold =
      (uint64_t{static_cast<uint32_t>(p.heading_keep_ppm)} << 24) / 1'000'000U;
  const uint64_t plus_threshold = keep_threshold + (((uint64_t{1} << 24) - keep_threshold) >> 1);
  for (int32_t a = -amax; a <= amax; ++a) {
    double total = 0.0;
    uint32_t rng = config.seed;
    uint32_t start_rng = refine::RolloutStartSeed(config.seed);
    for (int32_t s = 0; s < config.samples; ++s) {
      // The drawn target error (x then y: z1, z2 each); the UAV relative to that target.
      const double zx1 = StartNormal(&start_rng);
      const double zx2 = StartNormal(&start_rng);
      const double zy1 = StartNormal(&start_rng);
      const double zy2 = StartNormal(&start_rng);
      const double vx_err = spread.l10_m_s * zx1 + spread.l11_m_s * zx2;
      const double vy_err = spread.l10_m_s * zy1 + spread.l11_m_s * zy2;
      double x = std::clamp(in.x_m - spread.pos_sigma_m * zx1, -limit_m, limit_m);
      double y = std::clamp(in.y_m - spread.pos_sigma_m * zy1, -limit_m, limit_m);
      int32_t k = WrapHeadingIndex(k0 + a, m);
      double discount = 1.0;
      for (int32_t t = 0; t < config.steps; ++t) {
        const double heading = k * step_rad + delta;
        x = std::clamp(x + u_m * std::cos(heading) -
                           (step_speed[static_cast<size_t>(t)] + vx_err) * (p.step_ms / 1000.0),
                       -limit_m, limit_m);
        y = std::clamp(y + u_m * std::sin(heading) - vy_err * (p.step_ms / 1000.0), -limit_m,
                       limit_m);
        total += discount * (c_max_m - std::hypot(x, y));
        discount *= gamma;
        rng = rng * 1664525U + 1013904223U;
        const uint32_t draw = rng >> 8;
        if (draw >= keep_threshold) k += draw < plus_threshold ? 1 : -1;
        k = WrapHeadingIndex(k + look(step_speed_index[static_cast<size_t>(t)], x, y, k), m);
      }
    }
    r.return_m[static_cast<size_t>(a + amax)] = total;
  }
  r.action = refine::ArgmaxActionTiesToLookup(r.return_m, amax, r.lookup_action);
  r.status = refine::RolloutStatus::kOk;
  return r;
}

}  // namespace mdptrack::reference
