/* mdptrack C ABI: the Tracker for C firmware.
 *
 * Storage: the caller owns it (static, no heap). One mdptrack_tracker per tracked target,
 * e.g. `static mdptrack_tracker tracker;` (MDPTRACK_TRACKER_BYTES of RAM); the corridor
 * controller also needs one mdptrack_corridor_arena (MDPTRACK_CORRIDOR_ARENA_BYTES) and its
 * own init, mdptrack_tracker_init_corridor(); no other controller pays for either, in RAM or
 * in flash. The table blob passed to init (normally the flash-resident Table I set,
 * mdptrack/tables/table1.h) and the arena must stay valid and unmoved while the tracker is
 * used.
 *
 * Calls: init once, then mdptrack_tracker_update() at any rate with a monotonic time_us, from
 * a task or the main loop, never from a fast ISR: the worst update is over a million instructions
 * (README.md, "Memory and time"). It decides once per decision step (ModelParams::step_ms,
 * 1 s for Table I; the first call decides), fuses the fixes of calls in between and returns
 * the command in force for them (FLAG_BETWEEN_DECISIONS), predicts across gaps
 * (FLAG_GAP_PREDICTED), ignores a time not after the previous one (FLAG_TIME_NOT_INCREASING),
 * and loiters after 10 s without a fix (FLAG_TARGET_LOST). A target faster through the air
 * than the table's top speed (20 m/s for the default set table_wind, the airspeed + 8 m/s;
 * 12 m/s for Table I) is chased
 * (FLAG_ABOVE_TABLE_SPEED, source 5): the UAV turns toward the target's position predicted
 * tau = range / airspeed ahead (at most 60 s) with its velocity relative to the air mass.
 *
 * Threads and interrupts: the library has no global or static mutable state and calls no
 * OS, so different trackers may be used from different threads or interrupt priorities at
 * the same time. One tracker (and its arena) belongs to one context: calls on the same
 * tracker must not overlap (not reentrant per tracker; no locking inside).
 *
 * Units: positions in millimetres (int32, world frame: any right-handed x/y ground frame the
 * autopilot uses, e.g. local east/north), velocities in mm/s, angles in radians Q16.16
 * (int32, value * 65536), counter-clockwise from world +x, times in microseconds. The *_f
 * variants take float metres, m/s and radians and check them (NaN, inf, out of range)
 * without floating-point arithmetic.
 * Frame: ENU. x east, y north; headings counter-clockwise from +x (east); a left turn is
 * positive (heading change, turn rate, lateral acceleration, bank angle left wing down).
 * From NED (PX4, ArduPilot: x north, y east, yaw clockwise from north, right turn positive):
 * x = east, y = north, heading = pi/2 - yaw; back: yaw setpoint = pi/2 - heading setpoint,
 * yaw rate = -turn rate, lateral acceleration (right positive) = -lateral_accel, roll = -bank.
 * Example: north 100 m, east 200 m, yaw 30 deg -> x 200000, y 100000, heading 60 deg; a
 * command with heading_setpoint 65.625 deg and turn_rate +0.0982 rad/s is, in NED, yaw
 * setpoint 24.375 deg and yaw rate -0.0982 rad/s. (C++: mdptrack/tracker/ned.hpp.)
 * Every function returns an mdptrack_status; MDPTRACK_OK is 0; mdptrack_status_str() names it.
 */
#ifndef MDPTRACK_MDPTRACK_H_
#define MDPTRACK_MDPTRACK_H_

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* The library release (the CMake package version is the same number). */
#define MDPTRACK_VERSION_MAJOR 0
#define MDPTRACK_VERSION_MINOR 2
#define MDPTRACK_VERSION_PATCH 0
/* The binary interface of this header: the storage sizes, the struct layouts and the meaning
 * of the enum values. Raised whenever any of them changes; init refuses a caller compiled
 * against another value (MDPTRACK_ERR_ABI). */
#define MDPTRACK_ABI_VERSION 2

/* Bytes of opaque storage for one tracker, any controller but the corridor's arena; checked
 * against the C++ object at compile time (it is about 2 KB; the rest is headroom). */
#define MDPTRACK_TRACKER_BYTES 2560
/* Bytes of the arena the corridor controller (MDPTRACK_CONTROLLER_CORRIDOR) needs beside its
 * tracker; checked against the C++ arena at compile time. */
