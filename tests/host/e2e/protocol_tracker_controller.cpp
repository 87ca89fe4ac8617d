#include "protocol_tracker_controller.hpp"

#include "guide_protocol.hpp"
#include "mdptrack/model/model_params.hpp"
#include "sim/process_controller.hpp"
#include "table_wind.hpp"

namespace mdptrack::e2e {

ProtocolTrackerController::ProtocolTrackerController(tracker::ControllerMode mode) : mode_(mode) {}

void ProtocolTrackerController::Reset(const sim::ControllerSetup& setup) {
  static_cast<void>(setup);
  changes_q16_.clear();
  lines_.clear();
  error_.clear();
  frame_ = guide_fw::LocalFrame{};
  const model::ModelParams params = model::TableWindParams();
  if (table::Load(tables::TableWindBlob(), model::ModelHash(params), &view_) !=
      table::TableStatus::kOk) {
    error_ = "table load failed";
    return;
  }
  tracker_ = std::make_unique<tracker::Tracker>();
  steps_ = 0;
  tracker::TrackerConfig config = tracker::DefaultConfig(params);
  config.mode = mode_;
  if (tracker_->Init(view_, config) != tracker::InitStatus::kOk) error_ = "tracker init failed";
}

double ProtocolTrackerController::Decide(const sim::StepInput& in) {
  const std::string line = sim::FormatStepLine(in);
  lines_.push_back(line);
  guide_fw::ParsedLine p = guide_fw::ParseLine(line.data(), line.size());
  guide_fw::LocalPositions local;
  if (p.error == guide_fw::LineError::kNone)
    static_cast<void>(guide_fw::ToLocal(&frame_, &p, &local));
  if (p.error != guide_fw::LineError::kNone || !error_.empty() || !tracker_) {
    if (error_.empty()) error_ = std::string("refused line '") + line + "'";
    changes_q16_.push_back(0);
    return 0.0;
  }
  const estimate::Observation obs{local.obs_x_mm, local.obs_y_mm};
  const tracker::OwnState own{local.uav_x_mm, local.uav_y_mm,
                              fixed::Angle::FromRadQ16(fixed::Q16::FromRaw(p.uav_heading_q16))};
  tracker::UpdateInput input;
  input.time_us = steps_ * static_cast<uint64_t>(view_.params.step_ms) * 1000U;
  input.observation = p.has_obs ? &obs : nullptr;
  input.own = own;
  ++steps_;
  const tracker::Command c = tracker_->Update(input);
  changes_q16_.push_back(c.heading_change_rad.raw());
  return static_cast<double>(c.heading_change_rad.raw()) / 65536.0;
}

}  // namespace mdptrack::e2e
