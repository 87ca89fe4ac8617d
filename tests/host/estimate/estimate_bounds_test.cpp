// Host tests of lib/estimate at the edges of its inputs: each configuration bound refused,
// negative intervals taken as zero, the saturating counters, a second fix after the stale
// time, times that go backwards or jump by more than an hour, and fixes beyond the range.
#include <cstdint>

#include "mdptrack/estimate/cv_kalman.hpp"
#include "mdptrack/estimate/estimate_types.hpp"
#include "mdptrack/estimate/finite_difference.hpp"
#include "mdptrack/estimate/motion_estimator.hpp"
#include "mdptrack/estimate/motion_trend.hpp"
#include "mdptrack/estimate/observation.hpp"
#include "mdptrack/estimate/observation_noise.hpp"
#include "mdptrack/fixed/rounding.hpp"

// Last: CppUTest's leak-detection macros redefine new.
#include <CppUTest/TestHarness.h>

namespace {

namespace estimate = mdptrack::estimate;
using estimate::EstimateStatus;

void CheckSameEstimate(const estimate::TargetEstimate& a, const estimate::TargetEstimate& b) {
  LONGS_EQUAL(a.x_mm, b.x_mm);
  LONGS_EQUAL(a.y_mm, b.y_mm);
  LONGS_EQUAL(a.vx_m_s.raw(), b.vx_m_s.raw());
  LONGS_EQUAL(a.vy_m_s.raw(), b.vy_m_s.raw());
  CHECK(a.quality == b.quality);
  LONGS_EQUAL(a.missed_steps, b.missed_steps);
  CHECK(a.since_fix_us == b.since_fix_us);
}

// Two fixes 1 s apart.
template <typename Estimator>
void TwoFixes(Estimator& filter) {
  CHECK(filter.Step({1000, 2000, 0}) == EstimateStatus::kInitialised);
  CHECK(filter.Step({4000, 2500, 0}) == EstimateStatus::kUpdated);
}

}  // namespace

TEST_GROUP(EstimatorConfigBounds) { estimate::EstimatorConfig config = estimate::DefaultConfig(); };

// Each field just outside its documented range is refused with its own status; the range
// ends themselves are accepted (a missing bound, or one off by one, fails here).
TEST(EstimatorConfigBounds, EachRangeEndIsRefusedJustOutside) {
  CHECK(estimate::Validate(config) == estimate::ConfigStatus::kOk);
  const struct {
    int32_t estimate::EstimatorConfig::*field;
    int32_t below;
    int32_t above;
    estimate::ConfigStatus status;
  } cases[] = {
      {&estimate::EstimatorConfig::accel_sigma_mm_s2, 0, 20001,
       estimate::ConfigStatus::kBadAccelSigma},
      {&estimate::EstimatorConfig::reinit_after_rejections, 0, 1001,
       estimate::ConfigStatus::kBadReinit},
      {&estimate::EstimatorConfig::hold_below_speed_mm_s, -1, 100001,
       estimate::ConfigStatus::kBadHold},
  };
  for (const auto& c : cases) {
    for (const int32_t value : {c.below, c.above}) {
      estimate::EstimatorConfig bad = config;
      bad.*c.field = value;
      CHECK(estimate::Validate(bad) == c.status);
    }
  }
  estimate::EstimatorConfig ends = config;
  ends.reinit_after_rejections = 1000;
  CHECK(estimate::Validate(ends) == estimate::ConfigStatus::kOk);
  ends.reinit_after_rejections = 1;
  ends.accel_sigma_mm_s2 = 1;
  CHECK(estimate::Validate(ends) == estimate::ConfigStatus::kOk);
}

TEST_GROUP(EstimatorEdges) { estimate::EstimatorConfig config = estimate::DefaultConfig(); };

// missed_steps saturates at INT32_MAX; since_fix_us still grows to the stale time, and the
// estimate turns stale there.
TEST(EstimatorEdges, MissedStepsSaturate) {
  estimate::TargetEstimate e{};
  e.quality = estimate::EstimateQuality::kTracking;
  e.missed_steps = mdptrack::fixed::kInt32Max;
  estimate::CountMissedTime(config, 1000000, &e);
  LONGS_EQUAL(mdptrack::fixed::kInt32Max, e.missed_steps);
  CHECK(e.since_fix_us == 1000000);
  CHECK(e.quality == estimate::EstimateQuality::kTracking);
  estimate::CountMissedTime(config, estimate::StaleAfterUs(config), &e);
  CHECK(e.since_fix_us == estimate::StaleAfterUs(config));
  CHECK(e.quality == estimate::EstimateQuality::kStale);
}

