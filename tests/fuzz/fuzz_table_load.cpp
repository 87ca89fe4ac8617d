// libFuzzer target: table::Load on arbitrary bytes, then lookups on whatever loads.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <memory>

#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  // Exact-size heap copy: reading one byte past the end is an ASan error.
  auto copy = std::make_unique<uint8_t[]>(size == 0 ? 1 : size);
  if (size != 0) std::memcpy(copy.get(), data, size);
  mdptrack::table::TableView view;
  const auto status = mdptrack::table::Load(std::span<const uint8_t>(copy.get(), size), &view);
  if (status == mdptrack::table::TableStatus::kOk) {
    (void)mdptrack::fuzz::ExerciseLookups(
        view, std::span<const uint8_t>(copy.get(), size > 64 ? 64 : size));
  } else if (view.run_data != nullptr) {
    __builtin_trap();  // a refused blob must leave the view empty
  }
  return 0;
}
