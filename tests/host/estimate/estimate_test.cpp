// Portable tests of lib/estimate (host under CppUTest, firmware under tests/firmware/unit):
// the checked float boundary's edge values, configuration checks, the finite difference and
// the fixed-point Kalman filter on dropouts, gating, re-initialisation, stale marking, heading
// hold and bad input. Host-only (the Eigen reference filter, the long double rounding
// reference): estimate_host_test.cpp.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include "mdptrack/estimate/cv_kalman.hpp"
#include "mdptrack/estimate/estimate_types.hpp"
#include "mdptrack/estimate/finite_difference.hpp"
#include "mdptrack/estimate/observation.hpp"

// Last: CppUTest's leak-detection macros redefine new.
#include <CppUTest/TestHarness.h>

namespace {

namespace estimate = mdptrack::estimate;

// An observation of (x_m, y_m) metres plus noise drawn for y first, then x, rounded to whole
// mm. The draw order is explicit because the evaluation order of function arguments is not:
// written as f(x + noise(), noise()), the host and the arm-none-eabi builds drew different
// sequences, and with the firmware's one ParkedTargetHoldsCourse held a course beyond its
// 45 degree bound (the hold engages at low speed, where the course estimate is noisy).
template <typename Noise>
estimate::Observation NoisyObservation(double x_m, double y_m, Noise& noise) {
  const double y_noisy_m = y_m + noise();
  const double x_noisy_m = x_m + noise();
  return {static_cast<int32_t>(std::lround(x_noisy_m * 1000.0)),
          static_cast<int32_t>(std::lround(y_noisy_m * 1000.0))};
}

bool SameEstimate(const estimate::TargetEstimate& a, const estimate::TargetEstimate& b) {
  return a.x_mm == b.x_mm && a.y_mm == b.y_mm && a.vx_m_s == b.vx_m_s && a.vy_m_s == b.vy_m_s &&
         a.speed_m_s == b.speed_m_s && a.course == b.course && a.course_held == b.course_held &&
         a.quality == b.quality && a.missed_steps == b.missed_steps &&
         a.consecutive_rejections == b.consecutive_rejections &&
         a.rejected_total == b.rejected_total;
}

}  // namespace

TEST_GROUP(Observation){};

TEST(Observation, NonFiniteOutOfRangeAndEdgeValues) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  CHECK(estimate::MmFromMetres(nan).status == estimate::ObservationStatus::kNotFinite);
  CHECK(estimate::MmFromMetres(-nan).status == estimate::ObservationStatus::kNotFinite);
  CHECK(estimate::MmFromMetres(inf).status == estimate::ObservationStatus::kNotFinite);
  CHECK(estimate::MmFromMetres(-inf).status == estimate::ObservationStatus::kNotFinite);
  CHECK(estimate::MmFromMetres(std::numeric_limits<double>::signaling_NaN()).status ==
        estimate::ObservationStatus::kNotFinite);
  CHECK(estimate::MmFromMetres(3.0e38F).status == estimate::ObservationStatus::kOutOfRange);
  // The smallest values with a non-negative binary exponent (2^23 m as a float, 2^52 m as a
  // double), and the range's edge, 1e6 m, which is exact in both.
  CHECK(estimate::MmFromMetres(8388608.0F).status == estimate::ObservationStatus::kOutOfRange);
  CHECK(estimate::MmFromMetres(-8388608.0F).status == estimate::ObservationStatus::kOutOfRange);
  CHECK(estimate::MmFromMetres(4503599627370496.0).status ==
        estimate::ObservationStatus::kOutOfRange);
  CHECK(estimate::MmFromMetres(1.0e6F).status == estimate::ObservationStatus::kOk);
  LONGS_EQUAL(1000000000, estimate::MmFromMetres(1.0e6F).mm);
  LONGS_EQUAL(-1000000000, estimate::MmFromMetres(-1.0e6).mm);
  CHECK(estimate::MmFromMetres(-1.0e300).status == estimate::ObservationStatus::kOutOfRange);
  CHECK(estimate::MmFromMetres(1000001.0F).status == estimate::ObservationStatus::kOutOfRange);
  LONGS_EQUAL(1000000000, estimate::MmFromMetres(1000000.0F).mm);
  LONGS_EQUAL(0, estimate::MmFromMetres(-0.0F).mm);
  LONGS_EQUAL(0, estimate::MmFromMetres(1e-40F).mm);  // subnormal
  LONGS_EQUAL(0, estimate::MmFromMetres(4.9e-324).mm);
  LONGS_EQUAL(1, estimate::MmFromMetres(0.0005).mm);     // tie away from zero
  LONGS_EQUAL(-1, estimate::MmFromMetres(-0.0005F).mm);  // 0.0005f is just above
  LONGS_EQUAL(-1234568, estimate::MmFromMetres(-1234.5678F).mm);
  CHECK(estimate::ObservationFromMetres(1.0F, nan).status ==
        estimate::ObservationStatus::kNotFinite);
  CHECK(estimate::Check({1000000001, 0}) == estimate::ObservationStatus::kOutOfRange);
  CHECK(estimate::Check({0, std::numeric_limits<int32_t>::min()}) ==
        estimate::ObservationStatus::kOutOfRange);
  CHECK(estimate::Check({-1000000000, 1000000000}) == estimate::ObservationStatus::kOk);
}

