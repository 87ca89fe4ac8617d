#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "sim/baselines.hpp"
#include "sim/runner.hpp"
#include "sim/scenario.hpp"
#include "sim/wind.hpp"

// CppUTest last: its leak detector redefines operator new.
#include <CppUTest/TestHarness.h>

// The air mass (steady wind, gusts, the EKF-like estimate), observations faster than the
// decision step, and npfg; `mdptrack sim`'s refusals of bad --wind, --gust, --obs-rate.

using namespace mdptrack::sim;
namespace model = mdptrack::model;

namespace {

ControllerSetup Table1Setup() {
  ControllerSetup s;
  s.airframe = AirframeFromModel(model::Table1Params());
  return s;
}

/// Flies straight and records every call.
class RecordingController final : public Controller {
 public:
  [[nodiscard]] std::string Name() const override { return "recording"; }
  void Reset(const ControllerSetup& setup) override {
    calls.clear();
    wind_truth = setup.wind_truth;
  }
  [[nodiscard]] double Decide(const StepInput& in) override {
    calls.push_back(in);
    return 0.0;
  }
  std::vector<StepInput> calls;
  const WindSeries* wind_truth = nullptr;
};

struct Command {
  int status = -1;
  std::string output;  // stdout and stderr
};

Command RunSim(const std::string& args) {
  Command c;
  const std::string cmd = "cd / && '" MDPTRACK_CLI_PATH "' sim " + args + " 2>&1";
  FILE* f = popen(cmd.c_str(), "r");
  if (f == nullptr) return c;
  for (int ch = std::fgetc(f); ch != EOF; ch = std::fgetc(f))
    c.output.push_back(static_cast<char>(ch));
  const int raw = pclose(f);
  c.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  return c;
}

}  // namespace

TEST_GROUP(Wind){};

TEST(Wind, DirectionIsWhereTheWindComesFrom) {
  const Vec2 westerly = WindFromMeteorological(6.0, 270.0);  // from the west, blows east
  DOUBLES_EQUAL(6.0, westerly.x, 1e-12);
  DOUBLES_EQUAL(0.0, westerly.y, 1e-12);
  const Vec2 northerly = WindFromMeteorological(6.0, 0.0);  // from the north, blows south
  DOUBLES_EQUAL(0.0, northerly.x, 1e-12);
  DOUBLES_EQUAL(-6.0, northerly.y, 1e-12);
}

TEST(Wind, ASteadyWindCarriesTheUavByWindTimesTime) {
  const ControllerSetup setup = Table1Setup();
  const Scenario sc = StraightScenario(4.0, 100);
  const auto stream = ObserveStream(sc.track, {5.0, 0.0, 1}, 3, 1, 1.0);
  RecordingController still_pilot;
  RecordingController windy_pilot;
  const RunResult still = RunClosedLoop(sc, stream, still_pilot, setup, WindSeries());
  const WindSeries wind(WindOptions{6.0, 270.0, 0.0}, 100.0, 1);
  const RunResult windy = RunClosedLoop(sc, stream, windy_pilot, setup, wind);
  // Both fly straight east through the air; the air mass adds 6 m/s east for 99 steps.
  const Vec2 shift = windy.steps.back().uav.position_m - still.steps.back().uav.position_m;
  DOUBLES_EQUAL(6.0 * 99.0, shift.x, 1e-6);  // 1e-6 m: the sum of 99 rounded displacements
  DOUBLES_EQUAL(0.0, shift.y, 1e-6);
  // The controller got the estimate in wind and nothing in still air; the truth reaches
  // only through the setup (the oracle's).
  CHECK_FALSE(still_pilot.calls.front().wind_m_s.has_value());
  CHECK_TRUE(windy_pilot.calls.front().wind_m_s.has_value());
  CHECK_TRUE(still_pilot.wind_truth == nullptr);
  CHECK_TRUE(windy_pilot.wind_truth != nullptr);
}

