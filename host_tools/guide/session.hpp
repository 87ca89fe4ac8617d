#pragma once
/// A `mdptrack guide` stream: one controller, fed line by line per protocol.hpp.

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
};

}  // namespace mdptrack::guide