TEST_GROUP(Config){};

TEST(Config, ValidationRefusesEachBadField) {
  CHECK(estimate::Validate(estimate::DefaultConfig()) == estimate::ConfigStatus::kOk);
  estimate::EstimatorConfig c = estimate::DefaultConfig();
  c.step_ms = 0;
  CHECK(estimate::Validate(c) == estimate::ConfigStatus::kBadStep);
  c = estimate::DefaultConfig();
  c.release_above_speed_mm_s = c.hold_below_speed_mm_s - 1;
  CHECK(estimate::Validate(c) == estimate::ConfigStatus::kBadHold);
  c = estimate::DefaultConfig();
  c.stale_after_missed = 0;
  CHECK(estimate::Validate(c) == estimate::ConfigStatus::kBadStale);
  // The gate: each bound of each of its two fields.
  for (const int32_t millisigma : {999, 20001}) {
    c = estimate::DefaultConfig();
    c.gate_millisigma = millisigma;
    CHECK(estimate::Validate(c) == estimate::ConfigStatus::kBadGate);
  }
  for (const int32_t distance_mm : {0, 100000001}) {
    c = estimate::DefaultConfig();
    c.gate_distance_mm = distance_mm;
    CHECK(estimate::Validate(c) == estimate::ConfigStatus::kBadGate);
  }
  c = estimate::DefaultConfig();
  c.step_ms = 10000;
  c.accel_sigma_mm_s2 = 20000;  // each in range, but Q00 = 400 * 10^4 / 4 m^2 would saturate
  CHECK(estimate::Validate(c) == estimate::ConfigStatus::kBadAccelSigma);
  c.accel_sigma_mm_s2 = 1000;  // 1 * 10^4 = 1e4 > 4000: still refused
  CHECK(estimate::Validate(c) == estimate::ConfigStatus::kBadAccelSigma);
  c.accel_sigma_mm_s2 = 500;  // 0.25 * 10^4 = 2500, but 50x while manoeuvring: refused
  CHECK(estimate::Validate(c) == estimate::ConfigStatus::kBadManeuver);
  c.maneuver_q_scale = 1;  // 2500 m^2 without the boost: accepted
  CHECK(estimate::Validate(c) == estimate::ConfigStatus::kOk);
  c = estimate::DefaultConfig();
  c.maneuver_q_scale = 0;
  CHECK(estimate::Validate(c) == estimate::ConfigStatus::kBadManeuver);
  c.maneuver_q_scale = 1001;
  CHECK(estimate::Validate(c) == estimate::ConfigStatus::kBadManeuver);
  c = estimate::DefaultConfig();
  c.maneuver_nis_milli = -1;
  CHECK(estimate::Validate(c) == estimate::ConfigStatus::kBadManeuver);
  c.maneuver_nis_milli = 0;  // detector off
  CHECK(estimate::Validate(c) == estimate::ConfigStatus::kOk);
  c = estimate::DefaultConfig();
  c.obs_sigma_mm = -5;
  const estimate::CvKalmanFilter kf(c);  // falls back to the defaults and says so
  CHECK(kf.config_status() == estimate::ConfigStatus::kBadObsSigma);
  c = estimate::DefaultConfig();
  c.obs_noise_mode = static_cast<estimate::ObsNoiseMode>(3);
  CHECK(estimate::Validate(c) == estimate::ConfigStatus::kBadObsNoiseMode);
  c.obs_noise_mode = estimate::ObsNoiseMode::kFixed;
  CHECK(estimate::Validate(c) == estimate::ConfigStatus::kOk);
}