// With hold and release speeds of 0 a course is held at speed 0 (release needs a positive
// speed, or a target at rest would publish atan2(0, 0)) and released by any motion.
TEST(EstimatorEdges, ZeroReleaseSpeedNeedsMotion) {
  config.hold_below_speed_mm_s = 0;
  config.release_above_speed_mm_s = 0;
  CHECK(estimate::Validate(config) == estimate::ConfigStatus::kOk);
  estimate::CourseHold hold;
  const mdptrack::fixed::Q16 zero;
  static_cast<void>(hold.Update(zero, zero, zero, config));
  CHECK(hold.held());
  const mdptrack::fixed::Q16 north = mdptrack::fixed::Q16::FromMilli(1);
  const mdptrack::fixed::Angle course = hold.Update(zero, north, north, config);
  CHECK_FALSE(hold.held());
  LONGS_EQUAL(mdptrack::fixed::Angle::QuarterTurn().raw_bam32(), course.raw_bam32());
}

// A negative interval is an interval of zero, for both estimators' Step and Predict.
TEST(EstimatorEdges, NegativeIntervalIsZero) {
  estimate::CvKalmanFilter kf_negative(config), kf_zero(config);
  TwoFixes(kf_negative);
  TwoFixes(kf_zero);
  CHECK(kf_negative.Step({4100, 2600, 0}, -5) == kf_zero.Step({4100, 2600, 0}, 0));
  CheckSameEstimate(kf_zero.estimate(), kf_negative.estimate());
  CHECK(kf_negative.Predict(-1000) == kf_zero.Predict(0));
  CheckSameEstimate(kf_zero.estimate(), kf_negative.estimate());
  estimate::FiniteDifferenceEstimator fd_negative(config), fd_zero(config);
  TwoFixes(fd_negative);
  TwoFixes(fd_zero);
  CHECK(fd_negative.Step({4100, 2600, 0}, -5) == fd_zero.Step({4100, 2600, 0}, 0));
  CheckSameEstimate(fd_zero.estimate(), fd_negative.estimate());
}

// The Kalman filter's second fix later than the stale time after its first restarts from it
// (no velocity from fixes that far apart): still position only.
TEST(EstimatorEdges, SecondFixAfterTheStaleTimeRestarts) {
  estimate::CvKalmanFilter kf(config);
  CHECK(kf.Step({1000, 2000, 0}) == EstimateStatus::kInitialised);
  CHECK(kf.Step({9000, 2000, 0}, estimate::StaleAfterUs(config) + 1) ==
        EstimateStatus::kReinitialised);
  CHECK(kf.estimate().quality == estimate::EstimateQuality::kPositionOnly);
  LONGS_EQUAL(9000, kf.estimate().x_mm);
  // At exactly the stale time the two fixes still give a velocity.
  estimate::CvKalmanFilter at_stale(config);
  CHECK(at_stale.Step({1000, 2000, 0}) == EstimateStatus::kInitialised);
  CHECK(at_stale.Step({9000, 2000, 0}, estimate::StaleAfterUs(config)) == EstimateStatus::kUpdated);
  CHECK(at_stale.estimate().quality == estimate::EstimateQuality::kTracking);
}

// A second fix more than 32 km away along y (beyond the filter's Q16 offsets from its origin)
// starts the filter again from it, as one that far along x does.
TEST(EstimatorEdges, SecondFixBeyondTheOffsetRangeInYRestarts) {
  estimate::CvKalmanFilter kf(config);
  CHECK(kf.Step({1000, 2000, 0}) == EstimateStatus::kInitialised);
  static_cast<void>(kf.Step({1000, 40000000, 0}));
  CHECK(kf.estimate().quality == estimate::EstimateQuality::kPositionOnly);
  LONGS_EQUAL(1000, kf.estimate().x_mm);
  LONGS_EQUAL(40000000, kf.estimate().y_mm);
}

// The finite difference restarts from a fix later than the stale time after the last one,
// even before it has marked itself stale.
TEST(EstimatorEdges, FiniteDifferenceRestartsAfterTheStaleTime) {
  estimate::FiniteDifferenceEstimator fd(config);
  TwoFixes(fd);
  CHECK(fd.estimate().quality == estimate::EstimateQuality::kTracking);
  CHECK(fd.Step({9000, 2500, 0}, estimate::StaleAfterUs(config) + 1) ==
        EstimateStatus::kReinitialised);
  CHECK(fd.estimate().quality == estimate::EstimateQuality::kPositionOnly);
  LONGS_EQUAL(9000, fd.estimate().x_mm);
}

// A fix is in range only when both coordinates are (each bound of each axis).
TEST(EstimatorEdges, EachAxisBoundIsChecked) {
  const int32_t max = estimate::kMaxObservationMm;
  CHECK(estimate::Check({max, -max, 0}) == estimate::ObservationStatus::kOk);
  CHECK(estimate::Check({max + 1, 0, 0}) == estimate::ObservationStatus::kOutOfRange);
  CHECK(estimate::Check({-max - 1, 0, 0}) == estimate::ObservationStatus::kOutOfRange);
  CHECK(estimate::Check({0, max + 1, 0}) == estimate::ObservationStatus::kOutOfRange);
  CHECK(estimate::Check({0, -max - 1, 0}) == estimate::ObservationStatus::kOutOfRange);
}

