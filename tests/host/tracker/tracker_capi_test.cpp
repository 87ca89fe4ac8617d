// Portable tests of the C ABI (mdptrack.h) over lib/tracker (host under CppUTest, firmware
// under tests/firmware/unit), on the table Shared() provides (tracker_test_table.hpp). A file
// of its own so that on f405 (128 KB of RAM) it is an image of its own: its 48 KB blob copy
// and 30 KB corridor arena do not fit next to tracker_test.cpp's.
#include <array>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <memory>
#include <string_view>
#include <utility>
#include <vector>

#include "mdptrack/mdptrack.h"
#include "mdptrack/tracker/tracker.hpp"
#include "mdptrack/tracker/version.hpp"
#include "tracker_test_table.hpp"

// CppUTest last: its leak-detector macros redefine new.
#include <CppUTest/TestHarness.h>

namespace fixed = mdptrack::fixed;
namespace tracker = mdptrack::tracker;
namespace table = mdptrack::table;
using mdptrack::test::Shared;

// One C ABI tracker and one corridor arena (30 KB) for all CApi tests, and the C++ reference
// tracker on the heap, not the stack: the f405 firmware test image has 128 KB of RAM and a
// 16 KB stack. Each test initialises the storage itself, so the tests stay independent of
// their order.
TEST_GROUP(CApi) {
  mdptrack_tracker& storage = Storage();
  mdptrack_corridor_arena& arena = Arena();
  static mdptrack_tracker& Storage() {
    static mdptrack_tracker object;
    return object;
  }
  static mdptrack_corridor_arena& Arena() {
    static mdptrack_corridor_arena object;
    return object;
  }
};

TEST(CApi, VersionMacrosAreTheLibraryVersion) {
  char expect[32];
  std::snprintf(expect, sizeof expect, "%d.%d.%d", MDPTRACK_VERSION_MAJOR, MDPTRACK_VERSION_MINOR,
                MDPTRACK_VERSION_PATCH);
  STRCMP_EQUAL(expect, mdptrack::VersionString());
  CHECK(MDPTRACK_ABI_VERSION >= 1);
}

// A caller compiled against another ABI version or storage size is refused before anything is
// written: the tracker initialised before stays as it was.
TEST(CApi, InitRefusesAnotherAbi) {
  const auto& blob = Shared().blob;
  LONGS_EQUAL(MDPTRACK_OK,
              mdptrack_tracker_init_abi(&storage, sizeof storage, MDPTRACK_ABI_VERSION, blob.data(),
                                        blob.size(), MDPTRACK_CONTROLLER_LOOKUP, 0));
  LONGS_EQUAL(MDPTRACK_ERR_ABI,
              mdptrack_tracker_init_abi(&storage, sizeof storage, MDPTRACK_ABI_VERSION + 1,
                                        blob.data(), blob.size(), MDPTRACK_CONTROLLER_LOOKUP, 0));
  // ABI 1 passed the arena's address (NULL or 8-byte aligned) where the version is now.
  for (const uint32_t other : std::array<uint32_t, 3>{0, 1, 8}) {
    LONGS_EQUAL(MDPTRACK_ERR_ABI,
                mdptrack_tracker_init_abi(&storage, sizeof storage, other, blob.data(), blob.size(),
                                          MDPTRACK_CONTROLLER_LOOKUP, 0));
  }
  LONGS_EQUAL(MDPTRACK_ERR_ABI,
              mdptrack_tracker_init_abi(&storage, sizeof storage - 8, MDPTRACK_ABI_VERSION,
                                        blob.data(), blob.size(), MDPTRACK_CONTROLLER_LOOKUP, 0));
  // The corridor's init checks the same two and its arena's size.
  LONGS_EQUAL(MDPTRACK_ERR_ABI, mdptrack_tracker_init_corridor_abi(
                                    &storage, sizeof storage, MDPTRACK_ABI_VERSION + 1, &arena,
                                    sizeof arena, blob.data(), blob.size(), 0));
  LONGS_EQUAL(MDPTRACK_ERR_ABI, mdptrack_tracker_init_corridor_abi(
                                    &storage, sizeof storage - 8, MDPTRACK_ABI_VERSION, &arena,
                                    sizeof arena, blob.data(), blob.size(), 0));
  LONGS_EQUAL(MDPTRACK_ERR_ABI, mdptrack_tracker_init_corridor_abi(
                                    &storage, sizeof storage, MDPTRACK_ABI_VERSION, &arena,
                                    sizeof arena + 8, blob.data(), blob.size(), 0));
  mdptrack_own_state own{0, 0, 0};
  mdptrack_command cmd{};
  LONGS_EQUAL(MDPTRACK_OK, mdptrack_tracker_update(&storage, 0, nullptr, &own, nullptr, &cmd));
  // A table error after the ABI check leaves it as it was too.
  LONGS_EQUAL(MDPTRACK_ERR_TABLE_TOO_SMALL,
              mdptrack_tracker_init(&storage, blob.data(), 3, MDPTRACK_CONTROLLER_LOOKUP));
  LONGS_EQUAL(MDPTRACK_ERR_TABLE_TOO_SMALL,
              mdptrack_tracker_init_corridor(&storage, &arena, blob.data(), 3));
  LONGS_EQUAL(MDPTRACK_OK,
              mdptrack_tracker_update(&storage, 1000000, nullptr, &own, nullptr, &cmd));
}