TEST_GROUP(FiniteDifference){};

TEST(FiniteDifference, DropoutsGateReinitAndStale) {
  estimate::EstimatorConfig c = estimate::DefaultConfig();
  estimate::FiniteDifferenceEstimator fd(c);
  CHECK(fd.Predict() == estimate::EstimateStatus::kNotInitialised);
  CHECK(fd.Step({0, 0}) == estimate::EstimateStatus::kInitialised);
  CHECK(fd.Step({10000, 0}) == estimate::EstimateStatus::kUpdated);  // 10 m/s east
  CHECK(fd.Predict() == estimate::EstimateStatus::kPredicted);
  LONGS_EQUAL(20000, fd.estimate().x_mm);  // propagated one step
  // After one dropout the difference spans 2 steps: 30 m in 2 s -> 10 m/s.
  CHECK(fd.Step({30000, 0}) == estimate::EstimateStatus::kUpdated);
  LONGS_EQUAL(10 << 16, fd.estimate().vx_m_s.raw());
  // Outlier 100 m off the prediction (gate 50 m): rejected, counted, predicted.
  CHECK(fd.Step({40000, 100000}) == estimate::EstimateStatus::kRejectedOutlier);
  LONGS_EQUAL(1, fd.estimate().rejected_total);
  LONGS_EQUAL(40000, fd.estimate().x_mm);
  CHECK(fd.Step({50000, 100000}) == estimate::EstimateStatus::kRejectedOutlier);
  CHECK(fd.Step({60000, 100000}) == estimate::EstimateStatus::kReinitialised);  // 3rd in a row
  LONGS_EQUAL(100000, fd.estimate().y_mm);
  CHECK(fd.estimate().quality == estimate::EstimateQuality::kPositionOnly);
  for (int i = 1; i < c.stale_after_missed; ++i)
    CHECK(fd.Predict() == estimate::EstimateStatus::kPredicted);
  CHECK(fd.Predict() == estimate::EstimateStatus::kStale);
  CHECK(fd.estimate().quality == estimate::EstimateQuality::kStale);
  CHECK(fd.Step({0, 0}) == estimate::EstimateStatus::kReinitialised);
}

TEST_GROUP(Kalman){};

TEST(Kalman, DropoutsPredictThenGoStaleThenReinitialise) {
  const estimate::EstimatorConfig c = estimate::DefaultConfig();
  estimate::CvKalmanFilter kf(c);
  CHECK(kf.Predict() == estimate::EstimateStatus::kNotInitialised);
  CHECK(kf.Step({1000000, 2000000}) == estimate::EstimateStatus::kInitialised);
  CHECK(kf.Step({1005000, 2000000}) == estimate::EstimateStatus::kUpdated);  // 5 m/s east
  LONGS_EQUAL(5 << 16, kf.estimate().vx_m_s.raw());
  for (int i = 1; i < c.stale_after_missed; ++i) {
    CHECK(kf.Predict() == estimate::EstimateStatus::kPredicted);
    LONGS_EQUAL(1005000 + 5000 * i, kf.estimate().x_mm);  // constant-velocity prediction
    CHECK(kf.estimate().quality == estimate::EstimateQuality::kTracking);
  }
  CHECK(kf.Predict() == estimate::EstimateStatus::kStale);
  CHECK(kf.estimate().quality == estimate::EstimateQuality::kStale);
  const estimate::TargetEstimate frozen = kf.estimate();
  CHECK(kf.Predict() == estimate::EstimateStatus::kStale);
  LONGS_EQUAL(frozen.x_mm, kf.estimate().x_mm);  // not propagated any more
  CHECK(kf.Step({0, 0}) == estimate::EstimateStatus::kReinitialised);
  CHECK(kf.estimate().quality == estimate::EstimateQuality::kPositionOnly);
}

