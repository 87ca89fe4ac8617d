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

constexpr double kHuge = 1e300;

}  // namespace

OracleController::OracleController(OracleOptions options) : options_(options) {
  options_.horizon_steps = std::max(1, options_.horizon_steps);
  options_.beam_width = std::max(1, options_.beam_width);
  options_.tail_steps = std::max(0, options_.tail_steps);
  if (!(options_.merge_cell_m > 0.0)) options_.merge_cell_m = 1.0;
}

void OracleController::Reset(const ControllerSetup& setup) {
  setup_ = setup;
  plan_.clear();
  plan_step_ = -2;
}

double OracleController::Decide(const StepInput& in) {
  const Airframe& a = setup_.airframe;
  // Between decision instants nothing is flown: the plan in force stands.
  if (!in.decision) return plan_.empty() ? 0.0 : plan_.front() * a.heading_step_rad;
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
  // The air mass's displacement over step j (1-based) from now, for the plan and its tail:
  // the oracle knows the true wind.
  const size_t reach = static_cast<size_t>(depth + options_.tail_steps) + 1;
  std::vector<Vec2> drift(reach);
  if (setup_.wind_truth != nullptr) {
    for (size_t j = 1; j < reach; ++j) {
      const double t0 = in.t_s + static_cast<double>(j - 1) * a.step_s;
      drift[j] = setup_.wind_truth->Displacement(t0, t0 + a.step_s);
    }
  }
  auto fly = [&](Node& c, int32_t act, int64_t j) {
    c.heading += act;
    int32_t h = c.heading % heading_count;
    if (h < 0) h += heading_count;
    c.x += hop * dir[static_cast<size_t>(h)].x + drift[static_cast<size_t>(j)].x;
    c.y += hop * dir[static_cast<size_t>(h)].y + drift[static_cast<size_t>(j)].y;
    const Vec2 target = truth[static_cast<size_t>(k + j)].position_m;
    const double dx = c.x - target.x;
    const double dy = c.y - target.y;
    c.cost += dx * dx + dy * dy;
  };
  const int32_t n = a.max_action_steps;
  // Pursuit thresholds: action m when the target is within (m + 1/2) heading steps ahead.
  std::vector<double> tan_half(static_cast<size_t>(n));
  for (int32_t m = 0; m < n; ++m) {
    const double angle_rad = (m + 0.5) * a.heading_step_rad;
    tan_half[static_cast<size_t>(m)] =
        angle_rad < 0.5 * std::numbers::pi ? std::tan(angle_rad) : kHuge;
  }
  // Cost to come, estimated by a rollout of quantised pure pursuit (turn towards where the
  // target will be) for tail_steps steps after step j: a feasible continuation, so the
  // estimate is an upper bound that sees the UAV's heading, unlike a closing-speed bound.
  auto tail = [&](const Node& from, int64_t j) {
    Node c = from;
    c.cost = 0.0;
    for (int64_t i = 1; i <= options_.tail_steps; ++i) {
      const auto t = static_cast<size_t>(std::min(k + j + i, last));
      int32_t h = c.heading % heading_count;
      if (h < 0) h += heading_count;
      const Vec2 d = dir[static_cast<size_t>(h)];
      const Vec2 r{truth[t].position_m.x - c.x, truth[t].position_m.y - c.y};
      const double ahead = Dot(d, r);
      const double side = Cross(d, r);
      int32_t act = n;
      for (int32_t m = 0; m < n; ++m) {
        if (ahead > 0.0 && std::abs(side) <= tan_half[static_cast<size_t>(m)] * ahead) {
          act = m;
          break;
        }
      }
      if (side < 0.0) act = -act;
      c.heading += act;
      h = c.heading % heading_count;
      if (h < 0) h += heading_count;
      const Vec2 carried =
          drift[static_cast<size_t>(std::min<int64_t>(j + i, static_cast<int64_t>(reach) - 1))];
      c.x += hop * dir[static_cast<size_t>(h)].x + carried.x;
      c.y += hop * dir[static_cast<size_t>(h)].y + carried.y;
      const double dx = c.x - truth[t].position_m.x;
      const double dy = c.y - truth[t].position_m.y;
      c.cost += dx * dx + dy * dy;
    }
    return c.cost;
  };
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
        c.rank = c.cost + tail(c, j);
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
  auto best = final_layer.begin();
  double plan_cost = std::numeric_limits<double>::infinity();
  for (auto it = final_layer.begin(); it != final_layer.end(); ++it) {
    const double total = it->cost + tail(*it, depth);
    if (total < plan_cost) {
      plan_cost = total;
      best = it;
    }
  }
  std::vector<int32_t> plan(static_cast<size_t>(depth));
  int32_t idx = static_cast<int32_t>(best - final_layer.begin());
  for (int64_t j = depth; j >= 1; --j) {
    const Node& node = layers[static_cast<size_t>(j)][static_cast<size_t>(idx)];
    plan[static_cast<size_t>(j - 1)] = node.act;
    idx = node.parent;
  }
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
    const double total = c.cost + tail(c, depth);
    if (total < plan_cost) {
      plan_cost = total;
      plan = std::move(warm);
    }
  }
  plan_ = std::move(plan);
  return plan_.front() * a.heading_step_rad;
}

}  // namespace mdptrack::sim
