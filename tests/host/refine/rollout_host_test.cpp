// Host-only tests of lib/refine's rollout refinement (mdptrack/refine/rollout.hpp, fixed point)
// against its double reference (host_tools/reference/rollout_reference.hpp) on the solved coarse
// model TestCoarse() provides on the host (refine_host_test.cpp). The portable rollout tests
// (bad setups, clamps, determinism) are in refine_test.cpp.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <random>

#include "mdptrack/fixed/angle.hpp"
#include "mdptrack/model/model_params.hpp"
#include "mdptrack/refine/rollout.hpp"
#include "reference/rollout_reference.hpp"
#include "refine_test_coarse.hpp"

// CppUTest last: its leak-detection macros must not see the standard headers.
#include <CppUTest/TestHarness.h>

namespace {

using mdptrack::model::ModelParams;
using namespace mdptrack::refine;
namespace ref = mdptrack::reference;

// Error bound of the fixed-point summed return (RolloutResult::return_sum /
// kRolloutReturnUnitsPerMetre) against the double reference on the same trajectories (same
// lookups), for the coarse model (u = 12 m/step, 12 m cells, 31 x 31 vertices, C_max = 300 m, gamma
// = 0.95) and the default config (16 samples of 40 steps), speeds <= 14 m/s, start inside the grid.
// Per sample, with n = t + 1 moves made before the reward of step t:
// - position: the start is rounded to 1 um (0.5 um per axis); each step adds a displacement
//   rounded to 1 um (0.5 um per axis), and in x also the target's v dt rounded to 1 um
//   (0.5 um); the heading's cos/sin come from the exact Q30 table (0.5 LSB) rotated by
//   SinCosQ30(delta) (kSinCosQ30MaxErrorLsb = 3 LSB) and rounded (0.5 LSB):
//   3 sqrt2 + 0.5 sqrt2 + 0.5 <= 5.5 LSB of Q30 = 5.5 * 12 m / 2^30 = 0.062 um per step. So
//   |ex| <= 0.5 + 1.062 n um, |ey| <= 0.5 + 0.562 n um: at n = 40, hypot = 48.7 um
//   (kPositionErrorM below).
// - distance: x / 8 and y / 8 truncate (< 1 unit each, <= sqrt2 * 8 um on the hypot) and the
//   floor square root loses < 1 unit (8 um): <= 19.32 um, one-sided.
// - discount: gamma^t in Q30 from floor(gamma 2^30) (< 1 LSB off), each product rounded
//   (0.5 LSB): |D_t - gamma^t| <= t gamma^(t-1) + 0.5 / (1 - gamma) LSB, times |C_max - d|
//   <= 1000 m (d <= 180 sqrt2 + 40 * (12 + 14) = 1295 m).
// - the >> 14 to the return unit floors: < 1 unit = 1.2e-10 m per step.
// Sum over t < 40 of gamma^t (position + distance) = 6.44e-4 m, of the discount term
// 5.96e-4 m, of the floor 5e-9 m: 1.240e-3 m per sample, 0.0198 m over 16 samples
// (DerivedReturnBoundM evaluates this; the test below checks the constant covers it).
constexpr double kReturnErrorBoundM = 0.02;  // 0.0198 m derived above, rounded up.
// The accumulated position error after 40 steps is <= 48.7 um (above): where every lookup
// position of the reference is farther than this from a nearest-vertex rounding boundary the
// fixed point takes the same lookups (the same trajectories), and the bound above applies.
constexpr double kPositionErrorM = 1e-4;

// The evaluated derivation above, for the test's model and config (the constant must cover it).
// start_um and drift_um add a start-state spread's error per axis (see
// kSpreadStartErrorUm below): at the start, and per step.
double DerivedReturnBoundM(const ModelParams& p, const RolloutConfig& c, double start_um = 0.0,
                           double drift_um = 0.0) {
  const double gamma = p.discount_ppm / 1e6;
  const double lsb = std::ldexp(1.0, -30);
  const double trig_um = 5.5 * lsb * p.uav_speed_mm_s * p.step_ms;
  double sum = 0.0;
  double gt = 1.0;
  for (int32_t t = 0; t < c.steps; ++t) {
    const double n = t + 1.0;
    const double pos_m = std::hypot(0.5 + start_um + n * (1.0 + trig_um + drift_um),
                                    0.5 + start_um + n * (0.5 + trig_um + drift_um)) *
                         1e-6;
    const double dist_m = (std::sqrt(2.0) + 1.0) * 8e-6;
    const double disc = ((t > 0 ? t * std::pow(gamma, t - 1) : 0.0) + 0.5 / (1.0 - gamma)) * lsb;
    sum += gt * (pos_m + dist_m) + disc * 1000.0 + 8e-6 / 65536.0;
    gt *= gamma;
  }
  return sum * c.samples;
}

// |fixed - double| of one action's summed return, in metres.
double ReturnErrorM(const RolloutResult& fx, const ref::RolloutReferenceResult& db, size_t ai) {
  return std::fabs(static_cast<double>(fx.return_sum[ai]) /
                       static_cast<double>(kRolloutReturnUnitsPerMetre) -
                   db.return_m[ai]);
}

// A uniformly random state inside the coarse grid, any exact heading, speed in [0, max].
RolloutInput RandomRolloutInput(std::mt19937& rng, const ModelParams& p, double speed_max_m_s) {
  const CorridorInput base = mdptrack::test::RandomInput(rng, p, speed_max_m_s);
  return mdptrack::refine::RolloutInputFromTargetFrame(
      base.x_q16, base.y_q16, mdptrack::fixed::Angle::FromBam32(static_cast<int32_t>(rng())),
      base.speed_q16, 0, p);
}

}  // namespace

