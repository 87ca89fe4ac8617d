// Writes the sample states of the f405 refinement benchmark (firmware/apps/refine_bench) with
// the double reference's action and the host fixed-point result for each, so the firmware can
// report refine_action_agreement_pct (fixed on the MCU vs double) and check that the MCU's
// fixed-point result is bit-identical to the host's.
//
//   refine_bench_gen <out.hpp> [samples]
//
// The coarse policy is the committed Table I table (tables/generated), through lib/table.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "mdptrack/model/model_params.hpp"
#include "mdptrack/refine/corridor.hpp"
#include "mdptrack/table/policy_table.hpp"
#include "reference/corridor_reference.hpp"
#include "refine_bench_checksum.hpp"
#include "table1.hpp"

namespace refine = mdptrack::refine;
namespace reference = mdptrack::reference;
namespace table = mdptrack::table;

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: refine_bench_gen <out.hpp> [samples]\n");
    return 2;
  }
  const int samples = argc > 2 ? std::atoi(argv[2]) : 400;
  const mdptrack::model::ModelParams params = mdptrack::model::Table1Params();
  table::TableView view;
  if (table::Load(mdptrack::tables::Table1Blob(), mdptrack::model::ModelHash(params), &view) !=
      table::TableStatus::kOk) {
    std::fprintf(stderr, "table1 load failed\n");
    return 1;
  }
  static refine::StaticCorridorRefiner<> refiner;
  // The speed gate off: every case runs the full refinement (the worst case is the same).
  refine::CorridorConfig config = refine::DefaultCorridorConfig(params);
  config.refine_max_speed_q16 = 0;
  if (refiner.Init(params, config) != refine::CorridorStatus::kOk) return 1;
  const refine::CoarseLookup lookup{&table::ActionOf, &view};
  const auto ref_lookup = [&view](int32_t s, int32_t ix, int32_t iy, int32_t k) -> int32_t {
    return table::Action(view, s, ix, iy, k);
  };

  // Random states inside the grid, then adversarial ones: grid edge, speeds at and beyond the
  // table, heading wrap.
  std::mt19937 rng(2026);
  const double half_m = (params.grid_vertices_x - 1) / 2 * params.cell_mm / 1000.0;
  std::uniform_real_distribution<double> pos(-half_m, half_m);
  std::uniform_real_distribution<double> speed(0.0, 12.0);
  std::uniform_int_distribution<int32_t> heading(0, params.heading_count - 1);
  std::vector<refine::CorridorInput> inputs;
  const auto q16 = [](double v) { return static_cast<int32_t>(std::lround(v * 65536.0)); };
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

  std::ofstream out(argv[1]);
  out << "// GENERATED FILE, DO NOT EDIT. Made by (host build, host_tools/refine):\n//   "
      << "refine_bench_gen " << argv[1] << " " << samples << "\n"
      << "// from the committed Table I table (model hash 0x" << std::hex
      << mdptrack::model::ModelHash(params) << std::dec << "),\n"
      << "// lib/refine kDefaultCorridorShape, DefaultCorridorConfig(Table1Params()), speed gate "
         "off.\n"
      << "#pragma once\n#include <cstdint>\n\nnamespace refine_bench {\n\n"
      << "struct Case {\n  int32_t x_q16, y_q16, heading_index, speed_q16;\n"
      << "  // host_tools/reference corridor reference; lib/refine on the host; FNV-1a of its "
         "result.\n"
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
        << refine_bench::ResultChecksum(fx) << "U},\n";
  }
  out << "};\n\n}  // namespace refine_bench\n";
  std::printf("refine_bench_gen: %zu cases, host fixed vs double agreement %d\n", inputs.size(),
              agree);
  return 0;
}
