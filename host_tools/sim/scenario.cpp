#include "sim/scenario.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <numbers>
#include <random>
#include <sstream>

#include "io/input_file.hpp"

namespace mdptrack::sim {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;
constexpr double kUavStartOffsetM = 150.0;

UavState StartSouthOf(Vec2 target_m) { return {{target_m.x, target_m.y - kUavStartOffsetM}, 0.0}; }

/// A straight leg of a polyline track.
struct Leg {
  double heading_deg;
  double length_m;
  bool slow_at_end;  ///< A sharp turn (or the end) follows: brake to the minimum speed.
};

/// Samples a polyline starting at the origin with a trapezoidal speed profile: speed rises
/// from min_speed at the start and at every slow point with `accel`, capped at max_speed.
std::vector<TargetSample> SamplePolyline(const std::vector<Leg>& legs, double min_speed_m_s,
                                         double max_speed_m_s, double accel_m_s2,
                                         bool slow_at_start, double step_s) {
  std::vector<double> leg_start_m;  // arc length at each leg's start
  std::vector<Vec2> leg_origin_m;
  std::vector<double> slow_points_m;  // arc lengths where the speed must be min_speed
  double s_m = 0.0;
  Vec2 p_m{};
  if (slow_at_start) slow_points_m.push_back(0.0);
  for (const Leg& leg : legs) {
    leg_start_m.push_back(s_m);
    leg_origin_m.push_back(p_m);
    s_m += leg.length_m;
    p_m = p_m + leg.length_m * UnitFromAngle(leg.heading_deg * kDegToRad);
    if (leg.slow_at_end) slow_points_m.push_back(s_m);
  }
  const double total_m = s_m;

  auto speed_at = [&](double s) {
    double v = max_speed_m_s;
    for (const double slow : slow_points_m) {
      v = std::min(
          v, std::sqrt(min_speed_m_s * min_speed_m_s + 2.0 * accel_m_s2 * std::abs(s - slow)));
    }
    return v;
  };
  auto leg_at = [&](double s) {
    size_t i = 0;
    while (i + 1 < legs.size() && s >= leg_start_m[i + 1]) ++i;
    return i;
  };
  auto sample = [&](double t, double s) {
    const size_t i = leg_at(s);
    const Vec2 dir = UnitFromAngle(legs[i].heading_deg * kDegToRad);
    TargetSample out;
    out.t_s = t;
    out.position_m = leg_origin_m[i] + (s - leg_start_m[i]) * dir;
    out.velocity_m_s = speed_at(s) * dir;
    return out;
  };

  // Integrate ds/dt = v(s) with midpoint steps of 10 ms; sample every step_s.
  constexpr int32_t kSubsteps = 100;
  const double h = step_s / kSubsteps;
  std::vector<TargetSample> track;
  double t = 0.0;
  double s = 0.0;
  // Bound: the slowest speed is min_speed > 0, so the path ends after total/min_speed.
  const auto max_samples = static_cast<size_t>(total_m / (min_speed_m_s * step_s)) + 2;
  while (s < total_m && track.size() < max_samples) {
    track.push_back(sample(t, s));
    for (int32_t j = 0; j < kSubsteps; ++j) {
      const double mid = s + 0.5 * h * speed_at(s);
      s = std::min(total_m, s + h * speed_at(mid));
    }
    t += step_s;
  }
  return track;
}

Scenario PolylineScenario(std::string name, const std::vector<Leg>& legs, double min_speed,
                          double max_speed, double accel, bool slow_at_start) {
  Scenario sc;
  sc.name = std::move(name);
  sc.track = SamplePolyline(legs, min_speed, max_speed, accel, slow_at_start, 1.0);
  sc.uav_start = StartSouthOf(sc.track.front().position_m);
  return sc;
}

std::string FormatSpeed(double v) {
  std::ostringstream os;
  os.precision(1);
  os << std::fixed << v;
  return os.str();
}

bool ParseDouble(std::string_view text, double& out) {
  while (!text.empty() && (text.front() == ' ' || text.front() == '\t')) text.remove_prefix(1);
  while (!text.empty() && (text.back() == ' ' || text.back() == '\t' || text.back() == '\r')) {
    text.remove_suffix(1);
  }
  if (text.empty()) return false;
  if (text.front() == '+') text.remove_prefix(1);
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), out);
  return ec == std::errc() && ptr == text.data() + text.size();
}

