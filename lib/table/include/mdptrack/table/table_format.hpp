#pragma once
/// The one on-flash format of a packed policy table set (see lib/table/README.md).
///
/// Everything is little-endian. A blob is a fixed 288-byte header followed by four sections:
///   row bitmaps   u32 per slice (speed, heading): bit r set = folded row r is stored literally;
///                 a row whose bit is clear equals the nearest literal row below it (bit 0 is
///                 always set).
///   speed bases   u32 per speed: byte offset in run data that the speed's slice offsets add to.
///   slice offsets u16 per slice: byte offset, from its speed base, of the slice's run stream
///                 (the byte just past its run counts).
///   run data      kLeadPadBytes zero bytes, the slice records, then kReadPadBytes zero bytes
///                 (the pads let the decoder read 32-bit windows without a bounds test).
/// A slice record is the run counts of its literal rows (runs - 1, count_bits each), stored
/// backward so that the decoder reads them down from the stream start: count j sits in the
/// bits [B - (j + 1) * count_bits, B - j * count_bits) of the little-endian number formed by
/// the record's count bytes (B = 8 x their number; for 4-bit counts, row 0 is the high nibble
/// of the byte just before the stream). Then the rows' runs as one LSB-first bit stream: per
/// row the first run's action code (action_bits), then for every further run one field of
/// start_bits + step_bits bits, field = start_x << step_bits | step. The action code is
/// action + (action_count - 1) / 2; consecutive runs differ, so a run's code is coded as the
/// step d in [0, action_count - 2] with code = (previous code + 1 + d) mod action_count.
/// Only folded rows iy >= (grid_vertices_y - 1) / 2 are stored; the others follow from the
/// mirror symmetry action(ix, iy, k) = -action(ix, ny - 1 - iy, (m - k) mod m).

#include <bit>
#include <cstddef>
#include <cstdint>
#include <span>

#include "mdptrack/model/model_params.hpp"

