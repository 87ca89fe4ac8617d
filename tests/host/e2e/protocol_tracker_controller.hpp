#pragma once
/// The host-built lib/ Tracker behind the simulator's Controller interface, fed exactly as
/// the guide firmware is: each step is formatted as the protocol line the firmware would
/// receive (sim::FormatStepLine) and parsed by the firmware's own integer parser
/// (firmware/apps/guide/guide_protocol.hpp), so both see bit-identical integer inputs.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "guide_protocol.hpp"
#include "mdptrack/table/policy_table.hpp"
#include "mdptrack/tracker/tracker.hpp"
#include "sim/controller.hpp"

namespace mdptrack::e2e {

class ProtocolTrackerController final : public sim::Controller {
 public:
  explicit ProtocolTrackerController(tracker::ControllerMode mode);
  [[nodiscard]] std::string Name() const override { return "lib-tracker"; }
  void Reset(const sim::ControllerSetup& setup) override;
  [[nodiscard]] double Decide(const sim::StepInput& in) override;

  /// The Tracker's heading change of each step of the current run, rad Q16 raw.
  [[nodiscard]] const std::vector<int32_t>& changes_q16() const { return changes_q16_; }
  /// The protocol line of each step of the current run (what the firmware would receive).
  [[nodiscard]] const std::vector<std::string>& lines() const { return lines_; }
  /// Empty while every step was accepted (a refused line or init failure says why).
  [[nodiscard]] const std::string& error() const { return error_; }

 private:
  tracker::ControllerMode mode_;
  table::TableView view_{};
  std::unique_ptr<tracker::Tracker> tracker_;
  uint64_t steps_ = 0;  ///< Decide() calls since Reset(): the Tracker's clock (step k at k dT).
  std::vector<int32_t> changes_q16_;
  std::vector<std::string> lines_;
  std::string error_;
  guide_fw::LocalFrame frame_;  ///< The stream's local origin, as the guide firmware keeps it.
};

}  // namespace mdptrack::e2e
