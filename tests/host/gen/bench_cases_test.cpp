// The committed cases of the f405 refinement benchmark (firmware/apps/bench/generated):
// - the rollout cases match the host-built lib/refine (action and result checksum), so the
//   firmware's rollout_host_bitexact_cases compares the MCU with the lib/ of this commit;
// - they cover what the benchmark claims: rollouts that run and ones that do not, clamped
//   speeds, accelerations of both signs, ramps that reach 0 or the top speed;
// - the fixed-point action agrees with the double reference's (host_tools/reference) on at
//   least the stated share of the cases, for both engines (the bench's *_agreement_pct).
// The byte-for-byte freshness of the files is host.gen.fresh.* (fresh.cmake).
#include <cstdint>
#include <cstdio>

#include "mdptrack/fixed/angle.hpp"
#include "mdptrack/model/model_params.hpp"
#include "mdptrack/refine/corridor.hpp"
#include "mdptrack/refine/result_checksum.hpp"
#include "mdptrack/refine/rollout.hpp"
#include "mdptrack/table/policy_table.hpp"
#include "reference/rollout_reference.hpp"
#include "refine_bench_cases.hpp"
#include "rollout_bench_cases.hpp"
#include "table1.hpp"

// CppUTest last: its operator new macros must not reach the standard headers.
#include <CppUTest/TestHarness.h>

namespace refine = mdptrack::refine;
namespace reference = mdptrack::reference;
namespace table = mdptrack::table;

namespace {

// Fixed point vs double: the least share of cases, per mille, whose fixed-point action equals
// the double reference's (the bench's refine_ / rollout_action_agreement_pct). Both compute
// the same algorithm with the same noise draws; they can part only where the double returns
// (Q values) of the best two actions are closer than the fixed-point error of their sums (Q16
// positions, the Q30 sine table, Q16 returns summed over the rollouts or the corridor's
// backups), or where a rollout position lies within that error of a nearest-vertex rounding
// boundary so that the two take different lookups (RolloutReferenceResult::
// min_boundary_margin_m). Such near-ties are rare: at this commit the corridor agrees on
// 2000 of 2000 cases and the rollout on 1999 of 2000. The floor, 99 %, allows 20 near-ties in
// 2000 cases and still catches a systematic error: the same rollout cases decided as if the
// acceleration were 0 agree with the double reference on only 90.05 %.
constexpr int32_t kMinCorridorAgreementPerMille = 990;
constexpr int32_t kMinRolloutAgreementPerMille = 990;

table::TableView Table1View() {
  table::TableView view;
  const mdptrack::model::ModelParams params = mdptrack::model::Table1Params();
  CHECK(table::Load(mdptrack::tables::Table1Blob(), mdptrack::model::ModelHash(params), &view) ==
        table::TableStatus::kOk);
  return view;
}

refine::RolloutInput InputOf(const refine_bench::RolloutCase& c) {
  return refine::RolloutInputFromTargetFrame(
      c.x_q16, c.y_q16, mdptrack::fixed::Angle::FromBam32(c.theta_bam32), c.speed_q16, c.accel_q16,
      mdptrack::model::Table1Params());
}

}  // namespace

TEST_GROUP(RolloutBenchCases){};