TEST_GROUP(RolloutHost) {
  const mdptrack::test::RefineTestCoarse& coarse = mdptrack::test::TestCoarse();
  RolloutConfig config = DefaultRolloutConfig(coarse.params);
  RolloutRefiner rollout;
  ref::LookupCallback reference_lookup;
  void setup() override {
    CHECK(rollout.Init(coarse.params, config) == RolloutStatus::kOk);
    const CoarseLookup l = coarse.lookup;
    reference_lookup = [l](int32_t speed_index, int32_t ix, int32_t iy, int32_t heading) {
      return l.fn(l.context, speed_index, ix, iy, heading);
    };
  }
  void teardown() override { reference_lookup = nullptr; }
};

TEST(RolloutHost, DerivedBoundIsCoveredByTheConstant) {
  const double derived = DerivedReturnBoundM(coarse.params, config);
  std::printf("\nrollout return error bound derived %g m, stated %g m\n", derived,
              kReturnErrorBoundM);
  CHECK(derived <= kReturnErrorBoundM);
  // The position error the margin test relies on: within kPositionErrorM after all steps.
  const double trig_um = 5.5 * std::ldexp(1.0, -30) * coarse.params.uav_speed_mm_s * 1000.0;
  const double n = config.steps;
  CHECK(std::hypot(0.5 + n * (1.0 + trig_um), 0.5 + n * (0.5 + trig_um)) * 1e-6 < kPositionErrorM);
}

