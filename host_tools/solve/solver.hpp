#pragma once
/// Modified policy iteration (eq. 9-10) for the grid MDP of transition.hpp.
///
/// Per target speed: start from V = 0 and the all-straight policy (a = 0), then repeat
///   improvement: greedy action per state (tie rule below), then
///   evaluation: Jacobi sweeps V <- r + gamma * T_pi V, warm-started from the previous V,
///               at most max_sweeps_per_evaluation per improvement,
///               ending with the MacQueen extrapolation: with d = V_new - V_old of the
///               last sweep, V_pi lies in V_new + gamma/(1-gamma) [min d, max d], so V is
///               shifted by the constant gamma/(1-gamma) (min d + max d)/2,
/// until the improvement changes no action AND the last evaluation converged (span
/// max d - min d below evaluation_tolerance, so |V - V_pi| <= gamma/(1-gamma) * span / 2;
/// a constant offset does not change any greedy choice).
///
/// Tie rule (deterministic): with best = max_a Q(s, a) and tol = tie_tolerance, the current
/// action is kept if Q(s, current) >= best - tol; otherwise the new action is chosen among
/// {a : Q(s, a) >= best - tol}, preferring smaller |a|, then positive a (left turn).
///
/// Mirror symmetry is exact: only states with y > 0, and y = 0 with heading index
/// 0..m/2, are computed; state (x, -y, -theta) receives the value of (x, y, theta) and the
/// action -a. The self-mirror states (y = 0, theta = 0 or pi) cannot satisfy a = -a unless
/// a = 0; there a tie between +a and -a goes to +a (the "positive" preference above), which
/// is the one place where the policy is not mirror-symmetric. V is exactly symmetric
/// everywhere.

#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "mdptrack/model/model_params.hpp"
#include "solve/policy_file.hpp"

namespace mdptrack::solve {

struct SolveOptions {
  /// Worker threads; 0 = std::thread::hardware_concurrency(). SolveAll spreads speeds over
  /// them; SolveSpeed splits each sweep over headings.
  int32_t threads = 0;
  /// Bound on Jacobi sweeps per evaluation (>= 1); 20 measured fastest on Table I.
  int32_t max_sweeps_per_evaluation = 20;
  int32_t max_improvement_steps = 500;
  /// Convergence of an evaluation: span of V_new - V_old over one sweep, relative to
  /// value_scale = max|r| / (1 - gamma). 1e-12 * 6000 m = 6e-9 m for Table I, so the value
  /// error is <= 9.5 * 6e-9 m = 6e-8 m.
  double evaluation_tolerance_rel = 1e-12;
  /// Tie tolerance of the improvement, relative to value_scale (Table I: 6e-7 m).
  double tie_tolerance_rel = 1e-10;
  /// Called after each completed speed with (speeds done, speeds total); serialised by the
  /// solver (never called concurrently). May be empty.
  std::function<void(int32_t, int32_t)> progress;
};

/// Solves one target speed. nullopt (+ *error) if params are invalid or the iteration did
/// not converge within max_improvement_steps.
[[nodiscard]] std::optional<SpeedSolution> SolveSpeed(const model::ModelParams& params,
                                                      int32_t target_speed_mm_s,
                                                      const SolveOptions& options,
                                                      std::string* error);

/// Solves every speed of params.target_speed_mm_s (speeds in parallel).
[[nodiscard]] std::optional<PolicySet> SolveAll(const model::ModelParams& params,
                                                const SolveOptions& options, std::string* error);

/// What SolveAll will hold in memory at its peak, in bytes, for `threads` workers (0 = all
/// cores), computed from the model alone before anything is allocated: per speed being solved
/// its value, policy and padded heading-mixed planes; per solved speed its actions and values
/// (kept until the file is written); the serialised policy file; and a fixed allowance for the
/// process. An over-estimate by design, so a refused model would truly not fit. params must
/// pass model::Validate().
[[nodiscard]] uint64_t EstimateSolveMemoryBytes(const model::ModelParams& params, int32_t threads);

/// max_s |max_a Q(s, a) - V(s)| for a value vector (metres); QValues() per state.
[[nodiscard]] double BellmanResidual(const model::ModelParams& params, int32_t target_speed_mm_s,
                                     const std::vector<double>& value);

}  // namespace mdptrack::solve
