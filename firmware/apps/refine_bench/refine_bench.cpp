// f405 benchmark of lib/refine on the committed Table I table, under QEMU -icount.
// For each sample state of refine_bench_cases.hpp (random states plus grid-edge, speed and
// heading-wrap cases, made by host_tools/refine/refine_bench_gen) it runs one decision and
// prints, as `key: value` lines:
//   refine_insn_mean, refine_insn_max     instructions per Decide()
//   refine_arena_bytes                    the StaticCorridorRefiner's arena (static RAM)
//   refine_stack_bytes                    deepest stack use below main's frame, by painting
//   refine_action_agreement_pct           MCU fixed point vs the host double reference (x100)
//   refine_host_bitexact_cases            cases whose action and Q values equal the host's
//   refine_insn_max_spiral_lookup         max over the cases with a lookup that always turns
//                                         +2 (corridor headings spread the most: the most
//                                         per-heading stencils a real table could ask for)
// and the same for the Monte Carlo rollout refinement (lib/refine/rollout.hpp,
// DefaultRolloutConfig) on the states of rollout_bench_cases.hpp (random continuous states
// plus grid-edge, speed-limit and heading-wrap cases, made by rollout_bench_gen.cpp here):
//   rollout_cases, rollout_cases_refined  cases; those that ran the rollouts (status kOk)
//   rollout_insn_mean, rollout_insn_max   instructions per RolloutRefiner::Decide()
//   rollout_stack_bytes                   deepest stack use below main's frame, by painting
//   rollout_action_agreement_pct          MCU fixed point vs the host double reference
//   rollout_host_bitexact_cases           cases whose action, returns etc. equal the host's
//   refine_insn_max_any                   max of refine_insn_max, refine_insn_max_spiral_lookup
//                                         and rollout_insn_max: the most one online decision
//                                         of the Tracker's refinement cost here (issue 6:
//                                         <= 2,000,000, stretch 1,000,000)
// Exits non-zero if an MCU result is not bit-identical to the host fixed-point result.
#include <cstdint>

#include "mdptrack/fixed/angle.hpp"
#include "mdptrack/model/model_params.hpp"
#include "mdptrack/platform/platform.hpp"
#include "mdptrack/refine/corridor.hpp"
#include "mdptrack/refine/rollout.hpp"
#include "mdptrack/table/policy_table.hpp"
#include "refine_bench_cases.hpp"
#include "refine_bench_checksum.hpp"
#include "rollout_bench_cases.hpp"
#include "table1.hpp"

namespace platform = mdptrack::platform;
namespace refine = mdptrack::refine;
namespace table = mdptrack::table;

extern "C" std::uint32_t mdptrack_stack_bottom[];
extern "C" const std::uint8_t mdptrack_stack_guard_size[];

namespace {

constexpr std::uint32_t kPaint = 0xC0FFEE55U;

refine::StaticCorridorRefiner<> g_refiner;  // The arena, in .bss.
refine::RolloutRefiner g_rollout;
table::TableView g_view;

int32_t SpiralLookup(const void*, int32_t, int32_t, int32_t, int32_t) { return 2; }

std::uintptr_t StackPointer() {
  std::uintptr_t sp = 0;
  asm volatile("mov %0, sp" : "=r"(sp));
  return sp;
}

// Paints the free thread stack below the current frame (minus a small margin for this
// function) from the top of the MPU guard up; returns the painted range's top.
[[gnu::noinline]] std::uintptr_t PaintStack() {
  const std::uintptr_t bottom = reinterpret_cast<std::uintptr_t>(mdptrack_stack_bottom) +
                                reinterpret_cast<std::uintptr_t>(mdptrack_stack_guard_size);
  const std::uintptr_t top = (StackPointer() - 64U) & ~std::uintptr_t{3};
  for (std::uintptr_t p = bottom; p < top; p += 4U) *reinterpret_cast<std::uint32_t*>(p) = kPaint;
  return top;
}

// Lowest painted word that was overwritten, scanning up from the guard.
std::uintptr_t LowestTouched(std::uintptr_t top) {
  const std::uintptr_t bottom = reinterpret_cast<std::uintptr_t>(mdptrack_stack_bottom) +
                                reinterpret_cast<std::uintptr_t>(mdptrack_stack_guard_size);
  for (std::uintptr_t p = bottom; p < top; p += 4U) {
    if (*reinterpret_cast<const std::uint32_t*>(p) != kPaint) return p;
  }
  return top;
}

// "<key>n.nn\n": part / whole as a percentage with two decimals.
void WritePercent(const char* key, std::uint32_t part, std::uint32_t whole) {
  platform::Write(key);
  const std::uint32_t pct_x100 = part * 10000U / whole;
  platform::WriteUint(pct_x100 / 100U);
  platform::Write(pct_x100 % 100U < 10U ? ".0" : ".");
  platform::WriteUint(pct_x100 % 100U);
  platform::Write("\n");
}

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
  const std::uintptr_t sp_main = StackPointer();
  const std::uintptr_t painted_top = PaintStack();

