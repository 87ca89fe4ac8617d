#include "config/model_config.hpp"

#include <cmath>
#include <initializer_list>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "io/input_file.hpp"

namespace mdptrack::config {
namespace {

using nlohmann::json;

struct ConfigError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// One JSON object being read, with its origin for messages.
class JsonSection {
 public:
  JsonSection(const json& object, std::string origin)
      : object_(object), origin_(std::move(origin)) {
    if (!object_.is_object()) throw ConfigError(origin_ + ": expected a JSON object");
  }

  void AllowOnly(std::initializer_list<const char*> keys) const {
    for (auto it = object_.begin(); it != object_.end(); ++it) {
      bool known = it.key() == "name" || it.key() == "description";
      for (const char* k : keys) known = known || it.key() == k;
      if (!known) throw ConfigError(origin_ + ": unknown field \"" + it.key() + "\"");
    }
  }

  bool Has(const char* key) const { return object_.contains(key); }

  double Number(const char* key, double lo, double hi, bool lo_open, bool hi_open) const {
    const json& v = Get(key);
    if (!v.is_number()) throw ConfigError(Where(key) + ": expected a number, got " + v.dump());
    return CheckRange(key, v.get<double>(), lo, hi, lo_open, hi_open);
  }

  int32_t Integer(const char* key, int32_t lo, int32_t hi) const {
    const json& v = Get(key);
    if (!v.is_number_integer()) {
      throw ConfigError(Where(key) + ": expected an integer, got " + v.dump());
    }
    const auto i = v.get<int64_t>();
    if (i < lo || i > hi) {
      throw ConfigError(Where(key) + ": " + std::to_string(i) + " outside [" + std::to_string(lo) +
                        ", " + std::to_string(hi) + "]");
    }
    return static_cast<int32_t>(i);
  }

  const json& Get(const char* key) const {
    if (!object_.contains(key)) throw ConfigError(origin_ + ": missing field \"" + key + "\"");
    return object_.at(key);
  }

  std::string Where(const char* key) const { return origin_ + ": field \"" + key + "\""; }

  double CheckRange(const char* key, double x, double lo, double hi, bool lo_open,
                    bool hi_open) const {
    const bool below = lo_open ? !(x > lo) : !(x >= lo);
    const bool above = hi_open ? !(x < hi) : !(x <= hi);
    if (below || above) {
      throw ConfigError(Where(key) + ": " + json(x).dump() + " outside " + (lo_open ? "(" : "[") +
                        json(lo).dump() + ", " + json(hi).dump() + (hi_open ? ")" : "]"));
    }
    return x;
  }

  const std::string& origin() const { return origin_; }

