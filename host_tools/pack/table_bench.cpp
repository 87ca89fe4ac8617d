// Host benchmark of the packed table: sizes per section (key: value lines).
// Usage: mdptrack_table_bench [table.bin | --synthetic]
//   no argument   both committed sets: keys table1_* (tables/generated/table1.bin, Table I)
//                 and table_wind_* (tables/generated/table_wind.bin, the default set)
//   table.bin     that file, keys table_*
//   --synthetic   a synthetic Table I policy set, keys table_*
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "config/default_paths.hpp"
#include "io/input_file.hpp"
#include "mdptrack/table/policy_table.hpp"
#include "pack/encoder.hpp"
#include "pack/synthetic_policy.hpp"

namespace {

using namespace mdptrack;

// Prints the section sizes of `blob` with keys <prefix>_*; 1 (and a line on stderr) when it
// does not load.
int Report(const std::vector<uint8_t>& blob, const std::string& source, const char* prefix) {
  table::TableView view;
  const table::TableStatus status = table::Load(blob, &view);
  if (status != table::TableStatus::kOk) {
    std::fprintf(stderr, "%s: load failed: %s\n", source.c_str(), table::StatusName(status));
    return 1;
  }
  const pack::TableSizes z = pack::MeasureTable(view);
  const auto key = [prefix](const char* name) { return std::string(prefix) + "_" + name; };
  const auto print = [&key](const char* name, size_t value) {
    std::printf("%s: %zu\n", key(name).c_str(), value);
  };
  std::printf("%s: %s\n", key("source").c_str(), source.c_str());
  print("bytes", z.total_bytes);
  print("speeds", static_cast<size_t>(view.speed_count));
  print("header_bytes", z.header_bytes);
  print("row_bitmap_bytes", z.row_bitmap_bytes);
  print("speed_base_bytes", z.speed_base_bytes);
  print("slice_offset_bytes", z.slice_offset_bytes);
  print("run_data_bytes", z.run_data_bytes);
  print("literal_rows", z.literal_rows);
  print("folded_rows", z.folded_rows);
  print("runs", z.runs);
  std::printf("%s: %.3f\n", key("runs_per_literal_row").c_str(),
              z.literal_rows == 0
                  ? 0.0
                  : static_cast<double>(z.runs) / static_cast<double>(z.literal_rows));
  print("max_runs_per_row", z.max_runs_per_row);
  print("raw_3bit_bytes",
        static_cast<size_t>(view.speed_count) * model::StatesPerSpeed(view.params) * 3U / 8U);
  return 0;
}

// Reads `path` within the table cap; nullopt (and a line on stderr) on failure.
std::optional<std::vector<uint8_t>> ReadTable(const std::string& path) {
  std::string error;
  std::optional<std::vector<uint8_t>> read =
      io::ReadFileBounded(path, io::kMaxTableFileBytes, "table", &error);
  if (!read) std::fprintf(stderr, "%s\n", error.c_str());
  return read;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 2) {
    std::fprintf(stderr, "usage: mdptrack_table_bench [table.bin | --synthetic]\n");
    return 2;
  }
  if (argc == 2 && std::string(argv[1]) == "--synthetic") {
    const model::ModelParams p = model::Table1Params();
    std::vector<pack::SpeedActions> set;
    for (int32_t s = 0; s < p.target_speed_count; ++s) {
      set.push_back(pack::SyntheticSpeedActions(p, s, 3));
    }
    return Report(pack::EncodeTable(p, set).blob, "synthetic", "table");
  }
  if (argc == 2) {
    const std::optional<std::vector<uint8_t>> blob = ReadTable(argv[1]);
    return blob ? Report(*blob, argv[1], "table") : 1;
  }
  const struct {
    std::filesystem::path path;
    const char* prefix;
  } sets[] = {{config::Table1TablePath(), "table1"}, {config::DefaultTablePath(), "table_wind"}};
  for (const auto& set : sets) {
    const std::optional<std::vector<uint8_t>> blob = ReadTable(set.path.string());
    if (!blob || Report(*blob, set.path.string(), set.prefix) != 0) return 1;
  }
  return 0;
}