TEST(Kalman, OutliersAreGatedCountedAndReinitialiseAfterN) {
  const estimate::EstimatorConfig c = estimate::DefaultConfig();
  estimate::CvKalmanFilter kf(c);
  for (int k = 0; k < 20; ++k)
    CHECK(kf.Step({10000 * k, 0}) != estimate::EstimateStatus::kRejectedOutlier);
  const estimate::TargetEstimate before = kf.estimate();
  CHECK(kf.Step({200000, 300000}) == estimate::EstimateStatus::kRejectedOutlier);
  LONGS_EQUAL(before.rejected_total + 1, kf.estimate().rejected_total);
  LONGS_EQUAL(1, kf.estimate().consecutive_rejections);
  CHECK(std::abs(kf.estimate().x_mm - 200000) < 100);  // predicted, not pulled to the outlier
  CHECK(std::abs(kf.estimate().y_mm) < 100);
  CHECK(kf.Step({210000, 0}) ==
        estimate::EstimateStatus::kUpdated);  // back on track resets the run
  LONGS_EQUAL(0, kf.estimate().consecutive_rejections);
  for (int i = 1; i < c.reinit_after_rejections; ++i) {
    CHECK(kf.Step({0, 900000}) == estimate::EstimateStatus::kRejectedOutlier);
  }
  CHECK(kf.Step({0, 900000}) ==
        estimate::EstimateStatus::kReinitialised);  // the target really moved
  LONGS_EQUAL(900000, kf.estimate().y_mm);
}

namespace {
struct TurnRun {
  int straight_maneuver_steps = 0;  ///< Detector on during the last 40 s of the straight leg.
  int steps_to_follow = -1;         ///< Steps after the turn until the course is within 10 deg.
};
// East at 10.5 m/s for 60 s, then a 90-degree left turn (the zigzag's legs), paper noise.
TurnRun RunTurn(const estimate::EstimatorConfig& c, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, std::sqrt(5.0));
  auto draw = [&] { return noise(rng); };
  estimate::CvKalmanFilter kf(c);
  TurnRun run;
  for (int k = 0; k < 60; ++k) {
    (void)kf.Step(NoisyObservation(10.5 * k, 0.0, draw));
    if (k >= 20 && kf.estimate().maneuver) ++run.straight_maneuver_steps;
  }
  const mdptrack::fixed::Angle north = mdptrack::fixed::Angle::FromHeadingIndex(1, 4);
  for (int k = 1; k <= 60; ++k) {
    (void)kf.Step(NoisyObservation(10.5 * 59, 10.5 * k, draw));
    const int32_t error_bam = (kf.estimate().course - north).raw_bam32();
    // 10 degrees = 2^32 / 36 BAM32.
    if (run.steps_to_follow < 0 && std::abs(static_cast<int64_t>(error_bam)) < (1LL << 32) / 36) {
      run.steps_to_follow = k;
    }
  }
  return run;
}

struct ParkedRun {
  bool moving_course_held = true;  ///< course_held after the 60 s drive (expected false)
  int held = 0;
  int course_changes_while_held = 0;
  mdptrack::fixed::Angle held_course;
};
// Drives east at 8 m/s for 60 s, then parks for 300 s; counts the last 270 parked steps.
ParkedRun RunParked(const estimate::EstimatorConfig& c, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, std::sqrt(5.0));  // the paper: variance 5 m^2
  estimate::CvKalmanFilter kf(c);
  auto draw = [&] { return noise(rng); };
  double x = 0.0;
  for (int k = 0; k < 60; ++k, x += 8.0) {
    (void)kf.Step(NoisyObservation(x, 0.0, draw));
  }
  ParkedRun run;
  run.moving_course_held = kf.estimate().course_held;
  bool was_held = false;
  for (int k = 0; k < 300; ++k) {
    (void)kf.Step(NoisyObservation(x, 0.0, draw));
    const estimate::TargetEstimate& e = kf.estimate();
    if (k < 30) continue;  // the filter needs ~tens of steps to see the stop
    if (e.course_held) {
      if (was_held && !(e.course == run.held_course)) ++run.course_changes_while_held;
      run.held_course = e.course;
      ++run.held;
    }
    was_held = e.course_held;
  }
  return run;
}
}  // namespace