TEST(RolloutHost, FixedAgreesWithDoubleOnRandomStates) {
  std::mt19937 rng(17);
  constexpr int kStates = 600;
  const int32_t amax = mdptrack::model::MaxActionSteps(coarse.params);
  int agree = 0;
  int checked = 0;      // states with a boundary margin above the position error
  int by_gap = 0;       // disagreements within 2x the bound of a tie
  int by_boundary = 0;  // disagreements at a lookup rounding boundary
  int refined_differs = 0;
  double worst_err_m = 0.0;
  for (int i = 0; i < kStates; ++i) {
    RolloutInput in = RandomRolloutInput(rng, coarse.params, 14.0);
    // Every other state ramps its speed, by up to +-1 m/s^2 (3x the arrowhead's).
    if (i % 2 == 1) {
      in.accel_q16 = std::uniform_int_distribution<int32_t>(-65536, 65536)(rng);
    }
    const RolloutResult fx = rollout.Decide(in, coarse.lookup);
    const ref::RolloutReferenceResult db =
        ref::RolloutReference(coarse.params, config, ref::FromFixed(in), reference_lookup);
    CHECK(fx.status == RolloutStatus::kOk);
    CHECK(db.status == RolloutStatus::kOk);
    LONGS_EQUAL(db.speed_index, fx.speed_index);
    LONGS_EQUAL(db.start_heading, fx.start_heading);
    LONGS_EQUAL(db.lookup_action, fx.lookup_action);
    // Speeds above the table (12 m/s) but below the clamp (2 u = 24 m/s): not flagged.
    LONGS_EQUAL(0, fx.flags);
    const bool same_paths = db.min_boundary_margin_m > kPositionErrorM;
    if (same_paths) {
      ++checked;
      for (int32_t a = -amax; a <= amax; ++a) {
        const auto ai = static_cast<size_t>(a + amax);
        const double e = ReturnErrorM(fx, db, ai);
        worst_err_m = std::max(worst_err_m, e);
        CHECK(e <= kReturnErrorBoundM);
      }
    }
    if (fx.action == db.action) {
      ++agree;
    } else {
      // The reference prefers db.action; the fixed point must have seen a near-tie, or the
      // trajectories may have diverged at a rounding boundary.
      const double gap = db.return_m[static_cast<size_t>(db.action + amax)] -
                         db.return_m[static_cast<size_t>(fx.action + amax)];
      CHECK(gap >= 0.0);
      if (gap <= 2.0 * kReturnErrorBoundM) {
        ++by_gap;
      } else {
        CHECK(!same_paths);
        ++by_boundary;
      }
    }
    if (db.action != db.lookup_action) ++refined_differs;
  }
  std::printf(
      "\nrollout fixed vs double: agree %d / %d, disagreements near-tie %d, at a boundary %d; "
      "return error max %g m over %d states with margin > %g m; refined != lookup %d\n",
      agree, kStates, by_gap, by_boundary, worst_err_m, checked, kPositionErrorM, refined_differs);
  CHECK(agree * 100 >= 99 * kStates);
  // The error check must cover most states (~6400 lookups per state, each within 1e-4 m of a
  // boundary with probability 1e-4 / 6 m: ~10% of the states expected to be excluded).
  CHECK(checked * 10 >= 7 * kStates);
  // The rollouts must change the lookup choice somewhere (else agreement says little).
  CHECK(refined_differs * 100 >= kStates);
}

// Start states drawn from the estimate's covariance (RolloutInput::pos_var_q16 ...): the fixed
// point draws the same bounded normals z as the double twin, exactly (integer sums times
// kStartNormalScaleQ16). Per axis:
// - start: sigma = sqrt(P00) in Q24, times the scale rounded to Q20 (0.5 / 2^20 m = 0.48 um,
//   times |z| <= 3.46: 1.65 um), the product rounded to Q36 and then to 1 um (0.5 um):
//   <= 2.2 um; kSpreadStartErrorUm = 3.8 leaves room (1.7 um seen in a 20000-draw check).
// - velocity: l10 = P01 / sigma and l11 = sqrt(P11 - l10^2) in Q24 (the rest exact in Q48),
//   each rounded twice with the scale (0.5 / 2^24 m/s, times |z|: 4 * 0.1 um/s, plus l10's
//   error through sigma, l10 / sigma * 3e-8 m/s, below 0.05 um/s for sigma >= 1 m), the sum
//   rounded to Q24 (0.03 um/s), then to 1 um per step (0.5 um): <= 0.93 um per step of 1 s,
//   kSpreadDriftErrorUm. Position sigmas below 1 m are not covered by this bound (l10's error
//   grows as 1 / sigma): the test draws sigma >= 1 m (the Kalman filter's at sigma_obs >= 1 m).
// With the point start's error this is |ex| <= 4.3 + 2.0 n um, |ey| <= 4.3 + 1.5 n um: at n = 40
// hypot 105 um, below kSpreadPositionErrorM; the return bound is DerivedReturnBoundM with these.
constexpr double kSpreadStartErrorUm = 3.8;
constexpr double kSpreadDriftErrorUm = 0.93;
constexpr double kSpreadPositionErrorM = 1.1e-4;
constexpr double kSpreadReturnErrorBoundM = 0.03;  // DerivedReturnBoundM (checked), rounded up.

