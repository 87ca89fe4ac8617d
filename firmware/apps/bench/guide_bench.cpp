// Budgets of the guide firmware (firmware/apps/guide), under QEMU -icount, as `key: value`
// lines.
// It runs the guide's code path (protocol parser, boot self-test, Tracker in online mode:
// Kalman estimator + velocity lead + lookup + rollouts) on the protocol lines given on stdin: by
// default tests/firmware/guide/paper_requests.txt, the lines the simulator sent the guide firmware
// in closed loop on the paper's cycloid, arrowhead and zigzag scenarios (recorded by the e2e
// test). A line whose t does not increase starts a new run (fresh Tracker).
//   image_flash_bytes    this image: code + rodata + tables + .data load image
//   image_ram_bytes      static RAM: .data + .bss (the Tracker and the app's buffers)
//   image_stack_reserved_bytes  the thread + exception stack reservation (linker script)
//   stack_peak_bytes     deepest thread-stack use of one Tracker::Update, by painting the
//                        free stack before every update (max over all updates)
//   update_insn_mean, update_insn_max   instructions per Tracker::Update
//   core_clock_mhz       the usual core clock of a flight-controller MCU with this core
//                        (board table: STM32F405 168, Cortex-M3 STM32F103 72, Cortex-M7
//                        STM32F7 216)
//   update_us_max_at_core_clock  update_insn_max at that clock and one instruction per
//                        cycle, in microseconds (rounded; flash wait states add to it)
//   updates_rollout      updates in which the online mode ran the rollouts (all with a target
//                        inside the grid; the others held heading or turned toward it)
//   update_insn_max_rollout, update_insn_max_other  update_insn_max split by that
//   update_windy_insn_mean, update_windy_insn_max   the same lines fed at once to a second
//                        Tracker under a steady wind of (5, -3) m/s (5.8 m/s: the frame, the
//                        table speed and the rollouts then run on the motion through the air)
//   updates_windy_rollout  updates in which that Tracker ran the rollouts
//   updates, runs        how many updates and runs were measured
// Exits 1 if the image is over its flash or RAM budget, or the stack peak reaches the guard.
#include <cstddef>
#include <cstdint>

#include "guide_golden.hpp"
#include "guide_protocol.hpp"
#include "guide_selftest.hpp"
#include "insn_stats.hpp"
#include "mdptrack/model/model_params.hpp"
#include "mdptrack/platform/platform.hpp"
#include "mdptrack/tracker/tracker.hpp"
#include "table_wind.hpp"

namespace bench = mdptrack::bench;
namespace platform = mdptrack::platform;
namespace guide_fw = mdptrack::guide_fw;
namespace tracker = mdptrack::tracker;

namespace {

tracker::Tracker g_tracker;
tracker::Tracker g_windy;  // The same stream under a steady wind.
mdptrack::table::TableView g_view;
char g_line[guide_fw::kMaxLineBytes + 2];

bool InitTracker() {
  tracker::TrackerConfig config = tracker::DefaultConfig(mdptrack::model::TableWindParams());
  config.mode = tracker::ControllerMode::kOnline;
  return g_tracker.Init(g_view, config) == tracker::InitStatus::kOk &&
         g_windy.Init(g_view, config) == tracker::InitStatus::kOk;
}

}  // namespace

