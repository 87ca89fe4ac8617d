// Transition model: stencils are distributions, eq. (1) weights on hand-computed cases,
// exact mirror images, the grid edge, and QValues() against explicit rows.
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "mdptrack/model/model_params.hpp"
#include "small_model.hpp"
#include "solve/transition.hpp"

#include <CppUTest/TestHarness.h>

namespace model = mdptrack::model;
namespace solve = mdptrack::solve;

namespace {

double RowSum(const std::vector<solve::RowEntry>& row) {
  double sum = 0.0;
  for (const solve::RowEntry& e : row) sum += e.probability;
  return sum;
}

// Eq. (1) for 4 given vertex distances (m) and epsilon (m): normalised inverse distances.
std::vector<double> InverseDistanceWeights(const std::vector<double>& distances_m,
                                           double epsilon_m) {
  double total = 0.0;
  for (const double d : distances_m) total += 1.0 / (d + epsilon_m);
  std::vector<double> w;
  for (const double d : distances_m) w.push_back((1.0 / (d + epsilon_m)) / total);
  return w;
}

}  // namespace

TEST_GROUP(Transition){};

TEST(Transition, StencilsAndRowsAreDistributions) {
  const model::ModelParams p = model::Table1Params();
  for (int32_t speed_mm_s = 0; speed_mm_s <= 12000; speed_mm_s += 1000) {
    const solve::Transition t(p, speed_mm_s);
    for (int32_t j = 0; j < p.heading_count; ++j) {
      const solve::PositionStencil& s = t.stencil(j);
      double sum = 0.0;
      for (const auto& point : s.points) {
        CHECK(point.weight >= 0.0 && point.weight <= 1.0);
        sum += point.weight;
      }
      // Six additions of values <= 1: a few ulp of 1.0.
      DOUBLES_EQUAL(1.0, sum, 1e-14);
    }
    // Rows (heading spread x position spread, edge clamping) at interior, edge and corner
    // states, every action.
    const int32_t n = p.grid_vertices_x - 1;
    const int32_t probes[][2] = {{29, 29}, {0, 0}, {n, n}, {0, n}, {n, 0}, {0, 29}, {29, n}};
    for (const auto& probe : probes) {
      for (int32_t k = 0; k < p.heading_count; k += 5) {
        for (int32_t a = -2; a <= 2; ++a) {
          const std::vector<solve::RowEntry> row =
              solve::TransitionRow(t, probe[0], probe[1], k, a);
          DOUBLES_EQUAL(1.0, RowSum(row), 1e-13);  // <= 18 terms, a few ulp each.
          for (const solve::RowEntry& e : row) {
            CHECK(e.state < model::StatesPerSpeed(p));
            CHECK(e.probability > 0.0);
          }
        }
      }
    }
  }
}

TEST(Transition, WeightsMatchEquation1OffGridLine) {
  // 10 m cells, u = 12 m/s, v = 4 m/s, heading 90 deg (j = m/4 = 16): expected offset
  // (-4 m, +12 m) = (-0.4, 1.2) cells -> floor cell (-1, 1), fraction (0.6, 0.2).
  // Distances to the 4 vertices by hand: (-1,1): sqrt(6^2+2^2) = sqrt(40);
  // (0,1): sqrt(4^2+2^2) = sqrt(20); (-1,2): sqrt(6^2+8^2) = 10; (0,2): sqrt(4^2+8^2).
  model::ModelParams p = model::Table1Params();
  p.cell_mm = 10000;
  const solve::Transition t(p, 4000);
  const solve::PositionStencil& s = t.stencil(16);
  LONGS_EQUAL(4, s.point_count);
  const std::vector<double> w =
      InverseDistanceWeights({std::sqrt(40.0), std::sqrt(20.0), 10.0, std::sqrt(80.0)}, 1e-4);
  const int32_t expected_xy[4][2] = {{-1, 1}, {0, 1}, {-1, 2}, {0, 2}};
  for (size_t i = 0; i < 4; ++i) {
    LONGS_EQUAL(expected_xy[i][0], s.points[i].dx_cells);
    LONGS_EQUAL(expected_xy[i][1], s.points[i].dy_cells);
    // cos(pi/2) is exactly 0 here, so only rounding in the distances differs: 1e-14.
    DOUBLES_EQUAL(w[i], s.points[i].weight, 1e-14);
  }
}

TEST(Transition, WeightsOnGridLineAverageBothCells) {
  // Table I, v = 6 m/s, heading 0: offset (6 m, 0) = (0.5, 0) cells, exactly on the line
  // y = 0. Cell above: distances (6, 6, sqrt(6^2+12^2), same). Mirror rule: rows +1 and -1
  // get half of the upper-row weights each.
  const model::ModelParams p = model::Table1Params();
  const solve::Transition t(p, 6000);
  const solve::PositionStencil& s = t.stencil(0);
  LONGS_EQUAL(6, s.point_count);
  const double diagonal_m = std::sqrt(36.0 + 144.0);
  const std::vector<double> w = InverseDistanceWeights({6.0, 6.0, diagonal_m, diagonal_m}, 1e-4);
  const int32_t expected_xy[6][2] = {{0, 0}, {1, 0}, {0, 1}, {1, 1}, {0, -1}, {1, -1}};
  const double expected_w[6] = {w[0], w[1], 0.5 * w[2], 0.5 * w[3], 0.5 * w[2], 0.5 * w[3]};
  for (size_t i = 0; i < 6; ++i) {
    LONGS_EQUAL(expected_xy[i][0], s.points[i].dx_cells);
    LONGS_EQUAL(expected_xy[i][1], s.points[i].dy_cells);
    DOUBLES_EQUAL(expected_w[i], s.points[i].weight, 1e-14);  // Rounding only.
  }
  // v = 0, heading 0: offset exactly one cell, the expected point is a vertex: almost all
  // mass there (1/eps vs 1/12 per neighbour: 1 - w ~ 2e-5).
  const solve::Transition still(p, 0);
  CHECK(still.stencil(0).points[0].dx_cells == 1 && still.stencil(0).points[0].dy_cells == 0);
  CHECK(still.stencil(0).points[0].weight > 0.9999);
}

