// The committed Table I set (tables/generated): the linked array equals table1.bin, loads, and
// belongs to the Table I model. (Byte-identical regeneration from the config is the separate
// CTest host.pack_regenerate_table1; every state is verified against the solver at pack time.)
#include <CppUTest/TestHarness.h>

#include <cstdint>
#include <fstream>
#include <iterator>
#include <vector>

#include "mdptrack/table/policy_table.hpp"
#include "pack/encoder.hpp"
#include "table1.hpp"

namespace mdptrack::pack {

TEST_GROUP(CommittedTable){};

TEST(CommittedTable, LinkedArrayEqualsTheBinaryFile) {
  std::ifstream in(MDPTRACK_TABLE1_BIN, std::ios::binary);
  CHECK(in.good());
  const std::vector<uint8_t> file((std::istreambuf_iterator<char>(in)),
                                  std::istreambuf_iterator<char>());
  const std::span<const uint8_t> linked = tables::Table1Blob();
  UNSIGNED_LONGS_EQUAL(file.size(), linked.size());
  CHECK(std::equal(file.begin(), file.end(), linked.begin()));
  UNSIGNED_LONGS_EQUAL(0U, reinterpret_cast<uintptr_t>(linked.data()) % 16U);
}

TEST(CommittedTable, LoadsForTheTable1Model) {
  table::TableView view;
  const table::TableStatus status =
      table::Load(tables::Table1Blob(), model::ModelHash(model::Table1Params()), &view);
  STRCMP_EQUAL("ok", table::StatusName(status));
  LONGS_EQUAL(13, view.speed_count);
  LONGS_EQUAL(64, view.heading_count);
  LONGS_EQUAL(59, view.grid_x);
  LONGS_EQUAL(59, view.grid_y);
  // Every action decodes into range; both turn directions occur at every speed.
  for (int32_t s = 0; s < view.speed_count; ++s) {
    bool left = false;
    bool right = false;
    for (int32_t k = 0; k < view.heading_count; ++k) {
      for (int32_t iy = 0; iy < view.grid_y; ++iy) {
        for (int32_t ix = 0; ix < view.grid_x; ++ix) {
          const int8_t a = table::Action(view, s, ix, iy, k);
          CHECK(a >= -2 && a <= 2);
          left = left || a > 0;
          right = right || a < 0;
        }
      }
    }
    CHECK(left && right);
  }
}

}  // namespace mdptrack::pack
