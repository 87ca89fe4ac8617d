#include "gen/gen_support.hpp"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <span>

#include "mdptrack/table/crc32.hpp"
#include "table1.hpp"
#include "table_wind.hpp"

namespace mdptrack::gen {

const CommittedSet& Table1Set() {
  static const CommittedSet set{"table1", "tables/configs/table1.json",
                                "tables/generated/table1.bin", tables::Table1Blob,
                                model::Table1Params};
  return set;
}

const CommittedSet& TableWindSet() {
  static const CommittedSet set{"table_wind", "tables/configs/table_wind.json",
                                "tables/generated/table_wind.bin", tables::TableWindBlob,
                                model::TableWindParams};
  return set;
}

void WriteGeneratedHeader(std::ostream& out, const std::string& command,
                          const char* generator_source, const CommittedSet& set,
                          const table::TableView& view) {
  const std::span<const uint8_t> blob = set.blob();
  char hashes[96];
  std::snprintf(hashes, sizeof(hashes), "model hash 0x%016llx, CRC-32 0x%08x",
                static_cast<unsigned long long>(view.model_hash),
                static_cast<unsigned>(table::Crc32(blob)));
  out << "// GENERATED FILE, DO NOT EDIT. Made by `" << command << "` (" << generator_source
      << ")\n// from config " << set.config_path << " and table " << set.table_path << " ("
      << blob.size() << " bytes, " << hashes << ").\n";
}

void WriteBenchCasesHeader(std::ostream& out, const std::string& tool,
                           const std::string& cases_file, int samples,
                           const table::TableView& view) {
  const std::string source = "host_tools/gen/" + tool + ".cpp";
  WriteGeneratedHeader(out,
                       "build/host/bin/" + tool + " firmware/apps/bench/generated/" + cases_file +
                           " " + std::to_string(samples),
                       source.c_str(), Table1Set(), view);
}

std::optional<table::TableView> LoadSet(const CommittedSet& set, const char* tool) {
  table::TableView view;
  const table::TableStatus status = table::Load(set.blob(), model::ModelHash(set.params()), &view);
  if (status != table::TableStatus::kOk) {
    std::fprintf(stderr, "%s: %s load failed: %s\n", tool, set.name, table::StatusName(status));
    return std::nullopt;
  }
  return view;
}

reference::LookupCallback ReferenceLookup(const table::TableView& view) {
  return [&view](int32_t s, int32_t ix, int32_t iy, int32_t k) -> int32_t {
    return table::Action(view, s, ix, iy, k);
  };
}

std::optional<int> ParseSamples(int argc, char** argv, int index, int fallback, const char* tool) {
  const int samples = argc > index ? std::atoi(argv[index]) : fallback;
  if (samples < 10 || samples > 100000) {
    std::fprintf(stderr, "%s: samples must be in [10, 100000]\n", tool);
    return std::nullopt;
  }
  return samples;
}

std::optional<BenchCaseSetup> SetupBenchCases(int argc, char** argv, const char* tool) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s <out.hpp> [samples]\n", tool);
    return std::nullopt;
  }
  const std::optional<int> samples = ParseSamples(argc, argv, 2, 400, tool);
  const std::optional<table::TableView> view = LoadSet(Table1Set(), tool);
  if (!samples || !view) return std::nullopt;
  return BenchCaseSetup{*samples, *view, model::Table1Params()};
}

int RunBenchCaseGen(int argc, char** argv, const char* tool, BenchCaseWriter write) {
  const std::optional<BenchCaseSetup> setup = SetupBenchCases(argc, argv, tool);
  return setup ? write(*setup, argv[1]) : 2;
}

GridDraws::GridDraws(const model::ModelParams& params, uint32_t seed)
    : half_m(GridHalfWidthM(params)),
      rng(seed),
      pos(-half_m, half_m),
      speed(0.0, 12.0),
      heading(0, params.heading_count - 1) {}

int32_t Q16(double value) { return static_cast<int32_t>(std::lround(value * 65536.0)); }

double GridHalfWidthM(const model::ModelParams& params) {
  return (params.grid_vertices_x - 1) / 2 * params.cell_mm / 1000.0;
}

}  // namespace mdptrack::gen
