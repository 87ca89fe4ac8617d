// Host-only tests of lib/estimate: the float/double boundary against a long double rounding
// reference on random values (long double is double on 32-bit Arm), the paper's finite
// difference on simulated tracks, and the fixed-point Kalman filter against an Eigen double
// implementation of the same filter on noisy tracks with dropouts and outliers. Portable
// tests: estimate_test.cpp.
#include <Eigen/Dense>
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <numbers>
#include <random>
#include <vector>

#include "mdptrack/estimate/cv_kalman.hpp"
#include "mdptrack/estimate/estimate_types.hpp"
#include "mdptrack/estimate/finite_difference.hpp"
#include "mdptrack/estimate/observation.hpp"

// Last: CppUTest's leak-detection macros redefine new, which breaks Eigen and <functional>.
#include <CppUTest/TestHarness.h>

namespace {

namespace estimate = mdptrack::estimate;

// The same filter as lib/estimate/cv_kalman.hpp documents, in double with Eigen.
class RefKalman {
 public:
  explicit RefKalman(const estimate::EstimatorConfig& c)
      : c_(c),
        dt_(c.step_ms / 1000.0),
        r_(std::pow(c.obs_sigma_mm / 1000.0, 2)),
        g2_(std::pow(c.gate_millisigma / 1000.0, 2)),
        maneuver_nis_(c.maneuver_nis_milli / 1000.0) {
    const double a2 = std::pow(c.accel_sigma_mm_s2 / 1000.0, 2);
    q_ << a2 * std::pow(dt_, 4) / 4, a2 * std::pow(dt_, 3) / 2, a2 * std::pow(dt_, 3) / 2,
        a2 * dt_ * dt_;
    f_ << 1, dt_, 0, 1;
  }
  estimate::EstimateStatus Step(const Eigen::Vector2d& z) {
    if (quality_ == estimate::EstimateQuality::kNone ||
        quality_ == estimate::EstimateQuality::kStale) {
      const bool was_stale = quality_ == estimate::EstimateQuality::kStale;
      Init(z);
      return was_stale ? estimate::EstimateStatus::kReinitialised
                       : estimate::EstimateStatus::kInitialised;
    }
    if (quality_ == estimate::EstimateQuality::kPositionOnly) {
      const double t = (missed_ + 1) * dt_;
      x_.row(1) = (z.transpose() - x_.row(0)) / t;
      x_.row(0) = z.transpose();
      p_ << r_, r_ / t, r_ / t, 2 * r_ / (t * t);
      nis_mean_ = 1.0;
      quality_ = estimate::EstimateQuality::kTracking;
      missed_ = 0;
      rejections_ = 0;
      return estimate::EstimateStatus::kUpdated;
    }
    PredictState();
    const double s = p_(0, 0) + r_;
    const Eigen::Vector2d nu = z - x_.row(0).transpose();
    if (nu.squaredNorm() > g2_ * s) {
      ++rejections_;
      if (rejections_ >= c_.reinit_after_rejections) {
        Init(z);
        return estimate::EstimateStatus::kReinitialised;
      }
      CountMissed();
      return estimate::EstimateStatus::kRejectedOutlier;
    }
    nis_mean_ = 0.5 * (nis_mean_ + nu.squaredNorm() / (2.0 * s));
    const Eigen::Vector2d k = p_.col(0) / s;
    x_ += k * nu.transpose();
    const Eigen::RowVector2d h(1.0, 0.0);
    p_ = (Eigen::Matrix2d::Identity() - k * h) * p_;
    missed_ = 0;
    rejections_ = 0;
    return estimate::EstimateStatus::kUpdated;
  }
  estimate::EstimateStatus Predict() {
    if (quality_ == estimate::EstimateQuality::kNone)
      return estimate::EstimateStatus::kNotInitialised;
    if (quality_ == estimate::EstimateQuality::kStale) return estimate::EstimateStatus::kStale;
    if (quality_ == estimate::EstimateQuality::kTracking) PredictState();
    CountMissed();
    return quality_ == estimate::EstimateQuality::kStale ? estimate::EstimateStatus::kStale
                                                         : estimate::EstimateStatus::kPredicted;
  }
  Eigen::Vector2d position_m() const { return x_.row(0).transpose(); }
  Eigen::Vector2d velocity_m_s() const { return x_.row(1).transpose(); }
  const Eigen::Matrix2d& p() const { return p_; }
  bool maneuvering() const { return maneuver_nis_ > 0.0 && nis_mean_ > maneuver_nis_; }

