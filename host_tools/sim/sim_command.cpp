#include "sim/sim_command.hpp"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <atomic>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <thread>

#include "config/default_paths.hpp"
#include "io/output_file.hpp"
#include "mdptrack/table/policy_table.hpp"
#include "sim/batch.hpp"
#include "sim/lib_tracker.hpp"
#include "sim/noise_sweep.hpp"
#include "sim/output.hpp"
#include "sim/progress.hpp"
#include "sim/wind.hpp"

namespace mdptrack::sim {
namespace {

/// A number in [lo, hi]. Unlike CLI::Range it refuses NaN (which compares false both ways and
/// would pass a range check) and infinities.
CLI::Validator FiniteRange(double lo, double hi) {
  return CLI::Validator(
      [lo, hi](std::string& text) -> std::string {
        double v = 0.0;
        const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
        if (ec != std::errc() || ptr != text.data() + text.size() || !std::isfinite(v)) {
          return "'" + text + "' is not a finite number";
        }
        if (v < lo || v > hi) {
          return "'" + text + "' is not in [" + CLI::detail::to_string(lo) + ", " +
                 CLI::detail::to_string(hi) + "]";
        }
        return {};
      },
      "FINITE in [" + CLI::detail::to_string(lo) + ", " + CLI::detail::to_string(hi) + "]");
}

/// A whole number >= 0 (an unsigned option would otherwise take "-1" as 2^64 - 1).
CLI::Validator WholeNumber() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos) {
          return "'" + text + "' is not a whole number >= 0";
        }
        return {};
      },
      "UINT");
}

struct SimOptions {
  std::vector<std::string> scenarios = {"cycloid", "arrowhead", "zigzag"};
  std::vector<std::string> controllers;
  int32_t seeds = 5;
  int32_t max_steps = 0;
  uint64_t first_seed = 1;
  double noise_var_m2 = 5.0;
  double dropout_probability = 0.0;
  int32_t dropout_burst_steps = 1;
  int32_t horizon = 32;
  int32_t beam = 128;
  double merge_cell_m = 8.0;
  int32_t tail = 24;
  std::string policy;
  std::string tables;
  std::string config;
  std::string out;
  int32_t jobs = 2;
  bool paper = false;
  bool seeds_given = false;       ///< --seeds was on the command line (else --paper uses 20).
  bool scenarios_given = false;   ///< --scenario was on the command line.
  bool first_seed_given = false;  ///< --seed was on the command line.
  bool heldout = false;           ///< --heldout: the held-out set on its own seeds.
  bool oracle_check = false;
  bool noise_sweep = false;
  std::vector<double> sweep_sigmas_m = {1.0, 2.24, 5.0, 10.0, 20.0};
  std::string wind;      ///< `SPEED[,FROM_DEG]`, empty: none.
  std::string gust;      ///< Gust sigma, m/s, empty: none.
  std::string obs_rate;  ///< Observations per second, empty: one per decision step.
};

/// `--wind`, `--gust` and `--obs-rate` as batch settings; false with *why on a bad value.
bool ApplyAirAndRate(const SimOptions& o, double step_s, BatchOptions* b, std::string* why) {
  if (!o.wind.empty()) {
    const std::optional<WindOptions> w = ParseWindOption(o.wind, why);
    if (!w) return false;
    b->wind.speed_m_s = w->speed_m_s;
    b->wind.from_deg = w->from_deg;
  }
  if (!o.gust.empty()) {
    double sigma = 0.0;
    const auto [ptr, ec] = std::from_chars(o.gust.data(), o.gust.data() + o.gust.size(), sigma);
    if (ec != std::errc() || ptr != o.gust.data() + o.gust.size() || !std::isfinite(sigma)) {
      *why = "--gust: '" + o.gust + "' is not a number (gust sigma, m/s)";
      return false;
    }
    if (sigma < 0.0 || sigma > kMaxWindSpeedMS) {
      *why = "--gust: sigma must be in [0, 30] m/s";
      return false;
    }
    b->wind.gust_sigma_m_s = sigma;
  }
  if (!o.obs_rate.empty()) {
    double hz = 0.0;
    const auto [ptr, ec] =
        std::from_chars(o.obs_rate.data(), o.obs_rate.data() + o.obs_rate.size(), hz);
    if (ec != std::errc() || ptr != o.obs_rate.data() + o.obs_rate.size() || !std::isfinite(hz)) {
      *why = "--obs-rate: '" + o.obs_rate + "' is not a number (observations per second)";
      return false;
    }
    const double per_step = hz * step_s;
    const double whole = std::round(per_step);
    if (!(hz > 0.0) || std::abs(per_step - whole) > 1e-9 || whole < 1.0 ||
        whole > kMaxObservationsPerStep) {
      *why = "--obs-rate: must be a whole number of observations per decision step (" +
             std::to_string(static_cast<int>(std::lround(1.0 / step_s))) + ".." +
             std::to_string(static_cast<int>(std::lround(kMaxObservationsPerStep / step_s))) +
             " Hz in steps of " + std::to_string(static_cast<int>(std::lround(1.0 / step_s))) +
             " Hz)";
      return false;
    }
    b->observations_per_step = static_cast<int32_t>(whole);
  }
  return true;
}

