// Host tests of lib/tracker at the edges of its contract: the bounds of the timing config, a
// table view without headings, calls between decisions without or with a refused fix, a
// refused fix while lost, a target inside a very coarse grid but beyond the Q16 frame range,
// the decision report of a step without a decision, and the C ABI's rarer refusals.
#include <cstdint>
#include <limits>
#include <vector>

#include "mdptrack/mdptrack.h"
#include "mdptrack/table/policy_table.hpp"
#include "mdptrack/tracker/command.hpp"
#include "mdptrack/tracker/decision.hpp"
#include "mdptrack/tracker/tracker.hpp"
#include "pack/synthetic_policy.hpp"
#include "support/small_models.hpp"
#include "tracker_test_table.hpp"

// CppUTest last: its leak-detector macros redefine new.
#include <CppUTest/TestHarness.h>

namespace {

using mdptrack::fixed::Angle;
namespace tracker = mdptrack::tracker;
namespace table = mdptrack::table;
using mdptrack::test::Shared;

tracker::TrackerConfig LookupConfig() {
  auto config = tracker::DefaultConfig(Shared().params);
  config.mode = tracker::ControllerMode::kLookup;
  return config;
}

// A grid of 81 x 61 cells of 1 km (a synthetic policy): it reaches 40 km from the target
// along x, beyond the Q16 frame's 32.768 km, and its cells are beyond the rollouts' 100 m.
const std::vector<uint8_t>& CoarseGridBlob() {
  static const std::vector<uint8_t> blob = [] {
    auto params = mdptrack::test::Table1With(81, 61, {0, 4000});
    params.cell_mm = 1000000;
    CHECK(mdptrack::model::Validate(params) == mdptrack::model::ModelStatus::kOk);
    return mdptrack::pack::SyntheticTableBlob(params, 1);
  }();
  return blob;
}

uint64_t StepUs() { return static_cast<uint64_t>(Shared().params.step_ms) * 1000U; }

tracker::Command Call(tracker::Tracker* t, uint64_t time_us,
                      const mdptrack::estimate::Observation* obs) {
  tracker::UpdateInput input;
  input.time_us = time_us;
  input.observation = obs;
  input.own = {-50000, 100000, Angle()};
  return t->Update(input);
}

}  // namespace

TEST_GROUP(TrackerEdges) {
  tracker::Tracker* t = nullptr;
  void setup() override { t = new tracker::Tracker(); }
  void teardown() override { delete t; }
};

// A view with speeds but no headings is as empty as one without speeds.
TEST(TrackerEdges, ViewWithoutHeadingsIsEmpty) {
  table::TableView view = Shared().view;
  view.heading_count = 0;
  CHECK(t->Init(view, LookupConfig()) == tracker::InitStatus::kEmptyTable);
  view = Shared().view;
  view.speed_count = 0;
  CHECK(t->Init(view, LookupConfig()) == tracker::InitStatus::kEmptyTable);
  CHECK(t->Init(Shared().view, LookupConfig()) == tracker::InitStatus::kOk);
}

// lost_after_ms in [1, 3600000] and decision_tolerance_ms in [0, step_ms / 4]: each end is
// accepted, one beyond it refused.
TEST(TrackerEdges, TimingConfigBounds) {
  const int32_t quarter_step_ms = Shared().params.step_ms / 4;
  const struct {
    int32_t lost_after_ms;
    int32_t tolerance_ms;
    tracker::InitStatus status;
  } cases[] = {
      {1, 0, tracker::InitStatus::kOk},
      {3600000, quarter_step_ms, tracker::InitStatus::kOk},
      {0, 0, tracker::InitStatus::kBadTimingConfig},
      {3600001, 0, tracker::InitStatus::kBadTimingConfig},
      {10000, -1, tracker::InitStatus::kBadTimingConfig},
      {10000, quarter_step_ms + 1, tracker::InitStatus::kBadTimingConfig},
  };
  for (const auto& c : cases) {
    auto config = LookupConfig();
    config.lost_after_ms = c.lost_after_ms;
    config.decision_tolerance_ms = c.tolerance_ms;
    CHECK(t->Init(Shared().view, config) == c.status);
    CHECK(t->initialised() == (c.status == tracker::InitStatus::kOk));
  }
}