/// Speed and heading rate of a kinematic target at time t.
struct Motion {
  double speed_m_s = 0.0;
  double heading_rate_rad_s = 0.0;
};

/// A target from its speed and heading rate over time, starting at the origin heading +x:
/// midpoint steps of 10 ms, `steps` samples at t = 0, step_s, ... with the velocity of t.
template <typename MotionAt>
std::vector<TargetSample> SampleKinematic(int32_t steps, double step_s, MotionAt motion_at) {
  constexpr int32_t kSubsteps = 100;
  const double h = step_s / kSubsteps;
  std::vector<TargetSample> track;
  Vec2 p_m{};
  double heading_rad = 0.0;
  for (int32_t k = 0; k < steps; ++k) {
    const double t = k * step_s;
    track.push_back({t, p_m, motion_at(t).speed_m_s * UnitFromAngle(heading_rad)});
    for (int32_t j = 0; j < kSubsteps; ++j) {
      const Motion mid = motion_at(t + (j + 0.5) * h);
      const double mid_heading_rad = heading_rad + 0.5 * h * mid.heading_rate_rad_s;
      p_m = p_m + (h * mid.speed_m_s) * UnitFromAngle(mid_heading_rad);
      heading_rad += h * mid.heading_rate_rad_s;
    }
  }
  return track;
}

/// A uniform draw in [lo, hi) from the raw 53 top bits of std::mt19937_64 (its output is fixed
/// by the standard; the distributions' are not).
double Uniform(std::mt19937_64& rng, double lo, double hi) {
  const double unit = static_cast<double>(rng() >> 11) * 0x1.0p-53;
  return lo + (hi - lo) * unit;
}

Scenario KinematicScenario(std::string name, std::vector<TargetSample> track) {
  Scenario sc;
  sc.name = std::move(name);
  sc.track = std::move(track);
  sc.uav_start = StartSouthOf(sc.track.front().position_m);
  return sc;
}

Scenario ParkedScenario() {
  return KinematicScenario("parked", SampleKinematic(300, 1.0, [](double) { return Motion{}; }));
}

Scenario WalkerScenario() {
  constexpr int32_t kSteps = 300;
  constexpr double kTurnS = 5.0;
  // The turns: start time and heading rate, drawn once from the generator seed.
  struct Turn {
    double start_s;
    double rate_rad_s;
  };
  std::vector<Turn> turns;
  std::mt19937_64 rng(0x5741);
  for (double t = Uniform(rng, 15.0, 40.0); t < kSteps; t += Uniform(rng, 15.0, 40.0)) {
    const double sign = Uniform(rng, 0.0, 1.0) < 0.5 ? -1.0 : 1.0;
    turns.push_back({t, sign * Uniform(rng, 30.0, 150.0) * kDegToRad / kTurnS});
  }
  return KinematicScenario("walker", SampleKinematic(kSteps, 1.0, [&turns](double t) {
                             Motion m{0.75 + 0.25 * std::sin(2.0 * std::numbers::pi * t / 47.0)};
                             for (const Turn& turn : turns) {
                               if (t >= turn.start_s && t < turn.start_s + kTurnS) {
                                 m.heading_rate_rad_s = turn.rate_rad_s;
                               }
                             }
                             return m;
                           }));
}

Scenario StopGoScenario() {
  constexpr double kCruiseMS = 9.0;
  constexpr double kAccelMS2 = 1.5;
  constexpr double kBrakeMS2 = 2.0;
  constexpr double kCruiseS = 20.0;
  constexpr double kStandS = 20.0;
  constexpr double kUpS = kCruiseMS / kAccelMS2;
  constexpr double kDownS = kCruiseMS / kBrakeMS2;
  constexpr double kCycleS = kUpS + kCruiseS + kDownS + kStandS;
  return KinematicScenario("stopgo", SampleKinematic(400, 1.0, [](double t) {
                             const double c = std::fmod(t, kCycleS);
                             double v = 0.0;
                             if (c < kUpS) {
                               v = kAccelMS2 * c;
                             } else if (c < kUpS + kCruiseS) {
                               v = kCruiseMS;
                             } else if (c < kUpS + kCruiseS + kDownS) {
                               v = kCruiseMS - kBrakeMS2 * (c - kUpS - kCruiseS);
                             }
                             return Motion{v};
                           }));
}

