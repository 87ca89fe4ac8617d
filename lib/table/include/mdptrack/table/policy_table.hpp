#pragma once
/// Validating loader and random-access decoder of a packed policy table set.
///
/// Load() checks a blob once (header, CRCs, model, geometry, every section extent and every
/// slice record and run); afterwards Action() decodes one state in bounded work straight from
/// the blob: no heap, no decompression buffer. The blob must outlive the view.

#include <cstddef>
#include <cstdint>
#include <span>

#include "mdptrack/model/model_params.hpp"
#include "mdptrack/table/table_format.hpp"

namespace mdptrack::table {

/// Why a blob was refused. Checked in this order.
enum class TableStatus : uint8_t {
  kOk = 0,
  kTooSmall,       ///< Shorter than the header.
  kBadMagic,       ///< Not a table ("MDPT" missing).
  kBadVersion,     ///< Another format version.
  kBadHeaderSize,  ///< header_bytes is not kHeaderBytes.
  kBadTotalSize,   ///< total_bytes differs from the blob size (truncated or padded).
  kBadHeaderCrc,   ///< Header CRC-32 mismatch.
  kBadPayloadCrc,  ///< Payload CRC-32 mismatch.
  kBadModel,       ///< The embedded ModelParams fail model::Validate.
  kBadModelHash,   ///< The stored hash is not ModelHash of the embedded params.
  kForeignModel,   ///< Valid table, but for another model than the caller expects.
  kBadGeometry,    ///< Geometry fields disagree with the model or exceed format limits.
  kBadSection,     ///< A section offset or size is out of range or of the wrong size.
  kBadSliceMap,    ///< A row bitmap or slice offset is invalid.
  kBadRowData,     ///< A run count, run start or action code is invalid.
};

/// A short constant name for a status ("ok", "bad_magic", ...).
[[nodiscard]] const char* StatusName(TableStatus status);

/// A validated table. Default-constructed views are empty: Action() returns 0 on them.
struct TableView {
  const uint8_t* row_bitmaps = nullptr;
  const uint8_t* speed_bases = nullptr;
  const uint8_t* slice_offsets = nullptr;
  const uint8_t* run_data = nullptr;
  uint32_t run_data_bytes = 0;
  int32_t speed_count = 0;
  int32_t heading_count = 0;
  int32_t action_count = 0;
  int32_t grid_x = 0;
  int32_t grid_y = 0;
  uint32_t count_bits = 0;
  uint32_t start_bits = 0;
  uint32_t action_bits = 0;
  uint32_t step_bits = 0;
  // Derived at load, so that Action() does not recompute them per lookup.
  uint32_t field_bits = 0;    ///< start_bits + step_bits: one run field.
  uint32_t field_mask = 0;    ///< (1 << field_bits) - 1.
  uint32_t step_mask = 0;     ///< (1 << step_bits) - 1.
  uint32_t action_mask = 0;   ///< (1 << action_bits) - 1.
  int32_t center_y = 0;       ///< (grid_y - 1) / 2: the first folded row.
  int32_t action_offset = 0;  ///< (action_count - 1) / 2: action = code - action_offset.
  uint64_t model_hash = 0;
  /// The blob Load validated and its two CRCs as they were then: what TableScrub re-checks.
  const uint8_t* blob = nullptr;
  uint32_t header_crc = 0;
  uint32_t payload_crc = 0;
  SectionExtent sections[kSectionCount] = {};
  uint32_t total_bytes = 0;
  model::ModelParams params = {};
};

/// Validates `blob` and fills `*out` (left empty unless the result is kOk).
[[nodiscard]] TableStatus Load(std::span<const uint8_t> blob, TableView* out);

/// As Load(), and refuses a valid table whose model hash is not `expected_model_hash` with
/// kForeignModel.
[[nodiscard]] TableStatus Load(std::span<const uint8_t> blob, uint64_t expected_model_hash,
                               TableView* out);

/// The solver's action (heading-index change in [-(action_count-1)/2, +(action_count-1)/2])
/// at speed index `speed_index`, grid vertex (ix, iy) and heading index `heading` (see
/// model_params.hpp for the conventions). Out-of-range arguments or an empty view give 0
/// (hold heading). Work is bounded by the runs of one row (<= grid_x, ~2.4 on Table I).
/// Every read stays inside the blob Load validated even when its bytes have changed since
/// (a RAM copy overwritten, a flash upset): the result is then some action in range, and
/// TableScrub is the way to notice.
[[nodiscard]] int8_t Action(const TableView& table, int32_t speed_index, int32_t ix, int32_t iy,
                            int32_t heading);

/// Action() behind a type-erased context (`context` is a `const TableView*`; null gives 0):
/// the signature of refine::CoarseLookupFn, so `refine::CoarseLookup{&table::ActionOf, &view}`
/// feeds a table to the refinements without lib/table depending on lib/refine.
[[nodiscard]] int32_t ActionOf(const void* context, int32_t speed_index, int32_t ix, int32_t iy,
                               int32_t heading);

}  // namespace mdptrack::table