// Between decision instants a call without a fix, and one with a refused fix, return the
// command in force with this call's flags, and neither counts as a fix: the target is lost
// after lost_after_ms all the same.
TEST(TrackerEdges, CallsBetweenDecisionsWithoutAnAcceptedFix) {
  auto config = LookupConfig();
  config.lost_after_ms = Shared().params.step_ms * 5 / 2;
  CHECK(t->Init(Shared().view, config) == tracker::InitStatus::kOk);
  const mdptrack::estimate::Observation fix{0, 0, 0};
  const tracker::Command decided = Call(t, 0, &fix);
  CHECK(t->last_step().decided);
  const tracker::Command none = Call(t, StepUs() / 2, nullptr);
  CHECK_FALSE(t->last_step().decided);
  CHECK(none.status & tracker::kStatusBetweenDecisions);
  CHECK(none.status & tracker::kStatusNoObservation);
  LONGS_EQUAL(decided.status & tracker::kStatusCourseHeld,
              none.status & tracker::kStatusCourseHeld);
  LONGS_EQUAL(decided.action_steps, none.action_steps);
  const mdptrack::estimate::Observation beyond{mdptrack::estimate::kMaxObservationMm + 1, 0, 0};
  const tracker::Command refused = Call(t, StepUs() * 3 / 4, &beyond);
  CHECK(refused.status & tracker::kStatusBetweenDecisions);
  CHECK(refused.status & tracker::kStatusObservationInvalid);
  CHECK(t->last_step().estimate_status == mdptrack::estimate::EstimateStatus::kRejectedOutOfRange);
  LONGS_EQUAL(decided.action_steps, refused.action_steps);
  // Three steps after the only fix: lost (counted as a fix, the refused one would be 2.25
  // steps old, less than lost_after_ms).
  CHECK(Call(t, StepUs() * 3, nullptr).status & tracker::kStatusTargetLost);
}

// While lost, a refused fix does not re-acquire: still loitering, the fix flagged.
TEST(TrackerEdges, RefusedFixDoesNotReacquire) {
  auto config = LookupConfig();
  config.lost_after_ms = Shared().params.step_ms;
  CHECK(t->Init(Shared().view, config) == tracker::InitStatus::kOk);
  const mdptrack::estimate::Observation fix{0, 0, 0};
  static_cast<void>(Call(t, 0, &fix));
  CHECK(Call(t, StepUs() * 2, nullptr).status & tracker::kStatusTargetLost);
  const mdptrack::estimate::Observation beyond{0, -mdptrack::estimate::kMaxObservationMm - 1, 0};
  const tracker::Command refused = Call(t, StepUs() * 3, &beyond);
  CHECK(refused.status & tracker::kStatusTargetLost);
  CHECK(refused.status & tracker::kStatusObservationInvalid);
  CHECK(refused.source == tracker::CommandSource::kLoiter);
  // A valid fix re-acquires.
  const mdptrack::estimate::Observation back{1000, 0, 0};
  CHECK_FALSE(Call(t, StepUs() * 4, &back).status & tracker::kStatusTargetLost);
}

// A UAV 35 km from the target is inside the coarse grid but its frame position saturates, so
// the Tracker turns toward the target (kStatusOutsideGrid) instead of looking up a clamped
// state.
TEST(TrackerEdges, InGridBeyondTheQ16FrameTurnsTowardTarget) {
  table::TableView view;
  LONGS_EQUAL(0, static_cast<int>(table::Load(CoarseGridBlob(), &view)));
  auto config = tracker::DefaultConfig(view.params);
  config.mode = tracker::ControllerMode::kLookup;
  CHECK(t->Init(view, config) == tracker::InitStatus::kOk);
  const mdptrack::estimate::Observation fix{0, 0, 0};
  tracker::UpdateInput input;
  input.observation = &fix;
  input.own = {35000000, 0, Angle::QuarterTurn()};
  const tracker::Command c = t->Update(input);
  CHECK(t->last_step().grid_state.in_grid);
  CHECK(t->last_step().frame_state.q16_saturated);
  CHECK(c.status & tracker::kStatusOutsideGrid);
  CHECK(c.source == tracker::CommandSource::kTurnToTarget);
  // Heading north with the target to the west: a left (positive) turn.
  CHECK(c.action_steps > 0);
}