// The corridor has an init of its own, with the arena: the other init refuses it, and so does
// the corridor's without an arena, each leaving the working tracker as it was.
TEST(CApi, CorridorNeedsItsArena) {
  const auto& blob = Shared().blob;
  LONGS_EQUAL(MDPTRACK_OK, mdptrack_tracker_init(&storage, blob.data(), blob.size(),
                                                 MDPTRACK_CONTROLLER_LOOKUP));
  LONGS_EQUAL(
      MDPTRACK_ERR_NO_CORRIDOR_ARENA,
      mdptrack_tracker_init(&storage, blob.data(), blob.size(), MDPTRACK_CONTROLLER_CORRIDOR));
  LONGS_EQUAL(MDPTRACK_ERR_NO_CORRIDOR_ARENA,
              mdptrack_tracker_init_corridor(&storage, nullptr, blob.data(), blob.size()));
  LONGS_EQUAL(MDPTRACK_ERR_NULL,
              mdptrack_tracker_init_corridor(nullptr, &arena, blob.data(), blob.size()));
  LONGS_EQUAL(MDPTRACK_ERR_NULL, mdptrack_tracker_init_corridor(&storage, &arena, nullptr, 0));
  const mdptrack_own_state own{0, 0, 0};
  mdptrack_command cmd{};
  LONGS_EQUAL(MDPTRACK_OK, mdptrack_tracker_update(&storage, 0, nullptr, &own, nullptr, &cmd));
  LONGS_EQUAL(MDPTRACK_OK,
              mdptrack_tracker_init_corridor(&storage, &arena, blob.data(), blob.size()));
  // A stated sigma outside [100, 100000] mm is refused as by the other init.
  LONGS_EQUAL(MDPTRACK_ERR_TRACKER_CONFIG, mdptrack_tracker_init_corridor_abi(
                                               &storage, sizeof storage, MDPTRACK_ABI_VERSION,
                                               &arena, sizeof arena, blob.data(), blob.size(), 5));
  LONGS_EQUAL(MDPTRACK_OK,
              mdptrack_tracker_update(&storage, 1000000, nullptr, &own, nullptr, &cmd));
  // The other controllers take no arena: the tracker alone is their storage.
  CHECK(sizeof(mdptrack_tracker) < sizeof(mdptrack_corridor_arena));
}

