// Host benchmark of the packed table: sizes per section (key: value lines).
// Usage: mdptrack_table_bench [table.bin]   (default: the committed tables/generated/table1.bin;
// with --synthetic, a synthetic Table I policy set instead).
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "config/default_paths.hpp"
#include "io/input_file.hpp"
#include "mdptrack/table/policy_table.hpp"
#include "pack/encoder.hpp"
#include "pack/synthetic_policy.hpp"

int main(int argc, char** argv) {
  using namespace mdptrack;
  std::vector<uint8_t> blob;
  std::string source;
  const std::string arg = argc > 1 ? argv[1] : config::DefaultTablePath().string();
  if (arg == "--synthetic") {
    const model::ModelParams p = model::Table1Params();
    std::vector<pack::SpeedActions> set;
    for (int32_t s = 0; s < p.target_speed_count; ++s) {
      set.push_back(pack::SyntheticSpeedActions(p, s, 3));
    }
    blob = pack::EncodeTable(p, set).blob;
    source = "synthetic";
  } else {
    std::string error;
    std::optional<std::vector<uint8_t>> read =
        io::ReadFileBounded(arg, io::kMaxTableFileBytes, "table", &error);
    if (!read) {
      std::fprintf(stderr, "%s\n", error.c_str());
      return 1;
    }
    blob = std::move(*read);
    source = arg;
  }
  table::TableView view;
  const table::TableStatus status = table::Load(blob, &view);
  if (status != table::TableStatus::kOk) {
    std::fprintf(stderr, "load failed: %s\n", table::StatusName(status));
    return 1;
  }
  const pack::TableSizes z = pack::MeasureTable(view);
  std::printf("table_source: %s\n", source.c_str());
  std::printf("table1_bytes: %zu\n", z.total_bytes);
  std::printf("table1_header_bytes: %zu\n", z.header_bytes);
  std::printf("table1_row_bitmap_bytes: %zu\n", z.row_bitmap_bytes);
  std::printf("table1_speed_base_bytes: %zu\n", z.speed_base_bytes);
  std::printf("table1_slice_offset_bytes: %zu\n", z.slice_offset_bytes);
  std::printf("table1_run_data_bytes: %zu\n", z.run_data_bytes);
  std::printf("table1_literal_rows: %zu\n", z.literal_rows);
  std::printf("table1_folded_rows: %zu\n", z.folded_rows);
  std::printf("table1_runs: %zu\n", z.runs);
  std::printf("table1_runs_per_literal_row: %.3f\n",
              z.literal_rows == 0
                  ? 0.0
                  : static_cast<double>(z.runs) / static_cast<double>(z.literal_rows));
  std::printf("table1_max_runs_per_row: %zu\n", z.max_runs_per_row);
  std::printf("table1_raw_3bit_bytes: %zu\n",
              static_cast<size_t>(view.speed_count) * model::StatesPerSpeed(view.params) * 3U / 8U);
  return 0;
}
