// Model configs (host_tools/config): the committed Table I config equals Table1Params(),
// derived quantities (bank angle -> R, camera -> C_max), rounding, and clear errors.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

#include <nlohmann/json.hpp>

#include "config/default_paths.hpp"
#include "config/model_config.hpp"
#include "mdptrack/model/model_params.hpp"

#include <CppUTest/TestHarness.h>

using mdptrack::config::LoadModelConfig;
using mdptrack::config::ParseModelConfig;
using mdptrack::model::ModelParams;
using nlohmann::json;

namespace {

json Table1Inline() {
  return json::parse(R"({
    "airframe": {"speed_m_s": 12.0, "min_turn_radius_m": 60.0},
    "sensor": {"c_max_m": 300.0},
    "grid": {"extent_m": 700.0, "cell_m": 12.0},
    "mdp": {"step_s": 1.0, "heading_count": 64, "action_count": 5, "discount": 0.95,
            "heading_keep_p": 0.8, "distance_epsilon_m": 0.0001,
            "target_speeds_m_s": [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12]}})");
}

// Parses `config` and expects failure with an error containing every needle.
void ExpectError(const json& config, std::initializer_list<const char*> needles) {
  std::string error;
  CHECK_FALSE(ParseModelConfig(config, ".", "test.json", &error).has_value());
  for (const char* needle : needles) {
    CHECK_TRUE_TEXT(error.find(needle) != std::string::npos, error.c_str());
  }
}

bool SameParams(const ModelParams& a, const ModelParams& b) {
  return mdptrack::model::ModelHash(a) == mdptrack::model::ModelHash(b) &&
         a.uav_speed_mm_s == b.uav_speed_mm_s && a.min_turn_radius_mm == b.min_turn_radius_mm &&
         a.grid_vertices_x == b.grid_vertices_x && a.c_max_mm == b.c_max_mm;
}

}  // namespace

TEST_GROUP(Config){};

TEST(Config, CommittedConfigsAreTheirParams) {
  std::string error;
  const auto p = LoadModelConfig(mdptrack::config::Table1ConfigPath(), &error);
  CHECK_TRUE_TEXT(p.has_value(), error.c_str());
  CHECK(SameParams(mdptrack::model::Table1Params(), *p));
  // The default config is the default set's model (every field, by the hash).
  const auto d = LoadModelConfig(mdptrack::config::DefaultConfigPath(), &error);
  CHECK_TRUE_TEXT(d.has_value(), error.c_str());
  CHECK(SameParams(mdptrack::model::TableWindParams(), *d));
  // The 6 m grid config gives the bench grid: 117 x 117 vertices.
  json fine = Table1Inline();
  fine["grid"] = "grids/fine_6m_grid.json";
  const auto q =
      ParseModelConfig(fine, mdptrack::config::SourceDir() / "tables" / "configs", "fine", &error);
  CHECK_TRUE_TEXT(q.has_value(), error.c_str());
  LONGS_EQUAL(117, q->grid_vertices_x);
  LONGS_EQUAL(117, q->grid_vertices_y);
  LONGS_EQUAL(6000, q->cell_mm);
}