TEST(Transition, StencilsAreExactMirrorImages) {
  for (const model::ModelParams& p : {model::Table1Params(), solve::testing::SmallParams()}) {
    for (const int32_t speed_mm_s : {0, 3000, 4000, 11000}) {
      const solve::Transition t(p, speed_mm_s);
      const int32_t m = p.heading_count;
      for (int32_t j = 0; j < m; ++j) {
        const solve::PositionStencil& a = t.stencil(j);
        const solve::PositionStencil& b = t.stencil((m - j) % m);
        LONGS_EQUAL(a.point_count, b.point_count);
        // As sets: point i of b mirrors some point of a with bit-identical weight.
        for (const auto& pb : b.points) {
          if (pb.weight == 0.0) continue;
          bool found = false;
          for (const auto& pa : a.points) {
            found = found || (pa.dx_cells == pb.dx_cells && pa.dy_cells == -pb.dy_cells &&
                              pa.weight == pb.weight);
          }
          CHECK(found);
        }
      }
    }
  }
}

TEST(Transition, GridEdgeClampsToNearestEdgeVertex) {
  // At the +x edge flying +x (heading 0, v = 0) the expected point lies one cell outside:
  // all mass goes to edge vertices ix = nx - 1 (value replicated beyond the grid).
  const model::ModelParams p = model::Table1Params();
  const solve::Transition t(p, 0);
  const int32_t edge = p.grid_vertices_x - 1;
  const std::vector<solve::RowEntry> row = solve::TransitionRow(t, edge, 29, 0, 0);
  DOUBLES_EQUAL(1.0, RowSum(row), 1e-13);
  for (const solve::RowEntry& e : row) {
    LONGS_EQUAL(edge, static_cast<int32_t>(e.state % static_cast<size_t>(p.grid_vertices_x)));
  }
  // Corner, flying diagonally out (heading 3*pi/4 at ix = 0, iy = max): every next vertex is
  // the corner itself, spread only over the 3 headings.
  const std::vector<solve::RowEntry> corner = solve::TransitionRow(t, 0, edge, 24, 0);
  LONGS_EQUAL(3, corner.size());
  DOUBLES_EQUAL(0.8, corner[1].probability, 1e-12);  // p = 0.8 on the intended heading.
  // With a constant value c, Q = r + gamma c at every state, edges included (rows sum to 1).
  const std::vector<double> constant(model::StatesPerSpeed(p), 1000.0);
  std::vector<double> q(5);
  for (const int32_t ix : {0, 29, edge}) {
    for (const int32_t iy : {0, 29, edge}) {
      solve::QValues(t, constant, ix, iy, 40, q);
      for (const double qa : q) DOUBLES_EQUAL(t.Reward(ix, iy) + 0.95 * 1000.0, qa, 1e-9);
    }
  }
}

TEST(Transition, QValuesMatchExplicitRows) {
  const model::ModelParams p = solve::testing::SmallParams();
  const solve::Transition t(p, 4000);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> dist(-100.0, 400.0);
  std::vector<double> v(model::StatesPerSpeed(p));
  for (double& x : v) x = dist(rng);
  std::vector<double> q(5);
  for (int32_t k = 0; k < p.heading_count; ++k) {
    for (int32_t iy = 0; iy < p.grid_vertices_y; ++iy) {
      for (int32_t ix = 0; ix < p.grid_vertices_x; ++ix) {
        solve::QValues(t, v, ix, iy, k, q);
        for (int32_t a = -2; a <= 2; ++a) {
          double expected = 0.0;
          for (const solve::RowEntry& e : solve::TransitionRow(t, ix, iy, k, a)) {
            expected += e.probability * v[e.state];
          }
          expected = t.Reward(ix, iy) + 0.95 * expected;
          // Different summation order over <= 18 terms of magnitude <= 400: 1e-10.
          DOUBLES_EQUAL(expected, q[static_cast<size_t>(a + 2)], 1e-10);
        }
      }
    }
  }
  // Reward is eq. (4): C_max - |q|; at the centre vertex exactly C_max.
  DOUBLES_EQUAL(300.0, t.Reward(5, 5), 0.0);
  DOUBLES_EQUAL(300.0 - std::sqrt(36.0 * 36.0 + 60.0 * 60.0), t.Reward(2, 10), 1e-12);
}

TEST(Transition, QValuesSafeOnBadInput) {
  const model::ModelParams p = solve::testing::SmallParams();
  const solve::Transition t(p, 0);
  std::vector<double> short_value(10, 0.0);
  std::vector<double> q(5, 0.0);
  solve::QValues(t, short_value, 0, 0, 0, q);
  for (const double x : q) CHECK(std::isnan(x));
  // Out-of-range indices are clamped; a short q_out only receives what fits.
  std::vector<double> v(model::StatesPerSpeed(p), 1.0);
  std::vector<double> q2(2, -1.0);
  solve::QValues(t, v, -5, 99, -17, q2);
  for (const double x : q2) CHECK(std::isfinite(x) && x != -1.0);
}
