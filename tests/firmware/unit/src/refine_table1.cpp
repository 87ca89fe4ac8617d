// TestCoarse() for the portable refine tests on firmware (tests/host/refine/refine_test.cpp):
// the committed Table I (tables/generated, in flash) and its table lookup.
#include "mdptrack/model/model_params.hpp"
#include "mdptrack/platform/platform.hpp"
#include "mdptrack/table/policy_table.hpp"
#include "refine_test_coarse.hpp"
#include "table1.hpp"

const mdptrack::test::RefineTestCoarse& mdptrack::test::TestCoarse() {
  static table::TableView view{};
  static RefineTestCoarse coarse{};
  static bool loaded = false;
  if (!loaded) {
    coarse.params = model::Table1Params();
    if (table::Load(tables::Table1Blob(), model::ModelHash(coarse.params), &view) !=
        table::TableStatus::kOk) {
      // Every test depends on it: stop with a clear message instead of failing each one.
      platform::WriteLine("fw.unit.refine: the committed Table I did not load");
      platform::Exit(2);
    }
    coarse.lookup = refine::CoarseLookup{&mdptrack::table::ActionOf, &view};
    loaded = true;
  }
  return coarse;
}
