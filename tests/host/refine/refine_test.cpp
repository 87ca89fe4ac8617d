// Host tests of lib/refine (fixed point) against host_tools/refine (double reference).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <random>
#include <string>

#include "mdptrack/model/model_params.hpp"
#include "mdptrack/refine/refine_math.hpp"
#include "mdptrack/refine/refiner.hpp"
#include "refine/refine_reference.hpp"
#include "solve/solver.hpp"

// CppUTest last: its leak-detection macros must not see the standard headers.
#include <CppUTest/TestHarness.h>
// clang-format off
#include <CppUTest/MemoryLeakWarningPlugin.h>
// clang-format on

namespace {

using mdptrack::model::ModelParams;
using namespace mdptrack::refine;
namespace ref = mdptrack::refine::reference;

// Fixed-point error bound on any fine-grid Q-value (lib/refine/README.md, "Error bound"):
// <= 32 LSB of Q16 = 4.9e-4 m; we state 5e-4 m.
constexpr double kQErrorBoundM = 5e-4;

// A small coarse model solved once by the real solver: Table I physics on a 31 x 31 grid of
// 12 m cells (360 m), speeds 0, 3, 6, 9, 12 m/s. Solving takes well under a second.
struct Coarse {
  ModelParams params{};
  mdptrack::solve::PolicySet set;
};

const Coarse& SolvedCoarse() {
  // Solved once for all tests; kept out of CppUTest's per-test leak accounting.
  MemoryLeakWarningPlugin::saveAndDisableNewDeleteOverloads();
  static const Coarse coarse = [] {
    Coarse c;
    c.params = mdptrack::model::Table1Params();
    c.params.grid_vertices_x = 31;
    c.params.grid_vertices_y = 31;
    c.params.target_speed_count = 5;
    for (int32_t& v : c.params.target_speed_mm_s) v = 0;
    for (int32_t i = 0; i < 5; ++i) c.params.target_speed_mm_s[i] = 3000 * i;
    mdptrack::solve::SolveOptions options;
    options.threads = 2;
    std::string error;
    auto set = mdptrack::solve::SolveAll(c.params, options, &error);
    if (!set) FAIL(("solver failed: " + error).c_str());
    c.set = std::move(*set);
    return c;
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

int32_t BadLookup(const void*, int32_t, int32_t, int32_t, int32_t) { return 7; }

// The defaults without the speed gate: these tests exercise the refinement at every speed.
RefineConfig UngatedConfig(const ModelParams& p) {
  RefineConfig c = DefaultConfig(p);
  c.refine_max_speed_q16 = 0;
  return c;
}

RefineInput RandomInput(std::mt19937& rng, const ModelParams& p, double speed_max_m_s) {
  const double half_m = (p.grid_vertices_x - 1) / 2 * p.cell_mm / 1000.0;
  std::uniform_real_distribution<double> pos(-half_m, half_m);
  std::uniform_real_distribution<double> speed(0.0, speed_max_m_s);
  std::uniform_int_distribution<int32_t> heading(0, p.heading_count - 1);
  RefineInput in;
  in.x_q16 = static_cast<int32_t>(std::lround(pos(rng) * 65536.0));
  in.y_q16 = static_cast<int32_t>(std::lround(pos(rng) * 65536.0));
  in.heading_index = heading(rng);
  in.speed_q16 = static_cast<int32_t>(std::lround(speed(rng) * 65536.0));
  return in;
}

}  // namespace

TEST_GROUP(Refine) {
  const Coarse& coarse = SolvedCoarse();
  RefineConfig config = UngatedConfig(coarse.params);
  CoarseLookup lookup{&PolicyLookup, &coarse.set};
  StaticRefiner<>* refiner = nullptr;
  void setup() override {
    static StaticRefiner<> storage;  // ~20 KB: keep it off the stack.
    refiner = &storage;
    CHECK(refiner->Init(coarse.params, config) == RefineStatus::kOk);
  }
  ref::ReferenceResult Reference(const RefineInput& in) {
    return ref::RefineReference(coarse.params, config, kDefaultShape, ref::FromFixed(in),
                                ref::LookupFromPolicySet(coarse.set));
  }
};

TEST(Refine, SqrtAndRoundingHelpersAreExact) {
  std::mt19937_64 rng(7);
  for (int i = 0; i < 20000; ++i) {
    const uint64_t n = rng() >> (rng() % 64);
    const uint64_t r = detail::Isqrt64(n);
    // floor(sqrt(n)): r^2 <= n < (r+1)^2, checked in wide arithmetic.
    CHECK(static_cast<unsigned __int128>(r) * r <= n);
    CHECK(static_cast<unsigned __int128>(r + 1) * (r + 1) > n);
  }
  for (int i = 0; i < 20000; ++i) {
    const auto n =
        i < 4096 ? static_cast<uint32_t>(i) : static_cast<uint32_t>(rng() % (uint64_t{1} << 24));
    // Round to nearest: within half a unit of sqrt(n) * 2^17 (long double has 64 bits).
    const long double exact = std::sqrt(static_cast<long double>(n)) * 131072.0L;
    CHECK(std::fabs(static_cast<long double>(detail::SqrtQ17Bitwise(n)) - exact) <= 0.5L + 1e-9L);
  }
  // The fast square root equals the bit-serial one (checked exhaustively once; here every
  // 61st n, plus the ends, to stay fast under the sanitizers).
  for (uint32_t n = 0; n < (1U << 24); n += 61U) {
    if (detail::SqrtQ17(n) != detail::SqrtQ17Bitwise(n)) FAIL("SqrtQ17 differs");
  }
  LONGS_EQUAL(detail::SqrtQ17Bitwise((1U << 24) - 1), detail::SqrtQ17((1U << 24) - 1));
  // The fast 62-bit floor sqrt equals the bit-serial one, on random magnitudes and squares.
  for (int i = 0; i < 20000; ++i) {
    const uint64_t root = rng() >> 33;
    const uint64_t n = (i % 2 == 0) ? (rng() >> 2) >> (rng() % 62) : root * root - (i % 4 == 1);
    CHECK(detail::Isqrt64(n) == detail::IsqrtBelow62(n));
  }
  LONGS_EQUAL(-2, detail::FloorDiv(-4, 3));
  LONGS_EQUAL(-1, detail::RoundDivUp(-3, 2));
}

TEST(Refine, StencilWeightsMatchEquationOne) {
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

TEST(Refine, FixedAgreesWithDoubleOnRandomStates) {
  std::mt19937 rng(11);
  constexpr int kStates = 600;
  int agree = 0;
  int refined_differs = 0;
  double worst_q_err = 0.0;
  for (int i = 0; i < kStates; ++i) {
    const RefineInput in = RandomInput(rng, coarse.params, 12.5);
    const RefineResult fx = refiner->Decide(in, lookup);
    const ref::ReferenceResult db = Reference(in);
    CHECK(fx.status == RefineStatus::kOk);
    CHECK(db.status == RefineStatus::kOk);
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

TEST(Refine, NeverWorseThanLookupByFineGridValue) {
  std::mt19937 rng(5);
  for (int i = 0; i < 300; ++i) {
    const RefineInput in = RandomInput(rng, coarse.params, 14.0);
    const RefineResult fx = refiner->Decide(in, lookup);
    const ref::ReferenceResult db = Reference(in);
    CHECK(db.status == RefineStatus::kOk);
    const auto li = static_cast<size_t>(db.lookup_action + 2);
    CHECK(db.q_m[static_cast<size_t>(db.action + 2)] >= db.q_m[li]);
    CHECK(fx.q_q16[static_cast<size_t>(fx.action + 2)] >= fx.q_q16[li]);
    // The fixed-point choice, valued in double, loses at most the two-sided error bound.
    CHECK(db.q_m[static_cast<size_t>(fx.action + 2)] >= db.q_m[li] - 2.0 * kQErrorBoundM);
  }
}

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
    for (const int32_t y : {0, edge_q16, -edge_q16 - 1}) {
      for (const int32_t v : speeds) {
        for (const int32_t k : headings) {
          const RefineInput in{x, y, k, v};
          const RefineResult r = refiner->Decide(in, lookup);
          CHECK(r.action >= -2 && r.action <= 2);
          CHECK(r.layers_done <= kDefaultShape.horizon_steps - 1);
          const bool outside = std::abs(int64_t{x}) > edge_q16 || std::abs(int64_t{y}) > edge_q16;
          CHECK((r.status == RefineStatus::kOutsideGrid) == outside);
          if (outside) LONGS_EQUAL(r.lookup_action, r.action);
          if (v < 0 || v > config.max_speed_q16) CHECK((r.flags & kFlagSpeedClamped) != 0);
          // Wrapped headings refine exactly like their canonical index.
          if (!outside) {
            RefineInput canon = in;
            canon.heading_index = ((k % 64) + 64) % 64;
            const RefineResult rc = refiner->Decide(canon, lookup);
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
  RefineConfig capped = config;
  capped.max_layer_backups = 3;
  CHECK(refiner->Init(coarse.params, capped) == RefineStatus::kOk);
  std::mt19937 rng(9);
  for (int i = 0; i < 50; ++i) {
    const RefineResult r = refiner->Decide(RandomInput(rng, coarse.params, 12.0), lookup);
    CHECK(r.status == RefineStatus::kBudgetExhausted);
    LONGS_EQUAL(3, r.layers_done);
    LONGS_EQUAL(r.lookup_action, r.action);
  }
}

TEST(Refine, SpeedGateReturnsTheLookupActionAboveHalfTheUavSpeed) {
  RefineConfig gated = DefaultConfig(coarse.params);
  // u / 2 in m/s Q16, rounded half up like DefaultConfig.
  const int32_t half_u_q16 =
      static_cast<int32_t>((int64_t{coarse.params.uav_speed_mm_s} * 32768 + 500) / 1000);
  CHECK_EQUAL(half_u_q16, gated.refine_max_speed_q16);
  static StaticRefiner<> gated_refiner;
  CHECK(gated_refiner.Init(coarse.params, gated) == RefineStatus::kOk);
  std::mt19937 rng(7);
  int gated_count = 0;
  int refined_count = 0;
  for (int i = 0; i < 200; ++i) {
    const RefineInput in = RandomInput(rng, coarse.params, 14.0);
    const RefineResult g = gated_refiner.Decide(in, lookup);
    const RefineResult full = refiner->Decide(in, lookup);
    const ref::ReferenceResult r =
        ref::RefineReference(coarse.params, gated, kDefaultShape, ref::FromFixed(in),
                             ref::LookupFromPolicySet(coarse.set));
    CHECK(g.status == r.status);
    CHECK_EQUAL(r.action, g.action);
    if (in.speed_q16 > half_u_q16) {
      CHECK(g.status == RefineStatus::kSpeedGated);
      CHECK_EQUAL(g.lookup_action, g.action);
      CHECK_EQUAL(full.lookup_action, g.lookup_action);
      ++gated_count;
    } else {
      CHECK(g.status == RefineStatus::kOk);
      CHECK_EQUAL(full.action, g.action);  // Below the gate: the same refinement.
      ++refined_count;
    }
  }
  CHECK(gated_count > 20);
  CHECK(refined_count > 20);
  RefineConfig bad = gated;
  bad.refine_max_speed_q16 = -1;
  CHECK(gated_refiner.Init(coarse.params, bad) == RefineStatus::kBadConfig);
  bad.refine_max_speed_q16 = (100 << 16) + 1;
  CHECK(gated_refiner.Init(coarse.params, bad) == RefineStatus::kBadConfig);
}

TEST(Refine, DeterministicAcrossCalls) {
  std::mt19937 rng(13);
  for (int i = 0; i < 50; ++i) {
    const RefineInput in = RandomInput(rng, coarse.params, 12.0);
    const RefineResult a = refiner->Decide(in, lookup);
    (void)refiner->Decide(RandomInput(rng, coarse.params, 12.0), lookup);  // Disturb state.
    const RefineResult b = refiner->Decide(in, lookup);
    LONGS_EQUAL(a.action, b.action);
    MEMCMP_EQUAL(a.q_q16.data(), b.q_q16.data(), sizeof(a.q_q16));
  }
}

TEST(Refine, BadSetupAndLookupAreReported) {
  StaticRefiner<2, 2, 2, 2> small;
  CHECK(small.Decide({}, lookup).status == RefineStatus::kNotInitialised);
  ModelParams bad = coarse.params;
  bad.heading_count = 60;  // Valid model, but 60 does not divide the 256-entry sin table.
  CHECK(small.Init(bad, config) == RefineStatus::kBadModel);
  bad = coarse.params;
  bad.discount_ppm = 999000;  // Values up to ~(C_max + reach) * 1000: beyond Q16.
  CHECK(small.Init(bad, DefaultConfig(bad)) == RefineStatus::kBadModel);
  bad = coarse.params;
  bad.action_count = 7;  // Needs 3 action steps; the arena was sized for 2.
  CHECK(small.Init(bad, config) == RefineStatus::kBadModel);
  RefineConfig bad_config = config;
  bad_config.fine_cell_mm = 100;
  CHECK(small.Init(coarse.params, bad_config) == RefineStatus::kBadConfig);
  bad_config = config;
  bad_config.max_layer_backups = -1;
  CHECK(small.Init(coarse.params, bad_config) == RefineStatus::kBadConfig);
  CHECK(small.Init(coarse.params, config) == RefineStatus::kOk);
  const RefineResult none = small.Decide({}, CoarseLookup{});
  CHECK(none.status == RefineStatus::kNoLookup);
  LONGS_EQUAL(0, none.action);
  const RefineResult clamped = small.Decide({}, CoarseLookup{&BadLookup, nullptr});
  CHECK((clamped.flags & kFlagLookupClamped) != 0);
  LONGS_EQUAL(2, clamped.lookup_action);
  // The reference refuses the same setups.
  CHECK(ref::RefineReference(bad, config, kDefaultShape, {}, ref::LookupFromPolicySet(coarse.set))
            .status == RefineStatus::kBadModel);
  CHECK(ref::RefineReference(coarse.params, bad_config, kDefaultShape, {},
                             ref::LookupFromPolicySet(coarse.set))
            .status == RefineStatus::kBadConfig);
}

#if defined(MDPTRACK_REFINE_HAVE_TABLE1)
#include "mdptrack/table/policy_table.hpp"
#include "refine_bench_cases.hpp"
#include "refine_bench_checksum.hpp"
#include "table1.hpp"

namespace {
int32_t Table1Lookup(const void* context, int32_t speed_index, int32_t ix, int32_t iy,
                     int32_t heading) {
  return mdptrack::table::Action(*static_cast<const mdptrack::table::TableView*>(context),
                                 speed_index, ix, iy, heading);
}
}  // namespace

// The committed benchmark cases (firmware/apps/refine_bench) were made by this lib/refine: if
// this fails, regenerate them with the command in their first line.
TEST(Refine, CommittedBenchmarkCasesMatchThisLibrary) {
  const ModelParams params = mdptrack::model::Table1Params();
  mdptrack::table::TableView view;
  CHECK(mdptrack::table::Load(mdptrack::tables::Table1Blob(), mdptrack::model::ModelHash(params),
                              &view) == mdptrack::table::TableStatus::kOk);
  static StaticRefiner<> table_refiner;
  CHECK(table_refiner.Init(params, UngatedConfig(params)) == RefineStatus::kOk);
  const CoarseLookup table_lookup{&Table1Lookup, &view};
  int checked = 0;
  for (const refine_bench::Case& c : refine_bench::kCases) {
    if (checked >= 300) break;  // A prefix keeps the sanitizer run short.
    const RefineResult r =
        table_refiner.Decide({c.x_q16, c.y_q16, c.heading_index, c.speed_q16}, table_lookup);
    LONGS_EQUAL(c.fixed_action, r.action);
    CHECK(refine_bench::ResultChecksum(r) == c.fixed_checksum);
    ++checked;
  }
  CHECK(checked == 300);
}
#endif
