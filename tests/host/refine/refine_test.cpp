// Portable tests of lib/refine (host under CppUTest, firmware under tests/firmware/unit):
// adversarial inputs, the budget cap, determinism, bad setups, and the committed f405
// benchmark cases; for the rollout refinement (rollout.hpp) determinism, bad setups, clamps and
// extreme positions. They run on the coarse policy TestCoarse() provides (refine_test_coarse.hpp:
// a solved reduced model on the host, the committed Table I on firmware). Host-only (the
// host_tools/reference double references): refine_host_test.cpp
// and rollout_host_test.cpp.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <random>

#include "mdptrack/fixed/angle.hpp"
#include "mdptrack/model/model_params.hpp"
#include "mdptrack/refine/corridor.hpp"
#include "mdptrack/refine/lookup_memo.hpp"
#include "mdptrack/refine/result_checksum.hpp"
#include "mdptrack/refine/rollout.hpp"
#include "mdptrack/table/policy_table.hpp"
#include "refine_bench_cases.hpp"
#include "refine_test_coarse.hpp"
#include "table1.hpp"

// CppUTest last: its leak-detection macros must not see the standard headers.
#include <CppUTest/TestHarness.h>

namespace {

using mdptrack::model::ModelParams;
using namespace mdptrack::refine;
using mdptrack::test::RandomInput;
using mdptrack::test::UngatedConfig;

int32_t BadLookup(const void*, int32_t, int32_t, int32_t, int32_t) { return 7; }

}  // namespace

TEST_GROUP(Refine) {
  const mdptrack::test::RefineTestCoarse& coarse = mdptrack::test::TestCoarse();
  CorridorConfig config = UngatedConfig(coarse.params);
  CoarseLookup lookup = coarse.lookup;
  StaticCorridorRefiner<>* refiner = nullptr;
  void setup() override {
    static StaticCorridorRefiner<> storage;  // ~20 KB: keep it off the stack.
    refiner = &storage;
    CHECK(refiner->Init(coarse.params, config) == CorridorStatus::kOk);
  }
};

TEST(Refine, AdversarialInputsStayBoundedAndDefined) {
  const ModelParams& p = coarse.params;
  const auto edge_q16 =
      static_cast<int32_t>(int64_t{p.grid_vertices_x} * p.cell_mm / 2 * 65536 / 1000);
  const std::array<int32_t, 7> positions{0,
                                         edge_q16,
                                         -edge_q16,
                                         edge_q16 - 1,
                                         edge_q16 + 1,
                                         std::numeric_limits<int32_t>::max(),
                                         std::numeric_limits<int32_t>::min()};
  const std::array<int32_t, 7> speeds{
      0, 12 << 16, (12 << 16) + 1, 13 << 16, 40 << 16, -1, std::numeric_limits<int32_t>::max()};
  const std::array<int32_t, 6> headings{
      0, 63, 64, -1, std::numeric_limits<int32_t>::min(), std::numeric_limits<int32_t>::max()};
  int runs = 0;
  for (const int32_t x : positions) {
    for (const int32_t y : std::array<int32_t, 3>{0, edge_q16, -edge_q16 - 1}) {
      for (const int32_t v : speeds) {
        for (const int32_t k : headings) {
          const CorridorInput in{x, y, k, v};
          const CorridorResult r = refiner->Decide(in, lookup);
          CHECK(r.action >= -2 && r.action <= 2);
          CHECK(r.layers_done <= kDefaultCorridorShape.horizon_steps - 1);
          const bool outside = std::abs(int64_t{x}) > edge_q16 || std::abs(int64_t{y}) > edge_q16;
          CHECK((r.status == CorridorStatus::kOutsideGrid) == outside);
          if (outside) LONGS_EQUAL(r.lookup_action, r.action);
          if (v < 0 || v > config.max_speed_q16) CHECK((r.flags & kFlagSpeedClamped) != 0);
          // Wrapped headings refine exactly like their canonical index.
          if (!outside) {
            CorridorInput canon = in;
            canon.heading_index = ((k % 64) + 64) % 64;
            const CorridorResult rc = refiner->Decide(canon, lookup);
            LONGS_EQUAL(rc.action, r.action);
            MEMCMP_EQUAL(rc.q_q16.data(), r.q_q16.data(), sizeof(r.q_q16));
          }
          ++runs;
        }
      }
    }
  }
  CHECK(runs > 500);
}

TEST(Refine, BudgetCapFallsBackToLookup) {
  CorridorConfig capped = config;
  capped.max_layer_backups = 3;
  CHECK(refiner->Init(coarse.params, capped) == CorridorStatus::kOk);
  std::mt19937 rng(9);
  for (int i = 0; i < 50; ++i) {
    const CorridorResult r = refiner->Decide(RandomInput(rng, coarse.params, 12.0), lookup);
    CHECK(r.status == CorridorStatus::kBudgetExhausted);
    LONGS_EQUAL(3, r.layers_done);
    LONGS_EQUAL(r.lookup_action, r.action);
  }
}

