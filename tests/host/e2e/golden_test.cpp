// The guide firmware's boot self-test on the host: the committed golden decisions
// (firmware/apps/guide/generated/guide_golden.hpp) still match the committed table, and a corrupt
// table or a wrong golden makes the self-test fail with the right status.
#include <cstdint>
#include <span>
#include <vector>

#include "guide_golden.hpp"
#include "guide_selftest.hpp"
#include "mdptrack/model/model_params.hpp"
#include "table_wind.hpp"

// CppUTest last: its operator new macros must not reach the standard headers.
#include <CppUTest/TestHarness.h>

namespace fw = mdptrack::guide_fw;
namespace table = mdptrack::table;

namespace {
uint64_t Hash() { return mdptrack::model::ModelHash(mdptrack::model::TableWindParams()); }
}  // namespace

TEST_GROUP(GuideSelfTest){};

TEST(GuideSelfTest, CommittedGoldensMatchTheCommittedTable) {
  table::TableView view;
  const fw::SelfTestResult r =
      fw::RunSelfTest(mdptrack::tables::TableWindBlob(), Hash(), fw::kGoldenDecisions, &view);
  // On failure: regenerate with the command in the first line of guide_golden.hpp.
  CHECK(r.status == fw::SelfTestStatus::kOk);
  CHECK(view.speed_count > 0);
  size_t nonzero = 0;
  for (const fw::GoldenDecision& g : fw::kGoldenDecisions) nonzero += g.action_steps != 0;
  CHECK(nonzero >= 2);  // Goldens of only "hold" could not tell a blank table from a good one.
}

TEST(GuideSelfTest, CorruptTableFails) {
  const std::span<const uint8_t> blob = mdptrack::tables::TableWindBlob();
  std::vector<uint8_t> copy(blob.begin(), blob.end());
  copy[copy.size() / 2] ^= 0x10U;
  table::TableView view;
  fw::SelfTestResult r = fw::RunSelfTest(copy, Hash(), fw::kGoldenDecisions, &view);
  CHECK(r.status == fw::SelfTestStatus::kTable);
  CHECK(r.table_status != table::TableStatus::kOk);
  LONGS_EQUAL(0, view.speed_count);  // The view is emptied: lookups hold heading.
  r = fw::RunSelfTest(blob.first(blob.size() - 1), Hash(), fw::kGoldenDecisions, &view);
  CHECK(r.status == fw::SelfTestStatus::kTable);
  r = fw::RunSelfTest(blob, Hash() ^ 1U, fw::kGoldenDecisions, &view);
  CHECK(r.table_status == table::TableStatus::kForeignModel);
  CHECK(fw::RunSelfTest(blob, Hash(), fw::kGoldenDecisions, nullptr).status ==
        fw::SelfTestStatus::kTable);
}

TEST(GuideSelfTest, WrongGoldenOrNoGoldenFails) {
  std::vector<fw::GoldenDecision> goldens(std::begin(fw::kGoldenDecisions),
                                          std::end(fw::kGoldenDecisions));
  goldens.back().action_steps = static_cast<int8_t>(goldens.back().action_steps + 1);
  table::TableView view;
  const fw::SelfTestResult r =
      fw::RunSelfTest(mdptrack::tables::TableWindBlob(), Hash(), goldens, &view);
  CHECK(r.status == fw::SelfTestStatus::kGolden);
  LONGS_EQUAL(goldens.size() - 1, r.failed_index);
  LONGS_EQUAL(0, view.speed_count);
  CHECK(fw::RunSelfTest(mdptrack::tables::TableWindBlob(), Hash(), {}, &view).status ==
        fw::SelfTestStatus::kNoGolden);
}
