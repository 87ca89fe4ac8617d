#pragma once
/// What the generators of host_tools/gen share: the first lines of every file they write
/// (what made it, from what, and the hashes that pin the inputs, in the style of
/// tables/generated/table1.cpp), and the committed Table I table they read.

#include <cstdint>
#include <optional>
#include <ostream>
#include <random>
#include <string>

#include "mdptrack/model/model_params.hpp"
#include "mdptrack/table/policy_table.hpp"
#include "reference/corridor_reference.hpp"

namespace mdptrack::gen {

/// The committed Table I config and table the generators read (source-tree paths).
inline constexpr const char* kTable1ConfigPath = "tables/configs/table1.json";
inline constexpr const char* kTable1TablePath = "tables/generated/table1.bin";

/// Writes "// GENERATED FILE, DO NOT EDIT. Made by `<command>` (<generator source>)" and a
/// second line naming the config and table with the table's size, model hash and CRC-32.
/// `command` is the source-tree-relative command line that rewrites the committed file.
void WriteGeneratedHeader(std::ostream& out, const std::string& command,
                          const char* generator_source, const table::TableView& view);

/// WriteGeneratedHeader for a benchmark-case file of firmware/apps/bench/generated, made by
/// `build/host/bin/<tool> firmware/apps/bench/generated/<cases_file> <samples>` from
/// host_tools/gen/<tool>.cpp.
void WriteBenchCasesHeader(std::ostream& out, const std::string& tool,
                           const std::string& cases_file, int samples,
                           const table::TableView& view);

/// The committed Table I table, validated against Table1Params()' model hash; nullopt (and a
/// message on stderr naming `tool`) if it does not load.
[[nodiscard]] std::optional<table::TableView> LoadTable1(const char* tool);

/// The table's lookup as the double references take it (host_tools/reference).
[[nodiscard]] reference::LookupCallback ReferenceLookup(const table::TableView& view);

/// argv[index] as a sample count in [10, 100000], `fallback` when absent; nullopt (and a
/// message naming `tool`) when out of range.
[[nodiscard]] std::optional<int> ParseSamples(int argc, char** argv, int index, int fallback,
                                              const char* tool);

/// What the benchmark-case generators (refine_bench_gen, rollout_bench_gen) start from.
struct BenchCaseSetup {
  int samples = 0;            ///< How many cases to write.
  table::TableView view;      ///< The committed Table I table.
  model::ModelParams params;  ///< Its model, Table1Params().
};

/// The arguments `<tool> <out.hpp> [samples]` (400 samples when absent), the committed Table I
/// table and its model; nullopt (and a usage or error message naming `tool` on stderr) when an
/// argument is missing or out of range or the table does not load.
[[nodiscard]] std::optional<BenchCaseSetup> SetupBenchCases(int argc, char** argv,
                                                            const char* tool);

/// Writes a generator's cases to `out_path`; the generator's exit status.
using BenchCaseWriter = int (*)(const BenchCaseSetup& setup, const char* out_path);

/// A benchmark-case generator's main: SetupBenchCases, then `write` to argv[1]; 2 when the
/// setup fails.
[[nodiscard]] int RunBenchCaseGen(int argc, char** argv, const char* tool, BenchCaseWriter write);

/// The benchmark generators' random draws of states inside the grid: positions in [-half_m,
/// half_m] metres (GridHalfWidthM), speeds in [0, 12] m/s, heading indices of the model, all
/// from one Mersenne Twister seeded with `seed`.
struct GridDraws {
  GridDraws(const model::ModelParams& params, uint32_t seed);
  double half_m;
  std::mt19937 rng;
  std::uniform_real_distribution<double> pos;
  std::uniform_real_distribution<double> speed;
  std::uniform_int_distribution<int32_t> heading;
};

/// `value` in Q16, rounded to nearest.
[[nodiscard]] int32_t Q16(double value);

/// Half the grid's width, metres: states in [-half, half]^2 are inside the coarse grid.
[[nodiscard]] double GridHalfWidthM(const model::ModelParams& params);

}  // namespace mdptrack::gen
