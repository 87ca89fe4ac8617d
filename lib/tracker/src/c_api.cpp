// The C ABI of mdptrack.h over tracker::Tracker, constructed in caller-owned storage.
#include <new>
#include <type_traits>

#include "mdptrack/mdptrack.h"
#include "mdptrack/tracker/tracker.hpp"

namespace {

using mdptrack::tracker::Tracker;

// What the tracker storage holds: the Tracker. The corridor controller's arena is a
// separate mdptrack_corridor_arena, so the other controllers do not pay for it.
struct Storage {
  Tracker tracker;
};
using mdptrack::tracker::CorridorArena;
using mdptrack::table::TableStatus;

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
                                          mdptrack_corridor_arena* corridor_arena,
                                          size_t corridor_arena_bytes, uint32_t abi_version,
                                          const uint8_t* table_blob, size_t table_bytes,
                                          int32_t controller) {
  if (tracker == nullptr || table_blob == nullptr) return MDPTRACK_ERR_NULL;
  // Storage of another size or layout than this library's would be written out of bounds.
  if (abi_version != MDPTRACK_ABI_VERSION || tracker_bytes != sizeof(mdptrack_tracker) ||
      (corridor_arena != nullptr && corridor_arena_bytes != sizeof(mdptrack_corridor_arena))) {
    return MDPTRACK_ERR_ABI;
  }
  if (controller < MDPTRACK_CONTROLLER_ONLINE || controller > MDPTRACK_CONTROLLER_ROLLOUT) {
    return MDPTRACK_ERR_BAD_CONTROLLER;
  }
  if (controller == MDPTRACK_CONTROLLER_CORRIDOR && corridor_arena == nullptr) {
    return MDPTRACK_ERR_NO_CORRIDOR_ARENA;
  }
  Storage* live = Live(tracker);
  if (live != nullptr) live->~Storage();
  tracker->opaque[kMarkerIndex] = 0;
  mdptrack::table::TableView view;
  const TableStatus table_status =
      mdptrack::table::Load(std::span<const uint8_t>(table_blob, table_bytes), &view);
  if (table_status != TableStatus::kOk) {
    return static_cast<mdptrack_status>(MDPTRACK_ERR_TABLE + static_cast<int>(table_status));
  }
  auto* object = new (tracker->opaque) Storage();
  tracker->opaque[kMarkerIndex] = kLiveMarker;
  CorridorArena* arena = nullptr;
  if (controller == MDPTRACK_CONTROLLER_CORRIDOR) arena = new (corridor_arena->opaque) CorridorArena();
  mdptrack::tracker::TrackerConfig config = mdptrack::tracker::DefaultConfig(view.params);
  // The C values equal the ControllerMode values (static_asserts above).
  config.mode = static_cast<mdptrack::tracker::ControllerMode>(controller);
  // Every refusal is MDPTRACK_ERR_TRACKER_CONFIG, whichever stage refused (InitStatus names
  // it on the C++ side): with the default config only the table's model can be refused.
  if (object->tracker.Init(view, config, arena) != mdptrack::tracker::InitStatus::kOk) {
    return MDPTRACK_ERR_TRACKER_CONFIG;
  }
  return MDPTRACK_OK;
}

mdptrack_status mdptrack_tracker_update(mdptrack_tracker* tracker,
                                        const mdptrack_observation* observation,
                                        const mdptrack_own_state* own, mdptrack_command* command) {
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
  const mdptrack::tracker::OwnState own_state{
      own->x_mm, own->y_mm,
      mdptrack::fixed::Angle::FromRadQ16(mdptrack::fixed::Q16::FromRaw(own->heading_q16))};
  mdptrack::estimate::Observation obs{};
  const mdptrack::estimate::Observation* obs_ptr = nullptr;
  if (observation != nullptr) {
    obs = {observation->x_mm, observation->y_mm};
    obs_ptr = &obs;
  }
  ToC(live->tracker.Update(obs_ptr, own_state), command);
  return MDPTRACK_OK;
}

mdptrack_status mdptrack_tracker_update_f(mdptrack_tracker* tracker, int has_observation,
                                          float obs_x_m, float obs_y_m, float uav_x_m,
                                          float uav_y_m, float uav_heading_rad,
                                          mdptrack_command* command) {
  if (command == nullptr) return MDPTRACK_ERR_NULL;
  using mdptrack::estimate::MmFromMetres;
  using mdptrack::estimate::ObservationStatus;
  const auto x = MmFromMetres(uav_x_m);
  const auto y = MmFromMetres(uav_y_m);
  // MmFromMetres gives value * 1000: milliradians for the heading, which wraps (|h| < 1e6 rad).
  const auto heading_mrad = MmFromMetres(uav_heading_rad);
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
  const mdptrack_own_state own{x.mm, y.mm, heading_q16};
  if (has_observation == 0) return mdptrack_tracker_update(tracker, nullptr, &own, command);
  const auto ox = MmFromMetres(obs_x_m);
  const auto oy = MmFromMetres(obs_y_m);
  if (ox.status != ObservationStatus::kOk || oy.status != ObservationStatus::kOk) {
    const mdptrack_status status = mdptrack_tracker_update(tracker, nullptr, &own, command);
    command->status_flags |= MDPTRACK_FLAG_OBSERVATION_INVALID;
    return status;
  }
  const mdptrack_observation obs{ox.mm, oy.mm};
  return mdptrack_tracker_update(tracker, &obs, &own, command);
}

}  // extern "C"
