// Firmware for the fast airframe (configs/fast_uav.json), whose table mdptrack_add_policy_table
// solved and packed at build time. Passes (exit 0) iff
//   - the linked table is that airframe's model: 18 m/s, 80 m minimum turn radius, the
//     camera's C_max, 32 headings, 3 actions, 21 x 21 vertices;
//   - the C ABI tracker on it guides with that airframe's actions: every command is the
//     kinematics of its action for this model (turn of 2 pi / 32 per step at 18 m/s), never
//     Table I's, and both turn directions occur in a target chase.
#include <cstdint>

#include "mdptrack/mdptrack.h"
#include "mdptrack/model/model_params.hpp"
#include "mdptrack/platform/platform.hpp"
#include "mdptrack/table/policy_table.hpp"
#include "mdptrack/tables/fast_uav.h"
#include "mdptrack/tracker/command.hpp"

namespace {

namespace platform = mdptrack::platform;
namespace tracker = mdptrack::tracker;

mdptrack_tracker storage;
int failures = 0;

void Expect(bool ok, const char* what) {
  if (!ok) {
    platform::Write("FAIL: ");
    platform::WriteLine(what);
    ++failures;
  }
}

}  // namespace

int main() {
  const std::span<const uint8_t> blob(mdptrack_fast_uav_data(), mdptrack_fast_uav_size());
  mdptrack::table::TableView view;
  Expect(mdptrack::table::Load(blob, &view) == mdptrack::table::TableStatus::kOk, "table loads");
  const mdptrack::model::ModelParams& p = view.params;
  Expect(p.uav_speed_mm_s == 18000, "airspeed 18 m/s");
  Expect(p.min_turn_radius_mm == 80000, "minimum turn radius 80 m");
  // 1280 px / (2 tan 30 deg) * 4 m / 20 px = 221.702 m (the loader rounds to mm).
  Expect(p.c_max_mm == 221703, "C_max of the fixed camera");
  Expect(p.heading_count == 32 && p.action_count == 3, "32 headings, 3 actions");
  Expect(p.grid_vertices_x == 21 && p.grid_vertices_y == 21, "21 x 21 vertices");

  const mdptrack_status init =
      mdptrack_tracker_init(&storage, blob.data(), blob.size(), MDPTRACK_CONTROLLER_ONLINE);
  platform::Write("init ");
  platform::WriteLine(mdptrack_status_str(init));
  Expect(init == MDPTRACK_OK, "tracker init");

  const tracker::Command left = tracker::ActionKinematics(1, p, p.heading_count);
  const tracker::Command table1_left =
      tracker::ActionKinematics(1, mdptrack::model::Table1Params(), 64);
  Expect(left.bank_angle_rad.raw() != table1_left.bank_angle_rad.raw(),
         "this airframe's bank differs from Table I's");
  int turns_left = 0;
  int turns_right = 0;
  int steps = 0;
  // Two chases, each on a fresh tracker: the target drives east at 5 m/s and the UAV flies
  // north at 18 m/s, first from 150 m west of it (it turns right, toward the target), then
  // from 150 m east of it (it turns left).
  for (const int32_t side_mm : {-150000, 150000}) {
    Expect(mdptrack_tracker_init(&storage, blob.data(), blob.size(), MDPTRACK_CONTROLLER_ONLINE) ==
               MDPTRACK_OK,
           "tracker re-init");
    for (int32_t step = 0; step < 20; ++step) {
      const mdptrack_observation target{5000 * step, 0, 0};
      const mdptrack_own_state uav{5000 * step + side_mm, -150000 + 18000 * step, 65536 * 16 / 10};
      mdptrack_command cmd;
      const uint64_t time_us = static_cast<uint64_t>(step) * 1000000U;
      Expect(
          mdptrack_tracker_update(&storage, time_us, &target, &uav, nullptr, &cmd) == MDPTRACK_OK,
          "update");
      const tracker::Command expect = tracker::ActionKinematics(cmd.action_steps, p, 32);
      Expect(cmd.action_steps >= -1 && cmd.action_steps <= 1, "an action of this model");
      Expect(cmd.heading_change_q16 == expect.heading_change_rad.raw(), "its heading change");
      Expect(cmd.bank_angle_q16 == expect.bank_angle_rad.raw(), "its bank angle");
      if (cmd.action_steps > 0) ++turns_left;
      if (cmd.action_steps < 0) ++turns_right;
      ++steps;
    }
  }
  platform::Write("steps ");
  platform::WriteInt(steps);
  platform::Write(" left ");
  platform::WriteInt(turns_left);
  platform::Write(" right ");
  platform::WriteInt(turns_right);
  platform::Write(" bank_q16 ");
  platform::WriteInt(left.bank_angle_rad.raw());
  platform::WriteLine("");
  Expect(steps == 40, "every step ran");
  Expect(turns_left > 0 && turns_right > 0, "both turn directions");
  return failures == 0 ? 0 : 1;
}
