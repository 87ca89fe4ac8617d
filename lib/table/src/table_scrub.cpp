#include "mdptrack/table/table_scrub.hpp"

#include <span>

#include "mdptrack/table/crc32.hpp"
#include "mdptrack/table/table_format.hpp"

namespace mdptrack::table {

const char* ScrubStatusName(ScrubStatus status) {
  switch (status) {
    case ScrubStatus::kInProgress:
      return "in_progress";
    case ScrubStatus::kPassOk:
      return "pass_ok";
    case ScrubStatus::kCorrupt:
      return "corrupt";
    case ScrubStatus::kNotBound:
      return "not_bound";
  }
  return "unknown";
}

void TableScrub::Bind(const TableView& view) {
  *this = TableScrub{};
  if (view.blob == nullptr || view.total_bytes < kHeaderBytes) return;
  blob_ = view.blob;
  total_bytes_ = view.total_bytes;
  header_crc_ = view.header_crc;
  payload_crc_ = view.payload_crc;
  header_state_ = kCrc32Init;
  payload_state_ = kCrc32Init;
}

ScrubStatus TableScrub::Step(uint32_t max_bytes) {
  if (blob_ == nullptr) return ScrubStatus::kNotBound;
  if (position_ == total_bytes_) {  // the previous call ended a pass: start the next
    position_ = 0;
    header_state_ = kCrc32Init;
    payload_state_ = kCrc32Init;
  }
  uint32_t budget = max_bytes;
  // The header's CRC covers [0, kHeaderCrc) and [kHeaderCrc + 4, kHeaderBytes): the field
  // itself is compared on its own at the end. Three ranges, each taken in budget-sized bites.
  const uint32_t ranges[3][2] = {{0U, offsets::kHeaderCrc},
                                 {offsets::kHeaderCrc + 4U, kHeaderBytes},
                                 {kHeaderBytes, total_bytes_}};
  for (const auto& range : ranges) {  // 3 iterations
    if (budget == 0U) break;
    if (position_ < range[0]) position_ = range[0];  // skip the header CRC field
    if (position_ >= range[1]) continue;
    const uint32_t take = range[1] - position_ < budget ? range[1] - position_ : budget;
    const std::span<const uint8_t> bytes(blob_ + position_, take);
    if (range[0] == kHeaderBytes) {
      payload_state_ = Crc32Update(payload_state_, bytes);
    } else {
      header_state_ = Crc32Update(header_state_, bytes);
    }
    position_ += take;
    budget -= take;
  }
  if (position_ < total_bytes_) return ScrubStatus::kInProgress;
  ++passes_;
  const bool match = Crc32Final(header_state_) == header_crc_ &&
                     Crc32Final(payload_state_) == payload_crc_ &&
                     LoadU32(blob_ + offsets::kHeaderCrc) == header_crc_ &&
                     LoadU32(blob_ + offsets::kPayloadCrc) == payload_crc_;
  if (match) return ScrubStatus::kPassOk;
  ++corrupt_passes_;
  return ScrubStatus::kCorrupt;
}

}  // namespace mdptrack::table
