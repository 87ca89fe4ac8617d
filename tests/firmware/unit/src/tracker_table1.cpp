// Shared() for the portable tracker tests on firmware (tests/host/tracker/tracker_test.cpp):
// the committed Table I (tables/generated, in flash), loaded and checked against Table1Params.
#include "mdptrack/model/model_params.hpp"
#include "mdptrack/platform/platform.hpp"
#include "mdptrack/table/policy_table.hpp"
#include "table1.hpp"
#include "tracker_test_table.hpp"

const mdptrack::test::TrackerTestTable& mdptrack::test::Shared() {
  static TrackerTestTable table{};
  static bool loaded = false;
  if (!loaded) {
    table.params = model::Table1Params();
    table.blob = tables::Table1Blob();
    if (table::Load(table.blob, model::ModelHash(table.params), &table.view) !=
        table::TableStatus::kOk) {
      // Every test depends on it: stop with a clear message instead of failing each one.
      platform::WriteLine("fw.unit.tracker: the committed Table I did not load");
      platform::Exit(2);
    }
    loaded = true;
  }
  return table;
}
