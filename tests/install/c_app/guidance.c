/* Guidance for one ground target with mdptrack's online controller on the Table I set. */
#include "guidance.h"

#include "mdptrack/mdptrack.h"
#include "mdptrack/tables/table1.h"

/* Static storage, never the stack: MDPTRACK_TRACKER_BYTES; used by one task only. */
static mdptrack_tracker tracker;

mdptrack_status guidance_init(void) {
  return mdptrack_tracker_init(&tracker, mdptrack_table1_data(), mdptrack_table1_size(),
                               MDPTRACK_CONTROLLER_ONLINE);
}

/* Call at any rate from the guidance task, not from an ISR: the tracker decides once per
 * decision step (1 s for Table I) and returns the command in force in between
 * (MDPTRACK_FLAG_BETWEEN_DECISIONS). time_us: monotonic microseconds. Positions in mm and the
 * wind (the autopilot's estimate of the air mass's velocity over the ground) in mm/s, world
 * frame (ENU; NED conversion in mdptrack.h); the heading through the air in rad Q16,
 * counter-clockwise from world +x. */
mdptrack_status guidance_step(uint64_t time_us, const mdptrack_observation* target,
                              const mdptrack_own_state* uav, const mdptrack_wind* wind,
                              mdptrack_command* command) {
  /* On any error *command is a defined hold-heading command, so it is always usable. */
  return mdptrack_tracker_update(&tracker, time_us, target, uav, wind, command);
}
