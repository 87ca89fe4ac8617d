// The Table II regression at full length: over 20 seeds of the three paper paths,
// the default online controller (the fixed-point lib/ Tracker) beats the lookup it refines
// and every baseline. Registered only in unsanitized host builds (host.sim_full): with
// 20 seeds x 3 full paths it takes about 20 s there and would take minutes under ASan; the
// short, sanitized regression is table2_test.cpp.
#include <string>
#include <vector>

#include "config/default_paths.hpp"
#include "sim/batch.hpp"

// CppUTest last: its leak-detection macros must not see the standard headers.
#include <CppUTest/TestHarness.h>

using namespace mdptrack::sim;

namespace {

// 20 seeds: with 5, the seed-to-seed spread (std 4-20 m) exceeds the online-vs-lookup
// differences (about 2-4 m on these paths); see lib/refine/README.md.
constexpr int32_t kSeeds = 20;

BatchResult FullPaperRuns() {
  BatchOptions b;
  b.scenarios = {"cycloid", "arrowhead", "zigzag"};
  b.seeds = kSeeds;
  b.jobs = 2;
  b.keep_first_run = false;
  b.context.tables_path = mdptrack::config::DefaultTablePath();
  b.controllers = {"lookup-fx", "online"};
  for (const auto& name : BaselineNames()) b.controllers.push_back(name);
  return RunBatch(b);
}

}  // namespace

TEST_GROUP(TableIIFull){};

TEST(TableIIFull, OnlineBeatsLookupAndEveryBaselineOnThePaperPaths) {
  const BatchResult r = FullPaperRuns();
  STRCMP_EQUAL("", r.error.c_str());
  for (const char* path : {"cycloid", "arrowhead", "zigzag"}) {
    const CellResult* online = r.Find(path, "online");
    const CellResult* lookup = r.Find(path, "lookup-fx");
    CHECK(online != nullptr && lookup != nullptr);
    LONGS_EQUAL(kSeeds, static_cast<long>(online->per_seed.size()));
    CHECK_TEXT(online->rmse_m.mean < lookup->rmse_m.mean, path);
    for (const auto& b : BaselineNames()) {
      const CellResult* baseline = r.Find(path, b);
      CHECK(baseline != nullptr);
      CHECK_TEXT(online->rmse_m.mean < baseline->rmse_m.mean, (b + " on " + path).c_str());
    }
  }
}
