#pragma once
/// The air mass the simulated UAV flies through: a steady wind plus an optional gust process,
/// and the wind estimate an autopilot's EKF would hand to every controller.
///
/// Direction convention (meteorological): a wind "from 270 deg" comes from the west and blows
/// towards the east (+x). Degrees clockwise from north (+y), so the air mass's velocity over
/// the ground is speed * (-sin(from), -cos(from)) in the world frame (x east, y north).
///
/// Gusts: an Ornstein-Uhlenbeck process per world axis with stationary standard deviation
/// `gust_sigma_m_s` and time constant kGustTimeConstantS (a first-order, Dryden-like
/// spectrum), sampled every kWindSampleS with its exact discretisation, seeded per run
/// (std::mt19937_64 on its own stream, so the observation noise does not change with the wind).
///
/// The estimate: a first-order lag of the true wind with time constant kEstimateLagS (an EKF's
/// slow wind states), started converged on the true wind at t = 0 (the autopilot flew before
/// the hand-over), then under-read by kEstimateScale and rotated by kEstimateRotationDeg
/// (airspeed-sensor scale and heading-alignment errors). The bias is multiplicative, so a
/// still air mass is estimated as still.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "sim/types.hpp"

namespace mdptrack::sim {

/// Sample interval of the wind series, s (the plant integrates the wind between samples
/// piecewise linearly).
inline constexpr double kWindSampleS = 0.1;
/// Time constant of the gust process, s.
inline constexpr double kGustTimeConstantS = 10.0;
/// Time constant of the EKF wind estimate's lag, s.
inline constexpr double kEstimateLagS = 5.0;
/// The estimate's magnitude as a fraction of the lagged true wind.
inline constexpr double kEstimateScale = 0.95;
/// The estimate's direction error, degrees counter-clockwise.
inline constexpr double kEstimateRotationDeg = 5.0;
/// The largest accepted steady wind and gust sigma, m/s (beyond the Table I airspeed of
/// 12 m/s a fixed-wing UAV cannot hold station at all).
inline constexpr double kMaxWindSpeedMS = 30.0;

/// What `--wind SPEED[,FROM_DEG]` and `--gust SIGMA` ask for.
struct WindOptions {
  double speed_m_s = 0.0;       ///< Steady wind speed, [0, kMaxWindSpeedMS].
  double from_deg = 0.0;        ///< Where the wind comes from, degrees clockwise from north.
  double gust_sigma_m_s = 0.0;  ///< Gust standard deviation per axis, [0, kMaxWindSpeedMS].
  /// True when there is any wind: the controllers then get the estimate (else none at all,
  /// and every run is the still-air run bit for bit).
  [[nodiscard]] bool Any() const { return speed_m_s > 0.0 || gust_sigma_m_s > 0.0; }
};

/// The air mass's velocity, world frame, of a wind of `speed_m_s` from `from_deg`.
[[nodiscard]] Vec2 WindFromMeteorological(double speed_m_s, double from_deg);

/// Parses `SPEED[,FROM_DEG]`; on failure returns nullopt and sets *why.
[[nodiscard]] std::optional<WindOptions> ParseWindOption(const std::string& text, std::string* why);

/// The true wind and its estimate over one run, sampled every kWindSampleS from t = 0.
class WindSeries {
 public:
  /// Still air.
  WindSeries() = default;
  /// A steady wind plus gusts for `duration_s` (>= 0), seeded by `seed`.
  WindSeries(const WindOptions& options, double duration_s, uint64_t seed);
  /// A given true wind at t = i * kWindSampleS (held after the last sample); for tests.
  explicit WindSeries(std::vector<Vec2> true_samples_m_s);

  /// True wind at t_s (linear between samples, held outside them).
  [[nodiscard]] Vec2 TrueAt(double t_s) const;
  /// The EKF-like estimate at t_s (see the file comment).
  [[nodiscard]] Vec2 EstimateAt(double t_s) const;
  /// How far the air mass moves between t0_s and t1_s (t0 <= t1): the exact integral of the
  /// piecewise-linear true wind. Zero in still air.
  [[nodiscard]] Vec2 Displacement(double t0_s, double t1_s) const;
  /// No samples: still air.
  [[nodiscard]] bool still() const { return true_.empty(); }

 private:
  void Finish();
  [[nodiscard]] Vec2 Interpolate(const std::vector<Vec2>& series, double t_s) const;
  [[nodiscard]] Vec2 Integral(double t_s) const;

  std::vector<Vec2> true_;      ///< m/s at i * kWindSampleS.
  std::vector<Vec2> estimate_;  ///< m/s at i * kWindSampleS.
  std::vector<Vec2> integral_;  ///< m, air-mass displacement from t = 0 to i * kWindSampleS.
};

}  // namespace mdptrack::sim
