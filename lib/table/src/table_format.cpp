#include "mdptrack/table/table_format.hpp"

#include "mdptrack/table/crc32.hpp"

namespace mdptrack::table {
namespace {

// ModelParams fields in declaration order, as pointers for one read and one write loop.
template <typename Params, typename Int>
void ParamFields(Params& p, Int* fields[offsets::kModelParamsWords]) {
  Int* scalars[13] = {
      &p.uav_speed_mm_s,    &p.min_turn_radius_mm, &p.step_ms,          &p.heading_count,
      &p.action_count,      &p.grid_vertices_x,    &p.grid_vertices_y,  &p.cell_mm,
      &p.c_max_mm,          &p.discount_ppm,       &p.heading_keep_ppm, &p.distance_epsilon_um,
      &p.target_speed_count};
  for (uint32_t i = 0; i < 13U; ++i) fields[i] = scalars[i];
  for (uint32_t i = 0; i < static_cast<uint32_t>(model::kMaxTargetSpeeds); ++i) {
    fields[13U + i] = &p.target_speed_mm_s[i];
  }
}

}  // namespace

bool ParseHeader(std::span<const uint8_t> bytes, TableHeader* out) {
  if (bytes.size() < kHeaderBytes || out == nullptr) return false;
  const uint8_t* b = bytes.data();
  TableHeader h{};
  h.magic = LoadU32(b + offsets::kMagic);
  h.version = LoadU32(b + offsets::kVersion);
  h.header_bytes = LoadU32(b + offsets::kHeaderBytes);
  h.total_bytes = LoadU32(b + offsets::kTotalBytes);
  h.header_crc = LoadU32(b + offsets::kHeaderCrc);
  h.payload_crc = LoadU32(b + offsets::kPayloadCrc);
  h.model_hash = static_cast<uint64_t>(LoadU32(b + offsets::kModelHash)) |
                 (static_cast<uint64_t>(LoadU32(b + offsets::kModelHash + 4)) << 32);
  h.speed_count = LoadU32(b + offsets::kSpeedCount);
  h.heading_count = LoadU32(b + offsets::kHeadingCount);
  h.action_count = LoadU32(b + offsets::kActionCount);
  h.grid_x = LoadU32(b + offsets::kGridX);
  h.grid_y = LoadU32(b + offsets::kGridY);
  h.folded_rows = LoadU32(b + offsets::kFoldedRows);
  h.count_bits = LoadU32(b + offsets::kCountBits);
  h.start_bits = LoadU32(b + offsets::kStartBits);
  h.action_bits = LoadU32(b + offsets::kActionBits);
  h.step_bits = LoadU32(b + offsets::kStepBits);
  h.flags = LoadU32(b + offsets::kFlags);
  for (int s = 0; s < kSectionCount; ++s) {
    const uint32_t at = offsets::kSections + 8U * static_cast<uint32_t>(s);
    h.sections[s].offset = LoadU32(b + at);
    h.sections[s].size = LoadU32(b + at + 4U);
  }
  int32_t* fields[offsets::kModelParamsWords];
  ParamFields(h.params, fields);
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
  StoreU32(b + offsets::kMagic, h.magic);
  StoreU32(b + offsets::kVersion, h.version);
  StoreU32(b + offsets::kHeaderBytes, h.header_bytes);
  StoreU32(b + offsets::kTotalBytes, h.total_bytes);
  StoreU32(b + offsets::kHeaderCrc, h.header_crc);
  StoreU32(b + offsets::kPayloadCrc, h.payload_crc);
  StoreU32(b + offsets::kModelHash, static_cast<uint32_t>(h.model_hash));
  StoreU32(b + offsets::kModelHash + 4, static_cast<uint32_t>(h.model_hash >> 32));
  StoreU32(b + offsets::kSpeedCount, h.speed_count);
  StoreU32(b + offsets::kHeadingCount, h.heading_count);
  StoreU32(b + offsets::kActionCount, h.action_count);
  StoreU32(b + offsets::kGridX, h.grid_x);
  StoreU32(b + offsets::kGridY, h.grid_y);
  StoreU32(b + offsets::kFoldedRows, h.folded_rows);
  StoreU32(b + offsets::kCountBits, h.count_bits);
  StoreU32(b + offsets::kStartBits, h.start_bits);
  StoreU32(b + offsets::kActionBits, h.action_bits);
  StoreU32(b + offsets::kStepBits, h.step_bits);
  StoreU32(b + offsets::kFlags, h.flags);
  for (int s = 0; s < kSectionCount; ++s) {
    const uint32_t at = offsets::kSections + 8U * static_cast<uint32_t>(s);
    StoreU32(b + at, h.sections[s].offset);
    StoreU32(b + at + 4U, h.sections[s].size);
  }
  model::ModelParams p = h.params;
  int32_t* fields[offsets::kModelParamsWords];
  ParamFields(p, fields);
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
