#include "sim/lib_tracker.hpp"

#include <algorithm>
#include <cmath>

#include "io/input_file.hpp"
#include "mdptrack/estimate/observation.hpp"

namespace mdptrack::sim {

std::vector<uint8_t> ReadTableBlob(const std::string& path, std::string* why) {
  std::optional<std::vector<uint8_t>> blob =
      io::ReadFileBounded(path, io::kMaxTableFileBytes, "table", why);
  if (!blob) return {};
  if (blob->empty()) *why = "empty table " + path;
  return std::move(*blob);
}

LibTrackerController::LibTrackerController(std::string name, tracker::ControllerMode mode,
                                           std::vector<uint8_t> blob, config::SensorNoise noise)
    : name_(std::move(name)), mode_(mode), blob_(std::move(blob)), noise_(noise) {
  const table::TableStatus status = table::Load(blob_, &view_);
  if (status != table::TableStatus::kOk) {
    error_ = std::string("table refused: ") + table::StatusName(status);
    return;
  }
  // Initialised once here, so that a table this mode cannot serve (e.g. a heading count the
  // rollouts refuse) is refused with its reason when the controller is made, instead of
  // holding heading silently on every step.
  tracker_ = std::make_unique<tracker::Tracker>();
  tracker::TrackerConfig config = tracker::DefaultConfig(view_.params);
  config.mode = mode_;
  const tracker::InitStatus init = tracker_->Init(view_, config);
  if (init != tracker::InitStatus::kOk) {
    error_ = "the table cannot be served by " + name_ + ": tracker init refused it (" +
             tracker::InitStatusName(init) + ")";
  }
}

void LibTrackerController::Reset(const ControllerSetup& setup) {
  static_cast<void>(setup);  // The model, step and speeds come from the table itself.
  if (!ok()) return;
  tracker_ = std::make_unique<tracker::Tracker>();
  tracker::TrackerConfig config = tracker::DefaultConfig(view_.params);
  config.mode = mode_;
  config::ApplySensorNoise(noise_, &config.estimator_config);
  const tracker::InitStatus status = tracker_->Init(view_, config);
  if (status != tracker::InitStatus::kOk) {
    error_ = std::string("tracker init: ") + tracker::InitStatusName(status);
  }
}

double LibTrackerController::Decide(const StepInput& in) {
  if (!ok() || !tracker_) return 0.0;
  const auto x = estimate::MmFromMetres(in.uav_position_m.x);
  const auto y = estimate::MmFromMetres(in.uav_position_m.y);
  if (x.status != estimate::ObservationStatus::kOk ||
      y.status != estimate::ObservationStatus::kOk || !std::isfinite(in.uav_heading_rad)) {
    return 0.0;  // The Tracker's own safe command for a bad own state: hold heading.
  }
  const double wrapped_rad = std::remainder(in.uav_heading_rad, 2.0 * M_PI);
  const tracker::OwnState own{x.mm, y.mm,
                              fixed::Angle::FromRadQ16(fixed::Q16::FromRaw(
                                  static_cast<int32_t>(std::lround(wrapped_rad * 65536.0))))};
  estimate::Observation obs{};
  const estimate::Observation* obs_ptr = nullptr;
  if (in.obs_m) {
    const auto r = estimate::ObservationFromMetres(in.obs_m->x, in.obs_m->y);
    if (r.status == estimate::ObservationStatus::kOk) {
      obs = r.obs;
      // A sigma the sensor gives per fix, checked like the coordinates (mm, rounded).
      const auto sigma = estimate::MmFromMetres(in.obs_sigma_m);
      if (sigma.status == estimate::ObservationStatus::kOk && sigma.mm > 0) obs.sigma_mm = sigma.mm;
      obs_ptr = &obs;
    }
  }
  // Every observation with its own timestamp: the Tracker keeps its decision clock, fuses
  // the fixes between its instants and answers them with the command in force.
  tracker::UpdateInput input;
  input.time_us = static_cast<uint64_t>(std::llround(std::max(0.0, in.t_s) * 1e6));
  input.observation = obs_ptr;
  input.own = own;
  tracker::Wind wind{};
  if (in.wind_m_s && std::isfinite(in.wind_m_s->x) && std::isfinite(in.wind_m_s->y)) {
    // Clamped far beyond the Tracker's own limit (it flags and ignores such a wind).
    constexpr double kClampMmS = 1e9;
    wind.x_mm_s =
        static_cast<int32_t>(std::lround(std::clamp(in.wind_m_s->x * 1e3, -kClampMmS, kClampMmS)));
    wind.y_mm_s =
        static_cast<int32_t>(std::lround(std::clamp(in.wind_m_s->y * 1e3, -kClampMmS, kClampMmS)));
    input.wind = &wind;
  }
  const tracker::Command command = tracker_->Update(input);
  return static_cast<double>(command.heading_change_rad.raw()) / 65536.0;
}

}  // namespace mdptrack::sim
