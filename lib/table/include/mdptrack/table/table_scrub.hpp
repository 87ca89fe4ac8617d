#pragma once
/// Incremental integrity check ("scrub") of a loaded table: re-computes, a bounded number of
/// bytes per call, the header and payload CRC-32s that Load validated, and compares them with
/// the values Load saw. For monitoring flash or a RAM copy in flight: call Step() from a
/// low-priority task (e.g. 256 bytes per guidance step scrubs the 48 KiB Table I set every
/// 190 steps); a kCorrupt result means the table's bytes changed after Load, so its actions
/// can no longer be trusted: reload it from a good copy or stop guiding from it.

#include <cstdint>

#include "mdptrack/table/policy_table.hpp"

namespace mdptrack::table {

enum class ScrubStatus : uint8_t {
  kInProgress = 0,  ///< The pass goes on; nothing found so far.
  kPassOk = 1,      ///< A full pass just ended and both CRCs match; the next Step starts another.
  kCorrupt = 2,     ///< A full pass just ended and a CRC (or a stored CRC field) differs.
  kNotBound = 3,    ///< Bind() was never given a loaded view.
};

/// A short constant name for a status ("in_progress", "pass_ok", "corrupt", "not_bound").
[[nodiscard]] const char* ScrubStatusName(ScrubStatus status);

class TableScrub {
 public:
  /// Starts a pass over the blob `view` was loaded from (the view is copied). An empty view
  /// leaves the scrub unbound.
  void Bind(const TableView& view);

  /// Checks at most `max_bytes` more bytes (0 checks nothing and reports the pass so far).
  /// Work: max_bytes CRC bytes, two nibble look-ups each. A pass covers total_bytes bytes;
  /// the call that reaches its end reports kPassOk or kCorrupt and the next one starts over.
  [[nodiscard]] ScrubStatus Step(uint32_t max_bytes);

  /// Completed passes since Bind(), and of those the ones that found a mismatch.
  [[nodiscard]] uint32_t passes() const { return passes_; }
  [[nodiscard]] uint32_t corrupt_passes() const { return corrupt_passes_; }

 private:
  const uint8_t* blob_ = nullptr;
  uint32_t total_bytes_ = 0;
  uint32_t header_crc_ = 0;
  uint32_t payload_crc_ = 0;
  uint32_t position_ = 0;  ///< Next byte to check, in [0, total_bytes_].
  uint32_t header_state_ = 0;
  uint32_t payload_state_ = 0;
  uint32_t passes_ = 0;
  uint32_t corrupt_passes_ = 0;
};

}  // namespace mdptrack::table
