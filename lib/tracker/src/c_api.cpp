// The C ABI of mdptrack.h over tracker::Tracker, constructed in caller-owned storage.
#include <new>
#include <type_traits>

#include "mdptrack/mdptrack.h"
#include "mdptrack/table/table_scrub.hpp"
#include "mdptrack/tracker/tracker.hpp"

namespace {

using mdptrack::tracker::Tracker;

// What the tracker storage holds: the Tracker. The corridor controller's arena is a
// separate mdptrack_corridor_arena, so the other controllers do not pay for it.
struct Storage {
  Tracker tracker;
  mdptrack::table::TableScrub scrub;  // bound to the tracker's table at init
};
using mdptrack::table::TableStatus;
using mdptrack::tracker::CorridorArena;

static_assert(sizeof(Storage) + 8 <= MDPTRACK_TRACKER_BYTES, "raise MDPTRACK_TRACKER_BYTES");
static_assert(alignof(Storage) <= 8, "mdptrack_tracker storage is 8-byte aligned");
static_assert(sizeof(CorridorArena) <= MDPTRACK_CORRIDOR_ARENA_BYTES,
              "raise MDPTRACK_CORRIDOR_ARENA_BYTES");
static_assert(alignof(CorridorArena) <= 8, "mdptrack_corridor_arena storage is 8-byte aligned");
static_assert(std::is_trivially_destructible_v<CorridorArena>,
              "re-init constructs a new arena over the old one without destroying it");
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
static_assert(MDPTRACK_FLAG_OWN_STATE_INVALID == mdptrack::tracker::kStatusOwnStateInvalid);
static_assert(MDPTRACK_SCRUB_IN_PROGRESS ==
              static_cast<int>(mdptrack::table::ScrubStatus::kInProgress));
static_assert(MDPTRACK_SCRUB_PASS_OK == static_cast<int>(mdptrack::table::ScrubStatus::kPassOk));
static_assert(MDPTRACK_SCRUB_CORRUPT == static_cast<int>(mdptrack::table::ScrubStatus::kCorrupt));
static_assert(MDPTRACK_SCRUB_NOT_INITIALISED ==
              static_cast<int>(mdptrack::table::ScrubStatus::kNotBound));

// The C table codes are MDPTRACK_ERR_TABLE + TableStatus, one for one, first to last.
constexpr bool TableCodeIs(mdptrack_status code, TableStatus status) {
  return code == MDPTRACK_ERR_TABLE + static_cast<int>(status);
}
static_assert(TableCodeIs(MDPTRACK_ERR_TABLE_TOO_SMALL, TableStatus::kTooSmall));
static_assert(TableCodeIs(MDPTRACK_ERR_TABLE_BAD_MAGIC, TableStatus::kBadMagic));
static_assert(TableCodeIs(MDPTRACK_ERR_TABLE_BAD_VERSION, TableStatus::kBadVersion));
static_assert(TableCodeIs(MDPTRACK_ERR_TABLE_BAD_HEADER_SIZE, TableStatus::kBadHeaderSize));
static_assert(TableCodeIs(MDPTRACK_ERR_TABLE_BAD_TOTAL_SIZE, TableStatus::kBadTotalSize));
static_assert(TableCodeIs(MDPTRACK_ERR_TABLE_BAD_HEADER_CRC, TableStatus::kBadHeaderCrc));
static_assert(TableCodeIs(MDPTRACK_ERR_TABLE_BAD_PAYLOAD_CRC, TableStatus::kBadPayloadCrc));
static_assert(TableCodeIs(MDPTRACK_ERR_TABLE_BAD_MODEL, TableStatus::kBadModel));
static_assert(TableCodeIs(MDPTRACK_ERR_TABLE_BAD_MODEL_HASH, TableStatus::kBadModelHash));
static_assert(TableCodeIs(MDPTRACK_ERR_TABLE_FOREIGN_MODEL, TableStatus::kForeignModel));
static_assert(TableCodeIs(MDPTRACK_ERR_TABLE_BAD_GEOMETRY, TableStatus::kBadGeometry));
static_assert(TableCodeIs(MDPTRACK_ERR_TABLE_BAD_SECTION, TableStatus::kBadSection));
static_assert(TableCodeIs(MDPTRACK_ERR_TABLE_BAD_SLICE_MAP, TableStatus::kBadSliceMap));
static_assert(TableCodeIs(MDPTRACK_ERR_TABLE_BAD_ROW_DATA, TableStatus::kBadRowData));
// The last C table code; tests/host/tracker/tracker_capi_test.cpp fails when lib/table gains
// a status past it without a C code.
constexpr auto kLastTableStatus = TableStatus::kBadRowData;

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

// Storage of another size or layout than this library's would be written out of bounds.
// abi_version is the third argument of both inits, where ABI 1 passed the corridor arena's
// address (NULL or 8-byte aligned, so never a valid version): an ABI 1 caller is refused.
bool AbiMatches(uint32_t abi_version, size_t tracker_bytes) {
  return abi_version == MDPTRACK_ABI_VERSION && tracker_bytes == sizeof(mdptrack_tracker);
}

// What init checks before it touches any storage: the table, loaded into a local view, and
// the configuration's own validity.
struct Prepared {
  mdptrack::table::TableView view;
  mdptrack::tracker::TrackerConfig config;
};

mdptrack_status Prepare(const uint8_t* table_blob, size_t table_bytes, int32_t controller,
                        int32_t obs_sigma_mm, Prepared* out) {
  const TableStatus table_status =
      mdptrack::table::Load(std::span<const uint8_t>(table_blob, table_bytes), &out->view);
  if (table_status != TableStatus::kOk) {
    return static_cast<mdptrack_status>(MDPTRACK_ERR_TABLE + static_cast<int>(table_status));
  }
  mdptrack::tracker::TrackerConfig& config = out->config;
  config = mdptrack::tracker::DefaultConfig(out->view.params);
  // The C values equal the ControllerMode values (static_asserts above).
  config.mode = static_cast<mdptrack::tracker::ControllerMode>(controller);
  // A stated sigma: the estimator's start (Validate refuses one outside [100, 100000] mm).
  if (obs_sigma_mm != 0) {
    config.estimator_config.obs_sigma_mm = obs_sigma_mm;
    config.estimator_config.obs_noise_mode = mdptrack::estimate::ObsNoiseMode::kStated;
  }
  // Every refusal is MDPTRACK_ERR_TRACKER_CONFIG, whichever stage refused (InitStatus names
  // it on the C++ side). The stated sigma is the only setting a caller gives; the motion
  // trend is DefaultConfig's, which Tracker::Init accepts in every mode.
  if (mdptrack::estimate::Validate(config.estimator_config) !=
      mdptrack::estimate::ConfigStatus::kOk) {
    return MDPTRACK_ERR_TRACKER_CONFIG;
  }
  return MDPTRACK_OK;
}

// Replaces whatever the storage held by a tracker initialised from `prepared`. What can refuse
// was checked by Prepare before, so a refused re-init leaves a working tracker as it was; only
// a table a controller's engine refuses (e.g. a heading count the rollouts cannot serve) is
// found by Tracker::Init itself, after the old tracker is gone. (A trial Tracker on the stack
// would find that too, but costs 2.2 KiB of stack at init, more than a 4 KiB thread stack can
// spare.)
mdptrack_status Start(mdptrack_tracker* tracker, const Prepared& prepared, CorridorArena* arena) {
  Storage* live = Live(tracker);
  if (live != nullptr) live->~Storage();
  tracker->opaque[kMarkerIndex] = 0;
  auto* object = new (tracker->opaque) Storage();
  tracker->opaque[kMarkerIndex] = kLiveMarker;
  if (object->tracker.Init(prepared.view, prepared.config, arena) !=
      mdptrack::tracker::InitStatus::kOk) {
    return MDPTRACK_ERR_TRACKER_CONFIG;
  }
  object->scrub.Bind(object->tracker.table());
  return MDPTRACK_OK;
}

}  // namespace

