// Portable tests of lib/refine (host under CppUTest, firmware under tests/firmware/unit):
// adversarial inputs, the budget cap, determinism, bad setups, and the committed f405
// benchmark cases. They run on the coarse policy TestCoarse() provides (refine_test_coarse.hpp:
// a solved reduced model on the host, the committed Table I on firmware). Host-only (the
// host_tools/refine double reference, 128-bit and long double checks): refine_host_test.cpp.
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <random>

#include "mdptrack/model/model_params.hpp"
#include "mdptrack/refine/refine_math.hpp"
#include "mdptrack/refine/refiner.hpp"
#include "refine_test_coarse.hpp"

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
  RefineConfig config = UngatedConfig(coarse.params);
  CoarseLookup lookup = coarse.lookup;
  StaticRefiner<>* refiner = nullptr;
  void setup() override {
    static StaticRefiner<> storage;  // ~20 KB: keep it off the stack.
    refiner = &storage;
    CHECK(refiner->Init(coarse.params, config) == RefineStatus::kOk);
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
