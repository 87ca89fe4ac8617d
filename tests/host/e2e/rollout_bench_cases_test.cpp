// The committed rollout cases of the f405 refinement benchmark
// (firmware/apps/refine_bench/rollout_bench_cases.hpp) are fresh: the host-built lib/refine
// rollout on each case's state gives the recorded action and result checksum, so the
// firmware's rollout_host_bitexact_cases compares the MCU with the lib/ of this commit.
#include <cstdint>

#include "mdptrack/fixed/angle.hpp"
#include "mdptrack/model/model_params.hpp"
#include "mdptrack/refine/rollout.hpp"
#include "mdptrack/table/policy_table.hpp"
#include "refine_bench_checksum.hpp"
#include "rollout_bench_cases.hpp"
#include "table1.hpp"

// CppUTest last: its operator new macros must not reach the standard headers.
#include <CppUTest/TestHarness.h>

namespace refine = mdptrack::refine;
namespace table = mdptrack::table;

TEST_GROUP(RolloutBenchCases){};

TEST(RolloutBenchCases, CommittedCasesMatchTheHostLib) {
  const mdptrack::model::ModelParams params = mdptrack::model::Table1Params();
  table::TableView view;
  CHECK(table::Load(mdptrack::tables::Table1Blob(), mdptrack::model::ModelHash(params), &view) ==
        table::TableStatus::kOk);
  refine::RolloutRefiner rollout;
  CHECK(rollout.Init(params, refine::DefaultRolloutConfig(params)) == refine::RolloutStatus::kOk);
  const refine::CoarseLookup lookup{&table::ActionOf, &view};
  int refined = 0;
  int clamped = 0;
  int changed = 0;
  for (const refine_bench::RolloutCase& c : refine_bench::kRolloutCases) {
    const refine::RolloutInput in = refine::RolloutInputFromTargetFrame(
        c.x_q16, c.y_q16, mdptrack::fixed::Angle::FromBam32(c.theta_bam32), c.speed_q16, 0, params);
    const refine::RolloutResult r = rollout.Decide(in, lookup);
    // On failure: regenerate with `rollout_bench_gen
    // firmware/apps/refine_bench/rollout_bench_cases.hpp <n>` (its first line gives n).
    LONGS_EQUAL(c.fixed_action, r.action);
    UNSIGNED_LONGS_EQUAL(c.fixed_checksum, refine_bench::RolloutChecksum(r));
    refined += r.status == refine::RolloutStatus::kOk;
    clamped += (r.flags & refine::kFlagSpeedClamped) != 0;
    changed += r.status == refine::RolloutStatus::kOk && r.action != r.lookup_action;
  }
  // The cases must exercise what the benchmark claims to cover: rollouts that run, speeds
  // beyond the clamp, starts outside the grid, and rollouts that overrule the lookup.
  CHECK(refined > 0);
  CHECK(refined < static_cast<int>(std::size(refine_bench::kRolloutCases)));
  CHECK(clamped > 0);
  CHECK(changed > 0);
}
