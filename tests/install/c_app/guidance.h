/* The flight controller's guidance seam (guidance.c): one mdptrack tracker for one target. */
#ifndef GUIDANCE_H_
#define GUIDANCE_H_

#include <stdint.h>

#include "mdptrack/mdptrack.h"

/* Initialises the tracker on the Table I set with the online controller. */
mdptrack_status guidance_init(void);

/* One call at time_us; target NULL without a camera fix, wind NULL for still air. */
mdptrack_status guidance_step(uint64_t time_us, const mdptrack_observation* target,
                              const mdptrack_own_state* uav, const mdptrack_wind* wind,
                              mdptrack_command* command);

#endif /* GUIDANCE_H_ */