TEST(Refine, DeterministicAcrossCalls) {
  std::mt19937 rng(13);
  for (int i = 0; i < 50; ++i) {
    const CorridorInput in = RandomInput(rng, coarse.params, 12.0);
    const CorridorResult a = refiner->Decide(in, lookup);
    (void)refiner->Decide(RandomInput(rng, coarse.params, 12.0), lookup);  // Disturb state.
    const CorridorResult b = refiner->Decide(in, lookup);
    LONGS_EQUAL(a.action, b.action);
    MEMCMP_EQUAL(a.q_q16.data(), b.q_q16.data(), sizeof(a.q_q16));
  }
}

TEST(Refine, BadSetupAndLookupAreReported) {
  StaticCorridorRefiner<2, 2, 2, 2> small;
  CHECK(small.Decide({}, lookup).status == CorridorStatus::kNotInitialised);
  ModelParams bad = coarse.params;
  bad.heading_count = 60;  // Valid model, but 60 does not divide the 256-entry sin table.
  CHECK(small.Init(bad, config) == CorridorStatus::kBadModel);
  bad = coarse.params;
  bad.discount_ppm = 999000;  // Values up to ~(C_max + reach) * 1000: beyond Q16.
  CHECK(small.Init(bad, DefaultCorridorConfig(bad)) == CorridorStatus::kBadModel);
  bad = coarse.params;
  bad.action_count = 7;  // Needs 3 action steps; the arena was sized for 2.
  CHECK(small.Init(bad, config) == CorridorStatus::kBadModel);
  CorridorConfig bad_config = config;
  bad_config.fine_cell_mm = 100;
  CHECK(small.Init(coarse.params, bad_config) == CorridorStatus::kBadConfig);
  bad_config = config;
  bad_config.max_layer_backups = -1;
  CHECK(small.Init(coarse.params, bad_config) == CorridorStatus::kBadConfig);
  CHECK(small.Init(coarse.params, config) == CorridorStatus::kOk);
  const CorridorResult none = small.Decide({}, CoarseLookup{});
  CHECK(none.status == CorridorStatus::kNoLookup);
  LONGS_EQUAL(0, none.action);
  const CorridorResult clamped = small.Decide({}, CoarseLookup{&BadLookup, nullptr});
  CHECK((clamped.flags & kFlagLookupClamped) != 0);
  LONGS_EQUAL(2, clamped.lookup_action);
}

namespace {

using mdptrack::fixed::Angle;

// A random state inside the coarse grid with any exact heading (the rollouts take theta).
RolloutInput RandomRolloutInput(std::mt19937& rng, const ModelParams& p, double speed_max_m_s) {
  const CorridorInput base = RandomInput(rng, p, speed_max_m_s);
  return RolloutInputFromTargetFrame(
      base.x_q16, base.y_q16, Angle::FromBam32(static_cast<int32_t>(rng())), base.speed_q16, 0, p);
}

// Results compared field by field (no padding bytes compared).
void CheckSameResult(const RolloutResult& a, const RolloutResult& b) {
  LONGS_EQUAL(a.action, b.action);
  LONGS_EQUAL(a.lookup_action, b.lookup_action);
  CHECK(a.status == b.status);
  LONGS_EQUAL(a.flags, b.flags);
  LONGS_EQUAL(a.speed_index, b.speed_index);
  LONGS_EQUAL(a.start_heading, b.start_heading);
  MEMCMP_EQUAL(a.return_sum.data(), b.return_sum.data(), sizeof(a.return_sum));
}

// A lookup that forwards to the coarse one and records its calls.
struct RecordingLookup {
  CoarseLookup inner;
  mutable int32_t calls = 0;
  mutable std::array<int32_t, 4> first_args{};  // speed index, ix, iy, heading of call 1
};
int32_t Recording(const void* context, int32_t speed_index, int32_t ix, int32_t iy,
                  int32_t heading) {
  const auto* r = static_cast<const RecordingLookup*>(context);
  if (r->calls == 0) r->first_args = {speed_index, ix, iy, heading};
  ++r->calls;
  return r->inner.fn(r->inner.context, speed_index, ix, iy, heading);
}

// A lookup returning out-of-range actions, a function of its arguments (CoarseLookupFn's
// contract): kWildValues at (offset + speed + ix + iy + heading) mod 5; with clamp_to > 0 the same
// values clamped to +-clamp_to (what the rollouts must use). Counts its calls.
constexpr std::array<int32_t, 5> kWildValues{7, -9, std::numeric_limits<int32_t>::max(),
                                             std::numeric_limits<int32_t>::min(), 3};
struct WildLookup {
  uint32_t offset = 0;
  int32_t clamp_to = 0;
  mutable uint32_t calls = 0;
};
int32_t WildValue(const WildLookup& w, int32_t speed, int32_t ix, int32_t iy, int32_t heading) {
  const int32_t v = kWildValues[(w.offset + static_cast<uint32_t>(speed + ix + iy + heading)) % 5U];
  return w.clamp_to > 0 ? std::clamp(v, -w.clamp_to, w.clamp_to) : v;
}
int32_t Wild(const void* context, int32_t speed, int32_t ix, int32_t iy, int32_t heading) {
  const auto* w = static_cast<const WildLookup*>(context);
  ++w->calls;
  return WildValue(*w, speed, ix, iy, heading);
}

// Keeps the heading (the extreme-position test flies straight into the position clamp).
int32_t KeepHeading(const void*, int32_t, int32_t, int32_t, int32_t) { return 0; }

}  // namespace

