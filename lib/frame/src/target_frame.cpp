#include "mdptrack/frame/target_frame.hpp"

#include "mdptrack/fixed/rounding.hpp"
#include "mdptrack/fixed/sqrt.hpp"
#include "mdptrack/fixed/trig.hpp"

namespace mdptrack::frame {
namespace {

using fixed::RoundDiv;
using fixed::RoundShiftRight;
using fixed::SaturateToInt32;

// World offset component, clamped to +-(2^31 - 1) mm so each rotated product is < 2^61.
int64_t ClampedOffset(int32_t a_mm, int32_t b_mm) {
  const int64_t d = int64_t{a_mm} - b_mm;
  if (d > fixed::kInt32Max) return fixed::kInt32Max;
  if (d < -int64_t{fixed::kInt32Max}) return -int64_t{fixed::kInt32Max};
  return d;
}

// Nearest vertex index for a target-frame coordinate (mm), and whether it is on the grid.
struct Axis {
  int32_t index;
  bool inside;
};
Axis NearestVertex(int32_t coordinate_mm, int32_t cell_mm, int32_t vertices) {
  const int64_t half = (int64_t{vertices} - 1) / 2;
  const int64_t rel = RoundDiv(coordinate_mm, cell_mm);  // cell 0 saturates: outside
  const int64_t index = fixed::SaturatingAdd64(rel, half);
  if (vertices <= 0) return {0, false};
  if (index < 0) return {0, false};
  if (index >= vertices) return {vertices - 1, false};
  return {static_cast<int32_t>(index), true};
}

// The table's speed count clamped to [0, kMaxTargetSpeeds].
int32_t SpeedCount(const model::ModelParams& params) {
  const int32_t count = params.target_speed_count;
  return count > model::kMaxTargetSpeeds ? model::kMaxTargetSpeeds : count;
}

// Speeds are compared exactly in mm/s * 2^16: |speed| * 1000 < 2^41 and |table speed| * 2^16
// < 2^47.
int64_t SpeedMmSQ16(fixed::Q16 speed_m_s) { return int64_t{speed_m_s.raw()} * 1000; }
int64_t TableSpeedMmSQ16(const model::ModelParams& params, int32_t i) {
  return int64_t{params.target_speed_mm_s[i]} << 16;
}

}  // namespace

TargetFrameState ToTargetFrame(const UavPose& uav, const TargetMotion& target) {
  const int64_t dx = ClampedOffset(uav.x_mm, target.x_mm);
  const int64_t dy = ClampedOffset(uav.y_mm, target.y_mm);
  const fixed::SinCos<30> sc = fixed::SinCosQ30(target.course);
  const int64_t c = sc.cos.raw();
  const int64_t s = sc.sin.raw();
  // R(-c) (dx, dy) in mm * 2^30; |each term| < 2^61, so the sums fit int64.
  const int64_t x_num = dx * c + dy * s;
  const int64_t y_num = dy * c - dx * s;
  constexpr int64_t kMmQ30PerMetreQ16 = int64_t{1000} << 14;  // mm*2^30 -> m*2^16
  const int64_t x_q16 = RoundDiv(x_num, kMmQ30PerMetreQ16);
  const int64_t y_q16 = RoundDiv(y_num, kMmQ30PerMetreQ16);
  TargetFrameState out{};
  out.x_mm = SaturateToInt32(RoundShiftRight(x_num, 30));
  out.y_mm = SaturateToInt32(RoundShiftRight(y_num, 30));
  out.x_m = fixed::Q16::FromRaw(SaturateToInt32(x_q16));
  out.y_m = fixed::Q16::FromRaw(SaturateToInt32(y_q16));
  out.q16_saturated = x_q16 != out.x_m.raw() || y_q16 != out.y_m.raw();
  out.theta = uav.heading - target.course;
  out.speed_m_s = target.speed_m_s.raw() < 0 ? fixed::Q16() : target.speed_m_s;
  return out;
}

bool WindInRange(const Wind& wind) {
  return wind.x_mm_s >= -kMaxWindMmS && wind.x_mm_s <= kMaxWindMmS && wind.y_mm_s >= -kMaxWindMmS &&
         wind.y_mm_s <= kMaxWindMmS;
}

AirRelativeMotion RelativeToAirMass(const TargetMotion& ground, int32_t accel_q16, const Wind& wind,
                                    int32_t course_floor_mm_s) {
  AirRelativeMotion out{ground, accel_q16, false};
  if (wind.x_mm_s == 0 && wind.y_mm_s == 0) return out;
  const fixed::Q16 speed = ground.speed_m_s.raw() < 0 ? fixed::Q16() : ground.speed_m_s;
  const fixed::SinCos<30> sc = fixed::SinCosQ30(ground.course);
  // Each component: |v| <= 32768 m/s and |w| <= 100 m/s, so the difference fits Q16 unless
  // the ground speed is within 100 m/s of the Q16 limit (then it saturates).
  const int64_t rx =
      int64_t{fixed::MulTo<16>(speed, sc.cos).raw()} -
      fixed::Q16::FromMilli(fixed::Clamp(wind.x_mm_s, -kMaxWindMmS, kMaxWindMmS)).raw();
  const int64_t ry =
      int64_t{fixed::MulTo<16>(speed, sc.sin).raw()} -
      fixed::Q16::FromMilli(fixed::Clamp(wind.y_mm_s, -kMaxWindMmS, kMaxWindMmS)).raw();
  const auto rel_x = fixed::Q16::FromRaw(SaturateToInt32(rx));
  const auto rel_y = fixed::Q16::FromRaw(SaturateToInt32(ry));
  out.motion.speed_m_s = fixed::HypotQ(rel_x, rel_y);
  out.course_kept = out.motion.speed_m_s.ToMilli() < course_floor_mm_s;
  if (!out.course_kept) out.motion.course = fixed::Atan2(rel_y.raw(), rel_x.raw());
  const fixed::SinCos<30> turn = fixed::SinCosQ30(ground.course - out.motion.course);
  out.accel_q16 = fixed::MulTo<16>(fixed::Q16::FromRaw(accel_q16), turn.cos).raw();
  return out;
}

TargetFrameState TargetFrameFromMetres(fixed::Q16 x_m, fixed::Q16 y_m, fixed::Angle theta,
                                       fixed::Q16 speed_m_s) {
  TargetFrameState out{};
  out.x_mm = SaturateToInt32(x_m.ToMilli());
  out.y_mm = SaturateToInt32(y_m.ToMilli());
  out.x_m = x_m;
  out.y_m = y_m;
  out.q16_saturated = false;
  out.theta = theta;
  out.speed_m_s = speed_m_s.raw() < 0 ? fixed::Q16() : speed_m_s;
  return out;
}

SpeedIndex NearestSpeedIndex(fixed::Q16 speed_m_s, const model::ModelParams& params) {
  const int32_t count = SpeedCount(params);
  if (count <= 0) return {0, true};
  const int64_t speed = SpeedMmSQ16(speed_m_s);
  const auto table = [&params](int32_t i) { return TableSpeedMmSQ16(params, i); };
  int32_t best = 0;
  uint64_t best_distance = fixed::Magnitude(speed - table(0));
  for (int32_t i = 1; i < count; ++i) {  // <= kMaxTargetSpeeds iterations
    const uint64_t d = fixed::Magnitude(speed - table(i));
    if (d < best_distance) {
      best = i;
      best_distance = d;
    }
  }
  return {best, speed < table(0) || speed > table(count - 1)};
}

bool AboveTableSpeed(fixed::Q16 speed_m_s, const model::ModelParams& params) {
  const int32_t count = SpeedCount(params);
  return count > 0 && SpeedMmSQ16(speed_m_s) > TableSpeedMmSQ16(params, count - 1);
}

GridState ToGridState(const TargetFrameState& state, const model::ModelParams& params) {
  int32_t nx = params.grid_vertices_x;
  int32_t ny = params.grid_vertices_y;
  if (nx > model::kMaxGridVertices) nx = model::kMaxGridVertices;
  if (ny > model::kMaxGridVertices) ny = model::kMaxGridVertices;
  const Axis ax = NearestVertex(state.x_mm, params.cell_mm, nx);
  const Axis ay = NearestVertex(state.y_mm, params.cell_mm, ny);
  const SpeedIndex speed = NearestSpeedIndex(state.speed_m_s, params);
  GridState out{};
  out.ix = ax.index;
  out.iy = ay.index;
  out.in_grid = ax.inside && ay.inside;
  out.heading = state.theta.NearestHeadingIndex(params.heading_count);
  out.speed_index = speed.index;
  out.speed_clamped = speed.clamped;
  return out;
}

}  // namespace mdptrack::frame