TEST(RolloutBenchCases, CommittedCasesMatchTheHostLib) {
  const mdptrack::model::ModelParams params = mdptrack::model::Table1Params();
  const table::TableView view = Table1View();
  const refine::RolloutConfig config = refine::DefaultRolloutConfig(params);
  refine::RolloutRefiner rollout;
  CHECK(rollout.Init(params, config) == refine::RolloutStatus::kOk);
  const refine::CoarseLookup lookup{&table::ActionOf, &view};
  int refined = 0;
  int clamped = 0;
  int changed = 0;
  int accelerating = 0;
  int decelerating = 0;
  int reach_top = 0;
  int reach_zero = 0;
  const int64_t horizon = config.accel_horizon_steps;
  for (const refine_bench::RolloutCase& c : refine_bench::kRolloutCases) {
    const refine::RolloutResult r = rollout.Decide(InputOf(c), lookup);
    // On failure: regenerate with the command in the first line of rollout_bench_cases.hpp.
    LONGS_EQUAL(c.fixed_action, r.action);
    UNSIGNED_LONGS_EQUAL(c.fixed_checksum, refine::RolloutChecksum(r));
    refined += r.status == refine::RolloutStatus::kOk;
    clamped += (r.flags & refine::kFlagSpeedClamped) != 0;
    changed += r.status == refine::RolloutStatus::kOk && r.action != r.lookup_action;
    accelerating += c.accel_q16 > 0;
    decelerating += c.accel_q16 < 0;
    const int64_t end_speed_q16 = int64_t{c.speed_q16} + int64_t{c.accel_q16} * horizon;
    const bool runs = r.status == refine::RolloutStatus::kOk;
    reach_top += runs && c.accel_q16 > 0 && end_speed_q16 > config.max_speed_q16;
    reach_zero += runs && c.accel_q16 < 0 && end_speed_q16 < 0;
  }
  // The cases must exercise what the benchmark claims to cover: rollouts that run, speeds
  // beyond the clamp, starts outside the grid, rollouts that overrule the lookup, and
  // accelerations of both signs, among them ramps that hit the speed limits.
  const int n = static_cast<int>(std::size(refine_bench::kRolloutCases));
  CHECK(refined > 0);
  CHECK(refined < n);
  CHECK(clamped > 0);
  CHECK(changed > 0);
  CHECK(accelerating > n / 4);
  CHECK(decelerating > n / 4);
  CHECK(reach_top > n / 20);
  CHECK(reach_zero > n / 20);
}

TEST(RolloutBenchCases, DoubleActionIsTheReferenceOnAPrefix) {
  // The full set is regenerated by host.gen.fresh.rollout_bench_cases; a prefix here keeps
  // the recorded double action tied to host_tools/reference's twin in this test binary.
  const mdptrack::model::ModelParams params = mdptrack::model::Table1Params();
  const table::TableView view = Table1View();
  const refine::RolloutConfig config = refine::DefaultRolloutConfig(params);
  const auto ref_lookup = [&view](int32_t s, int32_t ix, int32_t iy, int32_t k) -> int32_t {
    return table::Action(view, s, ix, iy, k);
  };
  int checked = 0;
  for (const refine_bench::RolloutCase& c : refine_bench::kRolloutCases) {
    if (checked >= 100) break;
    const auto db =
        reference::RolloutReference(params, config, reference::FromFixed(InputOf(c)), ref_lookup);
    LONGS_EQUAL(c.double_action, db.action);
    ++checked;
  }
}

TEST_GROUP(BenchAgreement){};

TEST(BenchAgreement, FixedPointAgreesWithTheDoubleReference) {
  int32_t corridor_agree = 0;
  for (const refine_bench::Case& c : refine_bench::kCases) {
    corridor_agree += c.double_action == c.fixed_action;
  }
  int32_t rollout_agree = 0;
  for (const refine_bench::RolloutCase& c : refine_bench::kRolloutCases) {
    rollout_agree += c.double_action == c.fixed_action;
  }
  const auto per_mille = [](int32_t part, size_t whole) {
    return static_cast<int32_t>(int64_t{part} * 1000 / static_cast<int64_t>(whole));
  };
  const int32_t corridor = per_mille(corridor_agree, std::size(refine_bench::kCases));
  const int32_t rollout = per_mille(rollout_agree, std::size(refine_bench::kRolloutCases));
  std::printf("\ncorridor agreement %d per mille, rollout %d per mille\n", corridor, rollout);
  CHECK(corridor >= kMinCorridorAgreementPerMille);
  CHECK(rollout >= kMinRolloutAgreementPerMille);
}
