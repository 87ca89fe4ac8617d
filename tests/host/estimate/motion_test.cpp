// Portable tests of the motion stage (host under CppUTest, firmware under tests/firmware/unit):
// the motion trend's configuration checks, its acceleration and velocity lead on exact ramps,
// and the MotionEstimator's choice of estimator (bit-identical to the estimator run alone)
// and trend use.
#include <array>
#include <cstdint>

#include "mdptrack/estimate/cv_kalman.hpp"
#include "mdptrack/estimate/estimate_types.hpp"
#include "mdptrack/estimate/finite_difference.hpp"
#include "mdptrack/estimate/motion_estimator.hpp"
#include "mdptrack/estimate/motion_trend.hpp"
#include "mdptrack/estimate/observation.hpp"
#include "mdptrack/fixed/angle.hpp"
#include "mdptrack/fixed/q.hpp"

// Last: CppUTest's leak-detection macros redefine new.
#include <CppUTest/TestHarness.h>

namespace {

namespace estimate = mdptrack::estimate;
using estimate::EstimateQuality;
using estimate::EstimateStatus;
using estimate::GroundMotion;
using estimate::kMaxSteadyWindow;
using estimate::MotionTrend;
using estimate::MotionTrendConfig;
using estimate::MotionTrendReading;
using estimate::MotionTrendStatus;
using estimate::TargetEstimate;
using mdptrack::fixed::Angle;
using mdptrack::fixed::Q16;

// A tracking estimate at (x_mm, 0) with velocity (vx, vy) m/s Q16; speed |v| for an axis
// velocity (the only case the ramps below need exactly).
TargetEstimate Moving(int32_t x_mm, int32_t vx_q16, int32_t vy_q16) {
  TargetEstimate e{};
  e.x_mm = x_mm;
  e.vx_m_s = Q16::FromRaw(vx_q16);
  e.vy_m_s = Q16::FromRaw(vy_q16);
  e.speed_m_s =
      Q16::FromRaw(vx_q16 != 0 ? (vx_q16 < 0 ? -vx_q16 : vx_q16) : (vy_q16 < 0 ? -vy_q16 : vy_q16));
  e.course = Angle();
  e.quality = EstimateQuality::kTracking;
  return e;
}

constexpr int32_t kHoldMm_s = 1500;  // estimate::DefaultConfig()'s hold speed.

}  // namespace

TEST_GROUP(MotionTrend){};

TEST(MotionTrend, ValidateRefusesEachFieldOutsideItsRange) {
  const MotionTrendConfig base{};
  LONGS_EQUAL(3 << 15, base.steady_speed_change_q16);  // The documented defaults.
  LONGS_EQUAL(8, base.steady_window_steps);
  LONGS_EQUAL(3, base.velocity_lead_steps);
  CHECK(estimate::Validate(base) == MotionTrendStatus::kOk);
  for (const int32_t window : std::array<int32_t, 3>{0, -1, kMaxSteadyWindow + 1}) {
    MotionTrendConfig config = base;
    config.steady_window_steps = window;
    CHECK(estimate::Validate(config) == MotionTrendStatus::kBadWindow);
  }
  MotionTrendConfig config = base;
  config.steady_speed_change_q16 = -1;
  CHECK(estimate::Validate(config) == MotionTrendStatus::kBadBand);
  for (const int32_t lead : std::array<int32_t, 2>{-1, kMaxSteadyWindow + 1}) {
    config = base;
    config.velocity_lead_steps = lead;
    CHECK(estimate::Validate(config) == MotionTrendStatus::kBadLead);
  }
  // The range ends are accepted.
  config = base;
  config.steady_window_steps = kMaxSteadyWindow;
  config.steady_speed_change_q16 = 0;
  config.velocity_lead_steps = kMaxSteadyWindow;
  CHECK(estimate::Validate(config) == MotionTrendStatus::kOk);
  config.steady_window_steps = 1;
  config.velocity_lead_steps = 0;
  CHECK(estimate::Validate(config) == MotionTrendStatus::kOk);
  // A refused Init keeps the previous config.
  MotionTrend trend;
  CHECK(trend.Init(base) == MotionTrendStatus::kOk);
  config = base;
  config.steady_window_steps = 0;
  CHECK(trend.Init(config) == MotionTrendStatus::kBadWindow);
  LONGS_EQUAL(8, trend.config().steady_window_steps);
}

