#include "mdptrack/table/policy_table.hpp"
#include "mdptrack/table/table_format.hpp"

#include <CppUTest/TestHarness.h>

#include <algorithm>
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
TEST(PolicyTable, UnstructuredPolicyRoundTripsWithWideCounts) {
  model::ModelParams p = pack::SmallTestParams();
  p.grid_vertices_x = 31;  // room for more than 16 runs per row
  std::vector<pack::SpeedActions> set;
  uint32_t state = 12345U;
  for (int32_t s = 0; s < p.target_speed_count; ++s) {
    pack::SpeedActions a(model::StatesPerSpeed(p));
    for (auto& v : a) {
      state = state * 1664525U + 1013904223U;
      v = static_cast<int8_t>(static_cast<int32_t>((state >> 24) % 5U) - 2);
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
  const pack::PackResult packed = pack::EncodeTable(p, set);
  ENUMS_EQUAL_INT(static_cast<int>(pack::PackStatus::kOk), static_cast<int>(packed.status));
  TableView view;
  ENUMS_EQUAL_INT(static_cast<int>(TableStatus::kOk), static_cast<int>(Load(packed.blob, &view)));
  UNSIGNED_LONGS_EQUAL(8U, view.count_bits);
  UNSIGNED_LONGS_EQUAL(0U, pack::VerifyTable(packed.blob, p, set).mismatches);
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
