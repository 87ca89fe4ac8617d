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
  int32_t parent;   // index in the previous layer
  int32_t act;      // action that led here
  double cost;      // sum of squared distances so far
  double rank;      // cost plus a lower bound of the cost to come: what the beam keeps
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

constexpr int64_t kBoundStride = 4;

}  // namespace

OracleController::OracleController(OracleOptions options) : options_(options) {
  options_.horizon_steps = std::max(1, options_.horizon_steps);
  options_.beam_width = std::max(1, options_.beam_width);
  if (!(options_.merge_cell_m > 0.0)) options_.merge_cell_m = 1.0;
}

void OracleController::Reset(const ControllerSetup& setup) {
  setup_ = setup;
  plan_.clear();
  plan_step_ = -2;
}

double OracleController::Decide(const StepInput& in) {
  const Airframe& a = setup_.airframe;
  if (setup_.truth == nullptr || setup_.truth->empty()) return 0.0;
  const std::vector<TargetSample>& truth = *setup_.truth;
  const auto k = static_cast<int64_t>(std::llround(in.t_s / a.step_s));
  const int64_t last = static_cast<int64_t>(truth.size()) - 1;
  const int64_t depth = std::min<int64_t>(options_.horizon_steps, last - k);
  if (k != plan_step_ + 1) plan_.clear();
  plan_step_ = k;
  if (depth <= 0 || k < 0) {
    plan_.clear();
    return 0.0;
  }
  const auto heading_count =
      static_cast<int32_t>(std::llround(2.0 * std::numbers::pi / a.heading_step_rad));
  const double hop = a.uav_speed_m_s * a.step_s;
  std::vector<Vec2> dir(static_cast<size_t>(heading_count));
  for (int32_t h = 0; h < heading_count; ++h) {
    dir[static_cast<size_t>(h)] = UnitFromAngle(in.uav_heading_rad + h * a.heading_step_rad);
  }
  auto fly = [&](Node& c, int32_t act, int64_t j) {
    c.heading += act;
    int32_t h = c.heading % heading_count;
    if (h < 0) h += heading_count;
    c.x += hop * dir[static_cast<size_t>(h)].x;
    c.y += hop * dir[static_cast<size_t>(h)].y;
    const Vec2 target = truth[static_cast<size_t>(k + j)].position_m;
    const double dx = c.x - target.x;
    const double dy = c.y - target.y;
    c.cost += dx * dx + dy * dy;
  };
  const int32_t n = a.max_action_steps;
  const size_t width = static_cast<size_t>(options_.beam_width);
  // layers[j] holds the states kept after j actions; parent/act link back to layer j - 1.
  std::vector<std::vector<Node>> layers(static_cast<size_t>(depth) + 1);
  layers[0].push_back({in.uav_position_m.x, in.uav_position_m.y, 0, 0, 0, 0.0, 0.0, 0});
  for (int64_t j = 1; j <= depth; ++j) {
    const std::vector<Node>& beam = layers[static_cast<size_t>(j - 1)];
    std::vector<Node>& next = layers[static_cast<size_t>(j)];
    next.reserve(beam.size() * static_cast<size_t>(2 * n + 1));
    for (size_t b = 0; b < beam.size(); ++b) {
      for (int32_t act = -n; act <= n; ++act) {
        Node c = beam[b];
        fly(c, act, j);
        c.parent = static_cast<int32_t>(b);
        c.act = act;
        // Lower bound of the rest: the UAV closes at most hop metres per step, so at step
        // j + i it is at least |u - p_{j+i}| - i * hop from the target. Sampled every
        // kBoundStride steps, each sample standing for its stride (a ranking estimate).
        double rest = 0.0;
        for (int64_t i = kBoundStride; j + i <= depth; i += kBoundStride) {
          const Vec2 p = truth[static_cast<size_t>(k + j + i)].position_m;
          const double gap = std::hypot(c.x - p.x, c.y - p.y) - static_cast<double>(i) * hop;
          if (gap > 0.0) rest += kBoundStride * gap * gap;
        }
        c.rank = c.cost + rest;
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
                       [](const Node& l, const Node& r) { return l.rank < r.rank; });
      next.resize(width);
    }
  }
  const std::vector<Node>& final_layer = layers[static_cast<size_t>(depth)];
  const auto best = std::min_element(final_layer.begin(), final_layer.end(),
                                     [](const Node& l, const Node& r) { return l.cost < r.cost; });
  std::vector<int32_t> plan(static_cast<size_t>(depth));
  int32_t idx = static_cast<int32_t>(best - final_layer.begin());
  for (int64_t j = depth; j >= 1; --j) {
    const Node& node = layers[static_cast<size_t>(j)][static_cast<size_t>(idx)];
    plan[static_cast<size_t>(j - 1)] = node.act;
    idx = node.parent;
  }
  double plan_cost = best->cost;
  // Warm start: the rest of the previous plan, extended greedily, is still feasible (the
  // plant is exact); keep it when the beam found nothing better, so pruning never makes
  // the oracle abandon a good plan.
  if (plan_.size() >= 2) {
    std::vector<int32_t> warm(plan_.begin() + 1, plan_.end());
    warm.resize(std::min(warm.size(), static_cast<size_t>(depth)));
    Node c{in.uav_position_m.x, in.uav_position_m.y, 0, 0, 0, 0.0, 0.0, 0};
    for (size_t j = 0; j < warm.size(); ++j) fly(c, warm[j], static_cast<int64_t>(j) + 1);
    for (auto j = static_cast<int64_t>(warm.size()) + 1; j <= depth; ++j) {
      Node best_next = c;
      int32_t best_act = 0;
      for (int32_t act = -n; act <= n; ++act) {
        Node t = c;
        fly(t, act, j);
        if (act == -n || t.cost < best_next.cost) {
          best_next = t;
          best_act = act;
        }
      }
      c = best_next;
      warm.push_back(best_act);
    }
    if (c.cost < plan_cost) {
      plan_cost = c.cost;
      plan = std::move(warm);
    }
  }
  plan_ = std::move(plan);
  return plan_.front() * a.heading_step_rad;
}

}  // namespace mdptrack::sim
