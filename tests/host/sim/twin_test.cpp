// The Tracker's double twin (host_tools/reference/tracker_reference.hpp) against the lib/
// Tracker, open loop: both are fed the same observations and the same UAV states (the path the
// Tracker flew in closed loop), so the comparison is not blurred by closed-loop chaos.
// `online-ref` vs `online` covers the estimator twin, the acceleration rule, the velocity lead
// and the rollouts; `lookup` vs `lookup-fx` the estimator, the frame and the table lookup.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "mdptrack/tracker/tracker.hpp"
#include "reference/tracker_reference.hpp"
#include "sim/lib_tracker.hpp"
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

// The lib's own state for a UAV at uav_m (m) heading heading_rad (rad), rounded to nearest:
// the pose and the heading in rad Q16 it was made from (the twin takes that value).
struct LibOwnState {
  mdptrack::tracker::OwnState pose;
  int32_t heading_q16;
};
LibOwnState OwnStateOf(const Vec2& uav_m, double heading_rad) {
  const auto heading_q16 =
      static_cast<int32_t>(std::lround(std::remainder(heading_rad, 2 * M_PI) * 65536.0));
  return {{static_cast<int32_t>(std::lround(uav_m.x * 1000.0)),
           static_cast<int32_t>(std::lround(uav_m.y * 1000.0)),
           mdptrack::fixed::Angle::FromRadQ16(mdptrack::fixed::Q16::FromRaw(heading_q16))},
          heading_q16};
}

// A fix of `truth` (m) with the noise drawn for x, then y, rounded to mm.
mdptrack::estimate::Observation NoisyFix(const Vec2& truth,
                                         std::normal_distribution<double>* noise_m,
                                         std::mt19937_64* rng) {
  const double x_m = truth.x + (*noise_m)(*rng);
  const double y_m = truth.y + (*noise_m)(*rng);
  return {static_cast<int32_t>(std::lround(x_m * 1000.0)),
          static_cast<int32_t>(std::lround(y_m * 1000.0))};
}

// The committed table set of `ctx`, read and loaded (its bytes outlive the view).
struct LoadedTable {
  explicit LoadedTable(const ControllerContext& ctx) {
    std::string why;
    blob = ReadTableBlob(ctx.tables_path.string(), &why);
    CHECK_TRUE_TEXT(mdptrack::table::Load(blob, &view) == mdptrack::table::TableStatus::kOk,
                    why.c_str());
  }
  std::vector<uint8_t> blob;
  mdptrack::table::TableView view;
};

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