Scenario CircleScenario() {
  constexpr double kSpeedMS = 8.0;
  constexpr double kRadiusM = 150.0;
  return KinematicScenario("circle", SampleKinematic(360, 1.0, [](double) {
                             return Motion{kSpeedMS, kSpeedMS / kRadiusM};
                           }));
}

Scenario SCurveScenario() {
  constexpr double kSpeedMS = 9.0;
  constexpr double kAmplitudeRad = 70.0 * kDegToRad;
  constexpr double kPeriodS = 150.0;
  constexpr double kW = 2.0 * std::numbers::pi / kPeriodS;
  // heading(t) = A sin(w t): its rate A w cos(w t).
  return KinematicScenario("scurve", SampleKinematic(360, 1.0, [](double t) {
                             return Motion{kSpeedMS, kAmplitudeRad * kW * std::cos(kW * t)};
                           }));
}

Scenario Turn90Scenario() {
  constexpr double kSpeedMS = 11.0;
  constexpr double kLegM = 150.0 * kSpeedMS;
  const std::vector<Leg> legs = {{0.0, kLegM, false}, {-90.0, kLegM, false}};
  Scenario sc = PolylineScenario("turn90", legs, kSpeedMS, kSpeedMS, 1.0, false);
  sc.track.resize(std::min<size_t>(sc.track.size(), 300));
  return sc;
}

Scenario WanderScenario() {
  std::mt19937_64 rng(0x57A4);
  const double speed_w1 = 2.0 * std::numbers::pi / Uniform(rng, 40.0, 120.0);
  const double speed_w2 = 2.0 * std::numbers::pi / Uniform(rng, 40.0, 120.0);
  const double speed_p1 = Uniform(rng, 0.0, 2.0 * std::numbers::pi);
  const double speed_p2 = Uniform(rng, 0.0, 2.0 * std::numbers::pi);
  const double turn_w1 = 2.0 * std::numbers::pi / Uniform(rng, 30.0, 90.0);
  const double turn_w2 = 2.0 * std::numbers::pi / Uniform(rng, 30.0, 90.0);
  const double turn_p1 = Uniform(rng, 0.0, 2.0 * std::numbers::pi);
  const double turn_p2 = Uniform(rng, 0.0, 2.0 * std::numbers::pi);
  constexpr double kMaxRateRadS = 6.0 * kDegToRad;
  return KinematicScenario("wander", SampleKinematic(360, 1.0, [=](double t) {
                             return Motion{5.5 + 2.0 * std::sin(speed_w1 * t + speed_p1) +
                                               1.5 * std::sin(speed_w2 * t + speed_p2),
                                           kMaxRateRadS * (0.6 * std::sin(turn_w1 * t + turn_p1) +
                                                           0.4 * std::sin(turn_w2 * t + turn_p2))};
                           }));
}

}  // namespace

Scenario StraightScenario(double speed_m_s, int32_t steps) {
  Scenario sc;
  sc.name = "straight" + FormatSpeed(speed_m_s);
  for (int32_t k = 0; k < steps; ++k) {
    const double t = k;
    sc.track.push_back({t, {speed_m_s * t, 0.0}, {speed_m_s, 0.0}});
  }
  sc.uav_start = StartSouthOf({0.0, 0.0});
  return sc;
}

Scenario CycloidScenario(int32_t steps, double period_s, double max_speed_m_s) {
  Scenario sc;
  sc.name = "cycloid";
  const double w = 2.0 * std::numbers::pi / period_s;
  const double r = max_speed_m_s / (2.0 * w);
  for (int32_t k = 0; k < steps; ++k) {
    const double t = k;
    const double phi = w * t;
    sc.track.push_back({t,
                        {r * (phi - std::sin(phi)), r * (1.0 - std::cos(phi))},
                        {r * w * (1.0 - std::cos(phi)), r * w * std::sin(phi)}});
  }
  sc.uav_start = StartSouthOf({0.0, 0.0});
  return sc;
}

Scenario ArrowheadScenario() {
  const std::vector<Leg> legs = {{0.0, 1200.0, true},
                                 {150.0, 550.0, true},
                                 {270.0, 550.0, true},
                                 {30.0, 450.0, false},
                                 {45.0, 700.0, false}};
  return PolylineScenario("arrowhead", legs, 1.1, 13.0, 0.35, true);
}

