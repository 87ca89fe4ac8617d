/* mdptrack C ABI: the Tracker for C firmware.
 *
 * The caller owns the storage (static, no heap): declare one mdptrack_tracker per tracked
 * target, e.g. `static mdptrack_tracker tracker;`, initialise it with a table blob that must
 * stay valid (normally the flash-resident Table I set), then call mdptrack_tracker_update()
 * at any rate with a monotonic time_us: it decides once per decision step
 * (ModelParams::step_ms, 1 s for Table I; the first call decides), fuses the fixes of calls in
 * between and returns the command in force for them (FLAG_BETWEEN_DECISIONS), predicts across
 * gaps (FLAG_GAP_PREDICTED), ignores a time not after the previous one
 * (FLAG_TIME_NOT_INCREASING), and loiters after 10 s without a fix (FLAG_TARGET_LOST).
 *
 * Units: positions in millimetres (int32), velocities in mm/s, angles in radians Q16.16
 * (int32, value * 65536), times in microseconds.
 * Frame: ENU. x east, y north; headings counter-clockwise from +x (east); a left turn is
 * positive (heading change, turn rate, lateral acceleration, bank angle left wing down).
 * From NED (PX4, ArduPilot: x north, y east, yaw clockwise from north, right turn positive):
 * x = east, y = north, heading = pi/2 - yaw; back: yaw setpoint = pi/2 - heading setpoint,
 * yaw rate = -turn rate, lateral acceleration (right positive) = -lateral_accel, roll = -bank.
 * Example: north 100 m, east 200 m, yaw 30 deg -> x 200000, y 100000, heading 60 deg; a
 * command with heading_setpoint 65.625 deg and turn_rate +0.0982 rad/s is, in NED, yaw
 * setpoint 24.375 deg and yaw rate -0.0982 rad/s. (C++: mdptrack/tracker/ned.hpp.) The *_f variants
 * take float metres and radians and check them (NaN, inf, out of range) without using
 * floating-point arithmetic. Every function returns an mdptrack_status; MDPTRACK_OK is 0. */
#ifndef MDPTRACK_MDPTRACK_H_
#define MDPTRACK_MDPTRACK_H_

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Bytes of opaque storage for one tracker; checked against the C++ object at compile time. */
#define MDPTRACK_TRACKER_BYTES 40960

typedef struct mdptrack_tracker {
  uint64_t opaque[MDPTRACK_TRACKER_BYTES / 8]; /* 8-byte aligned in C and C++ */
} mdptrack_tracker;

typedef enum mdptrack_status {
  MDPTRACK_OK = 0,
  MDPTRACK_ERR_NULL = 1,            /* a required pointer was NULL */
  MDPTRACK_ERR_NOT_INITIALISED = 2, /* update before a successful init */
  MDPTRACK_ERR_BAD_CONTROLLER = 3,  /* unknown mdptrack_controller value */
  MDPTRACK_ERR_TRACKER_CONFIG = 4,  /* the Tracker refused its configuration */
  MDPTRACK_ERR_BAD_INPUT = 5,       /* own state NaN, inf or out of range: heading held */
  /* The table blob was refused: MDPTRACK_ERR_TABLE + the lib/table TableStatus code
   * (1 too small, 2 bad magic, 3 bad version, ... see mdptrack/table/policy_table.hpp). */
  MDPTRACK_ERR_TABLE = 64
} mdptrack_status;

typedef enum mdptrack_controller {
  MDPTRACK_CONTROLLER_ONLINE = 0,   /* lookup refined online (default): accel-aware rollouts */
  MDPTRACK_CONTROLLER_LOOKUP = 1,   /* table lookup only */
  MDPTRACK_CONTROLLER_CORRIDOR = 2, /* always the fine-grid corridor (paper Sec. III-B) */
  MDPTRACK_CONTROLLER_ROLLOUT = 3   /* rollouts at constant target speed (paper's model) */
} mdptrack_controller;

typedef struct mdptrack_observation {
  int32_t x_mm; /* target position, world frame */
  int32_t y_mm;
  int32_t sigma_mm; /* the fix's 1-sigma error per axis; 0 = unknown (the configured sigma) */
} mdptrack_observation;

typedef struct mdptrack_own_state {
  int32_t x_mm; /* UAV position, world frame */
  int32_t y_mm;
  /* heading through the air (yaw), rad Q16, CCW from +x, any value (wrapped); in still air
   * the course over ground */
  int32_t heading_q16;
} mdptrack_own_state;

typedef struct mdptrack_wind {
  int32_t x_mm_s; /* the air mass's velocity over the ground, world frame, |.| <= 100 m/s */
  int32_t y_mm_s;
} mdptrack_wind;

/* The same three in float metres, m/s and radians (checked without float arithmetic). */
typedef struct mdptrack_observation_f {
  float x_m;
  float y_m;
  float sigma_m; /* 0 = unknown */
} mdptrack_observation_f;

typedef struct mdptrack_own_state_f {
  float x_m;
  float y_m;
  float heading_rad;
} mdptrack_own_state_f;

typedef struct mdptrack_wind_f {
  float x_m_s;
  float y_m_s;
} mdptrack_wind_f;

typedef struct mdptrack_command {
  int32_t action_steps;       /* heading change in steps of 2*pi/heading_count, e.g. -2..2 */
  int32_t heading_change_q16; /* rad Q16 */
  int32_t turn_rate_q16;      /* rad/s Q16 */
  int32_t bank_angle_q16;     /* rad Q16, positive for a left turn */
  uint32_t status_flags;      /* MDPTRACK_FLAG_* bits */
  uint32_t source; /* 0 hold heading, 1 lookup, 2 refine, 3 turn toward target, 4 loiter */
  /* heading through the air to reach by the end of the step, rad Q16 in [-pi, pi), CCW from
   * +x: the own heading of the decision plus the heading change */
  int32_t heading_setpoint_q16;
  int32_t lateral_accel_q16; /* m/s^2 Q16, airspeed * turn rate, positive to the left */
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

/* Validates the table blob (magic, version, geometry, offsets, CRC) and initialises the
 * tracker; controller is an mdptrack_controller value (others: MDPTRACK_ERR_BAD_CONTROLLER).
 * Uses
 * the default configuration for the table's model. */
mdptrack_status mdptrack_tracker_init(mdptrack_tracker* tracker, const uint8_t* table_blob,
                                      size_t table_bytes, int32_t controller);

/* One call at time_us (monotonic microseconds). observation may be NULL (no fix in this
 * call), wind may be NULL (still air). On MDPTRACK_OK, *command holds the command; on an
 * error *command is a defined hold-heading command. */
mdptrack_status mdptrack_tracker_update(mdptrack_tracker* tracker, uint64_t time_us,
                                        const mdptrack_observation* observation,
                                        const mdptrack_own_state* own, const mdptrack_wind* wind,
                                        mdptrack_command* command);

/* The same with float metres, m/s and radians. An observation that is NaN, inf or out of
 * range (or a sigma that is negative) is ignored (flagged OBSERVATION_INVALID); a wind that is
 * is ignored (flagged WIND_INVALID, still air); an own state that is returns
 * MDPTRACK_ERR_BAD_INPUT with a hold-heading command. */
mdptrack_status mdptrack_tracker_update_f(mdptrack_tracker* tracker, uint64_t time_us,
                                          const mdptrack_observation_f* observation,
                                          const mdptrack_own_state_f* own,
                                          const mdptrack_wind_f* wind, mdptrack_command* command);

#ifdef __cplusplus
}
#endif

#endif /* MDPTRACK_MDPTRACK_H_ */
