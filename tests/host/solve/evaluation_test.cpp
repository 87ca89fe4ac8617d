// Policy evaluation against an exact sparse solve of (I - gamma P_pi) V = r (Eigen), and
// the "no single-state change improves" optimality check by exact re-solves.
#include <Eigen/Sparse>
#include <Eigen/SparseLU>
#include <cmath>
#include <string>
#include <vector>

#include "mdptrack/model/model_params.hpp"
#include "small_model.hpp"
#include "solve/solver.hpp"
#include "solve/transition.hpp"

#include <CppUTest/TestHarness.h>

namespace model = mdptrack::model;
namespace solve = mdptrack::solve;

namespace {

// Exact V_pi for a policy: (I - gamma P_pi) V = r by sparse LU.
Eigen::VectorXd ExactValue(const solve::Transition& t, const std::vector<int8_t>& policy) {
  const model::ModelParams& p = t.params();
  const auto n = static_cast<Eigen::Index>(model::StatesPerSpeed(p));
  std::vector<Eigen::Triplet<double>> triplets;
  Eigen::VectorXd r(n);
  for (int32_t k = 0; k < p.heading_count; ++k) {
    for (int32_t iy = 0; iy < p.grid_vertices_y; ++iy) {
      for (int32_t ix = 0; ix < p.grid_vertices_x; ++ix) {
        const size_t s = model::StateIndex(p, ix, iy, k);
        const auto row = static_cast<Eigen::Index>(s);
        r[row] = t.Reward(ix, iy);
        triplets.emplace_back(row, row, 1.0);
        for (const solve::RowEntry& e : solve::TransitionRow(t, ix, iy, k, policy[s])) {
          triplets.emplace_back(row, static_cast<Eigen::Index>(e.state),
                                -t.discount() * e.probability);
        }
      }
    }
  }
  Eigen::SparseMatrix<double> a(n, n);
  a.setFromTriplets(triplets.begin(), triplets.end());
  Eigen::SparseLU<Eigen::SparseMatrix<double>> lu;
  lu.compute(a);
  CHECK(lu.info() == Eigen::Success);
  return lu.solve(r);
}

solve::SpeedSolution SolveSmall(int32_t speed_mm_s) {
  std::string error;
  auto s = solve::SolveSpeed(solve::testing::SmallParams(), speed_mm_s,
                             solve::testing::TestOptions(), &error);
  CHECK_TRUE_TEXT(s.has_value(), error.c_str());
  return *s;
}

}  // namespace

TEST_GROUP(PolicyEvaluation){};

TEST(PolicyEvaluation, FixedPointMatchesExactSparseSolve) {
  for (const int32_t speed_mm_s : {0, 4000, 11000}) {
    const solve::SpeedSolution sol = SolveSmall(speed_mm_s);
    const solve::Transition t(solve::testing::SmallParams(), speed_mm_s);
    const Eigen::VectorXd exact = ExactValue(t, sol.action);
    double worst_rel = 0.0;
    for (Eigen::Index i = 0; i < exact.size(); ++i) {
      const double ref = exact[i];
      worst_rel = std::max(worst_rel, std::abs(sol.value[static_cast<size_t>(i)] - ref) /
                                          std::max(1.0, std::abs(ref)));
    }
    // The bound: 1e-6 relative. The solver stops when the span of one sweep's change is below
    // 1e-12 * value scale, so its error is <= 9.5x that (~1e-11 relative); 1e-6 leaves
    // ample margin for the LU solve but catches any transition, padding or layout mismatch
    // between the solver's sweeps and TransitionRow(), which shows at the 1e-3 level.
    CHECK(worst_rel < 1e-6);
  }
}

TEST(PolicyEvaluation, NoSingleStateChangeImproves) {
  const int32_t speed_mm_s = 4000;
  const solve::SpeedSolution sol = SolveSmall(speed_mm_s);
  const model::ModelParams p = solve::testing::SmallParams();
  const solve::Transition t(p, speed_mm_s);
  const Eigen::VectorXd base = ExactValue(t, sol.action);
  // A spread of states (interior, near the target, edges); every other action there.
  const int32_t probes[][3] = {{5, 6, 3},  {4, 5, 0},   {6, 7, 12}, {0, 0, 5},
                               {10, 3, 8}, {5, 10, 15}, {7, 5, 9}};
  for (const auto& probe : probes) {
    const size_t s = model::StateIndex(p, probe[0], probe[1], probe[2]);
    for (int8_t a = -2; a <= 2; ++a) {
      if (a == sol.action[s]) continue;
      std::vector<int8_t> changed = sol.action;
      changed[s] = a;
      const Eigen::VectorXd v = ExactValue(t, changed);
      // Optimal policy: no state gains by more than solver/LU rounding (values ~ 6000 m,
      // LU residual ~1e-12 relative, tie tolerance 6e-7 m): 1e-6 m.
      CHECK((v - base).maxCoeff() < 1e-6);
    }
  }
}