TEST(Config, DerivedTurnRadiusAndSensorRange) {
  // R = u^2 / (g tan phi): 12 m/s at 13.77 deg -> 144 / (9.80665 * tan(13.77 deg)).
  json c = Table1Inline();
  c["airframe"] = json{{"speed_m_s", 12.0}, {"max_bank_deg", 13.77}};
  std::string error;
  const auto p = ParseModelConfig(c, ".", "t", &error);
  CHECK_TRUE_TEXT(p.has_value(), error.c_str());
  const double r_m = 144.0 / (9.80665 * std::tan(13.77 * std::numbers::pi / 180.0));
  LONGS_EQUAL(std::lround(r_m * 1000.0), p->min_turn_radius_mm);  // Rounded to the mm.
  CHECK(std::abs(p->min_turn_radius_mm - 60000) < 200);           // ~60 m.

  // Eq. (7): C_max = P / (2 tan(alpha/2)) * t_act / t_pix: 1920 px, 60 deg, 4 m target,
  // 44.34 px minimum -> 1920 / (2 tan 30 deg) * 4 / 44.34 = 150.0 m.
  c = Table1Inline();
  c["sensor"] = json{
      {"fov_deg", 60.0}, {"resolution_px", 1920}, {"target_size_m", 4.0}, {"min_target_px", 44.34}};
  const auto q = ParseModelConfig(c, ".", "t", &error);
  CHECK_TRUE_TEXT(q.has_value(), error.c_str());
  const double c_max_m = 1920.0 / (2.0 * std::tan(std::numbers::pi / 6.0)) * 4.0 / 44.34;
  LONGS_EQUAL(std::lround(c_max_m * 1000.0), q->c_max_mm);

  // Grid rounding: extent 700 m / 12 m -> 59 vertices (696 m); 720 m -> exactly 61.
  c = Table1Inline();
  c["grid"] = json{{"extent_x_m", 720.0}, {"extent_y_m", 300.0}, {"cell_m", 12.0}};
  const auto g = ParseModelConfig(c, ".", "t", &error);
  CHECK_TRUE_TEXT(g.has_value(), error.c_str());
  LONGS_EQUAL(61, g->grid_vertices_x);
  LONGS_EQUAL(25, g->grid_vertices_y);
  // Omitted epsilon defaults to 1e-4 m.
  c = Table1Inline();
  c["mdp"].erase("distance_epsilon_m");
  const auto e = ParseModelConfig(c, ".", "t", &error);
  CHECK(e.has_value());
  LONGS_EQUAL(100, e->distance_epsilon_um);
}

TEST(Config, MissingFieldsWrongTypesAndRanges) {
  json c = Table1Inline();
  c["airframe"].erase("speed_m_s");
  ExpectError(c, {"missing", "speed_m_s"});

  c = Table1Inline();
  c.erase("mdp");
  ExpectError(c, {"missing", "mdp"});

  c = Table1Inline();
  c["mdp"]["heading_count"] = "64";
  ExpectError(c, {"heading_count", "integer"});

  c = Table1Inline();
  c["mdp"]["heading_count"] = 64.5;
  ExpectError(c, {"heading_count", "integer"});

  c = Table1Inline();
  c["mdp"]["discount"] = true;
  ExpectError(c, {"discount", "number"});

  c = Table1Inline();
  c["mdp"]["discount"] = 1.0;
  ExpectError(c, {"discount", "outside"});

  c = Table1Inline();
  c["mdp"]["heading_keep_p"] = -0.1;
  ExpectError(c, {"heading_keep_p", "outside"});

  c = Table1Inline();
  c["mdp"]["heading_count"] = 62;
  ExpectError(c, {"heading_count", "multiple of 4"});

  c = Table1Inline();
  c["mdp"]["action_count"] = 4;
  ExpectError(c, {"action_count", "odd"});

  c = Table1Inline();
  c["mdp"]["target_speeds_m_s"] = json::array({0, 2, 1});
  ExpectError(c, {"target_speeds_m_s[2]", "ascending"});

  c = Table1Inline();
  c["mdp"]["target_speeds_m_s"] = json::array();
  ExpectError(c, {"target_speeds_m_s"});

  c = Table1Inline();
  c["mdp"]["target_speeds_m_s"] = json::array({0, "fast"});
  ExpectError(c, {"target_speeds_m_s[1]", "number"});

  c = Table1Inline();
  c["airframe"]["speed_m_s"] = 1e300;
  ExpectError(c, {"speed_m_s", "outside"});

  c = Table1Inline();
  c["grid"]["cell_m"] = 0.0;
  ExpectError(c, {"cell_m", "outside"});

  c = Table1Inline();
  c["grid"]["extent_m"] = 20.0;
  ExpectError(c, {"extent", "less than 2 cells"});

  c = Table1Inline();
  c["airframe"]["max_bank_deg"] = 30.0;  // Both radius and bank angle.
  ExpectError(c, {"exactly one"});

  c = Table1Inline();
  c["airframe"] = json{{"speed_m_s", 12.0}, {"max_bank_deg", 90.0}};
  ExpectError(c, {"max_bank_deg", "outside"});

  c = Table1Inline();
  c["sensor"] = json{{"fov_deg", 60.0}, {"resolution_px", 1920}};
  ExpectError(c, {"missing", "target_size_m"});

  c = Table1Inline();
  c["sensor"]["fov_deg"] = 60.0;  // Both C_max and camera fields.
  ExpectError(c, {"either"});

  c = Table1Inline();
  c["mdp"]["step_s"] = 0.0;
  ExpectError(c, {"step_s", "outside"});

  c = Table1Inline();
  c["grid"]["colour"] = "red";
  ExpectError(c, {"unknown field", "colour"});

  c = Table1Inline();
  c["airframe"] = 12;
  ExpectError(c, {"airframe", "path or an object"});

  c = json::array();
  ExpectError(c, {"object"});
}