 private:
  void Init(const Eigen::Vector2d& z) {
    x_.row(0) = z.transpose();
    x_.row(1).setZero();
    p_ << r_, 0, 0, 0;
    nis_mean_ = 1.0;
    quality_ = estimate::EstimateQuality::kPositionOnly;
    missed_ = 0;
    rejections_ = 0;
  }
  void PredictState() {
    x_ = f_ * x_;
    p_ = f_ * p_ * f_.transpose() + (maneuvering() ? c_.maneuver_q_scale : 1) * q_;
  }
  void CountMissed() {
    ++missed_;
    if (missed_ >= c_.stale_after_missed) quality_ = estimate::EstimateQuality::kStale;
  }
  estimate::EstimatorConfig c_;
  double dt_, r_, g2_, maneuver_nis_;
  double nis_mean_ = 1.0;
  Eigen::Matrix2d q_, f_, p_ = Eigen::Matrix2d::Zero();
  Eigen::Matrix2d x_ = Eigen::Matrix2d::Zero();  // rows: position, velocity; cols: x, y
  estimate::EstimateQuality quality_ = estimate::EstimateQuality::kNone;
  int missed_ = 0;
  int rejections_ = 0;
};

// A manoeuvring ground target: constant-speed segments with turns and speed changes.
struct Track {
  std::vector<Eigen::Vector2d> truth_m;
};
Track MakeTrack(std::mt19937_64& rng, int steps, double dt_s) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Track t;
  Eigen::Vector2d p(2e5 * (u(rng) - 0.5), 2e5 * (u(rng) - 0.5));  // anywhere in 200 km
  double heading = 2 * std::numbers::pi * u(rng);
  double speed = 12.0 * u(rng);
  double turn_rate = 0.0;
  for (int k = 0; k < steps; ++k) {
    if (k % 40 == 0) {
      turn_rate = (u(rng) - 0.5) * 0.1;  // up to 0.05 rad/s
      speed = std::clamp(speed + (u(rng) - 0.5) * 4.0, 0.0, 15.0);
    }
    heading += turn_rate * dt_s;
    p += dt_s * speed * Eigen::Vector2d(std::cos(heading), std::sin(heading));
    t.truth_m.push_back(p);
  }
  return t;
}

estimate::Observation ToObservation(const Eigen::Vector2d& z_m) {
  return {static_cast<int32_t>(std::lround(z_m.x() * 1000.0)),
          static_cast<int32_t>(std::lround(z_m.y() * 1000.0))};
}

}  // namespace

TEST_GROUP(ObservationHost){};

TEST(ObservationHost, FloatAndDoubleConversionMatchReferenceRounding) {
  std::mt19937_64 rng(31);
  for (int i = 0; i < 200000; ++i) {
    const auto bits = static_cast<uint32_t>(rng());
    const float f = std::bit_cast<float>(bits);
    const estimate::MmResult r = estimate::MmFromMetres(f);
    if (!std::isfinite(f)) {
      CHECK(r.status == estimate::ObservationStatus::kNotFinite);
      continue;
    }
    // f * 1000 is exact in double (24 + 10 bits); llround rounds ties away from zero.
    const double mm = static_cast<double>(f) * 1000.0;
    if (std::fabs(mm) > 1.0000000005e9 || std::llround(mm) > 1000000000 ||
        std::llround(mm) < -1000000000) {
      CHECK(r.status == estimate::ObservationStatus::kOutOfRange);
    } else {
      CHECK(r.status == estimate::ObservationStatus::kOk);
      LONGS_EQUAL(std::llround(mm), r.mm);
    }
    // Doubles in a useful range: d * 1000 rounded in long double (64-bit mantissa) is exact
    // enough except within 2^-11 mm of a tie, which random doubles do not hit.
    const double d = (static_cast<double>(rng() % 4000000001ULL) - 2e9) / 1000.0 +
                     static_cast<double>(rng() % 1000) / 1e6;
    const estimate::MmResult rd = estimate::MmFromMetres(d);
    const long long ref = std::llround(static_cast<long double>(d) * 1000.0L);
    if (ref > 1000000000 || ref < -1000000000) {
      CHECK(rd.status == estimate::ObservationStatus::kOutOfRange);
    } else {
      CHECK(rd.status == estimate::ObservationStatus::kOk);
      LONGS_EQUAL(ref, rd.mm);
    }
  }
}

TEST_GROUP(FiniteDifferenceHost){};

TEST(FiniteDifferenceHost, IsThePapersDifferenceOfTheLastTwoObservations) {
  std::mt19937_64 rng(32);
  std::normal_distribution<double> noise(0.0, 5.0);
  estimate::EstimatorConfig c = estimate::DefaultConfig();
  c.gate_distance_mm = 100000000;  // no gating here: compare the raw formula
  for (int trial = 0; trial < 20; ++trial) {
    estimate::FiniteDifferenceEstimator fd(c);
    const Track t = MakeTrack(rng, 200, 1.0);
    estimate::Observation prev{};
    for (size_t k = 0; k < t.truth_m.size(); ++k) {
      const Eigen::Vector2d z(t.truth_m[k].x() + noise(rng), t.truth_m[k].y() + noise(rng));
      const estimate::Observation obs = ToObservation(z);
      const estimate::EstimateStatus st = fd.Step(obs);
      const estimate::TargetEstimate& e = fd.estimate();
      LONGS_EQUAL(obs.x_mm, e.x_mm);
      if (k == 0) {
        CHECK(st == estimate::EstimateStatus::kInitialised);
        CHECK(e.quality == estimate::EstimateQuality::kPositionOnly);
      } else {
        CHECK(st == estimate::EstimateStatus::kUpdated);
        // v = (z_k - z_{k-1}) / dT, in Q16 m/s: mm/ms rounded to nearest (2^16 / 1000 exact
        // as a ratio, so the reference is exact integer arithmetic).
        const double vx = (static_cast<double>(obs.x_mm) - prev.x_mm) * 65536.0 / 1000.0;
        // llround of an exact ratio; the double is exact to 2^-20 LSB here.
        LONGS_EQUAL(std::llround(vx), e.vx_m_s.raw());
      }
      prev = obs;
    }
  }
}