// A step without a decision reports no engine: no fallback, no report of either engine.
TEST(TrackerEdges, NoDecisionHasNoReport) {
  const tracker::Decision none;
  CHECK(none.engine() == tracker::DecisionEngine::kNone);
  CHECK_FALSE(none.refined());
  CHECK_FALSE(none.fell_back());
  CHECK(none.rollout() == nullptr);
  CHECK(none.corridor() == nullptr);
  // The lookup engine does not fall back either: it has nothing to fall back from.
  CHECK(t->Init(Shared().view, LookupConfig()) == tracker::InitStatus::kOk);
  const mdptrack::estimate::Observation fix{0, 0, 0};
  static_cast<void>(Call(t, 0, &fix));
  const tracker::Decision& lookup = t->last_step().decision;
  CHECK(lookup.engine() == tracker::DecisionEngine::kLookup);
  CHECK_FALSE(lookup.fell_back());
  CHECK(lookup.rollout() == nullptr);
  CHECK(lookup.corridor() == nullptr);
}

// Decide() outside the grid is outside its contract (the Tracker turns toward the target
// first); the rollouts then refuse, and the decision is the lookup action, reported as a
// fallback. In the grid the rollouts decide: refined, no fallback.
TEST(TrackerEdges, RolloutsRefusingOutsideTheGridFallBack) {
  static tracker::ActionDecider decider;  // the rollouts' tables: off the stack
  const mdptrack::refine::RolloutConfig rollout_config =
      mdptrack::refine::DefaultRolloutConfig(Shared().view.params);
  CHECK(decider.Init(Shared().view, tracker::DecisionEngine::kRollout,
                     mdptrack::refine::CorridorConfig{}, rollout_config,
                     nullptr) == tracker::DecisionStatus::kOk);
  const mdptrack::frame::TargetFrameState state{};
  mdptrack::frame::GridState grid{};
  grid.in_grid = false;
  tracker::Decision decision;
  decider.Decide(state, grid, 0, mdptrack::estimate::MotionCovariance{}, &decision);
  CHECK(decision.engine() == tracker::DecisionEngine::kRollout);
  CHECK_FALSE(decision.refined());
  CHECK(decision.fell_back());
  CHECK(decision.rollout() != nullptr);
  CHECK(decision.rollout()->status == mdptrack::refine::RolloutStatus::kOutsideGrid);
  LONGS_EQUAL(decision.lookup_action(), decision.action());
  grid.in_grid = true;
  decider.Decide(state, grid, 0, mdptrack::estimate::MotionCovariance{}, &decision);
  CHECK(decision.refined());
  CHECK_FALSE(decision.fell_back());
  CHECK(decision.rollout()->status == mdptrack::refine::RolloutStatus::kOk);
}

// A model without a positive step gets the commands of a 1 s step (ActionKinematics and the
// loiter's lead), so the commands are defined for any params.
TEST(TrackerEdges, NonPositiveStepCommandsAreThoseOfOneSecond) {
  auto no_step = Shared().params;
  auto one_s = Shared().params;
  one_s.step_ms = 1000;
  const int32_t headings = Shared().params.heading_count;
  const mdptrack::frame::UavPose pose{30000, -40000, Angle::FromHeadingIndex(3, headings)};
  for (const int32_t step_ms : {0, -1000}) {
    no_step.step_ms = step_ms;
    tracker::CommandBuilder built_no_step, built_one_s;
    built_no_step.Init(no_step, headings);
    built_one_s.Init(one_s, headings);
    for (int32_t a = -2; a <= 2; ++a) {
      const tracker::Command x = tracker::ActionKinematics(a, no_step, headings);
      const tracker::Command y = tracker::ActionKinematics(a, one_s, headings);
      LONGS_EQUAL(y.turn_rate_rad_s.raw(), x.turn_rate_rad_s.raw());
      LONGS_EQUAL(y.bank_angle_rad.raw(), x.bank_angle_rad.raw());
    }
    const tracker::Command loiter_no_step = built_no_step.Loiter(0, 0, pose, 0);
    const tracker::Command loiter_one_s = built_one_s.Loiter(0, 0, pose, 0);
    LONGS_EQUAL(loiter_one_s.action_steps, loiter_no_step.action_steps);
    LONGS_EQUAL(loiter_one_s.heading_setpoint.raw_bam32(),
                loiter_no_step.heading_setpoint.raw_bam32());
  }
  // One action step in one second: 2 pi / headings rad/s. Tolerance 2e-5 rad/s: the Q16
  // rounding of the heading change and then of the rate (half an LSB, 7.6e-6, each).
  DOUBLES_EQUAL(2.0 * 3.14159265358979323846 / headings,
                tracker::ActionKinematics(1, no_step, headings).turn_rate_rad_s.raw() / 65536.0,
                2e-5);
}

