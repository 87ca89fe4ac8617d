// The guide firmware: the `mdptrack guide` line protocol served over the semihosting
// console, with the whole tracker (lib/) and the committed default set (table_wind) from flash.
//
// Boot: table::Load validates the flash-resident table (header, model hash, geometry,
// CRC-32) and the golden decisions of guide_golden.hpp are replayed (guide_selftest.hpp);
// then the Tracker is initialised (controller: online, or lookup when built with
// MDPTRACK_GUIDE_LOOKUP). If any of that fails, every well-formed line is answered with the
// safe command and the fault: `<t>,0.0,fault,<reason>` (heading held, action 0).
//
// Per input line `t,obs_x,obs_y,uav_x,uav_y,uav_heading[,wind_x,wind_y[,obs_sigma]]`, at
// any rate, exactly one output line:
//   `<t>,<heading_change_rad>`  t echoed as given (trimmed); at a decision instant of the
//                               Tracker's clock (its step, 50 ms tolerance) the change is its
//                               Q16 value written as an exact decimal (fixed::FormatQ16Decimal,
//                               the host's formatter too), so the
//                               action is recovered exactly as change / (2 pi / 64);
//                               between decision instants the command in force;
//   `<t>,error,<reason>`        for a malformed line (reasons of guide_protocol.hpp).
// Exits 0 at end of input, 2 on a console read error.
//
// Fault injection for the firmware tests (MDPTRACK_GUIDE_INJECT_FAULT): 1 hands the
// self-test a table blob one byte short, 2 a golden decision with a wrong action.
#include <cstddef>
#include <cstdint>
#include <span>

#include "guide_golden.hpp"
#include "guide_protocol.hpp"
#include "guide_selftest.hpp"
#include "mdptrack/fixed/decimal.hpp"
#include "mdptrack/model/model_params.hpp"
#include "mdptrack/platform/platform.hpp"
#include "mdptrack/tracker/tracker.hpp"
#include "table_wind.hpp"

namespace platform = mdptrack::platform;
namespace guide_fw = mdptrack::guide_fw;
namespace tracker = mdptrack::tracker;

#ifndef MDPTRACK_GUIDE_INJECT_FAULT
#define MDPTRACK_GUIDE_INJECT_FAULT 0
#endif

namespace {

tracker::Tracker g_tracker;  // About 2 KB (no corridor arena: online mode): static.
mdptrack::table::TableView g_view;
char g_line[guide_fw::kMaxLineBytes + 2];  // The line, its possible '\r', the NUL.

#if MDPTRACK_GUIDE_INJECT_FAULT == 2
guide_fw::GoldenDecision g_bad_golden[1];
#endif

void WriteT(const guide_fw::ParsedLine& p) {
  if (p.t_valid) {
    platform::Write(p.t_text, p.t_length);
  } else {
    platform::Write("-1");
  }
}

void WriteError(const guide_fw::ParsedLine& p) {
  WriteT(p);
  platform::Write(",error,");
  platform::Write(guide_fw::ErrorName(p.error));
  if (p.error == guide_fw::LineError::kNotANumber || p.error == guide_fw::LineError::kNotFinite ||
      p.error == guide_fw::LineError::kOutOfRange) {
    platform::Write(":");
    platform::Write(guide_fw::FieldName(p.field));
  }
  platform::Write("\n");
}

// The fault text of a failed boot, or nullptr when the tracker is usable.
const char* BootFault() {
  const mdptrack::model::ModelParams params = mdptrack::model::TableWindParams();
  std::span<const std::uint8_t> blob = mdptrack::tables::TableWindBlob();
  std::span<const guide_fw::GoldenDecision> goldens{guide_fw::kGoldenDecisions};
#if MDPTRACK_GUIDE_INJECT_FAULT == 1
  blob = blob.first(blob.size() - 1);
#elif MDPTRACK_GUIDE_INJECT_FAULT == 2
  g_bad_golden[0] = guide_fw::kGoldenDecisions[0];
  g_bad_golden[0].action_steps = static_cast<std::int8_t>(g_bad_golden[0].action_steps + 1);
  goldens = g_bad_golden;
#endif
  const guide_fw::SelfTestResult st =
      guide_fw::RunSelfTest(blob, mdptrack::model::ModelHash(params), goldens, &g_view);
  switch (st.status) {
    case guide_fw::SelfTestStatus::kOk:
      break;
    case guide_fw::SelfTestStatus::kTable:
      return mdptrack::table::StatusName(st.table_status);
    case guide_fw::SelfTestStatus::kNoGolden:
      return "no_golden_decisions";
    case guide_fw::SelfTestStatus::kGolden:
      return "golden_decision_mismatch";
  }
  tracker::TrackerConfig config = tracker::DefaultConfig(params);
  // The sensor's stated sigma, a build setting (firmware/apps/guide/CMakeLists.txt); 0: learned.
  if (MDPTRACK_GUIDE_OBS_SIGMA_MM > 0) {
    config.estimator_config.obs_sigma_mm = MDPTRACK_GUIDE_OBS_SIGMA_MM;
    config.estimator_config.obs_noise_mode = mdptrack::estimate::ObsNoiseMode::kStated;
  }
#ifdef MDPTRACK_GUIDE_LOOKUP
  config.mode = tracker::ControllerMode::kLookup;
#else
  config.mode = tracker::ControllerMode::kOnline;
#endif
  const tracker::InitStatus init = g_tracker.Init(g_view, config);
  if (init != tracker::InitStatus::kOk) return tracker::InitStatusName(init);
  return nullptr;
}

}  // namespace

