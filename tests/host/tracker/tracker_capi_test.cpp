// Portable tests of the C ABI (mdptrack.h) over lib/tracker (host under CppUTest, firmware
// under tests/firmware/unit), on the table Shared() provides (tracker_test_table.hpp). A file
// of its own so that on f405 (128 KB of RAM) it is an image of its own: its 48 KB blob copy
// and 40 KB trackers do not fit next to tracker_test.cpp's.
#include <array>
#include <cstdint>
#include <limits>
#include <memory>
#include <utility>
#include <vector>

#include "mdptrack/mdptrack.h"
#include "mdptrack/tracker/tracker.hpp"
#include "tracker_test_table.hpp"

// CppUTest last: its leak-detector macros redefine new.
#include <CppUTest/TestHarness.h>

namespace fixed = mdptrack::fixed;
namespace tracker = mdptrack::tracker;
namespace table = mdptrack::table;
using mdptrack::test::Shared;

// One C ABI storage object (40 KB) for all CApi tests, and the C++ reference tracker on the
// heap, not the stack: the f405 firmware test image has 128 KB of RAM and a 16 KB stack.
// Each test initialises the storage itself, so the tests stay independent of their order.
TEST_GROUP(CApi) {
  mdptrack_tracker& storage = Storage();
  static mdptrack_tracker& Storage() {
    static mdptrack_tracker object;
    return object;
  }
};

TEST(CApi, InitValidatesTheBlob) {
  const auto& blob = Shared().blob;
  LONGS_EQUAL(MDPTRACK_ERR_NULL,
              mdptrack_tracker_init(nullptr, blob.data(), blob.size(), MDPTRACK_CONTROLLER_LOOKUP));
  LONGS_EQUAL(MDPTRACK_ERR_BAD_CONTROLLER,
              mdptrack_tracker_init(&storage, blob.data(), blob.size(), 7));
  std::vector<uint8_t> corrupt(blob.begin(), blob.end());
  corrupt[corrupt.size() / 2] ^= 0x5a;
  LONGS_EQUAL(
      MDPTRACK_ERR_TABLE + static_cast<int>(table::TableStatus::kBadPayloadCrc),
      mdptrack_tracker_init(&storage, corrupt.data(), corrupt.size(), MDPTRACK_CONTROLLER_LOOKUP));
  LONGS_EQUAL(MDPTRACK_ERR_TABLE + static_cast<int>(table::TableStatus::kTooSmall),
              mdptrack_tracker_init(&storage, blob.data(), 3, MDPTRACK_CONTROLLER_LOOKUP));
  // A failed init leaves no live tracker behind.
  mdptrack_own_state own{0, 0, 0};
  mdptrack_command cmd{};
  LONGS_EQUAL(MDPTRACK_ERR_NOT_INITIALISED,
              mdptrack_tracker_update(&storage, 0, nullptr, &own, nullptr, &cmd));
  CHECK(cmd.status_flags & MDPTRACK_FLAG_NOT_INITIALISED);
}

TEST(CApi, UpdateMatchesTheCppObject) {
  const auto& blob = Shared().blob;
  LONGS_EQUAL(MDPTRACK_OK, mdptrack_tracker_init(&storage, blob.data(), blob.size(),
                                                 MDPTRACK_CONTROLLER_LOOKUP));
  const std::unique_ptr<tracker::Tracker> reference_owner = std::make_unique<tracker::Tracker>();
  tracker::Tracker& reference = *reference_owner;
  // The C++ corridor mode needs a caller-owned arena (the C storage holds its own).
  const std::unique_ptr<tracker::CorridorArena> corridor_owner =
      std::make_unique<tracker::CorridorArena>();
  auto config = tracker::DefaultConfig(Shared().params);
  config.mode = tracker::ControllerMode::kLookup;
  CHECK(reference.Init(Shared().view, config) == tracker::InitStatus::kOk);
  for (int step = 0; step < 30; ++step) {
    const mdptrack_observation obs{3000 * step, 1000 * step, 0};
    const mdptrack_own_state own{3000 * step - 80000, 40000, 65536 / 4};
    // A light wind from the second half on: both sides see the same one.
    const mdptrack_wind wind{step >= 15 ? 2000 : 0, step >= 15 ? -1500 : 0};
    const uint64_t time_us = static_cast<uint64_t>(step) * 1000000U;
    mdptrack_command cmd{};
    LONGS_EQUAL(MDPTRACK_OK,
                mdptrack_tracker_update(&storage, time_us, step % 4 == 3 ? nullptr : &obs, &own,
                                        step % 5 == 4 ? nullptr : &wind, &cmd));
    const mdptrack::estimate::Observation cobs{obs.x_mm, obs.y_mm};
    const tracker::Wind cwind{wind.x_mm_s, wind.y_mm_s};
    tracker::UpdateInput input;
    input.time_us = time_us;
    input.observation = step % 4 == 3 ? nullptr : &cobs;
    input.own = {own.x_mm, own.y_mm,
                 fixed::Angle::FromRadQ16(fixed::Q16::FromRaw(own.heading_q16))};
    input.wind = step % 5 == 4 ? nullptr : &cwind;
    const auto expect = reference.Update(input);
    LONGS_EQUAL(expect.action_steps, cmd.action_steps);
    LONGS_EQUAL(expect.status, cmd.status_flags);
    LONGS_EQUAL(expect.bank_angle_rad.raw(), cmd.bank_angle_q16);
    LONGS_EQUAL(expect.heading_setpoint.ToRadQ16().raw(), cmd.heading_setpoint_q16);
    LONGS_EQUAL(expect.lateral_accel_m_s2.raw(), cmd.lateral_accel_q16);
  }
}

