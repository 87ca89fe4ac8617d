#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <numbers>
#include <optional>
#include <random>

#include "mdptrack/estimate/cv_kalman.hpp"
#include "mdptrack/tracker/tracker.hpp"
#include "reference/cv_kalman_reference.hpp"
#include "reference/frame_reference.hpp"
#include "reference/motion_trend_reference.hpp"
#include "support/small_models.hpp"

// CppUTest last: its leak detector redefines operator new.
#include <CppUTest/TestHarness.h>

namespace model = mdptrack::model;
namespace estimate = mdptrack::estimate;
using mdptrack::reference::CvKalmanReference;
using mdptrack::reference::GridStateReference;
using mdptrack::reference::MotionReference;
using mdptrack::reference::MotionTrendReference;
using mdptrack::reference::MotionTrendReferenceConfig;
using mdptrack::reference::NearestGridState;
using mdptrack::reference::TargetEstimateReference;
using mdptrack::reference::Vec2;

TEST_GROUP(FrameReference){};

TEST(FrameReference, NearestStateInTheTargetFrame) {
  const model::ModelParams p = mdptrack::test::Table1With(5, 5, {0, 5000});
  CHECK(model::Validate(p) == model::ModelStatus::kOk);
  // Target at (100, 100) moving north (+y), so the target frame's +x is world +y. The UAV
  // at world offset (-12, 24) sits at R(-90 deg) (-12, 24) = (24, 12) in the target frame:
  // 2 cells ahead, 1 cell to the left (vertex (4, 3) of the 5 x 5 grid).
  const GridStateReference s = NearestGridState(p, {88.0, 124.0}, std::numbers::pi / 2.0 + 0.01,
                                                {100.0, 100.0}, std::numbers::pi / 2.0, 4.2);
  CHECK(s.in_grid);
  LONGS_EQUAL(2 + 2, s.ix);
  LONGS_EQUAL(2 + 1, s.iy);
  LONGS_EQUAL(0, s.heading);
  LONGS_EQUAL(1, s.speed_index);
  DOUBLES_EQUAL(24.0, s.position_m.x, 1e-12);
  DOUBLES_EQUAL(12.0, s.position_m.y, 1e-12);
  // Heading just below 0 wraps to the last index; far away is off the grid.
  const GridStateReference w =
      NearestGridState(p, {100.0, 100.0}, -0.099, {100.0, 100.0}, 0.0, 0.0);
  LONGS_EQUAL(63, w.heading);
  LONGS_EQUAL(0, w.speed_index);
  const GridStateReference off = NearestGridState(p, {131.0, 100.0}, 0.0, {100.0, 100.0}, 0.0, 0.0);
  CHECK_FALSE(off.in_grid);
  // Beyond the fastest table speed: the last one.
  LONGS_EQUAL(1, NearestGridState(p, {100.0, 100.0}, 0.0, {100.0, 100.0}, 0.0, 40.0).speed_index);
}

namespace {

// The fixed-point filter's estimate against its twin's: 5 mm and 5 mm/s (the reason is at
// each test), the same heading hold; the worst errors so far are kept.
void CheckKalmanTwin(const estimate::TargetEstimate& f, const TargetEstimateReference& e,
                     double* worst_position_m, double* worst_velocity_m_s) {
  const double position_error_m =
      std::hypot(f.x_mm / 1000.0 - e.position_m.x, f.y_mm / 1000.0 - e.position_m.y);
  const double velocity_error_m_s = std::hypot(f.vx_m_s.raw() / 65536.0 - e.velocity_m_s.x,
                                               f.vy_m_s.raw() / 65536.0 - e.velocity_m_s.y);
  CHECK(position_error_m < 0.005);
  CHECK(velocity_error_m_s < 0.005);
  CHECK_EQUAL(f.course_held, e.course_held);
  *worst_position_m = std::max(*worst_position_m, position_error_m);
  *worst_velocity_m_s = std::max(*worst_velocity_m_s, velocity_error_m_s);
}

}  // namespace

