// libFuzzer target: crafted tables that pass every CRC and the model hash. The input is a list of
// (offset u16, xor u8) mutations applied to a valid small table; the CRCs and hash are then
// repaired, so the structural checks of Load and the decoder of Action see the damage.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <memory>
#include <vector>

#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::vector<uint8_t> blob = mdptrack::fuzz::SmallTableBlob();
  for (size_t i = 0; i + 3 <= size; i += 3) {
    const size_t at =
        (static_cast<size_t>(data[i]) | (static_cast<size_t>(data[i + 1]) << 8)) % blob.size();
    blob[at] = static_cast<uint8_t>(blob[at] ^ data[i + 2]);
  }
  mdptrack::fuzz::RepairHashAndCrcs(&blob);
  auto copy = std::make_unique<uint8_t[]>(blob.size());
  std::memcpy(copy.get(), blob.data(), blob.size());
  mdptrack::table::TableView view;
  const auto status =
      mdptrack::table::Load(std::span<const uint8_t>(copy.get(), blob.size()), &view);
  if (status != mdptrack::table::TableStatus::kOk) return 0;
  const int32_t limit = (view.action_count - 1) / 2;
  for (int32_t s = 0; s < view.speed_count; ++s) {
    for (int32_t k = 0; k < view.heading_count; ++k) {
      for (int32_t iy = 0; iy < view.grid_y; ++iy) {
        for (int32_t ix = 0; ix < view.grid_x; ++ix) {
          const int8_t a = mdptrack::table::Action(view, s, ix, iy, k);
          if (a < -limit || a > limit) __builtin_trap();
        }
      }
    }
  }
  return 0;
}