Scenario ZigzagScenario(int32_t legs, double leg_m, double speed_m_s) {
  std::vector<Leg> path;
  for (int32_t i = 0; i < legs; ++i) path.push_back({i % 2 == 0 ? 45.0 : -45.0, leg_m, false});
  return PolylineScenario("zigzag", path, speed_m_s, speed_m_s, 1.0, false);
}

const std::vector<std::string>& HeldoutScenarioNames() {
  static const std::vector<std::string> names = {"parked", "walker", "stopgo", "circle",
                                                 "scurve", "turn90", "wander"};
  return names;
}

std::optional<Scenario> HeldoutScenario(const std::string& name) {
  if (name == "parked") return ParkedScenario();
  if (name == "walker") return WalkerScenario();
  if (name == "stopgo") return StopGoScenario();
  if (name == "circle") return CircleScenario();
  if (name == "scurve") return SCurveScenario();
  if (name == "turn90") return Turn90Scenario();
  if (name == "wander") return WanderScenario();
  return std::nullopt;
}

CsvTrackResult ReadCsvTrack(const std::filesystem::path& path, double step_s) {
  CsvTrackResult result;
  const std::optional<std::string> text =
      io::ReadTextFileBounded(path, io::kMaxTrackFileBytes, "track", &result.error);
  if (!text) return result;
  return ParseCsvTrack(*text, "csv:" + path.filename().string(), step_s);
}

CsvTrackResult ParseCsvTrack(const std::string& text, const std::string& name, double step_s) {
  CsvTrackResult result;
  std::istringstream in(text);
  constexpr double kLimit = 1e7;
  constexpr double kTimeTolS = 1e-6;
  Scenario sc;
  sc.name = name;
  std::string line;
  int32_t line_no = 0;
  bool header_allowed = true;
  while (std::getline(in, line)) {
    ++line_no;
    const std::string where = "line " + std::to_string(line_no) + ": ";
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos || line.front() == '#') continue;
    std::vector<std::string_view> fields;
    std::string_view rest(line);
    while (true) {
      const size_t comma = rest.find(',');
      fields.push_back(rest.substr(0, comma));
      if (comma == std::string_view::npos) break;
      rest.remove_prefix(comma + 1);
    }
    if (fields.size() != 3) {
      result.error = where + "expected 3 fields t,x,y, got " + std::to_string(fields.size());
      return result;
    }
    double v[3];
    bool ok = true;
    for (size_t i = 0; i < 3; ++i) ok = ok && ParseDouble(fields[i], v[i]);
    if (!ok) {
      if (header_allowed && line.find_first_of("0123456789") == std::string::npos) {
        header_allowed = false;
        continue;
      }
      result.error = where + "not a number";
      return result;
    }
    header_allowed = false;
    for (const double x : v) {
      if (!std::isfinite(x)) {
        result.error = where + "value is not finite";
        return result;
      }
      if (std::abs(x) > kLimit) {
        result.error = where + "value out of range (|v| > 1e7)";
        return result;
      }
    }
    if (!sc.track.empty()) {
      const double expected = sc.track.front().t_s + step_s * static_cast<double>(sc.track.size());
      if (std::abs(v[0] - expected) > kTimeTolS) {
        result.error = where + "t must advance by " + FormatSpeed(step_s) + " s per row";
        return result;
      }
    }
    sc.track.push_back({v[0], {v[1], v[2]}, {}});
  }
  if (sc.track.size() < 2) {
    result.error = "need at least 2 samples, got " + std::to_string(sc.track.size());
    return result;
  }
  const size_t n = sc.track.size();
  for (size_t k = 0; k < n; ++k) {
    const size_t a = k == 0 ? 0 : k - 1;
    const size_t b = k + 1 == n ? k : k + 1;
    sc.track[k].velocity_m_s = (1.0 / (step_s * static_cast<double>(b - a))) *
                               (sc.track[b].position_m - sc.track[a].position_m);
  }
  // Time is re-based so that sample k is at t = k * step_s, like the generated scenarios.
  const double t0 = sc.track.front().t_s;
  for (auto& s : sc.track) s.t_s -= t0;
  sc.uav_start = StartSouthOf(sc.track.front().position_m);
  result.scenario = std::move(sc);
  return result;
}