int main() {
  const char* const fault = BootFault();
  bool have_t = false;
  std::int64_t last_t_ns = 0;
  guide_fw::LocalFrame frame;
  char number[32];
  // One iteration per input line; the input is finite (EOF ends the loop).
  while (true) {
    const platform::ReadLineResult read = platform::ReadLine(g_line, sizeof(g_line));
    if (read.status == platform::ReadLineStatus::kEof) return 0;
    if (read.status == platform::ReadLineStatus::kError) return 2;
    guide_fw::ParsedLine p;
    if (read.status == platform::ReadLineStatus::kTruncated ||
        read.length_bytes > guide_fw::kMaxLineBytes) {
      p.error = guide_fw::LineError::kLineTooLong;
    } else {
      p = guide_fw::ParseLine(g_line, read.length_bytes);
    }
    if (p.error == guide_fw::LineError::kNone && have_t && p.t_ns <= last_t_ns) {
      p.error = guide_fw::LineError::kTimeNotIncreasing;
    }
    // Positions relative to the local origin (fixed by the first line that parses), in the
    // library's range.
    guide_fw::LocalPositions local;
    if (p.error == guide_fw::LineError::kNone)
      static_cast<void>(guide_fw::ToLocal(&frame, &p, &local));
    if (p.error != guide_fw::LineError::kNone) {
      WriteError(p);
      continue;
    }
    have_t = true;
    last_t_ns = p.t_ns;
    WriteT(p);
    if (fault != nullptr) {
      platform::Write(",0.0,fault,");
      platform::WriteLine(fault);
      continue;
    }
    // Every line goes to the Tracker with its timestamp: its decision clock decides on its
    // step (up to TrackerConfig::decision_tolerance_ms early) and answers a line between
    // decision instants with the command in force, having fused its fix.
    mdptrack::estimate::Observation obs{local.obs_x_mm, local.obs_y_mm};
    obs.sigma_mm = p.obs_sigma_mm;
    const tracker::OwnState own{
        local.uav_x_mm, local.uav_y_mm,
        mdptrack::fixed::Angle::FromRadQ16(mdptrack::fixed::Q16::FromRaw(p.uav_heading_q16))};
    const tracker::Wind wind{p.wind_x_mm_s, p.wind_y_mm_s};
    tracker::UpdateInput input;
    input.time_us = static_cast<std::uint64_t>((p.t_ns + 500) / 1000);  // Nearest us.
    input.observation = p.has_obs ? &obs : nullptr;
    input.own = own;
    input.wind = p.has_wind ? &wind : nullptr;
    const std::int32_t in_force_q16 = g_tracker.Update(input).heading_change_rad.raw();
    platform::Write(",");
    platform::Write(number,
                    mdptrack::fixed::FormatQ16Decimal(in_force_q16, number, sizeof(number)));
    platform::Write("\n");
  }
}