TEST(Kalman, ManoeuvreDetectorFollowsATurnAndStaysOffOnAStraightRoad) {
  estimate::EstimatorConfig off = estimate::DefaultConfig();
  off.maneuver_nis_milli = 0;
  int on_total = 0;
  int off_total = 0;
  int false_alarms = 0;
  constexpr int kRuns = 20;
  for (int seed = 0; seed < kRuns; ++seed) {
    const TurnRun on = RunTurn(estimate::DefaultConfig(), 500U + static_cast<uint64_t>(seed));
    const TurnRun plain = RunTurn(off, 500U + static_cast<uint64_t>(seed));
    CHECK(on.steps_to_follow > 0);
    CHECK(plain.steps_to_follow > 0);
    LONGS_EQUAL(0, plain.straight_maneuver_steps);  // off means off
    on_total += on.steps_to_follow;
    off_total += plain.steps_to_follow;
    false_alarms += on.straight_maneuver_steps;
  }
  std::printf(
      "\nturn: course within 10 deg after %.1f steps (detector) vs %.1f (off); %d "
      "detector steps on %d straight steps\n",
      on_total / static_cast<double>(kRuns), off_total / static_cast<double>(kRuns), false_alarms,
      kRuns * 40);
  // The detector must shorten the lag after the turn; measured 2.8 vs 5.1 steps: require at
  // least a 25% shorter mean lag.
  CHECK(on_total * 4 <= off_total * 3);
  // A mean-NIS threshold of 3 on a straight road (NIS mean 1) fires rarely: measured 3 of 800
  // steps; require under 10%.
  CHECK(false_alarms * 10 < kRuns * 40);
}

TEST(Kalman, ParkedTargetHoldsCourse) {
  // Default filter (manoeuvre detector on).
  const ParkedRun run = RunParked(estimate::DefaultConfig(), 34);
  std::printf("\nparked: course held on %d of 270 steps at %ld BAM32\n", run.held,
              static_cast<long>(run.held_course.raw_bam32()));
  CHECK_FALSE(run.moving_course_held);
  LONGS_EQUAL(0, run.course_changes_while_held);  // the hold never moves the course
  // With sigma 2.24 m and accel sigma 0.5 m/s^2 the parked speed estimate has a per-axis
  // sigma below 1 m/s, mostly under the 2.5 m/s release threshold: require the hold on at least
  // 90% of the parked steps (measured: all of them).
  CHECK(run.held >= 243);
  // Detector off: the stop is followed slowly, so the velocity still points east when the speed
  // falls under the hold threshold, and the held course is the driving course to within 45
  // degrees (1/8 turn = 2^29 BAM32). With the detector on, the stop itself is a manoeuvre
  // (boosted process noise), so the held course is wherever the decaying velocity pointed: only
  // the hold itself is required there. For a parked target the orbit hardly depends on the
  // course (see DefaultConfig).
  estimate::EstimatorConfig off = estimate::DefaultConfig();
  off.maneuver_nis_milli = 0;
  const ParkedRun slow = RunParked(off, 34);
  CHECK_FALSE(slow.moving_course_held);
  LONGS_EQUAL(0, slow.course_changes_while_held);
  CHECK(slow.held >= 243);
  CHECK(std::abs(slow.held_course.raw_bam32()) < (1 << 29));
}

TEST(Kalman, BadInputLeavesTheEstimateUnchanged) {
  estimate::CvKalmanFilter kf(estimate::DefaultConfig());
  estimate::FiniteDifferenceEstimator fd(estimate::DefaultConfig());
  for (int k = 0; k < 5; ++k) {
    (void)kf.Step({3000 * k, 1000 * k});
    (void)fd.Step({3000 * k, 1000 * k});
  }
  const estimate::TargetEstimate kf_before = kf.estimate();
  const estimate::TargetEstimate fd_before = fd.estimate();
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  CHECK(kf.StepFromMetres(nan, 0.0F) == estimate::EstimateStatus::kRejectedNotFinite);
  CHECK(kf.StepFromMetres(0.0F, -inf) == estimate::EstimateStatus::kRejectedNotFinite);
  CHECK(kf.StepFromMetres(2.0e6F, 0.0F) == estimate::EstimateStatus::kRejectedOutOfRange);
  CHECK(kf.Step({std::numeric_limits<int32_t>::max(), 0}) ==
        estimate::EstimateStatus::kRejectedOutOfRange);
  CHECK(kf.Step({0, std::numeric_limits<int32_t>::min()}) ==
        estimate::EstimateStatus::kRejectedOutOfRange);
  CHECK(SameEstimate(kf_before, kf.estimate()));
  CHECK(fd.StepFromMetres(nan, nan) == estimate::EstimateStatus::kRejectedNotFinite);
  CHECK(fd.StepFromMetres(-3.0e38F, 0.0F) == estimate::EstimateStatus::kRejectedOutOfRange);
  CHECK(fd.Step({-1000000001, 0}) == estimate::EstimateStatus::kRejectedOutOfRange);
  CHECK(SameEstimate(fd_before, fd.estimate()));
  // A valid float observation goes through, to either estimator.
  CHECK(kf.StepFromMetres(15.0F, 5.0F) == estimate::EstimateStatus::kUpdated);
  CHECK(fd.StepFromMetres(15.0F, 5.0F) == estimate::EstimateStatus::kUpdated);
  LONGS_EQUAL(15000, fd.estimate().x_mm);
  LONGS_EQUAL(5000, fd.estimate().y_mm);
}