#define MDPTRACK_CORRIDOR_ARENA_BYTES 30720

typedef struct mdptrack_tracker {
  uint64_t opaque[MDPTRACK_TRACKER_BYTES / 8]; /* 8-byte aligned in C and C++ */
} mdptrack_tracker;

typedef struct mdptrack_corridor_arena {
  uint64_t opaque[MDPTRACK_CORRIDOR_ARENA_BYTES / 8]; /* 8-byte aligned in C and C++ */
} mdptrack_corridor_arena;

typedef enum mdptrack_status {
  MDPTRACK_OK = 0,
  MDPTRACK_ERR_NULL = 1,              /* a required pointer was NULL */
  MDPTRACK_ERR_NOT_INITIALISED = 2,   /* update before a successful init */
  MDPTRACK_ERR_BAD_CONTROLLER = 3,    /* unknown mdptrack_controller value */
  MDPTRACK_ERR_TRACKER_CONFIG = 4,    /* the Tracker refused its configuration */
  MDPTRACK_ERR_BAD_INPUT = 5,         /* own state NaN, inf or out of range: heading held */
  MDPTRACK_ERR_ABI = 6,               /* caller built against another MDPTRACK_ABI_VERSION or
                                         storage size than the library */
  MDPTRACK_ERR_NO_CORRIDOR_ARENA = 7, /* corridor controller without an arena (or through
                                         mdptrack_tracker_init_abi, which takes none) */
  /* The table blob was refused: MDPTRACK_ERR_TABLE + the lib/table TableStatus code. */
  MDPTRACK_ERR_TABLE = 64,
  MDPTRACK_ERR_TABLE_TOO_SMALL = 65,       /* shorter than the header */
  MDPTRACK_ERR_TABLE_BAD_MAGIC = 66,       /* not a table ("MDPT" missing) */
  MDPTRACK_ERR_TABLE_BAD_VERSION = 67,     /* another table format version */
  MDPTRACK_ERR_TABLE_BAD_HEADER_SIZE = 68, /* header size field wrong */
  MDPTRACK_ERR_TABLE_BAD_TOTAL_SIZE = 69,  /* size differs from table_bytes (truncated) */
  MDPTRACK_ERR_TABLE_BAD_HEADER_CRC = 70,  /* header CRC-32 mismatch */
  MDPTRACK_ERR_TABLE_BAD_PAYLOAD_CRC = 71, /* payload CRC-32 mismatch (corrupt flash) */
  MDPTRACK_ERR_TABLE_BAD_MODEL = 72,       /* embedded model parameters invalid */
  MDPTRACK_ERR_TABLE_BAD_MODEL_HASH = 73,  /* stored hash is not the embedded model's */
  MDPTRACK_ERR_TABLE_FOREIGN_MODEL = 74,   /* a valid table of another model */
  MDPTRACK_ERR_TABLE_BAD_GEOMETRY = 75,    /* geometry disagrees with the model */
  MDPTRACK_ERR_TABLE_BAD_SECTION = 76,     /* a section offset or size out of range */
  MDPTRACK_ERR_TABLE_BAD_SLICE_MAP = 77,   /* a row bitmap or slice offset invalid */
  MDPTRACK_ERR_TABLE_BAD_ROW_DATA = 78     /* a run count, run start or action invalid */
} mdptrack_status;

/* A short constant name of a status: "ok", "null_pointer", "abi_mismatch", ...; a table
 * refusal is named by the table loader ("bad_payload_crc", "foreign_model", ...); "unknown"
 * for a value that is not an mdptrack_status. Never NULL, static storage. */
const char* mdptrack_status_str(mdptrack_status status);

typedef enum mdptrack_controller {
  MDPTRACK_CONTROLLER_ONLINE = 0,   /* lookup refined online (default): accel-aware rollouts */
  MDPTRACK_CONTROLLER_LOOKUP = 1,   /* table lookup only */
  MDPTRACK_CONTROLLER_CORRIDOR = 2, /* always the fine-grid corridor (paper Sec. III-B); needs
                                       an mdptrack_corridor_arena */
  MDPTRACK_CONTROLLER_ROLLOUT = 3   /* rollouts at constant target speed (paper's model) */
} mdptrack_controller;