 private:
  const json& object_;
  std::string origin_;
};

json ReadJsonFile(const std::filesystem::path& path) {
  std::string why;
  const std::optional<std::string> text =
      io::ReadTextFileBounded(path, io::kMaxConfigFileBytes, "config", &why);
  if (!text) throw ConfigError(why);
  try {
    return json::parse(*text);
  } catch (const json::parse_error& e) {
    throw ConfigError(path.string() + ": JSON syntax error: " + e.what());
  }
}

// A sub-config given by relative path (resolved against base_dir) or inline.
struct SubConfig {
  json document;
  std::string origin;
};

SubConfig LoadSub(const JsonSection& top, const char* key, const std::filesystem::path& base_dir) {
  const json& v = top.Get(key);
  if (v.is_string()) {
    const std::filesystem::path path = base_dir / v.get<std::string>();
    return {ReadJsonFile(path), path.string()};
  }
  if (v.is_object()) return {v, top.origin() + ": " + key};
  throw ConfigError(top.Where(key) + ": expected a relative file path or an object");
}

int32_t RoundScaled(const JsonSection& s, const char* key, double x, double scale) {
  const double scaled = std::round(x * scale);
  if (!(scaled >= -2147483648.0 && scaled <= 2147483647.0)) {
    throw ConfigError(s.Where(key) + ": " + json(x).dump() + " too large");
  }
  return static_cast<int32_t>(scaled);
}

int32_t VertexCount(const JsonSection& s, const char* key, double extent_m, double cell_m) {
  // Tolerance so that an extent meant as an exact multiple is not lost to rounding.
  const double half_cells = std::floor(extent_m / (2.0 * cell_m) + 1e-9);
  const double n = 2.0 * half_cells + 1.0;
  if (n < 3.0) {
    throw ConfigError(s.Where(key) + ": extent " + json(extent_m).dump() +
                      " m is less than 2 cells of " + json(cell_m).dump() + " m");
  }
  if (n > model::kMaxGridVertices) {
    throw ConfigError(s.Where(key) + ": " + json(n).dump() + " vertices, more than " +
                      std::to_string(model::kMaxGridVertices));
  }
  return static_cast<int32_t>(n);
}

model::ModelParams Parse(const json& config, const std::filesystem::path& base_dir,
                         const std::string& origin, SensorNoise* noise = nullptr) {
  const JsonSection top(config, origin);
  top.AllowOnly({"airframe", "sensor", "grid", "mdp"});
  model::ModelParams p{};

  const SubConfig airframe_doc = LoadSub(top, "airframe", base_dir);
  const JsonSection airframe(airframe_doc.document, airframe_doc.origin);
  airframe.AllowOnly({"speed_m_s", "min_turn_radius_m", "max_bank_deg"});
  const double u_m_s = airframe.Number("speed_m_s", 1.0, 100.0, false, false);
  double radius_m = 0.0;
  if (airframe.Has("min_turn_radius_m") == airframe.Has("max_bank_deg")) {
    throw ConfigError(airframe.origin() +
                      ": give exactly one of \"min_turn_radius_m\" and \"max_bank_deg\"");
  }
  if (airframe.Has("min_turn_radius_m")) {
    radius_m = airframe.Number("min_turn_radius_m", 1.0, 2000.0, false, false);
  } else {
    const double bank_deg = airframe.Number("max_bank_deg", 0.0, 90.0, true, true);
    radius_m = u_m_s * u_m_s / (kGravity_m_s2 * std::tan(bank_deg * std::numbers::pi / 180.0));
    airframe.CheckRange("max_bank_deg (turn radius R)", radius_m, 1.0, 2000.0, false, false);
  }
  p.uav_speed_mm_s = RoundScaled(airframe, "speed_m_s", u_m_s, 1e3);
  p.min_turn_radius_mm = RoundScaled(airframe, "min_turn_radius_m", radius_m, 1e3);

  const SubConfig sensor_doc = LoadSub(top, "sensor", base_dir);
  const JsonSection sensor(sensor_doc.document, sensor_doc.origin);
  sensor.AllowOnly(
      {"c_max_m", "fov_deg", "resolution_px", "target_size_m", "min_target_px", "obs_sigma_m"});
  if (sensor.Has("obs_sigma_m")) {
    // The estimator's range of a stated sigma (estimate::ObservationNoise bounds).
    const double sigma_m = sensor.Number("obs_sigma_m", 0.1, 100.0, false, false);
    if (noise != nullptr) noise->obs_sigma_mm = RoundScaled(sensor, "obs_sigma_m", sigma_m, 1e3);
  }
  double c_max_m = 0.0;
  if (sensor.Has("c_max_m")) {
    for (const char* k : {"fov_deg", "resolution_px", "target_size_m", "min_target_px"}) {
      if (sensor.Has(k)) {
        throw ConfigError(sensor.origin() + ": give either \"c_max_m\" or the camera fields, " +
                          "not both (found \"" + k + "\")");
      }
    }
    c_max_m = sensor.Number("c_max_m", 0.0, 100000.0, true, false);
  } else {
    const double fov_deg = sensor.Number("fov_deg", 0.0, 180.0, true, true);
    const double resolution_px = sensor.Number("resolution_px", 0.0, 1e6, true, false);
    const double target_size_m = sensor.Number("target_size_m", 0.0, 1e3, true, false);
    const double min_target_px = sensor.Number("min_target_px", 0.0, 1e6, true, false);
    c_max_m = resolution_px / (2.0 * std::tan(fov_deg * std::numbers::pi / 360.0)) * target_size_m /
              min_target_px;
    sensor.CheckRange("fov_deg (C_max, eq. 7)", c_max_m, 0.001, 100000.0, false, false);
  }
  p.c_max_mm = RoundScaled(sensor, "c_max_m", c_max_m, 1e3);

  const SubConfig grid_doc = LoadSub(top, "grid", base_dir);
  const JsonSection grid(grid_doc.document, grid_doc.origin);
  grid.AllowOnly({"cell_m", "extent_m", "extent_x_m", "extent_y_m"});
  const double cell_m = grid.Number("cell_m", 0.1, 1000.0, false, false);
  p.cell_mm = RoundScaled(grid, "cell_m", cell_m, 1e3);
  const double cell_rounded_m = static_cast<double>(p.cell_mm) * 1e-3;
  if (grid.Has("extent_m")) {
    if (grid.Has("extent_x_m") || grid.Has("extent_y_m")) {
      throw ConfigError(grid.origin() + ": give \"extent_m\" or \"extent_x_m\"/\"extent_y_m\"");
    }
    const double extent_m = grid.Number("extent_m", 0.0, 1e6, true, false);
    p.grid_vertices_x = VertexCount(grid, "extent_m", extent_m, cell_rounded_m);
    p.grid_vertices_y = p.grid_vertices_x;
  } else {
    p.grid_vertices_x = VertexCount(
        grid, "extent_x_m", grid.Number("extent_x_m", 0.0, 1e6, true, false), cell_rounded_m);
    p.grid_vertices_y = VertexCount(
        grid, "extent_y_m", grid.Number("extent_y_m", 0.0, 1e6, true, false), cell_rounded_m);
  }

  const JsonSection mdp(top.Get("mdp"), origin + ": mdp");
  mdp.AllowOnly({"step_s", "heading_count", "action_count", "discount", "heading_keep_p",
                 "distance_epsilon_m", "target_speeds_m_s"});
  p.step_ms = RoundScaled(mdp, "step_s", mdp.Number("step_s", 0.01, 10.0, false, false), 1e3);
  p.heading_count = mdp.Integer("heading_count", 4, model::kMaxHeadings);
  if (p.heading_count % 4 != 0) {
    throw ConfigError(mdp.Where("heading_count") + ": must be a multiple of 4");
  }
  p.action_count = mdp.Integer("action_count", 1, model::kMaxActions);
  if (p.action_count % 2 != 1) throw ConfigError(mdp.Where("action_count") + ": must be odd");
  p.discount_ppm = RoundScaled(mdp, "discount", mdp.Number("discount", 0.0, 1.0, false, true), 1e6);
  if (p.discount_ppm > 999999) {
    throw ConfigError(mdp.Where("discount") + ": rounds to 1.0 at ppm resolution");
  }
  p.heading_keep_ppm =
      RoundScaled(mdp, "heading_keep_p", mdp.Number("heading_keep_p", 0.0, 1.0, false, false), 1e6);
  const double epsilon_m = mdp.Has("distance_epsilon_m")
                               ? mdp.Number("distance_epsilon_m", 1e-6, 1.0, false, false)
                               : 1e-4;
  p.distance_epsilon_um = RoundScaled(mdp, "distance_epsilon_m", epsilon_m, 1e6);

  const json& speeds = mdp.Get("target_speeds_m_s");
  if (!speeds.is_array() || speeds.empty() ||
      speeds.size() > static_cast<size_t>(model::kMaxTargetSpeeds)) {
    throw ConfigError(mdp.Where("target_speeds_m_s") + ": expected an array of 1 to " +
                      std::to_string(model::kMaxTargetSpeeds) + " numbers");
  }
  p.target_speed_count = static_cast<int32_t>(speeds.size());
  for (size_t i = 0; i < speeds.size(); ++i) {
    const std::string where =
        mdp.origin() + ": field \"target_speeds_m_s[" + std::to_string(i) + "]\"";
    if (!speeds[i].is_number()) {
      throw ConfigError(where + ": expected a number, got " + speeds[i].dump());
    }
    const double v = speeds[i].get<double>();
    if (!(v >= 0.0 && v <= 100.0)) {
      throw ConfigError(where + ": " + speeds[i].dump() + " outside [0, 100] m/s");
    }
    p.target_speed_mm_s[i] = static_cast<int32_t>(std::round(v * 1e3));
    if (i > 0 && p.target_speed_mm_s[i] <= p.target_speed_mm_s[i - 1]) {
      throw ConfigError(where + ": speeds must be strictly ascending (at mm/s resolution)");
    }
  }

  // The action set must be flyable: largest turn per step vs theta_max = u T / R.
  const double theta_max_rad = static_cast<double>(p.uav_speed_mm_s) *
                               static_cast<double>(p.step_ms) * 1e-3 /
                               static_cast<double>(p.min_turn_radius_mm);
  const double max_turn_rad = static_cast<double>(model::MaxActionSteps(p)) * 2.0 *
                              std::numbers::pi / static_cast<double>(p.heading_count);
  if (max_turn_rad > theta_max_rad * 1.02) {
    throw ConfigError(origin + ": the largest action turns " + json(max_turn_rad).dump() +
                      " rad per step but the airframe can turn at most theta_max = u*T/R = " +
                      json(theta_max_rad).dump() + " rad (reduce action_count or raise " +
                      "heading_count)");
  }

  const model::ModelStatus status = model::Validate(p);
  if (status != model::ModelStatus::kOk) {
    throw ConfigError(origin + ": model rejected: " + ModelStatusText(status));
  }
  return p;
}

}  // namespace

const char* ModelStatusText(model::ModelStatus status) {
  switch (status) {
    case model::ModelStatus::kOk:
      return "ok";
    case model::ModelStatus::kBadUavSpeed:
      return "UAV speed outside [1, 100] m/s";
    case model::ModelStatus::kBadTurnRadius:
      return "turn radius outside [1, 2000] m";
    case model::ModelStatus::kBadStep:
      return "step outside [0.01, 10] s";
    case model::ModelStatus::kBadHeadingCount:
      return "heading count not a multiple of 4 in [4, 256]";
    case model::ModelStatus::kBadActionCount:
      return "action count not odd, or above 9 or m/2";
    case model::ModelStatus::kBadGrid:
      return "grid vertex counts not odd in [3, 1023]";
    case model::ModelStatus::kBadCell:
      return "cell size outside [0.1, 1000] m or grid too large";
    case model::ModelStatus::kBadRange:
      return "C_max outside (0, 100000] m";
    case model::ModelStatus::kBadDiscount:
      return "discount outside [0, 1)";
    case model::ModelStatus::kBadHeadingKeep:
      return "heading keep p outside [0, 1]";
    case model::ModelStatus::kBadEpsilon:
      return "distance epsilon outside [1e-6, 1] m";
    case model::ModelStatus::kBadTargetSpeeds:
      return "target speeds not ascending in [0, 100] m/s";
  }
  return "unknown model status";
}

std::optional<model::ModelParams> ParseModelConfig(const nlohmann::json& config,
                                                   const std::filesystem::path& base_dir,
                                                   const std::string& origin, std::string* error) {
  try {
    return Parse(config, base_dir, origin);
  } catch (const std::exception& e) {
    if (error != nullptr) *error = e.what();
    return std::nullopt;
  }
}

std::optional<ModelConfig> LoadConfig(const std::filesystem::path& path, std::string* error) {
  try {
    const json config = ReadJsonFile(path);
    ModelConfig out;
    out.params = Parse(config, path.parent_path(), path.string(), &out.sensor_noise);
    return out;
  } catch (const std::exception& e) {
    if (error != nullptr) *error = e.what();
    return std::nullopt;
  }
}

std::optional<ModelConfig> ParseConfig(const nlohmann::json& config,
                                       const std::filesystem::path& base_dir,
                                       const std::string& origin, std::string* error) {
  try {
    ModelConfig out;
    out.params = Parse(config, base_dir, origin, &out.sensor_noise);
    return out;
  } catch (const std::exception& e) {
    if (error != nullptr) *error = e.what();
    return std::nullopt;
  }
}

void ApplySensorNoise(const SensorNoise& noise, estimate::EstimatorConfig* config) {
  if (noise.obs_sigma_mm <= 0) return;
  config->obs_sigma_mm = noise.obs_sigma_mm;
  config->obs_noise_mode = estimate::ObsNoiseMode::kStated;
}

std::optional<model::ModelParams> LoadModelConfig(const std::filesystem::path& path,
                                                  std::string* error) {
  try {
    const json config = ReadJsonFile(path);
    return Parse(config, path.parent_path(), path.string());
  } catch (const std::exception& e) {
    if (error != nullptr) *error = e.what();
    return std::nullopt;
  }
}

}  // namespace mdptrack::config
