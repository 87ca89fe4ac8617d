/* The flight controller's guidance seam (guidance.c): one mdptrack tracker for one target. */
#ifndef GUIDANCE_H_
#define GUIDANCE_H_

#include "mdptrack/mdptrack.h"

/* Initialises the tracker on the Table I set with the online controller. */
mdptrack_status guidance_init(void);

/* One decision step; target NULL when the camera has no fix this step. */
mdptrack_status guidance_step(const mdptrack_observation* target, const mdptrack_own_state* uav,
                              mdptrack_command* command);

#endif /* GUIDANCE_H_ */
