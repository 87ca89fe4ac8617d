// Portable tests of lib/tracker (host under CppUTest, firmware under tests/firmware/unit): the
// defined safe behaviours (the C ABI: tracker_capi_test.cpp), on the table Shared() provides
// (tracker_test_table.hpp: a solved reduced model on the host, the committed Table I on
// firmware). Host-only (the double pipeline with Eigen and the solver's policies):
// tracker_host_test.cpp.
#include <algorithm>
#include <array>
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>

#include "mdptrack/fixed/trig.hpp"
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

// The corridor mode's arena (30 KB): static, as Tracker::Init asks, shared by the tests in turn.
tracker::CorridorArena g_corridor;

// One call per decision step, as a caller at the model's rate makes them: call k at time
// k * step, in still air.
tracker::Command UpdateAtNextStep(tracker::Tracker* t, uint64_t* calls,
                                  const mdptrack::estimate::Observation* obs,
                                  const tracker::OwnState& own) {
  tracker::UpdateInput input;
  input.time_us = (*calls)++ * static_cast<uint64_t>(Shared().params.step_ms) * 1000U;
  input.observation = obs;
  input.own = own;
  return t->Update(input);
}

}  // namespace

TEST_GROUP(TrackerBehaviour) {
  tracker::Tracker* t = nullptr;
  uint64_t calls = 0;
  void setup() override { t = new tracker::Tracker(); }
  tracker::Command Feed(const mdptrack::estimate::Observation* obs, const tracker::OwnState& own) {
    return UpdateAtNextStep(t, &calls, obs, own);
  }
  void teardown() override { delete t; }
  void InitLookup() {
    auto config = tracker::DefaultConfig(Shared().params);
    config.mode = tracker::ControllerMode::kLookup;
    CHECK(t->Init(Shared().view, config) == tracker::InitStatus::kOk);
  }
};

TEST(TrackerBehaviour, UninitialisedHoldsHeading) {
  const auto c = Feed(nullptr, {0, 0, Angle()});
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
  const auto c = Feed(nullptr, {0, 0, Angle()});
  LONGS_EQUAL(0, c.action_steps);
  CHECK(c.status & tracker::kStatusNoTarget);
  CHECK(c.status & tracker::kStatusNoObservation);
}

TEST(TrackerBehaviour, LookupCommandIsTheTableActionAtTheGridState) {
  InitLookup();
  // A target driving along +x at 4 m/s, the UAV 100 m to its left, both observed each step.
  int checked = 0;
  for (int step = 0; step < 20; ++step) {
    const mdptrack::estimate::Observation obs{4000 * step, 0};
    const auto c = Feed(&obs, {4000 * step - 50000, 100000, Angle()});
    const auto& info = t->last_step();
    if (!info.grid_state.in_grid) continue;
    LONGS_EQUAL(table::Action(Shared().view, info.grid_state.speed_index, info.grid_state.ix,
                              info.grid_state.iy, info.grid_state.heading),
                c.action_steps);
    CHECK(c.source == tracker::CommandSource::kLookup);
    ++checked;
  }
  // The UAV stays 112 m from the target, well inside the grid: every step (the first one
  // too, from the first fix at zero speed) is a lookup and was checked.
  LONGS_EQUAL(20, checked);
}

TEST(TrackerBehaviour, OutsideGridTurnsTowardTarget) {
  InitLookup();
  // Target at the origin, UAV 5 km east heading north: the target is to the left (CCW).
  const mdptrack::estimate::Observation obs{0, 0};
  const tracker::OwnState own{5000000, 0, Angle::QuarterTurn()};
  auto c = Feed(&obs, own);
  CHECK(c.status & tracker::kStatusOutsideGrid);
  CHECK(c.source == tracker::CommandSource::kTurnToTarget);
  LONGS_EQUAL(2, c.action_steps);
  // Heading south instead: the target is to the right.
  c = Feed(&obs, {5000000, 0, -Angle::QuarterTurn()});
  LONGS_EQUAL(-2, c.action_steps);
  // Heading straight at it (west): no turn.
  c = Feed(&obs, {5000000, 0, Angle::HalfTurn()});
  LONGS_EQUAL(0, c.action_steps);
}

// 5 m/s beyond the table's top speed (any table: the host's reduced one ends at 12 m/s, the
// committed Table I at 12 m/s, the default set at 20 m/s): the nearest (top) table speed is flagged
// as clamped, and the Tracker chases instead of reading the table.
TEST(TrackerBehaviour, SpeedAboveTheTableIsClampedFlaggedAndChased) {
  InitLookup();
  const int32_t top_mm_s =
      Shared().params.target_speed_mm_s[Shared().params.target_speed_count - 1];
  const int32_t speed_mm_s = top_mm_s + 5000;
  tracker::Command c{};
  for (int step = 0; step < 6; ++step) {
    const mdptrack::estimate::Observation obs{speed_mm_s * step, 0};
    c = Feed(&obs, {speed_mm_s * step - 30000, 30000, Angle()});
  }
  CHECK(c.status & tracker::kStatusSpeedClamped);
  CHECK(c.status & tracker::kStatusAboveTableSpeed);
  CHECK(c.source == tracker::CommandSource::kChase);
  LONGS_EQUAL(Shared().params.target_speed_count - 1, t->last_step().grid_state.speed_index);
}

// 1 m/s below the top table speed the table serves it: no chase, no flag.
TEST(TrackerBehaviour, SpeedBelowTheTopIsLookedUp) {
  InitLookup();
  const int32_t top_mm_s =
      Shared().params.target_speed_mm_s[Shared().params.target_speed_count - 1];
  const int32_t speed_mm_s = top_mm_s - 1000;
  tracker::Command c{};
  for (int step = 0; step < 6; ++step) {
    const mdptrack::estimate::Observation obs{speed_mm_s * step, 0};
    c = Feed(&obs, {speed_mm_s * step - 30000, 30000, Angle()});
  }
  CHECK_EQUAL(0U, c.status & (tracker::kStatusSpeedClamped | tracker::kStatusAboveTableSpeed));
  CHECK(c.source == tracker::CommandSource::kLookup);
}

TEST(TrackerBehaviour, OutOfRangeObservationIsIgnoredAndEstimateKept) {
  InitLookup();
  const mdptrack::estimate::Observation good{1000, 2000};
  (void)Feed(&good, {0, 0, Angle()});
  const auto before = t->estimate();
  const mdptrack::estimate::Observation bad{std::numeric_limits<int32_t>::max(), 0};
  const auto c = Feed(&bad, {0, 0, Angle()});
  CHECK(c.status & tracker::kStatusObservationInvalid);
  LONGS_EQUAL(before.x_mm, t->estimate().x_mm);
  LONGS_EQUAL(before.y_mm, t->estimate().y_mm);
}