TEST(Wind, TheEstimateLagsAndIsSlightlyBiased) {
  // True wind: still for 10 s, then 10 m/s towards +x.
  std::vector<Vec2> truth;
  for (int i = 0; i < 1000; ++i)
    truth.push_back(i * kWindSampleS < 10.0 ? Vec2{} : Vec2{10.0, 0.0});
  const WindSeries wind(truth);
  DOUBLES_EQUAL(0.0, Norm(wind.EstimateAt(9.9)), 1e-12);
  // One time constant after the step: 1 - 1/e of the step, scaled; 0.1 m/s covers the
  // 0.1 s sampling of the lag.
  const double lag_m_s = Norm(wind.EstimateAt(10.0 + kEstimateLagS));
  DOUBLES_EQUAL(kEstimateScale * 10.0 * (1.0 - std::exp(-1.0)), lag_m_s, 0.1);
  // Settled: the scale and the rotation are what is left.
  const Vec2 settled = wind.EstimateAt(60.0);
  DOUBLES_EQUAL(kEstimateScale * 10.0, Norm(settled), 1e-3);
  DOUBLES_EQUAL(kEstimateRotationDeg, std::atan2(settled.y, settled.x) * 180.0 / std::numbers::pi,
                1e-3);
}

TEST(Wind, GustsHaveTheirSigmaAndAStillAirMassIsStill) {
  const WindSeries gusty(WindOptions{0.0, 0.0, 2.0}, 20000.0, 7);
  double ss = 0.0;
  int n = 0;
  for (double t = 0.0; t < 20000.0; t += 1.0, ++n) ss += gusty.TrueAt(t).x * gusty.TrueAt(t).x;
  // 20000 s are 2000 time constants: the sample sigma is within about 5% (3 sigma of its
  // sampling error); 15% rules out a wrong discretisation.
  DOUBLES_EQUAL(2.0, std::sqrt(ss / n), 0.3);
  const WindSeries still(WindOptions{}, 100.0, 7);
  CHECK_TRUE(still.still());
  DOUBLES_EQUAL(0.0, Norm(still.Displacement(0.0, 50.0)), 0.0);
}

TEST_GROUP(ObservationRate){};

TEST(ObservationRate, TheControllerIsCalledAtEveryObservationWithItsTime) {
  const ControllerSetup setup = Table1Setup();
  const Scenario sc = StraightScenario(4.0, 50);
  RecordingController slow;
  RecordingController fast;
  const RunResult r1 =
      RunClosedLoop(sc, ObserveStream(sc.track, {5.0, 0.0, 1}, 3, 1, 1.0), slow, setup, {});
  const RunResult r10 =
      RunClosedLoop(sc, ObserveStream(sc.track, {5.0, 0.0, 1}, 3, 10, 1.0), fast, setup, {});
  LONGS_EQUAL(50, slow.calls.size());
  LONGS_EQUAL(500, fast.calls.size());
  LONGS_EQUAL(r1.steps.size(), r10.steps.size());
  size_t decisions = 0;
  for (size_t i = 0; i < fast.calls.size(); ++i) {
    DOUBLES_EQUAL(0.1 * static_cast<double>(i), fast.calls[i].t_s, 1e-9);
    CHECK_EQUAL(i % 10 == 0, fast.calls[i].decision);
    if (fast.calls[i].decision) ++decisions;
    CHECK_TRUE(fast.calls[i].obs_m.has_value());
    // Each observation is of the target at its own time (noise sigma sqrt(5) m: 12 m is over
    // 5 sigma).
    DOUBLES_EQUAL(4.0 * fast.calls[i].t_s, fast.calls[i].obs_m->x, 12.0);
  }
  LONGS_EQUAL(50, decisions);
  // Between decisions the UAV is where it flies: 12 m/s east from the last decision point.
  DOUBLES_EQUAL(fast.calls[10].uav_position_m.x + 0.5 * 12.0, fast.calls[15].uav_position_m.x,
                1e-9);
}

TEST(ObservationRate, OnePerStepIsTheDecisionStepStream) {
  const Scenario sc = CycloidScenario(80);
  const auto plain = Observe(sc.track, {5.0, 0.2, 3}, 21);
  const auto stream = ObserveStream(sc.track, {5.0, 0.2, 3}, 21, 1, 1.0);
  LONGS_EQUAL(plain.size(), stream.size());
  for (size_t k = 0; k < plain.size(); ++k) {
    CHECK_EQUAL(plain[k].has_value(), stream[k].obs_m.has_value());
    if (plain[k]) DOUBLES_EQUAL(plain[k]->x, stream[k].obs_m->x, 0.0);
  }
}

