#pragma once
/// The solver's policy as the double-precision reference lookup uses it.
///
/// A thin copy of what host_tools/solve's PolicySet holds (params, and per target speed the
/// action of every state at the flat index model::StateIndex), so the simulator does not
/// depend on the solver's internals; LoadPolicy converts a `.policy` file or a packed table.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "mdptrack/model/model_params.hpp"

namespace mdptrack::sim {

/// One target speed's policy.
struct SpeedPolicy {
  int32_t target_speed_mm_s = 0;
  std::vector<int8_t> action;  ///< Heading-index change per state, model::StateIndex order.
};

/// A solved policy set.
struct DoublePolicy {
  model::ModelParams params{};
  uint64_t model_hash = 0;
  std::vector<SpeedPolicy> speeds;  ///< Ascending target speeds.
};

/// Outcome of LoadPolicy.
struct PolicyLoadResult {
  std::optional<DoublePolicy> policy;
  std::string error;  ///< Set when policy is empty.
};

/// Reads a policy: a `mdptrack solve` output file (magic "MDPTPOL"), or a packed table set
/// (lib/table format, magic "MDPT", decoded losslessly state by state), and checks it: valid
/// params, hash match, one action vector of StatesPerSpeed entries per speed, every action
/// within +-MaxActionSteps.
[[nodiscard]] PolicyLoadResult LoadPolicy(const std::filesystem::path& path);

/// Checks a policy already in memory (the checks of LoadPolicy); empty string when fine.
[[nodiscard]] std::string CheckPolicy(const DoublePolicy& policy);

/// The default policy: the committed default set (config::DefaultTablePath(),
/// tables/generated/table_wind.bin) if it exists, else empty.
[[nodiscard]] std::filesystem::path DefaultPolicyPath();

}  // namespace mdptrack::sim
