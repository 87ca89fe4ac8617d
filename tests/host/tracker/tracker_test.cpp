// Portable tests of lib/tracker (host under CppUTest, firmware under tests/firmware/unit): the
// defined safe behaviours (the C ABI: tracker_capi_test.cpp), on the table Shared() provides
// (tracker_test_table.hpp: a solved reduced model on the host, the committed Table I on
// firmware). Host-only (the double pipeline with Eigen and the solver's policies):
// tracker_host_test.cpp.
#include <cmath>
#include <limits>

#include "mdptrack/tracker/tracker.hpp"
#include "tracker_test_table.hpp"

// CppUTest last: its leak-detector macros redefine new.
#include <CppUTest/TestHarness.h>

namespace {

using mdptrack::fixed::Angle;
using mdptrack::fixed::Q16;
namespace tracker = mdptrack::tracker;
namespace table = mdptrack::table;
using mdptrack::test::Shared;

constexpr double kPi = 3.14159265358979323846;

}  // namespace

TEST_GROUP(TrackerBehaviour) {
  tracker::Tracker* t = nullptr;
  void setup() override { t = new tracker::Tracker(); }
  void teardown() override { delete t; }
  void InitLookup() {
    auto config = tracker::DefaultConfig(Shared().params);
    config.mode = tracker::ControllerMode::kLookup;
    CHECK(t->Init(Shared().view, config) == tracker::InitStatus::kOk);
  }
};

TEST(TrackerBehaviour, UninitialisedHoldsHeading) {
  const auto c = t->Update(nullptr, {0, 0, Angle()});
  LONGS_EQUAL(0, c.action_steps);
  CHECK(c.status & tracker::kStatusNotInitialised);
  CHECK(c.source == tracker::CommandSource::kHoldHeading);
}

TEST(TrackerBehaviour, InitRefusesEmptyTableAndBadConfig) {
  table::TableView empty;
  CHECK(t->Init(empty, tracker::DefaultConfig(Shared().params)) ==
        tracker::InitStatus::kEmptyTable);
  auto config = tracker::DefaultConfig(Shared().params);
  config.estimator_config.step_ms = 500;
  CHECK(t->Init(Shared().view, config) == tracker::InitStatus::kStepMismatch);
  config = tracker::DefaultConfig(Shared().params);
  config.estimator_config.obs_sigma_mm = -1;
  CHECK(t->Init(Shared().view, config) == tracker::InitStatus::kBadEstimatorConfig);
  CHECK_FALSE(t->initialised());
}

TEST(TrackerBehaviour, NoObservationYetHoldsHeading) {
  InitLookup();
  const auto c = t->Update(nullptr, {0, 0, Angle()});
  LONGS_EQUAL(0, c.action_steps);
  CHECK(c.status & tracker::kStatusNoTarget);
  CHECK(c.status & tracker::kStatusNoObservation);
}

TEST(TrackerBehaviour, LookupCommandIsTheTableActionAtTheGridState) {
  InitLookup();
  // A target driving along +x at 4 m/s, the UAV 100 m to its left, both observed each step.
  for (int step = 0; step < 20; ++step) {
    const mdptrack::estimate::Observation obs{4000 * step, 0};
    const auto c = t->Update(&obs, {4000 * step - 50000, 100000, Angle()});
    const auto& info = t->last_step();
    if (!info.grid_state.in_grid) continue;
    LONGS_EQUAL(table::Action(Shared().view, info.grid_state.speed_index, info.grid_state.ix,
                              info.grid_state.iy, info.grid_state.heading),
                c.action_steps);
    CHECK(c.source == tracker::CommandSource::kLookup);
  }
}

TEST(TrackerBehaviour, OutsideGridTurnsTowardTarget) {
  InitLookup();
  // Target at the origin, UAV 5 km east heading north: the target is to the left (CCW).
  const mdptrack::estimate::Observation obs{0, 0};
  const tracker::OwnState own{5000000, 0, Angle::QuarterTurn()};
  auto c = t->Update(&obs, own);
  CHECK(c.status & tracker::kStatusOutsideGrid);
  CHECK(c.source == tracker::CommandSource::kTurnToTarget);
  LONGS_EQUAL(2, c.action_steps);
  // Heading south instead: the target is to the right.
  c = t->Update(&obs, {5000000, 0, -Angle::QuarterTurn()});
  LONGS_EQUAL(-2, c.action_steps);
  // Heading straight at it (west): no turn.
  c = t->Update(&obs, {5000000, 0, Angle::HalfTurn()});
  LONGS_EQUAL(0, c.action_steps);
}

TEST(TrackerBehaviour, SpeedBeyondTableIsClampedAndFlagged) {
  InitLookup();
  // 20 m/s target, beyond the 12 m/s table end.
  tracker::Command c{};
  for (int step = 0; step < 6; ++step) {
    const mdptrack::estimate::Observation obs{20000 * step, 0};
    c = t->Update(&obs, {20000 * step - 30000, 30000, Angle()});
  }
  CHECK(c.status & tracker::kStatusSpeedClamped);
  LONGS_EQUAL(Shared().params.target_speed_count - 1, t->last_step().grid_state.speed_index);
}

TEST(TrackerBehaviour, OutOfRangeObservationIsIgnoredAndEstimateKept) {
  InitLookup();
  const mdptrack::estimate::Observation good{1000, 2000};
  (void)t->Update(&good, {0, 0, Angle()});
  const auto before = t->estimate();
  const mdptrack::estimate::Observation bad{std::numeric_limits<int32_t>::max(), 0};
  const auto c = t->Update(&bad, {0, 0, Angle()});
  CHECK(c.status & tracker::kStatusObservationInvalid);
  LONGS_EQUAL(before.x_mm, t->estimate().x_mm);
  LONGS_EQUAL(before.y_mm, t->estimate().y_mm);
}

TEST(TrackerBehaviour, CommandUnitsMatchTheAction) {
  InitLookup();
  const mdptrack::estimate::Observation obs{0, 0};
  const auto c = t->Update(&obs, {5000000, 0, Angle::QuarterTurn()});
  LONGS_EQUAL(2, c.action_steps);
  const double heading_change = 2.0 * 2.0 * kPi / 64.0;
  const double omega = heading_change / 1.0;
  const double bank = std::atan(12.0 * omega / 9.80665);
  // Q16 rounding of each quantity (1.5e-5) plus the Q16 product in the bank angle's
  // argument: 1e-4 rad covers both.
  DOUBLES_EQUAL(heading_change, c.heading_change_rad.raw() / 65536.0, 1e-4);
  DOUBLES_EQUAL(omega, c.turn_rate_rad_s.raw() / 65536.0, 1e-4);
  DOUBLES_EQUAL(bank, c.bank_angle_rad.raw() / 65536.0, 1e-4);
}

TEST(TrackerBehaviour, OnlineModeRefinesInsideTheGrid) {
  auto config = tracker::DefaultConfig(Shared().params);
  CHECK(t->Init(Shared().view, config) == tracker::InitStatus::kOk);
  tracker::Command c{};
  for (int step = 0; step < 10; ++step) {
    const mdptrack::estimate::Observation obs{4000 * step, 0};
    c = t->Update(&obs, {4000 * step - 50000, 60000, Angle()});
  }
  CHECK(c.source == tracker::CommandSource::kRefine);
  CHECK(c.action_steps >= -2 && c.action_steps <= 2);
}