// rejected_total saturates at UINT32_MAX; consecutive_rejections still counts.
TEST(EstimatorEdges, RejectedTotalSaturates) {
  estimate::TargetEstimate e{};
  e.rejected_total = UINT32_MAX - 1U;
  estimate::CountRejection(&e);
  CHECK(e.rejected_total == UINT32_MAX);
  LONGS_EQUAL(1, e.consecutive_rejections);
  estimate::CountRejection(&e);
  CHECK(e.rejected_total == UINT32_MAX);
  LONGS_EQUAL(2, e.consecutive_rejections);
}

// Fixes with the largest sigma (100 m: R = 10^4 m^2) saturate the predicted P00 (5 R beyond
// Q16's 32768 m^2), so the update's P11 - P01^2 / S rounds below zero on the third fix: P11 is
// held at 0 there (never indefinite), and the filter goes on updating.
TEST(EstimatorEdges, SaturatedCovarianceKeepsP11NonNegative) {
  estimate::CvKalmanFilter kf(config);
  const int32_t sigma_mm = estimate::kMaxObservationSigmaMm;
  for (int32_t i = 0; i < 6; ++i) {
    const estimate::Observation fix{i * 1000, 0, sigma_mm};
    const EstimateStatus status = kf.Step(fix);
    CHECK(status == (i == 0 ? EstimateStatus::kInitialised : EstimateStatus::kUpdated));
    const estimate::MotionCovariance p = kf.covariance();
    CHECK(p.p11_m2_s2.raw() >= 0);
    CHECK(p.p00_m2.raw() > 0);
    if (i == 1) CHECK(p.p11_m2_s2.raw() > 0);       // 2 R / T^2 after the two-point start
    if (i == 2) LONGS_EQUAL(0, p.p11_m2_s2.raw());  // the update's P11 rounded below 0
  }
}

// The learned noise's sigma is clamped to [100, 100000] mm before squaring.
TEST(EstimatorEdges, VarianceSigmaIsClamped) {
  LONGS_EQUAL(estimate::VarianceFromSigmaMm(100).raw(), estimate::VarianceFromSigmaMm(1).raw());
  LONGS_EQUAL(estimate::VarianceFromSigmaMm(100000).raw(),
              estimate::VarianceFromSigmaMm(2000000).raw());
  // 100 m: 10^4 m^2 in Q16.
  LONGS_EQUAL(10000 << 16, estimate::VarianceFromSigmaMm(100000).raw());
}

TEST_GROUP(MotionEstimatorClock) {
  estimate::MotionEstimator motion;
  void setup() override {
    CHECK(motion.Init(estimate::EstimatorKind::kKalman, estimate::DefaultConfig(),
                      estimate::MotionTrendConfig{},
                      estimate::MotionTrendUse::kOff) == estimate::MotionEstimatorStatus::kOk);
  }
};

// A time before the clock is no interval, and the clock does not go back: the next call one
// step after the first gets a whole step.
TEST(MotionEstimatorClock, TimeBeforeTheClockIsNoInterval) {
  const estimate::Observation first{0, 0, 0};
  const estimate::Observation second{3000, 0, 0};
  CHECK(motion.Step(&first, 5000000).estimate_status == EstimateStatus::kInitialised);
  CHECK(motion.Step(nullptr, 4000000).estimate_status == EstimateStatus::kPredicted);
  CHECK(motion.estimate().since_fix_us == 0);
  CHECK(motion.Step(&second, 6000000).estimate_status == EstimateStatus::kUpdated);
  // 3 m in the one second since the first fix (not two seconds from the earlier time).
  LONGS_EQUAL(3 << 16, motion.estimate().vx_m_s.raw());
}

// An interval beyond an hour counts as an hour: the estimate is stale either way.
TEST(MotionEstimatorClock, IntervalsBeyondAnHourAreAnHour) {
  const estimate::Observation fix{0, 0, 0};
  CHECK(motion.Step(&fix, 0).estimate_status == EstimateStatus::kInitialised);
  CHECK(motion.Step(nullptr, UINT64_MAX).estimate_status == EstimateStatus::kStale);
  CHECK(motion.estimate().quality == estimate::EstimateQuality::kStale);
  CHECK(motion.estimate().since_fix_us == estimate::StaleAfterUs(estimate::DefaultConfig()));
}

// Fuse refuses a fix beyond the range and leaves the estimate alone.
TEST(MotionEstimatorClock, FuseRefusesAFixOutOfRange) {
  const estimate::Observation fix{0, 0, 0};
  CHECK(motion.Step(&fix, 0).estimate_status == EstimateStatus::kInitialised);
  CHECK(motion.Fuse({estimate::kMaxObservationMm + 1, 0, 0}, 500000) ==
        EstimateStatus::kRejectedOutOfRange);
  LONGS_EQUAL(0, motion.estimate().x_mm);
  CHECK(motion.estimate().quality == estimate::EstimateQuality::kPositionOnly);
}
