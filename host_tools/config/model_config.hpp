#pragma once
/// JSON model configs -> model::ModelParams.
///
/// A top-level config names an airframe, a sensor and a grid (each a path relative to the
/// config file's folder, or an inline object) plus the MDP settings:
///
///   { "airframe": "airframes/table1_uav.json",
///     "sensor":   "sensors/table1_camera.json",
///     "grid":     "grids/table1_grid.json",
///     "mdp": { "step_s": 1.0, "heading_count": 64, "action_count": 5, "discount": 0.95,
///              "heading_keep_p": 0.8, "distance_epsilon_m": 1e-4,
///              "target_speeds_m_s": [0, 1, 2, ...] } }
///
/// airframe: "speed_m_s" (UAV airspeed u) and exactly one of "min_turn_radius_m" (R) or
///           "max_bank_deg" (phi, 0 < phi < 90; R = u^2 / (g tan phi), g = 9.80665 m/s^2).
/// sensor:   "c_max_m" (C_max), or all of "fov_deg" (alpha_f, 0 < alpha_f < 180),
///           "resolution_px" (P), "target_size_m" (t_act), "min_target_px" (t_pix), giving
///           eq. (7): C_max = P / (2 tan(alpha_f / 2)) * t_act / t_pix. Optional
///           "obs_sigma_m": the sensor's position noise, 1 sigma per axis, in [0.1, 100] m
///           (absent: unknown, the estimator learns it from its default prior). Not part of
///           the model (nor of its hash): it configures the Tracker's estimator.
/// grid:     "cell_m" (g_w = g_h) and "extent_m" (square) or "extent_x_m" + "extent_y_m".
///           Vertex count per axis n = 2 * floor(extent / (2 * cell)) + 1: the largest odd
///           count whose span (n - 1) * cell fits in the extent, centred on the target
///           (700 m / 12 m -> 59 vertices spanning 696 m).
/// mdp:      "step_s" (Delta_T), "heading_count" (m, integer), "action_count" (odd integer),
///           "discount" (gamma in [0, 1)), "heading_keep_p" (p in [0, 1]; Table I: 0.8),
///           "distance_epsilon_m" (eq. 1 footnote, default 1e-4 if omitted),
///           "target_speeds_m_s" (ascending, >= 0).
/// Every object may carry "name" and "description" strings; any other key is an error.
///
/// Rounding: lengths are rounded to the nearest mm (epsilon to the nearest um), speeds to
/// the nearest mm/s, the step to the nearest ms, discount and p to the nearest ppm. The
/// solver uses the rounded integers, and the model hash is over them.
/// Checks: missing fields, wrong types, out-of-range values and turn rates the airframe
/// cannot fly (max action turn (A-1)/2 * 2*pi/m above theta_max = u*Delta_T/R by more than
/// 2 %) are errors naming the file and field; model::Validate() runs last.

#include <filesystem>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "mdptrack/estimate/estimate_types.hpp"
#include "mdptrack/model/model_params.hpp"

namespace mdptrack::config {

/// What a sensor config says about its noise.
struct SensorNoise {
  int32_t obs_sigma_mm = 0;  ///< "obs_sigma_m" rounded to mm; 0 = not given (unknown).
};

/// A whole config: the model and the sensor's noise.
struct ModelConfig {
  model::ModelParams params{};
  SensorNoise sensor_noise{};
};

/// Loads a top-level config file with its sensor noise (LoadModelConfig's checks).
[[nodiscard]] std::optional<ModelConfig> LoadConfig(const std::filesystem::path& path,
                                                    std::string* error);
/// The same from a parsed document (ParseModelConfig's arguments).
[[nodiscard]] std::optional<ModelConfig> ParseConfig(const nlohmann::json& config,
                                                     const std::filesystem::path& base_dir,
                                                     const std::string& origin, std::string* error);

/// A stated sensor sigma becomes the estimator's obs_sigma_mm with ObsNoiseMode::kStated;
/// without one the estimator config is left as it is (the learned default).
void ApplySensorNoise(const SensorNoise& noise, estimate::EstimatorConfig* config);

/// Standard gravity used for R = u^2 / (g tan phi), m/s^2.
inline constexpr double kGravity_m_s2 = 9.80665;

/// Loads a top-level config file. nullopt and a one-line *error on failure (error may be
/// null).
[[nodiscard]] std::optional<model::ModelParams> LoadModelConfig(const std::filesystem::path& path,
                                                                std::string* error);

/// Same from an already parsed document; relative sub-config paths resolve against
/// base_dir. `origin` names the document in error messages.
[[nodiscard]] std::optional<model::ModelParams> ParseModelConfig(
    const nlohmann::json& config, const std::filesystem::path& base_dir, const std::string& origin,
    std::string* error);

/// Human-readable text of a model::ModelStatus.
[[nodiscard]] const char* ModelStatusText(model::ModelStatus status);

}  // namespace mdptrack::config