// The twin's timing against the Tracker's, open loop on one stream both see: a 10 Hz caller
// with fixes at 10 Hz, then at 1 Hz, a 3 s gap, 15 s without fixes (the target is lost: both
// loiter), the fix that re-acquires, all under a steady 4 m/s wind and the paper's noise. Every
// call must agree on whether it decided and on the lost target; the actions of the decisions
// may differ only where the two estimators' roundings straddle a decision boundary (measured
// 100% in lookup mode; 98% fails on a divergence of any timing rule, which moves whole runs of
// steps).
TEST(TrackerTwin, TimingMatchesTheLibTrackerOpenLoop) {
  namespace tracker = mdptrack::tracker;
  namespace table = mdptrack::table;
  namespace fixed = mdptrack::fixed;
  const ControllerContext ctx = mdptrack::test::CommittedTableContext();
  const LoadedTable loaded(ctx);
  const table::TableView& view = loaded.view;
  const auto lib = std::make_unique<tracker::Tracker>();
  tracker::TrackerConfig config = tracker::DefaultConfig(view.params);
  config.mode = tracker::ControllerMode::kLookup;
  CHECK(lib->Init(view, config) == tracker::InitStatus::kOk);
  const DoublePolicy& policy = *ctx.policy;
  mdptrack::reference::TrackerReference twin(
      policy.params, mdptrack::reference::TrackerReferenceMode::kLookup,
      [&policy](int32_t speed_index, int32_t ix, int32_t iy, int32_t heading) {
        return int32_t{policy.speeds[static_cast<size_t>(speed_index)]
                           .action[mdptrack::model::StateIndex(policy.params, ix, iy, heading)]};
      });
  std::mt19937_64 rng(5);
  std::normal_distribution<double> noise_m(0.0, 2.236);
  const tracker::Wind wind{3000, -2500};  // 3.9 m/s
  const Vec2 wind_m_s{3.0, -2.5};
  const double step_rad = 2.0 * M_PI / view.heading_count;
  Vec2 uav_m{-60.0, 40.0};
  double heading_rad = 0.0;
  int64_t t_us = 0;
  int32_t decisions = 0;
  int32_t agree = 0;
  int32_t lost_calls = 0;
  for (int32_t k = 0; k < 700; ++k) {
    // 0-20 s at 10 Hz, 20-40 s at 1 Hz, a 3 s gap, 1 Hz to 60 s, 15 s without fixes, then 1 Hz.
    const int64_t dt_us =
        k == 0 ? 0 : (t_us < 20000000 ? 100000 : (t_us == 40000000 ? 3000000 : 1000000));
    t_us += dt_us;
    const double t_s = static_cast<double>(t_us) * 1e-6;
    const bool fix = !(t_s > 60.5 && t_s < 76.0);
    const Vec2 truth{7.0 * t_s, 30.0 * std::sin(t_s / 20.0)};
    const mdptrack::estimate::Observation obs = NoisyFix(truth, &noise_m, &rng);
    tracker::UpdateInput input;
    input.time_us = static_cast<uint64_t>(t_us);
    input.observation = fix ? &obs : nullptr;
    const LibOwnState own = OwnStateOf(uav_m, heading_rad);
    input.own = own.pose;
    const int32_t x_mm = own.pose.x_mm;
    const int32_t y_mm = own.pose.y_mm;
    const int32_t heading_q16 = own.heading_q16;
    input.wind = &wind;
    const tracker::Command c = lib->Update(input);
    std::optional<Vec2> obs_m;
    if (fix) obs_m = Vec2{obs.x_mm / 1000.0, obs.y_mm / 1000.0};
    const auto r =
        twin.Update(t_s, obs_m, {x_mm / 1000.0, y_mm / 1000.0}, heading_q16 / 65536.0, wind_m_s);
    CHECK_EQUAL(lib->last_step().decided, r.decided);
    CHECK_EQUAL(lib->target_lost(), r.lost);
    if (r.lost) ++lost_calls;
    if (r.decided) {
      ++decisions;
      if (r.action == c.action_steps) ++agree;
    }
    if (t_us >= 110000000) break;
    // Fly the lib's command until the next call (the heading change spread over one step).
    const double dt_s = static_cast<double>(k == 0 ? 100000 : dt_us) * 1e-6;
    heading_rad += c.action_steps * step_rad * std::min(1.0, dt_s);
    uav_m = uav_m + dt_s * (12.0 * mdptrack::reference::UnitFromAngle(heading_rad) + wind_m_s);
  }
  const double pct = 100.0 * agree / decisions;
  std::printf("\ntimed twin vs lib: %d/%d decisions agree (%.2f%%), %d calls lost\n", agree,
              decisions, pct, lost_calls);
  CHECK(decisions > 80);
  CHECK(lost_calls >= 4);
  CHECK(pct >= 98.0);
}

