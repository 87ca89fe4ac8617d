#pragma once
/// Host encoder and verifier of the packed policy table format owned by lib/table.
/// The encoder writes exactly the layout lib/table/table_format.hpp documents; the verifier
/// decodes every state through lib/table's own Load and Action.

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "mdptrack/model/model_params.hpp"
#include "mdptrack/table/policy_table.hpp"

namespace mdptrack::pack {

/// One policy per target speed: action[model::StateIndex(p, ix, iy, heading)] in
/// [-(action_count-1)/2, +(action_count-1)/2].
using SpeedActions = std::vector<int8_t>;

enum class PackStatus : uint8_t {
  kOk = 0,
  kBadModel,             ///< model::Validate refused the parameters.
  kUnsupportedGeometry,  ///< grid_x > kMaxGridX or folded rows > kMaxFoldedRows.
  kBadPolicyShape,       ///< Speed count or states per speed do not match the model.
  kBadAction,            ///< An action outside the model's action range.
  kNotMirrorSymmetric,   ///< action(x, -y, -theta) != -action(x, y, theta) somewhere.
  kSpeedTooLarge,        ///< One speed's records exceed the 16-bit slice offsets (64 KiB).
};

[[nodiscard]] const char* PackStatusName(PackStatus status);

struct PackResult {
  PackStatus status = PackStatus::kOk;
  std::string message;        ///< Human-readable detail for a refusal.
  std::vector<uint8_t> blob;  ///< The table on kOk.
};

/// Packs the policies of every speed of `params` into one table blob.
[[nodiscard]] PackResult EncodeTable(const model::ModelParams& params,
                                     std::span<const SpeedActions> actions);

struct VerifyResult {
  table::TableStatus load_status = table::TableStatus::kOk;
  size_t states_checked = 0;
  size_t mismatches = 0;  ///< States whose decoded action differs from the policy.
  [[nodiscard]] bool Ok() const {
    return load_status == table::TableStatus::kOk && mismatches == 0;
  }
};

/// Loads `blob` with lib/table and compares Action() with `actions` at every state of every
/// speed.
[[nodiscard]] VerifyResult VerifyTable(std::span<const uint8_t> blob,
                                       const model::ModelParams& params,
                                       std::span<const SpeedActions> actions);

/// Per-section byte counts of a loaded table (for benchmarks and reports).
struct TableSizes {
  size_t total_bytes = 0;
  size_t header_bytes = 0;
  size_t row_bitmap_bytes = 0;
  size_t speed_base_bytes = 0;
  size_t slice_offset_bytes = 0;
  size_t run_data_bytes = 0;
  size_t literal_rows = 0;  ///< Rows stored literally (of speeds x headings x folded rows).
  size_t folded_rows = 0;
  size_t runs = 0;  ///< Runs stored over all literal rows.
  size_t max_runs_per_row = 0;
};
[[nodiscard]] TableSizes MeasureTable(const table::TableView& view);

}  // namespace mdptrack::pack
