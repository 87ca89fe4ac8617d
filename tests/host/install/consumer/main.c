/* Uses the installed C ABI: a table blob that is not a table must be refused with the
 * table status "too small", and an update before init must hold heading. */
#include <stdio.h>

#include "mdptrack/mdptrack.h"

static mdptrack_tracker tracker;

int main(void) {
  const uint8_t not_a_table[4] = {1, 2, 3, 4};
  const mdptrack_status init =
      mdptrack_tracker_init(&tracker, not_a_table, sizeof not_a_table, MDPTRACK_CONTROLLER_ONLINE);
  const mdptrack_own_state own = {0, 0, 0};
  mdptrack_command command;
  const mdptrack_status update = mdptrack_tracker_update(&tracker, 0, NULL, &own, NULL, &command);
  printf("init %d update %d action %d\n", (int)init, (int)update, (int)command.action_steps);
  return (init == MDPTRACK_ERR_TABLE + 1 && update == MDPTRACK_ERR_NOT_INITIALISED &&
          command.action_steps == 0)
             ? 0
             : 1;
}