// 0.5 m/s^2 along +x, exact: v_k = k / 2 m/s. With W = 8 the change over the window is 4 m/s
// (above the 1.5 m/s band) from the ninth estimate on: acceleration 4 / 8 = 0.5 m/s^2 exactly,
// and the led speed v + 3 * 4 / 8 = v + 1.5 m/s, course along +x.
TEST(MotionTrend, RampGivesTheAccelerationAndTheLeadAfterTheWindow) {
  MotionTrend trend;
  CHECK(trend.Init(MotionTrendConfig{}) == MotionTrendStatus::kOk);
  for (int32_t k = 0; k < 30; ++k) {
    const int32_t v_q16 = k << 15;
    const TargetEstimate e = Moving(250 * k * k, v_q16, 0);
    const MotionTrendReading reading = trend.Push(e);
    const GroundMotion motion = trend.Lead(e, reading, kHoldMm_s);
    LONGS_EQUAL(e.x_mm, motion.x_mm);  // The position is never led.
    CHECK(motion.quality == EstimateQuality::kTracking);
    if (k < 8) {  // W or fewer estimates: steady, the estimate as it is.
      LONGS_EQUAL(0, reading.accel_q16);
      CHECK_FALSE(reading.velocity_changed);
      CHECK_FALSE(motion.velocity_led);
      LONGS_EQUAL(v_q16, motion.speed_m_s.raw());
      continue;
    }
    LONGS_EQUAL(1 << 15, reading.accel_q16);
    LONGS_EQUAL(4 << 16, reading.dvx_q16);
    LONGS_EQUAL(0, reading.dvy_q16);
    CHECK(reading.velocity_changed);
    CHECK(motion.velocity_led);
    LONGS_EQUAL(1 << 15, motion.accel_q16);
    // Hypot of an axis vector is exact.
    LONGS_EQUAL(v_q16 + (3 << 15), motion.speed_m_s.raw());
    LONGS_EQUAL(0, motion.course.raw_bam32());
  }
}

// A change of exactly the band is steady (the test is strict), one LSB more is not.
TEST(MotionTrend, ChangeOfExactlyTheBandIsSteady) {
  for (const int32_t extra_q16 : std::array<int32_t, 2>{0, 1}) {
    MotionTrend trend;
    CHECK(trend.Init(MotionTrendConfig{}) == MotionTrendStatus::kOk);
    const int32_t v0_q16 = 5 << 16;
    for (int32_t k = 0; k < 8; ++k) (void)trend.Push(Moving(0, v0_q16, 0));
    const int32_t v_q16 = v0_q16 + (3 << 15) + extra_q16;
    const MotionTrendReading reading = trend.Push(Moving(0, v_q16, 0));
    CHECK(reading.velocity_changed == (extra_q16 != 0));
    // dv / W rounded: (1.5 m/s + 1 LSB) / 8.
    LONGS_EQUAL(extra_q16 != 0 ? ((3 << 15) + 1 + 4) / 8 : 0, reading.accel_q16);
  }
}

// A decelerating target's led speed can fall below the hold speed: then the lead changes the
// speed but keeps the estimate's course. And a held course is never led.
TEST(MotionTrend, LeadKeepsTheCourseBelowTheHoldSpeedAndNeverLeadsAHeldCourse) {
  MotionTrend trend;
  CHECK(trend.Init(MotionTrendConfig{}) == MotionTrendStatus::kOk);
  // Moving along +y, slowing from 6 m/s by 0.5 m/s per step: after 9 steps v = 1.5 m/s and
  // dv = -4 m/s over the window, so the led speed is 1.5 - 1.5 = 0.
  TargetEstimate e{};
  MotionTrendReading reading{};
  for (int32_t k = 0; k <= 9; ++k) {
    e = Moving(0, 0, (12 - k) << 15);
    e.course = Angle::QuarterTurn();
    reading = trend.Push(e);
  }
  CHECK(reading.velocity_changed);
  GroundMotion motion = trend.Lead(e, reading, kHoldMm_s);
  CHECK(motion.velocity_led);
  LONGS_EQUAL(0, motion.speed_m_s.raw());
  LONGS_EQUAL(Angle::QuarterTurn().raw_bam32(), motion.course.raw_bam32());
  e.course_held = true;
  motion = trend.Lead(e, reading, kHoldMm_s);
  CHECK_FALSE(motion.velocity_led);
  CHECK(motion.course_held);
  LONGS_EQUAL(e.speed_m_s.raw(), motion.speed_m_s.raw());
}