TEST(TrackerBehaviour, CommandUnitsMatchTheAction) {
  InitLookup();
  const mdptrack::estimate::Observation obs{0, 0};
  const auto c = Feed(&obs, {5000000, 0, Angle::QuarterTurn()});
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
    c = Feed(&obs, {4000 * step - 50000, 60000, Angle()});
  }
  CHECK(c.source == tracker::CommandSource::kRefine);
  CHECK(c.action_steps >= -2 && c.action_steps <= 2);
}

// Online mode's refinement (rollouts every step, given the acceleration dv / 8 while the speed
// estimate changes by more than steady_speed_change_q16 = 1.5 m/s over steady_window_steps =
// 8 steps, else 0), the forced modes, and the window's configuration.
namespace {

// Target positions along world +x, mm: constant 4 m/s, or 0.5 m/s^2 from rest (x = a t^2 / 2),
// or that ramp up to step 20 (10 m/s) and 10 m/s after it.
int32_t ConstantSpeedXmm(int32_t step) { return 4000 * step; }
int32_t AcceleratingXmm(int32_t step) { return 250 * step * step; }
int32_t RampThenCruiseXmm(int32_t step) {
  return step <= 20 ? AcceleratingXmm(step) : AcceleratingXmm(20) + 10000 * (step - 20);
}

}  // namespace

TEST_GROUP(TrackerRefineChoice) {
  tracker::Tracker* t = nullptr;
  uint64_t calls = 0;
  void setup() override { t = new tracker::Tracker(); }
  tracker::Command Feed(const mdptrack::estimate::Observation* obs, const tracker::OwnState& own) {
    return UpdateAtNextStep(t, &calls, obs, own);
  }
  void teardown() override { delete t; }
  // noise: how the estimator sets its observation noise. The lag tests fix it at the paper's
  // 2.236 m: on their noise-free fixes the learned noise would fall to its 0.1 m floor, where
  // the filter hardly lags.
  void Init(tracker::ControllerMode mode,
            mdptrack::estimate::ObsNoiseMode noise = mdptrack::estimate::ObsNoiseMode::kLearned) {
    auto config = tracker::DefaultConfig(Shared().params);
    config.mode = mode;
    config.estimator_config.obs_noise_mode = noise;
    CHECK(t->Init(Shared().view, config, &g_corridor) == tracker::InitStatus::kOk);
  }
  // One step: the target at (x_mm, 0), the UAV 50 m behind it and 60 m to its left, flying +x
  // (inside the coarse grid at every speed here). Sets `reached` when the step reached the
  // refinement, and then checks the command came from the engine StepInfo::decision names; sets
  // `chased` instead when the speed was above the table's top (no refinement runs). (void: the
  // firmware shim's checks `return` on failure.)
  bool reached = false;
  bool chased = false;
  void Step(int32_t x_mm) {
    reached = false;
    const mdptrack::estimate::Observation obs{x_mm, 0};
    const tracker::Command c = Feed(&obs, {x_mm - 50000, 60000, Angle()});
    const tracker::StepInfo& info = t->last_step();
    chased = c.source == tracker::CommandSource::kChase;
    if (!info.grid_state.in_grid || c.source == tracker::CommandSource::kHoldHeading || chased) {
      return;
    }
    reached = true;
    const mdptrack::refine::RolloutResult* rollout = info.decision.rollout();
    const mdptrack::refine::CorridorResult* corridor = info.decision.corridor();
    CHECK(rollout != nullptr || corridor != nullptr);  // A refinement engine ran.
    if (rollout != nullptr ? rollout->status == mdptrack::refine::RolloutStatus::kOk
                           : corridor->status == mdptrack::refine::CorridorStatus::kOk) {
      CHECK(c.source == tracker::CommandSource::kRefine);
      LONGS_EQUAL(rollout != nullptr ? rollout->action : corridor->action, c.action_steps);
    } else {
      CHECK(c.source == tracker::CommandSource::kLookup);  // Fallback (e.g. speed gated).
      CHECK(c.status & tracker::kStatusRefineFallback);
    }
  }
};

TEST(TrackerRefineChoice, OnlineRunsRolloutsAtConstantSpeed) {
  Init(tracker::ControllerMode::kOnline);
  int refined = 0;
  for (int32_t step = 0; step < 40; ++step) {
    Step(ConstantSpeedXmm(step));
    if (!reached) continue;
    ++refined;
    CHECK(t->last_step().decision.engine() ==
          tracker::DecisionEngine::kRollout);  // Online mode: the rollouts, every step.
    // Less history than the window (the first 8 estimates): steady by definition.
    if (refined <= 8) LONGS_EQUAL(0, t->last_step().motion.accel_q16);
    // After the filter's warm-up the estimate stays at 4 m/s: no acceleration.
    if (step >= 25) LONGS_EQUAL(0, t->last_step().motion.accel_q16);
  }
  CHECK(refined >= 35);
}

// StepInfo::decision describes this step only: a step that turns toward the target
// (outside the grid) after rollout steps must not report the rollouts as run.
TEST(TrackerRefineChoice, RolloutRanIsClearedOnStepsWithoutRefinement) {
  Init(tracker::ControllerMode::kOnline);
  for (int32_t step = 0; step < 12; ++step) Step(ConstantSpeedXmm(step));
  CHECK(t->last_step().decision.engine() == tracker::DecisionEngine::kRollout);
  const mdptrack::estimate::Observation obs{ConstantSpeedXmm(12), 0};
  // 5 km from the target: far outside the coarse grid.
  const tracker::Command c = Feed(&obs, {ConstantSpeedXmm(12) - 5000000, 0, Angle()});
  CHECK(c.source == tracker::CommandSource::kTurnToTarget);
  CHECK_FALSE(t->last_step().decision.engine() == tracker::DecisionEngine::kRollout);
}

TEST(TrackerRefineChoice, OnlineGivesTheRolloutsTheAccelerationWhileTheSpeedChanges) {
  Init(tracker::ControllerMode::kOnline);
  int ramping = 0;
  int steady_after = 0;
  int32_t min_q16 = INT32_MAX;
  int32_t max_q16 = INT32_MIN;
  // 0.5 m/s^2 for 20 steps (4 m/s per 8 steps, above the 1.5 m/s threshold), then 10 m/s.
  for (int32_t step = 0; step < 50; ++step) {
    Step(RampThenCruiseXmm(step));
    if (!reached) continue;
    CHECK(t->last_step().decision.engine() == tracker::DecisionEngine::kRollout);
    const int32_t accel_q16 = t->last_step().motion.accel_q16;
    // Mid-ramp (window full from step 9, the filter on the ramp by then) the acceleration is
    // the ramp's 0.5 m/s^2; the Kalman estimate's lag and noise-free rounding keep it within
    // 0.35..0.65 m/s^2 (measured 0.455..0.518).
    if (step >= 12 && step <= 20) {
      CHECK(accel_q16 >= 22938 && accel_q16 <= 42598);
      min_q16 = std::min(min_q16, accel_q16);
      max_q16 = std::max(max_q16, accel_q16);
      ++ramping;
    }
    // Once the estimate has settled on 10 m/s (step 26) and the window has passed it: 0.
    if (step >= 36) {
      LONGS_EQUAL(0, accel_q16);
      ++steady_after;
    }
  }
  std::printf("\nramp: rollout acceleration %.3f..%.3f m/s^2 on steps 12..20\n", min_q16 / 65536.0,
              max_q16 / 65536.0);
  LONGS_EQUAL(9, ramping);
  LONGS_EQUAL(14, steady_after);
}