TEST(Config, InfeasibleTurnRateIsRefused) {
  // 7 actions on 64 headings turn 3 * 2 pi / 64 = 0.29 rad per step; the Table I airframe
  // manages theta_max = 12 * 1 / 60 = 0.2 rad.
  json c = Table1Inline();
  c["mdp"]["action_count"] = 7;
  ExpectError(c, {"theta_max"});
  // A tighter airframe (R = 40 m, theta_max = 0.3 rad) can fly them.
  c["airframe"]["min_turn_radius_m"] = 40.0;
  std::string error;
  CHECK_TRUE_TEXT(ParseModelConfig(c, ".", "t", &error).has_value(), error.c_str());
}

TEST(Config, FileErrorsNameTheFile) {
  std::string error;
  CHECK_FALSE(LoadModelConfig("/nonexistent/config.json", &error).has_value());
  CHECK(error.find("/nonexistent/config.json") != std::string::npos);

  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "mdptrack_config_test";
  std::filesystem::create_directories(dir);
  { std::ofstream(dir / "broken.json") << "{ \"airframe\": "; }
  CHECK_FALSE(LoadModelConfig(dir / "broken.json", &error).has_value());
  CHECK_TRUE_TEXT(error.find("syntax") != std::string::npos, error.c_str());

  json c = Table1Inline();
  c["sensor"] = "sensors/missing.json";
  { std::ofstream(dir / "top.json") << c.dump(); }
  CHECK_FALSE(LoadModelConfig(dir / "top.json", &error).has_value());
  CHECK_TRUE_TEXT(error.find("missing.json") != std::string::npos, error.c_str());
  std::filesystem::remove_all(dir);
}

// The sensor's optional obs_sigma_m: absent = unknown (0, the estimator config untouched),
// given = rounded to the mm and stated to the estimator; outside [0.1, 100] m or not a number
// is an error naming the field. It is not part of the model: the hash does not change.
TEST(Config, SensorObservationSigma) {
  std::string error;
  const auto plain = mdptrack::config::ParseConfig(Table1Inline(), ".", "t", &error);
  CHECK_TRUE_TEXT(plain.has_value(), error.c_str());
  LONGS_EQUAL(0, plain->sensor_noise.obs_sigma_mm);
  mdptrack::estimate::EstimatorConfig e = mdptrack::estimate::DefaultConfig();
  mdptrack::config::ApplySensorNoise(plain->sensor_noise, &e);
  CHECK(e.obs_noise_mode == mdptrack::estimate::ObsNoiseMode::kLearned);
  LONGS_EQUAL(mdptrack::estimate::DefaultConfig().obs_sigma_mm, e.obs_sigma_mm);

  json c = Table1Inline();
  c["sensor"]["obs_sigma_m"] = 7.5004;
  const auto stated = mdptrack::config::ParseConfig(c, ".", "t", &error);
  CHECK_TRUE_TEXT(stated.has_value(), error.c_str());
  LONGS_EQUAL(7500, stated->sensor_noise.obs_sigma_mm);
  CHECK(SameParams(plain->params, stated->params));
  mdptrack::config::ApplySensorNoise(stated->sensor_noise, &e);
  CHECK(e.obs_noise_mode == mdptrack::estimate::ObsNoiseMode::kStated);
  LONGS_EQUAL(7500, e.obs_sigma_mm);
  CHECK(mdptrack::estimate::Validate(e) == mdptrack::estimate::ConfigStatus::kOk);

  for (const double bad : {0.0, 0.09, 100.5, -1.0}) {
    c["sensor"]["obs_sigma_m"] = bad;
    ExpectError(c, {"test.json", "obs_sigma_m", "outside"});
  }
  c["sensor"]["obs_sigma_m"] = "ten";
  ExpectError(c, {"obs_sigma_m", "expected a number"});
}
