#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <numbers>

#include "pack/synthetic_policy.hpp"
#include "sim/baseline_estimator.hpp"
#include "sim/baselines.hpp"
#include "sim/lib_tracker.hpp"
#include "sim/oracle.hpp"
#include "sim/reference_tracker.hpp"
#include "sim/registry.hpp"
#include "sim/runner.hpp"
#include "solve/policy_file.hpp"
#include "support/small_models.hpp"

// CppUTest last: its leak detector redefines operator new.
#include <CppUTest/TestHarness.h>

using namespace mdptrack::sim;
namespace model = mdptrack::model;
namespace pack = mdptrack::pack;
namespace tracker = mdptrack::tracker;

namespace {

ControllerSetup Table1Setup() {
  ControllerSetup s;
  s.airframe = AirframeFromModel(model::Table1Params());
  return s;
}

/// True if `change` is one of the five actions (within rounding of the multiplication).
bool IsAction(double change, const Airframe& a) {
  const double steps = change / a.heading_step_rad;
  return std::abs(steps - std::round(steps)) < 1e-9 && std::abs(steps) <= a.max_action_steps;
}

}  // namespace

TEST_GROUP(BaselineEstimator){};

TEST(BaselineEstimator, FiniteDifferenceIsExactOnCleanData) {
  BaselineFiniteDifference fd;
  CHECK_FALSE(fd.Update(0.0, std::nullopt).valid);
  fd.Update(0.0, Vec2{0.0, 0.0});
  BaselineEstimate e = fd.Update(1.0, Vec2{3.0, 4.0});
  DOUBLES_EQUAL(3.0, e.velocity_m_s.x, 1e-12);
  e = fd.Update(2.0, std::nullopt);  // dropout: dead reckoning
  DOUBLES_EQUAL(6.0, e.position_m.x, 1e-12);
  DOUBLES_EQUAL(8.0, e.position_m.y, 1e-12);
}

TEST(BaselineEstimator, KalmanConvergesOnANoisyStraightTarget) {
  const Scenario s = StraightScenario(7.0, 200);
  const auto obs = Observe(s.track, {5.0, 0.1, 2}, 11);
  BaselineKalman kf(BaselineEstimator::kAccelPsd, 5.0);
  BaselineEstimate e;
  for (size_t k = 0; k < s.track.size(); ++k) e = kf.Update(s.track[k].t_s, obs[k]);
  CHECK(e.valid);
  // Steady-state velocity error of a CV filter with q = 0.5, R = 5 is about 0.6 m/s (1 sigma);
  // 2 m/s rules out a broken filter without flaking.
  DOUBLES_EQUAL(7.0, e.velocity_m_s.x, 2.0);
  DOUBLES_EQUAL(0.0, e.velocity_m_s.y, 2.0);
  DOUBLES_EQUAL(s.track.back().position_m.x, e.position_m.x, 6.0);  // ~3 sigma of position
}

TEST_GROUP(Baselines){};

TEST(Baselines, EveryAnswerIsAnActionAndNoObservationMeansStraight) {
  const ControllerSetup setup = Table1Setup();
  const Scenario sc = CycloidScenario(150);
  const auto obs = Observe(sc.track, {5.0, 0.1, 3}, 5);
  std::vector<std::unique_ptr<Controller>> all;
  all.push_back(std::make_unique<RafiController>());
  all.push_back(std::make_unique<HeuristicController>(BaselineEstimatorKind::kFiniteDifference));
  all.push_back(std::make_unique<HeuristicController>());
  all.push_back(std::make_unique<LgvfController>());
  all.push_back(std::make_unique<L1Controller>());
  for (auto& c : all) {
    c->Reset(setup);
    DOUBLES_EQUAL(0.0, c->Decide({0.0, std::nullopt, {0.0, -150.0}, 0.0}), 0.0);
    const RunResult r = RunClosedLoop(sc, obs, *c, setup);
    bool turned = false;
    for (const auto& st : r.steps) turned = turned || st.heading_change_rad != 0.0;
    CHECK_TEXT(turned, c->Name().c_str());
    // The runner quantises every answer, so replay Decide to check the raw answers.
    c->Reset(setup);
    for (size_t k = 0; k < sc.track.size(); ++k) {
      const double change = c->Decide(
          {sc.track[k].t_s, obs[k], r.steps[k].uav.position_m, r.steps[k].uav.heading_rad});
      CHECK_TEXT(IsAction(change, setup.airframe), c->Name().c_str());
    }
  }
}

