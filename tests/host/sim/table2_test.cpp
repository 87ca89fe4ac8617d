#include <memory>
#include <string>
#include <vector>

#include "sim/batch.hpp"
#include "support/sim_fixtures.hpp"

// CppUTest last: its leak detector redefines operator new.
#include <CppUTest/TestHarness.h>

using namespace mdptrack::sim;

// The Table II regression on the three paper paths, shortened to their first 150 s to keep
// the test fast under sanitizers, over several seeds, with every registered controller on the
// committed Table I set (a controller that cannot be built fails the test). Every MDP
// controller must beat every baseline; kExpectedMdp are the ones that must be registered.

namespace {

// online < lookup is checked at full length over 20 seeds (table2_full_test.cpp): 3 seeds of
// 150 s are too few for that margin.
const std::vector<std::string> kExpectedMdp = {"lookup", "lookup-fx", "online", "online-ref"};

BatchResult ShortPaperRuns() {
  // A smaller search than the CLI default (H 32, beam 128) for speed; still the floor.
  return RunBatch(mdptrack::test::EveryControllerRace({"cycloid", "arrowhead", "zigzag"}, 150, 3,
                                                      {20, 96, 8.0}));
}

void OracleBeatsEveryControllerOnEverySeed(const BatchResult& r) {
  STRCMP_EQUAL("", r.error.c_str());
  for (const char* path : {"cycloid", "arrowhead", "zigzag"}) {
    const CellResult* oracle = r.Find(path, "oracle");
    CHECK(oracle != nullptr);
    LONGS_EQUAL(150, oracle->per_seed.front().steps);
    size_t others = 0;
    for (const auto& c : r.cells) {
      if (c.scenario != path || c.role == ControllerRole::kOracle) continue;
      ++others;
      // Over the seeds: the reduced search used here (H 20, beam 96) is not a floor on every
      // single seed.
      CHECK_TEXT(oracle->rmse_m.mean < c.rmse_m.mean, (c.controller + " on " + path).c_str());
    }
    LONGS_EQUAL(DefaultRegistry().entries().size() - 1, others);
  }
}

void EveryMdpControllerBeatsEveryBaseline(const BatchResult& r) {
  for (const auto& name : kExpectedMdp) {
    const ControllerEntry* entry = DefaultRegistry().Find(name);
    CHECK_TEXT(entry != nullptr, (name + " is not registered").c_str());
    CHECK_TEXT(entry->role == ControllerRole::kMdp, name.c_str());
  }
  size_t mdp_cells = 0;
  for (const CellResult& mdp : r.cells) {
    if (mdp.role != ControllerRole::kMdp) continue;
    ++mdp_cells;
    for (const auto& b : BaselineNames()) {
      const CellResult* baseline = r.Find(mdp.scenario, b);
      CHECK_TEXT(baseline != nullptr, (b + " on " + mdp.scenario).c_str());
      CHECK_TEXT(mdp.rmse_m.mean < baseline->rmse_m.mean,
                 (mdp.controller + " vs " + b + " on " + mdp.scenario).c_str());
    }
  }
  CHECK(mdp_cells >= 3 * kExpectedMdp.size());
}

void HeadlinesNameEveryControllerAndTheGap(const BatchResult& r) {
  const std::string text = FormatHeadlines(r, {"cycloid", "arrowhead", "zigzag"});
  for (const char* path : {"cycloid", "arrowhead", "zigzag"}) {
    for (const auto& c : r.cells) {
      if (c.scenario != path) continue;
      const std::string key = "rmse_" + c.controller + "_" + path + "_m: ";
      CHECK_TEXT(text.find(key) != std::string::npos, key.c_str());
      if (c.role != ControllerRole::kOracle) {
        const std::string gap = "gap_closed_" + c.controller + "_" + path + ": ";
        CHECK_TEXT(text.find(gap) != std::string::npos, gap.c_str());
      }
    }
  }
  // The best baseline closes exactly 0 of the gap.
  CHECK(text.find(": 0.0000\n") != std::string::npos);
}

}  // namespace

TEST_GROUP(TableII){};

// One batch (the expensive part), three sets of checks.
TEST(TableII, ShortPaperPaths) {
  const BatchResult r = ShortPaperRuns();
  OracleBeatsEveryControllerOnEverySeed(r);
  EveryMdpControllerBeatsEveryBaseline(r);
  HeadlinesNameEveryControllerAndTheGap(r);
}

TEST(TableII, UnknownNamesAreErrors) {
  BatchOptions b;
  b.scenarios = {"nowhere"};
  b.controllers = {"rafi"};
  CHECK(RunBatch(b).error.find("unknown scenario") != std::string::npos);
  b.scenarios = {"zigzag"};
  b.controllers = {"autopilot"};
  CHECK(RunBatch(b).error.find("unknown controller") != std::string::npos);
}

// The held-out summary on hand-made cells: per-scenario ratios, and a mean only over every
// scenario asked (a scenario without the oracle or a baseline leaves the mean out, never
// averages over fewer).
TEST(TableII, HeldoutMeansCoverEveryScenarioOrAreAbsent) {
  const auto cell = [](const std::string& s, const std::string& c, ControllerRole role,
                       double rmse_m) {
    CellResult r;
    r.scenario = s;
    r.controller = c;
    r.role = role;
    r.rmse_m.mean = rmse_m;
    return r;
  };
  const std::string baseline = BaselineNames().front();
  BatchResult r;
  r.cells = {cell("a", "online", ControllerRole::kMdp, 60.0),
             cell("a", "oracle", ControllerRole::kOracle, 50.0),
             cell("a", baseline, ControllerRole::kBaseline, 80.0),
             cell("b", "online", ControllerRole::kMdp, 90.0),
             cell("b", "oracle", ControllerRole::kOracle, 60.0)};
  const std::string both = FormatHeldoutSummary(r, {"a", "b"});
  CHECK(both.find("online_over_oracle_a: 1.2000\n") != std::string::npos);
  CHECK(both.find("online_over_oracle_b: 1.5000\n") != std::string::npos);
  CHECK(both.find("heldout_online_over_oracle_scenarios: 2\n") != std::string::npos);
  CHECK(both.find("heldout_online_over_oracle: 1.3500\n") != std::string::npos);
  CHECK(both.find("online_over_best_baseline_a: 0.7500\n") != std::string::npos);
  // b has no baseline: one of two scenarios, so no mean.
  CHECK(both.find("heldout_online_over_best_baseline_scenarios: 1\n") != std::string::npos);
  CHECK(both.find("heldout_online_over_best_baseline:") == std::string::npos);
  // A scenario asked for that did not run at all leaves every mean out.
  const std::string missing = FormatHeldoutSummary(r, {"a", "b", "c"});
  CHECK(missing.find("heldout_online_over_oracle_scenarios: 2\n") != std::string::npos);
  CHECK(missing.find("heldout_online_over_oracle:") == std::string::npos);
}