// A diagonal ramp leads the course too: v = k (1, 1) / 2 m/s, led v + 1.5 (1, 1) m/s.
TEST(MotionTrend, DiagonalRampLeadsAlongTheVelocity) {
  MotionTrendConfig config{};
  config.velocity_lead_steps = 0;  // First without the lead: changed, but not led.
  for (int variant = 0; variant < 2; ++variant) {
    MotionTrend trend;
    CHECK(trend.Init(config) == MotionTrendStatus::kOk);
    for (int32_t k = 0; k < 12; ++k) {
      TargetEstimate e = Moving(0, k << 15, 0);
      e.vy_m_s = e.vx_m_s;
      e.speed_m_s = Q16::FromRaw(static_cast<int32_t>((int64_t{k << 15} * 92682) >> 16));
      e.course = Angle::FromHeadingIndex(8, 64);  // 45 degrees.
      const MotionTrendReading reading = trend.Push(e);
      const GroundMotion motion = trend.Lead(e, reading, kHoldMm_s);
      if (k < 8) continue;
      CHECK(reading.velocity_changed);
      CHECK(motion.velocity_led == (variant == 1));
      // Atan2 of a diagonal is 45 degrees to within 1 BAM32 (fixed/trig.hpp).
      const int64_t course_error =
          int64_t{motion.course.raw_bam32()} - Angle::FromHeadingIndex(8, 64).raw_bam32();
      CHECK(course_error >= -1 && course_error <= 1);
    }
    config.velocity_lead_steps = 3;
  }
}

TEST(MotionTrend, ResetForgetsTheHistory) {
  MotionTrend trend;
  CHECK(trend.Init(MotionTrendConfig{}) == MotionTrendStatus::kOk);
  for (int32_t k = 0; k < 20; ++k) (void)trend.Push(Moving(0, k << 15, 0));
  CHECK(trend.Push(Moving(0, 20 << 15, 0)).accel_q16 != 0);
  trend.Reset();
  // Eight more estimates, far from the old ones: steady, since the history is empty again.
  for (int32_t k = 0; k < 8; ++k) {
    const MotionTrendReading reading = trend.Push(Moving(0, 0, 0));
    LONGS_EQUAL(0, reading.accel_q16);
    CHECK_FALSE(reading.velocity_changed);
  }
}

namespace {

void CheckSameEstimate(const TargetEstimate& a, const TargetEstimate& b) {
  LONGS_EQUAL(a.x_mm, b.x_mm);
  LONGS_EQUAL(a.y_mm, b.y_mm);
  LONGS_EQUAL(a.vx_m_s.raw(), b.vx_m_s.raw());
  LONGS_EQUAL(a.vy_m_s.raw(), b.vy_m_s.raw());
  LONGS_EQUAL(a.speed_m_s.raw(), b.speed_m_s.raw());
  LONGS_EQUAL(a.course.raw_bam32(), b.course.raw_bam32());
  CHECK(a.course_held == b.course_held);
  CHECK(a.quality == b.quality);
  LONGS_EQUAL(a.missed_steps, b.missed_steps);
}

// Step k's observation, or nullptr: a turning, accelerating target with dropouts, one
// out-of-range fix and one far outlier.
const estimate::Observation* ObservationOf(int32_t k, estimate::Observation* storage) {
  if (k % 7 == 3) return nullptr;
  if (k == 11) {
    *storage = {estimate::kMaxObservationMm + 1, 0};
  } else if (k == 17) {
    *storage = {1000 * 1000, 0};
  } else {
    *storage = {3000 * k + 100 * k * k, 2000 * k - 30 * k * k};
  }
  return storage;
}

}  // namespace

TEST_GROUP(MotionEstimator){};

TEST(MotionEstimator, InitRefusesEachCause) {
  estimate::MotionEstimator stage;
  const estimate::EstimatorConfig good = estimate::DefaultConfig();
  CHECK(stage.Init(static_cast<estimate::EstimatorKind>(7), good, MotionTrendConfig{},
                   estimate::MotionTrendUse::kOn) ==
        estimate::MotionEstimatorStatus::kBadEstimatorKind);
  estimate::EstimatorConfig bad = good;
  bad.obs_sigma_mm = -1;
  CHECK(stage.Init(estimate::EstimatorKind::kKalman, bad, MotionTrendConfig{},
                   estimate::MotionTrendUse::kOn) ==
        estimate::MotionEstimatorStatus::kBadEstimatorConfig);
  MotionTrendConfig bad_trend{};
  bad_trend.velocity_lead_steps = -1;
  for (const auto use : {estimate::MotionTrendUse::kOn, estimate::MotionTrendUse::kOff}) {
    CHECK(stage.Init(estimate::EstimatorKind::kKalman, good, bad_trend, use) ==
          estimate::MotionEstimatorStatus::kBadTrendConfig);
  }
  CHECK(stage.Init(estimate::EstimatorKind::kFiniteDifference, good, MotionTrendConfig{},
                   estimate::MotionTrendUse::kOff) == estimate::MotionEstimatorStatus::kOk);
  CHECK(stage.kind() == estimate::EstimatorKind::kFiniteDifference);
}

