// Writes the rollout sample states of the f405 refinement benchmark
// (firmware/apps/bench/refine_bench.cpp) with the double reference's action and the host
// fixed-point result for each, so the firmware can report rollout_action_agreement_pct (fixed
// on the MCU vs double) and check that the MCU's fixed-point rollout is bit-identical to the
// host's. The corridor's cases come from refine_bench_gen (next to this file). The committed
// file is firmware/apps/bench/generated/rollout_bench_cases.hpp:
//
//   build/host/bin/rollout_bench_gen firmware/apps/bench/generated/rollout_bench_cases.hpp 2000
//
// The coarse policy is the committed Table I table (tables/generated), through lib/table.
// Cases: random continuous states in the grid (exact BAM32 headings, speeds 0..12 m/s, a
// quarter of them steady, the rest accelerating at up to +-1 m/s^2, so that over the 20-step
// acceleration horizon many reach 0 or the table's top speed), then one in ten adversarial:
// grid edge and just outside it, speeds at, between and beyond the table (12, 14, 20 m/s,
// negative), headings at the wrap (-pi, just below +pi) and on the half-index rounding
// boundaries, accelerations beyond the clamp (+-12 m/s^2), ones that reach a speed limit
// within a few steps (+-2 m/s^2), one LSB and none.
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <limits>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "gen/gen_support.hpp"
#include "mdptrack/fixed/angle.hpp"
#include "mdptrack/model/model_params.hpp"
#include "mdptrack/refine/result_checksum.hpp"
#include "mdptrack/refine/rollout.hpp"
#include "mdptrack/table/policy_table.hpp"
#include "reference/rollout_reference.hpp"