TEST(TrackerRefineChoice, ForcedModesAlwaysUseTheirEngine) {
  for (const auto mode : {tracker::ControllerMode::kCorridor, tracker::ControllerMode::kRollout}) {
    Init(mode);
    int steps = 0;
    for (int32_t step = 0; step < 40; ++step) {
      // The rollout mode gets the ramp (then cruise): constant-speed rollouts, acceleration 0;
      // the corridor mode constant speed.
      Step(mode == tracker::ControllerMode::kRollout ? RampThenCruiseXmm(step)
                                                     : ConstantSpeedXmm(step));
      if (!reached) continue;
      CHECK((t->last_step().decision.engine() == tracker::DecisionEngine::kRollout) ==
            (mode == tracker::ControllerMode::kRollout));
      LONGS_EQUAL(0, t->last_step().motion.accel_q16);
      ++steps;
    }
    CHECK(steps >= 35);
  }
}

TEST(TrackerRefineChoice, BadSteadyWindowOrThresholdIsRefused) {
  const auto base = tracker::DefaultConfig(Shared().params);
  LONGS_EQUAL(3 << 15,
              base.motion_trend.steady_speed_change_q16);  // 1.5 m/s, the documented default.
  LONGS_EQUAL(8, base.motion_trend.steady_window_steps);
  for (const int32_t window :
       std::array<int32_t, 3>{0, -1, mdptrack::estimate::kMaxSteadyWindow + 1}) {
    auto config = base;
    config.motion_trend.steady_window_steps = window;
    CHECK(t->Init(Shared().view, config) == tracker::InitStatus::kBadMotionConfig);
    CHECK_FALSE(t->initialised());
  }
  auto config = base;
  config.motion_trend.steady_speed_change_q16 = -1;
  CHECK(t->Init(Shared().view, config) == tracker::InitStatus::kBadMotionConfig);
  // A bad rollout config is refused by the modes that run the rollouts.
  for (const auto mode : {tracker::ControllerMode::kOnline, tracker::ControllerMode::kRollout}) {
    config = base;
    config.mode = mode;
    config.rollout_config.samples = 0;
    CHECK(t->Init(Shared().view, config) == tracker::InitStatus::kBadRolloutConfig);
  }
  // The range ends are accepted.
  config = base;
  config.motion_trend.steady_window_steps = mdptrack::estimate::kMaxSteadyWindow;
  config.motion_trend.steady_speed_change_q16 = 0;
  CHECK(t->Init(Shared().view, config) == tracker::InitStatus::kOk);
  config.motion_trend.steady_window_steps = 1;
  CHECK(t->Init(Shared().view, config) == tracker::InitStatus::kOk);
}

TEST(TrackerRefineChoice, ResetTargetClearsTheSpeedHistory) {
  Init(tracker::ControllerMode::kOnline);
  std::array<int32_t, 21> before_q16{};  // speed estimates of steps 0..20, m/s Q16
  for (int32_t step = 0; step <= 20; ++step) {
    Step(AcceleratingXmm(step));
    before_q16[static_cast<size_t>(step)] = t->estimate().speed_m_s.raw();
  }
  CHECK(t->last_step().motion.accel_q16 > 0);  // Accelerating.
  t->ResetTarget();
  // A new, stationary target: with the history cleared its first estimates are steady (fewer
  // than 8 of them). Had the old history been kept, each would be compared with the estimate
  // 8 entries earlier, an old one; the test checks that comparison would pass the threshold.
  int refined = 0;
  for (int32_t step = 0; step < 8; ++step) {
    Step(AcceleratingXmm(20));
    if (!reached) continue;
    CHECK(t->last_step().decision.engine() == tracker::DecisionEngine::kRollout);
    LONGS_EQUAL(0, t->last_step().motion.accel_q16);
    const int32_t old_q16 = before_q16[static_cast<size_t>(13 + step)];
    CHECK(std::abs(int64_t{t->estimate().speed_m_s.raw()} - old_q16) > (3 << 15));
    ++refined;
  }
  CHECK(refined >= 6);
}

// Online mode's velocity lead (TrackerConfig::motion_trend.velocity_lead_steps): the frame takes v
// + L dv / W when the velocity vector changed by more than the band over the window.
TEST(TrackerRefineChoice, DefaultLeadIsTheKalmanLagOnARamp) {
  Init(tracker::ControllerMode::kOnline, mdptrack::estimate::ObsNoiseMode::kFixed);
  LONGS_EQUAL(3, t->config().motion_trend.velocity_lead_steps);  // The documented default.
  // 0.5 m/s^2 from rest, noise-free: true speed 0.5 * step m/s. Once the filter has settled
  // (step 20 on), its speed trails by lag * a; the default lead is that lag, rounded.
  constexpr double kAccelM_s2 = 0.5;
  double lag_sum_steps = 0.0;
  int lag_count = 0;
  for (int32_t step = 0; step < 30; ++step) {
    Step(AcceleratingXmm(step));
    if (step < 20) continue;
    // Past the top table speed (12 m/s on the host's reduced table) the Tracker chases; the
    // frame has still seen the led speed.
    CHECK(reached || chased);
    const double truth_m_s = kAccelM_s2 * step;
    const double estimate_m_s = t->estimate().speed_m_s.raw() / 65536.0;
    const double frame_m_s = t->last_step().frame_state.speed_m_s.raw() / 65536.0;
    const double lag_steps = (truth_m_s - estimate_m_s) / kAccelM_s2;
    // A constant lag: 2..3 steps on every settled step (measured 2.53).
    CHECK(lag_steps > 2.0 && lag_steps < 3.0);
    lag_sum_steps += lag_steps;
    ++lag_count;
    // The led speed is within 0.55 a of the truth, where the estimate trails by 2.53 a: the
    // lead's rounding (3 - 2.53 = 0.47 steps of a) plus up to 0.05 a while the window still
    // holds the filter's settling (measured 0.52 a at step 20, 0.47 a from step 22).
    CHECK(t->last_step().motion.velocity_led);
    CHECK(std::abs(frame_m_s - truth_m_s) <= 0.55 * kAccelM_s2);
  }
  const double mean_lag_steps = lag_sum_steps / lag_count;
  std::printf("\nramp: Kalman speed lag %.3f steps, velocity_lead_steps %d\n", mean_lag_steps,
              static_cast<int>(t->config().motion_trend.velocity_lead_steps));
  LONGS_EQUAL(t->config().motion_trend.velocity_lead_steps,
              static_cast<int32_t>(std::lround(mean_lag_steps)));
}

