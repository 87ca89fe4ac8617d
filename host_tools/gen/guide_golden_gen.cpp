// Generates firmware/apps/guide/generated/guide_golden.hpp: golden decisions of the guide
// firmware's boot self-test, taken from the committed default set (table_wind) with the host-built
// lib/table. For each target speed, a fixed pseudo-random walk over grid states (64-bit LCG,
// seed 1) keeps the first two states with a non-zero action and the first with action 0.
// Usage: build/host/bin/guide_golden_gen > firmware/apps/guide/generated/guide_golden.hpp
#include <cstdint>
#include <cstdio>
#include <optional>
#include <sstream>

#include "gen/gen_support.hpp"
#include "mdptrack/model/model_params.hpp"
#include "mdptrack/table/policy_table.hpp"

namespace table = mdptrack::table;

int main() {
  const mdptrack::gen::CommittedSet& set = mdptrack::gen::TableWindSet();
  const std::optional<table::TableView> loaded = mdptrack::gen::LoadSet(set, "guide_golden_gen");
  if (!loaded) return 1;
  const table::TableView& view = *loaded;
  std::ostringstream header;
  mdptrack::gen::WriteGeneratedHeader(
      header, "build/host/bin/guide_golden_gen > firmware/apps/guide/generated/guide_golden.hpp",
      "host_tools/gen/guide_golden_gen.cpp", set, view);
  std::fputs(header.str().c_str(), stdout);
  std::printf(
      "#pragma once\n\n#include \"guide_selftest.hpp\"\n\n"
      "namespace mdptrack::guide_fw {\n\n"
      "/// Golden decisions of the boot self-test: {speed_index, ix, iy, heading, action}.\n"
      "inline constexpr GoldenDecision kGoldenDecisions[] = {\n");
  std::uint64_t lcg = 1;
  int written = 0;
  for (int32_t s = 0; s < view.speed_count; ++s) {
    int nonzero = 0;
    int zero = 0;
    for (int tries = 0; tries < 100000 && (nonzero < 2 || zero < 1); ++tries) {
      lcg = lcg * 6364136223846793005ULL + 1442695040888963407ULL;
      const auto pick = [&lcg](int32_t n, int shift) {
        return static_cast<int32_t>((lcg >> shift) % static_cast<uint64_t>(n));
      };
      const int32_t ix = pick(view.grid_x, 16);
      const int32_t iy = pick(view.grid_y, 28);
      const int32_t h = pick(view.heading_count, 40);
      const int8_t a = table::Action(view, s, ix, iy, h);
      if ((a != 0 && nonzero < 2) || (a == 0 && zero < 1)) {
        std::printf("    {%d, %d, %d, %d, %d},\n", s, ix, iy, h, a);
        (a != 0 ? nonzero : zero) += 1;
        ++written;
      }
    }
  }
  std::printf("};\n\n}  // namespace mdptrack::guide_fw\n");
  return written > 0 ? 0 : 1;
}
