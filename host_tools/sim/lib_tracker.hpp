#pragma once
/// The fixed-point lib/ Tracker behind the simulator's Controller interface: `lookup-fx`
/// (table lookup only) and `online` (lookup refined on the fine grid, the Tracker's default).
/// The table blob comes from ControllerContext::tables_path (the committed Table I set by
/// default) and is validated by table::Load; inputs cross into lib/ through its checked
/// conversions (metres -> mm by estimate::MmFromMetres, radians -> Q16).
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "config/model_config.hpp"
#include "mdptrack/table/policy_table.hpp"
#include "mdptrack/tracker/tracker.hpp"
#include "sim/controller.hpp"

namespace mdptrack::sim {

class LibTrackerController final : public Controller {
 public:
  /// Loads and validates the blob; `*error` says why when the controller cannot run (then
  /// ok() is false).
  /// `noise`: the sensor's stated noise (config::ApplySensorNoise), or none.
  LibTrackerController(std::string name, tracker::ControllerMode mode, std::vector<uint8_t> blob,
                       config::SensorNoise noise = {});
  [[nodiscard]] bool ok() const { return error_.empty(); }
  [[nodiscard]] const std::string& error() const { return error_; }
  [[nodiscard]] std::string Name() const override { return name_; }
  void Reset(const ControllerSetup& setup) override;
  [[nodiscard]] double Decide(const StepInput& in) override;

 private:
  std::string name_;
  tracker::ControllerMode mode_;
  std::vector<uint8_t> blob_;
  config::SensorNoise noise_;
  table::TableView view_{};
  std::unique_ptr<tracker::Tracker> tracker_;
  std::string error_;
};

/// Reads a table file; empty vector and *why on failure.
[[nodiscard]] std::vector<uint8_t> ReadTableBlob(const std::string& path, std::string* why);

}  // namespace mdptrack::sim
