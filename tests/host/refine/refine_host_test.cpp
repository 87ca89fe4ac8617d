// Host-only tests of lib/refine's corridor (fixed point) against host_tools/reference (double
// reference), and the solved coarse model that TestCoarse() provides to the portable tests
// (refine_test.cpp) on the host.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <random>
#include <string>

#include "mdptrack/model/model_params.hpp"
#include "mdptrack/refine/corridor.hpp"
#include "reference/corridor_reference.hpp"
#include "refine_test_coarse.hpp"
#include "solve/solver.hpp"

// CppUTest last: its leak-detection macros must not see the standard headers.
#include <CppUTest/TestHarness.h>
// clang-format off
#include <CppUTest/MemoryLeakWarningPlugin.h>
// clang-format on

namespace {

using mdptrack::model::ModelParams;
using namespace mdptrack::refine;
namespace ref = mdptrack::reference;

// Fixed-point error bound on any fine-grid Q-value (lib/refine/README.md, "Formats and error
// bound"):
// <= 32 LSB of Q16 = 4.9e-4 m; we state 5e-4 m.
constexpr double kQErrorBoundM = 5e-4;

// A small coarse model solved once by the real solver: Table I physics on a 31 x 31 grid of
// 12 m cells (360 m), speeds 0, 3, 6, 9, 12 m/s. Solving takes well under a second.
struct Coarse {
  ModelParams params{};
  mdptrack::solve::PolicySet set;
};

// Solves `params` (call it inside a leak-accounting pause: the solver allocates).
Coarse SolveCoarse(const ModelParams& params) {
  Coarse c;
  c.params = params;
  mdptrack::solve::SolveOptions options;
  options.threads = 2;
  std::string error;
  auto set = mdptrack::solve::SolveAll(c.params, options, &error);
  if (!set) FAIL(("solver failed: " + error).c_str());
  c.set = std::move(*set);
  return c;
}

const Coarse& SolvedCoarse() {
  // Solved once for all tests; kept out of CppUTest's per-test leak accounting.
  MemoryLeakWarningPlugin::saveAndDisableNewDeleteOverloads();
  static const Coarse coarse = [] {
    ModelParams p = mdptrack::model::Table1Params();
    p.grid_vertices_x = 31;
    p.grid_vertices_y = 31;
    p.target_speed_count = 5;
    for (int32_t& v : p.target_speed_mm_s) v = 0;
    for (int32_t i = 0; i < 5; ++i) p.target_speed_mm_s[i] = 3000 * i;
    return SolveCoarse(p);
  }();
  MemoryLeakWarningPlugin::restoreNewDeleteOverloads();
  return coarse;
}

int32_t PolicyLookup(const void* context, int32_t speed_index, int32_t ix, int32_t iy,
                     int32_t heading) {
  const auto* set = static_cast<const mdptrack::solve::PolicySet*>(context);
  return set->speeds[static_cast<size_t>(speed_index)]
      .action[mdptrack::model::StateIndex(set->params, ix, iy, heading)];
}

}  // namespace

const mdptrack::test::RefineTestCoarse& mdptrack::test::TestCoarse() {
  static const RefineTestCoarse coarse{SolvedCoarse().params,
                                       CoarseLookup{&PolicyLookup, &SolvedCoarse().set}};
  return coarse;
}

namespace {
using mdptrack::test::RandomInput;
using mdptrack::test::UngatedConfig;
}  // namespace

TEST_GROUP(RefineHost) {
  const Coarse& coarse = SolvedCoarse();
  CorridorConfig config = UngatedConfig(coarse.params);
  CoarseLookup lookup{&PolicyLookup, &coarse.set};
  StaticCorridorRefiner<>* refiner = nullptr;
  void setup() override {
    static StaticCorridorRefiner<> storage;  // ~20 KB: keep it off the stack.
    refiner = &storage;
    CHECK(refiner->Init(coarse.params, config) == CorridorStatus::kOk);
  }
  ref::CorridorReferenceResult Reference(const CorridorInput& in) {
    return ref::CorridorReference(coarse.params, config, kDefaultCorridorShape, ref::FromFixed(in),
                                  ref::LookupFromPolicySet(coarse.set));
  }
};