// Every status has its own name; each table code is named by the table loader, one for one
// with table::TableStatus, and the first value past the last table code is unknown, which
// also fails when lib/table gains a status the C ABI has no code for.
TEST(CApi, StatusStringsNameEveryStatus) {
  const std::array<std::pair<mdptrack_status, const char*>, 8> own{{
      {MDPTRACK_OK, "ok"},
      {MDPTRACK_ERR_NULL, "null_pointer"},
      {MDPTRACK_ERR_NOT_INITIALISED, "not_initialised"},
      {MDPTRACK_ERR_BAD_CONTROLLER, "bad_controller"},
      {MDPTRACK_ERR_TRACKER_CONFIG, "tracker_config"},
      {MDPTRACK_ERR_BAD_INPUT, "bad_input"},
      {MDPTRACK_ERR_ABI, "abi_mismatch"},
      {MDPTRACK_ERR_NO_CORRIDOR_ARENA, "no_corridor_arena"},
  }};
  for (const auto& [status, name] : own) STRCMP_EQUAL(name, mdptrack_status_str(status));
  int table_codes = 0;
  for (int code = MDPTRACK_ERR_TABLE_TOO_SMALL; code <= MDPTRACK_ERR_TABLE_BAD_ROW_DATA; ++code) {
    const auto table_status = static_cast<table::TableStatus>(code - MDPTRACK_ERR_TABLE);
    STRCMP_EQUAL(table::StatusName(table_status),
                 mdptrack_status_str(static_cast<mdptrack_status>(code)));
    CHECK(std::string_view("unknown") != table::StatusName(table_status));
    ++table_codes;
  }
  LONGS_EQUAL(14, table_codes);
  const int past_last = MDPTRACK_ERR_TABLE_BAD_ROW_DATA - MDPTRACK_ERR_TABLE + 1;
  STRCMP_EQUAL("unknown", table::StatusName(static_cast<table::TableStatus>(past_last)));
  for (const int unknown : std::array<int, 4>{-1, 8, static_cast<int>(MDPTRACK_ERR_TABLE),
                                              MDPTRACK_ERR_TABLE_BAD_ROW_DATA + 1}) {
    STRCMP_EQUAL("unknown", mdptrack_status_str(static_cast<mdptrack_status>(unknown)));
  }
}

TEST(CApi, InitValidatesTheBlob) {
  const auto& blob = Shared().blob;
  // Storage that never held a tracker: refused inits must not make one live.
  static mdptrack_tracker fresh;
  LONGS_EQUAL(MDPTRACK_ERR_NULL,
              mdptrack_tracker_init(nullptr, blob.data(), blob.size(), MDPTRACK_CONTROLLER_LOOKUP));
  LONGS_EQUAL(MDPTRACK_ERR_BAD_CONTROLLER,
              mdptrack_tracker_init(&fresh, blob.data(), blob.size(), 7));
  std::vector<uint8_t> corrupt(blob.begin(), blob.end());
  corrupt[corrupt.size() / 2] ^= 0x5a;
  LONGS_EQUAL(
      MDPTRACK_ERR_TABLE_BAD_PAYLOAD_CRC,
      mdptrack_tracker_init(&fresh, corrupt.data(), corrupt.size(), MDPTRACK_CONTROLLER_LOOKUP));
  LONGS_EQUAL(MDPTRACK_ERR_TABLE_TOO_SMALL,
              mdptrack_tracker_init(&fresh, blob.data(), 3, MDPTRACK_CONTROLLER_LOOKUP));
  // A failed init leaves no live tracker behind.
  mdptrack_own_state own{0, 0, 0};
  mdptrack_command cmd{};
  LONGS_EQUAL(MDPTRACK_ERR_NOT_INITIALISED,
              mdptrack_tracker_update(&fresh, 0, nullptr, &own, nullptr, &cmd));
  CHECK(cmd.status_flags & MDPTRACK_FLAG_NOT_INITIALISED);
}

