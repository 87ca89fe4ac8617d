#include "guide/session.hpp"

#include <algorithm>
#include <cmath>
#include <istream>
#include <numbers>
#include <ostream>

#include "guide/protocol.hpp"
#include "mdptrack/fixed/angle.hpp"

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
  const auto t_ns = static_cast<int64_t>(std::llround(g.t_s * 1e9));
  const int64_t step_ns = std::max<int64_t>(1, std::llround(setup_.airframe.step_s * 1e9));
  const int64_t slack_ns = step_ns / 20;
  const bool decision = !have_t_ || t_ns >= next_decision_ns_ - slack_ns;
  if (!have_t_) first_t_ns_ = t_ns;
  have_t_ = true;
  last_t_s_ = g.t_s;
  sim::StepInput in;
  in.t_s = g.t_s;
  if (g.has_obs) in.obs_m = sim::Vec2{g.obs_x_m, g.obs_y_m};
  in.uav_position_m = {g.uav_x_m, g.uav_y_m};
  in.uav_heading_rad = g.uav_heading_rad;
  if (g.has_wind) in.wind_m_s = sim::Vec2{g.wind_x_m_s, g.wind_y_m_s};
  in.obs_sigma_m = g.obs_sigma_m;
  in.decision = decision;
  const double change = controller_->Decide(in);
  if (decision) {
    // The action's Q16 heading change as the lib builds it (fixed::Angle of the action), so
    // a double controller prints what a fixed-point one would.
    const int32_t steps = sim::NearestActionSteps(change, setup_.airframe);
    const auto heading_count = static_cast<int32_t>(
        std::llround(2.0 * std::numbers::pi / setup_.airframe.heading_step_rad));
    in_force_q16_ = fixed::Angle::FromHeadingIndex(steps, heading_count).ToRadQ16().raw();
    next_decision_ns_ = first_t_ns_ + ((t_ns - first_t_ns_ + slack_ns) / step_ns + 1) * step_ns;
  }
  return FormatAnswer(g.t_text, in_force_q16_);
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
