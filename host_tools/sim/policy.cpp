#include "sim/policy.hpp"

#include <fstream>
#include <system_error>

#include "config/default_paths.hpp"
#include "io/input_file.hpp"
#include "mdptrack/table/policy_table.hpp"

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

namespace {

/// Decodes every state of a packed table (lib/table): the format is lossless, so the actions
/// are the solver's.
PolicyLoadResult FromPackedTable(const std::filesystem::path& path,
                                 const std::vector<uint8_t>& blob) {
  PolicyLoadResult r;
  table::TableView view;
  const table::TableStatus st = table::Load(blob, &view);
  if (st != table::TableStatus::kOk) {
    r.error = "table " + path.string() + " refused: " + table::StatusName(st);
    return r;
  }
  DoublePolicy policy;
  policy.params = view.params;
  policy.model_hash = view.model_hash;
  const model::ModelParams& p = view.params;
  for (int32_t v = 0; v < p.target_speed_count; ++v) {
    SpeedPolicy sp{p.target_speed_mm_s[v], std::vector<int8_t>(model::StatesPerSpeed(p), 0)};
    for (int32_t k = 0; k < p.heading_count; ++k) {
      for (int32_t iy = 0; iy < p.grid_vertices_y; ++iy) {
        for (int32_t ix = 0; ix < p.grid_vertices_x; ++ix) {
          sp.action[model::StateIndex(p, ix, iy, k)] = table::Action(view, v, ix, iy, k);
        }
      }
    }
    policy.speeds.push_back(std::move(sp));
  }
  const std::string bad = CheckPolicy(policy);
  if (!bad.empty()) {
    r.error = "table " + path.string() + ": " + bad;
    return r;
  }
  r.policy = std::move(policy);
  return r;
}

}  // namespace

PolicyLoadResult LoadPolicy(const std::filesystem::path& path) {
  PolicyLoadResult r;
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) {
    r.error = "policy file not found: " + path.string();
    return r;
  }
  {
    std::ifstream in(path, std::ios::binary);
    char magic[8] = {};
    in.read(magic, sizeof magic);
    const bool packed = in.gcount() >= 4 && std::string(magic, 4) == "MDPT" &&
                        !(in.gcount() == 8 && std::string(magic, 7) == "MDPTPOL");
    if (packed) {
      const std::optional<std::vector<uint8_t>> blob =
          io::ReadFileBounded(path, io::kMaxTableFileBytes, "table", &r.error);
      if (!blob) return r;
      return FromPackedTable(path, *blob);
    }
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
  const auto p = config::DefaultTablePath();
  std::error_code ec;
  return std::filesystem::exists(p, ec) ? p : std::filesystem::path{};
}

}  // namespace mdptrack::sim