  std::uint64_t total = 0;
  std::uint64_t max = 0;
  std::uint32_t agree = 0;
  std::uint32_t bitexact = 0;
  std::uint32_t count = 0;
  std::uint32_t refined = 0;
  for (const refine_bench::Case& c : refine_bench::kCases) {
    const refine::CorridorInput in{c.x_q16, c.y_q16, c.heading_index, c.speed_q16};
    platform::InsnCounterStart();
    const refine::CorridorResult r = g_refiner.Decide(in, lookup);
    const std::uint64_t insn = platform::InsnCounterElapsed();
    total += insn;
    if (insn > max) max = insn;
    if (r.action == c.double_action) ++agree;
    if (r.status == refine::CorridorStatus::kOk) ++refined;
    if (r.action == c.fixed_action && refine_bench::ResultChecksum(r) == c.fixed_checksum)
      ++bitexact;
    ++count;
  }
  std::uint64_t spiral_max = 0;
  const refine::CoarseLookup spiral{&SpiralLookup, nullptr};
  for (const refine_bench::Case& c : refine_bench::kCases) {
    const refine::CorridorInput in{c.x_q16, c.y_q16, c.heading_index, c.speed_q16};
    platform::InsnCounterStart();
    (void)g_refiner.Decide(in, spiral);
    const std::uint64_t insn = platform::InsnCounterElapsed();
    if (insn > spiral_max) spiral_max = insn;
  }
  const std::uintptr_t lowest = LowestTouched(painted_top);

  if (g_rollout.Init(params, refine::DefaultRolloutConfig(params)) != refine::RolloutStatus::kOk) {
    platform::WriteLine("refine_bench: rollout init failed");
    return 1;
  }
  const std::uintptr_t rollout_painted_top = PaintStack();
  std::uint64_t rollout_total = 0;
  std::uint64_t rollout_max = 0;
  std::uint32_t rollout_agree = 0;
  std::uint32_t rollout_bitexact = 0;
  std::uint32_t rollout_count = 0;
  std::uint32_t rollout_refined = 0;
  for (const refine_bench::RolloutCase& c : refine_bench::kRolloutCases) {
    const refine::RolloutInput in = refine::RolloutInputFromTargetFrame(
        c.x_q16, c.y_q16, mdptrack::fixed::Angle::FromBam32(c.theta_bam32), c.speed_q16, 0, params);
    platform::InsnCounterStart();
    const refine::RolloutResult r = g_rollout.Decide(in, lookup);
    const std::uint64_t insn = platform::InsnCounterElapsed();
    rollout_total += insn;
    if (insn > rollout_max) rollout_max = insn;
    if (r.action == c.double_action) ++rollout_agree;
    if (r.status == refine::RolloutStatus::kOk) ++rollout_refined;
    if (r.action == c.fixed_action && refine_bench::RolloutChecksum(r) == c.fixed_checksum) {
      ++rollout_bitexact;
    }
    ++rollout_count;
  }
  const std::uintptr_t rollout_lowest = LowestTouched(rollout_painted_top);

  platform::WriteKeyValue("refine_cases", count);
  platform::WriteKeyValue("refine_cases_refined", refined);
  platform::WriteKeyValue("refine_insn_mean", static_cast<std::int64_t>(total / count));
  platform::WriteKeyValue("refine_insn_max", static_cast<std::int64_t>(max));
  platform::WriteKeyValue("refine_arena_bytes", static_cast<std::int64_t>(sizeof(g_refiner)));
  platform::WriteKeyValue("refine_stack_bytes", static_cast<std::int64_t>(sp_main - lowest));
  WritePercent("refine_action_agreement_pct: ", agree, count);
  platform::WriteKeyValue("refine_host_bitexact_cases", bitexact);
  platform::WriteKeyValue("refine_insn_max_spiral_lookup", static_cast<std::int64_t>(spiral_max));

  platform::WriteKeyValue("rollout_cases", rollout_count);
  platform::WriteKeyValue("rollout_cases_refined", rollout_refined);
  platform::WriteKeyValue("rollout_insn_mean",
                          static_cast<std::int64_t>(rollout_total / rollout_count));
  platform::WriteKeyValue("rollout_insn_max", static_cast<std::int64_t>(rollout_max));
  platform::WriteKeyValue("rollout_stack_bytes",
                          static_cast<std::int64_t>(sp_main - rollout_lowest));
  WritePercent("rollout_action_agreement_pct: ", rollout_agree, rollout_count);
  platform::WriteKeyValue("rollout_host_bitexact_cases", rollout_bitexact);
  std::uint64_t max_any = max > spiral_max ? max : spiral_max;
  if (rollout_max > max_any) max_any = rollout_max;
  platform::WriteKeyValue("refine_insn_max_any", static_cast<std::int64_t>(max_any));
  return (bitexact == count && rollout_bitexact == rollout_count) ? 0 : 1;
}
