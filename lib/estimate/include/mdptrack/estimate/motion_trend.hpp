#pragma once
/// The motion trend: what the last W estimates say beyond the estimate itself, and the
/// target's motion for the frame that follows from it.
///
/// - Acceleration (for the refinement's rollouts): dv / W, where dv is the change of the speed
///   estimate over the last W = steady_window_steps steps (rounded to nearest), when |dv|
///   exceeds the band steady_speed_change_q16; otherwise, or with W or fewer estimates of
///   history, the speed counts as steady and the acceleration is 0 (speed noise is not
///   extrapolated).
/// - Velocity lead: when the velocity, as a vector, changed by more than the band over the
///   window and the estimator does not hold the course, the target moves at the led velocity
///   v + L dv / W (L = velocity_lead_steps, rounded to nearest, saturated) instead of v: its
///   speed, and its course unless the led speed is below the estimator's hold speed. Why: a
///   constant-velocity filter trails a constant acceleration a by a fixed lag; at
///   estimate::DefaultConfig() the Kalman filter's speed trails by 2.53 steps * a
///   (tracker_test DefaultLeadIsTheKalmanLagOnARamp), so L = 3. No lead while the course is
///   held: its direction is not trusted then (near a cycloid's cusp the held course points
///   back the way the target came).
#include <array>
#include <cstdint>

#include "mdptrack/estimate/estimate_types.hpp"
#include "mdptrack/fixed/angle.hpp"
#include "mdptrack/fixed/q.hpp"

namespace mdptrack::estimate {

/// Longest trend window and lead, steps (the history holds kMaxSteadyWindow + 1 estimates).
inline constexpr int32_t kMaxSteadyWindow = 32;

/// The trend's settings; the defaults are the Tracker's online mode.
struct MotionTrendConfig {
  /// Band on the change over the window (speed for the acceleration, velocity vector for the
  /// lead), m/s Q16, >= 0; default 1.5 m/s.
  int32_t steady_speed_change_q16 = 3 << 15;
  /// Window W, steps, 1..kMaxSteadyWindow; default 8.
  int32_t steady_window_steps = 8;
  /// Lead L, steps, 0..kMaxSteadyWindow (0: never led); default 3 (the Kalman lag, above).
  int32_t velocity_lead_steps = 3;
};

/// Why a MotionTrendConfig was refused.
enum class MotionTrendStatus : uint8_t {
  kOk = 0,
  kBadWindow,  ///< steady_window_steps outside 1..kMaxSteadyWindow.
  kBadBand,    ///< steady_speed_change_q16 negative.
  kBadLead,    ///< velocity_lead_steps outside 0..kMaxSteadyWindow.
};

/// Checks every field against its range (in the order of MotionTrendStatus).
[[nodiscard]] MotionTrendStatus Validate(const MotionTrendConfig& config);

/// What the estimate history says at one step. Default: steady (no history).
struct MotionTrendReading {
  int32_t accel_q16 = 0;          ///< Acceleration for the rollouts, m/s^2 Q16 (0 when steady).
  bool velocity_changed = false;  ///< |v - v(W steps ago)| > the band.
  int32_t dvx_q16 = 0;            ///< v - v(W steps ago), m/s Q16, saturated to int32.
  int32_t dvy_q16 = 0;
};

/// The target's motion over the ground as the motion stage publishes it (world frame).
/// When quality is kNone nothing else is valid (all zero).
struct GroundMotion {
  int32_t x_mm = 0;  ///< The estimate's position, mm (never led).
  int32_t y_mm = 0;
  fixed::Angle course;        ///< The led course, or the estimate's.
  fixed::Q16 speed_m_s;       ///< The led speed, or the estimate's, m/s.
  int32_t accel_q16 = 0;      ///< The trend's acceleration, m/s^2 Q16 (0 when steady).
  bool velocity_led = false;  ///< course and speed are the led velocity's.
  bool course_held = false;   ///< The estimator holds the course (slow or new target).
  EstimateQuality quality = EstimateQuality::kNone;
};

/// The estimate history (a ring of the last kMaxSteadyWindow + 1 estimates) and its reading.
class MotionTrend {
 public:
  /// Takes a config that passes Validate() and forgets the history; on any other status the
  /// trend keeps its previous config and history.
  [[nodiscard]] MotionTrendStatus Init(const MotionTrendConfig& config);
  /// Forgets the history (the next W estimates read steady).
  void Reset();
  /// Records one step's estimate and reads the trend over the last W steps.
  [[nodiscard]] MotionTrendReading Push(const TargetEstimate& estimate);
  /// The motion for the frame: the estimate, or its led velocity when `reading` asks for the
  /// lead (see the file comment). hold_below_speed_mm_s is the estimator's
  /// EstimatorConfig::hold_below_speed_mm_s: a led speed below it keeps the estimate's course.
  [[nodiscard]] GroundMotion Lead(const TargetEstimate& estimate, const MotionTrendReading& reading,
                                  int32_t hold_below_speed_mm_s) const;

  [[nodiscard]] const MotionTrendConfig& config() const { return config_; }

 private:
  /// One step of estimate history, m/s Q16.
  struct Sample {
    int32_t speed_q16;
    int32_t vx_q16;
    int32_t vy_q16;
  };
  static constexpr int32_t kSlots = kMaxSteadyWindow + 1;

  MotionTrendConfig config_{};
  std::array<Sample, kSlots> history_{};
  int32_t count_ = 0;  ///< Estimates held, 0..kSlots.
  int32_t next_ = 0;   ///< Slot of the next estimate.
};

/// The estimate as a GroundMotion: not led, acceleration 0.
[[nodiscard]] GroundMotion UnledMotion(const TargetEstimate& estimate);

}  // namespace mdptrack::estimate