TEST(TrackerRefineChoice, NoLeadAtConstantVelocityInLookupModeOrWhenDisabled) {
  for (int variant = 0; variant < 3; ++variant) {
    auto config = tracker::DefaultConfig(Shared().params);
    config.mode =
        variant == 1 ? tracker::ControllerMode::kLookup : tracker::ControllerMode::kOnline;
    if (variant == 2) config.motion_trend.velocity_lead_steps = 0;
    CHECK(t->Init(Shared().view, config) == tracker::InitStatus::kOk);
    int led = 0;
    int decided = 0;
    for (int32_t step = 0; step < 30; ++step) {
      // Variant 0 at constant speed; the others on the ramp, which variant 0 would lead.
      const int32_t x_mm = variant == 0 ? ConstantSpeedXmm(step) : AcceleratingXmm(step);
      const mdptrack::estimate::Observation obs{x_mm, 0};
      const tracker::Command c = Feed(&obs, {x_mm - 50000, 60000, Angle()});
      if (c.source == tracker::CommandSource::kHoldHeading) continue;
      ++decided;
      const tracker::StepInfo& info = t->last_step();
      if (info.motion.velocity_led) ++led;
      // At constant speed, once the filter has settled (by step 12) and the window has passed
      // its warm-up: no lead.
      if (variant == 0 && step >= 20) CHECK_FALSE(info.motion.velocity_led);
      // Unled, the frame takes the estimate's speed and course as they are.
      if (!info.motion.velocity_led) {
        LONGS_EQUAL(t->estimate().speed_m_s.raw(), info.frame_state.speed_m_s.raw());
      }
    }
    // Every step decided (an estimate exists from the first fix), so the checks above ran.
    LONGS_EQUAL(30, decided);
    // Ramps in lookup mode or with L = 0: never led.
    if (variant != 0) LONGS_EQUAL(0, led);
  }
}

TEST(TrackerRefineChoice, LeadTurnsTheCourseAheadOnACircle) {
  Init(tracker::ControllerMode::kOnline, mdptrack::estimate::ObsNoiseMode::kFixed);
  // 8 m/s on a circle of radius 160 m (0.05 rad per step; 3.2 m/s of velocity change per
  // 8 steps, above the band). The filter's course trails the true one; the led one less so.
  constexpr double kRadiusM = 160.0;
  constexpr double kRateRad = 0.05;
  double est_error_sum = 0.0;
  double led_error_sum = 0.0;
  int counted = 0;
  for (int32_t step = 0; step < 60; ++step) {
    const double phi = kRateRad * step;
    const mdptrack::estimate::Observation obs{
        static_cast<int32_t>(std::lround(1000.0 * kRadiusM * std::sin(phi))),
        static_cast<int32_t>(std::lround(1000.0 * kRadiusM * (1.0 - std::cos(phi))))};
    // The UAV 40 m behind the target along its course, flying that course.
    const double course = phi;
    const tracker::OwnState own{
        obs.x_mm - static_cast<int32_t>(std::lround(40000.0 * std::cos(course))),
        obs.y_mm - static_cast<int32_t>(std::lround(40000.0 * std::sin(course))),
        Angle::FromRadQ16(Q16::FromRaw(static_cast<int32_t>(std::lround(course * 65536.0))))};
    static_cast<void>(Feed(&obs, own));
    if (step < 20) continue;
    const tracker::StepInfo& info = t->last_step();
    CHECK(info.motion.velocity_led);
    // frame_state.theta is the UAV heading minus the target course used; the UAV flies the
    // true course, so theta is the course error.
    const double led_error = std::abs(info.frame_state.theta.ToRadQ16().raw() / 65536.0);
    const double est_course = t->estimate().course.ToRadQ16().raw() / 65536.0;
    const double est_error = std::abs(std::remainder(course - est_course, 2.0 * kPi));
    est_error_sum += est_error;
    led_error_sum += led_error;
    ++counted;
  }
  std::printf("\ncircle: mean course error %.4f rad estimate, %.4f rad led\n",
              est_error_sum / counted, led_error_sum / counted);
  LONGS_EQUAL(40, counted);
  // The led course must remove at least half of the filter's course lag (measured: see print).
  CHECK(led_error_sum < 0.5 * est_error_sum);
}

TEST(TrackerRefineChoice, NoLeadWhileTheCourseIsHeld) {
  Init(tracker::ControllerMode::kOnline);
  // From 8 m/s to rest at 0.5 m/s^2 (16 steps, 64 m), then parked: the speed estimate falls
  // below the hold speed (1.5 m/s) while the velocity still changes by more than the band over
  // the window. Those steps must not lead; the moving steps before them do.
  const auto x_mm = [](int32_t step) {
    return step <= 16 ? 8000 * step - 250 * step * step : 64000;
  };
  std::array<int64_t, 40> vx_q16{};
  int held_and_changed = 0;
  int led_moving = 0;
  for (int32_t step = 0; step < 40; ++step) {
    Step(x_mm(step));
    const mdptrack::estimate::TargetEstimate& e = t->estimate();
    vx_q16[static_cast<size_t>(step)] = e.vx_m_s.raw();  // vy stays 0 on this noise-free line.
    if (!reached || step < 8) continue;
    const tracker::StepInfo& info = t->last_step();
    const int64_t dv = vx_q16[static_cast<size_t>(step)] - vx_q16[static_cast<size_t>(step - 8)];
    const bool changed = (dv < 0 ? -dv : dv) > (3 << 15);
    if (e.course_held && changed) {
      ++held_and_changed;
      CHECK_FALSE(info.motion.velocity_led);
      LONGS_EQUAL(e.speed_m_s.raw(), info.frame_state.speed_m_s.raw());
    }
    if (!e.course_held && changed && info.motion.velocity_led) ++led_moving;
  }
  CHECK(held_and_changed >= 3);  // The case is exercised...
  CHECK(led_moving >= 3);        // ... and leading is on while the course is trusted.
}

TEST(TrackerRefineChoice, CorridorModeNeedsTheCallersArenaAndNoOtherModeDoes) {
  auto config = tracker::DefaultConfig(Shared().params);
  config.mode = tracker::ControllerMode::kCorridor;
  CHECK(t->Init(Shared().view, config) == tracker::InitStatus::kNoCorridorArena);
  CHECK_FALSE(t->initialised());
  STRCMP_EQUAL("no_corridor_arena", tracker::InitStatusName(tracker::InitStatus::kNoCorridorArena));
  for (const auto mode : {tracker::ControllerMode::kOnline, tracker::ControllerMode::kLookup,
                          tracker::ControllerMode::kRollout}) {
    config.mode = mode;
    CHECK(t->Init(Shared().view, config) == tracker::InitStatus::kOk);
  }
  // The Tracker holds no arena of its own: a few KB, not the corridor's 30 KB.
  CHECK(sizeof(tracker::Tracker) < 4096);
  CHECK(sizeof(tracker::CorridorArena) > 16384);
}

