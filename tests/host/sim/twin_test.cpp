// The Tracker's double twin (host_tools/reference/tracker_reference.hpp) against the lib/
// Tracker, open loop: both are fed the same observations and the same UAV states (the path the
// Tracker flew in closed loop), so the comparison is not blurred by closed-loop chaos.
// `online-ref` vs `online` covers the estimator twin, the acceleration rule, the velocity lead
// and the rollouts; `lookup` vs `lookup-fx` the estimator, the frame and the table lookup.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sim/registry.hpp"
#include "sim/runner.hpp"
#include "sim/scenario.hpp"
#include "support/sim_fixtures.hpp"

// CppUTest last: its leak detector redefines operator new.
#include <CppUTest/TestHarness.h>

using namespace mdptrack::sim;

namespace {

/// Percentage of steps on which `twin` chooses the action of `lib`, open loop on the path `lib`
/// flies in closed loop over the three paper paths; *far counts the steps on which they differ
/// by more than one action.
double OpenLoopAgreementPct(const std::string& lib_name, const std::string& twin_name,
                            size_t* far) {
  const ControllerContext ctx = mdptrack::test::CommittedTableContext();
  ControllerSetup setup;
  setup.airframe = AirframeFromModel(ctx.policy->params);
  std::string why;
  size_t steps = 0;
  size_t agree = 0;
  *far = 0;
  for (const char* name : {"cycloid", "arrowhead", "zigzag"}) {
    const CsvTrackResult made = MakeScenario(name);
    CHECK(made.scenario.has_value());
    const std::vector<std::optional<Vec2>> obs = Observe(made.scenario->track, {}, 1);
    std::unique_ptr<Controller> lib = DefaultRegistry().Make(lib_name, ctx, &why);
    CHECK_TRUE_TEXT(lib != nullptr, why.c_str());
    const RunResult flown = RunClosedLoop(*made.scenario, obs, *lib, setup);
    std::unique_ptr<Controller> fixed = DefaultRegistry().Make(lib_name, ctx, &why);
    std::unique_ptr<Controller> twin = DefaultRegistry().Make(twin_name, ctx, &why);
    CHECK_TRUE_TEXT(fixed != nullptr && twin != nullptr, why.c_str());
    fixed->Reset(setup);
    twin->Reset(setup);
    for (const StepRecord& r : flown.steps) {
      const StepInput in{r.t_s, r.obs_m, r.uav.position_m, r.uav.heading_rad};
      const double a = QuantiseHeadingChange(fixed->Decide(in), setup.airframe);
      const double b = QuantiseHeadingChange(twin->Decide(in), setup.airframe);
      ++steps;
      if (a == b) ++agree;
      if (std::abs(a - b) > 1.5 * setup.airframe.heading_step_rad) ++*far;
    }
  }
  CHECK(steps > 1000);
  const double pct = 100.0 * static_cast<double>(agree) / static_cast<double>(steps);
  std::printf("\n%s vs %s, open loop: %zu/%zu steps agree (%.2f%%), %zu by more than one action\n",
              twin_name.c_str(), lib_name.c_str(), agree, steps, pct, *far);
  return pct;
}

}  // namespace

TEST_GROUP(TrackerTwin){};

TEST(TrackerTwin, OnlineTwinChoosesTheLibActionOpenLoop) {
  size_t far = 0;
  const double pct = OpenLoopAgreementPct("online", "online-ref", &far);
  // The rollouts alone agree on 99.95% of random states (refine bench); the estimator twin's
  // rounding adds a few more near decision boundaries (measured 99.73%). A twin without the
  // velocity lead agrees on about 80% only, so 99% fails on any real divergence of the rules.
  CHECK(pct >= 99.0);
}

TEST(TrackerTwin, LookupTwinChoosesTheLibActionOpenLoop) {
  size_t far = 0;
  const double pct = OpenLoopAgreementPct("lookup-fx", "lookup", &far);
  // Measured 100%: the fixed-point frame and grid state differ from the double ones only on
  // rounding boundaries (tracker_host_test: >= 99.9% of random states agree).
  CHECK(pct >= 99.5);
}
