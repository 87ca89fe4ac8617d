// The paper's regimes (Fig. 1, Fig. 6), measured by following the solved policy in
// continuous space with nearest-vertex lookup, Table I physics (12 m/s UAV, R = 60 m,
// 64 headings, 5 actions, 12 m cells) on a 35 x 35 grid (+-204 m, which holds every path
// below; the edge only matters beyond it).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <string>
#include <vector>

#include "mdptrack/model/model_params.hpp"
#include "small_model.hpp"
#include "solve/solver.hpp"

#include <CppUTest/TestHarness.h>

using mdptrack::model::ModelParams;

namespace {

// Steady-state statistics of a followed path, after a transient.
struct PathStats {
  double mean_range_m = 0.0;  // Mean |q| (distance to the target).
  double min_range_m = 1e9;
  double max_range_m = 0.0;
  double lateral_span_m = 0.0;       // max y - min y (world frame = target frame in y).
  double max_heading_dev_rad = 0.0;  // max |theta| relative to the target's course (+x).
  double turned_rad = 0.0;           // Total |heading change|.
  int32_t lateral_crossings = 0;     // Sign changes of y - mean(y).
  double center_x_m = 0.0;           // Centroid of the window's positions (target frame).
  double center_y_m = 0.0;
  double orbit_radius_m = 0.0;  // Mean distance of the positions from the centroid.
};

PathStats Follow(const ModelParams& p, const mdptrack::solve::SpeedSolution& sol,
                 int32_t transient_steps, int32_t window_steps) {
  const double cell_m = static_cast<double>(p.cell_mm) * 1e-3;
  const double u_m_s = static_cast<double>(p.uav_speed_mm_s) * 1e-3;
  const double v_m_s = static_cast<double>(sol.target_speed_mm_s) * 1e-3;
  const int32_t m = p.heading_count;
  const int32_t c = (p.grid_vertices_x - 1) / 2;
  // Fixed start: 100 m behind and 80 m left of the target, flying along the target course.
  double x_m = -100.0;
  double y_m = 80.0;
  int32_t k = 0;
  std::vector<double> xs;
  std::vector<double> ys;
  PathStats st;
  double sum_range_m = 0.0;
  for (int32_t step = 0; step < transient_steps + window_steps; ++step) {
    const int32_t ix = std::clamp(static_cast<int32_t>(std::lround(x_m / cell_m)) + c, 0, 2 * c);
    const int32_t iy = std::clamp(static_cast<int32_t>(std::lround(y_m / cell_m)) + c, 0, 2 * c);
    const int32_t a = sol.action[mdptrack::model::StateIndex(p, ix, iy, k)];
    k = ((k + a) % m + m) % m;
    const double theta_rad = 2.0 * std::numbers::pi * static_cast<double>(k) / m;
    x_m += u_m_s * std::cos(theta_rad) - v_m_s;  // Delta_T = 1 s.
    y_m += u_m_s * std::sin(theta_rad);
    if (step < transient_steps) continue;
    const double range_m = std::hypot(x_m, y_m);
    sum_range_m += range_m;
    st.min_range_m = std::min(st.min_range_m, range_m);
    st.max_range_m = std::max(st.max_range_m, range_m);
    st.max_heading_dev_rad = std::max(st.max_heading_dev_rad,
                                      std::abs(std::remainder(theta_rad, 2.0 * std::numbers::pi)));
    st.turned_rad += std::abs(a) * 2.0 * std::numbers::pi / m;
    xs.push_back(x_m);
    ys.push_back(y_m);
  }
  st.mean_range_m = sum_range_m / window_steps;
  const auto [lo, hi] = std::minmax_element(ys.begin(), ys.end());
  st.lateral_span_m = *hi - *lo;
  double mean_y = 0.0;
  for (const double y : ys) mean_y += y;
  mean_y /= static_cast<double>(ys.size());
  for (const double x : xs) st.center_x_m += x;
  st.center_x_m /= static_cast<double>(xs.size());
  st.center_y_m = mean_y;
  for (size_t i = 0; i < xs.size(); ++i) {
    st.orbit_radius_m += std::hypot(xs[i] - st.center_x_m, ys[i] - st.center_y_m);
  }
  st.orbit_radius_m /= static_cast<double>(xs.size());
  for (size_t i = 1; i < ys.size(); ++i) {
    if ((ys[i - 1] - mean_y) * (ys[i] - mean_y) < 0.0) ++st.lateral_crossings;
  }
  if (std::getenv("MDPTRACK_VERBOSE") != nullptr) {
    std::printf(
        "\n  v=%.1f: range mean %.1f min %.1f max %.1f, lateral span %.1f, crossings %d, "
        "max heading dev %.2f rad, turned %.1f rad, orbit centre (%.1f, %.1f) "
        "radius %.1f\n",
        v_m_s, st.mean_range_m, st.min_range_m, st.max_range_m, st.lateral_span_m,
        st.lateral_crossings, st.max_heading_dev_rad, st.turned_rad, st.center_x_m, st.center_y_m,
        st.orbit_radius_m);
  }
  return st;
}

mdptrack::solve::SpeedSolution Solve(const ModelParams& p) {
  std::string error;
  auto s = mdptrack::solve::SolveSpeed(p, p.target_speed_mm_s[0],
                                       mdptrack::solve::testing::TestOptions(), &error);
  CHECK_TRUE_TEXT(s.has_value(), error.c_str());
  return *s;
}

}  // namespace

