// A table whose bytes change after Load (a RAM copy overwritten, a flash upset): the decoder
// never reads outside the blob (run under ASan: an exact-size heap copy makes any over-read a
// report), and TableScrub finds the change within one pass.
#include <CppUTest/TestHarness.h>

#include <cstdint>
#include <cstring>
#include <random>
#include <utility>
#include <vector>

#include "mdptrack/table/policy_table.hpp"
#include "mdptrack/table/table_format.hpp"
#include "mdptrack/table/table_scrub.hpp"
#include "table1.hpp"

namespace mdptrack::table {
namespace {

std::vector<uint8_t> Table1Copy() {
  const auto blob = tables::Table1Blob();
  return std::vector<uint8_t>(blob.begin(), blob.end());
}

/// Decodes every state of every speed; every action must stay in the model's range, and the
/// refinement's entry point (ActionOf, a second copy of the decoder) must agree.
void DecodeEverything(const TableView& view) {
  const int32_t limit = (view.action_count - 1) / 2;
  for (int32_t s = 0; s < view.speed_count; ++s) {
    for (int32_t k = 0; k < view.heading_count; ++k) {
      for (int32_t iy = 0; iy < view.grid_y; ++iy) {
        for (int32_t ix = 0; ix < view.grid_x; ++ix) {
          const int32_t a = Action(view, s, ix, iy, k);
          if (a < -limit || a > limit) FAIL("action out of range");
          if (ActionOf(&view, s, ix, iy, k) != a) FAIL("ActionOf differs from Action");
        }
      }
    }
  }
}

void Fill(std::vector<uint8_t>* blob, const SectionExtent& section, uint8_t value) {
  std::memset(blob->data() + section.offset, value, section.size);
}

}  // namespace

TEST_GROUP(TableAfterLoad){};

TEST(TableAfterLoad, AnUntouchedCopyDecodesExactlyAsTheOriginal) {
  std::vector<uint8_t> copy = Table1Copy();
  TableView original;
  TableView ram;
  ENUMS_EQUAL_INT(0, static_cast<int>(Load(tables::Table1Blob(), &original)));
  ENUMS_EQUAL_INT(0, static_cast<int>(Load(copy, &ram)));
  for (int32_t s = 0; s < original.speed_count; ++s) {
    for (int32_t k = 0; k < original.heading_count; ++k) {
      for (int32_t iy = 0; iy < original.grid_y; ++iy) {
        for (int32_t ix = 0; ix < original.grid_x; ++ix) {
          if (Action(original, s, ix, iy, k) != Action(ram, s, ix, iy, k)) FAIL("differs");
        }
      }
    }
  }
}

TEST(TableAfterLoad, OverwrittenSectionsNeverMakeTheDecoderReadOutside) {
  std::vector<uint8_t> copy = Table1Copy();
  TableView view;
  ENUMS_EQUAL_INT(0, static_cast<int>(Load(copy, &view)));
  const std::vector<uint8_t> good = copy;
  // Each section at its extremes: offsets that point 4 GiB away, run counts at their maximum
  // (so the row offsets run far past the stream), and zeros.
  for (int s = 0; s < kSectionCount; ++s) {
    for (const uint8_t value : {uint8_t{0xFF}, uint8_t{0x00}, uint8_t{0x7F}}) {
      copy = good;
      Fill(&copy, view.sections[s], value);
      DecodeEverything(view);
    }
  }
  copy.assign(copy.size(), 0xFF);  // everything, header included
  DecodeEverything(view);
}

TEST(TableAfterLoad, RandomByteUpsetsNeverMakeTheDecoderReadOutside) {
  std::vector<uint8_t> copy = Table1Copy();
  TableView view;
  ENUMS_EQUAL_INT(0, static_cast<int>(Load(copy, &view)));
  std::mt19937 rng(12345);  // fixed seed: the same upsets on every run
  for (int round = 0; round < 6; ++round) {
    const int upsets = 1 << (2 * round);  // 1, 4, ..., 1024 bytes changed
    for (int i = 0; i < upsets; ++i) {
      copy[rng() % copy.size()] = static_cast<uint8_t>(rng());
    }
    DecodeEverything(view);
  }
}

TEST_GROUP(TableScrub){};

namespace {

/// Steps until a pass ends; the number of Step calls it took, its status in *status.
int RunPass(TableScrub* scrub, uint32_t bytes_per_step, ScrubStatus* status) {
  for (int calls = 1; calls <= 1000000; ++calls) {
    *status = scrub->Step(bytes_per_step);
    if (*status != ScrubStatus::kInProgress) return calls;
  }
  return -1;
}

}  // namespace

TEST(TableScrub, AnIntactTablePassesInTheStatedNumberOfBoundedSteps) {
  std::vector<uint8_t> copy = Table1Copy();
  TableView view;
  ENUMS_EQUAL_INT(0, static_cast<int>(Load(copy, &view)));
  TableScrub scrub;
  scrub.Bind(view);
  ScrubStatus status{};
  // total_bytes minus the 4-byte header CRC field, 256 bytes per call.
  const auto expected_calls = static_cast<int>((view.total_bytes - 4U + 255U) / 256U);
  LONGS_EQUAL(expected_calls, RunPass(&scrub, 256, &status));
  ENUMS_EQUAL_INT(static_cast<int>(ScrubStatus::kPassOk), static_cast<int>(status));
  LONGS_EQUAL(expected_calls, RunPass(&scrub, 256, &status));  // and again
  ENUMS_EQUAL_INT(static_cast<int>(ScrubStatus::kPassOk), static_cast<int>(status));
  LONGS_EQUAL(2, scrub.passes());
  LONGS_EQUAL(0, scrub.corrupt_passes());
  // One call with a budget of the whole blob is one pass.
  LONGS_EQUAL(1, RunPass(&scrub, view.total_bytes, &status));
  ENUMS_EQUAL_INT(static_cast<int>(ScrubStatus::kPassOk), static_cast<int>(status));
  // A zero budget checks nothing: the pass never ends.
  for (int i = 0; i < 10; ++i) {
    ENUMS_EQUAL_INT(static_cast<int>(ScrubStatus::kInProgress), static_cast<int>(scrub.Step(0)));
  }
  LONGS_EQUAL(3, scrub.passes());
}

TEST(TableScrub, AnyChangedByteIsFoundWithinOnePass) {
  std::vector<uint8_t> copy = Table1Copy();
  TableView view;
  ENUMS_EQUAL_INT(0, static_cast<int>(Load(copy, &view)));
  // A byte in each part: header fields, both stored CRCs, each section, the last byte.
  std::vector<uint32_t> where = {0, offsets::kHeaderCrc, offsets::kPayloadCrc + 3,
                                 offsets::kModelParams, view.total_bytes - 1};
  for (const SectionExtent& s : view.sections) where.push_back(s.offset + s.size / 2);
  for (const uint32_t at : where) {
    TableScrub scrub;
    scrub.Bind(view);
    copy[at] = static_cast<uint8_t>(copy[at] ^ 0x01);
    ScrubStatus status{};
    CHECK(RunPass(&scrub, 1000, &status) > 0);
    ENUMS_EQUAL_INT(static_cast<int>(ScrubStatus::kCorrupt), static_cast<int>(status));
    LONGS_EQUAL(1, scrub.corrupt_passes());
    copy[at] = static_cast<uint8_t>(copy[at] ^ 0x01);  // repaired: the next pass is clean
    CHECK(RunPass(&scrub, 1000, &status) > 0);
    ENUMS_EQUAL_INT(static_cast<int>(ScrubStatus::kPassOk), static_cast<int>(status));
  }
}

// A stored payload CRC changed together with four other header bytes chosen so that the
// header's CRC still matches (CRC-32 is linear: the four bytes' 32 bits span every CRC change)
// is found by the check of the stored field against the CRC taken at load.
TEST(TableScrub, AChangedPayloadCrcThatKeepsTheHeaderCrcIsFound) {
  std::vector<uint8_t> copy = Table1Copy();
  TableView view;
  ENUMS_EQUAL_INT(0, static_cast<int>(Load(copy, &view)));
  const uint32_t header_crc = HeaderCrc(copy);
  // The header CRC's change for each bit of the 4 bytes at kModelHash, as GF(2) columns.
  uint32_t columns[32];
  for (uint32_t bit = 0; bit < 32; ++bit) {
    copy[offsets::kModelHash + bit / 8] ^= static_cast<uint8_t>(1U << (bit % 8));
    columns[bit] = HeaderCrc(copy) ^ header_crc;
    copy[offsets::kModelHash + bit / 8] ^= static_cast<uint8_t>(1U << (bit % 8));
  }
  copy[offsets::kPayloadCrc] ^= 0x01;
  // Gauss-Jordan elimination: the bits whose columns sum to the change to undo.
  uint32_t target = HeaderCrc(copy) ^ header_crc;
  uint32_t chosen[32];  // chosen[b]: the set of bits whose columns sum to columns[b]
  for (uint32_t b = 0; b < 32; ++b) chosen[b] = 1U << b;
  uint32_t flip = 0;
  for (uint32_t row = 0; row < 32; ++row) {
    const uint32_t mask = 1U << row;
    uint32_t pivot = row;
    while (pivot < 32 && (columns[pivot] & mask) == 0) ++pivot;
    CHECK(pivot < 32);  // the 32 columns are independent
    std::swap(columns[row], columns[pivot]);
    std::swap(chosen[row], chosen[pivot]);
    for (uint32_t other = 0; other < 32; ++other) {
      if (other != row && (columns[other] & mask) != 0) {
        columns[other] ^= columns[row];
        chosen[other] ^= chosen[row];
      }
    }
  }
  for (uint32_t row = 0; row < 32; ++row) {
    if ((target >> row) & 1U) flip ^= chosen[row];
  }
  for (uint32_t bit = 0; bit < 32; ++bit) {
    if ((flip >> bit) & 1U)
      copy[offsets::kModelHash + bit / 8] ^= static_cast<uint8_t>(1U << (bit % 8));
  }
  target = HeaderCrc(copy) ^ header_crc;
  LONGS_EQUAL(0, target);  // the header CRC is the loaded one again
  TableScrub scrub;
  scrub.Bind(view);
  ScrubStatus status{};
  CHECK(RunPass(&scrub, 1000, &status) > 0);
  ENUMS_EQUAL_INT(static_cast<int>(ScrubStatus::kCorrupt), static_cast<int>(status));
}

TEST(TableScrub, AnUnboundScrubSaysSo) {
  TableScrub scrub;
  ENUMS_EQUAL_INT(static_cast<int>(ScrubStatus::kNotBound), static_cast<int>(scrub.Step(64)));
  scrub.Bind(TableView{});
  ENUMS_EQUAL_INT(static_cast<int>(ScrubStatus::kNotBound), static_cast<int>(scrub.Step(64)));
  // A view shorter than a header (never a loaded one) is not bound either.
  const std::vector<uint8_t> copy = Table1Copy();
  TableView short_view;
  ENUMS_EQUAL_INT(0, static_cast<int>(Load(copy, &short_view)));
  short_view.total_bytes = kHeaderBytes - 1;
  scrub.Bind(short_view);
  ENUMS_EQUAL_INT(static_cast<int>(ScrubStatus::kNotBound), static_cast<int>(scrub.Step(64)));
  STRCMP_EQUAL("not_bound", ScrubStatusName(ScrubStatus::kNotBound));
  STRCMP_EQUAL("corrupt", ScrubStatusName(ScrubStatus::kCorrupt));
  STRCMP_EQUAL("pass_ok", ScrubStatusName(ScrubStatus::kPassOk));
  STRCMP_EQUAL("in_progress", ScrubStatusName(ScrubStatus::kInProgress));
  // A value outside the enum (a C caller's garbage) still gets a name.
  STRCMP_EQUAL("unknown", ScrubStatusName(static_cast<ScrubStatus>(200)));
}

}  // namespace mdptrack::table