TEST(Baselines, RafiStraightInsideTheOrbitAndOntoTheTangentOutside) {
  const ControllerSetup setup = Table1Setup();
  RafiController rafi;
  rafi.Reset(setup);
  // Parked target 30 m ahead: inside R_min = 60 m, fly straight.
  DOUBLES_EQUAL(0.0, rafi.Decide({0.0, Vec2{30.0, 0.0}, {0.0, 0.0}, 0.0}), 0.0);
  rafi.Reset(setup);
  // Target 1000 m due north while heading east: the tangent is ~86.6 deg left, so the
  // largest left turn.
  DOUBLES_EQUAL(2.0 * setup.airframe.heading_step_rad,
                rafi.Decide({0.0, Vec2{0.0, 1000.0}, {0.0, 0.0}, 0.0}), 1e-15);
}

TEST(Baselines, HeuristicPicksTheActionClosestToTheOrbit) {
  const ControllerSetup setup = Table1Setup();
  HeuristicController h;
  h.Reset(setup);
  // Parked target 60 m to the north, heading east. The candidate next positions are 12 m
  // along the headings k * 2 pi / 64, k in -2..2; the expected answer is computed here
  // independently of the controller's loop order.
  const Vec2 target{0.0, 60.0};
  double best = 1e9;
  int32_t best_k = 0;
  for (int32_t k : {0, -1, 1, -2, 2}) {
    const Vec2 p = 12.0 * UnitFromAngle(k * setup.airframe.heading_step_rad);
    const double err = std::abs(Norm(p - target) - 60.0);
    if (err < best) best = err, best_k = k;
  }
  DOUBLES_EQUAL(best_k * setup.airframe.heading_step_rad, h.Decide({0.0, target, {0.0, 0.0}, 0.0}),
                1e-15);
}

TEST_GROUP(Lookup){};

// The double twin of the Tracker's lookup mode (its stages: tests/host/reference).
TEST(Lookup, FliesThePolicyActionAndTurnsTowardTheTargetOffTheGrid) {
  const model::ModelParams p = mdptrack::test::Table1With(5, 5, {0, 5000});
  CHECK(model::Validate(p) == model::ModelStatus::kOk);
  // A policy whose action at state index i is (i mod 5) - 2, at both speeds.
  auto policy = std::make_shared<DoublePolicy>();
  policy->params = p;
  policy->model_hash = model::ModelHash(p);
  const size_t n = model::StatesPerSpeed(p);
  for (const int32_t v : {0, 5000}) {
    SpeedPolicy sp{v, std::vector<int8_t>(n, 0)};
    for (size_t i = 0; i < n; ++i) sp.action[i] = static_cast<int8_t>(static_cast<int>(i % 5) - 2);
    policy->speeds.push_back(sp);
  }
  STRCMP_EQUAL("", CheckPolicy(*policy).c_str());
  ReferenceTrackerController lookup(policy, "lookup",
                                    mdptrack::reference::TrackerReferenceMode::kLookup);
  ControllerSetup setup = Table1Setup();
  lookup.Reset(setup);
  // Parked target at the origin; the UAV 12 m east heading +x: state (3, 2, 0).
  const size_t idx = model::StateIndex(p, 3, 2, 0);
  const double expected = (static_cast<int>(idx % 5) - 2) * setup.airframe.heading_step_rad;
  DOUBLES_EQUAL(expected, lookup.Decide({0.0, Vec2{0.0, 0.0}, {12.0, 0.0}, 0.0}), 1e-15);
  // Off the grid it turns toward the target: target due north, heading east -> hard left.
  lookup.Reset(setup);
  DOUBLES_EQUAL(2.0 * setup.airframe.heading_step_rad,
                lookup.Decide({0.0, Vec2{0.0, 500.0}, {0.0, 0.0}, 0.0}), 1e-15);
  // A corrupted policy is refused.
  policy->speeds[1].action[7] = 3;
  CHECK(CheckPolicy(*policy).find("out of range") != std::string::npos);
  policy->speeds[1].action[7] = 0;
  policy->model_hash ^= 1;
  CHECK(CheckPolicy(*policy).find("hash") != std::string::npos);
}

