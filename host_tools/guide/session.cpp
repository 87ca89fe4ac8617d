#include "guide/session.hpp"

#include <istream>
#include <ostream>

#include "guide/protocol.hpp"

namespace mdptrack::guide {

GuideSession::GuideSession(std::unique_ptr<sim::Controller> controller,
                           const sim::ControllerSetup& setup)
    : controller_(std::move(controller)), setup_(setup) {
  setup_.truth = nullptr;
  controller_->Reset(setup_);
}

std::string GuideSession::Process(std::string_view line, bool too_long) {
  if (too_long) return FormatError("-1", "line_too_long");
  const ParseResult p = ParseGuideLine(line);
  if (!p.line) return FormatError(p.t_echo, p.reason);
  const GuideLine& g = *p.line;
  if (have_t_ && !(g.t_s > last_t_s_)) return FormatError(p.t_echo, "time_not_increasing");
  have_t_ = true;
  last_t_s_ = g.t_s;
  sim::StepInput in;
  in.t_s = g.t_s;
  if (g.has_obs) in.obs_m = sim::Vec2{g.obs_x_m, g.obs_y_m};
  in.uav_position_m = {g.uav_x_m, g.uav_y_m};
  in.uav_heading_rad = g.uav_heading_rad;
  const double change = sim::QuantiseHeadingChange(controller_->Decide(in), setup_.airframe);
  return FormatAnswer(g.t_text, change);
}

size_t GuideSession::Run(std::istream& in, std::ostream& out) {
  std::string line;
  bool too_long = false;
  size_t n = 0;
  while (ReadBoundedLine(in, line, kMaxLineBytes, &too_long)) {
    out << Process(line, too_long) << '\n';
    out.flush();
    ++n;
  }
  return n;
}

}  // namespace mdptrack::guide
