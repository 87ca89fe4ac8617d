// Firmware benchmark of lib/table's decoder on the committed default set (table_wind): instructions
// per Action() over a large pseudo-random sample of states (QEMU -icount), plus the one-time Load.
// Prints `key: value` lines: lookup_insn_mean (two decimals), lookup_insn_max, ...
#include <cstdint>

#include "mdptrack/model/model_params.hpp"
#include "mdptrack/platform/platform.hpp"
#include "mdptrack/table/policy_table.hpp"
#include "table_wind.hpp"

namespace platform = mdptrack::platform;
namespace table = mdptrack::table;

namespace {

constexpr uint32_t kSamples = 50000;

uint32_t NextRandom(uint32_t* state) {
  *state = *state * 1664525U + 1013904223U;
  return *state >> 8;
}

}  // namespace

int main() {
  table::TableView view;
  platform::InsnCounterStart();
  const table::TableStatus status =
      table::Load(mdptrack::tables::TableWindBlob(),
                  mdptrack::model::ModelHash(mdptrack::model::TableWindParams()), &view);
  const uint64_t load_insn = platform::InsnCounterElapsed();
  if (status != table::TableStatus::kOk) {
    platform::Write("table load failed: ");
    platform::WriteLine(table::StatusName(status));
    return 1;
  }
  platform::InsnCounterStart();
  const uint64_t overhead = platform::InsnCounterElapsed();

  uint32_t rng = 0x12345678U;
  uint64_t total = 0;
  uint64_t max = 0;
  int32_t checksum = 0;
  for (uint32_t i = 0; i < kSamples; ++i) {
    const auto s = static_cast<int32_t>(NextRandom(&rng) % static_cast<uint32_t>(view.speed_count));
    const auto ix = static_cast<int32_t>(NextRandom(&rng) % static_cast<uint32_t>(view.grid_x));
    const auto iy = static_cast<int32_t>(NextRandom(&rng) % static_cast<uint32_t>(view.grid_y));
    const auto k =
        static_cast<int32_t>(NextRandom(&rng) % static_cast<uint32_t>(view.heading_count));
    platform::InsnCounterStart();
    const int8_t a = table::Action(view, s, ix, iy, k);
    const uint64_t n = platform::InsnCounterElapsed();
    const uint64_t insn = n > overhead ? n - overhead : 0;
    total += insn;
    max = insn > max ? insn : max;
    checksum += a;
  }
  platform::WriteKeyValue("table_wind_bytes", static_cast<int64_t>(view.total_bytes));
  platform::WriteKeyValue("lookup_samples", kSamples);
  platform::WriteKeyValueX100("lookup_insn_mean", (total * 100U + kSamples / 2U) / kSamples);
  platform::WriteKeyValue("lookup_insn_max", static_cast<int64_t>(max));
  platform::WriteKeyValue("lookup_counter_overhead_insn", static_cast<int64_t>(overhead));
  platform::WriteKeyValue("table_load_insn", static_cast<int64_t>(load_insn));
  platform::WriteKeyValue("lookup_action_checksum", checksum);
  return 0;
}