TEST_GROUP(CApiEdges) {
  static mdptrack_tracker& Storage() {
    static mdptrack_tracker object;
    return object;
  }
  mdptrack_tracker& storage = Storage();
};

// A NULL blob is refused as NULL even with a tracker.
TEST(CApiEdges, NullBlobIsNull) {
  LONGS_EQUAL(MDPTRACK_ERR_NULL, mdptrack_tracker_init(&storage, nullptr, Shared().blob.size(),
                                                       MDPTRACK_CONTROLLER_LOOKUP));
}

// A table that loads but that the online controller's rollouts refuse (1 km cells) is found by
// the Tracker's own Init, after the old tracker is gone: the storage holds a tracker that is
// not initialised, and the scrub says so.
TEST(CApiEdges, EngineRefusalLeavesAnUninitialisedTracker) {
  const auto& good = Shared().blob;
  LONGS_EQUAL(MDPTRACK_OK, mdptrack_tracker_init(&storage, good.data(), good.size(),
                                                 MDPTRACK_CONTROLLER_LOOKUP));
  const auto& coarse = CoarseGridBlob();
  LONGS_EQUAL(
      MDPTRACK_ERR_TRACKER_CONFIG,
      mdptrack_tracker_init(&storage, coarse.data(), coarse.size(), MDPTRACK_CONTROLLER_ONLINE));
  mdptrack_scrub result = MDPTRACK_SCRUB_IN_PROGRESS;
  LONGS_EQUAL(MDPTRACK_ERR_NOT_INITIALISED, mdptrack_table_verify_step(&storage, 256, &result));
  LONGS_EQUAL(MDPTRACK_SCRUB_NOT_INITIALISED, result);
  // The lookup controller has no rollouts to refuse the coarse grid.
  LONGS_EQUAL(MDPTRACK_OK, mdptrack_tracker_init(&storage, coarse.data(), coarse.size(),
                                                 MDPTRACK_CONTROLLER_LOOKUP));
  LONGS_EQUAL(MDPTRACK_OK, mdptrack_table_verify_step(&storage, 256, &result));
}

// The float update: no observation is a dropout (not an invalid one), and a bad y alone makes
// the observation invalid.
TEST(CApiEdges, FloatObservationAbsentOrBadInY) {
  const auto& blob = Shared().blob;
  LONGS_EQUAL(MDPTRACK_OK, mdptrack_tracker_init(&storage, blob.data(), blob.size(),
                                                 MDPTRACK_CONTROLLER_LOOKUP));
  const mdptrack_own_state_f own{-50.0f, 0.0f, 0.5f};
  mdptrack_command cmd{};
  LONGS_EQUAL(MDPTRACK_OK, mdptrack_tracker_update_f(&storage, 0, nullptr, &own, nullptr, &cmd));
  CHECK(cmd.status_flags & MDPTRACK_FLAG_NO_OBSERVATION);
  LONGS_EQUAL(0, cmd.status_flags & MDPTRACK_FLAG_OBSERVATION_INVALID);
  const mdptrack_observation_f bad_y{10.0f, std::numeric_limits<float>::quiet_NaN(), 0.0f};
  LONGS_EQUAL(MDPTRACK_OK,
              mdptrack_tracker_update_f(&storage, 1000000, &bad_y, &own, nullptr, &cmd));
  CHECK(cmd.status_flags & MDPTRACK_FLAG_OBSERVATION_INVALID);
  CHECK(cmd.status_flags & MDPTRACK_FLAG_NO_OBSERVATION);
}
