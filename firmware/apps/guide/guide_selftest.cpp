#include "guide_selftest.hpp"

namespace mdptrack::guide_fw {

SelfTestResult RunSelfTest(std::span<const std::uint8_t> blob, std::uint64_t model_hash,
                           std::span<const GoldenDecision> goldens, table::TableView* view) {
  SelfTestResult result;
  if (view == nullptr) {
    result.status = SelfTestStatus::kTable;
    result.table_status = table::TableStatus::kTooSmall;
    return result;
  }
  result.table_status = table::Load(blob, model_hash, view);
  if (result.table_status != table::TableStatus::kOk) {
    result.status = SelfTestStatus::kTable;
    *view = table::TableView{};
    return result;
  }
  if (goldens.empty()) {
    result.status = SelfTestStatus::kNoGolden;
    *view = table::TableView{};
    return result;
  }
  for (std::size_t i = 0; i < goldens.size(); ++i) {
    const GoldenDecision& g = goldens[i];
    if (table::Action(*view, g.speed_index, g.ix, g.iy, g.heading) != g.action_steps) {
      result.status = SelfTestStatus::kGolden;
      result.failed_index = i;
      *view = table::TableView{};
      return result;
    }
  }
  return result;
}

}  // namespace mdptrack::guide_fw
