#pragma once
/// The solver's policy as the double-precision reference lookup uses it.
///
/// A thin copy of what host_tools/solve's PolicySet holds (params, and per target speed the
/// action of every state at the flat index model::StateIndex), so the simulator does not
/// depend on the solver's internals; LoadPolicy converts a `.policy` file.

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

/// Reads a `mdptrack solve` output file and checks it: valid params, hash match, one action
/// vector of StatesPerSpeed entries per speed, every action within +-MaxActionSteps.
[[nodiscard]] PolicyLoadResult LoadPolicy(const std::filesystem::path& path);

/// Checks a policy already in memory (the checks of LoadPolicy); empty string when fine.
[[nodiscard]] std::string CheckPolicy(const DoublePolicy& policy);

/// The default policy file: `<source>/tables/generated/table1.policy` if the project commits
/// one, else empty.
[[nodiscard]] std::filesystem::path DefaultPolicyPath();

}  // namespace mdptrack::sim
