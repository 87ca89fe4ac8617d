#include "mdptrack/table/policy_table.hpp"

#include "mdptrack/table/crc32.hpp"

namespace mdptrack::table {
namespace {

// SWAR population count (Cortex-M4 has no popcount instruction): 12 data operations.
__attribute__((always_inline)) constexpr uint32_t Popcount(uint32_t x) {
  x = x - ((x >> 1) & 0x55555555U);
  x = (x & 0x33333333U) + ((x >> 2) & 0x33333333U);
  x = (x + (x >> 4)) & 0x0F0F0F0FU;
  return (x * 0x01010101U) >> 24;
}

// Sum of the 8 nibbles of x (each <= 15, sum <= 120 fits the top byte).
__attribute__((always_inline)) constexpr uint32_t NibbleSum(uint32_t x) {
  x = (x & 0x0F0F0F0FU) + ((x >> 4) & 0x0F0F0F0FU);
  return (x * 0x01010101U) >> 24;
}

// Sum of the 4 bytes of x (<= 1020, fits the top half-word).
__attribute__((always_inline)) constexpr uint32_t ByteSum(uint32_t x) {
  x = (x & 0x00FF00FFU) + ((x >> 8) & 0x00FF00FFU);
  return (x * 0x00010001U) >> 16;
}

// Run-count field j of a slice record (runs - 1).
__attribute__((always_inline)) inline uint32_t CountField(const uint8_t* counts, uint32_t j,
                                                          uint32_t count_bits) {
  if (count_bits == 4U) return (uint32_t{counts[j >> 1]} >> ((j & 1U) * 4U)) & 0xFU;
  return counts[j];
}

// Sum of the first n run-count fields; n < kMaxFoldedRows. Reads whole words, so up to 3 bytes
// past the count area: covered by the following run bits or the run-data padding.
__attribute__((always_inline)) inline uint32_t CountFieldSum(const uint8_t* counts, uint32_t n,
                                                             uint32_t count_bits) {
  uint32_t sum = 0;
  if (count_bits == 4U) {
    for (; n >= 8U; n -= 8U, counts += 4) sum += NibbleSum(LoadU32(counts));  // <= 3 words
    if (n != 0U) sum += NibbleSum(LoadU32(counts) & ((1U << (4U * n)) - 1U));
  } else {
    for (; n >= 4U; n -= 4U, counts += 4) sum += ByteSum(LoadU32(counts));  // <= 7 words
    if (n != 0U) sum += ByteSum(LoadU32(counts) & ((1U << (8U * n)) - 1U));
  }
  return sum;
}

// `bits` (<= 25) bits of an LSB-first stream from bit position `pos`.
__attribute__((always_inline)) inline uint32_t ReadBits(const uint8_t* data, uint32_t pos,
                                                        uint32_t bits) {
  return (LoadU32(data + (pos >> 3)) >> (pos & 7U)) & ((1U << bits) - 1U);
}

// The action code of a run from the previous run's code and its step (see table_format.hpp).
__attribute__((always_inline)) constexpr uint32_t NextCode(uint32_t previous, uint32_t step,
                                                           uint32_t action_count) {
  const uint32_t code = previous + 1U + step;
  return code >= action_count ? code - action_count : code;
}

constexpr bool SectionInRange(const SectionExtent& s, uint32_t total_bytes) {
  return s.offset >= kHeaderBytes && s.offset <= total_bytes && s.size <= total_bytes - s.offset;
}

TableStatus CheckHeader(std::span<const uint8_t> blob, TableHeader* h) {
  if (blob.size() < kHeaderBytes || !ParseHeader(blob, h)) return TableStatus::kTooSmall;
  if (h->magic != kMagic) return TableStatus::kBadMagic;
  if (h->version != kFormatVersion) return TableStatus::kBadVersion;
  if (h->header_bytes != kHeaderBytes) return TableStatus::kBadHeaderSize;
  if (h->total_bytes != blob.size()) return TableStatus::kBadTotalSize;
  if (HeaderCrc(blob) != h->header_crc) return TableStatus::kBadHeaderCrc;
  if (Crc32(blob.subspan(kHeaderBytes)) != h->payload_crc) return TableStatus::kBadPayloadCrc;
  for (uint32_t i = offsets::kReservedBegin; i < kHeaderBytes; ++i) {
    if (blob[i] != 0U) return TableStatus::kBadHeaderSize;
  }
  if (model::Validate(h->params) != model::ModelStatus::kOk) return TableStatus::kBadModel;
  if (model::ModelHash(h->params) != h->model_hash) return TableStatus::kBadModelHash;
  const model::ModelParams& p = h->params;
  if (h->speed_count != static_cast<uint32_t>(p.target_speed_count) ||
      h->heading_count != static_cast<uint32_t>(p.heading_count) ||
      h->action_count != static_cast<uint32_t>(p.action_count) ||
      h->grid_x != static_cast<uint32_t>(p.grid_vertices_x) ||
      h->grid_y != static_cast<uint32_t>(p.grid_vertices_y) ||
      h->grid_x > static_cast<uint32_t>(kMaxGridX) || h->folded_rows != FoldedRows(h->grid_y) ||
      h->folded_rows > static_cast<uint32_t>(kMaxFoldedRows) ||
      (h->count_bits != 4U && h->count_bits != 8U) || h->start_bits != BitWidth(h->grid_x - 1U) ||
      h->action_bits != BitWidth(h->action_count - 1U) ||
      h->step_bits != StepBits(h->action_count) || h->flags != kFlagMirrorFolded) {
    return TableStatus::kBadGeometry;
  }
  const uint32_t slices = h->speed_count * h->heading_count;
  const uint32_t expected[kSectionCount] = {4U * slices, 4U * h->speed_count, 2U * slices, 0U};
  for (int s = 0; s < kSectionCount; ++s) {
    const SectionExtent& e = h->sections[s];
    if (!SectionInRange(e, h->total_bytes)) return TableStatus::kBadSection;
    if (s != static_cast<int>(Section::kRunData) && e.size != expected[s]) {
      return TableStatus::kBadSection;
    }
  }
  if (h->sections[static_cast<int>(Section::kRunData)].size < kReadPadBytes) {
    return TableStatus::kBadSection;
  }
  return TableStatus::kOk;
}

// Walks every slice record: bitmaps, offsets, run counts, run starts and action codes. After
// this, Action() reads only inside the run-data section.
TableStatus CheckRecords(const TableView& t) {
  const uint32_t rows = FoldedRows(static_cast<uint32_t>(t.grid_y));
  const uint32_t limit = t.run_data_bytes - kReadPadBytes;  // last record byte + 1
  for (uint32_t i = limit; i < t.run_data_bytes; ++i) {
    if (t.run_data[i] != 0U) return TableStatus::kBadSliceMap;
  }
  const auto gx = static_cast<uint32_t>(t.grid_x);
  const auto actions = static_cast<uint32_t>(t.action_count);
  for (int32_t s = 0; s < t.speed_count; ++s) {
    const uint32_t base = LoadU32(t.speed_bases + 4 * s);
    if (base > limit) return TableStatus::kBadSliceMap;
    for (int32_t k = 0; k < t.heading_count; ++k) {
      const auto slice = static_cast<uint32_t>(s * t.heading_count + k);
      const uint32_t bitmap = LoadU32(t.row_bitmaps + 4U * slice);
      if ((bitmap & 1U) == 0U || (rows < 32U && (bitmap >> rows) != 0U)) {
        return TableStatus::kBadSliceMap;
      }
      const uint32_t off = LoadU16(t.slice_offsets + 2U * slice);
      if (off > limit - base) return TableStatus::kBadSliceMap;
      const uint32_t literal = Popcount(bitmap);
      const uint32_t count_bytes = (literal * t.count_bits + 7U) >> 3;
      const uint32_t room = limit - base - off;
      if (count_bytes > room) return TableStatus::kBadSliceMap;
      const uint8_t* rec = t.run_data + base + off;
      uint32_t bits = 0;
      for (uint32_t j = 0; j < literal; ++j) {
        const uint32_t runs = CountField(rec, j, t.count_bits) + 1U;
        if (runs > gx) return TableStatus::kBadRowData;
        bits += t.action_bits + (runs - 1U) * (t.start_bits + t.step_bits);
      }
      if ((bits + 7U) >> 3 > room - count_bytes) return TableStatus::kBadRowData;
      const uint8_t* stream = rec + count_bytes;
      uint32_t pos = 0;
      for (uint32_t j = 0; j < literal; ++j) {  // <= 32 rows of <= grid_x runs
        const uint32_t runs = CountField(rec, j, t.count_bits) + 1U;
        uint32_t code = ReadBits(stream, pos, t.action_bits);
        if (code >= actions) return TableStatus::kBadRowData;
        pos += t.action_bits;
        uint32_t previous_start = 0;
        for (uint32_t i = 1; i < runs; ++i) {
          const uint32_t start = ReadBits(stream, pos, t.start_bits);
          const uint32_t step = ReadBits(stream, pos + t.start_bits, t.step_bits);
          if (start <= previous_start || start >= gx || step + 2U > actions) {
            return TableStatus::kBadRowData;
          }
          code = NextCode(code, step, actions);
          previous_start = start;
          pos += t.start_bits + t.step_bits;
        }
      }
    }
  }
  return TableStatus::kOk;
}

}  // namespace

const char* StatusName(TableStatus status) {
  switch (status) {
    case TableStatus::kOk:
      return "ok";
    case TableStatus::kTooSmall:
      return "too_small";
    case TableStatus::kBadMagic:
      return "bad_magic";
    case TableStatus::kBadVersion:
      return "bad_version";
    case TableStatus::kBadHeaderSize:
      return "bad_header_size";
    case TableStatus::kBadTotalSize:
      return "bad_total_size";
    case TableStatus::kBadHeaderCrc:
      return "bad_header_crc";
    case TableStatus::kBadPayloadCrc:
      return "bad_payload_crc";
    case TableStatus::kBadModel:
      return "bad_model";
    case TableStatus::kBadModelHash:
      return "bad_model_hash";
    case TableStatus::kForeignModel:
      return "foreign_model";
    case TableStatus::kBadGeometry:
      return "bad_geometry";
    case TableStatus::kBadSection:
      return "bad_section";
    case TableStatus::kBadSliceMap:
      return "bad_slice_map";
    case TableStatus::kBadRowData:
      return "bad_row_data";
  }
  return "unknown";
}

TableStatus Load(std::span<const uint8_t> blob, TableView* out) {
  if (out == nullptr) return TableStatus::kTooSmall;
  *out = TableView{};
  TableHeader h{};
  const TableStatus header_status = CheckHeader(blob, &h);
  if (header_status != TableStatus::kOk) return header_status;
  TableView t{};
  const uint8_t* b = blob.data();
  t.row_bitmaps = b + h.sections[static_cast<int>(Section::kRowBitmaps)].offset;
  t.speed_bases = b + h.sections[static_cast<int>(Section::kSpeedBases)].offset;
  t.slice_offsets = b + h.sections[static_cast<int>(Section::kSliceOffsets)].offset;
  t.run_data = b + h.sections[static_cast<int>(Section::kRunData)].offset;
  t.run_data_bytes = h.sections[static_cast<int>(Section::kRunData)].size;
  t.speed_count = static_cast<int32_t>(h.speed_count);
  t.heading_count = static_cast<int32_t>(h.heading_count);
  t.action_count = static_cast<int32_t>(h.action_count);
  t.grid_x = static_cast<int32_t>(h.grid_x);
  t.grid_y = static_cast<int32_t>(h.grid_y);
  t.count_bits = h.count_bits;
  t.start_bits = h.start_bits;
  t.action_bits = h.action_bits;
  t.step_bits = h.step_bits;
  t.model_hash = h.model_hash;
  for (int s = 0; s < kSectionCount; ++s) t.sections[s] = h.sections[s];
  t.total_bytes = h.total_bytes;
  t.params = h.params;
  const TableStatus record_status = CheckRecords(t);
  if (record_status != TableStatus::kOk) return record_status;
  *out = t;
  return TableStatus::kOk;
}

TableStatus Load(std::span<const uint8_t> blob, uint64_t expected_model_hash, TableView* out) {
  const TableStatus status = Load(blob, out);
  if (status != TableStatus::kOk) return status;
  if (out->model_hash != expected_model_hash) {
    *out = TableView{};
    return TableStatus::kForeignModel;
  }
  return TableStatus::kOk;
}

int8_t Action(const TableView& t, int32_t speed_index, int32_t ix, int32_t iy, int32_t heading) {
  if (t.run_data == nullptr ||
      static_cast<uint32_t>(speed_index) >= static_cast<uint32_t>(t.speed_count) ||
      static_cast<uint32_t>(ix) >= static_cast<uint32_t>(t.grid_x) ||
      static_cast<uint32_t>(iy) >= static_cast<uint32_t>(t.grid_y) ||
      static_cast<uint32_t>(heading) >= static_cast<uint32_t>(t.heading_count)) {
    return 0;
  }
  const int32_t center = (t.grid_y - 1) >> 1;
  const bool mirrored = iy < center;
  if (mirrored) {
    iy = t.grid_y - 1 - iy;
    heading = heading == 0 ? 0 : t.heading_count - heading;
  }
  const auto row = static_cast<uint32_t>(iy - center);  // < kMaxFoldedRows
  const auto slice = static_cast<uint32_t>(speed_index * t.heading_count + heading);
  const uint32_t bitmap = LoadU32(t.row_bitmaps + 4U * slice);
  // Literal rows at or below `row`; bit 0 is set (checked at load), so rank >= 0.
  const uint32_t rank = Popcount(bitmap & (0xFFFFFFFFU >> (31U - row))) - 1U;
  const uint8_t* rec = t.run_data +
                       LoadU32(t.speed_bases + 4U * static_cast<uint32_t>(speed_index)) +
                       LoadU16(t.slice_offsets + 2U * slice);
  const uint32_t cb = t.count_bits;
  const uint32_t runs_before = CountFieldSum(rec, rank, cb) + rank;
  const uint32_t runs = CountField(rec, rank, cb) + 1U;
  const uint8_t* stream = rec + ((Popcount(bitmap) * cb + 7U) >> 3);
  const uint32_t sb = t.start_bits;
  const uint32_t ab = t.action_bits;
  const uint32_t db = t.step_bits;
  uint32_t pos = rank * ab + (runs_before - rank) * (sb + db);
  uint32_t code = ReadBits(stream, pos, ab);
  pos += ab;
  const uint32_t start_mask = (1U << sb) - 1U;
  const auto x = static_cast<uint32_t>(ix);
  const auto actions = static_cast<uint32_t>(t.action_count);
  for (uint32_t i = 1; i < runs; ++i) {  // runs <= grid_x (checked at load)
    const uint32_t run = ReadBits(stream, pos, sb + db);
    if ((run & start_mask) > x) break;
    code = NextCode(code, run >> sb, actions);
    pos += sb + db;
  }
  const int32_t action = static_cast<int32_t>(code) - ((t.action_count - 1) >> 1);
  return static_cast<int8_t>(mirrored ? -action : action);
}

}  // namespace mdptrack::table
