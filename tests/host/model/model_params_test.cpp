// lib/model: Validate() boundaries for every field, ModelHash() against an independent
// FNV-1a, Table1Params() against the paper's Table I, and the state-index convention.
#include <cstdint>
#include <functional>
#include <set>
#include <vector>

#include "mdptrack/model/model_params.hpp"

#include <CppUTest/TestHarness.h>

using mdptrack::model::ModelParams;
using mdptrack::model::ModelStatus;
using mdptrack::model::Table1Params;
using mdptrack::model::Validate;

namespace {

// Independent FNV-1a 64 over the documented byte stream (45 int32 fields, little-endian).
uint64_t ReferenceHash(const ModelParams& p) {
  std::vector<int32_t> fields = {
      p.uav_speed_mm_s,    p.min_turn_radius_mm, p.step_ms,          p.heading_count,
      p.action_count,      p.grid_vertices_x,    p.grid_vertices_y,  p.cell_mm,
      p.c_max_mm,          p.discount_ppm,       p.heading_keep_ppm, p.distance_epsilon_um,
      p.target_speed_count};
  for (const int32_t v : p.target_speed_mm_s) fields.push_back(v);
  uint64_t h = 14695981039346656037ULL;
  for (const int32_t f : fields) {
    const auto u = static_cast<uint32_t>(f);
    for (int b = 0; b < 4; ++b) {
      h ^= static_cast<uint8_t>(u >> (8 * b));
      h *= 1099511628211ULL;
    }
  }
  return h;
}

struct FieldCase {
  std::function<void(ModelParams&)> change;
  ModelStatus expected;
};

}  // namespace

TEST_GROUP(ModelParams){};

TEST(ModelParams, Table1MatchesThePaper) {
  const ModelParams p = Table1Params();
  CHECK(Validate(p) == ModelStatus::kOk);
  LONGS_EQUAL(12000, p.uav_speed_mm_s);
  LONGS_EQUAL(60000, p.min_turn_radius_mm);
  LONGS_EQUAL(1000, p.step_ms);
  LONGS_EQUAL(64, p.heading_count);
  LONGS_EQUAL(5, p.action_count);
  LONGS_EQUAL(59, p.grid_vertices_x);  // 700 m / 12 m -> 59 vertices spanning 696 m.
  LONGS_EQUAL(59, p.grid_vertices_y);
  LONGS_EQUAL(12000, p.cell_mm);
  LONGS_EQUAL(300000, p.c_max_mm);
  LONGS_EQUAL(950000, p.discount_ppm);
  LONGS_EQUAL(800000, p.heading_keep_ppm);  // Our documented default p = 0.8.
  LONGS_EQUAL(100, p.distance_epsilon_um);
  LONGS_EQUAL(13, p.target_speed_count);
  for (int32_t i = 0; i < mdptrack::model::kMaxTargetSpeeds; ++i) {
    LONGS_EQUAL(i < 13 ? 1000 * i : 0, p.target_speed_mm_s[i]);
  }
  LONGS_EQUAL(64 * 59 * 59, mdptrack::model::StatesPerSpeed(p));
  LONGS_EQUAL(2, mdptrack::model::MaxActionSteps(p));
}