typedef struct mdptrack_observation {
  int32_t x_mm;     /* target position, world frame, mm; any int32 (about +-2147 km) */
  int32_t y_mm;     /* target position, world frame, mm; any int32 */
  int32_t sigma_mm; /* the fix's 1-sigma error per axis, mm, >= 0; 0 = unknown (the
                       configured sigma) */
} mdptrack_observation;

typedef struct mdptrack_own_state {
  int32_t x_mm; /* UAV position, world frame, mm; any int32 */
  int32_t y_mm; /* UAV position, world frame, mm; any int32 */
  /* heading through the air (yaw), rad Q16, CCW from world +x, any int32 (wrapped); in still
   * air the course over ground */
  int32_t heading_q16;
} mdptrack_own_state;

typedef struct mdptrack_wind {
  int32_t x_mm_s; /* the air mass's velocity over the ground, world frame, mm/s,
                     |x_mm_s| <= 100000 (else ignored: WIND_INVALID) */
  int32_t y_mm_s; /* the same along world y */
} mdptrack_wind;

/* The same three in float metres, m/s and radians (checked without float arithmetic). */
typedef struct mdptrack_observation_f {
  float x_m;     /* target position, world frame, m; |x_m| < 2147483 (the int32 mm range) */
  float y_m;     /* the same along world y */
  float sigma_m; /* 1-sigma error per axis, m, >= 0; 0 = unknown */
} mdptrack_observation_f;

typedef struct mdptrack_own_state_f {
  float x_m;         /* UAV position, world frame, m; |x_m| <= 1e6 */
  float y_m;         /* the same along world y */
  float heading_rad; /* heading through the air, rad, CCW from world +x; |.| <= 62500 */
} mdptrack_own_state_f;

typedef struct mdptrack_wind_f {
  float x_m_s; /* air mass velocity over the ground, world frame, m/s; |.| <= 100 */
  float y_m_s; /* the same along world y */
} mdptrack_wind_f;

typedef struct mdptrack_command {
  int32_t action_steps;       /* heading change over the step, in heading steps of
                                 2 pi / heading_count, CCW positive; Table I: -2..2 */
  int32_t heading_change_q16; /* the same as an angle, rad Q16, CCW positive */
  int32_t turn_rate_q16;      /* constant turn rate over the step, rad/s Q16, CCW positive */
  int32_t bank_angle_q16;     /* coordinated-turn bank, rad Q16, positive for a left turn */
  uint32_t status_flags;      /* MDPTRACK_FLAG_* bits */
  uint32_t source;            /* 0 hold heading, 1 lookup, 2 refine, 3 turn toward target, 4 loiter,
                                 5 chase (above the table's top speed) */
  /* heading through the air to reach by the end of the step, rad Q16 in [-pi, pi), CCW from
   * world +x: the own heading of the decision plus the heading change */
  int32_t heading_setpoint_q16;
  int32_t lateral_accel_q16; /* lateral acceleration, m/s^2 Q16, airspeed * turn rate,
                                positive to the left */
} mdptrack_command;

/* Bits of mdptrack_command.status_flags (the same as mdptrack::tracker::StatusFlag). */
#define MDPTRACK_FLAG_NOT_INITIALISED 0x0001u
#define MDPTRACK_FLAG_NO_TARGET 0x0002u
#define MDPTRACK_FLAG_NO_OBSERVATION 0x0004u
#define MDPTRACK_FLAG_OBSERVATION_INVALID 0x0008u
#define MDPTRACK_FLAG_OBSERVATION_REJECTED 0x0010u
#define MDPTRACK_FLAG_ESTIMATE_STALE 0x0020u
#define MDPTRACK_FLAG_COURSE_HELD 0x0040u
#define MDPTRACK_FLAG_SPEED_CLAMPED 0x0080u
#define MDPTRACK_FLAG_OUTSIDE_GRID 0x0100u
#define MDPTRACK_FLAG_REFINE_FALLBACK 0x0200u
#define MDPTRACK_FLAG_BETWEEN_DECISIONS 0x0400u   /* command in force returned */
#define MDPTRACK_FLAG_GAP_PREDICTED 0x0800u       /* more than one step since the last call */
#define MDPTRACK_FLAG_TIME_NOT_INCREASING 0x1000u /* repeated or backward time_us: ignored */
#define MDPTRACK_FLAG_TARGET_LOST 0x2000u         /* no fix for too long: loitering */
#define MDPTRACK_FLAG_ABOVE_TABLE_SPEED 0x4000u   /* relative speed above the table: chasing */
#define MDPTRACK_FLAG_WIND_INVALID 0x8000u        /* wind out of range or not finite: ignored */
#define MDPTRACK_FLAG_OWN_STATE_INVALID 0x10000u  /* own state NULL, NaN, inf or out of range */