TEST_GROUP(Rollout) {
  const mdptrack::test::RefineTestCoarse& coarse = mdptrack::test::TestCoarse();
  RolloutConfig config = DefaultRolloutConfig(coarse.params);
  RolloutRefiner rollout;
  int32_t amax = mdptrack::model::MaxActionSteps(coarse.params);
  void setup() override { CHECK(rollout.Init(coarse.params, config) == RolloutStatus::kOk); }
  // |x| beyond which (and at which: rounding halves away) a start is outside the grid.
  int32_t EdgeQ16() const {
    return static_cast<int32_t>(int64_t{coarse.params.grid_vertices_x} * coarse.params.cell_mm / 2 *
                                65536 / 1000);
  }
};

TEST(Rollout, DeterministicAcrossCallsAndInstances) {
  std::mt19937 rng(21);
  RolloutRefiner second;
  CHECK(second.Init(coarse.params, config) == RolloutStatus::kOk);
  for (int i = 0; i < 12; ++i) {
    const RolloutInput in = RandomRolloutInput(rng, coarse.params, 14.0);
    const RolloutResult a = rollout.Decide(in, coarse.lookup);
    CHECK(a.status == RolloutStatus::kOk);
    (void)rollout.Decide(RandomRolloutInput(rng, coarse.params, 14.0), coarse.lookup);
    CheckSameResult(a, rollout.Decide(in, coarse.lookup));
    CheckSameResult(a, second.Decide(in, coarse.lookup));
  }
  // A different seed draws other noise: some state must see other returns.
  RolloutConfig reseeded = config;
  reseeded.seed = config.seed + 1;
  CHECK(second.Init(coarse.params, reseeded) == RolloutStatus::kOk);
  const RolloutInput in = RandomRolloutInput(rng, coarse.params, 6.0);
  const RolloutResult a = rollout.Decide(in, coarse.lookup);
  const RolloutResult b = second.Decide(in, coarse.lookup);
  CHECK(a.return_sum[0] != b.return_sum[0] || a.return_sum[1] != b.return_sum[1]);
}

TEST(Rollout, InitRefusesBadModelsAndConfigs) {
  RolloutRefiner r;
  const RolloutResult before = r.Decide({}, coarse.lookup);
  CHECK(before.status == RolloutStatus::kNotInitialised);
  LONGS_EQUAL(0, before.action);
  ModelParams bad = coarse.params;
  bad.discount_ppm = 1000000;  // model::Validate refuses gamma = 1.
  CHECK(r.Init(bad, config) == RolloutStatus::kBadModel);
  bad = coarse.params;
  bad.heading_count = 60;  // Valid model, but 60 does not divide the 256-entry sin table.
  CHECK(r.Init(bad, config) == RolloutStatus::kBadModel);
  bad = coarse.params;
  bad.c_max_mm = 100000000;  // Valid model (100 km), but reward * gamma^t could overflow.
  CHECK(r.Init(bad, config) == RolloutStatus::kBadModel);
  bad = coarse.params;
  bad.uav_speed_mm_s = 100000;  // Valid model, but 1 km per step: beyond the um ranges.
  bad.step_ms = 10000;
  CHECK(r.Init(bad, config) == RolloutStatus::kBadModel);
  const std::array<std::array<int32_t, 3>, 6> bad_configs{{
      {0, 40, 0},  // samples 0
      {kMaxRolloutSamples + 1, 40, 0},
      {16, 0, 0},  // steps 0
      {16, kMaxRolloutSteps + 1, 0},
      {16, 40, -1},               // negative max speed
      {16, 40, (100 << 16) + 1},  // above 100 m/s
  }};
  for (const auto& c : bad_configs) {
    RolloutConfig bc = config;
    bc.samples = c[0];
    bc.steps = c[1];
    bc.max_speed_q16 = c[2];
    CHECK(r.Init(coarse.params, bc) == RolloutStatus::kBadConfig);
  }
  for (const int32_t horizon : std::array<int32_t, 2>{-1, kMaxRolloutSteps + 1}) {
    RolloutConfig bc = config;
    bc.accel_horizon_steps = horizon;
    CHECK(r.Init(coarse.params, bc) == RolloutStatus::kBadConfig);
  }
  for (const int32_t scale : std::array<int32_t, 2>{-1, (1 << 16) + 1}) {
    RolloutConfig bc = config;
    bc.posterior_scale_q16 = scale;
    CHECK(r.Init(coarse.params, bc) == RolloutStatus::kBadConfig);
  }
  for (const int32_t min_sigma : std::array<int32_t, 2>{-1, kMaxStartPositionSigmaQ16 + 1}) {
    RolloutConfig bc = config;
    bc.posterior_min_sigma_q16 = min_sigma;
    CHECK(r.Init(coarse.params, bc) == RolloutStatus::kBadConfig);
  }
  for (const int32_t scale : std::array<int32_t, 2>{0, 1 << 16}) {
    RolloutConfig ok_scale = config;
    ok_scale.posterior_scale_q16 = scale;
    CHECK(r.Init(coarse.params, ok_scale) == RolloutStatus::kOk);
  }
  // The range ends are accepted.
  RolloutConfig edge = config;
  edge.samples = kMaxRolloutSamples;
  edge.steps = 1;
  edge.max_speed_q16 = 0;  // 0: the default clamp.
  edge.accel_horizon_steps = 0;
  CHECK(r.Init(coarse.params, edge) == RolloutStatus::kOk);
  edge.accel_horizon_steps = kMaxRolloutSteps;
  edge.samples = 1;
  edge.steps = kMaxRolloutSteps;
  CHECK(r.Init(coarse.params, edge) == RolloutStatus::kOk);
  CHECK(r.Decide(RolloutInputFromTargetFrame(0, 0, Angle(), 0, 0, coarse.params), coarse.lookup)
            .status == RolloutStatus::kOk);
  // A refused Init leaves the engine uninitialised, even after a good one.
  bad = coarse.params;
  bad.heading_count = 60;
  CHECK(r.Init(bad, config) == RolloutStatus::kBadModel);
  const RolloutResult after = r.Decide({}, coarse.lookup);
  CHECK(after.status == RolloutStatus::kNotInitialised);
  LONGS_EQUAL(0, after.action);
}

