// Portable tests of lib/table on the committed Table I (tables/generated, in flash on
// firmware): it loads against Table1Params, every action is in range and mirror symmetric,
// and corrupted or truncated copies of it are refused.
#include <CppUTest/TestHarness.h>

#include <cstdint>
#include <cstring>
#include <vector>

#include "mdptrack/model/model_params.hpp"
#include "mdptrack/table/policy_table.hpp"
#include "mdptrack/table/table_format.hpp"
#include "mdptrack/tables/table1.h"
#include "table1.hpp"

namespace mdptrack::table {

TEST_GROUP(Table1Committed){};

TEST(Table1Committed, LoadsWithTheTable1ModelAndItsGeometry) {
  const model::ModelParams p = model::Table1Params();
  TableView view;
  ENUMS_EQUAL_INT(static_cast<int>(TableStatus::kOk),
                  static_cast<int>(Load(tables::Table1Blob(), model::ModelHash(p), &view)));
  CHECK(model::ModelHash(view.params) == model::ModelHash(p));
  LONGS_EQUAL(p.grid_vertices_x, view.grid_x);
  LONGS_EQUAL(p.grid_vertices_y, view.grid_y);
  LONGS_EQUAL(p.heading_count, view.heading_count);
  LONGS_EQUAL(p.action_count, view.action_count);
  LONGS_EQUAL(p.target_speed_count, view.speed_count);
  UNSIGNED_LONGS_EQUAL(tables::Table1Blob().size(), view.total_bytes);
}

// The C accessors (mdptrack/tables/table1.h) are the same blob, at the generated alignment.
TEST(Table1Committed, TheCAccessorsAreTheBlobAtItsAlignment) {
  POINTERS_EQUAL(tables::Table1Blob().data(), mdptrack_table1_data());
  UNSIGNED_LONGS_EQUAL(tables::Table1Blob().size(), mdptrack_table1_size());
  UNSIGNED_LONGS_EQUAL(0, reinterpret_cast<uintptr_t>(mdptrack_table1_data()) % kBlobAlignBytes);
  TableView view;
  ENUMS_EQUAL_INT(
      static_cast<int>(TableStatus::kOk),
      static_cast<int>(
          Load(std::span<const uint8_t>(mdptrack_table1_data(), mdptrack_table1_size()), &view)));
}

// Every state of every speed: the action is one of the model's, and the table is the mirror
// image the solver's symmetry gives, a(ix, iy, k) = -a(ix, ny - 1 - iy, -k mod m), off the
// centre row.
TEST(Table1Committed, EveryActionIsInRangeAndMirrorSymmetric) {
  TableView view;
  ENUMS_EQUAL_INT(static_cast<int>(TableStatus::kOk),
                  static_cast<int>(Load(tables::Table1Blob(), &view)));
  const int32_t limit = (view.action_count - 1) / 2;
  const int32_t centre = (view.grid_y - 1) / 2;
  int32_t turning = 0;
  for (int32_t s = 0; s < view.speed_count; ++s) {
    for (int32_t k = 0; k < view.heading_count; ++k) {
      const int32_t mirror_k = (view.heading_count - k) % view.heading_count;
      for (int32_t iy = 0; iy < view.grid_y; ++iy) {
        for (int32_t ix = 0; ix < view.grid_x; ++ix) {
          const int32_t a = Action(view, s, ix, iy, k);
          CHECK(a >= -limit && a <= limit);
          if (a != 0) ++turning;
          if (iy != centre) {
            LONGS_EQUAL(-a, Action(view, s, ix, view.grid_y - 1 - iy, mirror_k));
          }
        }
      }
    }
  }
  CHECK(turning > 0);  // a policy that never turns is not a solved Table I
}

// ActionOf is Action behind a type-erased context (the refinements' lookup callback), and a
// null context holds heading instead of dereferencing it.
TEST(Table1Committed, ActionOfIsActionBehindAContext) {
  TableView view;
  ENUMS_EQUAL_INT(static_cast<int>(TableStatus::kOk),
                  static_cast<int>(Load(tables::Table1Blob(), &view)));
  int32_t turning = 0;
  for (int32_t s = 0; s < view.speed_count; ++s) {
    for (int32_t k = 0; k < view.heading_count; k += 7) {
      for (int32_t i = 0; i < view.grid_x; ++i) {
        const int32_t a = Action(view, s, i, (i * 5) % view.grid_y, k);
        LONGS_EQUAL(a, ActionOf(&view, s, i, (i * 5) % view.grid_y, k));
        if (a != 0) ++turning;
      }
    }
  }
  CHECK(turning > 0);  // the sample includes turning states, so equality means something
  LONGS_EQUAL(0, ActionOf(nullptr, 0, 0, 0, 0));
}

TEST(Table1Committed, CorruptedAndTruncatedCopiesAreRefused) {
  const std::span<const uint8_t> blob = tables::Table1Blob();
  CHECK(blob.size() > kHeaderBytes + 2);
  struct Flip {
    size_t at;
    TableStatus expected;
  };
  const Flip flips[] = {
      {0, TableStatus::kBadMagic},
      {kHeaderBytes - 1, TableStatus::kBadHeaderCrc},
      {kHeaderBytes, TableStatus::kBadPayloadCrc},
      {blob.size() / 2, TableStatus::kBadPayloadCrc},
      {blob.size() - 1, TableStatus::kBadPayloadCrc},
  };
  std::vector<uint8_t> copy(blob.begin(), blob.end());
  for (const Flip& f : flips) {
    copy[f.at] = static_cast<uint8_t>(copy[f.at] ^ 0x10U);
    TableView view;
    ENUMS_EQUAL_INT(static_cast<int>(f.expected), static_cast<int>(Load(copy, &view)));
    POINTERS_EQUAL(nullptr, view.run_data);
    copy[f.at] = blob[f.at];
  }
  TableView view;
  ENUMS_EQUAL_INT(static_cast<int>(TableStatus::kOk), static_cast<int>(Load(copy, &view)));
  ENUMS_EQUAL_INT(
      static_cast<int>(TableStatus::kBadTotalSize),
      static_cast<int>(Load(std::span<const uint8_t>(copy.data(), copy.size() - 1), &view)));
  ENUMS_EQUAL_INT(static_cast<int>(TableStatus::kTooSmall),
                  static_cast<int>(Load(std::span<const uint8_t>(copy.data(), 3), &view)));
  model::ModelParams other = model::Table1Params();
  other.discount_ppm += 1;
  ENUMS_EQUAL_INT(static_cast<int>(TableStatus::kForeignModel),
                  static_cast<int>(Load(copy, model::ModelHash(other), &view)));
}

}  // namespace mdptrack::table