int main() {
  const mdptrack::model::ModelParams params = mdptrack::model::TableWindParams();
  const guide_fw::SelfTestResult st =
      guide_fw::RunSelfTest(mdptrack::tables::TableWindBlob(), mdptrack::model::ModelHash(params),
                            guide_fw::kGoldenDecisions, &g_view);
  if (st.status != guide_fw::SelfTestStatus::kOk || !InitTracker()) {
    platform::WriteLine("guide_bench: self-test or tracker init failed");
    return 1;
  }
  bench::InsnStats update;
  bench::InsnStats update_windy;
  std::uint32_t updates_windy_rollout = 0;
  const tracker::Wind wind{5000, -3000};
  std::uint64_t max_rollout = 0;
  std::uint64_t max_other = 0;
  std::uint32_t updates_rollout = 0;
  std::uint32_t runs = 1;
  std::uint32_t peak = 0;
  const std::uint64_t step_us = static_cast<std::uint64_t>(params.step_ms) * 1000U;
  std::uint64_t steps = 0;  // Lines of this run: the Tracker's clock.
  bool have_t = false;
  std::int64_t last_t_ns = 0;
  guide_fw::LocalFrame frame;
  // One iteration per input line; the input is finite.
  while (true) {
    const platform::ReadLineResult read = platform::ReadLine(g_line, sizeof(g_line));
    if (read.status != platform::ReadLineStatus::kOk) break;
    guide_fw::ParsedLine p = guide_fw::ParseLine(g_line, read.length_bytes);
    guide_fw::LocalPositions local;
    if (p.error != guide_fw::LineError::kNone || !guide_fw::ToLocal(&frame, &p, &local)) continue;
    if (have_t && p.t_ns <= last_t_ns) {
      if (!InitTracker()) return 1;
      ++runs;
      steps = 0;
    }
    have_t = true;
    last_t_ns = p.t_ns;
    const mdptrack::estimate::Observation obs{local.obs_x_mm, local.obs_y_mm};
    const tracker::OwnState own{
        local.uav_x_mm, local.uav_y_mm,
        mdptrack::fixed::Angle::FromRadQ16(mdptrack::fixed::Q16::FromRaw(p.uav_heading_q16))};
    const platform::StackPaint paint = platform::PaintStack(platform::StackPointer());
    // Each line of a run is one decision step: line k at k * step.
    tracker::UpdateInput input;
    input.time_us = steps * step_us;
    input.observation = p.has_obs ? &obs : nullptr;
    input.own = own;
    ++steps;
    const tracker::Command command = update.Measure([&] { return g_tracker.Update(input); });
    static_cast<void>(command);
    const std::uint32_t used = platform::StackUsedBytes(paint);
    if (used > peak) peak = used;
    input.wind = &wind;
    const tracker::Command windy = update_windy.Measure([&] { return g_windy.Update(input); });
    static_cast<void>(windy);
    if (g_windy.last_step().decision.engine() == tracker::DecisionEngine::kRollout) {
      ++updates_windy_rollout;
    }
    const std::uint64_t insn = update.last();
    if (g_tracker.last_step().decision.engine() == tracker::DecisionEngine::kRollout) {
      ++updates_rollout;
      if (insn > max_rollout) max_rollout = insn;
    } else if (insn > max_other) {
      max_other = insn;
    }
  }
  if (update.count() == 0U) {
    platform::WriteLine("guide_bench: no input lines");
    return 1;
  }
  const platform::ImageFootprint image = platform::ImageFootprintBytes();
  const std::uint32_t stack_room = platform::StackRoomBytes(platform::StackPointer());
  platform::WriteKeyValue("image_flash_bytes", image.flash_bytes);
  platform::WriteKeyValue("image_ram_bytes", image.ram_bytes);
  platform::WriteKeyValue("image_stack_reserved_bytes", image.stack_reserved_bytes);
  platform::WriteKeyValue("stack_peak_bytes", peak);
  update.Write("update_insn_mean", "update_insn_max");
  constexpr std::uint64_t kCoreClockMhz = MDPTRACK_CORE_CLOCK_MHZ;
  platform::WriteKeyValue("core_clock_mhz", static_cast<std::int64_t>(kCoreClockMhz));
  platform::WriteKeyValue(
      "update_us_max_at_core_clock",
      static_cast<std::int64_t>((update.max() + kCoreClockMhz / 2U) / kCoreClockMhz));
  platform::WriteKeyValue("updates", update.count());
  platform::WriteKeyValue("runs", runs);
  platform::WriteKeyValue("updates_rollout", updates_rollout);
  platform::WriteKeyValue("update_insn_max_rollout", static_cast<std::int64_t>(max_rollout));
  platform::WriteKeyValue("update_insn_max_other", static_cast<std::int64_t>(max_other));
  update_windy.Write("update_windy_insn_mean", "update_windy_insn_max");
  platform::WriteKeyValue("updates_windy_rollout", updates_windy_rollout);
  bool ok = true;
  if (image.flash_bytes > MDPTRACK_GUIDE_FLASH_BUDGET_BYTES) {
    platform::WriteLine("guide_bench: OVER BUDGET image_flash_bytes");
    ok = false;
  }
  if (image.ram_bytes > MDPTRACK_GUIDE_RAM_BUDGET_BYTES) {
    platform::WriteLine("guide_bench: OVER BUDGET image_ram_bytes");
    ok = false;
  }
  if (peak + 64U >= stack_room) {
    platform::WriteLine("guide_bench: OVER BUDGET stack_peak_bytes (reaches the guard)");
    ok = false;
  }
  return ok ? 0 : 1;
}
