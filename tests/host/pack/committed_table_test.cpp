// The committed sets (tables/generated), Table I and the default table_wind: each linked array
// equals its .bin file, loads, and belongs to its model. (Byte-identical regeneration from the
// configs is the separate CTest host.pack_regenerate_<stem>; every state is verified against
// the solver at pack time.)
#include <CppUTest/TestHarness.h>

#include <cstdint>
#include <fstream>
#include <iterator>
#include <vector>

#include "mdptrack/table/policy_table.hpp"
#include "pack/encoder.hpp"
#include "table1.hpp"
#include "table_wind.hpp"

namespace mdptrack::pack {

TEST_GROUP(CommittedTable){};

namespace {

struct CommittedSet {
  const char* bin_path;
  std::span<const uint8_t> (*blob)();
  model::ModelParams (*params)();
  int32_t speed_count;
};

// Both sets; a set missing here is a set no test looks at.
const CommittedSet kSets[] = {
    {MDPTRACK_TABLE1_BIN, tables::Table1Blob, model::Table1Params, 13},
    {MDPTRACK_TABLE_WIND_BIN, tables::TableWindBlob, model::TableWindParams, 16},
};

}  // namespace

TEST(CommittedTable, LinkedArraysEqualTheBinaryFiles) {
  for (const CommittedSet& set : kSets) {
    std::ifstream in(set.bin_path, std::ios::binary);
    CHECK(in.good());
    const std::vector<uint8_t> file((std::istreambuf_iterator<char>(in)),
                                    std::istreambuf_iterator<char>());
    const std::span<const uint8_t> linked = set.blob();
    UNSIGNED_LONGS_EQUAL(file.size(), linked.size());
    CHECK(std::equal(file.begin(), file.end(), linked.begin()));
    UNSIGNED_LONGS_EQUAL(0U, reinterpret_cast<uintptr_t>(linked.data()) % 16U);
  }
}

TEST(CommittedTable, LoadForTheirModels) {
  for (const CommittedSet& set : kSets) {
    table::TableView view;
    const table::TableStatus status =
        table::Load(set.blob(), model::ModelHash(set.params()), &view);
    STRCMP_EQUAL("ok", table::StatusName(status));
    LONGS_EQUAL(set.speed_count, view.speed_count);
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
}

// The default set extends Table I: its first 13 speeds are Table I's, and each shared speed
// decides the same action in every state (the solve of one speed does not depend on the
// others), so still air at up to 12.5 m/s decides as on Table I.
TEST(CommittedTable, DefaultSetExtendsTableI) {
  table::TableView t1;
  table::TableView wind;
  CHECK(table::Load(tables::Table1Blob(), model::ModelHash(model::Table1Params()), &t1) ==
        table::TableStatus::kOk);
  CHECK(table::Load(tables::TableWindBlob(), model::ModelHash(model::TableWindParams()), &wind) ==
        table::TableStatus::kOk);
  const model::ModelParams p1 = model::Table1Params();
  const model::ModelParams pw = model::TableWindParams();
  LONGS_EQUAL(20000, pw.target_speed_mm_s[pw.target_speed_count - 1]);
  LONGS_EQUAL(pw.uav_speed_mm_s + 8000, pw.target_speed_mm_s[pw.target_speed_count - 1]);
  for (int32_t s = 0; s < t1.speed_count; ++s) {
    LONGS_EQUAL(p1.target_speed_mm_s[s], pw.target_speed_mm_s[s]);
    int64_t differing = 0;
    for (int32_t k = 0; k < t1.heading_count; ++k) {
      for (int32_t iy = 0; iy < t1.grid_y; ++iy) {
        for (int32_t ix = 0; ix < t1.grid_x; ++ix) {
          differing += table::Action(t1, s, ix, iy, k) != table::Action(wind, s, ix, iy, k);
        }
      }
    }
    LONGS_EQUAL(0, differing);
  }
}

}  // namespace mdptrack::pack
