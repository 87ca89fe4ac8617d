// Deterministic corruption of a small table: every byte flipped, every truncation, and
// mutations with the CRCs (and model hash) repaired so that the structural checks and the
// lookups see crafted data. Blobs live in exact-size heap buffers so ASan flags any read past
// the end.
#include <CppUTest/TestHarness.h>

#include <cstring>
#include <memory>
#include <vector>

#include "mdptrack/table/crc32.hpp"
#include "mdptrack/table/policy_table.hpp"
#include "pack/encoder.hpp"
#include "pack/synthetic_policy.hpp"

namespace mdptrack::table {
namespace {

std::vector<uint8_t> SmallBlob() {
  const model::ModelParams p = pack::SmallTestParams();
  std::vector<pack::SpeedActions> set;
  for (int32_t s = 0; s < p.target_speed_count; ++s) {
    set.push_back(pack::SyntheticSpeedActions(p, s, 5));
  }
  return pack::EncodeTable(p, set).blob;
}

// An exact-size copy of `bytes`, so ASan's redzone starts right after the last byte.
std::unique_ptr<uint8_t[]> ExactCopy(const std::vector<uint8_t>& bytes, size_t n) {
  auto copy = std::make_unique<uint8_t[]>(n == 0 ? 1 : n);
  if (n != 0) std::memcpy(copy.get(), bytes.data(), n);
  return copy;
}

void RepairHashAndCrcs(std::vector<uint8_t>* blob) {
  TableHeader h{};
  if (!ParseHeader(*blob, &h)) return;
  const uint64_t hash = model::ModelHash(h.params);
  StoreU32(blob->data() + offsets::kModelHash, static_cast<uint32_t>(hash));
  StoreU32(blob->data() + offsets::kModelHash + 4, static_cast<uint32_t>(hash >> 32));
  const std::span<const uint8_t> all(*blob);
  StoreU32(blob->data() + offsets::kPayloadCrc, Crc32(all.subspan(kHeaderBytes)));
  StoreU32(blob->data() + offsets::kHeaderCrc, HeaderCrc(all));
}

TableStatus ExpectedForFlip(size_t at) {
  if (at < 4) return TableStatus::kBadMagic;
  if (at < 8) return TableStatus::kBadVersion;
  if (at < 12) return TableStatus::kBadHeaderSize;
  if (at < 16) return TableStatus::kBadTotalSize;
  if (at < kHeaderBytes) return TableStatus::kBadHeaderCrc;
  return TableStatus::kBadPayloadCrc;
}

}  // namespace

TEST_GROUP(TableCorruption){};

TEST(TableCorruption, EveryFlippedByteIsRefusedWithItsCode) {
  const std::vector<uint8_t> blob = SmallBlob();
  CHECK(blob.size() > kHeaderBytes);
  for (size_t at = 0; at < blob.size(); ++at) {
    for (const uint8_t mask : {uint8_t{0x01}, uint8_t{0x80}, uint8_t{0xFF}}) {
      std::vector<uint8_t> bad = blob;
      bad[at] = static_cast<uint8_t>(bad[at] ^ mask);
      const auto copy = ExactCopy(bad, bad.size());
      TableView view;
      const TableStatus status = Load(std::span<const uint8_t>(copy.get(), bad.size()), &view);
      ENUMS_EQUAL_INT(static_cast<int>(ExpectedForFlip(at)), static_cast<int>(status));
      POINTERS_EQUAL(nullptr, view.run_data);
    }
  }
}

TEST(TableCorruption, EveryTruncationAndAnExtraByteAreRefused) {
  const std::vector<uint8_t> blob = SmallBlob();
  for (size_t n = 0; n < blob.size(); ++n) {
    const auto copy = ExactCopy(blob, n);
    TableView view;
    const TableStatus status = Load(std::span<const uint8_t>(copy.get(), n), &view);
    const TableStatus expected =
        n < kHeaderBytes ? TableStatus::kTooSmall : TableStatus::kBadTotalSize;
    ENUMS_EQUAL_INT(static_cast<int>(expected), static_cast<int>(status));
  }
  std::vector<uint8_t> longer = blob;
  longer.push_back(0);
  TableView view;
  ENUMS_EQUAL_INT(static_cast<int>(TableStatus::kBadTotalSize),
                  static_cast<int>(Load(longer, &view)));
}

// kLoadAlignBytes is 1: a blob at every offset of a 16-byte line loads, with the same view
// contents (the decoder reads every field with alignment-free loads).
TEST(TableCorruption, ABlobAtAnyAddressLoads) {
  LONGS_EQUAL(1, kLoadAlignBytes);
  const std::vector<uint8_t> blob = SmallBlob();
  TableView aligned;
  ENUMS_EQUAL_INT(static_cast<int>(TableStatus::kOk), static_cast<int>(Load(blob, &aligned)));
  std::vector<uint8_t> shifted(blob.size() + kBlobAlignBytes);
  int offsets_loaded = 0;
  for (size_t offset = 0; offset < kBlobAlignBytes; ++offset) {
    std::memcpy(shifted.data() + offset, blob.data(), blob.size());
    TableView view;
    ENUMS_EQUAL_INT(static_cast<int>(TableStatus::kOk),
                    static_cast<int>(Load(
                        std::span<const uint8_t>(shifted.data() + offset, blob.size()), &view)));
    LONGS_EQUAL(aligned.run_data_bytes, view.run_data_bytes);
    CHECK(model::ModelHash(view.params) == model::ModelHash(aligned.params));
    ++offsets_loaded;
  }
  LONGS_EQUAL(static_cast<long>(kBlobAlignBytes), offsets_loaded);
}

TEST(TableCorruption, NullOutputIsRefused) {
  const std::vector<uint8_t> blob = SmallBlob();
  CHECK(Load(blob, nullptr) != TableStatus::kOk);
}

// The run-data section of a blob (from its header).
SectionExtent RunData(const std::vector<uint8_t>& blob) {
  TableHeader h{};
  if (!ParseHeader(blob, &h)) return {0, 0};
  return h.sections[static_cast<int>(Section::kRunData)];
}

// The decoder reads run counts downward from a stream start and may read up to 3 bytes below
// the first record: the lead padding must be zero and every count area must lie above it.
TEST(TableCorruption, NonzeroLeadPaddingIsRefused) {
  const std::vector<uint8_t> blob = SmallBlob();
  const SectionExtent run = RunData(blob);
  CHECK(run.size > kLeadPadBytes + kReadPadBytes);
  for (uint32_t i = 0; i < kLeadPadBytes; ++i) {
    std::vector<uint8_t> bad = blob;
    bad[run.offset + i] = 0x5A;
    RepairHashAndCrcs(&bad);
    TableView view;
    ENUMS_EQUAL_INT(static_cast<int>(TableStatus::kBadSliceMap),
                    static_cast<int>(Load(bad, &view)));
    POINTERS_EQUAL(nullptr, view.run_data);
  }
}

// Run data too short to hold its closing read padding, inside the blob and with valid CRCs.
TEST(TableCorruption, RunDataShorterThanItsReadPaddingIsRefused) {
  const std::vector<uint8_t> blob = SmallBlob();
  const uint32_t run_size_at =
      offsets::kSections + 8 * static_cast<uint32_t>(Section::kRunData) + 4;
  for (uint32_t size = 0; size < kReadPadBytes; ++size) {
    std::vector<uint8_t> bad = blob;
    StoreU32(bad.data() + run_size_at, size);
    RepairHashAndCrcs(&bad);
    CHECK(RunData(bad).size == size);
    TableView view;
    ENUMS_EQUAL_INT(static_cast<int>(TableStatus::kBadSection), static_cast<int>(Load(bad, &view)));
    POINTERS_EQUAL(nullptr, view.run_data);
  }
}

TEST(TableCorruption, CountAreaReachingIntoTheLeadPaddingIsRefused) {
  const std::vector<uint8_t> blob = SmallBlob();
  TableHeader h{};
  CHECK(ParseHeader(blob, &h));
  const uint32_t slice0 = h.sections[static_cast<int>(Section::kSliceOffsets)].offset;
  const uint32_t off = LoadU16(blob.data() + slice0);
  CHECK(off >= 1U);  // the first slice has at least one count byte above the speed base
  for (uint32_t shorter = 1; shorter <= off; ++shorter) {
    std::vector<uint8_t> bad = blob;
    StoreU16(bad.data() + slice0, off - shorter);
    RepairHashAndCrcs(&bad);
    TableView view;
    ENUMS_EQUAL_INT(static_cast<int>(TableStatus::kBadSliceMap),
                    static_cast<int>(Load(bad, &view)));
  }
}

// A header whose CRC was recomputed over a changed model hash: the model is valid, its hash
// is not the stored one.
TEST(TableCorruption, AModelHashThatDoesNotMatchIsRefused) {
  std::vector<uint8_t> bad = SmallBlob();
  bad[offsets::kModelHash] = static_cast<uint8_t>(bad[offsets::kModelHash] ^ 0x01);
  StoreU32(bad.data() + offsets::kHeaderCrc, HeaderCrc(std::span<const uint8_t>(bad)));
  TableView view;
  ENUMS_EQUAL_INT(static_cast<int>(TableStatus::kBadModelHash), static_cast<int>(Load(bad, &view)));
  POINTERS_EQUAL(nullptr, view.run_data);
}

// `blob` with a header claiming a grid of gx x gy vertices: the model's grid, the header's
// grid, folded rows and start bits all consistent with it, hash and CRCs repaired (the records
// are the small table's).
std::vector<uint8_t> WithGrid(const std::vector<uint8_t>& blob, uint32_t gx, uint32_t gy) {
  TableHeader h{};
  CHECK(ParseHeader(blob, &h));
  h.params.grid_vertices_x = static_cast<int32_t>(gx);
  h.params.grid_vertices_y = static_cast<int32_t>(gy);
  h.grid_x = gx;
  h.grid_y = gy;
  h.folded_rows = FoldedRows(gy);
  h.start_bits = BitWidth(gx - 1U);
  std::vector<uint8_t> out = blob;
  CHECK(SerializeHeader(h, out));
  RepairHashAndCrcs(&out);
  return out;
}

// A valid model whose grid the format cannot hold (nx > 256, or more than 32 folded rows:
// ny > 63) is refused by the geometry check; the largest odd grids inside the limits pass it.
TEST(TableCorruption, AGridBeyondTheFormatLimitsIsRefused) {
  const std::vector<uint8_t> blob = SmallBlob();
  const auto nx_over = static_cast<uint32_t>(kMaxGridX) + 1U;            // 257
  const auto ny_over = 2U * static_cast<uint32_t>(kMaxFoldedRows) + 1U;  // 65: 33 folded rows
  const struct {
    uint32_t gx;
    uint32_t gy;
    bool refused;
  } cases[] = {{nx_over, 11U, true},
               {nx_over - 2U, 11U, false},
               {15U, ny_over, true},
               {15U, ny_over - 2U, false}};
  for (const auto& c : cases) {
    const std::vector<uint8_t> bad = WithGrid(blob, c.gx, c.gy);
    TableHeader h{};
    CHECK(ParseHeader(bad, &h));
    ENUMS_EQUAL_INT(static_cast<int>(model::ModelStatus::kOk),
                    static_cast<int>(model::Validate(h.params)));
    TableView view;
    const TableStatus status = Load(bad, &view);
    if (c.refused) {
      ENUMS_EQUAL_INT(static_cast<int>(TableStatus::kBadGeometry), static_cast<int>(status));
      POINTERS_EQUAL(nullptr, view.run_data);
    } else {
      CHECK(status != TableStatus::kBadGeometry);
    }
  }
}

// With fewer than 32 folded rows, a bitmap bit beyond the rows (any of them, in the first and
// the last slice) is refused.
TEST(TableCorruption, RowBitmapBitsBeyondTheFoldedRowsAreRefused) {
  const std::vector<uint8_t> blob = SmallBlob();
  TableHeader h{};
  CHECK(ParseHeader(blob, &h));
  const uint32_t rows = h.folded_rows;
  CHECK(rows < 32U);
  const SectionExtent bitmaps = h.sections[static_cast<int>(Section::kRowBitmaps)];
  const uint32_t slices = bitmaps.size / 4U;
  CHECK(slices > 1U);
  int refused = 0;
  for (const uint32_t slice : {0U, slices - 1U}) {
    for (uint32_t bit = rows; bit < 32U; ++bit) {
      std::vector<uint8_t> bad = blob;
      uint8_t* word = bad.data() + bitmaps.offset + 4U * slice;
      StoreU32(word, LoadU32(word) | (1U << bit));
      RepairHashAndCrcs(&bad);
      TableView view;
      ENUMS_EQUAL_INT(static_cast<int>(TableStatus::kBadSliceMap),
                      static_cast<int>(Load(bad, &view)));
      POINTERS_EQUAL(nullptr, view.run_data);
      ++refused;
    }
  }
  LONGS_EQUAL(2 * static_cast<int>(32U - rows), refused);
}

// Sets `bits` bits of the LSB-first bit stream at `data` from bit `pos` to `value`.
void StoreBits(uint8_t* data, uint32_t pos, uint32_t bits, uint32_t value) {
  for (uint32_t i = 0; i < bits; ++i) {
    const uint32_t at = pos + i;
    const auto mask = static_cast<uint8_t>(1U << (at & 7U));
    if ((value >> i) & 1U) {
      data[at >> 3] = static_cast<uint8_t>(data[at >> 3] | mask);
    } else {
      data[at >> 3] = static_cast<uint8_t>(data[at >> 3] & ~mask);
    }
  }
}

// 7 actions: steps take 3 bits but only 0..5 exist (code = previous + 1 + step, mod 7), so the
// step codes 6 and 7 of a run field are refused; every step in range loads (it still names an
// action that differs from the previous run's).
TEST(TableCorruption, AStepBeyondTheActionCountIsRefused) {
  model::ModelParams p = pack::SmallTestParams();
  p.action_count = 7;
  std::vector<pack::SpeedActions> set;
  for (int32_t s = 0; s < p.target_speed_count; ++s) {
    set.push_back(pack::SyntheticSpeedActions(p, s, 5));
  }
  const pack::PackResult packed = pack::EncodeTable(p, set);
  ENUMS_EQUAL_INT(static_cast<int>(pack::PackStatus::kOk), static_cast<int>(packed.status));
  CHECK(pack::VerifyTable(packed.blob, p, set).Ok());
  const std::vector<uint8_t>& blob = packed.blob;
  TableView view;
  ENUMS_EQUAL_INT(static_cast<int>(TableStatus::kOk), static_cast<int>(Load(blob, &view)));
  UNSIGNED_LONGS_EQUAL(3U, view.step_bits);
  // The first slice whose row 0 has a second run: its first run field follows row 0's first
  // action code at the stream start.
  const auto run_data_at = static_cast<uint32_t>(view.run_data - blob.data());
  uint32_t stream_at = 0;
  for (int32_t s = 0; s < view.speed_count && stream_at == 0U; ++s) {
    for (int32_t k = 0; k < view.heading_count && stream_at == 0U; ++k) {
      const auto slice = static_cast<uint32_t>(s * view.heading_count + k);
      const uint32_t at =
          LoadU32(view.speed_bases + 4 * s) + LoadU16(view.slice_offsets + 2U * slice);
      const uint32_t below = view.run_data[at - 1U];
      const uint32_t more_runs = view.count_bits == 4U ? below >> 4 : below;
      if (more_runs > 0U) stream_at = run_data_at + at;
    }
  }
  CHECK(stream_at != 0U);
  const uint32_t step_pos = view.action_bits;  // the field's low step_bits bits
  int refused = 0;
  int loaded = 0;
  for (uint32_t step = 0; step < (1U << view.step_bits); ++step) {
    std::vector<uint8_t> bad = blob;
    StoreBits(bad.data() + stream_at, step_pos, view.step_bits, step);
    RepairHashAndCrcs(&bad);
    TableView crafted;
    const TableStatus status = Load(bad, &crafted);
    if (step + 2U > static_cast<uint32_t>(p.action_count)) {
      ENUMS_EQUAL_INT(static_cast<int>(TableStatus::kBadRowData), static_cast<int>(status));
      POINTERS_EQUAL(nullptr, crafted.run_data);
      ++refused;
    } else {
      ENUMS_EQUAL_INT(static_cast<int>(TableStatus::kOk), static_cast<int>(status));
      ++loaded;
    }
  }
  LONGS_EQUAL(2, refused);
  LONGS_EQUAL(6, loaded);
}

// Crafted blobs that pass both CRCs and the hash: either refused (with an empty view) or
// every lookup stays in range (and, under ASan, inside the buffer).
TEST(TableCorruption, CraftedBlobsWithValidCrcsStayInBounds) {
  const std::vector<uint8_t> blob = SmallBlob();
  const model::ModelParams p = pack::SmallTestParams();
  size_t structural_refusals = 0;
  size_t accepted = 0;
  for (size_t at = 0; at < blob.size(); ++at) {
    if (at == offsets::kHeaderCrc || at == offsets::kPayloadCrc) continue;
    for (const uint8_t mask : {uint8_t{0x01}, uint8_t{0x10}, uint8_t{0xFF}}) {
      std::vector<uint8_t> bad = blob;
      bad[at] = static_cast<uint8_t>(bad[at] ^ mask);
      RepairHashAndCrcs(&bad);
      const auto copy = ExactCopy(bad, bad.size());
      TableView view;
      const TableStatus status = Load(std::span<const uint8_t>(copy.get(), bad.size()), &view);
      if (status != TableStatus::kOk) {
        POINTERS_EQUAL(nullptr, view.run_data);
        if (status == TableStatus::kBadSliceMap || status == TableStatus::kBadRowData) {
          ++structural_refusals;
        }
        continue;
      }
      ++accepted;
      const int32_t limit = (view.action_count - 1) / 2;
      for (int32_t s = 0; s < view.speed_count; ++s) {
        for (int32_t k = 0; k < view.heading_count; ++k) {
          for (int32_t iy = 0; iy < view.grid_y; ++iy) {
            for (int32_t ix = 0; ix < view.grid_x; ++ix) {
              const int8_t a = Action(view, s, ix, iy, k);
              CHECK(a >= -limit && a <= limit);
            }
          }
        }
      }
    }
  }
  // Both outcomes must occur, or the mutations did not reach the decoder's checks.
  CHECK(structural_refusals > 0);
  CHECK(accepted > 0);
  (void)p;
}

}  // namespace mdptrack::table
