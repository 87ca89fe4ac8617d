#include "guide/session.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <istream>
#include <limits>
#include <numbers>
#include <ostream>

#include "guide/protocol.hpp"
#include "mdptrack/estimate/observation.hpp"
#include "mdptrack/fixed/angle.hpp"
#include "mdptrack/tracker/tracker.hpp"

namespace mdptrack::guide {
namespace {

static_assert(kMaxOffsetM * 1000.0 == static_cast<double>(estimate::kMaxObservationMm),
              "the protocol's offset range is the library's observation range");

// The double's exact value in mm, rounded to nearest with ties away from zero (the firmware
// rounds its exact decimal the same way). |v| <= 1e7 m, so v * 1000 needs at most 53 + 10
// significand bits: exact in a long double of 64 bits or more.
static_assert(std::numeric_limits<long double>::digits >= 63, "exact mm rounding");
int64_t RoundToMm(double v_m) { return std::llroundl(static_cast<long double>(v_m) * 1000.0L); }

// The nearest multiple of kOriginStepMm, ties away from zero.
int64_t OriginOf(int64_t mm) {
  const int64_t steps = (std::llabs(mm) + kOriginStepMm / 2) / kOriginStepMm;
  return (mm < 0 ? -steps : steps) * kOriginStepMm;
}

bool OffsetInRange(double v_m, int64_t origin_mm) {
  return std::llabs(RoundToMm(v_m) - origin_mm) <= int64_t{estimate::kMaxObservationMm};
}

}  // namespace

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
  if (!have_origin_) {
    have_origin_ = true;
    origin_x_mm_ = OriginOf(RoundToMm(g.uav_x_m));
    origin_y_mm_ = OriginOf(RoundToMm(g.uav_y_m));
  }
  // In field order, as the parser reports its first bad field.
  if (g.has_obs && !OffsetInRange(g.obs_x_m, origin_x_mm_)) {
    return FormatError(p.t_echo, "out_of_range:obs_x");
  }
  if (g.has_obs && !OffsetInRange(g.obs_y_m, origin_y_mm_)) {
    return FormatError(p.t_echo, "out_of_range:obs_y");
  }
  if (!OffsetInRange(g.uav_x_m, origin_x_mm_)) return FormatError(p.t_echo, "out_of_range:uav_x");
  if (!OffsetInRange(g.uav_y_m, origin_y_mm_)) return FormatError(p.t_echo, "out_of_range:uav_y");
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
  // Exact: the origin is a whole number of metres and the difference is representable, so
  // the controllers' mm rounding of an offset equals the rounded position less the origin.
  const double origin_x_m = static_cast<double>(origin_x_mm_ / 1000);
  const double origin_y_m = static_cast<double>(origin_y_mm_ / 1000);
  sim::StepInput in;
  in.t_s = g.t_s;
  if (g.has_obs) in.obs_m = sim::Vec2{g.obs_x_m - origin_x_m, g.obs_y_m - origin_y_m};
  in.uav_position_m = {g.uav_x_m - origin_x_m, g.uav_y_m - origin_y_m};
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
