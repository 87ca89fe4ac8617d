// Host-only tests of lib/refine's rollout refinement (mdptrack/refine/rollout.hpp, fixed point)
// against its double reference (host_tools/reference/rollout_reference.hpp) on the solved coarse
// model TestCoarse() provides on the host (refine_host_test.cpp). The portable rollout tests
// (bad setups, clamps, determinism) are in refine_test.cpp.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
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
double DerivedReturnBoundM(const ModelParams& p, const RolloutConfig& c) {
  const double gamma = p.discount_ppm / 1e6;
  const double lsb = std::ldexp(1.0, -30);
  const double trig_um = 5.5 * lsb * p.uav_speed_mm_s * p.step_ms;
  double sum = 0.0;
  double gt = 1.0;
  for (int32_t t = 0; t < c.steps; ++t) {
    const double n = t + 1.0;
    const double pos_m = std::hypot(0.5 + n * (1.0 + trig_um), 0.5 + n * (0.5 + trig_um)) * 1e-6;
    const double dist_m = (std::sqrt(2.0) + 1.0) * 8e-6;
    const double disc = ((t > 0 ? t * std::pow(gamma, t - 1) : 0.0) + 0.5 / (1.0 - gamma)) * lsb;
    sum += gt * (pos_m + dist_m) + disc * 1000.0 + 8e-6 / 65536.0;
    gt *= gamma;
  }
  return sum * c.samples;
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
        const double e = std::fabs(static_cast<double>(fx.return_sum[ai]) /
                                       static_cast<double>(kRolloutReturnUnitsPerMetre) -
                                   db.return_m[ai]);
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
