#include "support/sim_fixtures.hpp"

#include <memory>
#include <utility>

#include "config/default_paths.hpp"
#include "sim/policy.hpp"

// CppUTest last: its leak detector redefines operator new.
#include <CppUTest/TestHarness.h>

namespace mdptrack::test {

sim::ControllerContext CommittedTableContext() {
  sim::ControllerContext ctx;
  const std::filesystem::path policy_path = sim::DefaultPolicyPath();
  CHECK_TRUE_TEXT(!policy_path.empty(), "the committed Table I set is missing");
  sim::PolicyLoadResult loaded = sim::LoadPolicy(policy_path);
  CHECK_TRUE_TEXT(loaded.policy.has_value(), loaded.error.c_str());
  ctx.policy = std::make_shared<const sim::DoublePolicy>(std::move(*loaded.policy));
  ctx.tables_path = config::DefaultTablePath();
  ctx.config_path = config::DefaultConfigPath();
  return ctx;
}

std::vector<std::string> EveryRegisteredController(const sim::ControllerContext& ctx) {
  std::vector<std::string> names;
  for (const sim::ControllerEntry& e : sim::DefaultRegistry().entries()) {
    std::string why;
    CHECK_TRUE_TEXT(e.factory(ctx, &why) != nullptr, (e.name + ": " + why).c_str());
    names.push_back(e.name);
  }
  return names;
}

sim::BatchOptions EveryControllerRace(std::vector<std::string> scenarios, int32_t max_steps,
                                      int32_t seeds, const sim::OracleOptions& oracle) {
  sim::BatchOptions b;
  b.scenarios = std::move(scenarios);
  b.max_steps = max_steps;
  b.seeds = seeds;
  b.jobs = 2;
  b.keep_first_run = false;
  b.context = CommittedTableContext();
  b.context.oracle = oracle;
  b.controllers = EveryRegisteredController(b.context);
  return b;
}

}  // namespace mdptrack::test