TEST(RefineHost, StencilWeightsMatchEquationOne) {
  std::mt19937 rng(3);
  std::uniform_int_distribution<int64_t> frac(0, (int64_t{1} << 30) - 1);
  const int64_t eps_q30 = 35791;  // 1e-4 m in 3 m cells.
  double worst = 0.0;
  for (int i = 0; i < 20000; ++i) {
    const int64_t fx = i == 0 ? 0 : frac(rng);
    const int64_t fy = i == 1 ? 0 : frac(rng);
    const auto w = StencilWeightsQ30(fx, fy, eps_q30);
    LONGS_EQUAL(1 << 30, w[0] + w[1] + w[2] + w[3]);
    const auto wd = ref::StencilWeights(static_cast<double>(fx) / 1073741824.0,
                                        static_cast<double>(fy) / 1073741824.0,
                                        static_cast<double>(eps_q30) / 1073741824.0);
    for (size_t c = 0; c < 4; ++c) {
      CHECK(w[c] >= 0);
      worst = std::max(worst, std::fabs(w[c] / 1073741824.0 - wd[c]));
    }
  }
  // Documented: each weight within 2^-27 (Q30 distances from a floor sqrt, a scaled
  // normaliser, and the remainder given to the largest weight).
  std::printf("\nstencil weight error max: %g\n", worst);
  CHECK(worst <= std::ldexp(1.0, -27));
  // On a vertex nearly all mass goes to it (eq. 1 with epsilon).
  const auto on_vertex = StencilWeightsQ30(0, 0, eps_q30);
  CHECK(on_vertex[0] > (1 << 30) - (1 << 17));
}

TEST(RefineHost, FixedAgreesWithDoubleOnRandomStates) {
  std::mt19937 rng(11);
  constexpr int kStates = 600;
  int agree = 0;
  int refined_differs = 0;
  double worst_q_err = 0.0;
  for (int i = 0; i < kStates; ++i) {
    const CorridorInput in = RandomInput(rng, coarse.params, 12.5);
    const CorridorResult fx = refiner->Decide(in, lookup);
    const ref::CorridorReferenceResult db = Reference(in);
    CHECK(fx.status == CorridorStatus::kOk);
    CHECK(db.status == CorridorStatus::kOk);
    LONGS_EQUAL(db.lookup_action, fx.lookup_action);
    const CorridorView cv = refiner->corridor();
    for (size_t t = 0; t < cv.center_x.size(); ++t) {
      LONGS_EQUAL(db.center_x[t], cv.center_x[t]);
      LONGS_EQUAL(db.center_y[t], cv.center_y[t]);
    }
    for (size_t a = 0; a < db.q_m.size(); ++a) {
      const double e = std::fabs(fx.q_q16[a] / 65536.0 - db.q_m[a]);
      worst_q_err = std::max(worst_q_err, e);
    }
    if (fx.action == db.action) {
      ++agree;
    } else {
      // A disagreement must be a near-tie in the double Q-values.
      const double gap =
          db.q_m[static_cast<size_t>(db.action + 2)] - db.q_m[static_cast<size_t>(fx.action + 2)];
      CHECK(gap >= 0.0);
      CHECK(gap <= 2.0 * kQErrorBoundM);
    }
    if (db.action != db.lookup_action) ++refined_differs;
  }
  std::printf("\nq error max %g m, agree %d / %d, refined != lookup %d\n", worst_q_err, agree,
              kStates, refined_differs);
  CHECK(worst_q_err <= kQErrorBoundM);
  CHECK(agree * 100 >= 99 * kStates);
  // The refinement must actually do something on a real policy (a few % of states at least).
  CHECK(refined_differs * 100 >= kStates);
}