TEST(CApi, FloatBoundaryRejectsNanAndInf) {
  const auto& blob = Shared().blob;
  LONGS_EQUAL(MDPTRACK_OK, mdptrack_tracker_init(&storage, blob.data(), blob.size(),
                                                 MDPTRACK_CONTROLLER_LOOKUP));
  mdptrack_command cmd{};
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  const mdptrack_observation_f obs{10.0f, 20.0f, 0.0f};
  const mdptrack_own_state_f own{-50.0f, 0.0f, 0.5f};
  const mdptrack_own_state_f bad_x{nan, 0.0f, 0.0f};
  const mdptrack_own_state_f bad_heading{0.0f, 0.0f, inf};
  LONGS_EQUAL(MDPTRACK_ERR_BAD_INPUT,
              mdptrack_tracker_update_f(&storage, 0, &obs, &bad_x, nullptr, &cmd));
  LONGS_EQUAL(0, cmd.action_steps);
  LONGS_EQUAL(MDPTRACK_ERR_BAD_INPUT,
              mdptrack_tracker_update_f(&storage, 0, &obs, &bad_heading, nullptr, &cmd));
  LONGS_EQUAL(MDPTRACK_ERR_NULL,
              mdptrack_tracker_update_f(&storage, 0, &obs, nullptr, nullptr, &cmd));
  LONGS_EQUAL(MDPTRACK_OK, mdptrack_tracker_update_f(&storage, 0, &obs, &own, nullptr, &cmd));
  LONGS_EQUAL(0,
              cmd.status_flags & (MDPTRACK_FLAG_OBSERVATION_INVALID | MDPTRACK_FLAG_WIND_INVALID));
  // A NaN coordinate, or a negative or NaN sigma, makes the observation invalid: ignored.
  uint64_t time_us = 0;
  for (const mdptrack_observation_f& bad :
       {mdptrack_observation_f{nan, 20.0f, 0.0f}, mdptrack_observation_f{10.0f, 20.0f, -1.0f},
        mdptrack_observation_f{10.0f, 20.0f, nan}}) {
    LONGS_EQUAL(MDPTRACK_OK,
                mdptrack_tracker_update_f(&storage, time_us += 1000000, &bad, &own, nullptr, &cmd));
    CHECK(cmd.status_flags & MDPTRACK_FLAG_OBSERVATION_INVALID);
    CHECK(cmd.status_flags & MDPTRACK_FLAG_NO_OBSERVATION);
  }
  // A NaN wind, or one beyond 100 m/s, is ignored and flagged; the observation still counts.
  for (const mdptrack_wind_f& bad :
       {mdptrack_wind_f{nan, 0.0f}, mdptrack_wind_f{0.0f, inf}, mdptrack_wind_f{100.5f, 0.0f}}) {
    LONGS_EQUAL(MDPTRACK_OK,
                mdptrack_tracker_update_f(&storage, time_us += 1000000, &obs, &own, &bad, &cmd));
    CHECK(cmd.status_flags & MDPTRACK_FLAG_WIND_INVALID);
    LONGS_EQUAL(0, cmd.status_flags & MDPTRACK_FLAG_NO_OBSERVATION);
  }
  LONGS_EQUAL(MDPTRACK_ERR_NULL,
              mdptrack_tracker_update_f(&storage, 0, &obs, &own, nullptr, nullptr));
}

