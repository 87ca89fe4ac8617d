#include "sim/noise_sweep.hpp"

#include <algorithm>
#include <cstdio>
#include <limits>
#include <sstream>

namespace mdptrack::sim {
namespace {

const BaselineVariant* VariantOf(const std::string& baseline) {
  for (const auto& v : BaselineVariants()) {
    if (v.baseline == baseline) return &v;
  }
  return nullptr;
}

bool IsBaseline(const std::string& name) {
  const auto& b = BaselineNames();
  return std::find(b.begin(), b.end(), name) != b.end();
}

// The estimator a baseline's registry entry flies: rafi and heuristic the finite difference,
// lgvf and l1 the Kalman filter (sim/baselines.hpp); the variant the other one.
const char* DefaultEstimatorName(const std::string& baseline) {
  return baseline == "rafi" || baseline == "heuristic" ? "fd" : "kalman";
}
const char* VariantEstimatorName(const std::string& baseline) {
  return baseline == "rafi" || baseline == "heuristic" ? "kalman" : "fd";
}

std::string Fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

}  // namespace

std::string SigmaKey(double sigma_m) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", sigma_m);
  return buf;
}

NoiseSweepResult RunNoiseSweep(const NoiseSweepOptions& options) {
  NoiseSweepResult out;
  const ControllerRegistry& registry = RegistryWithBaselineVariants();
  std::vector<std::string> controllers;
  bool oracle = false;
  for (const auto& c : options.batch.controllers) {
    if (c == "oracle") {
      oracle = true;
      continue;
    }
    controllers.push_back(c);
    if (IsBaseline(c)) {
      if (const BaselineVariant* v = VariantOf(c)) controllers.push_back(v->variant);
    }
  }
  if (oracle) {
    BatchOptions b = options.batch;
    b.controllers = {"oracle"};
    b.keep_first_run = false;
    const BatchResult r = RunBatch(b, registry);
    if (!r.error.empty()) {
      out.error = r.error;
      return out;
    }
    for (const double sigma_m : options.sigmas_m) {
      for (const auto& cell : r.cells) {
        out.cells.push_back({cell.controller, cell.scenario, sigma_m, cell.rmse_m.mean, ""});
      }
    }
  }
  for (const double sigma_m : options.sigmas_m) {
    BatchOptions b = options.batch;
    b.controllers = controllers;
    b.observation.noise_variance_m2 = sigma_m * sigma_m;
    b.keep_first_run = false;
    const BatchResult r = RunBatch(b, registry);
    if (!r.error.empty()) {
      out.error = r.error;
      return out;
    }
    for (const auto& scenario : r.scenarios) {
      for (const auto& name : options.batch.controllers) {
        if (name == "oracle") continue;
        const CellResult* cell = r.Find(scenario.name, name);
        if (cell == nullptr) continue;
        NoiseSweepCell c{name, scenario.name, sigma_m, cell->rmse_m.mean, ""};
        if (IsBaseline(name)) {
          c.estimator = DefaultEstimatorName(name);
          const BaselineVariant* v = VariantOf(name);
          const CellResult* other = v ? r.Find(scenario.name, v->variant) : nullptr;
          if (other != nullptr && other->rmse_m.mean < c.rmse_m) {
            c.rmse_m = other->rmse_m.mean;
            c.estimator = VariantEstimatorName(name);
          }
        }
        out.cells.push_back(c);
      }
    }
  }
  return out;
}

std::string FormatNoiseSweep(const NoiseSweepResult& result) {
  std::ostringstream os;
  for (const auto& c : result.cells) {
    const std::string suffix = "_" + c.scenario + "_sigma" + SigmaKey(c.sigma_m);
    os << "rmse_" << c.controller << suffix << "_m: " << Fixed(c.rmse_m, 3) << "\n";
    if (!c.estimator.empty())
      os << "estimator_" << c.controller << suffix << ": " << c.estimator << "\n";
  }
  // Per scenario and sigma: the best baseline and online's margin to it.
  std::vector<std::pair<std::string, double>> keys;
  for (const auto& c : result.cells) {
    bool seen = false;
    for (const auto& k : keys) seen = seen || (k.first == c.scenario && k.second == c.sigma_m);
    if (!seen) keys.emplace_back(c.scenario, c.sigma_m);
  }
  for (const auto& [scenario, sigma_m] : keys) {
    double best = std::numeric_limits<double>::infinity();
    std::string best_name;
    const NoiseSweepCell* online = nullptr;
    for (const auto& c : result.cells) {
      if (c.scenario != scenario || c.sigma_m != sigma_m) continue;
      if (IsBaseline(c.controller) && c.rmse_m < best) {
        best = c.rmse_m;
        best_name = c.controller;
      }
      if (c.controller == "online") online = &c;
    }
    if (best_name.empty()) continue;
    const std::string suffix = "_" + scenario + "_sigma" + SigmaKey(sigma_m);
    os << "best_baseline" << suffix << "_m: " << Fixed(best, 3) << " (" << best_name << ")\n";
    if (online != nullptr) {
      os << "online_minus_best_baseline" << suffix << "_m: " << Fixed(online->rmse_m - best, 3)
         << "\n";
    }
  }
  return os.str();
}

}  // namespace mdptrack::sim