TEST(Rollout, NullLookupIsReported) {
  const RolloutResult r = rollout.Decide({}, CoarseLookup{});
  CHECK(r.status == RolloutStatus::kNoLookup);
  LONGS_EQUAL(0, r.action);
}

TEST(Rollout, OutsideGridUsesTheLookupAtTheClampedVertex) {
  const ModelParams& p = coarse.params;
  const int32_t edge_q16 = EdgeQ16();
  const int32_t nx = p.grid_vertices_x;
  const int32_t ny = p.grid_vertices_y;
  // x just outside (and exactly at the rounding edge) on both sides, y on the middle vertex.
  struct Case {
    int32_t x_q16, y_q16, ix, iy;
  };
  const std::array<Case, 6> cases{{{edge_q16, 0, nx - 1, (ny - 1) / 2},
                                   {-edge_q16, 0, 0, (ny - 1) / 2},
                                   {edge_q16 + 1, edge_q16 + 1, nx - 1, ny - 1},
                                   {0, -edge_q16 - 1, (nx - 1) / 2, 0},
                                   {std::numeric_limits<int32_t>::max(), 0, nx - 1, (ny - 1) / 2},
                                   {0, std::numeric_limits<int32_t>::min(), (nx - 1) / 2, 0}}};
  for (const Case& c : cases) {
    RecordingLookup rec{coarse.lookup};
    const CoarseLookup l{&Recording, &rec};
    // Heading 3 of m exactly, 12 m/s (the last coarse table speed on host and firmware).
    const RolloutInput in = RolloutInputFromTargetFrame(
        c.x_q16, c.y_q16, Angle::FromHeadingIndex(3, p.heading_count), 12 << 16, 0, p);
    const RolloutResult r = rollout.Decide(in, l);
    CHECK(r.status == RolloutStatus::kOutsideGrid);
    LONGS_EQUAL(1, rec.calls);  // The start lookup only: no rollouts.
    LONGS_EQUAL(c.ix, rec.first_args[1]);
    LONGS_EQUAL(c.iy, rec.first_args[2]);
    LONGS_EQUAL(3, rec.first_args[3]);
    LONGS_EQUAL(r.speed_index, rec.first_args[0]);
    CHECK(p.target_speed_mm_s[r.speed_index] == 12000);
    LONGS_EQUAL(coarse.lookup.fn(coarse.lookup.context, r.speed_index, c.ix, c.iy, 3),
                r.lookup_action);
    LONGS_EQUAL(r.lookup_action, r.action);
  }
  // Just inside the edge the rollouts run. The grid state is lib/frame's, judged on the
  // position in whole millimetres: 1 mm (66 LSB of Q16) inside the rounding edge.
  const RolloutResult inside = rollout.Decide(
      RolloutInputFromTargetFrame(edge_q16 - 66, -edge_q16 + 66, Angle(), 0, 0, p), coarse.lookup);
  CHECK(inside.status == RolloutStatus::kOk);
}