// The decision stage on its own: kNone, or a value that is no engine, is refused, and a
// refused stage reports no engine (the Tracker never asks it for a decision then).
TEST(TrackerRefineChoice, DecisionStageRefusesNoEngineAndUnknownEngines) {
  const auto config = tracker::DefaultConfig(Shared().params);
  tracker::ActionDecider decider;
  for (const auto engine :
       {tracker::DecisionEngine::kNone, static_cast<tracker::DecisionEngine>(9)}) {
    CHECK(decider.Init(Shared().view, tracker::DecisionEngine::kLookup, config.corridor_config,
                       config.rollout_config, nullptr) == tracker::DecisionStatus::kOk);
    CHECK(decider.engine() == tracker::DecisionEngine::kLookup);
    CHECK(decider.Init(Shared().view, engine, config.corridor_config, config.rollout_config,
                       nullptr) == tracker::DecisionStatus::kBadEngine);
    CHECK(decider.engine() == tracker::DecisionEngine::kNone);
  }
}

TEST(TrackerRefineChoice, BadVelocityLeadIsRefused) {
  auto config = tracker::DefaultConfig(Shared().params);
  for (const int32_t lead : std::array<int32_t, 2>{-1, mdptrack::estimate::kMaxSteadyWindow + 1}) {
    config.motion_trend.velocity_lead_steps = lead;
    CHECK(t->Init(Shared().view, config) == tracker::InitStatus::kBadMotionConfig);
    CHECK_FALSE(t->initialised());
  }
  for (const int32_t lead : std::array<int32_t, 2>{0, mdptrack::estimate::kMaxSteadyWindow}) {
    config.motion_trend.velocity_lead_steps = lead;
    CHECK(t->Init(Shared().view, config) == tracker::InitStatus::kOk);
  }
}

// Each refusal names the stage and field that refused, and every status has a name of its own.
TEST(TrackerRefineChoice, InitNamesTheCauseOfEachRefusal) {
  const auto base = tracker::DefaultConfig(Shared().params);
  auto config = base;
  config.mode = static_cast<tracker::ControllerMode>(9);
  CHECK(t->Init(Shared().view, config) == tracker::InitStatus::kBadControllerMode);
  config = base;
  config.estimator = static_cast<mdptrack::estimate::EstimatorKind>(5);
  CHECK(t->Init(Shared().view, config) == tracker::InitStatus::kBadEstimatorKind);
  config = base;
  config.mode = tracker::ControllerMode::kCorridor;
  config.corridor_config.fine_cell_mm = 1;  // Below the 500 mm minimum.
  CHECK(t->Init(Shared().view, config, &g_corridor) == tracker::InitStatus::kBadCorridorConfig);
  CHECK_FALSE(t->initialised());
  // The finite difference is a valid choice in every mode.
  config = base;
  config.estimator = mdptrack::estimate::EstimatorKind::kFiniteDifference;
  CHECK(t->Init(Shared().view, config) == tracker::InitStatus::kOk);
  // Stable values (the C ABI's callers log them), distinct names.
  LONGS_EQUAL(4, static_cast<int>(tracker::InitStatus::kBadCorridorConfig));
  LONGS_EQUAL(9, static_cast<int>(tracker::InitStatus::kBadControllerMode));
  for (int a = 0; a <= 9; ++a) {
    const char* name_a = tracker::InitStatusName(static_cast<tracker::InitStatus>(a));
    CHECK(std::strcmp(name_a, "unknown") != 0);
    for (int b = 0; b < a; ++b) {
      CHECK(std::strcmp(name_a, tracker::InitStatusName(static_cast<tracker::InitStatus>(b))) != 0);
    }
  }
  STRCMP_EQUAL("bad_motion_config", tracker::InitStatusName(tracker::InitStatus::kBadMotionConfig));
  // A value outside the enum (a C caller's garbage) still gets a name.
  STRCMP_EQUAL("unknown", tracker::InitStatusName(static_cast<tracker::InitStatus>(200)));
}

namespace {

// A closed loop flown twice at once: the windy problem (ground positions, the wind given)
// and the same problem seen from the air mass (every position shifted by -w t, the target's
// velocity v - w, still air). The UAV flies through the air at the model's airspeed, turning
// by the windy Tracker's action at each step; its heading is the same in both.
struct AirMassPair {
  tracker::Tracker* windy;
  tracker::Tracker* still;
  int32_t steps_equal = 0;
  int32_t steps_refined = 0;
  int32_t steps = 0;
};

void FlyAirMassPair(AirMassPair* pair, int32_t step_count, const tracker::Wind& wind,
                    int32_t target_vx_mm_s, int32_t target_vy_mm_s) {
  const int32_t step_ms = Shared().params.step_ms;
  const int32_t heading_count = Shared().view.heading_count;
  const int64_t airspeed_mm_s = Shared().params.uav_speed_mm_s;
  int64_t air_x_mm = -50000;  // The UAV in the air mass's frame, 50 m behind, 60 m left.
  int64_t air_y_mm = 60000;
  Angle heading;
  for (int32_t k = 0; k < step_count; ++k) {
    const int64_t t_ms = int64_t{k} * step_ms;
    const auto ground_x = static_cast<int32_t>(target_vx_mm_s * t_ms / 1000);
    const auto ground_y = static_cast<int32_t>(target_vy_mm_s * t_ms / 1000);
    const auto drift_x = static_cast<int32_t>(wind.x_mm_s * t_ms / 1000);
    const auto drift_y = static_cast<int32_t>(wind.y_mm_s * t_ms / 1000);
    const mdptrack::estimate::Observation ground_obs{ground_x, ground_y};
    const mdptrack::estimate::Observation air_obs{ground_x - drift_x, ground_y - drift_y};
    tracker::UpdateInput in_wind;
    in_wind.time_us = static_cast<uint64_t>(t_ms) * 1000U;
    in_wind.observation = &ground_obs;
    in_wind.own = {static_cast<int32_t>(air_x_mm) + drift_x,
                   static_cast<int32_t>(air_y_mm) + drift_y, heading};
    in_wind.wind = &wind;
    tracker::UpdateInput in_air = in_wind;
    in_air.observation = &air_obs;
    in_air.own = {static_cast<int32_t>(air_x_mm), static_cast<int32_t>(air_y_mm), heading};
    in_air.wind = nullptr;
    const tracker::Command a = pair->windy->Update(in_wind);
    const tracker::Command b = pair->still->Update(in_air);
    ++pair->steps;
    if (a.action_steps == b.action_steps && a.source == b.source) ++pair->steps_equal;
    if (a.source == tracker::CommandSource::kRefine) ++pair->steps_refined;
    // Fly the step through the air: the new heading, then one step at the airspeed.
    heading = heading + Angle::FromHeadingIndex(a.action_steps, heading_count);
    const mdptrack::fixed::SinCos<30> sc = mdptrack::fixed::SinCosQ30(heading);
    air_x_mm += airspeed_mm_s * step_ms / 1000 * sc.cos.raw() / (int64_t{1} << 30);
    air_y_mm += airspeed_mm_s * step_ms / 1000 * sc.sin.raw() / (int64_t{1} << 30);
  }
}

}  // namespace

