#include "mdptrack/model/model_params.hpp"

namespace mdptrack::model {
namespace {

constexpr uint64_t kFnvOffset = 0xcbf29ce484222325ULL;
constexpr uint64_t kFnvPrime = 0x100000001b3ULL;

constexpr uint64_t HashInt(uint64_t hash, int32_t value) {
  const auto bits = static_cast<uint32_t>(value);
  for (int byte = 0; byte < 4; ++byte) {
    hash ^= (bits >> (8 * byte)) & 0xffU;
    hash *= kFnvPrime;
  }
  return hash;
}

constexpr bool InRange(int32_t v, int32_t lo, int32_t hi) { return v >= lo && v <= hi; }

}  // namespace

ModelStatus Validate(const ModelParams& p) {
  if (!InRange(p.uav_speed_mm_s, 1000, 100000)) return ModelStatus::kBadUavSpeed;
  if (!InRange(p.min_turn_radius_mm, 1000, 2000000)) return ModelStatus::kBadTurnRadius;
  if (!InRange(p.step_ms, 10, 10000)) return ModelStatus::kBadStep;
  if (!InRange(p.heading_count, 4, kMaxHeadings) || p.heading_count % 4 != 0) {
    return ModelStatus::kBadHeadingCount;
  }
  if (!InRange(p.action_count, 1, kMaxActions) || p.action_count % 2 != 1 ||
      p.action_count > p.heading_count / 2) {
    return ModelStatus::kBadActionCount;
  }
  if (!InRange(p.grid_vertices_x, 3, kMaxGridVertices) || p.grid_vertices_x % 2 != 1 ||
      !InRange(p.grid_vertices_y, 3, kMaxGridVertices) || p.grid_vertices_y % 2 != 1) {
    return ModelStatus::kBadGrid;
  }
  // The grid extent stays below 2^31 mm by the two ranges alone: cell_mm * vertices fits
  // int32 for every valid grid.
  static_assert(int64_t{1000000} * kMaxGridVertices <= 2000000000LL);
  if (!InRange(p.cell_mm, 100, 1000000)) return ModelStatus::kBadCell;
  if (!InRange(p.c_max_mm, 1, 100000000)) return ModelStatus::kBadRange;
  if (!InRange(p.discount_ppm, 0, 999999)) return ModelStatus::kBadDiscount;
  if (!InRange(p.heading_keep_ppm, 0, 1000000)) return ModelStatus::kBadHeadingKeep;
  if (!InRange(p.distance_epsilon_um, 1, 1000000)) return ModelStatus::kBadEpsilon;
  if (!InRange(p.target_speed_count, 1, kMaxTargetSpeeds)) return ModelStatus::kBadTargetSpeeds;
  for (int32_t i = 0; i < kMaxTargetSpeeds; ++i) {
    const int32_t v = p.target_speed_mm_s[i];
    if (i >= p.target_speed_count) {
      if (v != 0) return ModelStatus::kBadTargetSpeeds;
      continue;
    }
    if (!InRange(v, 0, 100000)) return ModelStatus::kBadTargetSpeeds;
    if (i > 0 && v <= p.target_speed_mm_s[i - 1]) return ModelStatus::kBadTargetSpeeds;
  }
  return ModelStatus::kOk;
}

uint64_t ModelHash(const ModelParams& p) {
  uint64_t h = kFnvOffset;
  const int32_t* fields[kParamFieldCount];
  ParamFields(p, fields);
  for (const int32_t* f : fields) h = HashInt(h, *f);
  return h;
}

ModelParams Table1Params() {
  ModelParams p{};
  p.uav_speed_mm_s = 12000;
  p.min_turn_radius_mm = 60000;
  p.step_ms = 1000;
  p.heading_count = 64;
  p.action_count = 5;
  p.grid_vertices_x = 59;
  p.grid_vertices_y = 59;
  p.cell_mm = 12000;
  p.c_max_mm = 300000;
  p.discount_ppm = 950000;
  p.heading_keep_ppm = 800000;
  p.distance_epsilon_um = 100;
  p.target_speed_count = 13;
  for (int32_t i = 0; i < 13; ++i) p.target_speed_mm_s[i] = 1000 * i;
  return p;
}

ModelParams TableWindParams() {
  ModelParams p = Table1Params();
  constexpr int32_t kSpeedsMmS[] = {0,    1000, 2000,  3000,  4000,  5000,  6000,  7000,
                                    8000, 9000, 10000, 11000, 12000, 14000, 17000, 20000};
  p.target_speed_count = static_cast<int32_t>(sizeof(kSpeedsMmS) / sizeof(kSpeedsMmS[0]));
  for (int32_t i = 0; i < p.target_speed_count; ++i) p.target_speed_mm_s[i] = kSpeedsMmS[i];
  return p;
}

}  // namespace mdptrack::model
