#include "sim/wind.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <numbers>
#include <random>

namespace mdptrack::sim {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;

bool ParseStrict(std::string_view text, double* out) {
  if (text.empty()) return false;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), *out);
  return ec == std::errc() && ptr == text.data() + text.size() && std::isfinite(*out);
}

}  // namespace

Vec2 WindFromMeteorological(double speed_m_s, double from_deg) {
  const double from_rad = from_deg * kDegToRad;
  return {-speed_m_s * std::sin(from_rad), -speed_m_s * std::cos(from_rad)};
}

std::optional<WindOptions> ParseWindOption(const std::string& text, std::string* why) {
  const size_t comma = text.find(',');
  const std::string_view all(text);
  const std::string_view speed_text = all.substr(0, comma);
  WindOptions w;
  if (!ParseStrict(speed_text, &w.speed_m_s)) {
    *why = "--wind: speed '" + std::string(speed_text) + "' is not a number (SPEED[,FROM_DEG])";
    return std::nullopt;
  }
  if (w.speed_m_s < 0.0 || w.speed_m_s > kMaxWindSpeedMS) {
    *why = "--wind: speed must be in [0, 30] m/s";
    return std::nullopt;
  }
  if (comma != std::string::npos) {
    const std::string_view dir_text = all.substr(comma + 1);
    if (!ParseStrict(dir_text, &w.from_deg)) {
      *why = "--wind: direction '" + std::string(dir_text) +
             "' is not a number (degrees clockwise from north the wind comes from)";
      return std::nullopt;
    }
    if (w.from_deg < 0.0 || w.from_deg > 360.0) {
      *why = "--wind: direction must be in [0, 360] degrees";
      return std::nullopt;
    }
  }
  return w;
}

WindSeries::WindSeries(const WindOptions& options, double duration_s, uint64_t seed) {
  if (!options.Any()) return;
  const Vec2 steady = WindFromMeteorological(options.speed_m_s, options.from_deg);
  const auto samples = static_cast<size_t>(std::ceil(std::max(0.0, duration_s) / kWindSampleS)) + 2;
  true_.reserve(samples);
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> unit(0.0, 1.0);
  const double sigma = options.gust_sigma_m_s;
  // Exact discretisation of dg = -g/tau dt + sigma sqrt(2/tau) dW: stationary from the start.
  const double a = std::exp(-kWindSampleS / kGustTimeConstantS);
  const double drive = sigma * std::sqrt(1.0 - a * a);
  Vec2 gust{sigma * unit(rng), sigma * unit(rng)};
  for (size_t i = 0; i < samples; ++i) {
    true_.push_back(steady + gust);
    const double nx = unit(rng);
    const double ny = unit(rng);
    gust = {a * gust.x + drive * nx, a * gust.y + drive * ny};
  }
  Finish();
}

WindSeries::WindSeries(std::vector<Vec2> true_samples_m_s) : true_(std::move(true_samples_m_s)) {
  Finish();
}

void WindSeries::Finish() {
  if (true_.empty()) return;
  const double a = std::exp(-kWindSampleS / kEstimateLagS);
  const double rot = kEstimateRotationDeg * kDegToRad;
  const double c = kEstimateScale * std::cos(rot);
  const double s = kEstimateScale * std::sin(rot);
  estimate_.clear();
  integral_.clear();
  Vec2 lagged = true_.front();
  Vec2 moved{};
  for (size_t i = 0; i < true_.size(); ++i) {
    if (i > 0) {
      lagged = a * lagged + (1.0 - a) * true_[i];
      moved = moved + (0.5 * kWindSampleS) * (true_[i - 1] + true_[i]);
    }
    estimate_.push_back({c * lagged.x - s * lagged.y, s * lagged.x + c * lagged.y});
    integral_.push_back(moved);
  }
}

Vec2 WindSeries::Interpolate(const std::vector<Vec2>& series, double t_s) const {
  if (series.empty()) return {};
  const double pos = std::max(0.0, t_s) / kWindSampleS;
  const auto i = static_cast<size_t>(pos);
  if (i + 1 >= series.size()) return series.back();
  const double f = pos - static_cast<double>(i);
  return series[i] + f * (series[i + 1] - series[i]);
}

Vec2 WindSeries::TrueAt(double t_s) const { return Interpolate(true_, t_s); }

Vec2 WindSeries::EstimateAt(double t_s) const { return Interpolate(estimate_, t_s); }

Vec2 WindSeries::Integral(double t_s) const {
  const double t = std::max(0.0, t_s);
  const double pos = t / kWindSampleS;
  const auto i = static_cast<size_t>(pos);
  if (i + 1 >= true_.size()) {
    const double t_last = static_cast<double>(true_.size() - 1) * kWindSampleS;
    return integral_.back() + (t - t_last) * true_.back();
  }
  const double dt = t - static_cast<double>(i) * kWindSampleS;
  const Vec2 slope = (1.0 / kWindSampleS) * (true_[i + 1] - true_[i]);
  return integral_[i] + dt * true_[i] + (0.5 * dt * dt) * slope;
}

Vec2 WindSeries::Displacement(double t0_s, double t1_s) const {
  if (true_.empty()) return {};
  return Integral(t1_s) - Integral(t0_s);
}

}  // namespace mdptrack::sim