const std::vector<std::string> kPaperPaths = {"cycloid", "arrowhead", "zigzag"};

/// Every registered controller that can be built in this context, in registry order.
std::vector<std::string> AvailableControllers(const ControllerContext& ctx, bool verbose) {
  std::vector<std::string> names;
  for (const auto& e : DefaultRegistry().entries()) {
    std::string why;
    if (e.factory(ctx, &why)) {
      names.push_back(e.name);
    } else if (verbose) {
      std::cerr << "sim: skipping " << e.name << ": " << why << "\n";
    }
  }
  return names;
}

/// The MDP controller drawn in Figs. 6-9: online, else lookup-fx, else lookup, else oracle.
std::string Primary(const std::vector<std::string>& names) {
  for (const char* want : {"online", "online-ref", "lookup-fx", "lookup", "oracle"}) {
    for (const auto& n : names) {
      if (n == want) return n;
    }
  }
  return names.empty() ? std::string() : names.front();
}

/// RMSE of the oracle with a longer horizon and a wider beam, relative to the default. The
/// default's RMSE comes from the main batch when it ran the oracle there (`main`); the
/// variant runs are spread over `o.jobs` threads.
void OracleCheck(const SimOptions& o, const ControllerContext& ctx, const BatchResult& main,
                 const BatchOptions& batch) {
  struct Variant {
    std::string scenario;
    int32_t horizon;
    int32_t beam;
    double rmse_m = 0.0;
  };
  std::vector<Variant> runs;
  for (const auto& s : kPaperPaths) {
    runs.push_back({s, o.horizon, o.beam});
    runs.push_back({s, o.horizon + o.horizon / 2, o.beam});
    runs.push_back({s, o.horizon, 2 * o.beam});
  }
  std::atomic<size_t> next{0};
  Progress progress("oracle check", runs.size(), true);
  auto worker = [&] {
    while (true) {
      const size_t j = next.fetch_add(1);
      if (j >= runs.size()) return;
      Variant& v = runs[j];
      const CellResult* have = main.Find(v.scenario, "oracle");
      // With gusts the main batch's oracle is a mean over every seed; the variants fly one.
      if (v.horizon == o.horizon && v.beam == o.beam && have != nullptr &&
          batch.wind.gust_sigma_m_s == 0.0) {
        v.rmse_m = have->rmse_m.mean;
        continue;
      }
      BatchOptions b;
      b.scenarios = {v.scenario};
      b.controllers = {"oracle"};
      b.seeds = 1;
      b.jobs = 1;
      b.max_steps = o.max_steps;
      b.context = ctx;
      b.context.oracle.horizon_steps = v.horizon;
      b.context.oracle.beam_width = v.beam;
      b.wind = batch.wind;
      b.first_seed = batch.first_seed;
      b.keep_first_run = false;
      v.rmse_m = RunBatch(b).cells.front().rmse_m.mean;
      progress.Advance();
    }
  };
  std::vector<std::thread> pool;
  for (int32_t t = 1; t < std::clamp(o.jobs, 1, 64); ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  for (size_t i = 0; i + 2 < runs.size(); i += 3) {
    const double base = runs[i].rmse_m;
    const double longer = (runs[i + 1].rmse_m - base) / base;
    const double wider = (runs[i + 2].rmse_m - base) / base;
    std::printf("oracle_rmse_%s_m: %.3f (H=%d beam=%d)\n", runs[i].scenario.c_str(), base,
                o.horizon, o.beam);
    std::printf("oracle_longer_horizon_change_%s: %+.5f (H=%d)\n", runs[i].scenario.c_str(), longer,
                runs[i + 1].horizon);
    std::printf("oracle_wider_beam_change_%s: %+.5f (beam=%d)\n", runs[i].scenario.c_str(), wider,
                runs[i + 2].beam);
    std::printf("oracle_convergence_%s: %.5f\n", runs[i].scenario.c_str(),
                std::max(std::abs(longer), std::abs(wider)));
  }
}

const std::vector<std::string> kSixScenarios = {"straight1.3", "straight4.0", "straight11.0",
                                                "cycloid",     "arrowhead",   "zigzag"};

int RunSweep(const SimOptions& o, const ControllerContext& ctx) {
  NoiseSweepOptions s;
  s.sigmas_m = o.sweep_sigmas_m;
  s.batch.scenarios = o.scenarios;
  s.batch.controllers = o.controllers;
  s.batch.seeds = o.seeds;
  s.batch.max_steps = o.max_steps;
  s.batch.first_seed = o.first_seed;
  s.batch.observation = {0.0, o.dropout_probability, o.dropout_burst_steps};
  s.batch.context = ctx;
  s.batch.jobs = o.jobs;
  const auto t0 = std::chrono::steady_clock::now();
  const NoiseSweepResult r = RunNoiseSweep(s);
  if (!r.error.empty()) {
    std::cerr << "sim: " << r.error << "\n";
    return 2;
  }
  std::printf(
      "# noise sweep: %d seed(s) from %llu, dropout p %.3f burst %d; baselines on the better of "
      "the Kalman filter tuned to the true noise and the finite difference\n",
      o.seeds, static_cast<unsigned long long>(o.first_seed), o.dropout_probability,
      o.dropout_burst_steps);
  std::fputs(FormatNoiseSweep(r).c_str(), stdout);
  std::printf("sim_wall_s: %.2f\n",
              std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  return io::FlushStandardOutput("sim") ? 0 : 1;
}

int RunSim(const SimOptions& opt_in) {
  SimOptions o = opt_in;
  ControllerContext ctx;
  BatchOptions b;
  const std::string policy_path = o.policy.empty() ? DefaultPolicyPath().string() : o.policy;
  if (!policy_path.empty()) {
    PolicyLoadResult p = LoadPolicy(policy_path);
    if (p.policy) {
      ctx.policy = std::make_shared<const DoublePolicy>(std::move(*p.policy));
    } else {
      std::cerr << "sim: " << p.error << "\n";
      if (!o.policy.empty()) return 2;
    }
  }
  ctx.tables_path = o.tables.empty() ? config::DefaultTablePath() : std::filesystem::path(o.tables);
  ctx.config_path =
      o.config.empty() ? config::DefaultConfigPath() : std::filesystem::path(o.config);
  {
    // The sensor's stated noise ("obs_sigma_m") goes to the lib/ Tracker and its twin.
    std::string error;
    const auto loaded = config::LoadConfig(ctx.config_path, &error);
    if (loaded) {
      ctx.sensor_noise = loaded->sensor_noise;
    } else if (!o.config.empty()) {
      std::cerr << "sim: " << error << "\n";
      return 2;
    }
  }
  if (!o.tables.empty()) {
    // A table named on the command line is read and checked whatever the controllers: an
    // unreadable or malformed one is an error, never silently skipped.
    std::string table_error;
    const std::vector<uint8_t> blob = ReadTableBlob(o.tables, &table_error);
    if (blob.empty()) {
      std::cerr << "sim: " << table_error << "\n";
      return 2;
    }
    table::TableView view;
    const table::TableStatus status = table::Load(blob, &view);
    if (status != table::TableStatus::kOk) {
      std::cerr << "sim: --tables " << o.tables << ": not a usable table ("
                << table::StatusName(status) << ")\n";
      return 2;
    }
  }
  ctx.oracle = {o.horizon, o.beam, o.merge_cell_m, o.tail};
  if (o.paper) {
    // 100 seeds: the best baseline's RMSE alone moves by 5-25 m between 20-seed sets (rafi on
    // the arrowhead: 137 m on seeds 1-20, 120 m on 1-100), which swings the gap-closed
    // figures by 0.1; over 100 seeds a 200-seed set's figures agree within 0.04
    // (lib/refine/README.md has the study).
    if (!o.seeds_given) o.seeds = 100;
    o.scenarios = kSixScenarios;
    if (o.out.empty()) o.out = "mdptrack_paper";
  }
  if (o.heldout) {
    // The held-out set is flown on its own seeds only (scenario.hpp): never the tuning seeds,
    // never another scenario.
    if (o.paper || o.noise_sweep || o.oracle_check) {
      std::cerr << "sim: --heldout runs alone (not with --paper, --noise-sweep or "
                   "--oracle-check)\n";
      return 2;
    }
    if (o.scenarios_given || o.first_seed_given) {
      std::cerr << "sim: --heldout flies its own scenarios on seeds " << kHeldoutFirstSeed << "-"
                << kHeldoutFirstSeed + kHeldoutSeeds - 1 << " (no --scenario or --seed)\n";
      return 2;
    }
    if (o.seeds_given && o.seeds > kHeldoutSeeds) {
      std::cerr << "sim: --seeds: the held-out set has " << kHeldoutSeeds << " seeds ("
                << kHeldoutFirstSeed << "-" << kHeldoutFirstSeed + kHeldoutSeeds - 1 << ")\n";
      return 2;
    }
    if (!o.seeds_given) o.seeds = kHeldoutSeeds;
    o.scenarios = HeldoutScenarioNames();
    o.first_seed = kHeldoutFirstSeed;
  }
  if (o.noise_sweep) {
    if (!o.scenarios_given) o.scenarios = kSixScenarios;
    if (!o.out.empty()) {
      std::cerr << "sim: --noise-sweep prints keys only (no --out)\n";
      return 2;
    }
    if (!o.wind.empty() || !o.gust.empty() || !o.obs_rate.empty()) {
      std::cerr << "sim: --noise-sweep runs in still air at one observation per step; it does "
                   "not take --wind, --gust or --obs-rate\n";
      return 2;
    }
  }
  {
    std::string why;
    if (!ApplyAirAndRate(o, BatchAirframe(ctx).step_s, &b, &why)) {
      std::cerr << "sim: " << why << "\n";
      return 2;
    }
  }
  if (!o.out.empty()) {
    // The output folder is made and checked before the batch runs, not after.
    std::string error;
    if (!io::PrepareOutputFolder(o.out, &error)) {
      std::cerr << "sim: " << error << "\n";
      return 2;
    }
  }
  if (o.controllers.empty()) o.controllers = AvailableControllers(ctx, true);
  if (o.noise_sweep) return RunSweep(o, ctx);
  b.scenarios = o.scenarios;
  b.controllers = o.controllers;
  b.seeds = o.seeds;
  b.max_steps = o.max_steps;
  b.first_seed = o.first_seed;
  b.observation = {o.noise_var_m2, o.dropout_probability, o.dropout_burst_steps};
  b.context = ctx;
  b.jobs = o.jobs;
  b.keep_first_run = !o.out.empty();
  b.progress = true;
  const auto t0 = std::chrono::steady_clock::now();
  const BatchResult r = RunBatch(b);
  if (!r.error.empty()) {
    std::cerr << "sim: " << r.error << "\n";
    return 2;
  }
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf(
      "# Table II analogue: %d seed(s), noise variance %.2f m^2/axis, dropout p %.3f "
      "burst %d, oracle H=%d beam=%d\n",
      o.seeds, o.noise_var_m2, o.dropout_probability, o.dropout_burst_steps, o.horizon, o.beam);
  if (b.wind.Any() || b.observations_per_step != 1) {
    std::printf(
        "# wind %.2f m/s from %.1f deg, gust sigma %.2f m/s (tau %.0f s), %d observation(s)"
        " per decision step\n",
        b.wind.speed_m_s, b.wind.from_deg, b.wind.gust_sigma_m_s, kGustTimeConstantS,
        b.observations_per_step);
  }
  std::fputs(FormatTable(r).c_str(), stdout);
  std::vector<std::string> headline;
  for (const auto& s : o.heldout ? o.scenarios : kPaperPaths) {
    for (const auto& have : o.scenarios) {
      if (have == s) headline.push_back(s);
    }
  }
  if (o.heldout) {
    std::printf("# held-out set: seeds %llu-%llu, never used for tuning\n",
                static_cast<unsigned long long>(o.first_seed),
                static_cast<unsigned long long>(o.first_seed + static_cast<uint64_t>(o.seeds) - 1));
  }
  std::fputs(FormatHeadlines(r, headline).c_str(), stdout);
  if (o.heldout) std::fputs(FormatHeldoutSummary(r, headline).c_str(), stdout);
  std::printf("sim_wall_s: %.2f\n", wall_s);
  if (o.paper || o.oracle_check) OracleCheck(o, ctx, r, b);
  if (!o.out.empty()) {
    std::string log;
    const WrittenOutputs written = WriteOutputs(r, o.out, Primary(o.controllers), &log);
    std::cerr << log;
    if (written.write_failed) {
      std::cerr << "sim: some outputs in " << o.out << " could not be written\n";
      return 1;
    }
    std::printf("# wrote CSV tracks and %zu plot(s) into %s\n", written.pngs.size(), o.out.c_str());
    for (const auto& p : written.pngs) std::printf("# plot: %s\n", p.string().c_str());
  }
  return io::FlushStandardOutput("sim") ? 0 : 1;
}

}  // namespace

void RegisterSimCommand(CLI::App& app) {
  auto opt = std::make_shared<SimOptions>();
  CLI::App* sub = app.add_subcommand(
      "sim", "Closed-loop simulation: scenarios x controllers x seeds (Table II, Figs. 6-10)");
  sub->add_option("--scenario", opt->scenarios,
                  "straight1.3 straight4.0 straight11.0 cycloid arrowhead zigzag, the held-out "
                  "parked walker stopgo circle scurve turn90 wander, csv:FILE")
      ->capture_default_str();
  sub->add_option("--controller", opt->controllers,
                  "registered controllers (default: every one available)");
  sub->add_option("--seeds", opt->seeds, "runs per scenario and controller")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  sub->add_option("--steps", opt->max_steps, "truncate every scenario to N steps (0: full)")
      ->check(CLI::Range(0, 100000))
      ->capture_default_str();
  sub->add_option("--seed", opt->first_seed, "first seed")
      ->check(WholeNumber())
      ->capture_default_str();
  sub->add_option("--noise-var", opt->noise_var_m2, "observation noise variance per axis, m^2")
      ->check(FiniteRange(0.0, 1e6))
      ->capture_default_str();
  sub->add_option("--dropout-prob", opt->dropout_probability,
                  "probability per step that an observation dropout burst starts")
      ->check(FiniteRange(0.0, 1.0))
      ->capture_default_str();
  sub->add_option("--dropout-burst", opt->dropout_burst_steps, "steps per dropout burst")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  sub->add_option("--horizon", opt->horizon, "oracle horizon, steps")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  sub->add_option("--beam", opt->beam, "oracle beam width")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  sub->add_option("--tail", opt->tail, "oracle pursuit rollout after the horizon, steps")
      ->check(CLI::Range(0, 1000))
      ->capture_default_str();
  sub->add_option("--merge-cell", opt->merge_cell_m, "oracle merge grid, m")
      ->check(FiniteRange(0.01, 100.0))
      ->capture_default_str();
  sub->add_option("--policy", opt->policy,
                  "policy file from `mdptrack solve` for `lookup` (default: the committed default "
                  "set, table_wind)");
  sub->add_option(
      "--tables", opt->tables,
      "packed table set (default: the committed default set, tables/generated/table_wind.bin)");
  sub->add_option(
      "--config", opt->config,
      "model config (default: tables/configs/table_wind.json, the default set's model)");
  sub->add_option("--out", opt->out, "write CSV tracks, table2.csv and PNG plots here");
  sub->add_option("--jobs", opt->jobs, "worker threads")
      ->check(CLI::Range(1, 64))
      ->capture_default_str();
  sub->add_flag(
      "--paper", opt->paper,
      "the paper's set: Figs. 6-10 scenarios, every controller, 100 seeds unless --seeds, "
      "plots (default --out mdptrack_paper), oracle convergence check");
  sub->add_flag("--heldout", opt->heldout,
                "the held-out set (parked, walker, stopgo, circle, scurve, turn90, wander) on "
                "its own seeds 1001-1010 (--seeds up to 10), every controller; prints "
                "heldout_<controller>_over_oracle and heldout_<controller>_over_best_baseline");
  sub->add_option("--wind", opt->wind,
                  "steady wind SPEED[,FROM_DEG]: m/s, and the direction it comes from, degrees "
                  "clockwise from north (meteorological; default 0, from the north)");
  sub->add_option("--gust", opt->gust,
                  "gust sigma per axis, m/s (Ornstein-Uhlenbeck, time constant 10 s)");
  sub->add_option("--obs-rate", opt->obs_rate,
                  "observations per second (a whole number per decision step; default one per "
                  "step); the controllers are called at each");
  sub->add_flag("--oracle-check", opt->oracle_check,
                "print oracle RMSE change for a 1.5x horizon and a 2x beam");
  sub->add_flag("--noise-sweep", opt->noise_sweep,
                "every controller on each scenario (default: the six of --paper) at each "
                "--sweep-sigma; baselines on their better estimator; prints "
                "rmse_<controller>_<scenario>_sigma<s>_m (--noise-var is ignored)");
  sub->add_option("--sweep-sigma", opt->sweep_sigmas_m, "noise sigmas of --noise-sweep, m")
      ->check(FiniteRange(0.0, 1000.0))
      ->capture_default_str();
  sub->callback([opt, sub] {
    opt->seeds_given = sub->count("--seeds") > 0;
    opt->scenarios_given = sub->count("--scenario") > 0;
    opt->first_seed_given = sub->count("--seed") > 0;
    const int rc = RunSim(*opt);
    if (rc != 0) throw CLI::RuntimeError(rc);
  });
}

}  // namespace mdptrack::sim