TEST_GROUP(TrackerWind) {
  tracker::Tracker* windy = nullptr;
  tracker::Tracker* still = nullptr;
  void setup() override {
    windy = new tracker::Tracker();
    still = new tracker::Tracker();
  }
  void teardown() override {
    delete windy;
    delete still;
  }
  void Init(tracker::ControllerMode mode) {
    auto config = tracker::DefaultConfig(Shared().params);
    config.mode = mode;
    CHECK(windy->Init(Shared().view, config) == tracker::InitStatus::kOk);
    CHECK(still->Init(Shared().view, config) == tracker::InitStatus::kOk);
  }
};

// A zero wind and no wind decide alike, bit for bit, in every field of the command and of the
// frame the decision saw.
TEST(TrackerWind, ZeroWindDecidesExactlyAsStillAir) {
  for (const tracker::ControllerMode mode :
       {tracker::ControllerMode::kLookup, tracker::ControllerMode::kOnline}) {
    Init(mode);
    const tracker::Wind zero{0, 0};
    for (int32_t k = 0; k < 25; ++k) {
      const mdptrack::estimate::Observation obs{5000 * k, 1000 * k};
      tracker::UpdateInput input;
      input.time_us = static_cast<uint64_t>(k) * 1000000U;
      input.observation = k % 6 == 5 ? nullptr : &obs;
      input.own = {5000 * k - 40000, 70000, Angle::FromHeadingIndex(k, 64)};
      const tracker::Command a = still->Update(input);
      input.wind = &zero;
      const tracker::Command b = windy->Update(input);
      LONGS_EQUAL(a.action_steps, b.action_steps);
      LONGS_EQUAL(a.heading_change_rad.raw(), b.heading_change_rad.raw());
      LONGS_EQUAL(a.heading_setpoint.raw_bam32(), b.heading_setpoint.raw_bam32());
      LONGS_EQUAL(a.status, b.status);
      CHECK(a.source == b.source);
      const tracker::StepInfo& sa = still->last_step();
      const tracker::StepInfo& sb = windy->last_step();
      LONGS_EQUAL(sa.frame_state.x_m.raw(), sb.frame_state.x_m.raw());
      LONGS_EQUAL(sa.frame_state.y_m.raw(), sb.frame_state.y_m.raw());
      LONGS_EQUAL(sa.frame_state.theta.raw_bam32(), sb.frame_state.theta.raw_bam32());
      LONGS_EQUAL(sa.frame_state.speed_m_s.raw(), sb.frame_state.speed_m_s.raw());
      LONGS_EQUAL(sa.air.accel_q16, sb.air.accel_q16);
    }
  }
}

// Under a steady wind, with noise-free fixes, the Tracker decides step for step as it does on
// the windless problem seen from the air mass: the estimator follows the ground motion, the
// frame and the decision take it relative to the air. The two differ only by the fixed-point
// roundings of two different position streams (< 1e-4 m, < 1e-4 m/s), far from any decision
// boundary on this path, so every step must agree.
TEST(TrackerWind, SteadyWindDecidesAsTheAirMassProblem) {
  for (const tracker::ControllerMode mode :
       {tracker::ControllerMode::kLookup, tracker::ControllerMode::kOnline}) {
    Init(mode);
    AirMassPair pair{windy, still};
    // Target 6 m/s east and 2 m/s north over the ground, wind 3 m/s east and 4 m/s south:
    // through the air it moves at (3, 6) m/s, 6.7 m/s.
    FlyAirMassPair(&pair, mode == tracker::ControllerMode::kOnline ? 30 : 60, {3000, -4000}, 6000,
                   2000);
    LONGS_EQUAL(pair.steps, pair.steps_equal);
    // The relative motion is what the frame used: 6.7 m/s, not the ground's 6.3 m/s.
    DOUBLES_EQUAL(6.7082, windy->last_step().air.motion.speed_m_s.raw() / 65536.0, 1e-3);
    DOUBLES_EQUAL(6.7082, still->last_step().air.motion.speed_m_s.raw() / 65536.0, 1e-3);
    if (mode == tracker::ControllerMode::kOnline) CHECK(pair.steps_refined >= 25);
  }
}

// The wind is what moves the decision: the same ground stream in still air decides otherwise
// on some steps (so the equality above is not trivial).
TEST(TrackerWind, TheWindChangesTheDecisions) {
  Init(tracker::ControllerMode::kLookup);
  const tracker::Wind wind{3000, -4000};
  int32_t differ = 0;
  for (int32_t k = 0; k < 40; ++k) {
    const mdptrack::estimate::Observation obs{6000 * k, 2000 * k};
    tracker::UpdateInput input;
    input.time_us = static_cast<uint64_t>(k) * 1000000U;
    input.observation = &obs;
    input.own = {6000 * k - 50000, 2000 * k + 60000, Angle::FromHeadingIndex(3 * k, 64)};
    const tracker::Command a = still->Update(input);
    input.wind = &wind;
    const tracker::Command b = windy->Update(input);
    if (a.action_steps != b.action_steps) ++differ;
  }
  CHECK(differ > 0);
}

// A target at 25 m/s through the air (19 m/s east over the ground into a 6 m/s headwind),
// above every table's top speed: the Tracker chases, leading the target. The UAV flies 200 m to
// the target's left and 50 m behind it, heading 50 deg right of east: straight at the target
// is 26 deg further right (pure pursuit turns right, -2), the target predicted
// tau = 206 m / 12 m/s = 17 s ahead lies 27 deg to the left (the chase turns left, +2). Both
// margins exceed the largest turn (11.25 deg) by far more than the estimate's error after 20
// noise-free fixes, so the signs cannot flip by rounding.
TEST(TrackerWind, AboveTheTableSpeedTheTrackerChasesAndLeads) {
  for (const tracker::ControllerMode mode :
       {tracker::ControllerMode::kLookup, tracker::ControllerMode::kOnline}) {
    Init(mode);
    const tracker::Wind headwind{-6000, 0};
    const Angle heading =
        Angle::FromRadQ16(Q16::FromRaw(static_cast<int32_t>(-50.0 * kPi / 180.0 * 65536.0)));
    tracker::Command c{};
    tracker::OwnState own{};
    constexpr int32_t kSteps = 20;
    for (int32_t k = 0; k < kSteps; ++k) {
      const mdptrack::estimate::Observation obs{19000 * k, 0};
      tracker::UpdateInput input;
      input.time_us = static_cast<uint64_t>(k) * 1000000U;
      input.observation = &obs;
      own = {19000 * k - 50000, 200000, heading};
      input.own = own;
      input.wind = &headwind;
      c = windy->Update(input);
      if (k >= 5) {  // The velocity is known from the second fix; 5 leaves the filter time.
        CHECK(c.status & tracker::kStatusAboveTableSpeed);
        CHECK(c.source == tracker::CommandSource::kChase);
      }
    }
    // Noise-free fixes at a constant velocity: the filter's speed is within 0.25 m/s by now.
    DOUBLES_EQUAL(25.0, windy->last_step().air.motion.speed_m_s.raw() / 65536.0, 0.25);
    LONGS_EQUAL(2, c.action_steps);
    // Pure pursuit from the same pose turns the other way.
    tracker::CommandBuilder builder;
    builder.Init(Shared().params, Shared().view.heading_count);
    const tracker::Command pursuit =
        builder.TurnTowardTarget(19000 * (kSteps - 1), 0, {own.x_mm, own.y_mm, own.heading}, 0);
    LONGS_EQUAL(-2, pursuit.action_steps);
  }
}