TEST(ModelParams, ValidateRejectsEachFieldAtItsBoundary) {
  const std::vector<FieldCase> cases = {
      {[](ModelParams& p) { p.uav_speed_mm_s = 999; }, ModelStatus::kBadUavSpeed},
      {[](ModelParams& p) { p.uav_speed_mm_s = 100001; }, ModelStatus::kBadUavSpeed},
      {[](ModelParams& p) { p.min_turn_radius_mm = 999; }, ModelStatus::kBadTurnRadius},
      {[](ModelParams& p) { p.step_ms = 9; }, ModelStatus::kBadStep},
      {[](ModelParams& p) { p.step_ms = 10001; }, ModelStatus::kBadStep},
      {[](ModelParams& p) { p.heading_count = 62; }, ModelStatus::kBadHeadingCount},
      {[](ModelParams& p) { p.heading_count = 0; }, ModelStatus::kBadHeadingCount},
      {[](ModelParams& p) { p.heading_count = 260; }, ModelStatus::kBadHeadingCount},
      {[](ModelParams& p) { p.action_count = 4; }, ModelStatus::kBadActionCount},
      {[](ModelParams& p) { p.action_count = 11; }, ModelStatus::kBadActionCount},
      {[](ModelParams& p) {
         p.heading_count = 8;
         p.action_count = 5;
       },
       ModelStatus::kBadActionCount},
      {[](ModelParams& p) { p.grid_vertices_x = 58; }, ModelStatus::kBadGrid},
      {[](ModelParams& p) { p.grid_vertices_y = 1; }, ModelStatus::kBadGrid},
      {[](ModelParams& p) { p.grid_vertices_x = 1025; }, ModelStatus::kBadGrid},
      {[](ModelParams& p) { p.cell_mm = 99; }, ModelStatus::kBadCell},
      {[](ModelParams& p) {
         p.cell_mm = 1000000;
         p.grid_vertices_x = 2001;
       },
       ModelStatus::kBadGrid},
      {[](ModelParams& p) { p.cell_mm = 1000001; }, ModelStatus::kBadCell},
      {[](ModelParams& p) { p.c_max_mm = 0; }, ModelStatus::kBadRange},
      {[](ModelParams& p) { p.discount_ppm = 1000000; }, ModelStatus::kBadDiscount},
      {[](ModelParams& p) { p.discount_ppm = -1; }, ModelStatus::kBadDiscount},
      {[](ModelParams& p) { p.heading_keep_ppm = 1000001; }, ModelStatus::kBadHeadingKeep},
      {[](ModelParams& p) { p.distance_epsilon_um = 0; }, ModelStatus::kBadEpsilon},
      {[](ModelParams& p) { p.target_speed_count = 0; }, ModelStatus::kBadTargetSpeeds},
      {[](ModelParams& p) { p.target_speed_count = 33; }, ModelStatus::kBadTargetSpeeds},
      {[](ModelParams& p) { p.target_speed_mm_s[5] = p.target_speed_mm_s[4]; },
       ModelStatus::kBadTargetSpeeds},
      {[](ModelParams& p) { p.target_speed_mm_s[20] = 5; }, ModelStatus::kBadTargetSpeeds},
      {[](ModelParams& p) { p.target_speed_mm_s[0] = -1; }, ModelStatus::kBadTargetSpeeds},
  };
  for (const FieldCase& c : cases) {
    ModelParams p = Table1Params();
    c.change(p);
    LONGS_EQUAL(static_cast<int>(c.expected), static_cast<int>(Validate(p)));
  }
  // The accepted extremes.
  ModelParams p = Table1Params();
  p.heading_count = 4;
  p.action_count = 1;
  p.discount_ppm = 0;
  p.heading_keep_ppm = 1000000;
  CHECK(Validate(p) == ModelStatus::kOk);
}

TEST(ModelParams, HashIsFnv1aAndSeesEveryField) {
  const ModelParams base = Table1Params();
  CHECK(mdptrack::model::ModelHash(base) == ReferenceHash(base));
  std::set<uint64_t> seen = {mdptrack::model::ModelHash(base)};
  const std::vector<std::function<void(ModelParams&)>> changes = {
      [](ModelParams& p) { p.uav_speed_mm_s += 1; },
      [](ModelParams& p) { p.min_turn_radius_mm += 1; },
      [](ModelParams& p) { p.step_ms += 1; },
      [](ModelParams& p) { p.heading_count = 32; },
      [](ModelParams& p) { p.action_count = 3; },
      [](ModelParams& p) { p.grid_vertices_x = 57; },
      [](ModelParams& p) { p.grid_vertices_y = 57; },
      [](ModelParams& p) { p.cell_mm += 1; },
      [](ModelParams& p) { p.c_max_mm += 1; },
      [](ModelParams& p) { p.discount_ppm += 1; },
      [](ModelParams& p) { p.heading_keep_ppm += 1; },
      [](ModelParams& p) { p.distance_epsilon_um += 1; },
      [](ModelParams& p) {
        p.target_speed_count = 12;
        p.target_speed_mm_s[12] = 0;
      },
      [](ModelParams& p) { p.target_speed_mm_s[12] += 1; },
  };
  for (const auto& change : changes) {
    ModelParams p = base;
    change(p);
    const uint64_t h = mdptrack::model::ModelHash(p);
    CHECK(h == ReferenceHash(p));
    CHECK(seen.insert(h).second);  // Distinct from the base and every other change.
  }
}

TEST(ModelParams, StateIndexIsHeadingMajorRowMajor) {
  const ModelParams p = Table1Params();
  LONGS_EQUAL(0, mdptrack::model::StateIndex(p, 0, 0, 0));
  LONGS_EQUAL(1, mdptrack::model::StateIndex(p, 1, 0, 0));
  LONGS_EQUAL(59, mdptrack::model::StateIndex(p, 0, 1, 0));
  LONGS_EQUAL(59 * 59, mdptrack::model::StateIndex(p, 0, 0, 1));
  LONGS_EQUAL(mdptrack::model::StatesPerSpeed(p) - 1, mdptrack::model::StateIndex(p, 58, 58, 63));
}
