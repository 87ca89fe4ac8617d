/* Drives guidance.c through a fixed scenario and prints every command, one line per step:
 *   step,status,action_steps,heading_change_q16,bank_angle_q16,status_flags,source,
 *   heading_setpoint_q16,lateral_accel_q16
 * The same file runs on the host and under QEMU; both outputs must equal c_app_expect.txt,
 * so the MCU build decides bit for bit what the host build decides. Exit status 0 iff init
 * succeeded and every step returned MDPTRACK_OK.
 *
 * The scenario (open loop, integer only): the target drives east at 8 m/s and then speeds up
 * by 0.25 m/s per step, with a missed fix every 7th step; the UAV flies a fixed straight
 * line north-east of it through a steady wind, so the grid state, the table speed, the
 * air-relative frame and the dropout path all vary. */
#include <stdint.h>

#include "console.h"
#include "guidance.h"
#include "mdptrack/mdptrack.h"

enum { kSteps = 60 };

static void write_field(int64_t value, const char* separator) {
  console_write_int(value);
  console_write(separator);
}

int main(void) {
  const mdptrack_status init = guidance_init();
  console_write("init,");
  console_write(mdptrack_status_str(init));
  console_write("\n");
  if (init != MDPTRACK_OK) return 1;
  int failures = 0;
  int32_t target_x_mm = 0;
  int32_t target_speed_mm_s = 8000;
  const mdptrack_wind wind = {-3000, 1500}; /* 3.4 m/s from the east-north-east */
  for (int32_t step = 0; step < kSteps; ++step) {
    if (step >= 30) target_speed_mm_s += 250;
    target_x_mm += target_speed_mm_s;
    const mdptrack_observation target = {target_x_mm, 500 * (step % 5), 0 /* sigma unknown */};
    const mdptrack_own_state uav = {-60000 + 14000 * step, 80000 - 1000 * step,
                                    65536 * 3 / 4 /* about 43 degrees */};
    mdptrack_command command;
    const uint64_t time_us = (uint64_t)step * 1000000u; /* one call per 1 s decision step */
    const mdptrack_status status =
        guidance_step(time_us, step % 7 == 6 ? NULL : &target, &uav, &wind, &command);
    if (status != MDPTRACK_OK) ++failures;
    write_field(step, ",");
    console_write(mdptrack_status_str(status));
    console_write(",");
    write_field(command.action_steps, ",");
    write_field(command.heading_change_q16, ",");
    write_field(command.bank_angle_q16, ",");
    write_field(command.status_flags, ",");
    write_field(command.source, ",");
    write_field(command.heading_setpoint_q16, ",");
    write_field(command.lateral_accel_q16, "\n");
  }
  console_write("steps,");
  console_write_int(kSteps);
  console_write(",failures,");
  console_write_int(failures);
  console_write("\n");
  return failures == 0 ? 0 : 1;
}
