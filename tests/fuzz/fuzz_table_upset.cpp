// libFuzzer target: a valid table whose bytes change AFTER Load (a RAM copy overwritten, a
// flash upset). The input is a list of (offset u16, value u8) writes applied to the loaded,
// exact-size copy without repairing anything; the decoder must still never read outside the
// blob (ASan) and always return an action in range, and the CRC scrub must notice any change.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <memory>
#include <vector>

#include "fuzz_support.hpp"
#include "mdptrack/table/table_scrub.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::vector<uint8_t>& base = mdptrack::fuzz::SmallTableBlob();
  auto copy = std::make_unique<uint8_t[]>(base.size());
  std::memcpy(copy.get(), base.data(), base.size());
  mdptrack::table::TableView view;
  if (mdptrack::table::Load(std::span<const uint8_t>(copy.get(), base.size()), &view) !=
      mdptrack::table::TableStatus::kOk) {
    __builtin_trap();  // the base table is valid
  }
  for (size_t i = 0; i + 3 <= size; i += 3) {
    const size_t at =
        (static_cast<size_t>(data[i]) | (static_cast<size_t>(data[i + 1]) << 8)) % base.size();
    copy[at] = data[i + 2];
  }
  // Changed is the end state: a byte written and written back is no change.
  const bool changed = std::memcmp(copy.get(), base.data(), base.size()) != 0;
  (void)mdptrack::fuzz::ExerciseLookups(view, std::span<const uint8_t>(data, size));
  mdptrack::table::TableScrub scrub;
  scrub.Bind(view);
  mdptrack::table::ScrubStatus status = mdptrack::table::ScrubStatus::kInProgress;
  for (int calls = 0; calls < 100000 && status == mdptrack::table::ScrubStatus::kInProgress;
       ++calls) {
    status = scrub.Step(97);  // an odd budget, so bites straddle the header's CRC field
  }
  // A changed byte can leave both CRCs equal only by a CRC-32 collision: not from <= a few
  // hundred changed bytes on a table this small in practice, and a crash would show it.
  const auto expected =
      changed ? mdptrack::table::ScrubStatus::kCorrupt : mdptrack::table::ScrubStatus::kPassOk;
  if (status != expected) __builtin_trap();
  return 0;
}
