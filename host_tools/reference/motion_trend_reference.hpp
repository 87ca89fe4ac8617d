#pragma once
/// The double twin of the Tracker's motion trend and velocity lead (tracker::TrackerConfig:
/// steady_window_steps, steady_speed_change_q16, velocity_lead_steps): over the last W
/// estimates, the rollouts get the acceleration dv / W when the speed changed by more than the
/// band (else 0), and the frame takes the led velocity v + L dv / W when the velocity vector
/// changed by more than the band and the estimator does not hold the course (the led
/// velocity's course only at or above the hold speed). The same rule as the fixed-point
/// Tracker, in double: the one place host_tools computes it.

#include <cstdint>
#include <deque>

#include "mdptrack/tracker/tracker.hpp"
#include "reference/cv_kalman_reference.hpp"
#include "reference/geometry.hpp"

namespace mdptrack::reference {

/// The trend's parameters, in double.
struct MotionTrendReferenceConfig {
  int32_t window_steps = 8;     ///< W >= 1: the trend compares with the estimate W steps ago.
  double band_m_s = 1.5;        ///< A change of speed or velocity beyond this is not steady.
  int32_t lead_steps = 0;       ///< L: velocity lead, steps (0: no lead).
  double hold_speed_m_s = 0.0;  ///< The led velocity gives the course only at or above this.
};

/// The Tracker's trend parameters (its steady window and band, velocity lead and the
/// estimator's hold speed), converted exactly.
[[nodiscard]] MotionTrendReferenceConfig TrendConfigOf(const tracker::TrackerConfig& config);

/// The target's motion as the frame and the rollouts take it.
struct MotionReference {
  double speed_m_s = 0.0;      ///< The estimate's speed, or the led velocity's.
  double course_rad = 0.0;     ///< The estimate's course, or the led velocity's.
  double accel_m_s2 = 0.0;     ///< For the rollouts: dv / W, 0 when the speed is steady.
  bool speed_changed = false;  ///< |speed - speed W steps ago| > band.
  bool velocity_led = false;   ///< The frame takes the led velocity.
};

class MotionTrendReference {
 public:
  explicit MotionTrendReference(const MotionTrendReferenceConfig& config) : config_(config) {}
  /// Forgets the history (a new target).
  void Reset() { history_.clear(); }
  /// Records this step's estimate (a valid one) and reads the trend over the last W steps:
  /// steady (the estimate's own motion, acceleration 0) while fewer than W + 1 are recorded.
  [[nodiscard]] MotionReference PushAndRead(const TargetEstimateReference& estimate);

 private:
  struct Sample {
    double speed_m_s;
    Vec2 velocity_m_s;
  };
  MotionTrendReferenceConfig config_;
  std::deque<Sample> history_;  ///< The last W + 1 estimates, oldest first.
};

}  // namespace mdptrack::reference
