#include "mdptrack/table/policy_table.hpp"
#include "mdptrack/table/table_format.hpp"

#include <CppUTest/TestHarness.h>

#include <algorithm>
#include <bit>
#include <span>
#include <vector>

#include "pack/encoder.hpp"
#include "pack/synthetic_policy.hpp"

namespace mdptrack::table {
namespace {

std::vector<pack::SpeedActions> SyntheticSet(const model::ModelParams& p, uint32_t seed) {
  std::vector<pack::SpeedActions> set;
  for (int32_t s = 0; s < p.target_speed_count; ++s) {
    set.push_back(pack::SyntheticSpeedActions(p, s, seed));
  }
  return set;
}

// Random-like mirror-symmetric policies (no structure: almost every row literal, up to grid_x
// runs per row), actions spread over the model's whole range.
std::vector<pack::SpeedActions> UnstructuredSet(const model::ModelParams& p, uint32_t seed) {
  const auto actions = static_cast<uint32_t>(p.action_count);
  const int32_t offset = (p.action_count - 1) / 2;
  std::vector<pack::SpeedActions> set;
  uint32_t state = seed;
  for (int32_t s = 0; s < p.target_speed_count; ++s) {
    pack::SpeedActions a(model::StatesPerSpeed(p));
    for (auto& v : a) {
      state = state * 1664525U + 1013904223U;
      v = static_cast<int8_t>(static_cast<int32_t>((state >> 24) % actions) - offset);
    }
    const int32_t c = (p.grid_vertices_y - 1) / 2;
    for (int32_t k = 0; k < p.heading_count; ++k) {
      for (int32_t iy = 0; iy < c; ++iy) {
        for (int32_t ix = 0; ix < p.grid_vertices_x; ++ix) {
          a[model::StateIndex(p, ix, iy, k)] = static_cast<int8_t>(-a[model::StateIndex(
              p, ix, p.grid_vertices_y - 1 - iy, k == 0 ? 0 : p.heading_count - k)]);
        }
      }
    }
    set.push_back(std::move(a));
  }
  return set;
}

struct DecodeCheck {
  size_t mismatches = 0;     // states where Action or ActionOf differs from the policy
  uint32_t max_rank = 0;     // highest literal-row rank looked up
  size_t rank_at_least = 0;  // lookups of a literal row whose rank is >= the given one
};

// Decodes every state through both copies of the decoder (Action, and ActionOf, the
// refinement's callback) against the policy, and counts the lookups of folded rows whose
// literal row has rank >= `rank` (the literal rows of its slice at or below it, minus one).
DecodeCheck DecodeEveryState(const TableView& view, const model::ModelParams& p,
                             const std::vector<pack::SpeedActions>& set, uint32_t rank) {
  DecodeCheck out;
  const int32_t c = (p.grid_vertices_y - 1) / 2;
  for (int32_t s = 0; s < p.target_speed_count; ++s) {
    for (int32_t k = 0; k < p.heading_count; ++k) {
      const uint32_t bitmap =
          LoadU32(view.row_bitmaps + 4U * static_cast<uint32_t>(s * p.heading_count + k));
      for (int32_t iy = 0; iy < p.grid_vertices_y; ++iy) {
        uint32_t literal_rank = 0;
        if (iy >= c) {
          const auto row = static_cast<uint32_t>(iy - c);
          const uint64_t at_or_below = (uint64_t{2} << row) - 1U;
          literal_rank = static_cast<uint32_t>(std::popcount(bitmap & at_or_below)) - 1U;
          out.max_rank = std::max(out.max_rank, literal_rank);
        }
        for (int32_t ix = 0; ix < p.grid_vertices_x; ++ix) {
          const int8_t want = set[static_cast<size_t>(s)][model::StateIndex(p, ix, iy, k)];
          if (Action(view, s, ix, iy, k) != want || ActionOf(&view, s, ix, iy, k) != want) {
            ++out.mismatches;
          }
          if (iy >= c && literal_rank >= rank) ++out.rank_at_least;
        }
      }
    }
  }
  return out;
}

}  // namespace

TEST_GROUP(PolicyTable){};

TEST(PolicyTable, SmallSetRoundTripsAtEveryState) {
  const model::ModelParams p = pack::SmallTestParams();
  const auto set = SyntheticSet(p, 1);
  const pack::PackResult packed = pack::EncodeTable(p, set);
  ENUMS_EQUAL_INT(static_cast<int>(pack::PackStatus::kOk), static_cast<int>(packed.status));
  const pack::VerifyResult v = pack::VerifyTable(packed.blob, p, set);
  ENUMS_EQUAL_INT(static_cast<int>(TableStatus::kOk), static_cast<int>(v.load_status));
  UNSIGNED_LONGS_EQUAL(model::StatesPerSpeed(p) * 3U, v.states_checked);
  UNSIGNED_LONGS_EQUAL(0U, v.mismatches);
}

// One action (no turn): runs carry no step bits (StepBits is 0 below three actions), and the
// table still round-trips.
TEST(PolicyTable, OneActionModelRoundTrips) {
  model::ModelParams p = pack::SmallTestParams();
  p.action_count = 1;
  ENUMS_EQUAL_INT(static_cast<int>(model::ModelStatus::kOk), static_cast<int>(model::Validate(p)));
  const auto set = SyntheticSet(p, 1);
  const pack::PackResult packed = pack::EncodeTable(p, set);
  ENUMS_EQUAL_INT(static_cast<int>(pack::PackStatus::kOk), static_cast<int>(packed.status));
  const pack::VerifyResult v = pack::VerifyTable(packed.blob, p, set);
  ENUMS_EQUAL_INT(static_cast<int>(TableStatus::kOk), static_cast<int>(v.load_status));
  UNSIGNED_LONGS_EQUAL(0U, v.mismatches);
  TableView view;
  ENUMS_EQUAL_INT(static_cast<int>(TableStatus::kOk), static_cast<int>(Load(packed.blob, &view)));
  LONGS_EQUAL(0, Action(view, 1, 3, 4, 5));
}

TEST(PolicyTable, Table1GeometryRoundTripsAtEveryState) {
  const model::ModelParams p = model::Table1Params();
  const auto set = SyntheticSet(p, 3);
  const pack::PackResult packed = pack::EncodeTable(p, set);
  ENUMS_EQUAL_INT(static_cast<int>(pack::PackStatus::kOk), static_cast<int>(packed.status));
  const pack::VerifyResult v = pack::VerifyTable(packed.blob, p, set);
  ENUMS_EQUAL_INT(static_cast<int>(TableStatus::kOk), static_cast<int>(v.load_status));
  UNSIGNED_LONGS_EQUAL(model::StatesPerSpeed(p) * 13U, v.states_checked);
  UNSIGNED_LONGS_EQUAL(0U, v.mismatches);
}

// Random-like policies (no structure at all) exercise the 8-bit run counts and every start.
// 8-bit counts hold 4 rows per word: a literal row of rank >= 4 sums whole count words below
// its stream before its own (10 folded rows: ranks up to 9, two whole words), in both copies of
// the decoder.
TEST(PolicyTable, UnstructuredPolicyRoundTripsWithWideCounts) {
  model::ModelParams p = pack::SmallTestParams();
  p.grid_vertices_x = 31;  // room for more than 16 runs per row
  p.grid_vertices_y = 19;  // 10 folded rows
  const auto set = UnstructuredSet(p, 12345U);
  const pack::PackResult packed = pack::EncodeTable(p, set);
  ENUMS_EQUAL_INT(static_cast<int>(pack::PackStatus::kOk), static_cast<int>(packed.status));
  TableView view;
  ENUMS_EQUAL_INT(static_cast<int>(TableStatus::kOk), static_cast<int>(Load(packed.blob, &view)));
  UNSIGNED_LONGS_EQUAL(8U, view.count_bits);
  UNSIGNED_LONGS_EQUAL(0U, pack::VerifyTable(packed.blob, p, set).mismatches);
  const DecodeCheck check = DecodeEveryState(view, p, set, 8U);
  UNSIGNED_LONGS_EQUAL(0U, check.mismatches);
  UNSIGNED_LONGS_EQUAL(9U, check.max_rank);  // every row literal in some slice
  CHECK(check.rank_at_least > 0U);           // rows past two whole count words were looked up
}

// ny = 63 folds to exactly kMaxFoldedRows = 32 rows: every bit of the u32 row bitmap is a row
// (no bits beyond the rows to refuse), and ranks reach 31, with 4-bit counts (15 columns: at
// most 15 runs per row) and with 8-bit counts (31 columns).
TEST(PolicyTable, SixtyThreeRowsUseEveryBitmapBit) {
  const struct {
    int32_t grid_x;
    uint32_t count_bits;
  } cases[] = {{15, 4U}, {31, 8U}};
  for (const auto& c : cases) {
    model::ModelParams p = pack::SmallTestParams();
    p.grid_vertices_x = c.grid_x;
    p.grid_vertices_y = 2 * kMaxFoldedRows - 1;
    ENUMS_EQUAL_INT(static_cast<int>(model::ModelStatus::kOk),
                    static_cast<int>(model::Validate(p)));
    UNSIGNED_LONGS_EQUAL(32U, FoldedRows(static_cast<uint32_t>(p.grid_vertices_y)));
    const auto set = UnstructuredSet(p, 4242U);
    const pack::PackResult packed = pack::EncodeTable(p, set);
    ENUMS_EQUAL_INT(static_cast<int>(pack::PackStatus::kOk), static_cast<int>(packed.status));
    TableView view;
    ENUMS_EQUAL_INT(static_cast<int>(TableStatus::kOk), static_cast<int>(Load(packed.blob, &view)));
    UNSIGNED_LONGS_EQUAL(c.count_bits, view.count_bits);
    int full_bitmaps = 0;
    for (int32_t slice = 0; slice < p.target_speed_count * p.heading_count; ++slice) {
      if (LoadU32(view.row_bitmaps + 4 * slice) == 0xFFFFFFFFU) ++full_bitmaps;
    }
    CHECK(full_bitmaps > 0);  // bit 31 (the top row) is a literal row somewhere
    const DecodeCheck check = DecodeEveryState(view, p, set, 31U);
    UNSIGNED_LONGS_EQUAL(0U, check.mismatches);
    UNSIGNED_LONGS_EQUAL(31U, check.max_rank);
    CHECK(check.rank_at_least > 0U);
    const pack::VerifyResult v = pack::VerifyTable(packed.blob, p, set);
    CHECK(v.Ok());
  }
}

TEST(PolicyTable, HeaderCarriesTheModel) {
  const model::ModelParams p = pack::SmallTestParams();
  const pack::PackResult packed = pack::EncodeTable(p, SyntheticSet(p, 2));
  TableView view;
  ENUMS_EQUAL_INT(static_cast<int>(TableStatus::kOk), static_cast<int>(Load(packed.blob, &view)));
  CHECK(model::ModelHash(p) == view.model_hash);
  LONGS_EQUAL(p.grid_vertices_x, view.grid_x);
  LONGS_EQUAL(p.grid_vertices_y, view.grid_y);
  LONGS_EQUAL(p.heading_count, view.heading_count);
  LONGS_EQUAL(p.target_speed_count, view.speed_count);
  for (int32_t s = 0; s < p.target_speed_count; ++s) {
    LONGS_EQUAL(p.target_speed_mm_s[s], view.params.target_speed_mm_s[s]);
  }
  CHECK(model::ModelHash(p) == model::ModelHash(view.params));
}

TEST(PolicyTable, ForeignModelIsRefused) {
  const model::ModelParams p = pack::SmallTestParams();
  const pack::PackResult packed = pack::EncodeTable(p, SyntheticSet(p, 2));
  TableView view;
  ENUMS_EQUAL_INT(
      static_cast<int>(TableStatus::kForeignModel),
      static_cast<int>(Load(packed.blob, model::ModelHash(model::Table1Params()), &view)));
  POINTERS_EQUAL(nullptr, view.run_data);
  ENUMS_EQUAL_INT(static_cast<int>(TableStatus::kOk),
                  static_cast<int>(Load(packed.blob, model::ModelHash(p), &view)));
}

TEST(PolicyTable, OutOfRangeArgumentsAndEmptyViewGiveZero) {
  const model::ModelParams p = pack::SmallTestParams();
  const pack::PackResult packed = pack::EncodeTable(p, SyntheticSet(p, 2));
  TableView view;
  ENUMS_EQUAL_INT(static_cast<int>(TableStatus::kOk), static_cast<int>(Load(packed.blob, &view)));
  const int32_t bad[][4] = {{-1, 0, 0, 0}, {3, 0, 0, 0},  {0, -1, 0, 0}, {0, 15, 0, 0},
                            {0, 0, -1, 0}, {0, 0, 11, 0}, {0, 0, 0, -1}, {0, 0, 0, 16}};
  // The refinement's entry point (ActionOf) has the same guards: it is a second copy of the
  // decoder.
  for (const auto& b : bad) {
    LONGS_EQUAL(0, Action(view, b[0], b[1], b[2], b[3]));
    LONGS_EQUAL(0, ActionOf(&view, b[0], b[1], b[2], b[3]));
  }
  const TableView empty;
  LONGS_EQUAL(0, Action(empty, 0, 0, 0, 0));
  LONGS_EQUAL(0, ActionOf(&empty, 0, 0, 0, 0));
}

TEST(PolicyTable, EncoderRefusesBadPolicies) {
  const model::ModelParams p = pack::SmallTestParams();
  auto set = SyntheticSet(p, 2);
  set[1][model::StateIndex(p, 3, 1, 5)] = static_cast<int8_t>(3);  // beyond +2
  ENUMS_EQUAL_INT(static_cast<int>(pack::PackStatus::kBadAction),
                  static_cast<int>(pack::EncodeTable(p, set).status));
  set = SyntheticSet(p, 2);
  int8_t& a = set[1][model::StateIndex(p, 3, 1, 5)];
  a = static_cast<int8_t>(a == 0 ? 1 : 0);  // breaks the mirror image of (3, 9, 11)
  ENUMS_EQUAL_INT(static_cast<int>(pack::PackStatus::kNotMirrorSymmetric),
                  static_cast<int>(pack::EncodeTable(p, set).status));
  set = SyntheticSet(p, 2);
  set.pop_back();
  ENUMS_EQUAL_INT(static_cast<int>(pack::PackStatus::kBadPolicyShape),
                  static_cast<int>(pack::EncodeTable(p, set).status));
  model::ModelParams big = p;
  big.grid_vertices_y = 65;  // 33 folded rows > kMaxFoldedRows
  ENUMS_EQUAL_INT(static_cast<int>(pack::PackStatus::kUnsupportedGeometry),
                  static_cast<int>(pack::EncodeTable(big, set).status));
}

// The header codec on a span shorter than a header: refused (false, or CRC 0), nothing read
// or written outside the span; a null output is refused too.
TEST(PolicyTable, HeaderCodecRefusesShortSpansAndNullOutput) {
  const model::ModelParams p = model::Table1Params();
  const std::vector<uint8_t> blob = pack::EncodeTable(p, SyntheticSet(p, 3)).blob;
  CHECK(blob.size() > kHeaderBytes);
  const std::span<const uint8_t> all(blob);
  const std::span<const uint8_t> short_span = all.subspan(0, kHeaderBytes - 1);
  TableHeader h{};
  CHECK(ParseHeader(all, &h));
  CHECK(h.total_bytes == blob.size());
  CHECK(h.header_crc == HeaderCrc(all));
  CHECK_FALSE(ParseHeader(all, nullptr));
  TableHeader untouched{};
  CHECK_FALSE(ParseHeader(short_span, &untouched));
  LONGS_EQUAL(0, untouched.total_bytes);
  LONGS_EQUAL(0, HeaderCrc(short_span));
  std::vector<uint8_t> out(kHeaderBytes, 0xA5);
  CHECK_FALSE(SerializeHeader(h, std::span<uint8_t>(out).subspan(0, kHeaderBytes - 1)));
  for (const uint8_t byte : out) LONGS_EQUAL(0xA5, byte);
  // At full size it writes the same header back.
  CHECK(SerializeHeader(h, std::span<uint8_t>(out)));
  CHECK(std::equal(out.begin(), out.end(), blob.begin()));
}

}  // namespace mdptrack::table
