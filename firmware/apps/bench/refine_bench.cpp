// f405 benchmark of lib/refine on the committed Table I table, under QEMU -icount.
// For each sample state of generated/refine_bench_cases.hpp (random states plus grid-edge, speed
// and heading-wrap cases, made by host_tools/gen/refine_bench_gen) it runs one decision and prints,
// as `key: value` lines:
//   refine_insn_mean, refine_insn_max     instructions per Decide()
//   refine_arena_bytes                    the StaticCorridorRefiner's arena (static RAM)
//   refine_stack_bytes                    deepest stack use below main's frame, by painting
//   refine_action_agreement_pct           MCU fixed point vs the host double reference (x100)
//   refine_host_bitexact_cases            cases whose action and Q values equal the host's
//   refine_insn_max_spiral_lookup         max over the cases with a lookup that always turns
//                                         +2 (corridor headings spread the most: the most
//                                         per-heading stencils a real table could ask for)
// and the same for the Monte Carlo rollout refinement (lib/refine/rollout.hpp,
// DefaultRolloutConfig) on the states of generated/rollout_bench_cases.hpp (random continuous
// states with accelerations of both signs, plus grid-edge, speed-limit, acceleration-limit and
// heading-wrap cases, made by host_tools/gen/rollout_bench_gen):
//   rollout_cases, rollout_cases_refined  cases; those that ran the rollouts (status kOk)
//   rollout_insn_mean, rollout_insn_max   instructions per RolloutRefiner::Decide()
//   rollout_stack_bytes                   deepest stack use below main's frame, by painting
//   rollout_action_agreement_pct          MCU fixed point vs the host double reference
//   rollout_host_bitexact_cases           cases whose action, returns etc. equal the host's
//   refine_insn_max_any                   max of refine_insn_max, refine_insn_max_spiral_lookup
//                                         and rollout_insn_max: the most one online decision
//                                         of the Tracker's refinement cost here (budget
//                                         <= 2,000,000, stretch 1,000,000)
// Exits non-zero if an MCU result is not bit-identical to the host fixed-point result.
#include <cstdint>

#include "insn_stats.hpp"
#include "mdptrack/fixed/angle.hpp"
#include "mdptrack/model/model_params.hpp"
#include "mdptrack/platform/platform.hpp"
#include "mdptrack/refine/corridor.hpp"
#include "mdptrack/refine/result_checksum.hpp"
#include "mdptrack/refine/rollout.hpp"
#include "mdptrack/table/policy_table.hpp"
#include "refine_bench_cases.hpp"
#include "rollout_bench_cases.hpp"
#include "table1.hpp"

namespace bench = mdptrack::bench;
namespace platform = mdptrack::platform;
namespace refine = mdptrack::refine;
namespace table = mdptrack::table;

namespace {

refine::StaticCorridorRefiner<> g_refiner;  // The arena, in .bss.
refine::RolloutRefiner g_rollout;
table::TableView g_view;

int32_t SpiralLookup(const void*, int32_t, int32_t, int32_t, int32_t) { return 2; }

// One engine's figures over its cases.
struct EngineRun {
  bench::InsnStats insn;
  std::uint32_t agree = 0;     // Action equal to the double reference's.
  std::uint32_t bitexact = 0;  // Action and checksum equal to the host fixed point's.
  std::uint32_t refined = 0;   // Status kOk.
  std::uint32_t stack_bytes = 0;

  // Counts one case: `result` (checksum `checksum`) against its case's recorded double and
  // host results.
  template <typename Result, typename Case>
  void Count(const Result& result, std::uint32_t checksum, const Case& c) {
    if (result.action == c.double_action) ++agree;
    if (result.status == decltype(result.status)::kOk) ++refined;
    if (result.action == c.fixed_action && checksum == c.fixed_checksum) ++bitexact;
  }

  [[nodiscard]] bool AllBitExact() const { return bitexact == insn.count(); }
};

}  // namespace

