#include <cmath>

#include "sim/metrics.hpp"
#include "sim/runner.hpp"

// CppUTest last: its leak detector redefines operator new.
#include <CppUTest/TestHarness.h>

using namespace mdptrack::sim;

TEST_GROUP(Metrics){};

TEST(Metrics, HandMadeDistances) {
  const RunMetrics m = ComputeMetrics({3.0, 4.0, 0.0, 5.0}, 3.5);
  // sqrt((9 + 16 + 0 + 25) / 4) = sqrt(12.5); exact up to one rounding.
  DOUBLES_EQUAL(std::sqrt(12.5), m.rmse_m, 1e-12);
  DOUBLES_EQUAL(3.0, m.mean_distance_m, 1e-12);
  DOUBLES_EQUAL(0.5, m.within_c_max, 0.0);
  LONGS_EQUAL(4, m.steps);
  const RunMetrics boundary = ComputeMetrics({3.5}, 3.5);
  DOUBLES_EQUAL(1.0, boundary.within_c_max, 0.0);  // d == C_max counts as within
  const RunMetrics empty = ComputeMetrics({}, 3.5);
  DOUBLES_EQUAL(0.0, empty.rmse_m, 0.0);
  LONGS_EQUAL(0, empty.steps);
}

TEST(Metrics, SummaryAndGap) {
  const MeanStd s = Summarise({1.0, 2.0, 3.0});
  DOUBLES_EQUAL(2.0, s.mean, 1e-12);
  DOUBLES_EQUAL(1.0, s.std, 1e-12);  // sample std, n - 1
  DOUBLES_EQUAL(0.0, Summarise({4.0}).std, 0.0);
  DOUBLES_EQUAL(0.5, GapClosed(100.0, 80.0, 60.0), 1e-12);
  DOUBLES_EQUAL(1.0, GapClosed(100.0, 60.0, 60.0), 1e-12);
  DOUBLES_EQUAL(-0.5, GapClosed(100.0, 120.0, 60.0), 1e-12);
  CHECK(std::isnan(GapClosed(60.0, 70.0, 60.0)));
}

namespace {

/// Always answers a fixed change (possibly outside the action set).
class Constant final : public Controller {
 public:
  explicit Constant(double change) : change_(change) {}
  std::string Name() const override { return "constant"; }
  void Reset(const ControllerSetup&) override { resets_++; }
  double Decide(const StepInput& in) override {
    last_t_ = in.t_s;
    return change_;
  }
  int resets_ = 0;
  double last_t_ = -1.0;

 private:
  double change_;
};

}  // namespace

TEST(Metrics, ClosedLoopOnAParkedTarget) {
  Scenario sc;
  sc.name = "parked";
  for (int k = 0; k < 50; ++k) sc.track.push_back({1.0 * k, {0.0, 0.0}, {0.0, 0.0}});
  sc.uav_start = {{0.0, -150.0}, 0.0};
  const auto obs = Observe(sc.track, {0.0, 0.0, 1}, 1);
  ControllerSetup setup;
  Constant straight(0.0);
  const RunResult r = RunClosedLoop(sc, obs, straight, setup);
  LONGS_EQUAL(1, straight.resets_);
  DOUBLES_EQUAL(49.0, straight.last_t_, 0.0);
  std::vector<double> d;
  for (int k = 0; k < 50; ++k) d.push_back(std::hypot(12.0 * k, 150.0));
  const RunMetrics expected = ComputeMetrics(d, 300.0);
  // The UAV flies east at 12 m/s; positions accumulate 50 rounded additions.
  DOUBLES_EQUAL(expected.rmse_m, r.metrics.rmse_m, 1e-9);
  DOUBLES_EQUAL(expected.within_c_max, r.metrics.within_c_max, 0.0);
  // A request beyond the limit is clamped to the largest action (2 * 2 pi / 64).
  Constant hard_left(1.0);
  const RunResult turn = RunClosedLoop(sc, obs, hard_left, setup);
  DOUBLES_EQUAL(2.0 * 2.0 * std::numbers::pi / 64.0, turn.steps[0].heading_change_rad, 1e-15);
  DOUBLES_EQUAL(turn.steps[0].heading_change_rad, turn.steps[1].uav.heading_rad, 1e-15);
}

TEST_GROUP(Plant){};

TEST(Plant, QuantisationAndTransition) {
  const Airframe a = AirframeFromModel(mdptrack::model::Table1Params());
  const double step = 2.0 * std::numbers::pi / 64.0;
  DOUBLES_EQUAL(step, a.heading_step_rad, 1e-15);
  DOUBLES_EQUAL(60.0, a.min_turn_radius_m, 0.0);
  LONGS_EQUAL(2, a.max_action_steps);
  // Nearest action, sweeping through the half-way points.
  LONGS_EQUAL(0, NearestActionSteps(0.49 * step, a));
  LONGS_EQUAL(1, NearestActionSteps(0.51 * step, a));
  LONGS_EQUAL(-1, NearestActionSteps(-0.51 * step, a));
  LONGS_EQUAL(2, NearestActionSteps(10.0 * step, a));
  LONGS_EQUAL(-2, NearestActionSteps(-10.0 * step, a));
  // Wrap: a change of 2 pi - step is a turn of -step.
  LONGS_EQUAL(-1, NearestActionSteps(2.0 * std::numbers::pi - step, a));
  LONGS_EQUAL(0, NearestActionSteps(std::nan(""), a));
  LONGS_EQUAL(0, NearestActionSteps(INFINITY, a));
  const UavState s = StepUav({{1.0, 2.0}, 0.0}, std::numbers::pi / 2.0, a);
  // Heading change first, then 12 m straight: (1, 14); cos(pi/2) rounding is 1e-16.
  DOUBLES_EQUAL(1.0, s.position_m.x, 1e-12);
  DOUBLES_EQUAL(14.0, s.position_m.y, 1e-12);
  DOUBLES_EQUAL(-std::numbers::pi, WrapPi(std::numbers::pi), 1e-15);
  DOUBLES_EQUAL(0.5, WrapPi(0.5 + 4.0 * std::numbers::pi), 1e-12);
}