TEST_GROUP(Npfg){};

TEST(Npfg, CirclesAParkedTargetAtAboutItsRadius) {
  const ControllerSetup setup = Table1Setup();
  const Scenario sc = StraightScenario(0.0, 400);
  for (const double wind_m_s : {0.0, 4.0}) {
    NpfgController npfg;
    const WindSeries wind(WindOptions{wind_m_s, 90.0, 0.0}, 400.0, 1);
    const RunResult r =
        RunClosedLoop(sc, ObserveStream(sc.track, {5.0, 0.0, 1}, 5, 1, 1.0), npfg, setup, wind);
    double sum = 0.0;
    for (size_t k = 200; k < r.steps.size(); ++k) sum += r.steps[k].distance_m;
    const double mean_m = sum / static_cast<double>(r.steps.size() - 200);
    const double r_m = setup.airframe.min_turn_radius_m;
    if (wind_m_s == 0.0) {
      // R_min is 60 m; the tightest quantised turn (2 steps of 2 pi/64 per second at 12 m/s)
      // is a 61 m circle and the estimate is noisy: within 15 m.
      DOUBLES_EQUAL(r_m, mean_m, 15.0);
    } else {
      // Downwind the ground speed is 16 m/s and the tightest ground turn 16^2 / (12 * 0.196)
      // = 109 m: the orbit must widen there, but it must stay an orbit.
      CHECK_TRUE(mean_m > r_m && mean_m < 1.6 * r_m);
    }
  }
}

TEST_GROUP(SimOptions){};

TEST(SimOptions, BadWindGustAndRateAreRefusedWithExit2) {
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"--wind -1", "--wind"},          {"--wind 31", "--wind"},
      {"--wind six", "--wind"},         {"--wind 6,400", "--wind"},
      {"--wind 6,x", "--wind"},         {"--wind 6,", "--wind"},
      {"--gust -0.5", "--gust"},        {"--gust nan", "--gust"},
      {"--gust 40", "--gust"},          {"--obs-rate 0", "--obs-rate"},
      {"--obs-rate 2.5", "--obs-rate"}, {"--obs-rate 1000", "--obs-rate"},
      {"--obs-rate ten", "--obs-rate"}};
  for (const auto& [args, names] : bad) {
    const Command c =
        RunSim("--scenario cycloid --controller heuristic --seeds 1 --steps 20 " + args);
    if (c.status != 2 || c.output.find(names) == std::string::npos) {
      FAIL((args + " gave " + std::to_string(c.status) + ": " + c.output).c_str());
    }
  }
}

