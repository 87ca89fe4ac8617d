// Host tests of the rollouts at the edges of their contract: a rollout whose x sum leaves
// int32 (the slowest UAV step against the fastest target over the longest step, from the far
// edge of the position clamp), and the covariance blend switched off (min sigma 0).
#include <array>
#include <cstdint>

#include "mdptrack/fixed/angle.hpp"
#include "mdptrack/model/model_params.hpp"
#include "mdptrack/refine/coarse_lookup.hpp"
#include "mdptrack/refine/rollout.hpp"

// CppUTest last: its leak-detection macros must not see the standard headers.
#include <CppUTest/TestHarness.h>

namespace {

using mdptrack::fixed::Angle;
using mdptrack::model::ModelParams;
using namespace mdptrack::refine;

int32_t KeepHeading(const void*, int32_t, int32_t, int32_t, int32_t) { return 0; }

bool SameReturns(const RolloutResult& a, const RolloutResult& b) {
  return a.return_sum == b.return_sum;
}

}  // namespace

TEST_GROUP(RolloutBounds) {
  ModelParams params = mdptrack::model::Table1Params();
  RolloutConfig config = DefaultRolloutConfig(params);
  RolloutRefiner* rollout = nullptr;
  void setup() override {
    static RolloutRefiner storage;  // ~ 2 KB of tables: off the stack.
    rollout = &storage;
  }
};

// 10 s steps of a 10 m/s UAV (100 m, the rollouts' largest step) against a 100 m/s target
// (1 km per step): from 1449 m behind the target, heading away from it, the first x sum is
// -1.449e9 - 1.1e9 um, beyond int32. It clamps to the position limit on the side of the step,
// as the int64 sum would, and so does the second step: both rewards are C_max minus about
// 1500 m. (Clamped on the wrong side, the second step would end 400 m from the target.)
TEST(RolloutBounds, XSumBeyondInt32ClampsToThePositionLimit) {
  ModelParams slow = params;
  slow.step_ms = 10000;
  slow.uav_speed_mm_s = 10000;
  slow.cell_mm = 100000;
  slow.grid_vertices_x = 29;
  slow.grid_vertices_y = 29;
  CHECK(mdptrack::model::Validate(slow) == mdptrack::model::ModelStatus::kOk);
  RolloutConfig fast = DefaultRolloutConfig(slow);
  fast.max_speed_q16 = 100 << 16;
  fast.steps = 2;
  CHECK(rollout->Init(slow, fast) == RolloutStatus::kOk);
  const RolloutInput in =
      RolloutInputFromTargetFrame(-(1449 << 16), 0, Angle::HalfTurn(), 100 << 16, 0, slow);
  CHECK(in.grid.in_grid);
  const RolloutResult far = rollout->Decide(in, CoarseLookup{&KeepHeading, nullptr});
  CHECK(far.status == RolloutStatus::kOk);
  // Every sample starts at the point estimate (no covariance), so the return is samples times
  // (r0 + gamma r1), r = C_max - d, d in [1500, 1502] m: |y| stays below 77 m (two steps of
  // 100 m at most 22.5 degrees off the x axis). 1 m of slack: the 8 um distance floor and the
  // Q30 discount.
  const double gamma = slow.discount_ppm / 1e6;
  const double c_max_m = slow.c_max_mm / 1000.0;
  const double weight = fast.samples * (1.0 + gamma);
  const int32_t amax = mdptrack::model::MaxActionSteps(slow);
  for (int32_t a = -amax; a <= amax; ++a) {
    const double ret_m = static_cast<double>(far.return_sum[static_cast<size_t>(a + amax)]) /
                         static_cast<double>(kRolloutReturnUnitsPerMetre);
    CHECK(ret_m <= weight * (c_max_m - 1500.0 + 1.0));
    CHECK(ret_m >= weight * (c_max_m - 1502.0 - 1.0));
  }
}

// With the blend off (posterior_min_sigma_q16 0) a 1 m position sigma spreads the starts at
// the full posterior_scale; with the default 2 m minimum it is below the minimum, so every
// rollout starts at the point estimate, exactly as without a covariance.
TEST(RolloutBounds, BlendOffSpreadsEvenASmallCovariance) {
  const RolloutInput point =
      RolloutInputFromTargetFrame(60 << 16, 40 << 16, Angle::QuarterTurn(), 6 << 16, 0, params);
  RolloutInput spread = point;
  spread.pos_var_q16 = 1 << 16;  // 1 m^2
  spread.vel_var_q16 = 1 << 16;
  CHECK(rollout->Init(params, config) == RolloutStatus::kOk);
  const CoarseLookup lookup{&KeepHeading, nullptr};
  const RolloutResult blended_point = rollout->Decide(point, lookup);
  const RolloutResult blended_spread = rollout->Decide(spread, lookup);
  CHECK(SameReturns(blended_point, blended_spread));
  RolloutConfig unblended = config;
  unblended.posterior_min_sigma_q16 = 0;
  CHECK(rollout->Init(params, unblended) == RolloutStatus::kOk);
  const RolloutResult unblended_point = rollout->Decide(point, lookup);
  const RolloutResult unblended_spread = rollout->Decide(spread, lookup);
  CHECK(SameReturns(blended_point, unblended_point));  // No covariance: nothing to blend.
  CHECK_FALSE(SameReturns(unblended_point, unblended_spread));
}

// The rollouts' 32-bit steps are sized for model steps up to kMaxRolloutStepMs (rollout.cpp's
// static_assert on the largest step): no longer step makes a valid model.
TEST(RolloutBounds, NoValidModelStepsLongerThanTheRolloutsBound) {
  ModelParams longest = params;
  longest.step_ms = kMaxRolloutStepMs;
  CHECK(mdptrack::model::Validate(longest) == mdptrack::model::ModelStatus::kOk);
  longest.step_ms = kMaxRolloutStepMs + 1;
  CHECK(mdptrack::model::Validate(longest) == mdptrack::model::ModelStatus::kBadStep);
}