TEST_GROUP(CvKalmanReference){};

// The twin against lib/estimate's filter, open loop: the same observations (whole millimetres,
// as the Tracker sees them), with dropouts and one outlier, at the paper's noise and at 10 m
// with the noise learned from the default prior. The fixed-point filter publishes whole
// millimetres (0.7 mm at most in 2-D) and Q16 velocities; its own rounding adds less:
// measured 0.7 mm and < 0.1 mm/s over 300 steps. The bounds, 5 mm and 5 mm/s, are far below
// the observation noise, and the gate and the heading hold must decide alike. The learned
// noise votes on exact millimetre probes in both; the Q16 variance rounds each step by at
// most half an LSB (1.5e-5 m^2 relative to R >= 0.01 m^2), so a vote differs only for a probe
// within that of the median: the learned variances must agree within 0.1%.
TEST(CvKalmanReference, FollowsTheFixedPointFilterOpenLoop) {
  int32_t compared = 0;
  for (const double sigma_m : {2.236, 10.0}) {
    estimate::EstimatorConfig config = estimate::DefaultConfig();
    estimate::CvKalmanFilter fixed(config);
    CvKalmanReference twin(config);
    std::mt19937_64 rng(7);
    std::normal_distribution<double> noise_m(0.0, sigma_m);
    double worst_position_m = 0.0;
    double worst_velocity_m_s = 0.0;
    double worst_r = 0.0;
    for (int32_t k = 0; k < 300; ++k) {
      // A target at 6 m/s turning slowly, parked for the last 60 steps.
      const double t_s = k < 240 ? k : 240.0;
      const Vec2 truth{6.0 * 40.0 * std::sin(t_s / 40.0),
                       6.0 * 40.0 * (1.0 - std::cos(t_s / 40.0))};
      const bool dropout = k % 37 == 5 || k % 37 == 6;
      std::optional<Vec2> obs_m;
      if (!dropout) {
        const double outlier_m = k == 100 ? 8.0 * 5.0 * sigma_m : 0.0;
        const estimate::Observation obs{
            static_cast<int32_t>(std::lround((truth.x + noise_m(rng) + outlier_m) * 1000.0)),
            static_cast<int32_t>(std::lround((truth.y + noise_m(rng)) * 1000.0))};
        obs_m = Vec2{obs.x_mm / 1000.0, obs.y_mm / 1000.0};
        static_cast<void>(fixed.Step(obs));
      } else {
        static_cast<void>(fixed.Predict());
      }
      const TargetEstimateReference e = twin.Step(obs_m);
      const estimate::TargetEstimate& f = fixed.estimate();
      CHECK(e.valid);
      const double position_error_m =
          std::hypot(f.x_mm / 1000.0 - e.position_m.x, f.y_mm / 1000.0 - e.position_m.y);
      const double velocity_error_m_s = std::hypot(f.vx_m_s.raw() / 65536.0 - e.velocity_m_s.x,
                                                   f.vy_m_s.raw() / 65536.0 - e.velocity_m_s.y);
      const double r_error =
          std::abs(fixed.observation_noise().r_m2().raw() / 65536.0 / twin.learned_r_m2() - 1.0);
      CHECK(position_error_m < 0.005);
      CHECK(velocity_error_m_s < 0.005);
      CHECK(r_error < 0.001);
      CHECK_EQUAL(f.course_held, e.course_held);
      worst_position_m = std::max(worst_position_m, position_error_m);
      worst_velocity_m_s = std::max(worst_velocity_m_s, velocity_error_m_s);
      worst_r = std::max(worst_r, r_error);
      ++compared;
    }
    // The learner moved: a twin that ignored it would not have been compared.
    CHECK(std::abs(std::sqrt(twin.learned_r_m2()) / sigma_m - 1.0) < 0.3);
    std::printf(
        "\nkalman twin, sigma %.1f m, worst over 300 steps: position %.4f m, velocity %.4f m/s, "
        "learned R %.2e\n",
        sigma_m, worst_position_m, worst_velocity_m_s, worst_r);
  }
  LONGS_EQUAL(600, compared);
}