TEST(Kalman, ExtremeButValidObservationsStayDefined) {
  // Jumps across the whole observation range: the filter must re-initialise, never overflow.
  estimate::CvKalmanFilter kf(estimate::DefaultConfig());
  estimate::FiniteDifferenceEstimator fd(estimate::DefaultConfig());
  const int32_t edge = estimate::kMaxObservationMm;
  const estimate::Observation seq[] = {
      {edge, edge},  {-edge, -edge}, {edge, -edge},         {0, 0},
      {-edge, edge}, {-edge, edge},  {-edge + 30000, edge}, {edge, edge}};
  for (int round = 0; round < 3; ++round) {
    for (const estimate::Observation& o : seq) {
      (void)kf.Step(o);
      (void)fd.Step(o);
      CHECK(kf.estimate().quality != estimate::EstimateQuality::kNone);
      CHECK(fd.estimate().quality != estimate::EstimateQuality::kNone);
    }
  }
  for (int i = 0; i < 100; ++i) {
    (void)kf.Predict();
    (void)fd.Predict();
  }
  CHECK(kf.estimate().quality == estimate::EstimateQuality::kStale);
}

TEST_GROUP(ObservationNoise){};

namespace {

// The learned sigma (mm) over a run of `steps` fixes of a target parked at the origin
// (speed 0) or driving a gentle curve at speed_m_s, with Gaussian noise sigma_m per axis;
// every `dropout_every`-th step (0: none) has no fix. Reports the last value and the worst
// relative error over the last `judged` steps.
struct NoiseRun {
  int32_t last_sigma_mm = 0;
  double worst_relative_error = 0.0;  ///< Over the judged steps.
  double mean_relative_error = 0.0;   ///< |mean of the judged sigmas / truth - 1|.
  int32_t max_sigma_mm = 0;
};
NoiseRun RunNoise(const estimate::EstimatorConfig& c, double sigma_m, double speed_m_s,
                  int32_t steps, int32_t judged, int32_t dropout_every, uint64_t seed) {
  estimate::CvKalmanFilter kf(c);
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal(0.0, sigma_m);
  auto noise = [&] { return normal(rng); };
  NoiseRun run;
  double mean_mm = 0.0;
  for (int32_t k = 0; k < steps; ++k) {
    // A 400 m radius curve: turn rate speed / 400 rad/s.
    const double a = speed_m_s * k / 400.0;
    const estimate::Observation obs =
        NoisyObservation(400.0 * std::sin(a), 400.0 * (1.0 - std::cos(a)), noise);
    if (dropout_every > 0 && k % dropout_every == dropout_every - 1) {
      static_cast<void>(kf.Predict());
    } else {
      static_cast<void>(kf.Step(obs));
    }
    const int32_t s_mm = kf.observation_noise().sigma_mm();
    run.max_sigma_mm = std::max(run.max_sigma_mm, s_mm);
    if (k >= steps - judged) {
      const double rel = std::abs(s_mm / (1000.0 * sigma_m) - 1.0);
      run.worst_relative_error = std::max(run.worst_relative_error, rel);
      mean_mm += s_mm / static_cast<double>(judged);
    }
    run.last_sigma_mm = s_mm;
  }
  run.mean_relative_error = std::abs(mean_mm / (1000.0 * sigma_m) - 1.0);
  return run;
}

}  // namespace

