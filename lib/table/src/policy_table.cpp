#include "mdptrack/table/policy_table.hpp"

#include "mdptrack/table/crc32.hpp"

#if defined(__ARM_FEATURE_SIMD32) && __ARM_FEATURE_SIMD32
#include <arm_acle.h>
#endif

namespace mdptrack::table {
namespace {

// Sum of the 4 bytes of x: one USAD8 (sum of absolute differences against 0) where the DSP
// extension is there (Cortex-M4/M7), a SWAR fold elsewhere.
__attribute__((always_inline)) inline uint32_t ByteSum(uint32_t x) {
#if defined(__ARM_FEATURE_SIMD32) && __ARM_FEATURE_SIMD32
  return __usad8(x, 0U);
#else
  x = (x & 0x00FF00FFU) + ((x >> 8) & 0x00FF00FFU);
  return (x * 0x00010001U) >> 16;
#endif
}

__attribute__((always_inline)) inline uint32_t Min(uint32_t a, uint32_t b) { return a < b ? a : b; }

// SWAR population count (Cortex-M4 has no popcount instruction): bits per nibble pair, then
// the byte sum.
__attribute__((always_inline)) inline uint32_t Popcount(uint32_t x) {
  x = x - ((x >> 1) & 0x55555555U);
  x = (x & 0x33333333U) + ((x >> 2) & 0x33333333U);
  return ByteSum((x + (x >> 4)) & 0x0F0F0F0FU);
}

// Sum of the 8 nibbles of x (each <= 15, sum <= 120).
__attribute__((always_inline)) inline uint32_t NibbleSum(uint32_t x) {
  return ByteSum((x & 0x0F0F0F0FU) + ((x >> 4) & 0x0F0F0F0FU));
}

// Run-count field j (runs - 1) of the slice whose run stream starts at `stream`: the counts
// are stored backward, below the stream (see table_format.hpp).
__attribute__((always_inline)) inline uint32_t CountField(const uint8_t* stream, uint32_t j,
                                                          uint32_t count_bits) {
  if (count_bits == 4U) {
    return (uint32_t{*(stream - 1 - (j >> 1))} >> ((~j & 1U) * 4U)) & 0xFU;
  }
  return *(stream - 1 - j);
}

// The runs of the literal rows before row `rank` (< kMaxFoldedRows) beyond one per row, and
// the count field of row `rank` itself, read downward in words from `stream`. Reads up to 3
// bytes below the count area: covered by the previous record or the run-data lead padding.
struct CountPrefix {
  uint32_t extra_runs_before;  // sum of count fields 0 .. rank-1
  uint32_t more_runs;          // count field of row rank: runs - 1
};
__attribute__((always_inline)) inline CountPrefix ReadCounts(const uint8_t* stream, uint32_t rank,
                                                             uint32_t count_bits) {
  const uint8_t* p = stream - 4;
  uint32_t sum = 0;
  if (count_bits == 4U) {
    for (; rank >= 8U; rank -= 8U, p -= 4) sum += NibbleSum(LoadU32(p));  // <= 3 words
    const uint32_t w = LoadU32(p) >> (28U - 4U * rank);
    return {sum + NibbleSum(w >> 4), w & 0xFU};
  }
  for (; rank >= 4U; rank -= 4U, p -= 4) sum += ByteSum(LoadU32(p));  // <= 7 words
  const uint32_t w = LoadU32(p) >> (24U - 8U * rank);
  return {sum + ByteSum(w >> 8), w & 0xFFU};
}

// `bits` (<= 25) bits of an LSB-first stream from bit position `pos`.
__attribute__((always_inline)) inline uint32_t ReadBits(const uint8_t* data, uint32_t pos,
                                                        uint32_t bits) {
  return (LoadU32(data + (pos >> 3)) >> (pos & 7U)) & ((1U << bits) - 1U);
}

constexpr bool SectionInRange(const SectionExtent& s, uint32_t total_bytes) {
  return s.offset >= kHeaderBytes && s.offset <= total_bytes && s.size <= total_bytes - s.offset;
}

TableStatus CheckHeader(std::span<const uint8_t> blob, TableHeader* h) {
  if (!ParseHeader(blob, h)) return TableStatus::kTooSmall;  // shorter than a header
  if (h->magic != kMagic) return TableStatus::kBadMagic;
  if (h->version != kFormatVersion) return TableStatus::kBadVersion;
  if (h->header_bytes != kHeaderBytes) return TableStatus::kBadHeaderSize;
  if (h->total_bytes != blob.size()) return TableStatus::kBadTotalSize;
  if (HeaderCrc(blob) != h->header_crc) return TableStatus::kBadHeaderCrc;
  if (Crc32(blob.subspan(kHeaderBytes)) != h->payload_crc) return TableStatus::kBadPayloadCrc;
  // Format v4 reserves no header bytes (step_bits, its last field, ends the header), so there
  // are none to check here; a version that reserves some must check them zero.
  static_assert(offsets::kReservedBegin == kHeaderBytes);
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
  for (uint32_t i = 0; i < kLeadPadBytes; ++i) {
    if (t.run_data[i] != 0U) return TableStatus::kBadSliceMap;
  }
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
      const uint32_t at = base + off;  // stream start, <= limit
      const uint32_t literal = Popcount(bitmap);
      const uint32_t count_bytes = (literal * t.count_bits + 7U) >> 3;
      if (at < kLeadPadBytes + count_bytes) return TableStatus::kBadSliceMap;
      const uint32_t room = limit - at;
      const uint8_t* stream = t.run_data + at;
      uint32_t bits = 0;
      for (uint32_t j = 0; j < literal; ++j) {
        const uint32_t runs = CountField(stream, j, t.count_bits) + 1U;
        if (runs > gx) return TableStatus::kBadRowData;
        bits += t.action_bits + (runs - 1U) * t.field_bits;
      }
      if ((bits + 7U) >> 3 > room) return TableStatus::kBadRowData;
      uint32_t pos = 0;
      for (uint32_t j = 0; j < literal; ++j) {  // <= 32 rows of <= grid_x runs
        const uint32_t runs = CountField(stream, j, t.count_bits) + 1U;
        const uint32_t code = ReadBits(stream, pos, t.action_bits);
        if (code >= actions) return TableStatus::kBadRowData;
        pos += t.action_bits;
        uint32_t previous_start = 0;
        for (uint32_t i = 1; i < runs; ++i) {
          const uint32_t field = ReadBits(stream, pos, t.field_bits);
          const uint32_t start = field >> t.step_bits;
          const uint32_t step = field & t.step_mask;
          if (start <= previous_start || start >= gx || step + 2U > actions) {
            return TableStatus::kBadRowData;
          }
          previous_start = start;
          pos += t.field_bits;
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
  t.field_bits = h.start_bits + h.step_bits;
  t.field_mask = (1U << t.field_bits) - 1U;
  t.step_mask = (1U << h.step_bits) - 1U;
  t.action_mask = (1U << h.action_bits) - 1U;
  t.center_y = (t.grid_y - 1) >> 1;
  t.action_offset = (t.action_count - 1) >> 1;
  t.model_hash = h.model_hash;
  t.blob = b;
  t.header_crc = h.header_crc;
  t.payload_crc = h.payload_crc;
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

namespace {

// The decoder of Action(), inlined into both Action() and ActionOf() (the refinement's
// callback, called thousands of times per decision: no second call there).
__attribute__((always_inline)) inline int8_t DecodeAction(const TableView& t, int32_t speed_index,
                                                          int32_t ix, int32_t iy, int32_t heading) {
  if (t.run_data == nullptr ||
      static_cast<uint32_t>(speed_index) >= static_cast<uint32_t>(t.speed_count) ||
      static_cast<uint32_t>(ix) >= static_cast<uint32_t>(t.grid_x) ||
      static_cast<uint32_t>(iy) >= static_cast<uint32_t>(t.grid_y) ||
      static_cast<uint32_t>(heading) >= static_cast<uint32_t>(t.heading_count)) {
    return 0;
  }
  const bool mirrored = iy < t.center_y;
  if (mirrored) {
    iy = t.grid_y - 1 - iy;
    heading = heading == 0 ? 0 : t.heading_count - heading;
  }
  const auto row = static_cast<uint32_t>(iy - t.center_y);  // < kMaxFoldedRows
  const auto slice = static_cast<uint32_t>(speed_index * t.heading_count + heading);
  // Literal rows at or below `row` (the shift drops the rows above it); bit 0 is set (checked
  // at load, and forced here, so that a bitmap overwritten after Load still gives a rank in
  // [0, 31] and the run-count reads below stay bounded).
  const uint32_t rank = Popcount((LoadU32(t.row_bitmaps + 4U * slice) | 1U) << (31U - row)) - 1U;
  // The reads below stay inside the blob whatever its bytes are after Load (a RAM copy or a
  // flash upset can change them; the view's geometry, a copy, cannot): the stream start is
  // clamped to the run data's last full word, so the run counts below it stay above the
  // blob's header, and no run window is read past that word (`last_bit`: the last bit
  // position whose 32-bit window is inside the run data). A table that passed Load never
  // reaches either bound (every record was checked against the pads), so its actions are
  // unchanged; a corrupted one decodes to some action in range (0 when the first window is
  // out), which the CRC scrub (TableScrub) exists to catch.
  const uint32_t last_window = t.run_data_bytes - 4U;  // run_data_bytes >= kReadPadBytes (Load)
  const uint32_t stream_offset =
      Min(LoadU32(t.speed_bases + 4U * static_cast<uint32_t>(speed_index)) +
              LoadU16(t.slice_offsets + 2U * slice),
          last_window);
  const uint32_t last_bit = (last_window - stream_offset) * 8U + 7U;  // < 2^31: tables < 256 MiB
  const uint8_t* stream = t.run_data + stream_offset;
  const CountPrefix counts = ReadCounts(stream, rank, t.count_bits);
  const uint32_t fb = t.field_bits;
  uint32_t pos = rank * t.action_bits + counts.extra_runs_before * fb;
  if (pos > last_bit) return 0;
  // Codes accumulate unreduced: code = (first + sum(1 + step)) mod action_count.
  uint32_t code_sum = (LoadU32(stream + (pos >> 3)) >> (pos & 7U)) & t.action_mask;
  pos += t.action_bits;
  // field = start << step_bits | step, so field >= limit exactly when start > ix.
  const uint32_t limit = (static_cast<uint32_t>(ix) + 1U) << t.step_bits;
  const uint32_t field_mask = t.field_mask;
  const uint32_t step_mask = t.step_mask;
  uint32_t left = counts.more_runs;
  for (; left != 0U && pos <= last_bit; --left) {  // <= grid_x - 1 runs (checked at load)
    const uint32_t field = (LoadU32(stream + (pos >> 3)) >> (pos & 7U)) & field_mask;
    if (field >= limit) break;
    code_sum += field & step_mask;
    pos += fb;
  }
  code_sum += counts.more_runs - left;
  const auto code = static_cast<int32_t>(code_sum % static_cast<uint32_t>(t.action_count));
  const int32_t action = code - t.action_offset;
  return static_cast<int8_t>(mirrored ? -action : action);
}

}  // namespace

int8_t Action(const TableView& t, int32_t speed_index, int32_t ix, int32_t iy, int32_t heading) {
  return DecodeAction(t, speed_index, ix, iy, heading);
}

int32_t ActionOf(const void* context, int32_t speed_index, int32_t ix, int32_t iy,
                 int32_t heading) {
  if (context == nullptr) return 0;
  return DecodeAction(*static_cast<const TableView*>(context), speed_index, ix, iy, heading);
}

}  // namespace mdptrack::table
