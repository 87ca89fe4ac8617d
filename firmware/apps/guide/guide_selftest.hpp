#pragma once
/// The guide firmware's boot self-test: the table is validated by table::Load (header, model
/// hash, geometry and CRC-32) and a few golden decisions are replayed against it. The golden
/// pairs (generated/guide_golden.hpp) are generated on the host from the same committed table by
/// the host-built lib (host_tools/gen/guide_golden_gen.cpp), so a corrupt or foreign table in
/// flash, or a lookup that decodes differently on the MCU, fails the self-test. Freestanding.

#include <cstddef>
#include <cstdint>
#include <span>

#include "mdptrack/table/policy_table.hpp"

namespace mdptrack::guide_fw {

/// One golden decision: a coarse grid state and the action table::Action must give for it.
struct GoldenDecision {
  std::int32_t speed_index;
  std::int32_t ix;
  std::int32_t iy;
  std::int32_t heading;
  std::int8_t action_steps;
};

/// What failed (kOk: nothing).
enum class SelfTestStatus : std::uint8_t {
  kOk = 0,
  kTable,     ///< table::Load refused the blob (see table_status).
  kNoGolden,  ///< the golden list is empty (the self-test would prove nothing).
  kGolden,    ///< a golden decision differs (see failed_index).
};

struct SelfTestResult {
  SelfTestStatus status = SelfTestStatus::kOk;
  table::TableStatus table_status = table::TableStatus::kOk;
  std::size_t failed_index = 0;
};

/// Loads `blob` into `*view` (expecting the model hash `model_hash`) and checks every golden
/// decision. On any failure `*view` is reset to an empty view (Action() on it gives 0).
/// Work: one Load plus goldens.size() lookups.
[[nodiscard]] SelfTestResult RunSelfTest(std::span<const std::uint8_t> blob,
                                         std::uint64_t model_hash,
                                         std::span<const GoldenDecision> goldens,
                                         table::TableView* view);

}  // namespace mdptrack::guide_fw
