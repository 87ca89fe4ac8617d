// Writes the corridor sample states of the f405 refinement benchmark
// (firmware/apps/bench/refine_bench.cpp) with the double reference's action and the host
// fixed-point result for each, so the firmware can report refine_action_agreement_pct (fixed
// on the MCU vs double) and check that the MCU's fixed-point result is bit-identical to the
// host's. The committed file is firmware/apps/bench/generated/refine_bench_cases.hpp:
//
//   build/host/bin/refine_bench_gen firmware/apps/bench/generated/refine_bench_cases.hpp 2000
//
// The coarse policy is the committed Table I table (tables/generated), through lib/table.
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "gen/gen_support.hpp"
#include "mdptrack/model/model_params.hpp"
#include "mdptrack/refine/corridor.hpp"
#include "mdptrack/refine/result_checksum.hpp"
#include "mdptrack/table/policy_table.hpp"
#include "reference/corridor_reference.hpp"

namespace mdptrack::gen {
namespace {

int WriteCorridorCases(const BenchCaseSetup& setup, const char* out_path) {
  const auto& [samples, view, params] = setup;
  static refine::StaticCorridorRefiner<> refiner;
  // The speed gate off: every case runs the full refinement (the worst case is the same).
  refine::CorridorConfig config = refine::DefaultCorridorConfig(params);
  config.refine_max_speed_q16 = 0;
  if (refiner.Init(params, config) != refine::CorridorStatus::kOk) return 1;
  const refine::CoarseLookup lookup{&table::ActionOf, &view};
  const auto ref_lookup = ReferenceLookup(view);

  // Random states inside the grid, then adversarial ones: grid edge, speeds at and beyond the
  // table, heading wrap.
  GridDraws draws(params, 2026);
  auto& [half_m, rng, pos, speed, heading] = draws;
  std::vector<refine::CorridorInput> inputs;
  const auto q16 = Q16;
  const int adversarial = samples / 10;
  for (int i = 0; i < samples - adversarial; ++i) {
    inputs.push_back({q16(pos(rng)), q16(pos(rng)), heading(rng), q16(speed(rng))});
  }
  const int32_t edge = q16(half_m + params.cell_mm / 2000.0);
  for (int i = 0; i < adversarial; ++i) {
    const int32_t x = (i % 3 == 0) ? edge : (i % 3 == 1 ? -edge : q16(pos(rng)));
    const int32_t y = (i % 2 == 0) ? -edge : q16(pos(rng));
    const int32_t k = (i % 4 == 0) ? -1 : (i % 4 == 1 ? 64 + heading(rng) : heading(rng));
    const int32_t v = (i % 5 == 0) ? (12 << 16) : (i % 5 == 1 ? (20 << 16) : q16(speed(rng)));
    inputs.push_back({x, y, k, v});
  }

  std::ofstream out(out_path);
  WriteBenchCasesHeader(out, "refine_bench_gen", "refine_bench_cases.hpp", samples, view);
  out << "// lib/refine kDefaultCorridorShape, DefaultCorridorConfig(Table1Params()), speed gate "
         "off.\n"
      << "#pragma once\n#include <cstdint>\n\nnamespace refine_bench {\n\n"
      << "struct Case {\n  int32_t x_q16, y_q16, heading_index, speed_q16;\n"
      << "  // host_tools/reference twin; lib/refine on the host; FNV-1a of its result.\n"
      << "  int8_t double_action;\n  int8_t fixed_action;\n  uint32_t fixed_checksum;\n};\n\n"
      << "inline constexpr Case kCases[] = {\n";
  int agree = 0;
  for (const refine::CorridorInput& in : inputs) {
    const refine::CorridorResult fx = refiner.Decide(in, lookup);
    const auto db = reference::CorridorReference(params, config, refine::kDefaultCorridorShape,
                                                 reference::FromFixed(in), ref_lookup);
    if (db.action == fx.action) ++agree;
    out << "    {" << in.x_q16 << ", " << in.y_q16 << ", " << in.heading_index << ", "
        << in.speed_q16 << ", " << db.action << ", " << fx.action << ", "
        << refine::ResultChecksum(fx) << "U},\n";
  }
  out << "};\n\n}  // namespace refine_bench\n";
  std::printf("refine_bench_gen: %zu cases, host fixed vs double agreement %d\n", inputs.size(),
              agree);
  return 0;
}

}  // namespace
}  // namespace mdptrack::gen

int main(int argc, char** argv) {
  return mdptrack::gen::RunBenchCaseGen(argc, argv, "refine_bench_gen",
                                        &mdptrack::gen::WriteCorridorCases);
}