/* Validates the table blob (magic, version, geometry, offsets, CRC) and initialises the
 * tracker with the default configuration for the table's model. Call it through the macros
 * below, which pass the caller's storage sizes and MDPTRACK_ABI_VERSION:
 *   tracker              storage to construct the tracker in (re-init is allowed)
 *   tracker_bytes        sizeof(mdptrack_tracker) as the caller compiled it
 *   abi_version          MDPTRACK_ABI_VERSION as the caller compiled it
 *   table_blob, table_bytes  the packed table (flash); refusals are MDPTRACK_ERR_TABLE_*
 *   controller           MDPTRACK_CONTROLLER_ONLINE, _LOOKUP or _ROLLOUT (another value:
 *                        MDPTRACK_ERR_BAD_CONTROLLER; _CORRIDOR: MDPTRACK_ERR_NO_CORRIDOR_ARENA,
 *                        its init is mdptrack_tracker_init_corridor_abi)
 *   obs_sigma_mm         the sensor's 1-sigma position error per axis in [100, 100000] mm,
 *                        when it is known (the estimator starts from it and still follows a
 *                        wrong one), or 0 = unknown (the noise is learned from a 2.236 m
 *                        prior); another value is MDPTRACK_ERR_TRACKER_CONFIG
 * Errors, checked in this order: MDPTRACK_ERR_NULL (tracker or blob), MDPTRACK_ERR_ABI,
 * MDPTRACK_ERR_BAD_CONTROLLER, MDPTRACK_ERR_NO_CORRIDOR_ARENA, MDPTRACK_ERR_TABLE_*,
 * MDPTRACK_ERR_TRACKER_CONFIG. Every refusal leaves the storage untouched, so a tracker that
 * was working keeps working as it was (a storage of another size is never written); the one
 * exception is a valid table the controller's engine refuses (e.g. a heading count the
 * rollouts cannot serve: MDPTRACK_ERR_TRACKER_CONFIG), which leaves the tracker not
 * initialised. */
mdptrack_status mdptrack_tracker_init_abi(mdptrack_tracker* tracker, size_t tracker_bytes,
                                          uint32_t abi_version, const uint8_t* table_blob,
                                          size_t table_bytes, int32_t controller,
                                          int32_t obs_sigma_mm);

/* The same for the corridor controller, with its arena; a separate function so that a
 * program that never calls it links none of the corridor's code (about 11 KB of flash):
 *   corridor_arena       the arena (MDPTRACK_ERR_NO_CORRIDOR_ARENA when NULL), valid and used
 *                        by this tracker alone for as long as the tracker is used
 *   corridor_arena_bytes sizeof(mdptrack_corridor_arena) as the caller compiled it
 * the other arguments as above. Errors, checked in this order: MDPTRACK_ERR_NULL (tracker or
 * blob), MDPTRACK_ERR_ABI (also for another corridor_arena_bytes),
 * MDPTRACK_ERR_NO_CORRIDOR_ARENA, MDPTRACK_ERR_TABLE_*, MDPTRACK_ERR_TRACKER_CONFIG; a refusal
 * leaves the tracker and the arena untouched, but for a valid table the corridor refuses. */
mdptrack_status mdptrack_tracker_init_corridor_abi(mdptrack_tracker* tracker, size_t tracker_bytes,
                                                   uint32_t abi_version,
                                                   mdptrack_corridor_arena* corridor_arena,
                                                   size_t corridor_arena_bytes,
                                                   const uint8_t* table_blob, size_t table_bytes,
                                                   int32_t obs_sigma_mm);