// A grid wider than the rollouts' +-1500 m position clamp: a start outside the grid must be
// reported as outside from its true position, not rolled out from the clamp.
TEST(Rollout, OutsideGridIsJudgedBeforeThePositionClamp) {
  ModelParams wide = coarse.params;
  wide.cell_mm = 100000;  // 100 m cells on 59 x 59 vertices: half extent 2900 m > 1500 m.
  wide.grid_vertices_x = 59;
  wide.grid_vertices_y = 59;
  RolloutRefiner r;
  CHECK(r.Init(wide, config) == RolloutStatus::kOk);
  // The coarse test policy does not cover this grid: a lookup that flies straight.
  const CoarseLookup straight{
      [](const void*, int32_t, int32_t, int32_t, int32_t) -> int32_t { return 0; }, nullptr};
  const RolloutInput in = RolloutInputFromTargetFrame(
      3000 << 16, 0, Angle::FromHeadingIndex(0, wide.heading_count), 0, 0, wide);
  CHECK(r.Decide(in, straight).status == RolloutStatus::kOutsideGrid);  // 3000 m > 2900 m.
  const RolloutInput inside = RolloutInputFromTargetFrame(
      2000 << 16, 0, Angle::FromHeadingIndex(0, wide.heading_count), 0, 0, wide);
  CHECK(r.Decide(inside, straight).status == RolloutStatus::kOk);
}

TEST(Rollout, SpeedBeyondTheClampIsClampedAndFlagged) {
  std::mt19937 rng(5);
  const int32_t max_q16 = config.max_speed_q16;
  LONGS_EQUAL(2 * coarse.params.uav_speed_mm_s * 65536 / 1000, max_q16);  // Default 2 u.
  for (int i = 0; i < 4; ++i) {
    RolloutInput in = RandomRolloutInput(rng, coarse.params, 1.0);
    // Above the clamp: exactly the result at the clamp speed, flagged.
    in = RolloutInputFromTargetFrame(in.x_q16, in.y_q16, in.theta, max_q16, 0, coarse.params);
    const RolloutResult at_max = rollout.Decide(in, coarse.lookup);
    CHECK(at_max.status == RolloutStatus::kOk);
    LONGS_EQUAL(0, at_max.flags);
    for (const int32_t v :
         std::array<int32_t, 2>{max_q16 + 1, std::numeric_limits<int32_t>::max()}) {
      // The grid state (and its table speed) of the same state at this speed.
      in = RolloutInputFromTargetFrame(in.x_q16, in.y_q16, in.theta, v, 0, coarse.params);
      RolloutResult r = rollout.Decide(in, coarse.lookup);
      CHECK((r.flags & kFlagSpeedClamped) != 0);
      CHECK(r.action >= -amax && r.action <= amax);
      LONGS_EQUAL(coarse.params.target_speed_count - 1, r.speed_index);
      r.flags = 0;
      CheckSameResult(at_max, r);
    }
    // Negative speeds: the result at speed 0, flagged.
    in = RolloutInputFromTargetFrame(in.x_q16, in.y_q16, in.theta, 0, 0, coarse.params);
    const RolloutResult at_zero = rollout.Decide(in, coarse.lookup);
    for (const int32_t v : std::array<int32_t, 2>{-1, std::numeric_limits<int32_t>::min()}) {
      // The grid state (and its table speed) of the same state at this speed.
      in = RolloutInputFromTargetFrame(in.x_q16, in.y_q16, in.theta, v, 0, coarse.params);
      RolloutResult r = rollout.Decide(in, coarse.lookup);
      CHECK((r.flags & kFlagSpeedClamped) != 0);
      LONGS_EQUAL(0, r.speed_index);
      r.flags = 0;
      CheckSameResult(at_zero, r);
    }
  }
}