// A fix with its own sigma: the twin fuses it with that sigma as the filter does.
TEST(CvKalmanReference, UsesTheFixsOwnSigma) {
  estimate::CvKalmanFilter fixed(estimate::DefaultConfig());
  CvKalmanReference twin(estimate::DefaultConfig());
  for (int32_t k = 0; k < 40; ++k) {
    const int32_t sigma_mm = k % 3 == 0 ? 0 : 500 * (k % 7 + 1);
    const estimate::Observation obs{4000 * k + (k % 5) * 700, (k % 4) * 900, sigma_mm};
    static_cast<void>(fixed.Step(obs));
    const TargetEstimateReference e =
        twin.Step(Vec2{obs.x_mm / 1000.0, obs.y_mm / 1000.0}, 1.0, sigma_mm / 1000.0);
    LONGS_EQUAL(sigma_mm > 0 ? sigma_mm : fixed.observation_noise().sigma_mm(),
                fixed.estimate().obs_sigma_mm);
    const estimate::TargetEstimate& f = fixed.estimate();
    CHECK(std::hypot(f.x_mm / 1000.0 - e.position_m.x, f.y_mm / 1000.0 - e.position_m.y) < 0.005);
  }
}

// The same at irregular intervals: 50 Hz, 10 Hz, 1 Hz, 0.2 Hz and a 7.3 s dropout in one call,
// the interval of each call drawn from that list. The bounds are the ones above (measured
// 0.7 mm and 1e-4 m/s: Q16 resolves the interval to 15 us, which the twin does not round).
TEST(CvKalmanReference, FollowsTheFixedPointFilterAtAnyInterval) {
  estimate::EstimatorConfig config = estimate::DefaultConfig();
  estimate::CvKalmanFilter fixed(config);
  CvKalmanReference twin(config);
  std::mt19937_64 rng(8);
  std::normal_distribution<double> noise_m(0.0, 2.236);
  const int64_t intervals_us[] = {20000, 100000, 1000000, 5000000, 7300000, 100000, 20000};
  int64_t t_us = 0;
  double worst_position_m = 0.0;
  double worst_velocity_m_s = 0.0;
  int32_t compared = 0;
  for (int32_t k = 0; k < 400; ++k) {
    const int64_t dt_us = k == 0 ? 0 : intervals_us[(k / 20 + k) % 7];
    t_us += dt_us;
    const double t_s = static_cast<double>(t_us) * 1e-6;
    const Vec2 truth{6.0 * t_s, 40.0 * std::sin(t_s / 30.0)};
    const bool dropout = dt_us == 7300000;
    std::optional<Vec2> obs_m;
    if (!dropout) {
      const estimate::Observation obs{
          static_cast<int32_t>(std::lround((truth.x + noise_m(rng)) * 1000.0)),
          static_cast<int32_t>(std::lround((truth.y + noise_m(rng)) * 1000.0))};
      obs_m = Vec2{obs.x_mm / 1000.0, obs.y_mm / 1000.0};
      static_cast<void>(fixed.Step(obs, dt_us));
    } else {
      static_cast<void>(fixed.Predict(dt_us));
    }
    const TargetEstimateReference e = twin.Step(obs_m, static_cast<double>(dt_us) * 1e-6);
    CheckKalmanTwin(fixed.estimate(), e, &worst_position_m, &worst_velocity_m_s);
    ++compared;
  }
  std::printf(
      "\nkalman twin, any interval, worst over %d calls: position %.4f m, velocity %.4f m/s\n",
      static_cast<int>(compared), worst_position_m, worst_velocity_m_s);
  LONGS_EQUAL(400, compared);
}

TEST_GROUP(MotionTrendReference){};

