#include "guide/session.hpp"

#include <algorithm>
#include <cmath>
#include <istream>
#include <numbers>
#include <ostream>

#include "guide/protocol.hpp"
#include "mdptrack/fixed/angle.hpp"
#include "mdptrack/tracker/tracker.hpp"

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
  // The lib Tracker's decision clock (tracker.cpp), in microseconds: the first line decides;
  // a line at or past the next instant less the tolerance decides; the next instant is one
  // step on, or one step after a line late by a step or more.
  const auto t_us = static_cast<uint64_t>(std::llround(g.t_s * 1e6));
  const auto step_us =
      static_cast<uint64_t>(std::max<int64_t>(1, std::llround(setup_.airframe.step_s * 1e6)));
  const auto tolerance_us =
      static_cast<uint64_t>(tracker::TrackerConfig{}.decision_tolerance_ms) * 1000U;
  const bool decision = !have_t_ || t_us + tolerance_us >= next_decision_us_;
  if (!have_t_) next_decision_us_ = t_us;
  if (decision) {
    next_decision_us_ = t_us + tolerance_us >= next_decision_us_ + step_us
                            ? t_us + step_us
                            : next_decision_us_ + step_us;
  }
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