TEST(CApi, UpdateMatchesTheCppObject) {
  const auto& blob = Shared().blob;
  LONGS_EQUAL(MDPTRACK_OK, mdptrack_tracker_init(&storage, blob.data(), blob.size(),
                                                 MDPTRACK_CONTROLLER_LOOKUP));
  const std::unique_ptr<tracker::Tracker> reference_owner = std::make_unique<tracker::Tracker>();
  tracker::Tracker& reference = *reference_owner;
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
  // The C++ corridor mode needs a caller-owned arena, as the C one does.
  const std::unique_ptr<tracker::CorridorArena> corridor_owner =
      std::make_unique<tracker::CorridorArena>();
  const std::array<std::pair<int32_t, tracker::ControllerMode>, 3> modes{{
      {MDPTRACK_CONTROLLER_ONLINE, tracker::ControllerMode::kOnline},
      {MDPTRACK_CONTROLLER_CORRIDOR, tracker::ControllerMode::kCorridor},
      {MDPTRACK_CONTROLLER_ROLLOUT, tracker::ControllerMode::kRollout},
  }};
  for (const auto& [controller, mode] : modes) {
    LONGS_EQUAL(MDPTRACK_OK,
                controller == MDPTRACK_CONTROLLER_CORRIDOR
                    ? mdptrack_tracker_init_corridor(&storage, &arena, blob.data(), blob.size())
                    : mdptrack_tracker_init(&storage, blob.data(), blob.size(), controller));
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

// mdptrack_tracker_init_sensor: the stated sigma reaches the estimator (the commands equal
// those of a C++ Tracker whose estimator states the same sigma, and differ from those of the
// default init on the same noisy fixes), per-fix sigmas pass through, and a sigma outside
// [100, 100000] mm is refused.
TEST(CApi, InitSensorStatesTheObservationNoise) {
  const auto& blob = Shared().blob;
  LONGS_EQUAL(MDPTRACK_ERR_TRACKER_CONFIG,
              mdptrack_tracker_init_sensor(&storage, blob.data(), blob.size(),
                                           MDPTRACK_CONTROLLER_LOOKUP, 99));
  LONGS_EQUAL(MDPTRACK_ERR_TRACKER_CONFIG,
              mdptrack_tracker_init_sensor(&storage, blob.data(), blob.size(),
                                           MDPTRACK_CONTROLLER_LOOKUP, -1));
  LONGS_EQUAL(MDPTRACK_OK, mdptrack_tracker_init_sensor(&storage, blob.data(), blob.size(),
                                                        MDPTRACK_CONTROLLER_LOOKUP, 20000));
  const std::unique_ptr<tracker::Tracker> stated_owner = std::make_unique<tracker::Tracker>();
  const std::unique_ptr<tracker::Tracker> default_owner = std::make_unique<tracker::Tracker>();
  auto config = tracker::DefaultConfig(Shared().params);
  config.mode = tracker::ControllerMode::kLookup;
  CHECK(default_owner->Init(Shared().view, config) == tracker::InitStatus::kOk);
  config.estimator_config.obs_sigma_mm = 20000;
  config.estimator_config.obs_noise_mode = mdptrack::estimate::ObsNoiseMode::kStated;
  CHECK(stated_owner->Init(Shared().view, config) == tracker::InitStatus::kOk);
  int32_t differ = 0;
  uint32_t lcg = 1;
  for (int step = 0; step < 40; ++step) {
    // A 20 m-ish noise (a uniform of +-35 m from an LCG: portable and deterministic); every
    // fifth fix states its own sigma.
    lcg = lcg * 1664525U + 1013904223U;
    const int32_t nx = static_cast<int32_t>(lcg >> 16) % 70001 - 35000;
    lcg = lcg * 1664525U + 1013904223U;
    const int32_t ny = static_cast<int32_t>(lcg >> 16) % 70001 - 35000;
    const mdptrack_observation obs{5000 * step + nx, ny, step % 5 == 0 ? 15000 : 0};
    const mdptrack_own_state own{5000 * step - 90000, 50000, 0};
    const uint64_t time_us = static_cast<uint64_t>(step) * 1000000U;
    mdptrack_command cmd{};
    LONGS_EQUAL(MDPTRACK_OK, mdptrack_tracker_update(&storage, time_us, &obs, &own, nullptr, &cmd));
    const mdptrack::estimate::Observation cobs{obs.x_mm, obs.y_mm, obs.sigma_mm};
    tracker::UpdateInput input;
    input.time_us = time_us;
    input.observation = &cobs;
    input.own = {own.x_mm, own.y_mm, fixed::Angle()};
    const auto expect = stated_owner->Update(input);
    static_cast<void>(default_owner->Update(input));
    LONGS_EQUAL(expect.action_steps, cmd.action_steps);
    LONGS_EQUAL(expect.status, cmd.status_flags);
    if (step % 5 == 0) LONGS_EQUAL(15000, stated_owner->estimate().obs_sigma_mm);
    if (stated_owner->estimate().x_mm != default_owner->estimate().x_mm) ++differ;
  }
  CHECK(differ > 20);  // the stated 20 m filters harder than the 2.236 m prior at first
}

namespace {

/// Steps `a` and `b` with the same inputs from `first` to `last`; every command must be equal.
void StepBothAndCompare(mdptrack_tracker* a, mdptrack_tracker* b, int first, int last) {
  for (int step = first; step <= last; ++step) {
    const mdptrack_observation obs{3000 * step, 1000 * step, 0};
    const mdptrack_own_state own{3000 * step - 80000, 40000, 65536 / 4};
    const uint64_t time_us = static_cast<uint64_t>(step) * 1000000U;
    mdptrack_command ca{};
    mdptrack_command cb{};
    LONGS_EQUAL(MDPTRACK_OK, mdptrack_tracker_update(a, time_us, &obs, &own, nullptr, &ca));
    LONGS_EQUAL(MDPTRACK_OK, mdptrack_tracker_update(b, time_us, &obs, &own, nullptr, &cb));
    LONGS_EQUAL(cb.action_steps, ca.action_steps);
    LONGS_EQUAL(cb.status_flags, ca.status_flags);
    LONGS_EQUAL(cb.heading_setpoint_q16, ca.heading_setpoint_q16);
  }
}

}  // namespace

// A refused re-init leaves the working tracker as it was: after a corrupt table, an unknown
// controller, a corridor without its arena and another ABI, its commands equal, step for step,
// those of a twin that was never re-initialised (its estimate and decision clock were kept).
TEST(CApi, ARefusedReinitLeavesTheWorkingTrackerAsItWas) {
  const auto& blob = Shared().blob;
  static mdptrack_tracker twin;
  LONGS_EQUAL(MDPTRACK_OK, mdptrack_tracker_init(&storage, blob.data(), blob.size(),
                                                 MDPTRACK_CONTROLLER_LOOKUP));
  LONGS_EQUAL(MDPTRACK_OK,
              mdptrack_tracker_init(&twin, blob.data(), blob.size(), MDPTRACK_CONTROLLER_LOOKUP));
  StepBothAndCompare(&storage, &twin, 0, 5);
  std::vector<uint8_t> corrupt(blob.begin(), blob.end());
  corrupt[corrupt.size() / 2] = static_cast<uint8_t>(corrupt[corrupt.size() / 2] ^ 0x01);
  LONGS_EQUAL(
      MDPTRACK_ERR_TABLE_BAD_PAYLOAD_CRC,
      mdptrack_tracker_init(&storage, corrupt.data(), corrupt.size(), MDPTRACK_CONTROLLER_ONLINE));
  StepBothAndCompare(&storage, &twin, 6, 8);
  LONGS_EQUAL(MDPTRACK_ERR_BAD_CONTROLLER,
              mdptrack_tracker_init(&storage, blob.data(), blob.size(), 7));
  LONGS_EQUAL(
      MDPTRACK_ERR_NO_CORRIDOR_ARENA,
      mdptrack_tracker_init(&storage, blob.data(), blob.size(), MDPTRACK_CONTROLLER_CORRIDOR));
  LONGS_EQUAL(MDPTRACK_ERR_ABI,
              mdptrack_tracker_init_abi(&storage, sizeof storage, MDPTRACK_ABI_VERSION + 1,
                                        blob.data(), blob.size(), MDPTRACK_CONTROLLER_ONLINE, 0));
  LONGS_EQUAL(MDPTRACK_ERR_TRACKER_CONFIG,
              mdptrack_tracker_init_sensor(&storage, blob.data(), blob.size(),
                                           MDPTRACK_CONTROLLER_ONLINE, 5));  // sigma 5 mm
  StepBothAndCompare(&storage, &twin, 9, 20);
}

// The update's error contract (mdptrack.h), one row at a time, on an initialised tracker.
TEST(CApi, UpdateErrorsFollowTheHeaderContract) {
  const auto& blob = Shared().blob;
  LONGS_EQUAL(MDPTRACK_OK, mdptrack_tracker_init(&storage, blob.data(), blob.size(),
                                                 MDPTRACK_CONTROLLER_LOOKUP));
  const mdptrack_observation obs{10000, 20000, 0};
  mdptrack_command cmd{};
  // command NULL: MDPTRACK_ERR_NULL, nothing written.
  const mdptrack_own_state own{-50000, 0, 0};
  LONGS_EQUAL(MDPTRACK_ERR_NULL,
              mdptrack_tracker_update(&storage, 0, &obs, &own, nullptr, nullptr));
  // own NULL: MDPTRACK_ERR_NULL, flagged OWN_STATE_INVALID (not NOT_INITIALISED: it is).
  cmd.action_steps = 7;
  LONGS_EQUAL(MDPTRACK_ERR_NULL,
              mdptrack_tracker_update(&storage, 0, &obs, nullptr, nullptr, &cmd));
  LONGS_EQUAL(MDPTRACK_FLAG_OWN_STATE_INVALID, cmd.status_flags);
  LONGS_EQUAL(0, cmd.action_steps);
  // tracker NULL: MDPTRACK_ERR_NOT_INITIALISED, flagged NOT_INITIALISED.
  LONGS_EQUAL(MDPTRACK_ERR_NOT_INITIALISED,
              mdptrack_tracker_update(nullptr, 0, &obs, &own, nullptr, &cmd));
  LONGS_EQUAL(MDPTRACK_FLAG_NOT_INITIALISED, cmd.status_flags);
  // Every int32 own state is in range: far beyond the grid, the UAV turns toward the target.
  uint64_t time_us = 0;
  for (const mdptrack_own_state& far : {mdptrack_own_state{INT32_MAX, INT32_MIN, INT32_MAX},
                                        mdptrack_own_state{INT32_MIN, INT32_MAX, INT32_MIN}}) {
    LONGS_EQUAL(MDPTRACK_OK,
                mdptrack_tracker_update(&storage, time_us += 1000000, &obs, &far, nullptr, &cmd));
    LONGS_EQUAL(0, cmd.status_flags & MDPTRACK_FLAG_OWN_STATE_INVALID);
  }
  // The float boundary: a position beyond 1e6 m, NaN or inf, or a heading beyond 62 500 rad of
  // either sign, is MDPTRACK_ERR_BAD_INPUT with a hold-heading command flagged
  // OWN_STATE_INVALID; 62 000 rad of either sign is accepted.
  const mdptrack_observation_f obs_f{10.0f, 20.0f, 0.0f};
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (const mdptrack_own_state_f& bad :
       {mdptrack_own_state_f{nan, 0.0f, 0.0f}, mdptrack_own_state_f{0.0f, 1.5e6f, 0.0f},
        mdptrack_own_state_f{-1.5e6f, 0.0f, 0.0f}, mdptrack_own_state_f{0.0f, 0.0f, 1e5f},
        mdptrack_own_state_f{0.0f, 0.0f, -1e5f}}) {
    cmd.action_steps = 7;
    LONGS_EQUAL(MDPTRACK_ERR_BAD_INPUT, mdptrack_tracker_update_f(&storage, time_us += 1000000,
                                                                  &obs_f, &bad, nullptr, &cmd));
    LONGS_EQUAL(MDPTRACK_FLAG_OWN_STATE_INVALID, cmd.status_flags);
    LONGS_EQUAL(0, cmd.action_steps);
  }
  for (const float heading_rad : {62000.0f, -62000.0f}) {
    const mdptrack_own_state_f ok{-50.0f, 0.0f, heading_rad};
    LONGS_EQUAL(MDPTRACK_OK, mdptrack_tracker_update_f(&storage, time_us += 1000000, &obs_f, &ok,
                                                       nullptr, &cmd));
  }
  LONGS_EQUAL(MDPTRACK_ERR_NULL, mdptrack_tracker_update_f(&storage, time_us += 1000000, &obs_f,
                                                           nullptr, nullptr, &cmd));
  LONGS_EQUAL(MDPTRACK_FLAG_OWN_STATE_INVALID, cmd.status_flags);
}

// The table scrub through the C ABI: passes on the intact table at the stated number of calls,
// reports a byte changed after init as CORRUPT within one pass, and refuses a storage that was
// never initialised.
TEST(CApi, TheTableScrubFindsAChangedByte) {
  std::vector<uint8_t> copy(Shared().blob.begin(), Shared().blob.end());
  LONGS_EQUAL(MDPTRACK_OK, mdptrack_tracker_init(&storage, copy.data(), copy.size(),
                                                 MDPTRACK_CONTROLLER_LOOKUP));
  mdptrack_scrub result = MDPTRACK_SCRUB_NOT_INITIALISED;
  const auto calls_per_pass = static_cast<int>((copy.size() - 4 + 4095) / 4096);
  for (int pass = 0; pass < 2; ++pass) {
    for (int call = 1; call <= calls_per_pass; ++call) {
      LONGS_EQUAL(MDPTRACK_OK, mdptrack_table_verify_step(&storage, 4096, &result));
      LONGS_EQUAL(call < calls_per_pass ? MDPTRACK_SCRUB_IN_PROGRESS : MDPTRACK_SCRUB_PASS_OK,
                  result);
    }
  }
  copy[copy.size() / 3] = static_cast<uint8_t>(copy[copy.size() / 3] ^ 0x04);
  for (int call = 1; call <= calls_per_pass; ++call) {
    LONGS_EQUAL(MDPTRACK_OK, mdptrack_table_verify_step(&storage, 4096, &result));
  }
  LONGS_EQUAL(MDPTRACK_SCRUB_CORRUPT, result);
  LONGS_EQUAL(MDPTRACK_ERR_NULL, mdptrack_table_verify_step(&storage, 4096, nullptr));
  LONGS_EQUAL(MDPTRACK_ERR_NULL, mdptrack_table_verify_step(nullptr, 4096, &result));
  static mdptrack_tracker never;
  LONGS_EQUAL(MDPTRACK_ERR_NOT_INITIALISED, mdptrack_table_verify_step(&never, 4096, &result));
  LONGS_EQUAL(MDPTRACK_SCRUB_NOT_INITIALISED, result);
  // Re-initialised from the intact table: it starts over and passes.
  copy[copy.size() / 3] = static_cast<uint8_t>(copy[copy.size() / 3] ^ 0x04);
  LONGS_EQUAL(MDPTRACK_OK, mdptrack_tracker_init(&storage, copy.data(), copy.size(),
                                                 MDPTRACK_CONTROLLER_LOOKUP));
  for (int call = 1; call <= calls_per_pass; ++call) {
    LONGS_EQUAL(MDPTRACK_OK, mdptrack_table_verify_step(&storage, 4096, &result));
  }
  LONGS_EQUAL(MDPTRACK_SCRUB_PASS_OK, result);
}