// The stage runs exactly the chosen estimator: bit-identical to that estimator run alone
// (refused fixes predicted), whichever was chosen before.
TEST(MotionEstimator, RunsTheChosenEstimatorBitForBit) {
  estimate::MotionEstimator stage;
  const estimate::EstimatorConfig config = estimate::DefaultConfig();
  for (const auto kind :
       {estimate::EstimatorKind::kFiniteDifference, estimate::EstimatorKind::kKalman}) {
    CHECK(stage.Init(kind, config, MotionTrendConfig{}, estimate::MotionTrendUse::kOff) ==
          estimate::MotionEstimatorStatus::kOk);
    estimate::CvKalmanFilter kalman(config);
    estimate::FiniteDifferenceEstimator finite_difference(config);
    const bool use_kalman = kind == estimate::EstimatorKind::kKalman;
    int rejected = 0;
    for (int32_t k = 0; k < 40; ++k) {
      estimate::Observation storage{};
      const estimate::Observation* obs = ObservationOf(k, &storage);
      // The chosen estimator alone, refused fixes predicted.
      EstimateStatus expect = obs == nullptr
                                  ? (use_kalman ? kalman.Predict() : finite_difference.Predict())
                              : use_kalman ? kalman.Step(*obs)
                                           : finite_difference.Step(*obs);
      if (expect == EstimateStatus::kRejectedNotFinite ||
          expect == EstimateStatus::kRejectedOutOfRange) {
        (void)(use_kalman ? kalman.Predict() : finite_difference.Predict());
        ++rejected;
      }
      const TargetEstimate& alone = use_kalman ? kalman.estimate() : finite_difference.estimate();
      const estimate::MotionStep step = stage.Step(obs);
      CHECK(step.estimate_status == expect);
      CheckSameEstimate(alone, stage.estimate());
      // Trend off: the motion is the estimate as it is.
      LONGS_EQUAL(alone.speed_m_s.raw(), step.motion.speed_m_s.raw());
      LONGS_EQUAL(0, step.motion.accel_q16);
      CHECK_FALSE(step.motion.velocity_led);
      // The covariance is the Kalman filter's P (none from the finite difference), and none
      // before the first fix.
      const estimate::MotionCovariance expect_cov =
          use_kalman && alone.quality != EstimateQuality::kNone ? kalman.covariance()
                                                                : estimate::MotionCovariance{};
      LONGS_EQUAL(expect_cov.p00_m2.raw(), step.covariance.p00_m2.raw());
      LONGS_EQUAL(expect_cov.p01_m2_s.raw(), step.covariance.p01_m2_s.raw());
      LONGS_EQUAL(expect_cov.p11_m2_s2.raw(), step.covariance.p11_m2_s2.raw());
      if (use_kalman && alone.quality == EstimateQuality::kTracking) {
        CHECK(step.covariance.p00_m2.raw() > 0);
        CHECK(step.covariance.p11_m2_s2.raw() > 0);
      }
    }
    LONGS_EQUAL(1, rejected);
  }
}

// With the trend on, the stage's motion is the trend's reading of the estimates; off, the
// estimate as it is. Before any observation there is no motion.
TEST(MotionEstimator, TrendOnReadsTheRampAndOffDoesNot) {
  const estimate::EstimatorConfig config = estimate::DefaultConfig();
  for (const auto use : {estimate::MotionTrendUse::kOn, estimate::MotionTrendUse::kOff}) {
    estimate::MotionEstimator stage;
    CHECK(stage.Init(estimate::EstimatorKind::kKalman, config, MotionTrendConfig{}, use) ==
          estimate::MotionEstimatorStatus::kOk);
    const estimate::MotionStep none = stage.Step(nullptr);
    CHECK(none.estimate_status == EstimateStatus::kNotInitialised);
    CHECK(none.motion.quality == EstimateQuality::kNone);
    MotionTrend reference;
    CHECK(reference.Init(MotionTrendConfig{}) == MotionTrendStatus::kOk);
    int accelerating = 0;
    for (int32_t k = 0; k < 30; ++k) {
      const estimate::Observation obs{250 * k * k, 0};  // 0.5 m/s^2 from rest.
      const estimate::MotionStep step = stage.Step(&obs);
      const GroundMotion expect =
          use == estimate::MotionTrendUse::kOn
              ? reference.Lead(stage.estimate(), reference.Push(stage.estimate()),
                               config.hold_below_speed_mm_s)
              : estimate::UnledMotion(stage.estimate());
      LONGS_EQUAL(expect.accel_q16, step.motion.accel_q16);
      LONGS_EQUAL(expect.speed_m_s.raw(), step.motion.speed_m_s.raw());
      LONGS_EQUAL(expect.course.raw_bam32(), step.motion.course.raw_bam32());
      CHECK(expect.velocity_led == step.motion.velocity_led);
      if (step.motion.accel_q16 != 0) ++accelerating;
    }
    if (use == estimate::MotionTrendUse::kOn) {
      CHECK(accelerating >= 15);
    } else {
      LONGS_EQUAL(0, accelerating);
    }
    // Reset forgets the target and the history.
    stage.Reset();
    CHECK(stage.estimate().quality == EstimateQuality::kNone);
  }
}