namespace {

TargetEstimateReference MovingEast(double speed_m_s, bool course_held = false) {
  TargetEstimateReference e;
  e.valid = true;
  e.velocity_m_s = {speed_m_s, 0.0};
  e.speed_m_s = speed_m_s;
  e.course_held = course_held;
  return e;
}

}  // namespace

// The Tracker's defaults: W 8, band 1.5 m/s, lead 3 steps, hold below 1.5 m/s.
TEST(MotionTrendReference, TakesTheTrackersDefaults) {
  const MotionTrendReferenceConfig c =
      mdptrack::reference::TrendConfigOf(mdptrack::tracker::DefaultConfig(model::Table1Params()));
  LONGS_EQUAL(8, c.window_steps);
  DOUBLES_EQUAL(1.5, c.band_m_s, 0.0);
  LONGS_EQUAL(3, c.lead_steps);
  DOUBLES_EQUAL(1.5, c.hold_speed_m_s, 0.0);
}

TEST(MotionTrendReference, SteadyUntilTheWindowFillsThenLeadsARamp) {
  MotionTrendReference trend({8, 1.5, 3, 1.5});
  // 0.5 m/s per step from 2 m/s: the first 8 estimates have no estimate W steps back.
  int32_t led = 0;
  for (int32_t k = 0; k < 12; ++k) {
    const double v = 2.0 + 0.5 * k;
    const MotionReference m = trend.PushAndRead(MovingEast(v));
    if (k < 8) {
      CHECK_FALSE(m.speed_changed);
      CHECK_FALSE(m.velocity_led);
      DOUBLES_EQUAL(0.0, m.accel_m_s2, 0.0);
      DOUBLES_EQUAL(v, m.speed_m_s, 0.0);
      continue;
    }
    // dv = 4 m/s over 8 steps: acceleration 0.5 m/s^2, led speed v + 3 * 4 / 8.
    CHECK(m.speed_changed);
    CHECK(m.velocity_led);
    DOUBLES_EQUAL(0.5, m.accel_m_s2, 1e-12);
    DOUBLES_EQUAL(v + 1.5, m.speed_m_s, 1e-12);
    DOUBLES_EQUAL(0.0, m.course_rad, 0.0);
    ++led;
  }
  LONGS_EQUAL(4, led);
  // Reset forgets the history: steady again.
  trend.Reset();
  CHECK_FALSE(trend.PushAndRead(MovingEast(20.0)).speed_changed);
}

TEST(MotionTrendReference, NoLeadWhileTheCourseIsHeldOrTheChangeIsInsideTheBand) {
  MotionTrendReference held({2, 1.5, 3, 1.5});
  MotionReference m;
  for (const double v : {0.0, 1.0, 2.0}) m = held.PushAndRead(MovingEast(v, true));
  CHECK(m.speed_changed);  // 2 m/s over 2 steps: the rollouts still get the acceleration.
  DOUBLES_EQUAL(1.0, m.accel_m_s2, 1e-12);
  CHECK_FALSE(m.velocity_led);
  DOUBLES_EQUAL(2.0, m.speed_m_s, 0.0);
  MotionTrendReference small({2, 1.5, 3, 1.5});
  for (const double v : {5.0, 5.7, 6.4}) m = small.PushAndRead(MovingEast(v));
  CHECK_FALSE(m.speed_changed);  // 1.4 m/s: inside the band.
  CHECK_FALSE(m.velocity_led);
  DOUBLES_EQUAL(0.0, m.accel_m_s2, 0.0);
}

