#pragma once
/// Target tracks (the paper's Figs. 6-9 and CSV files) and the observation stream.
///
/// A track is sampled at the decision step (1 Hz): sample k is the target at t = k * step_s.
/// Each scenario also fixes the UAV's initial state (documented per generator).

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "sim/types.hpp"

namespace mdptrack::sim {

/// One sample of the true target motion.
struct TargetSample {
  double t_s = 0.0;
  Vec2 position_m;
  Vec2 velocity_m_s;  ///< True velocity at t_s (for tests and plots; controllers never see it).
};

/// A named target track with the UAV's initial state.
struct Scenario {
  std::string name;
  std::vector<TargetSample> track;  ///< At least 2 samples, t_s = k * step_s.
  UavState uav_start;
};

/// Straight line along +x from the origin at constant speed (Fig. 6). The UAV starts
/// 150 m south of the target heading +x (parallel to it), a typical hand-over geometry.
[[nodiscard]] Scenario StraightScenario(double speed_m_s, int32_t steps);

/// Cycloid x = r (phi - sin phi), y = r (1 - cos phi), phi = 2 pi t / period_s, with
/// r = max_speed / (2 * 2 pi / period): speed 2 r w |sin(phi/2)| goes 0 -> 11 m/s -> 0 and the
/// direction reverses (a cusp) once per period (Fig. 7). Period 120 s, 3 periods (360 steps).
/// The UAV starts 150 m south of the (parked) target heading +x.
[[nodiscard]] Scenario CycloidScenario(int32_t steps = 360, double period_s = 120.0,
                                       double max_speed_m_s = 11.0);

/// Arrowhead (Fig. 8): from the origin along +x, legs with headings 0, 150, 270, 30, 45 deg and
/// lengths 1200, 550, 550, 450, 700 m: three sharp turns (150, 120, 120 deg) and one slight
/// turn (15 deg). The speed ramps at 0.35 m/s^2 from 1.1 m/s at the start and at each sharp
/// turn (and down to it before each), capped at 13 m/s (reached mid first leg and on the last
/// legs); the slight turn is taken at speed. The UAV starts 150 m south of the
/// target heading +x. Returns as many 1 Hz samples as the path takes.
[[nodiscard]] Scenario ArrowheadScenario();

/// Zigzag (Fig. 9): legs alternating headings +45 and -45 deg (90 deg turns), 630 m each
/// (60 s), at a constant 10.5 m/s; 6 legs (360 steps). The UAV starts 150 m south of the
/// target heading +x.
[[nodiscard]] Scenario ZigzagScenario(int32_t legs = 6, double leg_m = 630.0,
                                      double speed_m_s = 10.5);

/// The held-out set: target paths unlike the paper's, flown only to judge a controller that
/// was tuned on the paper's six scenarios (seeds 1-20), never to tune one. Written down before
/// any tuning against it, each deterministic (its random draws come from a fixed generator
/// seed, the raw std::mt19937_64 stream, the same on every platform), sampled at 1 Hz, the UAV
/// starting 150 m south of the target heading +x:
/// - `parked`: a target standing at the origin, 300 steps.
/// - `walker`: a walker at 0.5-1 m/s (0.75 + 0.25 sin(2 pi t / 47 s)) who turns every 15-40 s
///   by 30-150 deg left or right over 5 s (drawn from generator seed 0x5741), 300 steps.
/// - `stopgo`: stop-and-go traffic along +x: 1.5 m/s^2 up to 9 m/s, 20 s at 9 m/s, 2 m/s^2
///   down to a stop, 20 s standing, again; 400 steps.
/// - `circle`: a counter-clockwise circle of radius 150 m at 8 m/s (118 s a lap), 360 steps.
/// - `scurve`: an S-curve road at 9 m/s, heading 70 deg sin(2 pi t / 150 s) (turn radius
///   down to 176 m), 360 steps.
/// - `turn90`: a fast straight at 11 m/s along +x for 150 s, then a sharp right turn of 90
///   deg at speed and 150 s along -y; 300 steps.
/// - `wander`: a random smooth path: speed 5.5 m/s plus two sinusoids (2 and 1.5 m/s, periods
///   40-120 s), heading rate two sinusoids (at most 0.6 * 6 + 0.4 * 6 = 6 deg/s, periods
///   30-90 s), periods and phases drawn from generator seed 0x57A4; 360 steps.
/// Their observation seeds are their own, kHeldoutFirstSeed onwards (1001-1010), apart from
/// the tuning seeds (1-20; `--seeds` is at most 1000, so the default first seed 1 never reaches
/// them); `mdptrack sim --heldout` flies the set.
[[nodiscard]] const std::vector<std::string>& HeldoutScenarioNames();
inline constexpr uint64_t kHeldoutFirstSeed = 1001;
inline constexpr int32_t kHeldoutSeeds = 10;

/// The held-out scenario of that name, std::nullopt for any other name.
[[nodiscard]] std::optional<Scenario> HeldoutScenario(const std::string& name);

/// Outcome of reading a CSV track.
struct CsvTrackResult {
  std::optional<Scenario> scenario;  ///< Set on success.
  std::string error;                 ///< "line N: reason" on failure.
};

/// Reads `t,x,y` rows (s, m, m) at 1 Hz: an optional header line `t,x,y`, '#' comment lines
/// and blank lines are skipped; t must start anywhere and advance by step_s (+-1e-6 s) per row;
/// every value finite and |value| <= 1e7. Velocities are central differences. The UAV starts
/// 150 m south of the first sample heading +x. Errors name the line.
[[nodiscard]] CsvTrackResult ReadCsvTrack(const std::filesystem::path& path, double step_s = 1.0);

/// The same on a track's text already in memory; `name` becomes the scenario's name.
[[nodiscard]] CsvTrackResult ParseCsvTrack(const std::string& text, const std::string& name,
                                           double step_s = 1.0);

/// Scenario by name: straight1.3, straight4.0, straight11.0 (each 300 steps), cycloid,
/// arrowhead, zigzag, a held-out one (HeldoutScenarioNames), or csv:<path>. Unknown names and CSV
/// errors set `error`.
[[nodiscard]] CsvTrackResult MakeScenario(const std::string& name);

/// Observation noise and dropouts.
struct ObservationModel {
  double noise_variance_m2 = 5.0;    ///< Per axis (paper: 5 m^2).
  double dropout_probability = 0.0;  ///< Chance that a dropout burst starts at a step.
  int32_t dropout_burst_steps = 1;   ///< Length of each burst.
};

/// Noisy observations of a track; std::nullopt marks a dropout. Reproducible per seed
/// (std::mt19937_64). The first sample is never dropped, so every controller starts informed.
[[nodiscard]] std::vector<std::optional<Vec2>> Observe(const std::vector<TargetSample>& track,
                                                       const ObservationModel& model,
                                                       uint64_t seed);

/// The largest number of observations per decision step (`--obs-rate` up to 100 Hz at 1 s).
inline constexpr int32_t kMaxObservationsPerStep = 100;

/// One observation of a stream: its time, the fix (nullopt: a dropout), and where it falls.
struct ObservationSample {
  double t_s = 0.0;
  std::optional<Vec2> obs_m;
  size_t step = 0;        ///< Decision step k: t in [k * step_s, (k + 1) * step_s).
  bool decision = false;  ///< t == k * step_s: a decision instant.
};

/// The target's true position at any t_s inside the track: cubic Hermite interpolation of the
/// samples' positions and velocities (exact at the samples), held beyond the ends.
[[nodiscard]] Vec2 TargetPositionAt(const std::vector<TargetSample>& track, double t_s,
                                    double step_s);

/// `per_step` (1..kMaxObservationsPerStep) observations per decision step, at
/// t = k * step_s + j * step_s / per_step, each with its own noise draw; dropout bursts start
/// only at decision instants and last whole steps. With per_step == 1 the stream is Observe's,
/// draw for draw.
[[nodiscard]] std::vector<ObservationSample> ObserveStream(const std::vector<TargetSample>& track,
                                                           const ObservationModel& model,
                                                           uint64_t seed, int32_t per_step,
                                                           double step_s);

}  // namespace mdptrack::sim