CsvTrackResult MakeScenario(const std::string& name) {
  CsvTrackResult r;
  constexpr int32_t kStraightSteps = 300;
  if (name == "straight1.3") {
    r.scenario = StraightScenario(1.3, kStraightSteps);
  } else if (name == "straight4.0") {
    r.scenario = StraightScenario(4.0, kStraightSteps);
  } else if (name == "straight11.0") {
    r.scenario = StraightScenario(11.0, kStraightSteps);
  } else if (name == "cycloid") {
    r.scenario = CycloidScenario();
  } else if (name == "arrowhead") {
    r.scenario = ArrowheadScenario();
  } else if (name == "zigzag") {
    r.scenario = ZigzagScenario();
  } else if (std::optional<Scenario> heldout = HeldoutScenario(name)) {
    r.scenario = std::move(heldout);
  } else if (name.rfind("csv:", 0) == 0) {
    return ReadCsvTrack(name.substr(4));
  } else {
    r.error = "unknown scenario '" + name +
              "' (straight1.3, straight4.0, straight11.0, cycloid, arrowhead, zigzag, parked, "
              "walker, stopgo, circle, scurve, turn90, wander, csv:FILE)";
  }
  return r;
}

std::vector<std::optional<Vec2>> Observe(const std::vector<TargetSample>& track,
                                         const ObservationModel& model, uint64_t seed) {
  std::vector<std::optional<Vec2>> out;
  out.reserve(track.size());
  for (auto& sample : ObserveStream(track, model, seed, 1, 1.0)) out.push_back(sample.obs_m);
  return out;
}

Vec2 TargetPositionAt(const std::vector<TargetSample>& track, double t_s, double step_s) {
  if (track.empty()) return {};
  const double pos = t_s / step_s;
  if (pos <= 0.0) return track.front().position_m;
  const auto k = static_cast<size_t>(pos);
  if (k + 1 >= track.size()) return track.back().position_m;
  const double f = pos - static_cast<double>(k);
  if (f == 0.0) return track[k].position_m;
  const TargetSample& a = track[k];
  const TargetSample& b = track[k + 1];
  const double f2 = f * f;
  const double f3 = f2 * f;
  const double h00 = 2.0 * f3 - 3.0 * f2 + 1.0;
  const double h10 = f3 - 2.0 * f2 + f;
  const double h01 = -2.0 * f3 + 3.0 * f2;
  const double h11 = f3 - f2;
  return h00 * a.position_m + (h10 * step_s) * a.velocity_m_s + h01 * b.position_m +
         (h11 * step_s) * b.velocity_m_s;
}

std::vector<ObservationSample> ObserveStream(const std::vector<TargetSample>& track,
                                             const ObservationModel& model, uint64_t seed,
                                             int32_t per_step, double step_s) {
  const int32_t n = std::clamp(per_step, 1, kMaxObservationsPerStep);
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, std::sqrt(std::max(0.0, model.noise_variance_m2)));
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<ObservationSample> out;
  out.reserve(track.size() * static_cast<size_t>(n));
  int32_t dropout_left = 0;
  for (size_t k = 0; k < track.size(); ++k) {
    bool dropped = false;
    for (int32_t j = 0; j < n; ++j) {
      // Draw noise and the dropout coin for every observation so a stream's noise does not
      // depend on the dropout settings.
      const Vec2 e{noise(rng), noise(rng)};
      const double coin = unit(rng);
      ObservationSample o;
      o.step = k;
      o.decision = j == 0;
      o.t_s = j == 0 ? track[k].t_s : track[k].t_s + step_s * j / n;
      if (j == 0) {
        if (k > 0 && dropout_left == 0 && coin < model.dropout_probability) {
          dropout_left = std::max(1, model.dropout_burst_steps);
        }
        dropped = k > 0 && dropout_left > 0;
        if (dropped) --dropout_left;
      }
      if (!dropped) {
        const Vec2 truth = j == 0 ? track[k].position_m : TargetPositionAt(track, o.t_s, step_s);
        o.obs_m = truth + e;
      }
      out.push_back(o);
    }
  }
  return out;
}

}  // namespace mdptrack::sim
