// The double twin `online-ref` (host_tools/sim/lookup.cpp) against the lib/ Tracker's online
// mode (`online`), open loop: both are fed the same observations and the same UAV states (the
// path `online` flew in closed loop), so the comparison is not blurred by closed-loop chaos.
// It covers the estimator twin, the acceleration rule, the velocity lead and the rollouts.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "config/default_paths.hpp"
#include "sim/batch.hpp"
#include "sim/policy.hpp"
#include "sim/registry.hpp"
#include "sim/runner.hpp"
#include "sim/scenario.hpp"

// CppUTest last: its leak detector redefines operator new.
#include <CppUTest/TestHarness.h>

using namespace mdptrack::sim;

TEST_GROUP(OnlineTwin){};

TEST(OnlineTwin, DoubleTwinChoosesTheLibActionOpenLoop) {
  ControllerContext ctx;
  const std::filesystem::path policy_path = DefaultPolicyPath();
  CHECK_TRUE_TEXT(!policy_path.empty(), "no committed policy");
  PolicyLoadResult p = LoadPolicy(policy_path);
  CHECK_TRUE_TEXT(p.policy.has_value(), p.error.c_str());
  ctx.policy = std::make_shared<const DoublePolicy>(std::move(*p.policy));
  ctx.tables_path = mdptrack::config::DefaultTablePath();
  ControllerSetup setup;
  setup.airframe = AirframeFromModel(ctx.policy->params);
  std::string why;
  size_t steps = 0;
  size_t agree = 0;
  size_t far = 0;  // Disagreements by more than one action step.
  for (const char* name : {"cycloid", "arrowhead", "zigzag"}) {
    const CsvTrackResult made = MakeScenario(name);
    CHECK(made.scenario.has_value());
    const std::vector<std::optional<Vec2>> obs = Observe(made.scenario->track, {}, 1);
    std::unique_ptr<Controller> lib = DefaultRegistry().Make("online", ctx, &why);
    CHECK_TRUE_TEXT(lib != nullptr, why.c_str());
    const RunResult flown = RunClosedLoop(*made.scenario, obs, *lib, setup);
    std::unique_ptr<Controller> fixed = DefaultRegistry().Make("online", ctx, &why);
    std::unique_ptr<Controller> twin = DefaultRegistry().Make("online-ref", ctx, &why);
    CHECK_TRUE_TEXT(fixed != nullptr && twin != nullptr, why.c_str());
    fixed->Reset(setup);
    twin->Reset(setup);
    for (const StepRecord& r : flown.steps) {
      const StepInput in{r.t_s, r.obs_m, r.uav.position_m, r.uav.heading_rad};
      const double a = QuantiseHeadingChange(fixed->Decide(in), setup.airframe);
      const double b = QuantiseHeadingChange(twin->Decide(in), setup.airframe);
      ++steps;
      if (a == b) ++agree;
      if (std::abs(a - b) > 1.5 * setup.airframe.heading_step_rad) ++far;
    }
  }
  const double pct = 100.0 * static_cast<double>(agree) / static_cast<double>(steps);
  std::printf(
      "\nonline-ref vs online, open loop: %zu/%zu steps agree (%.2f%%), %zu by more "
      "than one action\n",
      agree, steps, pct, far);
  // The rollouts alone agree on 99.95% of random states (refine bench); the estimator twin's
  // rounding adds a few more near decision boundaries (measured 99.73%). A twin without the
  // velocity lead agrees on about 80% only, so 99% fails on any real divergence of the rules.
  CHECK(pct >= 99.0);
}