// The acceleration input: clamped to +-kMaxRolloutAccelQ16 (flagged), inert with a zero
// horizon, and it changes the returns (the target's speed really ramps in the rollouts).
TEST(Rollout, AccelerationIsClampedFlaggedAndChangesTheReturns) {
  std::mt19937 rng(8);
  RolloutConfig flat = config;
  flat.accel_horizon_steps = 0;
  RolloutRefiner flat_rollout;
  CHECK(flat_rollout.Init(coarse.params, flat) == RolloutStatus::kOk);
  int returns_changed = 0;
  for (int i = 0; i < 8; ++i) {
    RolloutInput in = RandomRolloutInput(rng, coarse.params, 8.0);
    const RolloutResult constant = rollout.Decide(in, coarse.lookup);
    for (const int32_t a : std::array<int32_t, 2>{1 << 15, -(1 << 15)}) {  // +-0.5 m/s^2
      in.accel_q16 = a;
      const RolloutResult ramp = rollout.Decide(in, coarse.lookup);
      CHECK(ramp.status == RolloutStatus::kOk);
      LONGS_EQUAL(0, ramp.flags);
      LONGS_EQUAL(constant.speed_index, ramp.speed_index);  // the start speed's index
      if (ramp.return_sum != constant.return_sum) ++returns_changed;
      // Zero horizon: exactly the constant-speed rollouts, whatever the acceleration.
      CheckSameResult(constant, flat_rollout.Decide(in, coarse.lookup));
    }
    // Beyond the clamp: exactly the result at the clamp, flagged.
    in.accel_q16 = kMaxRolloutAccelQ16;
    const RolloutResult at_max = rollout.Decide(in, coarse.lookup);
    LONGS_EQUAL(0, at_max.flags);
    in.accel_q16 = -kMaxRolloutAccelQ16;
    const RolloutResult at_min = rollout.Decide(in, coarse.lookup);
    for (const int32_t a :
         std::array<int32_t, 2>{kMaxRolloutAccelQ16 + 1, std::numeric_limits<int32_t>::max()}) {
      in.accel_q16 = a;
      RolloutResult r = rollout.Decide(in, coarse.lookup);
      CHECK((r.flags & kFlagSpeedClamped) != 0);
      r.flags = 0;
      CheckSameResult(at_max, r);
      in.accel_q16 = -a;
      r = rollout.Decide(in, coarse.lookup);
      CHECK((r.flags & kFlagSpeedClamped) != 0);
      r.flags = 0;
      CheckSameResult(at_min, r);
    }
    in.accel_q16 = std::numeric_limits<int32_t>::min();
    RolloutResult r = rollout.Decide(in, coarse.lookup);
    CHECK((r.flags & kFlagSpeedClamped) != 0);
    r.flags = 0;
    CheckSameResult(at_min, r);
  }
  // The rollouts must notice a ramping target on most states (16 decisions).
  CHECK(returns_changed >= 12);
}

TEST(Rollout, OutOfRangeLookupActionsAreClampedAndFlagged) {
  std::mt19937 rng(8);
  for (uint32_t i = 0; i < 5; ++i) {
    const RolloutInput in = RandomRolloutInput(rng, coarse.params, 12.0);
    WildLookup wild{i, 0};
    const RolloutResult r = rollout.Decide(in, CoarseLookup{&Wild, &wild});
    CHECK(r.status == RolloutStatus::kOk);
    CHECK((r.flags & kFlagLookupClamped) != 0);
    // The start lookup is the value at the start's grid state, clamped.
    LONGS_EQUAL(std::clamp(WildValue(wild, r.speed_index, in.grid.ix, in.grid.iy, r.start_heading),
                           -amax, amax),
                r.lookup_action);
    CHECK(r.action >= -amax && r.action <= amax);
    // At most 1 + (2 amax + 1) * samples * steps lookups, and fewer: the rollouts revisit argument
    // sets, which the memo answers.
    CHECK(wild.calls >= 2U);
    CHECK(static_cast<int32_t>(wild.calls) < 1 + (2 * amax + 1) * config.samples * config.steps);
    // The rollouts used the clamped actions: the same result as a lookup that clamps itself.
    WildLookup tame{i, amax};
    const RolloutResult expect = rollout.Decide(in, CoarseLookup{&Wild, &tame});
    LONGS_EQUAL(0, expect.flags);
    RolloutResult unflagged = r;
    unflagged.flags = 0;
    CheckSameResult(expect, unflagged);
  }
  // An in-range lookup does not flag.
  const RolloutResult plain = rollout.Decide({}, coarse.lookup);
  LONGS_EQUAL(0, plain.flags & kFlagLookupClamped);
}

