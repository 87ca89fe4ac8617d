#pragma once
/// What the generators of host_tools/gen share: the first lines of every file they write
/// (what made it, from what, and the hashes that pin the inputs, in the style of
/// tables/generated/table1.cpp), and the committed tables they read: the benchmark cases use
/// Table I, the guide firmware's goldens the default set it ships.

#include <cstdint>
#include <optional>
#include <ostream>
#include <random>
#include <span>
#include <string>

#include "mdptrack/model/model_params.hpp"
#include "mdptrack/table/policy_table.hpp"
#include "reference/corridor_reference.hpp"

namespace mdptrack::gen {

/// A committed table set (tables/generated) as the generators read it.
struct CommittedSet {
  const char* name;         ///< For messages, e.g. "table1".
  const char* config_path;  ///< Source-tree path of its config.
  const char* table_path;   ///< Source-tree path of its .bin.
  std::span<const uint8_t> (*blob)();
  model::ModelParams (*params)();
};

/// Table I (tables/generated/table1.*), 0..12 m/s: the benchmark cases' table.
[[nodiscard]] const CommittedSet& Table1Set();

/// The default set (tables/generated/table_wind.*), 0..20 m/s: the guide firmware's table.
[[nodiscard]] const CommittedSet& TableWindSet();

/// Writes "// GENERATED FILE, DO NOT EDIT. Made by `<command>` (<generator source>)" and a
/// second line naming the set's config and table with the table's size, model hash and
/// CRC-32. `command` is the source-tree-relative command line that rewrites the committed file.
void WriteGeneratedHeader(std::ostream& out, const std::string& command,
                          const char* generator_source, const CommittedSet& set,
                          const table::TableView& view);

/// WriteGeneratedHeader for a benchmark-case file of firmware/apps/bench/generated, made by
/// `build/host/bin/<tool> firmware/apps/bench/generated/<cases_file> <samples>` from
/// host_tools/gen/<tool>.cpp.
void WriteBenchCasesHeader(std::ostream& out, const std::string& tool,
                           const std::string& cases_file, int samples,
                           const table::TableView& view);

/// The set's table, validated against its model's hash; nullopt (and a message on stderr
/// naming `tool`) if it does not load.
[[nodiscard]] std::optional<table::TableView> LoadSet(const CommittedSet& set, const char* tool);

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
