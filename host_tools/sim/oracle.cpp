#include "sim/oracle.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <vector>

namespace mdptrack::sim {
namespace {

struct Node {
  double x;
  double y;
  int32_t heading;  // index relative to the current heading, any integer
  int32_t first;    // first action's steps
  double cost;
  uint64_t key;
};

uint64_t MergeKey(double x, double y, int32_t heading, int32_t heading_count, double cell) {
  const auto ix = static_cast<int64_t>(std::floor(x / cell));
  const auto iy = static_cast<int64_t>(std::floor(y / cell));
  int32_t h = heading % heading_count;
  if (h < 0) h += heading_count;
  // 28 bits each for x and y (cells of 1 m: +-134 km), 8 bits of heading.
  const uint64_t mask = (1ULL << 28) - 1;
  return ((static_cast<uint64_t>(ix) & mask) << 36) | ((static_cast<uint64_t>(iy) & mask) << 8) |
         static_cast<uint64_t>(h);
}

}  // namespace

OracleController::OracleController(OracleOptions options) : options_(options) {
  options_.horizon_steps = std::max(1, options_.horizon_steps);
  options_.beam_width = std::max(1, options_.beam_width);
  if (!(options_.merge_cell_m > 0.0)) options_.merge_cell_m = 1.0;
}

void OracleController::Reset(const ControllerSetup& setup) { setup_ = setup; }

double OracleController::Decide(const StepInput& in) {
  const Airframe& a = setup_.airframe;
  if (setup_.truth == nullptr || setup_.truth->empty()) return 0.0;
  const std::vector<TargetSample>& truth = *setup_.truth;
  const auto k = static_cast<int64_t>(std::llround(in.t_s / a.step_s));
  const int64_t last = static_cast<int64_t>(truth.size()) - 1;
  const int64_t depth = std::min<int64_t>(options_.horizon_steps, last - k);
  if (depth <= 0) return 0.0;
  const auto heading_count =
      static_cast<int32_t>(std::llround(2.0 * std::numbers::pi / a.heading_step_rad));
  const double hop = a.uav_speed_m_s * a.step_s;
  std::vector<Vec2> dir(static_cast<size_t>(heading_count));
  for (int32_t h = 0; h < heading_count; ++h) {
    dir[static_cast<size_t>(h)] = UnitFromAngle(in.uav_heading_rad + h * a.heading_step_rad);
  }
  std::vector<Node> beam{{in.uav_position_m.x, in.uav_position_m.y, 0, 0, 0.0, 0}};
  std::vector<Node> next;
  const size_t width = static_cast<size_t>(options_.beam_width);
  const int32_t n = a.max_action_steps;
  for (int64_t j = 1; j <= depth; ++j) {
    const Vec2 target = truth[static_cast<size_t>(k + j)].position_m;
    next.clear();
    for (const Node& node : beam) {
      for (int32_t act = -n; act <= n; ++act) {
        Node c = node;
        c.heading += act;
        int32_t h = c.heading % heading_count;
        if (h < 0) h += heading_count;
        c.x += hop * dir[static_cast<size_t>(h)].x;
        c.y += hop * dir[static_cast<size_t>(h)].y;
        if (j == 1) c.first = act;
        const double dx = c.x - target.x;
        const double dy = c.y - target.y;
        c.cost += dx * dx + dy * dy;
        c.key = MergeKey(c.x, c.y, c.heading, heading_count, options_.merge_cell_m);
        next.push_back(c);
      }
    }
    std::sort(next.begin(), next.end(), [](const Node& l, const Node& r) {
      return l.key != r.key ? l.key < r.key : l.cost < r.cost;
    });
    next.erase(std::unique(next.begin(), next.end(),
                           [](const Node& l, const Node& r) { return l.key == r.key; }),
               next.end());
    if (next.size() > width) {
      std::nth_element(next.begin(), next.begin() + static_cast<std::ptrdiff_t>(width), next.end(),
                       [](const Node& l, const Node& r) { return l.cost < r.cost; });
      next.resize(width);
    }
    beam.swap(next);
  }
  const auto best = std::min_element(beam.begin(), beam.end(),
                                     [](const Node& l, const Node& r) { return l.cost < r.cost; });
  return best->first * a.heading_step_rad;
}

}  // namespace mdptrack::sim
