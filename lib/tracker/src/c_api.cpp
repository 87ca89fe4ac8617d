// The C ABI of mdptrack.h over tracker::Tracker, constructed in caller-owned storage.
#include <new>

#include "mdptrack/mdptrack.h"
#include "mdptrack/tracker/tracker.hpp"

namespace {

using mdptrack::tracker::Tracker;

// What the opaque storage holds: the Tracker and, for MDPTRACK_CONTROLLER_CORRIDOR, its
// corridor arena (the C ABI keeps every controller available in one fixed size).
struct Storage {
  Tracker tracker;
  mdptrack::tracker::CorridorArena corridor;
};

static_assert(sizeof(Storage) <= MDPTRACK_TRACKER_BYTES, "raise MDPTRACK_TRACKER_BYTES");
static_assert(alignof(Storage) <= 8, "mdptrack_tracker storage is 8-byte aligned");
static_assert(MDPTRACK_FLAG_OUTSIDE_GRID == mdptrack::tracker::kStatusOutsideGrid);
static_assert(MDPTRACK_FLAG_REFINE_FALLBACK == mdptrack::tracker::kStatusRefineFallback);
static_assert(MDPTRACK_CONTROLLER_ONLINE ==
              static_cast<int>(mdptrack::tracker::ControllerMode::kOnline));
static_assert(MDPTRACK_CONTROLLER_LOOKUP ==
              static_cast<int>(mdptrack::tracker::ControllerMode::kLookup));
static_assert(MDPTRACK_CONTROLLER_CORRIDOR ==
              static_cast<int>(mdptrack::tracker::ControllerMode::kCorridor));
static_assert(MDPTRACK_CONTROLLER_ROLLOUT ==
              static_cast<int>(mdptrack::tracker::ControllerMode::kRollout));
static_assert(MDPTRACK_FLAG_NOT_INITIALISED == mdptrack::tracker::kStatusNotInitialised);
static_assert(MDPTRACK_FLAG_NO_TARGET == mdptrack::tracker::kStatusNoTarget);
static_assert(MDPTRACK_FLAG_NO_OBSERVATION == mdptrack::tracker::kStatusNoObservation);
static_assert(MDPTRACK_FLAG_OBSERVATION_INVALID == mdptrack::tracker::kStatusObservationInvalid);
static_assert(MDPTRACK_FLAG_OBSERVATION_REJECTED == mdptrack::tracker::kStatusObservationRejected);
static_assert(MDPTRACK_FLAG_ESTIMATE_STALE == mdptrack::tracker::kStatusEstimateStale);
static_assert(MDPTRACK_FLAG_COURSE_HELD == mdptrack::tracker::kStatusCourseHeld);
static_assert(MDPTRACK_FLAG_SPEED_CLAMPED == mdptrack::tracker::kStatusSpeedClamped);
static_assert(MDPTRACK_FLAG_BETWEEN_DECISIONS == mdptrack::tracker::kStatusBetweenDecisions);
static_assert(MDPTRACK_FLAG_GAP_PREDICTED == mdptrack::tracker::kStatusGapPredicted);
static_assert(MDPTRACK_FLAG_TIME_NOT_INCREASING == mdptrack::tracker::kStatusTimeNotIncreasing);
static_assert(MDPTRACK_FLAG_TARGET_LOST == mdptrack::tracker::kStatusTargetLost);
static_assert(MDPTRACK_FLAG_ABOVE_TABLE_SPEED == mdptrack::tracker::kStatusAboveTableSpeed);
static_assert(MDPTRACK_FLAG_WIND_INVALID == mdptrack::tracker::kStatusWindInvalid);

// A tracker is live once init has constructed it; the marker word sits after the object.
constexpr uint64_t kLiveMarker = 0x4d44505454524b52ULL;  // "MDPTTRKR"
constexpr size_t kMarkerIndex = (sizeof(Storage) + 7U) / 8U;
static_assert(kMarkerIndex < MDPTRACK_TRACKER_BYTES / 8, "no room for the live marker");

Storage* Live(mdptrack_tracker* t) {
  if (t == nullptr || t->opaque[kMarkerIndex] != kLiveMarker) return nullptr;
  return std::launder(reinterpret_cast<Storage*>(t->opaque));
}

void HoldHeading(mdptrack_command* command, uint32_t flags) {
  *command = mdptrack_command{};
  command->status_flags = flags;
}

void ToC(const mdptrack::tracker::Command& in, mdptrack_command* out) {
  out->action_steps = in.action_steps;
  out->heading_change_q16 = in.heading_change_rad.raw();
  out->turn_rate_q16 = in.turn_rate_rad_s.raw();
  out->bank_angle_q16 = in.bank_angle_rad.raw();
  out->status_flags = in.status;
  out->source = static_cast<uint32_t>(in.source);
  out->heading_setpoint_q16 = in.heading_setpoint.ToRadQ16().raw();
  out->lateral_accel_q16 = in.lateral_accel_m_s2.raw();
}

}  // namespace