int main() {
  const mdptrack::model::ModelParams params = mdptrack::model::Table1Params();
  if (table::Load(mdptrack::tables::Table1Blob(), mdptrack::model::ModelHash(params), &g_view) !=
      table::TableStatus::kOk) {
    platform::WriteLine("refine_bench: table load failed");
    return 1;
  }
  // The speed gate off: every case runs the full refinement (its worst case is the same).
  refine::CorridorConfig config = refine::DefaultCorridorConfig(params);
  config.refine_max_speed_q16 = 0;
  if (g_refiner.Init(params, config) != refine::CorridorStatus::kOk) {
    platform::WriteLine("refine_bench: refiner init failed");
    return 1;
  }
  const refine::CoarseLookup lookup{&table::ActionOf, &g_view};
  const std::uintptr_t sp_main = platform::StackPointer();

  EngineRun corridor;
  bench::InsnStats spiral;
  const platform::StackPaint corridor_paint = platform::PaintStack(sp_main);
  for (const refine_bench::Case& c : refine_bench::kCases) {
    const refine::CorridorInput in{c.x_q16, c.y_q16, c.heading_index, c.speed_q16};
    const refine::CorridorResult r =
        corridor.insn.Measure([&] { return g_refiner.Decide(in, lookup); });
    corridor.Count(r, refine::ResultChecksum(r), c);
  }
  const refine::CoarseLookup spiral_lookup{&SpiralLookup, nullptr};
  for (const refine_bench::Case& c : refine_bench::kCases) {
    const refine::CorridorInput in{c.x_q16, c.y_q16, c.heading_index, c.speed_q16};
    (void)spiral.Measure([&] { return g_refiner.Decide(in, spiral_lookup); });
  }
  corridor.stack_bytes = platform::StackUsedBytes(corridor_paint);

  if (g_rollout.Init(params, refine::DefaultRolloutConfig(params)) != refine::RolloutStatus::kOk) {
    platform::WriteLine("refine_bench: rollout init failed");
    return 1;
  }
  EngineRun rollout;
  const platform::StackPaint rollout_paint = platform::PaintStack(sp_main);
  for (const refine_bench::RolloutCase& c : refine_bench::kRolloutCases) {
    const refine::RolloutInput in = refine::RolloutInputFromTargetFrame(
        c.x_q16, c.y_q16, mdptrack::fixed::Angle::FromBam32(c.theta_bam32), c.speed_q16,
        c.accel_q16, params);
    const refine::RolloutResult r =
        rollout.insn.Measure([&] { return g_rollout.Decide(in, lookup); });
    rollout.Count(r, refine::RolloutChecksum(r), c);
  }
  rollout.stack_bytes = platform::StackUsedBytes(rollout_paint);

  platform::WriteKeyValue("refine_cases", corridor.insn.count());
  platform::WriteKeyValue("refine_cases_refined", corridor.refined);
  corridor.insn.Write("refine_insn_mean", "refine_insn_max");
  platform::WriteKeyValue("refine_arena_bytes", static_cast<std::int64_t>(sizeof(g_refiner)));
  platform::WriteKeyValue("refine_stack_bytes", corridor.stack_bytes);
  bench::WritePercent("refine_action_agreement_pct", corridor.agree, corridor.insn.count());
  platform::WriteKeyValue("refine_host_bitexact_cases", corridor.bitexact);
  platform::WriteKeyValue("refine_insn_max_spiral_lookup", static_cast<std::int64_t>(spiral.max()));

  platform::WriteKeyValue("rollout_cases", rollout.insn.count());
  platform::WriteKeyValue("rollout_cases_refined", rollout.refined);
  rollout.insn.Write("rollout_insn_mean", "rollout_insn_max");
  platform::WriteKeyValue("rollout_stack_bytes", rollout.stack_bytes);
  bench::WritePercent("rollout_action_agreement_pct", rollout.agree, rollout.insn.count());
  platform::WriteKeyValue("rollout_host_bitexact_cases", rollout.bitexact);
  std::uint64_t max_any = corridor.insn.max() > spiral.max() ? corridor.insn.max() : spiral.max();
  if (rollout.insn.max() > max_any) max_any = rollout.insn.max();
  platform::WriteKeyValue("refine_insn_max_any", static_cast<std::int64_t>(max_any));
  return (corridor.AllBitExact() && rollout.AllBitExact()) ? 0 : 1;
}
