#pragma once
/// World frame -> target frame -> grid state (paper Sec. II and III).
///
/// The target frame has the target at the origin and its velocity along +x. With the target
/// course c (the angle of its velocity, CCW from world +x), the UAV at p_u and the target at
/// p_t, both in world millimetres:
///   (x, y) = R(-c) (p_u - p_t),   theta = heading_u - c (wrapped into [-pi, pi)).
/// (The paper writes R x_u - x_t; rotating the difference is the transform its Fig. 2 shows.)
///
/// The grid conventions are lib/model's: vertex ix sits at x = (ix - (nx - 1) / 2) * cell,
/// heading index k at theta = k * 2 pi / m CCW from +x, and the speed index is into
/// ModelParams::target_speed_mm_s (ascending).

#include <cstdint>

#include "mdptrack/fixed/angle.hpp"
#include "mdptrack/fixed/q.hpp"
#include "mdptrack/model/model_params.hpp"

namespace mdptrack::frame {

/// The UAV in the world frame.
struct UavPose {
  int32_t x_mm;  ///< World x (east), millimetres; any int32.
  int32_t y_mm;  ///< World y (north), millimetres; any int32.
  /// Heading through the air (the direction of the air velocity), CCW from world +x; in still
  /// air the course over ground.
  fixed::Angle heading;
};

/// The target estimate in the world frame (as lib/estimate produces it).
struct TargetMotion {
  int32_t x_mm;          ///< World x, millimetres; any int32.
  int32_t y_mm;          ///< World y, millimetres; any int32.
  fixed::Angle course;   ///< Direction of the target velocity (held when it is parked).
  fixed::Q16 speed_m_s;  ///< Target speed, m/s (Q16); negative values are treated as 0.
};

/// The air mass's velocity over the ground, world frame, millimetres per second (the
/// autopilot's wind estimate). tracker::Wind is this type.
struct Wind {
  int32_t x_mm_s;
  int32_t y_mm_s;
};

/// Largest accepted |component| of a Wind: 100 m/s, far above any wind a small UAV flies in;
/// keeps every velocity sum of RelativeToAirMass inside Q16 with margin.
inline constexpr int32_t kMaxWindMmS = 100000;

/// True when both components lie in [-kMaxWindMmS, kMaxWindMmS].
[[nodiscard]] bool WindInRange(const Wind& wind);

/// The target's motion relative to the air mass, which the target frame, the table speed and
/// the refinements use (the UAV flies at its airspeed through the air, so in the air mass's
/// frame the problem is the windless one of paper Sec. II).
struct AirRelativeMotion {
  /// Position unchanged (a common translation of UAV and target does not move the frame);
  /// course and speed of v - w, v = speed * (cos, sin)(course) of the ground motion.
  TargetMotion motion;
  /// The ground acceleration along the ground course, projected on the relative course
  /// (a * cos(course - relative course)), m/s^2 Q16, rounded to nearest.
  int32_t accel_q16;
  /// |v - w| * 1000 is below course_floor_mm_s: the relative course is not trusted and the
  /// ground course is kept (the frame does not spin on a target drifting with the wind).
  bool course_kept;
};

/// The target's motion through the air mass (see AirRelativeMotion). A zero wind returns the
/// ground motion and acceleration unchanged, bit for bit (no trigonometry runs). `wind` must
/// pass WindInRange (components are clamped to +-kMaxWindMmS otherwise); course_floor_mm_s
/// >= 0 (the estimator's hold speed). Error of the relative speed <= 2 LSB of Q16 (the
/// velocity components' roundings), of the course kAtan2MaxErrorBam32 plus what those LSBs
/// turn.
[[nodiscard]] AirRelativeMotion RelativeToAirMass(const TargetMotion& ground, int32_t accel_q16,
                                                  const Wind& wind, int32_t course_floor_mm_s);

/// The UAV in the target frame, continuous.
struct TargetFrameState {
  /// UAV position in the target frame, millimetres, rounded to nearest (ties away from 0).
  /// Exact to +-0.5 mm plus 2.8e-9 * (|dx| + |dy|) from the Q30 sine and cosine. Components of
  /// the world offset beyond int32 mm (2147 km) are clamped first; the result saturates at the
  /// int32 range, which is far outside any valid grid (half extent <= 1e9 mm).
  int32_t x_mm;
  int32_t y_mm;
  /// The same position in Q16 metres, rounded to nearest; saturated at +-32768 m.
  fixed::Q16 x_m;
  fixed::Q16 y_m;
  /// True when x_m or y_m saturated (the UAV is more than 32.7 km from the target).
  bool q16_saturated;
  /// UAV heading relative to the target course, exact (BAM32 difference).
  fixed::Angle theta;
  /// Target speed (never negative), m/s.
  fixed::Q16 speed_m_s;
};

/// Rotates and translates into the target frame. Total, no failure mode: any input is valid.
[[nodiscard]] TargetFrameState ToTargetFrame(const UavPose& uav, const TargetMotion& target);

/// A target-frame state given directly in target-frame metres (a sample state of a benchmark,
/// a test or a study, where no world frame exists): x_mm, y_mm are x_m, y_m in millimetres,
/// rounded to nearest (ties away from zero); q16_saturated is false; a negative speed is 0.
[[nodiscard]] TargetFrameState TargetFrameFromMetres(fixed::Q16 x_m, fixed::Q16 y_m,
                                                     fixed::Angle theta, fixed::Q16 speed_m_s);

/// The nearest grid state of a continuous target-frame state.
struct GridState {
  /// Nearest vertex, clamped into [0, grid_vertices_x/y): when in_grid is false these are the
  /// nearest in-grid vertex (safe to index with), NOT the UAV's state.
  int32_t ix;
  int32_t iy;
  /// Nearest heading index in [0, heading_count) (ties go counter-clockwise).
  int32_t heading;
  /// Nearest speed index in [0, target_speed_count) (ties go to the lower speed).
  int32_t speed_index;
  /// False when the nearest vertex lies outside the coarse grid: the caller must not use the
  /// policy (the Tracker turns toward the target instead).
  bool in_grid;
  /// True when the speed lies outside [target_speed_mm_s[0], target_speed_mm_s[count - 1]]:
  /// speed_index then is the end of the table (the nearest speed).
  bool speed_clamped;
};

/// Nearest-vertex, nearest-heading and nearest-speed quantisation. params should satisfy
/// model::Validate; for any other params the result is still defined (no division by zero,
/// no out-of-range read: counts are clamped to the model limits) but meaningless.
[[nodiscard]] GridState ToGridState(const TargetFrameState& state,
                                    const model::ModelParams& params);

/// The table speed of a speed (the speed part of ToGridState): the one nearest-speed rule of
/// mdptrack, used by the grid state, both refinements and their double references.
struct SpeedIndex {
  int32_t index;  ///< In [0, target_speed_count); 0 for an empty table.
  bool clamped;   ///< The speed lies outside [first, last] table speed (or the table is empty).
};
/// The index of the table speed nearest speed_m_s (m/s Q16, any value; a negative speed is
/// nearest the slowest), compared exactly (speed * 1000 against table mm/s * 2^16, no rounding);
/// a tie between two table speeds goes to the lower index (the slower speed).
/// params.target_speed_count is clamped to [0, kMaxTargetSpeeds].
[[nodiscard]] SpeedIndex NearestSpeedIndex(fixed::Q16 speed_m_s, const model::ModelParams& params);

/// True when speed_m_s (m/s Q16) is above the table's top speed
/// (target_speed_mm_s[target_speed_count - 1]), compared exactly as NearestSpeedIndex compares:
/// the table cannot serve it (the Tracker chases). False for an empty table (count clamped to
/// [0, kMaxTargetSpeeds] as there).
[[nodiscard]] bool AboveTableSpeed(fixed::Q16 speed_m_s, const model::ModelParams& params);

}  // namespace mdptrack::frame