/* Online, lookup and rollout controllers (no arena); the observation noise is learned. */
#define mdptrack_tracker_init(tracker, table_blob, table_bytes, controller)            \
  mdptrack_tracker_init_abi((tracker), sizeof(mdptrack_tracker), MDPTRACK_ABI_VERSION, \
                            (table_blob), (table_bytes), (controller), 0)

/* The same for a sensor whose position noise is known (obs_sigma_mm as above). */
#define mdptrack_tracker_init_sensor(tracker, table_blob, table_bytes, controller, obs_sigma_mm) \
  mdptrack_tracker_init_abi((tracker), sizeof(mdptrack_tracker), MDPTRACK_ABI_VERSION,           \
                            (table_blob), (table_bytes), (controller), (obs_sigma_mm))

/* The corridor controller, with its arena; the observation noise is learned. */
#define mdptrack_tracker_init_corridor(tracker, corridor_arena, table_blob, table_bytes)        \
  mdptrack_tracker_init_corridor_abi((tracker), sizeof(mdptrack_tracker), MDPTRACK_ABI_VERSION, \
                                     (corridor_arena), sizeof(mdptrack_corridor_arena),         \
                                     (table_blob), (table_bytes), 0)

/* One call at time_us (monotonic microseconds). observation may be NULL (no fix in this
 * call), wind may be NULL (still air). On MDPTRACK_OK, *command holds the command; on an
 * error *command is a defined hold-heading command. Errors: command NULL: MDPTRACK_ERR_NULL
 * (nothing written); own NULL: MDPTRACK_ERR_NULL with FLAG_OWN_STATE_INVALID; tracker NULL or
 * never initialised: MDPTRACK_ERR_NOT_INITIALISED with FLAG_NOT_INITIALISED. Every int32
 * own state is in range (positions far beyond the grid turn toward the target). */
mdptrack_status mdptrack_tracker_update(mdptrack_tracker* tracker, uint64_t time_us,
                                        const mdptrack_observation* observation,
                                        const mdptrack_own_state* own, const mdptrack_wind* wind,
                                        mdptrack_command* command);

/* The same with float metres, m/s and radians. An observation that is NaN, inf or out of
 * range (or a sigma that is negative) is ignored (flagged OBSERVATION_INVALID); a wind that is
 * is ignored (flagged WIND_INVALID, still air); an own state that is (position beyond 1e6 m,
 * heading beyond +-62500 rad, either sign) returns MDPTRACK_ERR_BAD_INPUT with a hold-heading
 * command flagged OWN_STATE_INVALID; a NULL own state is MDPTRACK_ERR_NULL, flagged the same. */
mdptrack_status mdptrack_tracker_update_f(mdptrack_tracker* tracker, uint64_t time_us,
                                          const mdptrack_observation_f* observation,
                                          const mdptrack_own_state_f* own,
                                          const mdptrack_wind_f* wind, mdptrack_command* command);

/* Integrity of the table in flash or RAM after init: an incremental CRC scrub. Each call
 * re-computes at most max_bytes more bytes of the table's header and payload CRCs (bounded
 * work: about 20 instructions per byte on a Cortex-M4) and compares them at the end of each
 * pass with the CRCs init validated. Call it from a low-priority task, e.g. 256 bytes once per
 * guidance step (the 48 KiB Table I set is checked every 190 calls). *result: IN_PROGRESS,
 * then PASS_OK or CORRUPT at the call that ends a pass; the next call starts another pass.
 * CORRUPT means the table's bytes changed after init (the decoder still never reads outside
 * them, but its actions can no longer be trusted): re-initialise from a good copy or stop
 * guiding. Returns MDPTRACK_ERR_NULL (tracker or result NULL) or
 * MDPTRACK_ERR_NOT_INITIALISED (then *result is NOT_INITIALISED), else MDPTRACK_OK. */
typedef enum mdptrack_scrub {
  MDPTRACK_SCRUB_IN_PROGRESS = 0,
  MDPTRACK_SCRUB_PASS_OK = 1,
  MDPTRACK_SCRUB_CORRUPT = 2,
  MDPTRACK_SCRUB_NOT_INITIALISED = 3
} mdptrack_scrub;
mdptrack_status mdptrack_table_verify_step(mdptrack_tracker* tracker, uint32_t max_bytes,
                                           mdptrack_scrub* result);

#ifdef __cplusplus
}
#endif

#endif /* MDPTRACK_MDPTRACK_H_ */