// Every option's bad values: exit 2, one line on stderr naming the option, nothing run (no
// table on stdout).
TEST(SimOptions, EveryOptionRefusesABadValueWithOneLineAndExit2) {
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"--scenario nosuch", "nosuch"},
      {"--scenario csv:/nonexistent.csv", "/nonexistent.csv"},
      {"--controller nosuch", "nosuch"},
      {"--seeds 0", "--seeds"},
      {"--seeds -3", "--seeds"},
      {"--seeds 1001", "--seeds"},
      {"--steps -1", "--steps"},
      {"--steps x", "--steps"},
      {"--seed -1", "--seed"},
      {"--seed 1.5", "--seed"},
      {"--seed x", "--seed"},
      {"--noise-var nan", "--noise-var"},
      {"--noise-var -1", "--noise-var"},
      {"--noise-var inf", "--noise-var"},
      {"--dropout-prob nan", "--dropout-prob"},
      {"--dropout-prob 1.5", "--dropout-prob"},
      {"--dropout-burst 0", "--dropout-burst"},
      {"--horizon 0", "--horizon"},
      {"--horizon nan", "--horizon"},
      {"--beam 0", "--beam"},
      {"--tail -1", "--tail"},
      {"--merge-cell nan", "--merge-cell"},
      {"--merge-cell 0", "--merge-cell"},
      {"--policy /nonexistent.policy", "/nonexistent.policy"},
      {"--tables /nonexistent.bin", "/nonexistent.bin"},
      {"--tables /etc/hostname", "--tables"},
      {"--config /nonexistent.json", "/nonexistent.json"},
      {"--jobs 0", "--jobs"},
      {"--jobs 65", "--jobs"},
      {"--wind nan", "--wind"},
      {"--wind 5,nan", "--wind"},
      {"--gust inf", "--gust"},
      {"--obs-rate 0", "--obs-rate"},
      {"--obs-rate -2", "--obs-rate"},
      {"--obs-rate nan", "--obs-rate"},
      {"--noise-sweep --sweep-sigma nan", "--sweep-sigma"},
      {"--noise-sweep --sweep-sigma -1", "--sweep-sigma"},
      {"--no-such-option", "--no-such-option"},
  };
  for (const auto& [args, names] : bad) {
    const Command c =
        RunSim("--scenario cycloid --controller heuristic --seeds 1 --steps 20 " + args);
    const bool one_line = !c.output.empty() && c.output.find('\n') == c.output.size() - 1;
    if (c.status != 2 || !one_line || c.output.find(names) == std::string::npos) {
      FAIL((args + " gave " + std::to_string(c.status) + ": " + c.output).c_str());
    }
  }
}

// The held-out set: a short smoke run (1 seed, 30 steps) prints every scenario's RMSE and the
// summary keys; the set refuses another scenario, another seed range and the other modes.
TEST(SimOptions, HeldoutRunsItsOwnSetAndSeedsAndPrintsTheSummary) {
  const Command c = RunSim(
      "--heldout --seeds 1 --steps 30 --controller online --controller l1 --controller oracle");
  LONGS_EQUAL(0, c.status);
  CHECK_TRUE(c.output.find("# held-out set: seeds 1001-1001") != std::string::npos);
  for (const auto& s : HeldoutScenarioNames()) {
    for (const char* controller : {"online", "l1", "oracle"}) {
      const std::string key = std::string("rmse_") + controller + "_" + s + "_m: ";
      if (c.output.find(key) == std::string::npos) FAIL((key + " missing").c_str());
    }
    const std::string ratio = "online_over_oracle_" + s + ": ";
    if (c.output.find(ratio) == std::string::npos) FAIL((ratio + " missing").c_str());
  }
  CHECK_TRUE(c.output.find("heldout_online_over_oracle: ") != std::string::npos);
  CHECK_TRUE(c.output.find("heldout_online_over_best_baseline: ") != std::string::npos);

  const std::vector<std::pair<std::string, std::string>> bad = {
      {"--heldout --seeds 11", "--seeds"},           {"--heldout --seed 1", "--seed"},
      {"--heldout --scenario zigzag", "--scenario"}, {"--heldout --paper", "--paper"},
      {"--heldout --noise-sweep", "--noise-sweep"},
  };
  for (const auto& [args, names] : bad) {
    const Command r = RunSim(args + " --controller l1 --steps 20");
    const bool one_line = !r.output.empty() && r.output.find('\n') == r.output.size() - 1;
    if (r.status != 2 || !one_line || r.output.find(names) == std::string::npos) {
      FAIL((args + " gave " + std::to_string(r.status) + ": " + r.output).c_str());
    }
  }
}

TEST(SimOptions, WindAndRateRunAndSayWhatTheyFlew) {
  const Command c = RunSim(
      "--scenario cycloid --controller heuristic --controller npfg --seeds 1 --steps 30 "
      "--wind 6,90 --gust 1 --obs-rate 10");
  LONGS_EQUAL(0, c.status);
  CHECK_TRUE(c.output.find("# wind 6.00 m/s from 90.0 deg, gust sigma 1.00 m/s") !=
             std::string::npos);
  CHECK_TRUE(c.output.find("10 observation(s) per decision step") != std::string::npos);
  CHECK_TRUE(c.output.find("rmse_npfg_cycloid_m: ") != std::string::npos);
  // stderr is a pipe here: no progress line.
  CHECK_TRUE(c.output.find("runs (") == std::string::npos);
}