// Positions run into the +-kMaxRolloutPositionUm clamp on a model whose grid reaches it: 100 m
// cells, 29 vertices (inside while |x| < 1450 m). Starting just inside the grid edge and flying
// away at u + v = 36 m/step, 40 steps would reach ~2.9 km unclamped; the clamp keeps every distance
// within 1500 sqrt2 m, which bounds every step's reward from below.
TEST(Rollout, ExtremePositionsStayClampedAndDefined) {
  ModelParams big = coarse.params;
  big.cell_mm = 100000;
  big.grid_vertices_x = 29;
  big.grid_vertices_y = 29;
  RolloutRefiner r;
  CHECK(r.Init(big, config) == RolloutStatus::kOk);
  const int32_t near_q16 = 1449 << 16;
  const int32_t max_q16 = config.max_speed_q16;
  struct Case {
    int32_t x_q16, y_q16;
    Angle theta;
  };
  const std::array<Case, 4> cases{{{-near_q16, 0, Angle::HalfTurn()},
                                   {near_q16, near_q16, Angle()},
                                   {0, near_q16, Angle::QuarterTurn()},
                                   {-near_q16, -near_q16, -Angle::QuarterTurn()}}};
  double gamma_sum = 0.0;  // sum of gamma^t over the steps (double: test-side only)
  double g = 1.0;
  for (int32_t t = 0; t < config.steps; ++t, g *= big.discount_ppm / 1e6) gamma_sum += g;
  const double c_max_m = big.c_max_mm / 1000.0;
  const double far_m = 1500.0 * std::sqrt(2.0);
  for (const Case& c : cases) {
    const RolloutResult res =
        r.Decide(RolloutInputFromTargetFrame(c.x_q16, c.y_q16, c.theta, max_q16, 0, big),
                 CoarseLookup{&KeepHeading, nullptr});
    CHECK(res.status == RolloutStatus::kOk);
    CHECK(res.action >= -amax && res.action <= amax);
    for (int32_t a = -amax; a <= amax; ++a) {
      const double ret_m = static_cast<double>(res.return_sum[static_cast<size_t>(a + amax)]) /
                           static_cast<double>(kRolloutReturnUnitsPerMetre);
      // Rewards lie in [C_max - 1500 sqrt2 m, C_max]; 1% slack covers the Q30 discounts and
      // the 8 um distance floor (both far below 1% of these returns).
      CHECK(ret_m <= config.samples * gamma_sum * c_max_m * 1.01);
      CHECK(ret_m >= config.samples * gamma_sum * (c_max_m - far_m) * 1.01);
    }
  }
  // Q16 extremes on the coarse model: clamped to the position limit, outside its grid.
  for (const int32_t x : std::array<int32_t, 2>{std::numeric_limits<int32_t>::max(),
                                                std::numeric_limits<int32_t>::min()}) {
    for (const int32_t v : std::array<int32_t, 2>{0, std::numeric_limits<int32_t>::max()}) {
      const RolloutResult res = rollout.Decide({x, x, Angle::HalfTurn(), v}, coarse.lookup);
      CHECK(res.status == RolloutStatus::kOutsideGrid);
      CHECK(res.action >= -amax && res.action <= amax);
    }
  }
}

// The committed benchmark cases (firmware/apps/bench/generated) were made by this lib/refine: if
// this fails, regenerate them with the command in their first line.
TEST(Refine, CommittedBenchmarkCasesMatchThisLibrary) {
  const ModelParams params = mdptrack::model::Table1Params();
  mdptrack::table::TableView view;
  CHECK(mdptrack::table::Load(mdptrack::tables::Table1Blob(), mdptrack::model::ModelHash(params),
                              &view) == mdptrack::table::TableStatus::kOk);
  static StaticCorridorRefiner<> table_refiner;
  CHECK(table_refiner.Init(params, UngatedConfig(params)) == CorridorStatus::kOk);
  const CoarseLookup table_lookup{&mdptrack::table::ActionOf, &view};
  int checked = 0;
  for (const refine_bench::Case& c : refine_bench::kCases) {
    if (checked >= 300) break;  // A prefix keeps the sanitizer run short.
    const CorridorResult r =
        table_refiner.Decide({c.x_q16, c.y_q16, c.heading_index, c.speed_q16}, table_lookup);
    LONGS_EQUAL(c.fixed_action, r.action);
    CHECK(mdptrack::refine::ResultChecksum(r) == c.fixed_checksum);
    ++checked;
  }
  CHECK(checked == 300);
}

// The rollouts' lookup memo answers every query with the lookup's own (clamped) value, on models
// from Table I's size to the largest it serves (where the tag's every bit matters) and on models
// it does not serve (every query then goes to the lookup), with a pool of argument sets larger
// than the memo (so entries are displaced and slots shared).
namespace {
struct CountedHash {
  mutable uint32_t calls = 0;
  int32_t spread = 0;  // values in [-spread, spread]
};
int32_t HashValue(int32_t spread, int32_t speed, int32_t ix, int32_t iy, int32_t heading) {
  uint32_t h = static_cast<uint32_t>(speed) * 0x85EBCA6BU ^
               static_cast<uint32_t>(ix) * 0xC2B2AE35U ^ static_cast<uint32_t>(iy) * 0x27D4EB2FU ^
               static_cast<uint32_t>(heading) * 0x165667B1U;
  h ^= h >> 15;
  return static_cast<int32_t>(h % static_cast<uint32_t>(2 * spread + 1)) - spread;
}
int32_t Hashed(const void* context, int32_t speed, int32_t ix, int32_t iy, int32_t heading) {
  const auto* c = static_cast<const CountedHash*>(context);
  ++c->calls;
  return HashValue(c->spread, speed, ix, iy, heading);
}
struct MemoModel {
  int32_t grid_x, grid_y, headings, speeds, amax;
  bool served;
};
}  // namespace

TEST_GROUP(LookupMemo){};

