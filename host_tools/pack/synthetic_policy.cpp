#include "pack/synthetic_policy.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace mdptrack::pack {

SpeedActions SyntheticSpeedActions(const model::ModelParams& p, int32_t speed_index,
                                   uint32_t seed) {
  SpeedActions out(model::StatesPerSpeed(p), 0);
  const int32_t center_x = (p.grid_vertices_x - 1) / 2;
  const int32_t center_y = (p.grid_vertices_y - 1) / 2;
  const double cell_m = p.cell_mm * 1e-3;
  const double speed_ratio =
      p.target_speed_mm_s[speed_index] / static_cast<double>(p.uav_speed_mm_s);
  const double orbit_m = 0.15 * cell_m * p.grid_vertices_x * (1.0 + 0.1 * (seed % 7U));
  const double step_rad = 2.0 * std::numbers::pi / p.heading_count;
  const int32_t max_steps = model::MaxActionSteps(p);
  for (int32_t k = 0; k < p.heading_count; ++k) {
    const double theta_rad = k * step_rad;
    for (int32_t iy = center_y; iy < p.grid_vertices_y; ++iy) {
      for (int32_t ix = 0; ix < p.grid_vertices_x; ++ix) {
        const double x_m = (ix - center_x) * cell_m;
        const double y_m = (iy - center_y) * cell_m;
        const double range_m = std::hypot(x_m, y_m) + 1e-9;
        // Counter-clockwise orbit tangent with a radial correction, dragged forward by the
        // target's motion.
        const double radial = std::clamp((range_m - orbit_m) / orbit_m, -1.0, 1.0);
        const double tx = -y_m / range_m - radial * x_m / range_m + speed_ratio;
        const double ty = x_m / range_m - radial * y_m / range_m;
        double error_rad = std::atan2(ty, tx) - theta_rad;
        error_rad = std::remainder(error_rad, 2.0 * std::numbers::pi);
        auto a = static_cast<int32_t>(std::lround(error_rad / step_rad));
        a = std::clamp(a, -max_steps, max_steps);
        out[model::StateIndex(p, ix, iy, k)] = static_cast<int8_t>(a);
      }
    }
  }
  // Mirror: action(x, -y, -theta) = -action(x, y, theta).
  for (int32_t k = 0; k < p.heading_count; ++k) {
    const int32_t mk = k == 0 ? 0 : p.heading_count - k;
    for (int32_t iy = 0; iy < center_y; ++iy) {
      for (int32_t ix = 0; ix < p.grid_vertices_x; ++ix) {
        out[model::StateIndex(p, ix, iy, k)] =
            static_cast<int8_t>(-out[model::StateIndex(p, ix, p.grid_vertices_y - 1 - iy, mk)]);
      }
    }
  }
  return out;
}

std::vector<uint8_t> SyntheticTableBlob(const model::ModelParams& params, uint32_t seed) {
  std::vector<SpeedActions> set;
  for (int32_t s = 0; s < params.target_speed_count; ++s) {
    set.push_back(SyntheticSpeedActions(params, s, seed));
  }
  return EncodeTable(params, set).blob;
}

solve::PolicySet SyntheticPolicySet(const model::ModelParams& params, uint32_t seed) {
  solve::PolicySet set;
  set.params = params;
  set.model_hash = model::ModelHash(params);
  for (int32_t s = 0; s < params.target_speed_count; ++s) {
    solve::SpeedSolution speed;
    speed.target_speed_mm_s = params.target_speed_mm_s[s];
    speed.action = SyntheticSpeedActions(params, s, seed);
    speed.value.assign(speed.action.size(), 0.0);
    set.speeds.push_back(std::move(speed));
  }
  return set;
}

model::ModelParams SmallTestParams() {
  model::ModelParams p = model::Table1Params();
  p.heading_count = 16;
  p.grid_vertices_x = 15;
  p.grid_vertices_y = 11;
  p.target_speed_count = 3;
  for (int32_t i = 0; i < model::kMaxTargetSpeeds; ++i) {
    p.target_speed_mm_s[i] = i < 3 ? 4000 * i : 0;
  }
  return p;
}

}  // namespace mdptrack::pack