namespace mdptrack::gen {
namespace {

int WriteRolloutCases(const BenchCaseSetup& setup, const char* out_path) {
  const auto& [samples, view, params] = setup;
  const refine::RolloutConfig config = refine::DefaultRolloutConfig(params);
  refine::RolloutRefiner rollout;
  if (rollout.Init(params, config) != refine::RolloutStatus::kOk) {
    std::fprintf(stderr, "rollout_bench_gen: rollout init failed\n");
    return 1;
  }
  const refine::CoarseLookup lookup{&table::ActionOf, &view};
  const auto ref_lookup = ReferenceLookup(view);

  GridDraws draws(params, 2027);
  auto& [half_m, rng, pos, speed, heading] = draws;
  std::uniform_int_distribution<int32_t> bam(std::numeric_limits<int32_t>::min(),
                                             std::numeric_limits<int32_t>::max());
  const auto q16 = Q16;
  // BAM32 per heading index (heading_count divides 2^32: RolloutRefiner::Init checks it).
  const int64_t bam_per_index = (int64_t{1} << 32) / params.heading_count;
  const auto index_bam = [bam_per_index](int64_t k2) {  // k2 = twice the (half-)index.
    return static_cast<int32_t>(
        static_cast<uint32_t>(static_cast<uint64_t>(k2 * bam_per_index / 2)));
  };
  // Accelerations draw from their own stream, so the states stay those of the other fields.
  std::mt19937 accel_rng(2028);
  std::uniform_real_distribution<double> accel(-1.0, 1.0);
  std::vector<refine::RolloutInput> inputs;
  const int adversarial = samples / 10;
  for (int i = 0; i < samples - adversarial; ++i) {
    const int32_t a = (i % 4 == 0) ? 0 : q16(accel(accel_rng));
    // Each field is drawn in its own statement: the argument order of a call is unspecified.
    const int32_t x = q16(pos(rng));
    const int32_t y = q16(pos(rng));
    const int32_t theta = bam(rng);
    const int32_t v = q16(speed(rng));
    inputs.push_back(
        refine::RolloutInputFromTargetFrame(x, y, fixed::Angle::FromBam32(theta), v, a, params));
  }
  const int32_t edge_vertex = q16(half_m);
  const int32_t outside = q16(half_m + params.cell_mm / 2000.0);
  for (int i = 0; i < adversarial; ++i) {
    const int32_t x = (i % 3 == 0) ? edge_vertex : (i % 3 == 1 ? -outside : q16(pos(rng)));
    const int32_t y = (i % 2 == 0) ? -edge_vertex : q16(pos(rng));
    int32_t theta = 0;
    switch (i % 5) {
      case 0:
        theta = std::numeric_limits<int32_t>::min();
        break;  // -pi.
      case 1:
        theta = std::numeric_limits<int32_t>::max();
        break;  // Just below +pi.
      case 2:
        theta = index_bam(2 * heading(rng) + 1);
        break;  // Half-index boundary.
      case 3:
        theta = index_bam(2 * heading(rng));
        break;  // Exactly on an index.
      default:
        theta = bam(rng);
        break;
    }
    int32_t v = q16(speed(rng));
    switch (i % 7) {
      case 0:
        v = 12 << 16;
        break;
      case 1:
        v = 14 << 16;
        break;
      case 2:
        v = 20 << 16;
        break;
      case 3:
        v = -(1 << 16);
        break;
      default:
        break;
    }
    int32_t a = q16(accel(accel_rng));
    switch (i % 6) {
      case 0:
        a = 12 << 16;  // Beyond +kMaxRolloutAccelQ16: clamped.
        break;
      case 1:
        a = -(12 << 16);
        break;
      case 2:
        a = 2 << 16;  // Reaches the table's top speed within a few steps.
        break;
      case 3:
        a = -(2 << 16);  // Reaches 0 within a few steps.
        break;
      case 4:
        a = (i % 12 == 4) ? 1 : 0;  // One LSB, or steady.
        break;
      default:
        break;
    }
    inputs.push_back(
        refine::RolloutInputFromTargetFrame(x, y, fixed::Angle::FromBam32(theta), v, a, params));
  }

  std::ofstream out(out_path);
  WriteBenchCasesHeader(out, "rollout_bench_gen", "rollout_bench_cases.hpp", samples, view);
  out << "// lib/refine RolloutRefiner, DefaultRolloutConfig(Table1Params()).\n"
      << "#pragma once\n#include <cstdint>\n\nnamespace refine_bench {\n\n"
      << "struct RolloutCase {\n  int32_t x_q16, y_q16, theta_bam32, speed_q16, accel_q16;\n"
      << "  // host_tools/reference rollout reference; lib/refine on the host; its checksum.\n"
      << "  int8_t double_action;\n  int8_t fixed_action;\n  uint32_t fixed_checksum;\n};\n\n"
      << "inline constexpr RolloutCase kRolloutCases[] = {\n";
  int agree = 0;
  int refined = 0;
  for (const refine::RolloutInput& in : inputs) {
    const refine::RolloutResult fx = rollout.Decide(in, lookup);
    const auto db =
        reference::RolloutReference(params, config, reference::FromFixed(in), ref_lookup);
    if (db.action == fx.action) ++agree;
    if (fx.status == refine::RolloutStatus::kOk) ++refined;
    out << "    {" << in.x_q16 << ", " << in.y_q16 << ", " << in.theta.raw_bam32() << ", "
        << in.speed_q16 << ", " << in.accel_q16 << ", " << db.action << ", " << fx.action << ", "
        << refine::RolloutChecksum(fx) << "U},\n";
  }
  out << "};\n\n}  // namespace refine_bench\n";
  if (!out) {
    std::fprintf(stderr, "rollout_bench_gen: write to %s failed\n", out_path);
    return 1;
  }
  std::printf(
      "rollout_bench_gen: %zu cases (%d with rollouts), host fixed vs double agreement %d\n",
      inputs.size(), refined, agree);
  return 0;
}

}  // namespace
}  // namespace mdptrack::gen

int main(int argc, char** argv) {
  return mdptrack::gen::RunBenchCaseGen(argc, argv, "rollout_bench_gen",
                                        &mdptrack::gen::WriteRolloutCases);
}
