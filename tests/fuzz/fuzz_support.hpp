#pragma once
// Shared helpers of the table fuzz targets: exact-size copies (so ASan sees any over-read) and
// CRC/hash repair (so mutated blobs reach the structural checks and the decoder).
#include <cstdint>
#include <cstring>
#include <memory>
#include <span>
#include <vector>

#include "mdptrack/model/model_params.hpp"
#include "mdptrack/table/crc32.hpp"
#include "mdptrack/table/policy_table.hpp"
#include "mdptrack/table/table_format.hpp"
#include "pack/synthetic_policy.hpp"

namespace mdptrack::fuzz {

/// The small synthetic table the mutating targets start from (links host_tools/pack's encoder
/// and synthetic policy; only the targets that call it need them).
inline const std::vector<uint8_t>& SmallTableBlob() {
  static const std::vector<uint8_t> blob = pack::SyntheticTableBlob(pack::SmallTestParams(), 6);
  return blob;
}

inline void RepairHashAndCrcs(std::vector<uint8_t>* blob) {
  table::TableHeader h{};
  if (!table::ParseHeader(*blob, &h)) return;
  const uint64_t hash = model::ModelHash(h.params);
  table::StoreU32(blob->data() + table::offsets::kModelHash, static_cast<uint32_t>(hash));
  table::StoreU32(blob->data() + table::offsets::kModelHash + 4, static_cast<uint32_t>(hash >> 32));
  const std::span<const uint8_t> all(*blob);
  table::StoreU32(blob->data() + table::offsets::kPayloadCrc,
                  table::Crc32(all.subspan(table::kHeaderBytes)));
  table::StoreU32(blob->data() + table::offsets::kHeaderCrc, table::HeaderCrc(all));
}

// Looks up states spread over the whole table plus the ones named by `picks`; every result must
// be a valid action. Returns the number of lookups.
inline size_t ExerciseLookups(const table::TableView& view, std::span<const uint8_t> picks) {
  const int32_t limit = (view.action_count - 1) / 2;
  size_t n = 0;
  auto check = [&](int32_t s, int32_t ix, int32_t iy, int32_t k) {
    const int8_t a = table::Action(view, s, ix, iy, k);
    if (a < -limit || a > limit) __builtin_trap();
    ++n;
  };
  for (int32_t s = 0; s < view.speed_count; ++s) {
    for (int32_t k = 0; k < view.heading_count; k += 3) {
      for (int32_t iy = 0; iy < view.grid_y; iy += 2) {
        for (int32_t ix = 0; ix < view.grid_x; ix += 5) check(s, ix, iy, k);
      }
    }
  }
  for (size_t i = 0; i + 4 <= picks.size(); i += 4) {
    check(picks[i] % 40 - 4, picks[i + 1] - 8, picks[i + 2] - 8, picks[i + 3] - 8);
  }
  return n;
}

}  // namespace mdptrack::fuzz
