// Policy iteration: greedy w.r.t. its own value (Bellman residual), exact mirror symmetry,
// the self-mirror tie rule, convergence bookkeeping, refusal of bad input.
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "mdptrack/model/model_params.hpp"
#include "small_model.hpp"
#include "solve/solver.hpp"
#include "solve/transition.hpp"

#include <CppUTest/TestHarness.h>

using mdptrack::model::ModelParams;
using mdptrack::model::StateIndex;
using mdptrack::solve::SpeedSolution;

namespace {

SpeedSolution Solve(const ModelParams& p, int32_t speed_mm_s) {
  std::string error;
  auto s =
      mdptrack::solve::SolveSpeed(p, speed_mm_s, mdptrack::solve::testing::TestOptions(), &error);
  CHECK_TRUE_TEXT(s.has_value(), error.c_str());
  return *s;
}

void CheckMirror(const ModelParams& p, const SpeedSolution& sol) {
  const int32_t m = p.heading_count;
  const int32_t cy = (p.grid_vertices_y - 1) / 2;
  for (int32_t k = 0; k < m; ++k) {
    for (int32_t iy = 0; iy < p.grid_vertices_y; ++iy) {
      for (int32_t ix = 0; ix < p.grid_vertices_x; ++ix) {
        const size_t s = StateIndex(p, ix, iy, k);
        const size_t mirror = StateIndex(p, ix, p.grid_vertices_y - 1 - iy, (m - k) % m);
        // Exact: bit-identical values.
        CHECK(sol.value[s] == sol.value[mirror]);
        if (iy == cy && (k == 0 || k == m / 2)) {
          CHECK(sol.action[s] >= 0);  // Self-mirror: ties go to +a (left turn).
        } else {
          LONGS_EQUAL(-sol.action[s], sol.action[mirror]);
        }
      }
    }
  }
}

}  // namespace

TEST_GROUP(Solver){};

TEST(Solver, GreedyWithRespectToItsOwnValue) {
  const ModelParams p = mdptrack::solve::testing::SmallParams();
  for (const int32_t speed_mm_s : {0, 4000, 11000}) {
    const SpeedSolution sol = Solve(p, speed_mm_s);
    // Residual recomputed independently of the solver's sweeps (QValues, unpadded,
    // clamped indices): bounded by the tie tolerance (1e-10 * 6000 m = 6e-7 m) plus the
    // evaluation error (<= 9.5 * 6e-9 m): 1e-6 m.
    const double residual = mdptrack::solve::BellmanResidual(p, speed_mm_s, sol.value);
    CHECK(residual < 1e-6);
    CHECK(sol.bellman_residual < 1e-6);
    // The reported residual is the same quantity (same arithmetic): equal to rounding.
    DOUBLES_EQUAL(residual, sol.bellman_residual, 1e-9);
    // Greedy: the chosen action is within the tie tolerance of the best Q.
    const mdptrack::solve::Transition t(p, speed_mm_s);
    std::vector<double> q(5);
    for (int32_t k = 0; k < p.heading_count; ++k) {
      for (int32_t iy = 0; iy < p.grid_vertices_y; ++iy) {
        for (int32_t ix = 0; ix < p.grid_vertices_x; ++ix) {
          mdptrack::solve::QValues(t, sol.value, ix, iy, k, q);
          const double best = *std::max_element(q.begin(), q.end());
          const int8_t a = sol.action[StateIndex(p, ix, iy, k)];
          CHECK(q[static_cast<size_t>(a + 2)] >= best - 1e-6);  // Tie tolerance + eval error.
        }
      }
    }
    CHECK(sol.improvement_steps >= 2);
    CHECK(sol.evaluation_sweeps >= sol.improvement_steps - 1);
  }
}

TEST(Solver, ExactlyMirrorSymmetric) {
  const ModelParams small = mdptrack::solve::testing::SmallParams();
  for (const int32_t speed_mm_s : {0, 4000, 11000}) CheckMirror(small, Solve(small, speed_mm_s));
  // Table I physics on the regime grid (64 headings, grid-line stencils at 0 and 90 deg).
  const ModelParams regime = mdptrack::solve::testing::RegimeParams(6000);
  CheckMirror(regime, Solve(regime, 6000));
}

TEST(Solver, ThreadCountDoesNotChangeTheResult) {
  const ModelParams p = mdptrack::solve::testing::SmallParams();
  mdptrack::solve::SolveOptions one = mdptrack::solve::testing::TestOptions();
  one.threads = 1;
  mdptrack::solve::SolveOptions three = one;
  three.threads = 3;
  std::string error;
  const auto a = mdptrack::solve::SolveSpeed(p, 4000, one, &error);
  const auto b = mdptrack::solve::SolveSpeed(p, 4000, three, &error);
  CHECK(a.has_value() && b.has_value());
  CHECK(a->action == b->action);
  CHECK(a->value == b->value);  // Deterministic to the bit.
}

TEST(Solver, SolveAllCoversEverySpeedAndReportsProgress) {
  const ModelParams p = mdptrack::solve::testing::SmallParams();
  mdptrack::solve::SolveOptions options = mdptrack::solve::testing::TestOptions();
  int32_t calls = 0;
  int32_t last = 0;
  options.progress = [&](int32_t done, int32_t total) {
    ++calls;
    CHECK(done == last + 1);
    LONGS_EQUAL(3, total);
    last = done;
  };
  std::string error;
  const auto set = mdptrack::solve::SolveAll(p, options, &error);
  CHECK_TRUE_TEXT(set.has_value(), error.c_str());
  LONGS_EQUAL(3, set->speeds.size());
  LONGS_EQUAL(3, calls);
  CHECK(set->model_hash == mdptrack::model::ModelHash(p));
  for (size_t i = 0; i < 3; ++i) {
    LONGS_EQUAL(p.target_speed_mm_s[i], set->speeds[i].target_speed_mm_s);
  }
}

TEST(Solver, RefusesBadInput) {
  ModelParams p = mdptrack::solve::testing::SmallParams();
  std::string error;
  p.grid_vertices_x = 10;  // Even: invalid.
  CHECK_FALSE(mdptrack::solve::SolveSpeed(p, 0, {}, &error).has_value());
  CHECK(!error.empty());
  CHECK_FALSE(mdptrack::solve::SolveAll(p, {}, nullptr).has_value());
  p = mdptrack::solve::testing::SmallParams();
  error.clear();
  CHECK_FALSE(mdptrack::solve::SolveSpeed(p, -1, {}, &error).has_value());
  CHECK(!error.empty());
  mdptrack::solve::SolveOptions bad;
  bad.max_sweeps_per_evaluation = 0;
  CHECK_FALSE(mdptrack::solve::SolveSpeed(p, 0, bad, &error).has_value());
  bad = {};
  bad.tie_tolerance_rel = std::numeric_limits<double>::quiet_NaN();
  CHECK_FALSE(mdptrack::solve::SolveSpeed(p, 0, bad, &error).has_value());
  // An iteration budget too small to converge is reported, not returned as a result.
  mdptrack::solve::SolveOptions tight;
  tight.max_improvement_steps = 1;
  error.clear();
  CHECK_FALSE(mdptrack::solve::SolveSpeed(p, 4000, tight, &error).has_value());
  CHECK(error.find("convergence") != std::string::npos);
}
