#include "sim/policy.hpp"

#include <system_error>

#include "config/default_paths.hpp"

#if __has_include("solve/policy_file.hpp")
#include "solve/policy_file.hpp"
#define MDPTRACK_SIM_HAVE_SOLVER 1
#else
#define MDPTRACK_SIM_HAVE_SOLVER 0
#endif

namespace mdptrack::sim {

std::string CheckPolicy(const DoublePolicy& policy) {
  if (model::Validate(policy.params) != model::ModelStatus::kOk) return "invalid model params";
  if (policy.model_hash != model::ModelHash(policy.params)) return "model hash mismatch";
  if (policy.speeds.empty()) return "no target speeds";
  const size_t states = model::StatesPerSpeed(policy.params);
  const int32_t lim = model::MaxActionSteps(policy.params);
  for (size_t i = 0; i < policy.speeds.size(); ++i) {
    const SpeedPolicy& s = policy.speeds[i];
    if (i > 0 && s.target_speed_mm_s <= policy.speeds[i - 1].target_speed_mm_s) {
      return "target speeds not ascending";
    }
    if (s.action.size() != states) return "action vector has the wrong size";
    for (const int8_t act : s.action) {
      if (act < -lim || act > lim) return "action out of range";
    }
  }
  return {};
}

PolicyLoadResult LoadPolicy(const std::filesystem::path& path) {
  PolicyLoadResult r;
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) {
    r.error = "policy file not found: " + path.string();
    return r;
  }
#if MDPTRACK_SIM_HAVE_SOLVER
  std::string error;
  std::optional<solve::PolicySet> set = solve::ReadPolicyFile(path, &error);
  if (!set) {
    r.error = "cannot read policy " + path.string() + ": " + error;
    return r;
  }
  DoublePolicy policy;
  policy.params = set->params;
  policy.model_hash = set->model_hash;
  for (auto& s : set->speeds) policy.speeds.push_back({s.target_speed_mm_s, std::move(s.action)});
  const std::string bad = CheckPolicy(policy);
  if (!bad.empty()) {
    r.error = "policy " + path.string() + ": " + bad;
    return r;
  }
  r.policy = std::move(policy);
#else
  r.error = "this build has no policy reader (host_tools/solve missing)";
#endif
  return r;
}

std::filesystem::path DefaultPolicyPath() {
  const auto p = config::SourceDir() / "tables" / "generated" / "table1.policy";
  std::error_code ec;
  return std::filesystem::exists(p, ec) ? p : std::filesystem::path{};
}

}  // namespace mdptrack::sim
