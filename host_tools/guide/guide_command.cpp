#include "guide/guide_command.hpp"

#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>

#include "config/default_paths.hpp"
#include "config/model_config.hpp"
#include "guide/session.hpp"
#include "io/output_file.hpp"
#include "mdptrack/table/policy_table.hpp"
#include "sim/batch.hpp"
#include "sim/lib_tracker.hpp"
#include "sim/registry.hpp"

namespace mdptrack::guide {
namespace {

struct GuideOptions {
  std::string controller = "online";
  std::string tables;
  std::string config;
  std::string policy;
  bool reference = false;
};

/// The registry name that implements --controller X [--reference].
std::string Implementation(const std::string& controller, bool reference) {
  if (controller == "online") return reference ? "online-ref" : "online";
  if (controller == "lookup") return reference ? "lookup" : "lookup-fx";
  return controller;
}

int RunGuide(const GuideOptions& o) {
  sim::ControllerContext ctx;
  ctx.tables_path = o.tables.empty() ? config::DefaultTablePath() : std::filesystem::path(o.tables);
  ctx.config_path =
      o.config.empty() ? config::DefaultConfigPath() : std::filesystem::path(o.config);
  // The config: the model every controller flies and the sensor's stated noise. The table
  // must be of that model (its hash), or the decisions would be for another airframe.
  std::string config_error;
  const std::optional<config::ModelConfig> cfg = config::LoadConfig(ctx.config_path, &config_error);
  if (!cfg) {
    std::cerr << "guide: " << config_error << "\n";
    return 2;
  }
  ctx.sensor_noise = cfg->sensor_noise;
  {
    std::string table_error;
    const std::vector<uint8_t> blob = sim::ReadTableBlob(ctx.tables_path.string(), &table_error);
    if (blob.empty() && !o.tables.empty()) {
      // A table named on the command line is read whatever the controller: an unreadable one
      // is an error, never silently skipped.
      std::cerr << "guide: " << table_error << "\n";
      return 2;
    }
    table::TableView view;
    if (!blob.empty() && table::Load(blob, &view) == table::TableStatus::kOk &&
        view.model_hash != model::ModelHash(cfg->params)) {
      std::cerr << "guide: the table " << ctx.tables_path.string()
                << " was made for another model than the config " << ctx.config_path.string()
                << "\n";
      return 2;
    }
  }
  const std::string name = Implementation(o.controller, o.reference);
  // Only the double-precision Tracker twin reads a policy: --policy for any other controller
  // would be an ignored option, so it is refused, and no other controller loads one.
  const bool uses_policy = name == "lookup" || name == "online-ref";
  if (!o.policy.empty() && !uses_policy) {
    std::cerr << "guide: --policy is read only with --reference (online or lookup); controller '"
              << name << "' does not use it\n";
    return 2;
  }
  const std::string policy_path = o.policy.empty() ? sim::DefaultPolicyPath().string() : o.policy;
  std::string policy_error = "no policy file (pass --policy FILE from `mdptrack solve`)";
  if (uses_policy && !policy_path.empty()) {
    sim::PolicyLoadResult p = sim::LoadPolicy(policy_path);
    if (p.policy) {
      ctx.policy = std::make_shared<const sim::DoublePolicy>(std::move(*p.policy));
    } else {
      policy_error = p.error;
    }
  }
  const sim::ControllerRegistry& reg = sim::DefaultRegistry();
  std::string why;
  std::unique_ptr<sim::Controller> controller = reg.Make(name, ctx, &why);
  if (!controller) {
    std::cerr << "guide: cannot start controller '" << name << "': " << why;
    if (name == "lookup") std::cerr << " (" << policy_error << ")";
    std::cerr << "\n";
    return 2;
  }
  sim::ControllerSetup setup;
  setup.airframe = sim::AirframeFromModel(cfg->params);
  // The baselines' filters take the stated noise; without one they keep the paper's 5 m^2.
  if (ctx.sensor_noise.obs_sigma_mm > 0) {
    const double sigma_m = ctx.sensor_noise.obs_sigma_mm / 1000.0;
    setup.noise_variance_m2 = sigma_m * sigma_m;
  }
  GuideSession session(std::move(controller), setup);
  std::ios::sync_with_stdio(false);
  session.Run(std::cin, std::cout);
  if (std::cin.bad()) {
    std::cerr << "guide: cannot read standard input (a folder, or a read error)\n";
    static_cast<void>(io::FlushStandardOutput("guide"));  // The replies so far still go out.
    return 1;
  }
  // Replies that could not be written (stdout a full disk, a closed pipe) are lost: an error.
  return io::FlushStandardOutput("guide") ? 0 : 1;
}

}  // namespace

void RegisterGuideCommand(CLI::App& app) {
  auto opt = std::make_shared<GuideOptions>();
  CLI::App* sub = app.add_subcommand(
      "guide",
      "Streaming guidance: stdin t,obs_x,obs_y,uav_x,uav_y,uav_heading[,wind_x,wind_y[,obs_sigma]] "
      "-> stdout "
      "t,heading_change_rad (see host_tools/guide/README.md)");
  sub->add_option("--controller", opt->controller, "guidance law")
      ->check(CLI::IsMember({"online", "lookup", "rafi", "heuristic", "lgvf", "l1", "npfg"}))
      ->capture_default_str();
  sub->add_option(
      "--tables", opt->tables,
      "packed table set (default: the committed default set, tables/generated/table_wind.bin)");
  sub->add_option(
      "--config", opt->config,
      "model config: the airframe of every controller and the sensor's obs_sigma_m "
      "(default: the committed default set, table_wind; the table must be of its model)");
  sub->add_option("--policy", opt->policy,
                  "policy file from `mdptrack solve`, for the double reference lookup");
  sub->add_flag("--reference", opt->reference,
                "run the double-precision pipeline instead of the fixed-point lib/");
  sub->callback([opt] {
    const int rc = RunGuide(*opt);
    if (rc != 0) throw CLI::RuntimeError(rc);
  });
}

}  // namespace mdptrack::guide