// The chase against its twin, open loop on one stream both see: a target at 25 m/s through the
// air (19 m/s east over the ground, weaving 40 m across, into a 6 m/s headwind), fixes at 1 Hz
// with the paper's noise, the UAV flying the lib's command, in lookup and online modes. Both
// must chase on every decision once the velocity is known, and choose the same action except
// where the two estimators' roundings straddle an action boundary (measured 100% in both
// modes, so 97% leaves room for two straddles); pure pursuit toward the same estimate, a chase
// without the lead, agrees on 18% (lookup) and 25% (online) only, so under 50% shows the lead
// is what the twin and the lib share.
TEST(TrackerTwin, ChaseMatchesTheLibTrackerOpenLoop) {
  namespace tracker = mdptrack::tracker;
  namespace table = mdptrack::table;
  namespace fixed = mdptrack::fixed;
  namespace reference = mdptrack::reference;
  const ControllerContext ctx = mdptrack::test::CommittedTableContext();
  const LoadedTable loaded(ctx);
  const table::TableView& view = loaded.view;
  const DoublePolicy& policy = *ctx.policy;
  const auto lookup = [&policy](int32_t speed_index, int32_t ix, int32_t iy, int32_t heading) {
    return int32_t{policy.speeds[static_cast<size_t>(speed_index)]
                       .action[mdptrack::model::StateIndex(policy.params, ix, iy, heading)]};
  };
  for (const bool online : {false, true}) {
    const auto lib = std::make_unique<tracker::Tracker>();
    tracker::TrackerConfig config = tracker::DefaultConfig(view.params);
    config.mode = online ? tracker::ControllerMode::kOnline : tracker::ControllerMode::kLookup;
    CHECK(lib->Init(view, config) == tracker::InitStatus::kOk);
    reference::TrackerReference twin(policy.params,
                                     online ? reference::TrackerReferenceMode::kOnline
                                            : reference::TrackerReferenceMode::kLookup,
                                     lookup);
    std::mt19937_64 rng(11);
    std::normal_distribution<double> noise_m(0.0, 2.236);
    const tracker::Wind wind{-6000, 0};
    const Vec2 wind_m_s{-6.0, 0.0};
    const double step_rad = 2.0 * M_PI / view.heading_count;
    Vec2 uav_m{-80.0, 150.0};
    double heading_rad = -0.5;
    int32_t decisions = 0;
    int32_t chased = 0;
    int32_t agree = 0;
    int32_t pursuit_agree = 0;
    for (int32_t k = 0; k < 90; ++k) {
      const double t_s = k;
      const Vec2 truth{19.0 * t_s, 20.0 * std::sin(t_s / 8.0)};
      const mdptrack::estimate::Observation obs = NoisyFix(truth, &noise_m, &rng);
      tracker::UpdateInput input;
      input.time_us = static_cast<uint64_t>(k) * 1000000U;
      input.observation = &obs;
      const LibOwnState own = OwnStateOf(uav_m, heading_rad);
      input.own = own.pose;
      const int32_t x_mm = own.pose.x_mm;
      const int32_t y_mm = own.pose.y_mm;
      const int32_t heading_q16 = own.heading_q16;
      input.wind = &wind;
      const tracker::Command c = lib->Update(input);
      const auto r = twin.Update(t_s, Vec2{obs.x_mm / 1000.0, obs.y_mm / 1000.0},
                                 {x_mm / 1000.0, y_mm / 1000.0}, heading_q16 / 65536.0, wind_m_s);
      CHECK(r.decided);
      if (k >= 5) {
        ++decisions;
        if ((c.status & tracker::kStatusAboveTableSpeed) != 0 &&
            c.source == tracker::CommandSource::kChase) {
          ++chased;
        }
        if (r.action == c.action_steps) ++agree;
        // Pure pursuit toward the lib's own estimate: what a chase without the lead would do.
        tracker::CommandBuilder builder;
        builder.Init(view.params, view.heading_count);
        const tracker::Command pursuit =
            builder.TurnTowardTarget(lib->last_step().motion.x_mm, lib->last_step().motion.y_mm,
                                     {x_mm, y_mm, input.own.heading}, 0);
        if (pursuit.action_steps == c.action_steps) ++pursuit_agree;
      }
      heading_rad += c.action_steps * step_rad;
      uav_m = uav_m + (12.0 * mdptrack::reference::UnitFromAngle(heading_rad) + wind_m_s);
    }
    const double pct = 100.0 * agree / decisions;
    const double pursuit_pct = 100.0 * pursuit_agree / decisions;
    std::printf(
        "\nchase twin vs lib (%s): %d/%d decisions agree (%.2f%%), %d chased, pure pursuit"
        " agrees on %.2f%%\n",
        online ? "online" : "lookup", agree, decisions, pct, chased, pursuit_pct);
    LONGS_EQUAL(decisions, chased);
    CHECK(pct >= 97.0);
    CHECK(pursuit_pct < 50.0);
  }
}