// The reference's terminal-value hook (a study tool: host_tools/study/refine_study) must
// actually value the corridor's exits: a hook that pays 1e4 m per heading index of left turn
// (from the start heading) pulls the refined first action to the hardest left turn, and the
// mirrored hook to the hardest right turn. Not on every state: where the lookup path itself
// swings the other way, the goal layer's far band end can be worth more than an early exit.
// Without the hook the choices follow the lookup (no such pull).
TEST(RefineHost, TerminalHookValuesTheExits) {
  std::mt19937 rng(23);
  constexpr int kStates = 60;
  const int32_t m = coarse.params.heading_count;
  std::array<int32_t, 2> hard_turns{};  // [0]: +2 under the left hook, [1]: -2 under the right
  int32_t without_hook = 0;             // hard turns of the matching sign without the hook
  for (int i = 0; i < kStates; ++i) {
    const CorridorInput in = RandomInput(rng, coarse.params, 5.0);
    const ref::CorridorReferenceInput input = ref::FromFixed(in);
    const int32_t plain = Reference(in).action;
    for (size_t side = 0; side < 2; ++side) {
      const double sign = side == 0 ? 1.0 : -1.0;
      // Heading offset from the start, wrapped to [-m/2, m/2): the corridor stays within
      // 2H + b + 1 = 21 < 32 indices of it.
      const ref::TerminalValueFn hook = [&](double, double, int32_t heading, double) {
        const int32_t offset = ((heading - in.heading_index) % m + m + m / 2) % m - m / 2;
        return sign * 1e4 * offset;
      };
      const ref::CorridorReferenceResult with_hook =
          ref::CorridorReference(coarse.params, config, kDefaultCorridorShape, input,
                                 ref::LookupFromPolicySet(coarse.set), &hook);
      CHECK(with_hook.status == CorridorStatus::kOk);
      const int32_t hard = side == 0 ? 2 : -2;
      if (with_hook.action == hard) ++hard_turns[side];
      if (plain == hard) ++without_hook;
    }
  }
  std::printf("\nhook: hard left %d, hard right %d of %d; without hook %d of %d\n", hard_turns[0],
              hard_turns[1], kStates, without_hook, 2 * kStates);
  // The pull: at least 80% of the states on each side, far above the plain refinement.
  CHECK(hard_turns[0] * 10 >= 8 * kStates);
  CHECK(hard_turns[1] * 10 >= 8 * kStates);
  CHECK(without_hook * 10 < 6 * kStates * 2);
}

TEST(RefineHost, NeverWorseThanLookupByFineGridValue) {
  std::mt19937 rng(5);
  for (int i = 0; i < 300; ++i) {
    const CorridorInput in = RandomInput(rng, coarse.params, 14.0);
    const CorridorResult fx = refiner->Decide(in, lookup);
    const ref::CorridorReferenceResult db = Reference(in);
    CHECK(db.status == CorridorStatus::kOk);
    const auto li = static_cast<size_t>(db.lookup_action + 2);
    CHECK(db.q_m[static_cast<size_t>(db.action + 2)] >= db.q_m[li]);
    CHECK(fx.q_q16[static_cast<size_t>(fx.action + 2)] >= fx.q_q16[li]);
    // The fixed-point choice, valued in double, loses at most the two-sided error bound.
    CHECK(db.q_m[static_cast<size_t>(fx.action + 2)] >= db.q_m[li] - 2.0 * kQErrorBoundM);
  }
}

TEST(RefineHost, SpeedGateReturnsTheLookupActionAboveHalfTheUavSpeed) {
  CorridorConfig gated = DefaultCorridorConfig(coarse.params);
  // u / 2 in m/s Q16, rounded half up like DefaultCorridorConfig.
  const int32_t half_u_q16 =
      static_cast<int32_t>((int64_t{coarse.params.uav_speed_mm_s} * 32768 + 500) / 1000);
  CHECK_EQUAL(half_u_q16, gated.refine_max_speed_q16);
  static StaticCorridorRefiner<> gated_refiner;
  CHECK(gated_refiner.Init(coarse.params, gated) == CorridorStatus::kOk);
  std::mt19937 rng(7);
  int gated_count = 0;
  int refined_count = 0;
  for (int i = 0; i < 200; ++i) {
    const CorridorInput in = RandomInput(rng, coarse.params, 14.0);
    const CorridorResult g = gated_refiner.Decide(in, lookup);
    const CorridorResult full = refiner->Decide(in, lookup);
    const ref::CorridorReferenceResult r =
        ref::CorridorReference(coarse.params, gated, kDefaultCorridorShape, ref::FromFixed(in),
                               ref::LookupFromPolicySet(coarse.set));
    CHECK(g.status == r.status);
    CHECK_EQUAL(r.action, g.action);
    if (in.speed_q16 > half_u_q16) {
      CHECK(g.status == CorridorStatus::kSpeedGated);
      CHECK_EQUAL(g.lookup_action, g.action);
      CHECK_EQUAL(full.lookup_action, g.lookup_action);
      ++gated_count;
    } else {
      CHECK(g.status == CorridorStatus::kOk);
      CHECK_EQUAL(full.action, g.action);  // Below the gate: the same refinement.
      ++refined_count;
    }
  }
  CHECK(gated_count > 20);
  CHECK(refined_count > 20);
  CorridorConfig bad = gated;
  bad.refine_max_speed_q16 = -1;
  CHECK(gated_refiner.Init(coarse.params, bad) == CorridorStatus::kBadConfig);
  bad.refine_max_speed_q16 = (100 << 16) + 1;
  CHECK(gated_refiner.Init(coarse.params, bad) == CorridorStatus::kBadConfig);
}