extern "C" {

const char* mdptrack_status_str(mdptrack_status status) {
  switch (status) {
    case MDPTRACK_OK:
      return "ok";
    case MDPTRACK_ERR_NULL:
      return "null_pointer";
    case MDPTRACK_ERR_NOT_INITIALISED:
      return "not_initialised";
    case MDPTRACK_ERR_BAD_CONTROLLER:
      return "bad_controller";
    case MDPTRACK_ERR_TRACKER_CONFIG:
      return "tracker_config";
    case MDPTRACK_ERR_BAD_INPUT:
      return "bad_input";
    case MDPTRACK_ERR_ABI:
      return "abi_mismatch";
    case MDPTRACK_ERR_NO_CORRIDOR_ARENA:
      return "no_corridor_arena";
    default:
      break;
  }
  const int table_code = static_cast<int>(status) - MDPTRACK_ERR_TABLE;
  if (table_code > 0 && table_code <= static_cast<int>(kLastTableStatus)) {
    return mdptrack::table::StatusName(static_cast<TableStatus>(table_code));
  }
  return "unknown";
}

mdptrack_status mdptrack_tracker_init_abi(mdptrack_tracker* tracker, size_t tracker_bytes,
                                          uint32_t abi_version, const uint8_t* table_blob,
                                          size_t table_bytes, int32_t controller,
                                          int32_t obs_sigma_mm) {
  if (tracker == nullptr || table_blob == nullptr) return MDPTRACK_ERR_NULL;
  if (!AbiMatches(abi_version, tracker_bytes)) return MDPTRACK_ERR_ABI;
  if (controller < MDPTRACK_CONTROLLER_ONLINE || controller > MDPTRACK_CONTROLLER_ROLLOUT) {
    return MDPTRACK_ERR_BAD_CONTROLLER;
  }
  // The corridor's engine is reached only through mdptrack_tracker_init_corridor_abi, so a
  // program that never calls it links none of the corridor's code.
  if (controller == MDPTRACK_CONTROLLER_CORRIDOR) return MDPTRACK_ERR_NO_CORRIDOR_ARENA;
  Prepared prepared;
  const mdptrack_status status =
      Prepare(table_blob, table_bytes, controller, obs_sigma_mm, &prepared);
  if (status != MDPTRACK_OK) return status;
  return Start(tracker, prepared, nullptr);
}

mdptrack_status mdptrack_tracker_init_corridor_abi(mdptrack_tracker* tracker, size_t tracker_bytes,
                                                   uint32_t abi_version,
                                                   mdptrack_corridor_arena* corridor_arena,
                                                   size_t corridor_arena_bytes,
                                                   const uint8_t* table_blob, size_t table_bytes,
                                                   int32_t obs_sigma_mm) {
  if (tracker == nullptr || table_blob == nullptr) return MDPTRACK_ERR_NULL;
  if (!AbiMatches(abi_version, tracker_bytes) ||
      corridor_arena_bytes != sizeof(mdptrack_corridor_arena)) {
    return MDPTRACK_ERR_ABI;
  }
  if (corridor_arena == nullptr) return MDPTRACK_ERR_NO_CORRIDOR_ARENA;
  Prepared prepared;
  const mdptrack_status status =
      Prepare(table_blob, table_bytes, MDPTRACK_CONTROLLER_CORRIDOR, obs_sigma_mm, &prepared);
  if (status != MDPTRACK_OK) return status;
  return Start(tracker, prepared, new (corridor_arena->opaque) CorridorArena());
}

mdptrack_status mdptrack_table_verify_step(mdptrack_tracker* tracker, uint32_t max_bytes,
                                           mdptrack_scrub* result) {
  if (tracker == nullptr || result == nullptr) return MDPTRACK_ERR_NULL;
  Storage* live = Live(tracker);
  if (live == nullptr || !live->tracker.initialised()) {
    *result = MDPTRACK_SCRUB_NOT_INITIALISED;
    return MDPTRACK_ERR_NOT_INITIALISED;
  }
  // The C values equal the ScrubStatus values (static_asserts above).
  *result = static_cast<mdptrack_scrub>(live->scrub.Step(max_bytes));
  return MDPTRACK_OK;
}

mdptrack_status mdptrack_tracker_update(mdptrack_tracker* tracker, uint64_t time_us,
                                        const mdptrack_observation* observation,
                                        const mdptrack_own_state* own, const mdptrack_wind* wind,
                                        mdptrack_command* command) {
  if (command == nullptr) return MDPTRACK_ERR_NULL;
  if (own == nullptr) {
    HoldHeading(command, MDPTRACK_FLAG_OWN_STATE_INVALID);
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
    HoldHeading(command, MDPTRACK_FLAG_OWN_STATE_INVALID);
    return MDPTRACK_ERR_NULL;
  }
  using mdptrack::estimate::MmFromMetres;
  using mdptrack::estimate::ObservationStatus;
  const auto x = MmFromMetres(own->x_m);
  const auto y = MmFromMetres(own->y_m);
  // MmFromMetres gives value * 1000: milliradians for the heading, which wraps (|h| < 1e6 rad).
  const auto heading_mrad = MmFromMetres(own->heading_rad);
  constexpr int32_t kMaxHeadingMrad = 1000000000 / 16;  // 62 500 rad, either sign
  if (x.status != ObservationStatus::kOk || y.status != ObservationStatus::kOk ||
      heading_mrad.status != ObservationStatus::kOk || heading_mrad.mm > kMaxHeadingMrad ||
      heading_mrad.mm < -kMaxHeadingMrad) {
    HoldHeading(command, MDPTRACK_FLAG_OWN_STATE_INVALID);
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
