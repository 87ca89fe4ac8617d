#include "mdptrack/table/table_format.hpp"

#include "mdptrack/table/crc32.hpp"

namespace mdptrack::table {
namespace {

// The header's uint32_t fields and their offsets, for one read and one write loop.
struct WordField {
  uint32_t offset;
  uint32_t TableHeader::*member;
};
constexpr WordField kWordFields[] = {
    {offsets::kMagic, &TableHeader::magic},
    {offsets::kVersion, &TableHeader::version},
    {offsets::kHeaderBytes, &TableHeader::header_bytes},
    {offsets::kTotalBytes, &TableHeader::total_bytes},
    {offsets::kHeaderCrc, &TableHeader::header_crc},
    {offsets::kPayloadCrc, &TableHeader::payload_crc},
    {offsets::kSpeedCount, &TableHeader::speed_count},
    {offsets::kHeadingCount, &TableHeader::heading_count},
    {offsets::kActionCount, &TableHeader::action_count},
    {offsets::kGridX, &TableHeader::grid_x},
    {offsets::kGridY, &TableHeader::grid_y},
    {offsets::kFoldedRows, &TableHeader::folded_rows},
    {offsets::kCountBits, &TableHeader::count_bits},
    {offsets::kStartBits, &TableHeader::start_bits},
    {offsets::kActionBits, &TableHeader::action_bits},
    {offsets::kStepBits, &TableHeader::step_bits},
    {offsets::kFlags, &TableHeader::flags},
};

}  // namespace

bool ParseHeader(std::span<const uint8_t> bytes, TableHeader* out) {
  if (bytes.size() < kHeaderBytes || out == nullptr) return false;
  const uint8_t* b = bytes.data();
  TableHeader h{};
  for (const WordField& f : kWordFields) h.*f.member = LoadU32(b + f.offset);
  h.model_hash = static_cast<uint64_t>(LoadU32(b + offsets::kModelHash)) |
                 (static_cast<uint64_t>(LoadU32(b + offsets::kModelHash + 4)) << 32);
  for (int s = 0; s < kSectionCount; ++s) {
    const uint32_t at = offsets::kSections + 8U * static_cast<uint32_t>(s);
    h.sections[s].offset = LoadU32(b + at);
    h.sections[s].size = LoadU32(b + at + 4U);
  }
  int32_t* fields[offsets::kModelParamsWords];
  model::ParamFields(h.params, fields);
  for (uint32_t i = 0; i < offsets::kModelParamsWords; ++i) {
    *fields[i] = static_cast<int32_t>(LoadU32(b + offsets::kModelParams + 4U * i));
  }
  *out = h;
  return true;
}

bool SerializeHeader(const TableHeader& h, std::span<uint8_t> bytes) {
  if (bytes.size() < kHeaderBytes) return false;
  uint8_t* b = bytes.data();
  for (uint32_t i = 0; i < kHeaderBytes; ++i) b[i] = 0;
  for (const WordField& f : kWordFields) StoreU32(b + f.offset, h.*f.member);
  StoreU32(b + offsets::kModelHash, static_cast<uint32_t>(h.model_hash));
  StoreU32(b + offsets::kModelHash + 4, static_cast<uint32_t>(h.model_hash >> 32));
  for (int s = 0; s < kSectionCount; ++s) {
    const uint32_t at = offsets::kSections + 8U * static_cast<uint32_t>(s);
    StoreU32(b + at, h.sections[s].offset);
    StoreU32(b + at + 4U, h.sections[s].size);
  }
  model::ModelParams p = h.params;
  int32_t* fields[offsets::kModelParamsWords];
  model::ParamFields(p, fields);
  for (uint32_t i = 0; i < offsets::kModelParamsWords; ++i) {
    StoreU32(b + offsets::kModelParams + 4U * i, static_cast<uint32_t>(*fields[i]));
  }
  return true;
}

uint32_t HeaderCrc(std::span<const uint8_t> bytes) {
  if (bytes.size() < kHeaderBytes) return 0;
  uint32_t c = Crc32Update(kCrc32Init, bytes.subspan(0, offsets::kHeaderCrc));
  c = Crc32Update(c,
                  bytes.subspan(offsets::kHeaderCrc + 4U, kHeaderBytes - offsets::kHeaderCrc - 4U));
  return Crc32Final(c);
}

}  // namespace mdptrack::table