TEST(LookupMemo, EveryAnswerIsTheLookupsOwn) {
  constexpr std::array<MemoModel, 6> kModels{{
      {59, 59, 64, 13, 2, true},        // Table I
      {127, 127, 256, 1, 3, true},      // 4.13 M argument sets, 7 actions: the largest kind served
      {3, 3, 4, 1, 0, true},            // the smallest
      {59, 59, 64, 13, 4, false},       // 9 actions
      {1023, 1023, 256, 32, 2, false},  // the largest model
      {129, 127, 256, 1, 2, false},     // just above the state limit
  }};
  std::mt19937 rng(5);
  for (const MemoModel& mm : kModels) {
    constexpr int32_t kPool = 1024;
    static std::array<std::array<int32_t, 4>, kPool> pool;  // 16 KiB: static on firmware
    const auto draw = [&](int32_t n) {
      return static_cast<int32_t>(rng() % static_cast<uint32_t>(n));
    };
    for (auto& q : pool) q = {draw(mm.speeds), draw(mm.grid_x), draw(mm.grid_y), draw(mm.headings)};
    // The extreme corners.
    pool[0] = {mm.speeds - 1, mm.grid_x - 1, mm.grid_y - 1, mm.headings - 1};
    pool[1] = {0, 0, 0, 0};
    // Pairs that share a slot, their numbers' tags one bit apart (each pair queried in turn in
    // the working set below): a tag compare that dropped a bit would answer one with the other's.
    // Argument sets: below 2^32 on the served models (the pairs are built on those only).
    const uint64_t sets = uint64_t{static_cast<uint32_t>(mm.grid_x)} *
                          static_cast<uint32_t>(mm.grid_y) * static_cast<uint32_t>(mm.headings) *
                          static_cast<uint32_t>(mm.speeds);
    const auto args_of = [&](uint32_t state) {
      std::array<int32_t, 4> q{};
      q[3] = static_cast<int32_t>(state % static_cast<uint32_t>(mm.headings));
      state /= static_cast<uint32_t>(mm.headings);
      q[1] = static_cast<int32_t>(state % static_cast<uint32_t>(mm.grid_x));
      state /= static_cast<uint32_t>(mm.grid_x);
      q[2] = static_cast<int32_t>(state % static_cast<uint32_t>(mm.grid_y));
      q[0] = static_cast<int32_t>(state / static_cast<uint32_t>(mm.grid_y));
      return q;
    };
    size_t next = 2;
    for (uint32_t bit = 0; mm.served && bit < 13 && next + 1 < 128; ++bit) {
      for (int32_t tries = 0; tries < 4 && next + 1 < 128; ++tries) {
        const auto first = static_cast<uint32_t>(rng() % sets);
        const uint32_t tag = (first >> kLookupMemoSlotBits) ^ (1U << bit);
        // The number with that tag in first's slot.
        const uint32_t low =
            (LookupMemo::Slot(tag << kLookupMemoSlotBits) ^ LookupMemo::Slot(first)) &
            (kLookupMemoSlots - 1U);
        const uint32_t second = tag << kLookupMemoSlotBits | low;
        if (second >= sets) continue;
        CHECK(LookupMemo::Slot(second) == LookupMemo::Slot(first));
        pool[next++] = args_of(first);
        pool[next++] = args_of(second);
      }
    }
    for (const int32_t spread : {mm.amax, mm.amax + 3}) {
      CountedHash lookup{0, spread};
      LookupMemo memo(mm.grid_x, mm.grid_y, mm.headings, mm.speeds, mm.amax);
      CHECK(memo.enabled() == mm.served);
      uint8_t flags = 0;
      constexpr int32_t kQueries = 20000;
      for (int32_t i = 0; i < kQueries; ++i) {
        // Mostly a small working set (hits), sometimes anywhere in the pool (misses, displacing).
        // Two of five queries walk the same-slot pairs.
        const auto i_z = static_cast<size_t>(i);
        const size_t at = i % 5 == 0              ? rng() % kPool
                          : i % 5 < 3 && next > 2 ? 2 + i_z % (next - 2)
                                                  : rng() % 128U;
        const auto& q = pool[at];
        const int32_t got =
            memo.Action(CoarseLookup{&Hashed, &lookup}, q[0], q[1], q[2], q[3], mm.amax, &flags);
        LONGS_EQUAL(std::clamp(HashValue(spread, q[0], q[1], q[2], q[3]), -mm.amax, mm.amax), got);
      }
      if (mm.served) {
        // Misses happened (on the smallest model, once per argument set), and hits.
        CHECK(lookup.calls >= std::min<uint64_t>(sets / 2U, 128U));
        CHECK(lookup.calls < static_cast<uint32_t>(kQueries) * 4U / 5U);
      } else {
        LONGS_EQUAL(kQueries, lookup.calls);
      }
      // Out-of-range answers (spread > amax) are flagged, in-range ones are not.
      LONGS_EQUAL(spread > mm.amax ? kFlagLookupClamped : 0, flags);
    }
  }
  // A negative amax is no model's: the memo keeps nothing (its entries could not hold it).
  CHECK_FALSE(LookupMemo(59, 59, 64, 13, -1).enabled());
}