TEST(RolloutHost, SpreadBoundIsCoveredByTheConstant) {
  const double derived =
      DerivedReturnBoundM(coarse.params, config, kSpreadStartErrorUm, kSpreadDriftErrorUm);
  std::printf("\nrollout return error bound with a start spread derived %g m, stated %g m\n",
              derived, kSpreadReturnErrorBoundM);
  CHECK(derived <= kSpreadReturnErrorBoundM);
  const double trig_um = 5.5 * std::ldexp(1.0, -30) * coarse.params.uav_speed_mm_s * 1000.0;
  const double n = config.steps;
  CHECK(std::hypot(0.5 + kSpreadStartErrorUm + n * (1.0 + trig_um + kSpreadDriftErrorUm),
                   0.5 + kSpreadStartErrorUm + n * (0.5 + trig_um + kSpreadDriftErrorUm)) *
            1e-6 <
        kSpreadPositionErrorM);
}

TEST(RolloutHost, FixedAgreesWithDoubleWithStartSpread) {
  std::mt19937 rng(23);
  constexpr int kStates = 400;
  const int32_t amax = mdptrack::model::MaxActionSteps(coarse.params);
  std::uniform_real_distribution<double> pos_sigma_m(1.0, 12.0);
  std::uniform_real_distribution<double> vel_sigma_m_s(0.0, 1.5);
  std::uniform_real_distribution<double> correlation(-0.9, 0.9);
  int agree = 0;
  int checked = 0;
  int spread_changes = 0;  // states where the spread changes the refined action
  double worst_err_m = 0.0;
  for (int i = 0; i < kStates; ++i) {
    RolloutInput in = RandomRolloutInput(rng, coarse.params, 14.0);
    const RolloutResult point = rollout.Decide(in, coarse.lookup);
    const double sp = pos_sigma_m(rng);
    const double sv = vel_sigma_m_s(rng);
    const double rho = correlation(rng);
    in.pos_var_q16 = static_cast<int32_t>(std::lround(sp * sp * 65536.0));
    in.pos_vel_cov_q16 = static_cast<int32_t>(std::lround(rho * sp * sv * 65536.0));
    in.vel_var_q16 = static_cast<int32_t>(std::lround(sv * sv * 65536.0));
    const RolloutResult fx = rollout.Decide(in, coarse.lookup);
    const ref::RolloutReferenceResult db =
        ref::RolloutReference(coarse.params, config, ref::FromFixed(in), reference_lookup);
    CHECK(fx.status == RolloutStatus::kOk);
    CHECK(db.status == RolloutStatus::kOk);
    LONGS_EQUAL(db.lookup_action, fx.lookup_action);
    if (fx.action != point.action) ++spread_changes;
    const bool same_paths = db.min_boundary_margin_m > kSpreadPositionErrorM;
    if (same_paths) {
      ++checked;
      for (int32_t a = -amax; a <= amax; ++a) {
        const auto ai = static_cast<size_t>(a + amax);
        const double e = ReturnErrorM(fx, db, ai);
        worst_err_m = std::max(worst_err_m, e);
        DOUBLES_EQUAL(0.0, e, kSpreadReturnErrorBoundM);
      }
    }
    if (fx.action == db.action) {
      ++agree;
    } else {
      const double gap = db.return_m[static_cast<size_t>(db.action + amax)] -
                         db.return_m[static_cast<size_t>(fx.action + amax)];
      CHECK(gap >= 0.0);
      if (gap > 2.0 * kSpreadReturnErrorBoundM) CHECK(!same_paths);
    }
  }
  std::printf(
      "\nrollout fixed vs double with a start spread: agree %d / %d, return error max %g m over "
      "%d states with margin > %g m; spread changes the action %d\n",
      agree, kStates, worst_err_m, checked, kSpreadPositionErrorM, spread_changes);
  CHECK(agree * 100 >= 99 * kStates);
  // As for the point start: ~10% of the states expected within the margin of a boundary.
  CHECK(checked * 10 >= 7 * kStates);
  // The spread must change the decision somewhere (else the draws are not used).
  CHECK(spread_changes * 100 >= kStates);
}