// A wind beyond frame::kMaxWindMmS is ignored (still air) and flagged.
TEST(TrackerWind, WindOutOfRangeIsIgnoredAndFlagged) {
  Init(tracker::ControllerMode::kLookup);
  const tracker::Wind bad{0, -mdptrack::frame::kMaxWindMmS - 1};
  for (int32_t k = 0; k < 10; ++k) {
    const mdptrack::estimate::Observation obs{4000 * k, 0};
    tracker::UpdateInput input;
    input.time_us = static_cast<uint64_t>(k) * 1000000U;
    input.observation = &obs;
    input.own = {4000 * k - 50000, 60000, Angle()};
    const tracker::Command a = still->Update(input);
    input.wind = &bad;
    const tracker::Command b = windy->Update(input);
    LONGS_EQUAL(a.action_steps, b.action_steps);
    LONGS_EQUAL(a.status | tracker::kStatusWindInvalid, b.status);
  }
}

namespace {

// A target driving east at 5 m/s from the origin, the UAV 40 m behind it and 70 m to its
// left flying east (inside the grid): the input at time t_us.
tracker::UpdateInput EastboundAt(uint64_t t_us, mdptrack::estimate::Observation* obs,
                                 bool with_fix) {
  const auto x_mm = static_cast<int32_t>(t_us / 200U);  // 5 m/s = 1 mm per 200 us
  *obs = {x_mm, 0};
  tracker::UpdateInput input;
  input.time_us = t_us;
  input.observation = with_fix ? obs : nullptr;
  input.own = {x_mm - 40000, 70000, Angle()};
  return input;
}

}  // namespace

TEST_GROUP(TrackerTime) {
  tracker::Tracker* t = nullptr;
  void setup() override { t = new tracker::Tracker(); }
  void teardown() override { delete t; }
  void Init(tracker::ControllerMode mode) {
    auto config = tracker::DefaultConfig(Shared().params);
    config.mode = mode;
    CHECK(t->Init(Shared().view, config) == tracker::InitStatus::kOk);
  }
};

// A repeated or backward time returns the command in force, flagged, and leaves the estimate
// exactly as it was.
TEST(TrackerTime, RepeatedOrBackwardTimeChangesNothing) {
  Init(tracker::ControllerMode::kLookup);
  mdptrack::estimate::Observation obs{};
  tracker::Command last{};
  for (uint64_t k = 0; k < 6; ++k) last = t->Update(EastboundAt(k * 1000000U, &obs, true));
  const mdptrack::estimate::TargetEstimate before = t->estimate();
  for (const uint64_t bad_us : {uint64_t{5000000}, uint64_t{4000000}, uint64_t{0}}) {
    tracker::UpdateInput input = EastboundAt(bad_us, &obs, true);
    obs = {obs.x_mm + 500000, 300000};  // a wild fix: it must not reach the estimator
    const tracker::Command c = t->Update(input);
    CHECK(c.status & tracker::kStatusTimeNotIncreasing);
    LONGS_EQUAL(last.action_steps, c.action_steps);
    LONGS_EQUAL(last.heading_setpoint.raw_bam32(), c.heading_setpoint.raw_bam32());
    CHECK(c.source == last.source);
    CHECK_FALSE(t->last_step().decided);
    LONGS_EQUAL(before.x_mm, t->estimate().x_mm);
    LONGS_EQUAL(before.y_mm, t->estimate().y_mm);
    LONGS_EQUAL(before.vx_m_s.raw(), t->estimate().vx_m_s.raw());
    LONGS_EQUAL(before.rejected_total, t->estimate().rejected_total);
  }
  // The next later call decides again.
  const tracker::Command next = t->Update(EastboundAt(6000000U, &obs, true));
  LONGS_EQUAL(0, next.status & tracker::kStatusTimeNotIncreasing);
  CHECK(t->last_step().decided);
}

// A 10 Hz caller: one decision per step (at 0, 1, 2 ... s), the calls between return the
// command in force, flagged, and still feed the estimator (its velocity is right to 1 cm/s
// after a few steps, from 10 fixes a second).
TEST(TrackerTime, TenHertzCallerDecidesOncePerStep) {
  Init(tracker::ControllerMode::kOnline);
  mdptrack::estimate::Observation obs{};
  int32_t decided = 0;
  tracker::Command in_force{};
  for (uint64_t k = 0; k <= 100; ++k) {
    const tracker::Command c = t->Update(EastboundAt(k * 100000U, &obs, true));
    const bool at_instant = k % 10 == 0;
    CHECK_EQUAL(at_instant, t->last_step().decided);
    if (at_instant) {
      ++decided;
      in_force = c;
      LONGS_EQUAL(0, c.status & tracker::kStatusBetweenDecisions);
    } else {
      CHECK(c.status & tracker::kStatusBetweenDecisions);
      LONGS_EQUAL(in_force.action_steps, c.action_steps);
      LONGS_EQUAL(in_force.heading_setpoint.raw_bam32(), c.heading_setpoint.raw_bam32());
    }
    LONGS_EQUAL(0, c.status & tracker::kStatusGapPredicted);
  }
  LONGS_EQUAL(11, decided);
  DOUBLES_EQUAL(5.0, t->estimate().vx_m_s.raw() / 65536.0, 0.01);
  DOUBLES_EQUAL(0.0, t->estimate().vy_m_s.raw() / 65536.0, 0.01);
}