TEST(Lookup, MissingPolicyFileIsAClearError) {
  const PolicyLoadResult r = LoadPolicy("/nonexistent/table1.policy");
  CHECK_FALSE(r.policy.has_value());
  CHECK(r.error.find("not found") != std::string::npos);
  std::string why;
  CHECK(DefaultRegistry().Make("lookup", ControllerContext{}, &why) == nullptr);
  CHECK(why.find("policy") != std::string::npos);
  CHECK(DefaultRegistry().Make("nope", ControllerContext{}, &why) == nullptr);
  CHECK(why.find("unknown") != std::string::npos);
}

TEST_GROUP(Oracle){};

TEST(Oracle, OrbitsAParkedTargetNearTheMinimumRadius) {
  Scenario sc;
  for (int k = 0; k < 120; ++k) sc.track.push_back({1.0 * k, {0.0, 0.0}, {0.0, 0.0}});
  sc.uav_start = {{0.0, -60.0}, 0.0};
  OracleController oracle({16, 64, 1.0});
  const RunResult r = RunClosedLoop(sc, {}, oracle, Table1Setup());
  // The tightest circle of this airframe: chord 12 m per 2*2pi/64 rad, radius
  // 12 / (2 sin(pi/32)) = 61.2 m; keeping the orbit it never drifts beyond ~70 m.
  for (size_t k = 10; k < r.steps.size(); ++k) CHECK(r.steps[k].distance_m < 70.0);
  CHECK(r.metrics.rmse_m < 70.0);
  // Without truth it flies straight.
  OracleController blind;
  blind.Reset(Table1Setup());
  DOUBLES_EQUAL(0.0, blind.Decide({0.0, Vec2{}, {0.0, 0.0}, 0.0}), 0.0);
}

TEST(Lookup, ReadsSolverFilesAndRefusesCorruptOnes) {
  const model::ModelParams p = mdptrack::test::Table1With(5, 3, {0});
  mdptrack::solve::PolicySet set;
  set.params = p;
  set.model_hash = model::ModelHash(p);
  const size_t n = model::StatesPerSpeed(p);
  mdptrack::solve::SpeedSolution sol;
  sol.target_speed_mm_s = 0;
  for (size_t i = 0; i < n; ++i) {
    sol.action.push_back(static_cast<int8_t>(static_cast<int>((i * 7) % 5) - 2));
    sol.value.push_back(1.0);
  }
  set.speeds.push_back(sol);
  const auto path = std::filesystem::temp_directory_path() / "mdptrack_sim_test.policy";
  std::string error;
  CHECK_TEXT(mdptrack::solve::WritePolicyFile(path, set, &error), error.c_str());
  const PolicyLoadResult r = LoadPolicy(path);
  CHECK_TEXT(r.policy.has_value(), r.error.c_str());
  LONGS_EQUAL(1, r.policy->speeds.size());
  CHECK(r.policy->speeds[0].action == sol.action);
  // Truncated by one byte: refused with the reader's reason, no crash.
  std::filesystem::resize_file(path, std::filesystem::file_size(path) - 1);
  const PolicyLoadResult bad = LoadPolicy(path);
  CHECK_FALSE(bad.policy.has_value());
  CHECK(bad.error.find("cannot read policy") != std::string::npos);
  // A blob that claims to be a packed table but is garbage.
  std::ofstream(path, std::ios::binary) << "MDPT garbage";
  const PolicyLoadResult junk = LoadPolicy(path);
  CHECK_FALSE(junk.policy.has_value());
  CHECK(junk.error.find("refused") != std::string::npos);
}

TEST_GROUP(LibTracker){};

// A packed table whose heading count the rollouts cannot serve: `online` is refused when it is
// made, with the Tracker's reason, instead of holding heading silently; `lookup-fx` (no
// rollouts) serves it.
TEST(LibTracker, ATableTheModeCannotServeIsRefusedWhenTheControllerIsMade) {
  model::ModelParams p = pack::SmallTestParams();
  p.heading_count = 48;
  const std::vector<uint8_t> blob = pack::SyntheticTableBlob(p, 3);
  LibTrackerController online("online", tracker::ControllerMode::kOnline, blob);
  CHECK_FALSE(online.ok());
  CHECK(online.error().find("tracker init refused it (bad_rollout_config)") != std::string::npos);
  LibTrackerController lookup("lookup-fx", tracker::ControllerMode::kLookup, blob);
  CHECK_TEXT(lookup.ok(), lookup.error().c_str());
}
