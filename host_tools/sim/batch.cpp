#include "sim/batch.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <limits>
#include <mutex>
#include <sstream>
#include <thread>

#include "sim/progress.hpp"

namespace mdptrack::sim {
namespace {

uint64_t NameHash(const std::string& s) {
  uint64_t h = 0xcbf29ce484222325ULL;
  for (const char c : s) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ULL;
  }
  return h;
}

std::string Fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

/// The lowest mean RMSE of BaselineNames() on scenario s; infinity when none ran.
double BestBaselineRmse(const BatchResult& r, const std::string& s) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& name : BaselineNames()) {
    if (const CellResult* c = r.Find(s, name)) best = std::min(best, c->rmse_m.mean);
  }
  return best;
}

}  // namespace

const CellResult* BatchResult::Find(const std::string& scenario,
                                    const std::string& controller) const {
  for (const auto& c : cells) {
    if (c.scenario == scenario && c.controller == controller) return &c;
  }
  return nullptr;
}

Airframe BatchAirframe(const ControllerContext& ctx) {
  return AirframeFromModel(ctx.policy ? ctx.policy->params : model::TableWindParams());
}

BatchResult RunBatch(const BatchOptions& options, const ControllerRegistry& registry) {
  BatchResult out;
  for (const auto& name : options.scenarios) {
    CsvTrackResult s = MakeScenario(name);
    if (!s.scenario) {
      out.error = s.error;
      return out;
    }
    s.scenario->name = name.rfind("csv:", 0) == 0 ? s.scenario->name : name;
    if (options.max_steps >= 2 &&
        s.scenario->track.size() > static_cast<size_t>(options.max_steps)) {
      s.scenario->track.resize(static_cast<size_t>(options.max_steps));
    }
    out.scenarios.push_back(std::move(*s.scenario));
  }
  for (const auto& name : options.controllers) {
    std::string why;
    if (!registry.Make(name, options.context, &why)) {
      out.error = why;
      return out;
    }
  }
  const int32_t seeds = std::max(1, options.seeds);
  ControllerSetup setup;
  setup.airframe = BatchAirframe(options.context);
  setup.noise_variance_m2 = options.observation.noise_variance_m2;

  // The streams of (scenario, seed): its observations and its wind, the same for every
  // controller; made in the worker (cheap next to any controller) rather than held for all.
  auto obs_seed = [&](size_t scenario, int32_t i) {
    return (options.first_seed + static_cast<uint64_t>(i)) ^ NameHash(out.scenarios[scenario].name);
  };
  // The wind's own stream: the observation noise is the same with and without gusts.
  constexpr uint64_t kWindStream = 0x9e3779b97f4a7c15ULL;
  const bool oracle_per_seed = options.wind.gust_sigma_m_s > 0.0;
  struct Job {
    size_t cell;
    size_t scenario;
    int32_t seed;
  };
  std::vector<Job> jobs;
  for (size_t s = 0; s < out.scenarios.size(); ++s) {
    for (const auto& name : options.controllers) {
      CellResult cell;
      cell.scenario = out.scenarios[s].name;
      cell.controller = name;
      cell.role = registry.Find(name)->role;
      const int32_t runs = cell.role == ControllerRole::kOracle && !oracle_per_seed ? 1 : seeds;
      cell.per_seed.resize(static_cast<size_t>(runs));
      for (int32_t i = 0; i < runs; ++i) jobs.push_back({out.cells.size(), s, i});
      out.cells.push_back(std::move(cell));
    }
  }
  std::vector<std::vector<double>> us(out.cells.size());
  for (size_t c = 0; c < out.cells.size(); ++c) us[c].resize(out.cells[c].per_seed.size());
  std::atomic<size_t> next{0};
  std::mutex mu;
  Progress progress("batch", jobs.size(), options.progress);
  auto worker = [&] {
    while (true) {
      const size_t j = next.fetch_add(1);
      if (j >= jobs.size()) return;
      const Job& job = jobs[j];
      CellResult& cell = out.cells[job.cell];
      const Scenario& scenario = out.scenarios[job.scenario];
      const uint64_t seed = obs_seed(job.scenario, job.seed);
      const std::vector<ObservationSample> stream =
          ObserveStream(scenario.track, options.observation, seed, options.observations_per_step,
                        setup.airframe.step_s);
      const WindSeries wind(options.wind,
                            static_cast<double>(scenario.track.size()) * setup.airframe.step_s,
                            seed ^ kWindStream);
      auto controller = registry.Make(cell.controller, options.context, nullptr);
      RunResult r = RunClosedLoop(scenario, stream, *controller, setup, wind);
      const auto i = static_cast<size_t>(job.seed);
      cell.per_seed[i] = r.metrics;
      us[job.cell][i] = r.compute_us_per_step;
      if (job.seed == 0 && options.keep_first_run) {
        const std::lock_guard<std::mutex> lock(mu);
        cell.first_run = std::move(r);
      }
      progress.Advance();
    }
  };
  const int32_t threads = std::clamp(options.jobs, 1, 64);
  std::vector<std::thread> pool;
  for (int32_t t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();

  for (size_t c = 0; c < out.cells.size(); ++c) {
    CellResult& cell = out.cells[c];
    std::vector<double> rmse, mean, within;
    for (const auto& m : cell.per_seed) {
      rmse.push_back(m.rmse_m);
      mean.push_back(m.mean_distance_m);
      within.push_back(m.within_c_max);
    }
    cell.rmse_m = Summarise(rmse);
    cell.mean_distance_m = Summarise(mean);
    cell.within_c_max = Summarise(within);
    cell.compute_us_per_step = Summarise(us[c]).mean;
  }
  return out;
}

std::string FormatTable(const BatchResult& r) {
  std::ostringstream os;
  char line[256];
  std::snprintf(line, sizeof line, "%-14s %-12s %20s %10s %12s %12s\n", "scenario", "controller",
                "rmse_m (mean+-std)", "mean_m", "within_cmax", "us_per_step");
  os << line;
  for (const auto& c : r.cells) {
    const std::string rmse = Fixed(c.rmse_m.mean, 2) + " +- " + Fixed(c.rmse_m.std, 2);
    std::snprintf(line, sizeof line, "%-14s %-12s %20s %10.2f %12.3f %12.2f\n", c.scenario.c_str(),
                  c.controller.c_str(), rmse.c_str(), c.mean_distance_m.mean, c.within_c_max.mean,
                  c.compute_us_per_step);
    os << line;
  }
  return os.str();
}

std::string FormatHeadlines(const BatchResult& r, const std::vector<std::string>& scenarios) {
  std::ostringstream os;
  for (const auto& s : scenarios) {
    for (const auto& c : r.cells) {
      if (c.scenario != s) continue;
      os << "rmse_" << c.controller << "_" << s << "_m: " << Fixed(c.rmse_m.mean, 3) << "\n";
    }
  }
  for (const auto& s : scenarios) {
    const double best = BestBaselineRmse(r, s);
    const CellResult* oracle = r.Find(s, "oracle");
    if (oracle == nullptr || !std::isfinite(best)) continue;
    for (const auto& c : r.cells) {
      if (c.scenario != s || c.role == ControllerRole::kOracle) continue;
      os << "gap_closed_" << c.controller << "_" << s << ": "
         << Fixed(GapClosed(best, c.rmse_m.mean, oracle->rmse_m.mean), 4) << "\n";
    }
  }
  return os.str();
}

std::string FormatHeldoutSummary(const BatchResult& r, const std::vector<std::string>& scenarios) {
  std::ostringstream os;
  std::vector<std::string> mdp;
  for (const auto& c : r.cells) {
    if (c.role == ControllerRole::kMdp &&
        std::find(mdp.begin(), mdp.end(), c.controller) == mdp.end()) {
      mdp.push_back(c.controller);
    }
  }
  // A mean is printed only over every scenario asked: a mean over fewer would not be the
  // held-out figure, so its key is absent (and `_scenarios` says how many had the ratio).
  const auto print_mean = [&os, &scenarios](const std::string& key, double sum, size_t n) {
    os << key << "_scenarios: " << n << "\n";
    if (n == scenarios.size() && n > 0) {
      os << key << ": " << Fixed(sum / static_cast<double>(n), 4) << "\n";
    }
  };
  for (const auto& name : mdp) {
    double over_oracle_sum = 0.0;
    double over_baseline_sum = 0.0;
    size_t over_oracle_n = 0;
    size_t over_baseline_n = 0;
    for (const auto& s : scenarios) {
      const CellResult* c = r.Find(s, name);
      if (c == nullptr) continue;
      if (const CellResult* oracle = r.Find(s, "oracle"); oracle && oracle->rmse_m.mean > 0.0) {
        const double ratio = c->rmse_m.mean / oracle->rmse_m.mean;
        os << name << "_over_oracle_" << s << ": " << Fixed(ratio, 4) << "\n";
        over_oracle_sum += ratio;
        ++over_oracle_n;
      }
      const double best = BestBaselineRmse(r, s);
      if (std::isfinite(best) && best > 0.0) {
        const double ratio = c->rmse_m.mean / best;
        os << name << "_over_best_baseline_" << s << ": " << Fixed(ratio, 4) << "\n";
        over_baseline_sum += ratio;
        ++over_baseline_n;
      }
    }
    print_mean("heldout_" + name + "_over_oracle", over_oracle_sum, over_oracle_n);
    print_mean("heldout_" + name + "_over_best_baseline", over_baseline_sum, over_baseline_n);
  }
  return os.str();
}

}  // namespace mdptrack::sim