TEST(RefineHost, ReferenceRefusesTheBadSetupsLibRefineRefuses) {
  // The setups BadSetupAndLookupAreReported (refine_test.cpp) has lib/refine refuse.
  ModelParams bad = coarse.params;
  bad.action_count = 7;
  CorridorConfig bad_config = config;
  bad_config.max_layer_backups = -1;
  CHECK(ref::CorridorReference(bad, config, kDefaultCorridorShape, {},
                               ref::LookupFromPolicySet(coarse.set))
            .status == CorridorStatus::kBadModel);
  CHECK(ref::CorridorReference(coarse.params, bad_config, kDefaultCorridorShape, {},
                               ref::LookupFromPolicySet(coarse.set))
            .status == CorridorStatus::kBadConfig);
}

// The backup's general path (any action count other than Table I's 5, which is unrolled):
// a 3-action airframe, solved on the same small grid, agrees with the double reference within
// the same Q-value bound, and its Q-values fill exactly the first 3 slots.
TEST(RefineHost, ThreeActionAirframeAgreesWithDouble) {
  MemoryLeakWarningPlugin::saveAndDisableNewDeleteOverloads();
  static const Coarse three = [] {
    ModelParams p = SolvedCoarse().params;
    p.action_count = 3;
    return SolveCoarse(p);
  }();
  MemoryLeakWarningPlugin::restoreNewDeleteOverloads();
  static StaticCorridorRefiner<> three_refiner;  // ~20 KB: keep it off the stack.
  const CorridorConfig three_config = UngatedConfig(three.params);
  CHECK(three_refiner.Init(three.params, three_config) == CorridorStatus::kOk);
  const CoarseLookup three_lookup{&PolicyLookup, &three.set};
  std::mt19937 rng(17);
  constexpr int kStates = 100;
  int agree = 0;
  for (int i = 0; i < kStates; ++i) {
    const CorridorInput in = RandomInput(rng, three.params, 12.5);
    const CorridorResult fx = three_refiner.Decide(in, three_lookup);
    const ref::CorridorReferenceResult db =
        ref::CorridorReference(three.params, three_config, kDefaultCorridorShape,
                               ref::FromFixed(in), ref::LookupFromPolicySet(three.set));
    CHECK(fx.status == CorridorStatus::kOk);
    CHECK(db.status == CorridorStatus::kOk);
    LONGS_EQUAL(db.lookup_action, fx.lookup_action);
    CHECK(fx.action >= -1 && fx.action <= 1);
    LONGS_EQUAL(3, static_cast<long>(db.q_m.size()));
    for (size_t a = 0; a < db.q_m.size(); ++a) {
      CHECK(std::fabs(fx.q_q16[a] / 65536.0 - db.q_m[a]) <= kQErrorBoundM);
    }
    for (size_t a = db.q_m.size(); a < fx.q_q16.size(); ++a) LONGS_EQUAL(0, fx.q_q16[a]);
    if (fx.action == db.action) {
      ++agree;
    } else {
      // A disagreement must be a near-tie in the double Q-values.
      const double gap =
          db.q_m[static_cast<size_t>(db.action + 1)] - db.q_m[static_cast<size_t>(fx.action + 1)];
      CHECK(gap >= 0.0 && gap <= 2.0 * kQErrorBoundM);
    }
  }
  CHECK(agree * 100 >= 95 * kStates);
}