TEST_GROUP(KalmanHost){};

TEST(KalmanHost, MatchesEigenDoubleFilterOnNoisyTracksWithDropouts) {
  std::mt19937_64 rng(33);
  std::normal_distribution<double> noise(0.0, 5.0);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  // The Eigen filter keeps R fixed; the learned noise is compared with its double twin in
  // tests/host/reference.
  estimate::EstimatorConfig c = estimate::DefaultConfig();
  c.obs_noise_mode = estimate::ObsNoiseMode::kFixed;
  double max_pos_err_mm = 0.0;
  double max_vel_err_m_s = 0.0;
  double max_p00_rel = 0.0;
  int steps = 0;
  int rejected = 0;
  int maneuver_steps = 0;
  for (int trial = 0; trial < 40; ++trial) {
    estimate::CvKalmanFilter kf(c);
    RefKalman ref(c);
    const Track t = MakeTrack(rng, 400, 1.0);
    for (const Eigen::Vector2d& truth : t.truth_m) {
      estimate::EstimateStatus st;
      estimate::EstimateStatus st_ref;
      if (u(rng) < 0.1) {  // 10% dropouts
        st = kf.Predict();
        st_ref = ref.Predict();
      } else {
        // Occasional 200 m outliers on top of the 5 m noise.
        const double jump = u(rng) < 0.02 ? 200.0 : 0.0;
        const estimate::Observation obs =
            ToObservation(Eigen::Vector2d(truth.x() + noise(rng) + jump, truth.y() + noise(rng)));
        st = kf.Step(obs);
        st_ref = ref.Step(Eigen::Vector2d(obs.x_mm / 1000.0, obs.y_mm / 1000.0));
      }
      // The same decisions (gating, stale, re-init) every step.
      CHECK(st == st_ref);
      if (st == estimate::EstimateStatus::kRejectedOutlier) ++rejected;
      const estimate::TargetEstimate& e = kf.estimate();
      // The same manoeuvre-detector decisions (the next prediction's process noise).
      CHECK(e.maneuver == ref.maneuvering());
      if (e.maneuver) ++maneuver_steps;
      const Eigen::Vector2d rp = ref.position_m() * 1000.0;
      max_pos_err_mm = std::max(max_pos_err_mm,
                                std::max(std::fabs(e.x_mm - rp.x()), std::fabs(e.y_mm - rp.y())));
      const Eigen::Vector2d rv = ref.velocity_m_s();
      max_vel_err_m_s =
          std::max(max_vel_err_m_s, std::max(std::fabs(e.vx_m_s.raw() / 65536.0 - rv.x()),
                                             std::fabs(e.vy_m_s.raw() / 65536.0 - rv.y())));
      max_p00_rel =
          std::max(max_p00_rel, std::fabs(kf.covariance().p00_m2.raw() / 65536.0 - ref.p()(0, 0)) /
                                    ref.p()(0, 0));
      ++steps;
    }
  }
  std::printf(
      "\nkalman_vs_eigen over %d steps (%d rejected, %d manoeuvring): max |dpos| %.3f mm, max "
      "|dvel| %.6f m/s, max rel dP00 %.2e\n",
      steps, rejected, maneuver_steps, max_pos_err_mm, max_vel_err_m_s, max_p00_rel);
  // Position: 0.5 mm output rounding plus accumulated Q16 rounding (1.5e-5 m per operation,
  // a few operations per step, contracted by the filter); measured 0.67 mm, bound 2 mm (3x).
  CHECK(max_pos_err_mm <= 2.0);
  // Velocity: Q16 resolution 1.5e-5 m/s plus gain and covariance rounding; measured 4.3e-5
  // m/s, bound 2e-4 m/s (~5x), 1/5000 of a 1 m/s table speed step.
  CHECK(max_vel_err_m_s <= 2e-4);
  // Covariance: Q16 (1.5e-5) on P00 of ~10 m^2 with one rounding per term; measured 1.1e-5
  // relative, bound 1e-4 (~10x, the smallest P00 values carry the largest relative error).
  CHECK(max_p00_rel <= 1e-4);
  CHECK(rejected > 0);        // the outliers were exercised
  CHECK(maneuver_steps > 0);  // ... and the manoeuvre detector (5 m noise on a 2.2 m model)
}