extern "C" {

mdptrack_status mdptrack_tracker_init(mdptrack_tracker* tracker, const uint8_t* table_blob,
                                      size_t table_bytes, int32_t controller) {
  if (tracker == nullptr || table_blob == nullptr) return MDPTRACK_ERR_NULL;
  if (controller < MDPTRACK_CONTROLLER_ONLINE || controller > MDPTRACK_CONTROLLER_ROLLOUT) {
    return MDPTRACK_ERR_BAD_CONTROLLER;
  }
  Storage* live = Live(tracker);
  if (live != nullptr) live->~Storage();
  tracker->opaque[kMarkerIndex] = 0;
  mdptrack::table::TableView view;
  const mdptrack::table::TableStatus table_status =
      mdptrack::table::Load(std::span<const uint8_t>(table_blob, table_bytes), &view);
  if (table_status != mdptrack::table::TableStatus::kOk) {
    return static_cast<mdptrack_status>(MDPTRACK_ERR_TABLE + static_cast<int>(table_status));
  }
  auto* object = new (tracker->opaque) Storage();
  tracker->opaque[kMarkerIndex] = kLiveMarker;
  mdptrack::tracker::TrackerConfig config = mdptrack::tracker::DefaultConfig(view.params);
  // The C values equal the ControllerMode values (static_asserts above).
  config.mode = static_cast<mdptrack::tracker::ControllerMode>(controller);
  // Every refusal is MDPTRACK_ERR_TRACKER_CONFIG, whichever stage refused (InitStatus names
  // it on the C++ side): with the default config only the table's model can be refused.
  if (object->tracker.Init(view, config, &object->corridor) != mdptrack::tracker::InitStatus::kOk) {
    return MDPTRACK_ERR_TRACKER_CONFIG;
  }
  return MDPTRACK_OK;
}

mdptrack_status mdptrack_tracker_update(mdptrack_tracker* tracker, uint64_t time_us,
                                        const mdptrack_observation* observation,
                                        const mdptrack_own_state* own, const mdptrack_wind* wind,
                                        mdptrack_command* command) {
  if (command == nullptr) return MDPTRACK_ERR_NULL;
  if (own == nullptr || tracker == nullptr) {
    HoldHeading(command, MDPTRACK_FLAG_NOT_INITIALISED);
    return MDPTRACK_ERR_NULL;
  }
  Storage* live = Live(tracker);
  if (live == nullptr || !live->tracker.initialised()) {
    HoldHeading(command, MDPTRACK_FLAG_NOT_INITIALISED);
    return MDPTRACK_ERR_NOT_INITIALISED;
  }
  mdptrack::tracker::UpdateInput input;
  input.time_us = time_us;
  input.own = {own->x_mm, own->y_mm,
               mdptrack::fixed::Angle::FromRadQ16(mdptrack::fixed::Q16::FromRaw(own->heading_q16))};
  mdptrack::estimate::Observation obs{};
  if (observation != nullptr) {
    obs = {observation->x_mm, observation->y_mm, observation->sigma_mm};
    input.observation = &obs;
  }
  mdptrack::tracker::Wind air{};
  if (wind != nullptr) {
    air = {wind->x_mm_s, wind->y_mm_s};
    input.wind = &air;
  }
  ToC(live->tracker.Update(input), command);
  return MDPTRACK_OK;
}

mdptrack_status mdptrack_tracker_update_f(mdptrack_tracker* tracker, uint64_t time_us,
                                          const mdptrack_observation_f* observation,
                                          const mdptrack_own_state_f* own,
                                          const mdptrack_wind_f* wind, mdptrack_command* command) {
  if (command == nullptr) return MDPTRACK_ERR_NULL;
  if (own == nullptr) {
    HoldHeading(command, MDPTRACK_FLAG_NOT_INITIALISED);
    return MDPTRACK_ERR_NULL;
  }
  using mdptrack::estimate::MmFromMetres;
  using mdptrack::estimate::ObservationStatus;
  const auto x = MmFromMetres(own->x_m);
  const auto y = MmFromMetres(own->y_m);
  // MmFromMetres gives value * 1000: milliradians for the heading, which wraps (|h| < 1e6 rad).
  const auto heading_mrad = MmFromMetres(own->heading_rad);
  if (x.status != ObservationStatus::kOk || y.status != ObservationStatus::kOk ||
      heading_mrad.status != ObservationStatus::kOk || heading_mrad.mm > 1000000000 / 16) {
    HoldHeading(command, 0);
    return MDPTRACK_ERR_BAD_INPUT;
  }
  // Reduce the heading into (-2 pi, 2 pi) milliradians before Q16 so it cannot saturate.
  const int64_t two_pi_mrad_scaled = 6283185307LL;  // 2 pi in 1e-9 rad
  const int64_t heading_nrad = (int64_t{heading_mrad.mm} * 1000000) % two_pi_mrad_scaled;
  const auto heading_q16 =
      static_cast<int32_t>(mdptrack::fixed::RoundDiv(heading_nrad * 65536, 1000000000));
  const mdptrack_own_state own_mm{x.mm, y.mm, heading_q16};
  uint32_t flags = 0;
  mdptrack_wind wind_mm{};
  const mdptrack_wind* wind_ptr = nullptr;
  if (wind != nullptr) {
    // MmFromMetres gives m/s * 1000 = mm/s; the Tracker checks the range.
    const auto wx = MmFromMetres(wind->x_m_s);
    const auto wy = MmFromMetres(wind->y_m_s);
    if (wx.status == ObservationStatus::kOk && wy.status == ObservationStatus::kOk) {
      wind_mm = {wx.mm, wy.mm};
      wind_ptr = &wind_mm;
    } else {
      flags |= MDPTRACK_FLAG_WIND_INVALID;
    }
  }
  mdptrack_observation obs{};
  const mdptrack_observation* obs_ptr = nullptr;
  if (observation != nullptr) {
    const auto ox = MmFromMetres(observation->x_m);
    const auto oy = MmFromMetres(observation->y_m);
    const auto sigma = MmFromMetres(observation->sigma_m);
    if (ox.status == ObservationStatus::kOk && oy.status == ObservationStatus::kOk &&
        sigma.status == ObservationStatus::kOk && sigma.mm >= 0) {
      obs = {ox.mm, oy.mm, sigma.mm};
      obs_ptr = &obs;
    } else {
      flags |= MDPTRACK_FLAG_OBSERVATION_INVALID;
    }
  }
  const mdptrack_status status =
      mdptrack_tracker_update(tracker, time_us, obs_ptr, &own_mm, wind_ptr, command);
  command->status_flags |= flags;
  return status;
}

}  // extern "C"
