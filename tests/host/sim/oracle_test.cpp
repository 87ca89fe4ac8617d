#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "sim/batch.hpp"
#include "sim/oracle.hpp"
#include "sim/runner.hpp"
#include "sim/scenario.hpp"
#include "support/sim_fixtures.hpp"

// CppUTest last: its leak detector redefines operator new.
#include <CppUTest/TestHarness.h>

using namespace mdptrack::sim;

// The oracle as the floor on the straight targets (Fig. 6), where a myopic search once lost
// to the reference lookup, and the effect of its pursuit-rollout cost-to-come. Reduced
// searches and shortened tracks keep the test fast under sanitizers.

namespace {

/// A reduced oracle: H 16, beam 32, 8 m merge cells, 24-step rollout.
constexpr OracleOptions kSmall = {16, 32, 8.0, 24};

double OracleRmse(const std::string& scenario, int32_t steps, OracleOptions options) {
  CsvTrackResult s = MakeScenario(scenario);
  CHECK(s.scenario.has_value());
  s.scenario->track.resize(static_cast<size_t>(steps));
  ControllerSetup setup;
  setup.airframe = AirframeFromModel(mdptrack::model::Table1Params());
  OracleController oracle(options);
  return RunClosedLoop(*s.scenario, {}, oracle, setup).metrics.rmse_m;
}

}  // namespace

TEST_GROUP(OracleFloor){};

TEST(OracleFloor, BeatsEveryControllerOnTheStraightTargets) {
  // The whole 300 s tracks: cut at 120 s the fast target's slow approach dominates, and
  // there the reduced search and the lookup are within 1% of each other.
  const BatchOptions b = mdptrack::test::EveryControllerRace(
      {"straight1.3", "straight4.0", "straight11.0"}, 0, 2, kSmall);
  const BatchResult r = RunBatch(b);
  STRCMP_EQUAL("", r.error.c_str());
  int32_t exceptions = 0;
  for (const auto& path : b.scenarios) {
    const CellResult* oracle = r.Find(path, "oracle");
    CHECK(oracle != nullptr);
    for (const auto& c : r.cells) {
      if (c.scenario != path || c.role == ControllerRole::kOracle) continue;
      // A known limit of the search, not of the physics: on straight11.0 the rollout-based
      // online controllers come in below the beam search (full search: 28.46 vs 28.99 m RMSE,
      // 20 seeds, and a finer merge grid with a 4x beam reaches 28.26 m; this reduced
      // search: 28.2 vs 29.3 m). They must still stay within 5% of it there; everywhere
      // else the oracle is strictly below, no tolerance.
      const bool rollout_online = c.controller == "online" || c.controller == "online-ref";
      if (path == "straight11.0" && rollout_online) {
        ++exceptions;
        CHECK_TEXT(c.rmse_m.mean > 0.95 * oracle->rmse_m.mean,
                   (c.controller + " on " + path).c_str());
        continue;
      }
      CHECK_TEXT(oracle->rmse_m.mean < c.rmse_m.mean, (c.controller + " on " + path).c_str());
    }
  }
  // online and online-ref on straight11.0, both registered (EveryRegisteredController).
  LONGS_EQUAL(2, exceptions);
}

TEST(OracleFloor, RolloutCostToComeLowersItsRmse) {
  // Without the rollout the search ranks by cost so far only and ends its plans wherever the
  // horizon cuts them; with it, the same search must do at least as well on the slow
  // straight target and the cycloid, where a plan cut at the horizon costs most.
  OracleOptions bare = kSmall;
  bare.tail_steps = 0;
  for (const char* path : {"straight4.0", "cycloid"}) {
    const double with_rollout = OracleRmse(path, 120, kSmall);
    const double without = OracleRmse(path, 120, bare);
    CHECK_TEXT(with_rollout <= without, path);
  }
}

TEST(OracleFloor, ClampsBadOptions) {
  // Zero or negative sizes and a NaN cell fall back to the smallest valid search; it still
  // flies actions and stays finite.
  const double rmse =
      OracleRmse("straight4.0", 20, {0, -3, std::numeric_limits<double>::quiet_NaN(), -5});
  CHECK(std::isfinite(rmse));
  CHECK(rmse > 0.0);
}