// A 0.2 Hz caller: every call is more than a step after the last, so each one decides,
// predicted across the gap and flagged; the finite interval gives the velocity exactly.
TEST(TrackerTime, FifthHertzCallerDecidesAtEveryCallAcrossTheGap) {
  Init(tracker::ControllerMode::kLookup);
  mdptrack::estimate::Observation obs{};
  for (uint64_t k = 0; k < 8; ++k) {
    const tracker::Command c = t->Update(EastboundAt(k * 5000000U, &obs, true));
    CHECK(t->last_step().decided);
    CHECK_EQUAL(k > 0, (c.status & tracker::kStatusGapPredicted) != 0);
    LONGS_EQUAL(0, c.status & tracker::kStatusBetweenDecisions);
  }
  DOUBLES_EQUAL(5.0, t->estimate().vx_m_s.raw() / 65536.0, 1e-3);
}

// A caller at the model's rate whose timer jitters by 20 ms either way still decides at every
// call (decision_tolerance_ms = 50).
TEST(TrackerTime, JitterWithinTheToleranceDecidesAtEveryCall) {
  Init(tracker::ControllerMode::kLookup);
  mdptrack::estimate::Observation obs{};
  for (uint64_t k = 0; k < 20; ++k) {
    const uint64_t jitter_us = k % 2 == 0 ? 0 : 40000;  // 1.04, 1.96, 3.04, ...
    const tracker::Command c =
        t->Update(EastboundAt(k * 1000000U + jitter_us - 20000U * (k > 0), &obs, true));
    CHECK(t->last_step().decided);
    LONGS_EQUAL(0, c.status & (tracker::kStatusBetweenDecisions | tracker::kStatusGapPredicted));
  }
}

// 30 s without a call: the next call decides across the gap; with a fix it starts the track
// again (the estimate would have been stale), without one the target is lost.
TEST(TrackerTime, ThirtySecondGap) {
  Init(tracker::ControllerMode::kLookup);
  mdptrack::estimate::Observation obs{};
  for (uint64_t k = 0; k < 10; ++k)
    static_cast<void>(t->Update(EastboundAt(k * 1000000U, &obs, true)));
  tracker::Command c = t->Update(EastboundAt(39000000U, &obs, true));
  CHECK(t->last_step().decided);
  CHECK(c.status & tracker::kStatusGapPredicted);
  CHECK(t->last_step().estimate_status == mdptrack::estimate::EstimateStatus::kReinitialised);
  LONGS_EQUAL(0, c.status & tracker::kStatusTargetLost);
  c = t->Update(EastboundAt(69000000U, &obs, false));
  CHECK(c.status & tracker::kStatusGapPredicted);
  CHECK(c.status & tracker::kStatusTargetLost);
  CHECK(c.source == tracker::CommandSource::kLoiter);
}

// No fix for longer than lost_after_ms: the Tracker loiters on the minimum-turn-radius circle
// around the last estimate, which drifts with the wind; the first fix re-acquires. The UAV is
// flown through the air at the airspeed (positions over the ground add the wind's drift). It
// was circling clockwise when the target was lost, so reaching the counter-clockwise circle
// takes about a minute of full turns (measured: within 5 m from 70 s on); from 72 s on it must
// stay within 10 m of the drifting circle (one action per second on a 60 m circle: measured
// 4.3 m at most).
TEST(TrackerTime, LostTargetLoitersWithTheWindAndReacquires) {
  Init(tracker::ControllerMode::kLookup);
  const tracker::Wind wind{4000, 1000};
  const int32_t radius_mm = Shared().params.min_turn_radius_mm;
  const int64_t airspeed_mm_s = Shared().params.uav_speed_mm_s;
  int64_t x_mm = -40000;
  int64_t y_mm = 70000;
  Angle heading;
  mdptrack::estimate::Observation obs{};
  int64_t centre_x_mm = 0;
  int64_t centre_y_mm = 0;
  int32_t lost_steps = 0;
  double worst_off_circle_m = 0.0;
  for (int32_t k = 0; k < 100; ++k) {
    const bool with_fix = k < 10 || k >= 90;
    obs = {5000 * std::min<int32_t>(k, 9), 0};  // The target stops being seen at 45 m east.
    tracker::UpdateInput input;
    input.time_us = static_cast<uint64_t>(k) * 1000000U;
    input.observation = with_fix ? &obs : nullptr;
    input.own = {static_cast<int32_t>(x_mm), static_cast<int32_t>(y_mm), heading};
    input.wind = &wind;
    const tracker::Command c = t->Update(input);
    const bool lost = (c.status & tracker::kStatusTargetLost) != 0;
    CHECK_EQUAL(lost, c.source == tracker::CommandSource::kLoiter);
    CHECK_EQUAL(lost, t->target_lost());
    // Lost once more than 10 s passed since the fix at 9 s, until the fix at 90 s.
    CHECK_EQUAL(k >= 20 && k < 90, lost);
    if (k == 20) {
      centre_x_mm = t->estimate().x_mm;  // The last estimate (stale at 19 s: 10 s of drift).
      centre_y_mm = t->estimate().y_mm;
    }
    if (lost) {
      ++lost_steps;
      const double off_m = std::fabs(std::hypot(static_cast<double>(x_mm - centre_x_mm),
                                                static_cast<double>(y_mm - centre_y_mm)) -
                                     radius_mm) /
                           1000.0;
      if (k >= 72) worst_off_circle_m = std::max(worst_off_circle_m, off_m);
    }
    if (k == 90)
      CHECK(t->last_step().estimate_status == mdptrack::estimate::EstimateStatus::kInitialised);
    // One step: turn, fly through the air, drift with it; the circle drifts too.
    heading = heading + Angle::FromHeadingIndex(c.action_steps, Shared().view.heading_count);
    const mdptrack::fixed::SinCos<30> sc = mdptrack::fixed::SinCosQ30(heading);
    x_mm += airspeed_mm_s * sc.cos.raw() / (int64_t{1} << 30) + wind.x_mm_s;
    y_mm += airspeed_mm_s * sc.sin.raw() / (int64_t{1} << 30) + wind.y_mm_s;
    if (k >= 20) {
      centre_x_mm += wind.x_mm_s;
      centre_y_mm += wind.y_mm_s;
    }
  }
  LONGS_EQUAL(70, lost_steps);
  std::printf("\nloiter: worst distance from the drifting circle %.1f m\n", worst_off_circle_m);
  CHECK(worst_off_circle_m < 10.0);
}

TEST(TrackerTime, BadTimingConfigIsRefused) {
  auto config = tracker::DefaultConfig(Shared().params);
  config.lost_after_ms = 0;
  CHECK(t->Init(Shared().view, config) == tracker::InitStatus::kBadTimingConfig);
  config = tracker::DefaultConfig(Shared().params);
  config.decision_tolerance_ms = Shared().params.step_ms / 4 + 1;
  CHECK(t->Init(Shared().view, config) == tracker::InitStatus::kBadTimingConfig);
  config.decision_tolerance_ms = -1;
  CHECK(t->Init(Shared().view, config) == tracker::InitStatus::kBadTimingConfig);
  STRCMP_EQUAL("bad_timing_config", tracker::InitStatusName(tracker::InitStatus::kBadTimingConfig));
}