// From the default prior (2.236 m, unknown sensor), on a parked and on a moving target, for
// every sigma from 1 to 20 m: the mean over the last 100 of 300 steps within 20% of the truth
// (the requirement; measured: 18% at worst, the learner's spread in sigma is about 7% after
// 300 steps), and every one of those steps within 30% (measured: 22% at worst). Three seeds per
// case, so a lucky seed cannot pass a broken learner.
TEST(ObservationNoise, ConvergesWithin20PercentParkedAndMoving) {
  const estimate::EstimatorConfig c = estimate::DefaultConfig();
  int32_t cases = 0;
  double worst = 0.0;
  double worst_step = 0.0;
  for (const double sigma_m : {1.0, 2.236, 5.0, 10.0, 20.0}) {
    for (const double speed_m_s : {0.0, 12.0}) {
      for (uint64_t seed = 1; seed <= 3; ++seed) {
        const NoiseRun run = RunNoise(c, sigma_m, speed_m_s, 300, 100, 0, seed);
        CHECK_TEXT(run.mean_relative_error < 0.2, "learned sigma off by more than 20%");
        CHECK_TEXT(run.worst_relative_error < 0.3, "learned sigma strays by more than 30%");
        worst = std::max(worst, run.mean_relative_error);
        worst_step = std::max(worst_step, run.worst_relative_error);
        ++cases;
      }
    }
  }
  std::printf("\nobservation noise, last 100 steps: mean off by %.3f, a step by %.3f at most\n",
              worst, worst_step);
  LONGS_EQUAL(30, cases);
}

// Every fifth step without a fix (each dropout restarts the probe chain: one vote per five
// steps is left): still within 20% at the end of 600 steps, for a small and a large sigma.
TEST(ObservationNoise, ConvergesThroughDropouts) {
  const estimate::EstimatorConfig c = estimate::DefaultConfig();
  for (const double sigma_m : {1.0, 20.0}) {
    const NoiseRun run = RunNoise(c, sigma_m, 12.0, 600, 100, 5, 4);
    CHECK(run.mean_relative_error < 0.2);
    CHECK(run.worst_relative_error < 0.3);
  }
  // Dropouts every other step leave no four consecutive fixes: nothing is learned, the prior
  // stays.
  const NoiseRun none = RunNoise(c, 10.0, 12.0, 200, 200, 2, 5);
  LONGS_EQUAL(2236, none.last_sigma_mm);
}

// A burst of 10 fixes 50-500 m off (a wrong detection) after convergence: the learned sigma
// moves by a few steps at most (each probe votes once; five outlier probes in a row vote up
// at the slowest rate), stays below twice the truth, and is back within 20% 100 steps later.
// The gate rejects the burst; the filter re-initialises on it and recovers.
TEST(ObservationNoise, BurstOfOutliersDoesNotBlowUp) {
  estimate::CvKalmanFilter kf(estimate::DefaultConfig());
  std::mt19937_64 rng(6);
  std::normal_distribution<double> normal(0.0, 2.236);
  std::uniform_real_distribution<double> jump(50.0, 500.0);
  auto noise = [&] { return normal(rng); };
  int32_t max_during_mm = 0;
  for (int32_t k = 0; k < 400; ++k) {
    const bool outlier = k >= 200 && k < 210;
    const double off_m = outlier ? jump(rng) : 0.0;
    static_cast<void>(kf.Step(NoisyObservation(5.0 * k + off_m, -off_m, noise)));
    if (k >= 200) max_during_mm = std::max(max_during_mm, kf.observation_noise().sigma_mm());
    if (k == 199 || k == 399) {
      CHECK(std::abs(kf.observation_noise().sigma_mm() / 2236.0 - 1.0) < 0.2);
    }
  }
  CHECK(max_during_mm < 2 * 2236);
}

// The bounds hold for a sensor far outside them: a noise-free stream goes to the floor
// (0.1 m), a 300 m noise to the ceiling (100 m), never beyond.
TEST(ObservationNoise, StaysWithinItsBounds) {
  const estimate::EstimatorConfig c = estimate::DefaultConfig();
  const NoiseRun quiet = RunNoise(c, 1e-9, 12.0, 300, 1, 0, 7);
  LONGS_EQUAL(estimate::ObservationNoise::kMinSigmaMm, quiet.last_sigma_mm);
  const NoiseRun loud = RunNoise(c, 300.0, 0.0, 300, 1, 0, 8);
  LONGS_EQUAL(estimate::ObservationNoise::kMaxSigmaMm, loud.last_sigma_mm);
  CHECK(loud.max_sigma_mm <= estimate::ObservationNoise::kMaxSigmaMm);
}