// Controllers 2 (corridor) and 3 (rollout) are accepted and run the C++ Tracker's kCorridor and
// kRollout modes, as 0 runs kOnline; values past the enum are refused.
TEST(CApi, RefinementControllersMatchTheCppModes) {
  const auto& blob = Shared().blob;
  for (const int32_t bad : std::array<int32_t, 2>{MDPTRACK_CONTROLLER_ROLLOUT + 1, -1}) {
    LONGS_EQUAL(MDPTRACK_ERR_BAD_CONTROLLER,
                mdptrack_tracker_init(&storage, blob.data(), blob.size(), bad));
  }
  LONGS_EQUAL(2, MDPTRACK_CONTROLLER_CORRIDOR);  // The ABI values are part of the contract.
  LONGS_EQUAL(3, MDPTRACK_CONTROLLER_ROLLOUT);
  const std::unique_ptr<tracker::Tracker> reference_owner = std::make_unique<tracker::Tracker>();
  tracker::Tracker& reference = *reference_owner;
  // The C++ corridor mode needs a caller-owned arena (the C storage holds its own).
  const std::unique_ptr<tracker::CorridorArena> corridor_owner =
      std::make_unique<tracker::CorridorArena>();
  const std::array<std::pair<int32_t, tracker::ControllerMode>, 3> modes{{
      {MDPTRACK_CONTROLLER_ONLINE, tracker::ControllerMode::kOnline},
      {MDPTRACK_CONTROLLER_CORRIDOR, tracker::ControllerMode::kCorridor},
      {MDPTRACK_CONTROLLER_ROLLOUT, tracker::ControllerMode::kRollout},
  }};
  for (const auto& [controller, mode] : modes) {
    LONGS_EQUAL(MDPTRACK_OK, mdptrack_tracker_init(&storage, blob.data(), blob.size(), controller));
    auto config = tracker::DefaultConfig(Shared().params);
    config.mode = mode;
    CHECK(reference.Init(Shared().view, config, corridor_owner.get()) == tracker::InitStatus::kOk);
    int rollout_steps = 0;
    int accel_steps = 0;
    for (int32_t step = 0; step < 30; ++step) {
      // Accelerating at 0.5 m/s^2 for 15 steps, then constant: online mode's rollouts get the
      // acceleration on the ramp.
      const int32_t x_mm = step <= 15 ? 250 * step * step : 56250 + 7500 * (step - 15);
      const mdptrack_observation obs{x_mm, 0, 0};
      const mdptrack_own_state own{x_mm - 50000, 60000, 0};
      const uint64_t time_us = static_cast<uint64_t>(step) * 1000000U;
      mdptrack_command cmd{};
      LONGS_EQUAL(MDPTRACK_OK,
                  mdptrack_tracker_update(&storage, time_us, &obs, &own, nullptr, &cmd));
      const mdptrack::estimate::Observation cobs{obs.x_mm, obs.y_mm};
      tracker::UpdateInput input;
      input.time_us = time_us;
      input.observation = &cobs;
      input.own = {own.x_mm, own.y_mm, fixed::Angle()};
      const auto expect = reference.Update(input);
      LONGS_EQUAL(expect.action_steps, cmd.action_steps);
      LONGS_EQUAL(expect.status, cmd.status_flags);
      LONGS_EQUAL(expect.bank_angle_rad.raw(), cmd.bank_angle_q16);
      if (reference.last_step().decision.engine() == tracker::DecisionEngine::kRollout)
        ++rollout_steps;
      if (reference.last_step().motion.accel_q16 != 0) ++accel_steps;
    }
    // Each mode ran its engine: corridor never rolls out; rollout always, at constant speed;
    // online always, with the acceleration on part of the ramp.
    if (mode == tracker::ControllerMode::kCorridor) LONGS_EQUAL(0, rollout_steps);
    if (mode == tracker::ControllerMode::kRollout) {
      CHECK(rollout_steps >= 28);
      LONGS_EQUAL(0, accel_steps);
    }
    if (mode == tracker::ControllerMode::kOnline) {
      CHECK(rollout_steps >= 28);
      CHECK(accel_steps > 0 && accel_steps < rollout_steps);
    }
  }
}