TEST(RolloutHost, ZeroScaleOrZeroCovarianceIsThePointEstimate) {
  std::mt19937 rng(29);
  RolloutConfig point_config = config;
  point_config.posterior_scale_q16 = 0;
  RolloutRefiner point_rollout;
  CHECK(point_rollout.Init(coarse.params, point_config) == RolloutStatus::kOk);
  for (int i = 0; i < 50; ++i) {
    RolloutInput in = RandomRolloutInput(rng, coarse.params, 14.0);
    const RolloutResult point = rollout.Decide(in, coarse.lookup);
    // Negative variances count as zero: the point estimate's returns, exactly.
    in.pos_var_q16 = -(1 << 20);
    in.vel_var_q16 = -(1 << 16);
    in.pos_vel_cov_q16 = 1 << 18;  // ignored without a position sigma
    const RolloutResult negative = rollout.Decide(in, coarse.lookup);
    // A real covariance with the scale at 0: the point estimate's returns too.
    in.pos_var_q16 = 100 << 16;
    in.vel_var_q16 = 1 << 16;
    in.pos_vel_cov_q16 = 5 << 16;
    const RolloutResult scaled_out = point_rollout.Decide(in, coarse.lookup);
    for (size_t a = 0; a < point.return_sum.size(); ++a) {
      CHECK(point.return_sum[a] == negative.return_sum[a]);
      CHECK(point.return_sum[a] == scaled_out.return_sum[a]);
    }
    LONGS_EQUAL(point.action, negative.action);
    LONGS_EQUAL(point.action, scaled_out.action);
  }
}

TEST(RolloutHost, HugeCovarianceIsClampedAndMatchesTheTwin) {
  std::mt19937 rng(31);
  for (int i = 0; i < 20; ++i) {
    RolloutInput in = RandomRolloutInput(rng, coarse.params, 14.0);
    in.pos_var_q16 = std::numeric_limits<int32_t>::max();  // 32768 m^2: sigma clamped to 50 m
    in.vel_var_q16 = std::numeric_limits<int32_t>::max();  // clamped to 10 m/s
    in.pos_vel_cov_q16 = std::numeric_limits<int32_t>::min();
    const RolloutResult fx = rollout.Decide(in, coarse.lookup);
    const ref::RolloutReferenceResult db =
        ref::RolloutReference(coarse.params, config, ref::FromFixed(in), reference_lookup);
    CHECK(fx.status == RolloutStatus::kOk);
    CHECK(db.status == RolloutStatus::kOk);
    // The clamped spread is the same in both, and its error bound does not grow with the
    // sigmas (the roundings are in fixed units): the same bound as above.
    const int32_t amax = mdptrack::model::MaxActionSteps(coarse.params);
    if (db.min_boundary_margin_m > kSpreadPositionErrorM) {
      for (int32_t a = -amax; a <= amax; ++a) {
        const auto ai = static_cast<size_t>(a + amax);
        const double e = ReturnErrorM(fx, db, ai);
        DOUBLES_EQUAL(0.0, e, kSpreadReturnErrorBoundM);
      }
    }
  }
}

// A policy that is a function of its arguments only (the rollouts memoise lookups within a
// decision): the heading change -1, 0 or +1 from the cell and the heading.
static int32_t PatternLookup(const void* /*context*/, int32_t speed_index, int32_t ix, int32_t iy,
                             int32_t heading) {
  return (ix * 7 + iy * 3 + heading + speed_index) % 3 - 1;
}

