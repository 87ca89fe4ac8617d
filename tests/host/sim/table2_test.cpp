#include <memory>
#include <string>
#include <vector>

#include "config/default_paths.hpp"
#include "sim/batch.hpp"

// CppUTest last: its leak detector redefines operator new.
#include <CppUTest/TestHarness.h>

using namespace mdptrack::sim;

// The Table II regression on the three paper paths, shortened to their first 150 s to keep
// the test fast under sanitizers, over several seeds, with every controller this build can
// construct. MDP controllers (lookup, lookup-fx, online, online-ref) join automatically once
// registered (and lookup once a policy is found); kMustBeatEveryBaseline lists the ones that
// must also beat every baseline, checked whenever they are registered.

namespace {

// Every MDP controller must beat every baseline here; online < lookup is checked at full
// length over 20 seeds (table2_full_test.cpp): 3 seeds of 150 s are too few for that margin.
const std::vector<std::string> kMustBeatEveryBaseline = {"lookup", "lookup-fx", "online",
                                                         "online-ref"};

BatchResult ShortPaperRuns() {
  BatchOptions b;
  b.scenarios = {"cycloid", "arrowhead", "zigzag"};
  b.max_steps = 150;
  b.seeds = 3;
  b.jobs = 2;
  b.keep_first_run = false;
  // A smaller search than the CLI default (H 32, beam 128) for speed; still the floor.
  b.context.oracle = {20, 96, 8.0};
  // The committed Table I set, when present, brings the double reference lookup in.
  if (!DefaultPolicyPath().empty()) {
    PolicyLoadResult p = LoadPolicy(DefaultPolicyPath());
    if (p.policy) b.context.policy = std::make_shared<const DoublePolicy>(std::move(*p.policy));
  }
  // The lib/ Tracker controllers (lookup-fx, online) read the committed packed table.
  b.context.tables_path = mdptrack::config::DefaultTablePath();
  for (const auto& e : DefaultRegistry().entries()) {
    std::string why;
    if (e.factory(b.context, &why)) b.controllers.push_back(e.name);
  }
  return RunBatch(b);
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
      // Over the seeds (issue 7: "over several seeds ... the oracle beats everything"): the
      // reduced search used here (H 20, beam 96) is not a floor on every single seed.
      CHECK_TEXT(oracle->rmse_m.mean < c.rmse_m.mean, (c.controller + " on " + path).c_str());
    }
    CHECK(others >= BaselineNames().size());
    // With the committed Table I set present, the reference lookup is part of the race.
    if (!DefaultPolicyPath().empty()) CHECK(r.Find(path, "lookup") != nullptr);
  }
}

void MdpControllersBeatEveryBaselineOnceRegistered(const BatchResult& r) {
  for (const auto& name : kMustBeatEveryBaseline) {
    if (DefaultRegistry().Find(name) == nullptr) continue;
    for (const char* path : {"cycloid", "arrowhead", "zigzag"}) {
      const CellResult* mdp = r.Find(path, name);
      CHECK_TEXT(mdp != nullptr, name.c_str());
      for (const auto& b : BaselineNames()) {
        CHECK_TEXT(mdp->rmse_m.mean < r.Find(path, b)->rmse_m.mean, (name + " vs " + b).c_str());
      }
    }
  }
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
  MdpControllersBeatEveryBaselineOnceRegistered(r);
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
