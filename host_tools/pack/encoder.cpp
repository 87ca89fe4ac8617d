#include "pack/encoder.hpp"

#include <algorithm>
#include <bit>
#include <cstdio>

#include "mdptrack/table/crc32.hpp"
#include "mdptrack/table/table_format.hpp"

namespace mdptrack::pack {
namespace {

using table::kHeaderBytes;

class BitWriter {
 public:
  explicit BitWriter(std::vector<uint8_t>* out) : out_(out) {}
  void Put(uint32_t value, uint32_t bits) {
    for (uint32_t i = 0; i < bits; ++i) {
      if (bit_ == 0) out_->push_back(0);
      if (((value >> i) & 1U) != 0U)
        out_->back() = static_cast<uint8_t>(out_->back() | (1U << bit_));
      bit_ = (bit_ + 1U) & 7U;
    }
  }

 private:
  std::vector<uint8_t>* out_;
  uint32_t bit_ = 0;
};

struct Run {
  uint32_t start_x;
  uint32_t code;
};

PackResult Refuse(PackStatus status, std::string message) {
  PackResult r;
  r.status = status;
  r.message = std::move(message);
  return r;
}

}  // namespace

const char* PackStatusName(PackStatus status) {
  switch (status) {
    case PackStatus::kOk:
      return "ok";
    case PackStatus::kBadModel:
      return "bad_model";
    case PackStatus::kUnsupportedGeometry:
      return "unsupported_geometry";
    case PackStatus::kBadPolicyShape:
      return "bad_policy_shape";
    case PackStatus::kBadAction:
      return "bad_action";
    case PackStatus::kNotMirrorSymmetric:
      return "not_mirror_symmetric";
    case PackStatus::kSpeedTooLarge:
      return "speed_too_large";
  }
  return "unknown";
}

PackResult EncodeTable(const model::ModelParams& p, std::span<const SpeedActions> actions) {
  if (model::Validate(p) != model::ModelStatus::kOk) {
    return Refuse(PackStatus::kBadModel, "model parameters fail model::Validate");
  }
  const auto gx = static_cast<uint32_t>(p.grid_vertices_x);
  const auto gy = static_cast<uint32_t>(p.grid_vertices_y);
  const auto headings = static_cast<uint32_t>(p.heading_count);
  const auto speeds = static_cast<uint32_t>(p.target_speed_count);
  const uint32_t rows = table::FoldedRows(gy);
  if (gx > static_cast<uint32_t>(table::kMaxGridX) ||
      rows > static_cast<uint32_t>(table::kMaxFoldedRows)) {
    return Refuse(PackStatus::kUnsupportedGeometry, "grid too large for the table format");
  }
  if (actions.size() != speeds) {
    return Refuse(PackStatus::kBadPolicyShape, "speed count differs from the model");
  }
  const size_t states = model::StatesPerSpeed(p);
  const int32_t max_steps = model::MaxActionSteps(p);
  const auto center = static_cast<int32_t>(gy / 2U);
  for (uint32_t s = 0; s < speeds; ++s) {
    if (actions[s].size() != states) {
      return Refuse(PackStatus::kBadPolicyShape, "states per speed differ from the model");
    }
    for (size_t i = 0; i < states; ++i) {
      if (actions[s][i] < -max_steps || actions[s][i] > max_steps) {
        return Refuse(PackStatus::kBadAction, "action out of range at speed " + std::to_string(s) +
                                                  " state " + std::to_string(i));
      }
    }
    for (int32_t k = 0; k < p.heading_count; ++k) {
      const int32_t mk = k == 0 ? 0 : p.heading_count - k;
      for (int32_t iy = 0; iy < center; ++iy) {
        for (int32_t ix = 0; ix < p.grid_vertices_x; ++ix) {
          const int8_t a = actions[s][model::StateIndex(p, ix, iy, k)];
          const int8_t m = actions[s][model::StateIndex(p, ix, p.grid_vertices_y - 1 - iy, mk)];
          if (a != -m) {
            return Refuse(PackStatus::kNotMirrorSymmetric,
                          "speed " + std::to_string(s) + " ix " + std::to_string(ix) + " iy " +
                              std::to_string(iy) + " heading " + std::to_string(k));
          }
        }
      }
    }
  }

  // Rows as runs; literal rows differ from the row below them.
  std::vector<uint32_t> bitmaps(speeds * headings, 0);
  std::vector<std::vector<std::vector<Run>>> literal(speeds * headings);
  size_t max_runs = 1;
  for (uint32_t s = 0; s < speeds; ++s) {
    for (uint32_t k = 0; k < headings; ++k) {
      const uint32_t slice = s * headings + k;
      std::vector<int8_t> previous;
      for (uint32_t r = 0; r < rows; ++r) {
        std::vector<int8_t> row(gx);
        for (uint32_t ix = 0; ix < gx; ++ix) {
          row[ix] = actions[s][model::StateIndex(p, static_cast<int32_t>(ix),
                                                 center + static_cast<int32_t>(r),
                                                 static_cast<int32_t>(k))];
        }
        if (r != 0 && row == previous) continue;
        bitmaps[slice] |= 1U << r;
        std::vector<Run> runs;
        for (uint32_t ix = 0; ix < gx; ++ix) {
          if (ix == 0 || row[ix] != row[ix - 1]) {
            runs.push_back({ix, static_cast<uint32_t>(row[ix] + max_steps)});
          }
        }
        max_runs = std::max(max_runs, runs.size());
        literal[slice].push_back(std::move(runs));
        previous = std::move(row);
      }
    }
  }
  const uint32_t count_bits = max_runs <= 16 ? 4U : 8U;
  const uint32_t start_bits = table::BitWidth(gx - 1U);
  const uint32_t action_bits = table::BitWidth(static_cast<uint32_t>(p.action_count) - 1U);
  const auto action_count = static_cast<uint32_t>(p.action_count);
  const uint32_t step_bits = table::StepBits(action_count);

  std::vector<uint8_t> data(table::kLeadPadBytes, 0);
  std::vector<uint32_t> speed_bases(speeds, 0);
  std::vector<uint32_t> slice_offsets(speeds * headings, 0);
  for (uint32_t s = 0; s < speeds; ++s) {
    speed_bases[s] = static_cast<uint32_t>(data.size());
    for (uint32_t k = 0; k < headings; ++k) {
      const uint32_t slice = s * headings + k;
      // Run counts backward, ending at the stream start: count j occupies the bits
      // [B - (j + 1) * count_bits, B - j * count_bits) of the count bytes read as one
      // little-endian number of B bits.
      const size_t literal_rows = literal[slice].size();
      const size_t count_bytes = (literal_rows * count_bits + 7U) / 8U;
      std::vector<uint8_t> counts(count_bytes, 0);
      for (size_t j = 0; j < literal_rows; ++j) {
        const auto field = static_cast<uint32_t>(literal[slice][j].size() - 1U);
        const size_t top_bit = 8U * count_bytes - (j + 1U) * count_bits;  // field's low bit
        const size_t byte = top_bit / 8U;
        counts[byte] = static_cast<uint8_t>(counts[byte] | (field << (top_bit % 8U)));
      }
      data.insert(data.end(), counts.begin(), counts.end());
      const size_t offset = data.size() - speed_bases[s];
      if (offset > 0xFFFFU) {
        return Refuse(PackStatus::kSpeedTooLarge, "speed " + std::to_string(s) + " over 64 KiB");
      }
      slice_offsets[slice] = static_cast<uint32_t>(offset);
      BitWriter stream(&data);
      for (const auto& runs : literal[slice]) {
        stream.Put(runs[0].code, action_bits);
        for (size_t i = 1; i < runs.size(); ++i) {
          // Consecutive runs differ: code = (previous + 1 + step) mod action_count.
          const uint32_t step =
              (runs[i].code + 2U * action_count - runs[i - 1].code - 1U) % action_count;
          stream.Put((runs[i].start_x << step_bits) | step, start_bits + step_bits);
        }
      }
    }
  }
  data.insert(data.end(), table::kReadPadBytes, 0);

  table::TableHeader h{};
  h.magic = table::kMagic;
  h.version = table::kFormatVersion;
  h.header_bytes = kHeaderBytes;
  h.model_hash = model::ModelHash(p);
  h.speed_count = speeds;
  h.heading_count = headings;
  h.action_count = static_cast<uint32_t>(p.action_count);
  h.grid_x = gx;
  h.grid_y = gy;
  h.folded_rows = rows;
  h.count_bits = count_bits;
  h.start_bits = start_bits;
  h.action_bits = action_bits;
  h.step_bits = step_bits;
  h.flags = table::kFlagMirrorFolded;
  h.params = p;
  const auto slices = speeds * headings;
  uint32_t at = kHeaderBytes;
  const uint32_t sizes[table::kSectionCount] = {4U * slices, 4U * speeds, 2U * slices,
                                                static_cast<uint32_t>(data.size())};
  for (int i = 0; i < table::kSectionCount; ++i) {
    h.sections[i] = {at, sizes[i]};
    at += sizes[i];
  }
  h.total_bytes = at;

  PackResult result;
  result.blob.assign(at, 0);
  uint8_t* b = result.blob.data();
  for (uint32_t i = 0; i < slices; ++i) {
    table::StoreU32(b + h.sections[0].offset + 4U * i, bitmaps[i]);
    table::StoreU16(b + h.sections[2].offset + 2U * i, slice_offsets[i]);
  }
  for (uint32_t s = 0; s < speeds; ++s) {
    table::StoreU32(b + h.sections[1].offset + 4U * s, speed_bases[s]);
  }
  std::copy(data.begin(), data.end(), b + h.sections[3].offset);
  const std::span<const uint8_t> blob(result.blob);
  h.payload_crc = table::Crc32(blob.subspan(kHeaderBytes));
  if (!table::SerializeHeader(h, result.blob)) return Refuse(PackStatus::kBadModel, "header");
  h.header_crc = table::HeaderCrc(blob);
  table::StoreU32(b + table::offsets::kHeaderCrc, h.header_crc);
  return result;
}

VerifyResult VerifyTable(std::span<const uint8_t> blob, const model::ModelParams& p,
                         std::span<const SpeedActions> actions) {
  VerifyResult v;
  table::TableView view;
  v.load_status = table::Load(blob, model::ModelHash(p), &view);
  if (v.load_status != table::TableStatus::kOk) return v;
  if (actions.size() != static_cast<size_t>(p.target_speed_count)) {
    v.mismatches = 1;
    return v;
  }
  for (int32_t s = 0; s < p.target_speed_count; ++s) {
    if (actions[static_cast<size_t>(s)].size() != model::StatesPerSpeed(p)) {
      ++v.mismatches;
      continue;
    }
    for (int32_t k = 0; k < p.heading_count; ++k) {
      for (int32_t iy = 0; iy < p.grid_vertices_y; ++iy) {
        for (int32_t ix = 0; ix < p.grid_vertices_x; ++ix) {
          ++v.states_checked;
          if (table::Action(view, s, ix, iy, k) !=
              actions[static_cast<size_t>(s)][model::StateIndex(p, ix, iy, k)]) {
            ++v.mismatches;
          }
        }
      }
    }
  }
  return v;
}

TableSizes MeasureTable(const table::TableView& t) {
  TableSizes z;
  z.total_bytes = t.total_bytes;
  z.header_bytes = kHeaderBytes;
  z.row_bitmap_bytes = t.sections[0].size;
  z.speed_base_bytes = t.sections[1].size;
  z.slice_offset_bytes = t.sections[2].size;
  z.run_data_bytes = t.sections[3].size;
  const uint32_t rows = table::FoldedRows(static_cast<uint32_t>(t.grid_y));
  for (int32_t s = 0; s < t.speed_count; ++s) {
    for (int32_t k = 0; k < t.heading_count; ++k) {
      const auto slice = static_cast<uint32_t>(s * t.heading_count + k);
      const uint32_t bitmap = table::LoadU32(t.row_bitmaps + 4U * slice);
      const uint8_t* stream = t.run_data +
                              table::LoadU32(t.speed_bases + 4U * static_cast<uint32_t>(s)) +
                              table::LoadU16(t.slice_offsets + 2U * slice);
      const auto literal = static_cast<uint32_t>(std::popcount(bitmap));
      z.literal_rows += literal;
      z.folded_rows += rows;
      for (uint32_t j = 0; j < literal; ++j) {
        // Counts are stored backward below the stream (table_format.hpp).
        const uint32_t field =
            t.count_bits == 4U
                ? (uint32_t{stream[-1 - static_cast<ptrdiff_t>(j / 2)]} >> (4U * (~j & 1U))) & 0xFU
                : stream[-1 - static_cast<ptrdiff_t>(j)];
        z.runs += field + 1U;
        z.max_runs_per_row = std::max<size_t>(z.max_runs_per_row, field + 1U);
      }
    }
  }
  return z;
}

}  // namespace mdptrack::pack