// 256 headings: the one heading count whose quarter turn does not fit the shared sin array,
// so every sample steps with the wrapped index and the int64 sums. That path must decide like
// the double twin, within the same derived bound (the bound's terms do not depend on m).
TEST(RolloutHost, TwoHundredFiftySixHeadingsMatchTheTwin) {
  ModelParams p = coarse.params;
  p.heading_count = 256;
  const RolloutConfig c = DefaultRolloutConfig(p);
  RolloutRefiner fine;
  CHECK(fine.Init(p, c) == RolloutStatus::kOk);
  CHECK(DerivedReturnBoundM(p, c) <= kReturnErrorBoundM);
  const CoarseLookup lookup{&PatternLookup, nullptr};
  const ref::LookupCallback twin_lookup = [](int32_t s, int32_t ix, int32_t iy, int32_t k) {
    return PatternLookup(nullptr, s, ix, iy, k);
  };
  std::mt19937 rng(41);
  constexpr int kStates = 40;
  const int32_t amax = mdptrack::model::MaxActionSteps(p);
  int checked = 0;
  for (int i = 0; i < kStates; ++i) {
    RolloutInput in = RandomRolloutInput(rng, p, 14.0);
    if (i % 2 == 1) in.pos_var_q16 = 25 << 16;  // every other state with a 5 m start spread
    if (i % 2 == 1) in.vel_var_q16 = 1 << 16;
    const RolloutResult fx = fine.Decide(in, lookup);
    const ref::RolloutReferenceResult db =
        ref::RolloutReference(p, c, ref::FromFixed(in), twin_lookup);
    CHECK(fx.status == RolloutStatus::kOk);
    CHECK(db.status == RolloutStatus::kOk);
    LONGS_EQUAL(db.start_heading, fx.start_heading);
    LONGS_EQUAL(db.lookup_action, fx.lookup_action);
    // The spread's bound when a state has one (kSpreadPositionErrorM covers both).
    if (db.min_boundary_margin_m > kSpreadPositionErrorM) {
      ++checked;
      for (int32_t a = -amax; a <= amax; ++a) {
        const double e = ReturnErrorM(fx, db, static_cast<size_t>(a + amax));
        DOUBLES_EQUAL(0.0, e, i % 2 == 1 ? kSpreadReturnErrorBoundM : kReturnErrorBoundM);
      }
    }
  }
  // Most states are away from every rounding boundary (as in the random-state test above).
  CHECK(checked * 10 >= 7 * kStates);
}

// From the target's position, along its course at its speed (12 m/s: exact in Q16, so the
// UAV's step is exactly the target's travel), the first step of every sample of action 0 ends
// on the target: a distance of exactly 0 (the square root's zero case), on both stepping paths
// (64 headings: the shared sin array; 256: the wrapped index). The fixed rollouts stay within
// the derived bound of the double twin.
TEST(RolloutHost, AStepOntoTheTargetMatchesTheTwin) {
  const CoarseLookup lookup{&PatternLookup, nullptr};
  const ref::LookupCallback twin_lookup = [](int32_t s, int32_t ix, int32_t iy, int32_t k) {
    return PatternLookup(nullptr, s, ix, iy, k);
  };
  for (const int32_t headings : {64, 256}) {
    ModelParams p = coarse.params;
    p.heading_count = headings;
    p.uav_speed_mm_s = 12000;
    CHECK(mdptrack::model::Validate(p) == mdptrack::model::ModelStatus::kOk);
    const RolloutConfig c = DefaultRolloutConfig(p);
    static RolloutRefiner onto;  // ~ 2 KB of tables: off the stack.
    CHECK(onto.Init(p, c) == RolloutStatus::kOk);
    CHECK(DerivedReturnBoundM(p, c) <= kReturnErrorBoundM);
    const RolloutInput in =
        RolloutInputFromTargetFrame(0, 0, mdptrack::fixed::Angle(), 12 << 16, 0, p);
    const RolloutResult fx = onto.Decide(in, lookup);
    const ref::RolloutReferenceResult db =
        ref::RolloutReference(p, c, ref::FromFixed(in), twin_lookup);
    CHECK(fx.status == RolloutStatus::kOk);
    CHECK(db.status == RolloutStatus::kOk);
    LONGS_EQUAL(0, fx.start_heading);
    const int32_t amax = mdptrack::model::MaxActionSteps(p);
    for (int32_t a = -amax; a <= amax; ++a) {
      DOUBLES_EQUAL(0.0, ReturnErrorM(fx, db, static_cast<size_t>(a + amax)), kReturnErrorBoundM);
    }
  }
}