namespace mdptrack::table {

inline constexpr uint32_t kMagic = 0x5450444DU;  ///< "MDPT" read as a little-endian u32.
inline constexpr uint32_t kFormatVersion = 2;    ///< 2: backward run counts, start-high fields.
inline constexpr uint32_t kHeaderBytes = 288;
inline constexpr uint32_t kReadPadBytes = 4;       ///< Zero bytes closing the run data.
inline constexpr uint32_t kLeadPadBytes = 4;       ///< Zero bytes opening the run data.
inline constexpr uint32_t kFlagMirrorFolded = 1U;  ///< The only layout of version 2.

/// Alignment of a blob that Load and Action need: none. Every multi-byte field is read with
/// LoadU32/LoadU16 (byte copies the compiler may merge into unaligned-safe loads), never
/// through a wider pointer, so a blob at any address loads (tests/host/table checks an odd
/// one).
inline constexpr size_t kLoadAlignBytes = 1;
/// Alignment every generated blob has (`mdptrack pack --out-cpp` and `--out-c` place it in the
/// `.tables` section with this alignment; linker/mdptrack_sections.ld aligns the section to
/// 32): a multiple of kLoadAlignBytes, so every generated blob loads.
inline constexpr size_t kBlobAlignBytes = 16;
static_assert(kBlobAlignBytes % kLoadAlignBytes == 0);

/// Format limits beyond those of model::Validate.
inline constexpr int32_t kMaxGridX = 256;      ///< start_bits <= 8.
inline constexpr int32_t kMaxFoldedRows = 32;  ///< One u32 row bitmap per slice: ny <= 63.

enum class Section : uint8_t { kRowBitmaps = 0, kSpeedBases, kSliceOffsets, kRunData };
inline constexpr int kSectionCount = 4;

/// Byte positions of the header fields.
namespace offsets {
inline constexpr uint32_t kMagic = 0;
inline constexpr uint32_t kVersion = 4;
inline constexpr uint32_t kHeaderBytes = 8;
inline constexpr uint32_t kTotalBytes = 12;
inline constexpr uint32_t kHeaderCrc = 16;   ///< CRC-32 of header bytes [0,16) ++ [20,288).
inline constexpr uint32_t kPayloadCrc = 20;  ///< CRC-32 of bytes [header_bytes, total_bytes).
inline constexpr uint32_t kModelHash = 24;   ///< u64.
inline constexpr uint32_t kSpeedCount = 32;
inline constexpr uint32_t kHeadingCount = 36;
inline constexpr uint32_t kActionCount = 40;
inline constexpr uint32_t kGridX = 44;
inline constexpr uint32_t kGridY = 48;
inline constexpr uint32_t kFoldedRows = 52;
inline constexpr uint32_t kCountBits = 56;
inline constexpr uint32_t kStartBits = 60;
inline constexpr uint32_t kActionBits = 64;
inline constexpr uint32_t kFlags = 68;
inline constexpr uint32_t kSections = 72;      ///< kSectionCount x (offset u32, size u32).
inline constexpr uint32_t kModelParams = 104;  ///< 45 x i32 in ModelParams declaration order.
inline constexpr uint32_t kModelParamsWords = model::kParamFieldCount;
inline constexpr uint32_t kStepBits = kModelParams + 4 * kModelParamsWords;
inline constexpr uint32_t kReservedBegin = kStepBits + 4;  ///< Zeros up to kHeaderBytes.
}  // namespace offsets
static_assert(offsets::kReservedBegin <= kHeaderBytes);

struct SectionExtent {
  uint32_t offset;  ///< Bytes from the blob start.
  uint32_t size;    ///< Bytes.
};

/// The decoded header fields (all integers; see the offsets above).
struct TableHeader {
  uint32_t magic;
  uint32_t version;
  uint32_t header_bytes;
  uint32_t total_bytes;
  uint32_t header_crc;
  uint32_t payload_crc;
  uint64_t model_hash;
  uint32_t speed_count;
  uint32_t heading_count;
  uint32_t action_count;
  uint32_t grid_x;
  uint32_t grid_y;
  uint32_t folded_rows;
  uint32_t count_bits;   ///< Bits per run-count field: 4 or 8.
  uint32_t start_bits;   ///< Bits per run start: bit width of grid_x - 1.
  uint32_t action_bits;  ///< Bits per action code: bit width of action_count - 1.
  uint32_t step_bits;    ///< Bits per run action step: StepBits(action_count).
  uint32_t flags;
  SectionExtent sections[kSectionCount];
  model::ModelParams params;
};

/// Bit width of v (0 for 0): the number of bits that hold any value in [0, v].
[[nodiscard]] constexpr uint32_t BitWidth(uint32_t v) {
  return static_cast<uint32_t>(std::bit_width(v));
}
static_assert(BitWidth(0) == 0 && BitWidth(1) == 1 && BitWidth(254) == 8 && BitWidth(256) == 9 &&
              BitWidth(0xFFFFFFFFU) == 32);

/// Bits of a run's action step: bit width of action_count - 2 (0 when action_count < 3).
[[nodiscard]] constexpr uint32_t StepBits(uint32_t action_count) {
  return action_count < 3U ? 0U : BitWidth(action_count - 2U);
}

/// Folded rows per slice: iy in [(ny - 1) / 2, ny - 1].
[[nodiscard]] constexpr uint32_t FoldedRows(uint32_t grid_y) { return (grid_y + 1U) / 2U; }

/// Reads the header fields from the first kHeaderBytes of `bytes` (no validation; returns
/// false only when `bytes` is shorter than kHeaderBytes).
[[nodiscard]] bool ParseHeader(std::span<const uint8_t> bytes, TableHeader* out);

/// Writes `h` into the first kHeaderBytes of `bytes` (reserved bytes zero). The CRC fields are
/// written as given; use HeaderCrc to compute header_crc after the rest is written.
/// Returns false when `bytes` is shorter than kHeaderBytes.
[[nodiscard]] bool SerializeHeader(const TableHeader& h, std::span<uint8_t> bytes);

/// CRC-32 of the header bytes [0,16) and [20, kHeaderBytes): everything but header_crc.
/// Precondition: bytes.size() >= kHeaderBytes (returns 0 otherwise).
[[nodiscard]] uint32_t HeaderCrc(std::span<const uint8_t> bytes);

/// Little-endian loads and stores, alignment-free (one LDR on Cortex-M4, which allows
/// unaligned word loads).
[[nodiscard]] __attribute__((always_inline)) inline uint32_t LoadU32(const uint8_t* p) {
  if constexpr (std::endian::native == std::endian::little) {
    uint32_t v;
    __builtin_memcpy(&v, p, sizeof v);
    return v;
  }
  return static_cast<uint32_t>(p[0]) | (static_cast<uint32_t>(p[1]) << 8) |
         (static_cast<uint32_t>(p[2]) << 16) | (static_cast<uint32_t>(p[3]) << 24);
}
[[nodiscard]] __attribute__((always_inline)) inline uint32_t LoadU16(const uint8_t* p) {
  return static_cast<uint32_t>(p[0]) | (static_cast<uint32_t>(p[1]) << 8);
}
inline void StoreU32(uint8_t* p, uint32_t v) {
  p[0] = static_cast<uint8_t>(v);
  p[1] = static_cast<uint8_t>(v >> 8);
  p[2] = static_cast<uint8_t>(v >> 16);
  p[3] = static_cast<uint8_t>(v >> 24);
}
inline void StoreU16(uint8_t* p, uint32_t v) {
  p[0] = static_cast<uint8_t>(v);
  p[1] = static_cast<uint8_t>(v >> 8);
}

}  // namespace mdptrack::table