TEST_GROUP(Regimes){};

// R_min = 60 m; the flyable tightest circle with 0.196 rad per 12 m step has radius
// 12 / (2 sin(0.098)) = 61.2 m. Windows are 300 steps after a 150-step transient (the
// transient is ~5 orbits at 0 m/s, enough for every run here to settle).
constexpr double kMinTurnRadius_m = 60.0;

TEST(Regimes, StationaryTargetOrbitsAtMinimumTurnRadius) {
  const ModelParams p = mdptrack::solve::testing::RegimeParams(0);
  const PathStats st = Follow(p, Solve(p), 150, 300);
  // Orbit radius within [0.9, 1.25] R_min: nearest-vertex lookup on 12 m cells jitters the
  // path by up to half a cell (6 m = 0.1 R_min); a spiral or straight path would be far off.
  CHECK(st.orbit_radius_m > 0.9 * kMinTurnRadius_m);
  CHECK(st.orbit_radius_m < 1.25 * kMinTurnRadius_m);
  // It is an orbit about the target: the target lies inside the circle, and the UAV keeps
  // turning (> 8 full turns in 300 s; a 61 m circle at 12 m/s takes 32 s per turn).
  // Finding: every max-rate circle enclosing the target is a limit cycle of the gamma = 0.95
  // policy, so the circle is not necessarily centred (from this start ~40 m off centre;
  // started on the centred circle it stays centred).
  CHECK(std::hypot(st.center_x_m, st.center_y_m) < st.orbit_radius_m);
  CHECK(st.turned_rad > 8.0 * 2.0 * std::numbers::pi);
  CHECK(st.max_range_m < 2.0 * kMinTurnRadius_m);
}

TEST(Regimes, SlowTargetOscillates) {
  const ModelParams p = mdptrack::solve::testing::RegimeParams(4000);
  const PathStats st = Follow(p, Solve(p), 150, 300);
  // Fig. 6b (alpha = 1/3): the UAV swings across the target's track, far wider than the
  // 11 m/s sinusoid: lateral span > 2 R_min, >= 6 crossings of its mean line in 300 s, and
  // it turns back against the target's course (heading deviation > 90 deg) while doing so.
  CHECK(st.lateral_span_m > 2.0 * kMinTurnRadius_m);
  CHECK(st.lateral_crossings >= 6);
  CHECK(st.max_heading_dev_rad > 0.5 * std::numbers::pi);
  // And it still tracks: mean range below 2 R_min (C_max is 300 m).
  CHECK(st.mean_range_m < 2.0 * kMinTurnRadius_m);
}

TEST(Regimes, FastTargetNearlyStraightSmallSinusoid) {
  const ModelParams p = mdptrack::solve::testing::RegimeParams(11000);
  const PathStats st = Follow(p, Solve(p), 150, 300);
  // Fig. 6c (alpha = 0.92): the UAV must waste only 1 m/s, i.e. fly on average at
  // acos(11/12) = 0.41 rad off course. Nearly straight: heading within +-0.6 rad (34 deg,
  // the mean off-course angle plus one action step of 0.196 rad), lateral span below R_min
  // (vs > 2 R_min at 4 m/s), staying close (mean range < 40 m, about 3 cells).
  CHECK(st.max_heading_dev_rad < 0.6);
  CHECK(st.lateral_span_m < kMinTurnRadius_m);
  CHECK(st.mean_range_m < 40.0);
  // A sinusoid, not a dead-straight line: it does weave across its mean line.
  CHECK(st.lateral_crossings >= 4);
  CHECK(st.lateral_span_m > 12.0);  // At least one cell peak to peak.
}