// A configured sigma is used: kFixed keeps it whatever the fixes say; kStated starts there
// and keeps it while the fixes agree (learning from the slowest rate); kLearned from the
// same prior moves at the fastest rate at first.
TEST(ObservationNoise, TheConfiguredSigmaIsUsed) {
  estimate::EstimatorConfig c = estimate::DefaultConfig();
  c.obs_sigma_mm = 10000;
  c.obs_noise_mode = estimate::ObsNoiseMode::kFixed;
  const NoiseRun fixed = RunNoise(c, 1.0, 12.0, 100, 100, 0, 9);
  LONGS_EQUAL(10000, fixed.last_sigma_mm);
  LONGS_EQUAL(10000, fixed.max_sigma_mm);
  c.obs_noise_mode = estimate::ObsNoiseMode::kStated;
  const NoiseRun stated = RunNoise(c, 10.0, 12.0, 300, 300, 0, 10);
  CHECK(stated.mean_relative_error < 0.1);  // starts right, slowest steps: stays close
  CHECK(stated.worst_relative_error < 0.2);
  const estimate::CvKalmanFilter kf(c);
  LONGS_EQUAL(7, kf.observation_noise().shift());
  c.obs_noise_mode = estimate::ObsNoiseMode::kLearned;
  const estimate::CvKalmanFilter learned(c);
  LONGS_EQUAL(1, learned.observation_noise().shift());
  // A wrong stated sigma (10 m for a 1 m sensor) is still left: within 20% after 300 steps.
  c.obs_noise_mode = estimate::ObsNoiseMode::kStated;
  const NoiseRun wrong = RunNoise(c, 1.0, 12.0, 300, 50, 0, 11);
  CHECK(wrong.mean_relative_error < 0.2);
}

// A fix with its own sigma is fused with it (a 50 m sigma barely moves the estimate, a 0.1 m
// sigma pulls it almost onto the fix), published as the sigma in use, and leaves the learned
// noise alone.
namespace {

struct SigmaResult {
  estimate::TargetEstimate estimate{};
  double residual_m = 0.0;   // |fix - estimate| after the last step
  bool updated = false;      // the last fix was fused
  bool learned_kept = true;  // the learned noise did not move on a fix with its own sigma
};

// 60 noisy fixes of a target driving +x at 5 m/s, then one 5 m off the line (inside the gate
// for every sigma here) with its own sigma last_sigma_mm (0: unknown).
SigmaResult RunWithLastSigma(int32_t last_sigma_mm) {
  estimate::CvKalmanFilter kf(estimate::DefaultConfig());
  std::mt19937_64 rng(12);
  std::normal_distribution<double> normal(0.0, 2.236);
  auto noise = [&] { return normal(rng); };
  for (int32_t k = 0; k < 60; ++k) static_cast<void>(kf.Step(NoisyObservation(5.0 * k, 0, noise)));
  const int32_t learned_mm = kf.observation_noise().sigma_mm();
  estimate::Observation obs = NoisyObservation(300.0, 5.0, noise);
  obs.sigma_mm = last_sigma_mm;
  SigmaResult r;
  r.updated = kf.Step(obs) == estimate::EstimateStatus::kUpdated;
  r.learned_kept = kf.observation_noise().sigma_mm() == learned_mm;
  r.estimate = kf.estimate();
  r.residual_m = std::hypot(obs.x_mm - r.estimate.x_mm, obs.y_mm - r.estimate.y_mm) / 1000.0;
  return r;
}

}  // namespace

TEST(ObservationNoise, PerObservationSigmaIsUsed) {
  const SigmaResult loose = RunWithLastSigma(50000);
  const SigmaResult tight = RunWithLastSigma(100);
  const SigmaResult unknown = RunWithLastSigma(0);
  CHECK(loose.updated && tight.updated && unknown.updated);
  CHECK(loose.learned_kept && tight.learned_kept);
  LONGS_EQUAL(50000, loose.estimate.obs_sigma_mm);
  LONGS_EQUAL(100, tight.estimate.obs_sigma_mm);
  CHECK(tight.residual_m < 0.1);  // weight P00 / (P00 + 0.01 m^2) > 0.99 of a < 10 m innovation
  CHECK(tight.residual_m < unknown.residual_m && unknown.residual_m < loose.residual_m);
  // A negative or oversized sigma is refused like an out-of-range coordinate.
  estimate::CvKalmanFilter kf(estimate::DefaultConfig());
  CHECK(kf.Step({0, 0, -1}) == estimate::EstimateStatus::kRejectedOutOfRange);
  CHECK(kf.Step({0, 0, estimate::kMaxObservationSigmaMm + 1}) ==
        estimate::EstimateStatus::kRejectedOutOfRange);
  CHECK(kf.estimate().quality == estimate::EstimateQuality::kNone);
  CHECK(estimate::Check({0, 0, estimate::kMaxObservationSigmaMm}) ==
        estimate::ObservationStatus::kOk);
}