TEST(MotionTrendReference, TheLedCourseOnlyAtOrAboveTheHoldSpeed) {
  // Decelerating east to 0.5 m/s: the led velocity 0.5 - 3 * 2 / 2 < 0 points west, but its
  // speed, 2.5 m/s, is above the hold speed, so the frame turns to it.
  MotionTrendReference trend({2, 1.5, 3, 1.5});
  MotionReference m;
  for (const double v : {2.5, 1.5, 0.5}) m = trend.PushAndRead(MovingEast(v));
  CHECK(m.velocity_led);
  DOUBLES_EQUAL(2.5, m.speed_m_s, 1e-12);
  DOUBLES_EQUAL(std::numbers::pi, std::abs(m.course_rad), 1e-12);
  // With a lead of 1 step the led speed is 0.5 - 1 = |-0.5| m/s, below the hold speed: the
  // course stays the estimate's.
  MotionTrendReference slow({2, 1.5, 1, 1.5});
  for (const double v : {2.5, 1.5, 0.5}) m = slow.PushAndRead(MovingEast(v));
  CHECK(m.velocity_led);
  DOUBLES_EQUAL(0.5, m.speed_m_s, 1e-12);
  DOUBLES_EQUAL(0.0, m.course_rad, 0.0);
}

TEST_GROUP(AirRelativeMotionReference){};

// lib/frame's air-relative motion against its double twin on random ground motions and winds
// (both up to 20 m/s). Tolerances: speed 3 LSB of Q16 (each velocity component rounds twice:
// the Q30 product and the wind's mm/s -> Q16, and the hypot once); course 3 LSB over the
// relative speed in rad plus 1e-8 (the CORDIC); acceleration 1 LSB plus |a| times that course
// error. Within the speed tolerance of the floor the two may keep the course differently: such
// samples are counted, not compared.
TEST(AirRelativeMotionReference, FollowsTheFixedPointFrameOpenLoop) {
  namespace fixed = mdptrack::fixed;
  namespace frame = mdptrack::frame;
  std::mt19937_64 rng(31);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  constexpr double kLsb = 1.0 / 65536.0;
  constexpr double kBamToRad = 2.0 * std::numbers::pi / 4294967296.0;
  int compared = 0;
  int near_floor = 0;
  for (int i = 0; i < 20000; ++i) {
    const auto course = fixed::Angle::FromBam32(static_cast<int32_t>(rng()));
    const auto speed = fixed::Q16::FromRaw(static_cast<int32_t>((unit(rng) + 1.0) * 10.0 * 65536));
    const auto accel_q16 = static_cast<int32_t>(unit(rng) * 65536);
    const frame::Wind wind{static_cast<int32_t>(unit(rng) * 20000),
                           static_cast<int32_t>(unit(rng) * 20000)};
    const frame::AirRelativeMotion lib =
        frame::RelativeToAirMass({0, 0, course, speed}, accel_q16, wind, 1500);
    const mdptrack::reference::AirRelativeMotionReference twin =
        mdptrack::reference::RelativeToAirMassReference(
            course.raw_bam32() * kBamToRad, speed.raw() * kLsb, accel_q16 * kLsb,
            {wind.x_mm_s * 1e-3, wind.y_mm_s * 1e-3}, 1.5);
    if (std::fabs(twin.speed_m_s - 1.5) < 3 * kLsb) {
      ++near_floor;
      continue;
    }
    ++compared;
    CHECK_EQUAL(twin.course_kept, lib.course_kept);
    DOUBLES_EQUAL(twin.speed_m_s, lib.motion.speed_m_s.raw() * kLsb, 3 * kLsb);
    const double course_error_rad = 3 * kLsb / std::max(twin.speed_m_s, 1.5) + 1e-8;
    const double lib_course_rad = lib.motion.course.raw_bam32() * kBamToRad;
    DOUBLES_EQUAL(0.0, mdptrack::reference::WrapPi(lib_course_rad - twin.course_rad),
                  course_error_rad);
    DOUBLES_EQUAL(twin.accel_m_s2, lib.accel_q16 * kLsb,
                  kLsb + std::fabs(twin.accel_m_s2) * course_error_rad);
  }
  // Nothing passes by omission: nearly every sample was compared.
  CHECK(compared > 19900);
  std::printf("\nair_relative_near_floor: %d of 20000\n", near_floor);
}
