#pragma once
/// A `mdptrack guide` stream: one controller, fed line by line per protocol.hpp.
///
/// Lines may come at any rate; `t` is each line's timestamp. Decision instants follow the lib
/// Tracker's decision clock (tracker::Tracker::Update, TrackerConfig::decision_tolerance_ms =
/// 50 ms): the first line decides; a line at or past the next instant, or up to the tolerance
/// before it, decides; the next instant is then one step on (one step after the line when it
/// came a step or more late). At a decision instant the controller decides and the reply is
/// its action; a line between decision instants is passed to the controller to fuse
/// (StepInput::decision false; the lib Tracker keeps its own identical clock) and answered
/// with the command in force, the last decision's heading change, in the same grammar. A
/// caller at one line per step gets a decision on every line. Times are compared in integer
/// microseconds (t rounded to the nearest us), as the Tracker does.
///
/// Positions are relative to a local origin (README.md, "Local origin"): the first line that
/// parses fixes it per axis, its uav position rounded to a whole kOriginStepMm (ties away from
/// zero); every position is then rounded to whole mm and the origin subtracted in integer mm.
/// A position whose offset exceeds estimate::kMaxObservationMm (the library's range) is
/// refused with out_of_range:<field>; the controllers see the offsets only.

#include <cstdint>
#include <iosfwd>
#include <memory>
#include <string>
#include <string_view>

#include "sim/controller.hpp"

namespace mdptrack::guide {

class GuideSession {
 public:
  /// Takes the controller, resets it with `setup` (truth must be null: no oracle here).
  GuideSession(std::unique_ptr<sim::Controller> controller, const sim::ControllerSetup& setup);

  /// The answer line (without '\n') to one input line (without its '\n'). A line the reader
  /// cut at kMaxLineBytes is passed with too_long = true.
  [[nodiscard]] std::string Process(std::string_view line, bool too_long = false);

  /// Reads `in` to EOF, writing and flushing one answer per line to `out`. Returns the number
  /// of lines answered; in.bad() afterwards says the input could not be read to its end.
  size_t Run(std::istream& in, std::ostream& out);

 private:
  std::unique_ptr<sim::Controller> controller_;
  sim::ControllerSetup setup_;
  bool have_t_ = false;
  double last_t_s_ = 0.0;
  uint64_t next_decision_us_ = 0;
  int32_t in_force_q16_ = 0;  ///< The heading change of the last decision, rad Q16.
  bool have_origin_ = false;
  int64_t origin_x_mm_ = 0;  ///< The local origin, world frame, whole kOriginStepMm.
  int64_t origin_y_mm_ = 0;
};

}  // namespace mdptrack::guide
