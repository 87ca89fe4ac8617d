#pragma once
/// The paper's transition model (Sec. III-A, eq. 1-3) and reward (eq. 4) in double precision.
///
/// One code path for everyone: the solver's sweeps, QValues() and TransitionRow() all use the
/// same Transition stencils and the same order of floating-point operations, so a Q-value
/// computed here is bit-identical to the one the solver compared.
///
/// Model (units: metres, seconds, radians):
/// - State (ix, iy, k) of model_params.hpp; vertex position x = (ix - (nx-1)/2) * cell, same
///   for y; heading theta_k = 2*pi*k/m.
/// - Action a (heading steps) gives phi = theta_k + a * 2*pi/m, heading index j = (k+a) mod m.
/// - Expected next position (x + dt*u*cos(phi) - dt*v, y + dt*u*sin(phi)). Since every state
///   sits on a vertex, the offset depends on j (and the target speed v) only: one stencil per
///   heading index j, the same at every vertex.
/// - Position spread, eq. (1)-(2): over the 4 vertices of the cell floor() selects, weight
///   proportional to 1 / (distance + epsilon), normalised.
///   Mirror rule: when the expected y lies exactly on a grid line (fraction exactly 0), floor()
///   would pick the cell above, which breaks the model's y -> -y mirror symmetry. There the
///   stencil is the average of the cell above and the cell below (6 vertices). This changes
///   nothing off grid lines and makes the model exactly mirror-symmetric. The stencils for
///   j > m/2 are built as exact mirror images of those for m - j, and sin/cos are evaluated
///   in the first quadrant and extended by symmetry, so mirroring is exact to the bit.
/// - Heading spread: the next heading is j with probability p, j-1 and j+1 (mod m) with
///   (1-p)/2 each. Position and heading spreads are independent (product distribution).
/// - Target speed constant (eq. 3): each speed is its own MDP.
/// - Grid edge: a stencil vertex outside the grid is replaced by the nearest edge vertex
///   (index clamp, i.e. the value function is extended beyond the grid by replication). The
///   probability mass stays in the grid; rows remain distributions. The solver implements
///   this as replicated padding so its inner loops are branch free.
/// - Reward r(s) = C_max - sqrt(x^2 + y^2) of the current state; V = r + gamma * sum T V.

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "mdptrack/model/model_params.hpp"

namespace mdptrack::solve {

/// Most vertices one heading's position stencil can touch (6 on a grid line, else 4).
inline constexpr int32_t kMaxStencilPoints = 6;

/// One vertex of a position stencil, relative to the current vertex.
struct StencilPoint {
  int32_t dx_cells;  ///< Vertex offset along x, in cells.
  int32_t dy_cells;  ///< Vertex offset along y, in cells.
  double weight;     ///< Probability of this vertex, in [0, 1].
};

/// The position spread for one next-heading index j. Unused points have weight 0 and
/// offset (0, 0) and sit after the used ones, so summing all kMaxStencilPoints is exact.
struct PositionStencil {
  int32_t point_count;
  std::array<StencilPoint, kMaxStencilPoints> points;
};

/// Everything one target speed's sweeps need, derived once from ModelParams.
class Transition {
 public:
  /// params must pass model::Validate(); target_speed_mm_s in [0, 100000].
  Transition(const model::ModelParams& params, int32_t target_speed_mm_s);

  [[nodiscard]] const model::ModelParams& params() const { return params_; }
  [[nodiscard]] int32_t target_speed_mm_s() const { return target_speed_mm_s_; }
  /// Stencil of next-heading index j in [0, heading_count).
  [[nodiscard]] const PositionStencil& stencil(int32_t heading_index) const {
    return stencils_[static_cast<size_t>(heading_index)];
  }
  /// Largest |dx_cells| or |dy_cells| over all stencils: the padding the solver needs.
  [[nodiscard]] int32_t reach_cells() const { return reach_cells_; }
  [[nodiscard]] double discount() const { return discount_; }          ///< gamma.
  [[nodiscard]] double heading_keep() const { return heading_keep_; }  ///< p.
  [[nodiscard]] double heading_side() const { return heading_side_; }  ///< (1-p)/2.
  /// r(s) = C_max - |q| in metres at vertex (ix, iy); no bounds check.
  [[nodiscard]] double Reward(int32_t ix, int32_t iy) const;

 private:
  model::ModelParams params_;
  int32_t target_speed_mm_s_;
  std::vector<PositionStencil> stencils_;
  int32_t reach_cells_ = 0;
  double discount_;
  double heading_keep_;
  double heading_side_;
};

/// W(x, y) = p * V(j) + (1-p)/2 * (V(j-1) + V(j+1)): the heading spread, applied first. The
/// solver and QValues() both use exactly this expression.
[[nodiscard]] inline double HeadingMix(double keep, double side, double v_keep, double v_minus,
                                       double v_plus) {
  return keep * v_keep + side * (v_minus + v_plus);
}

/// Q(s, a) for every action a = -(A-1)/2 .. +(A-1)/2 (q_out[a + (A-1)/2]) at state
/// (ix, iy, heading) from a value vector of StatesPerSpeed(params) entries laid out by
/// model::StateIndex. q_out must hold action_count entries. Same arithmetic as the solver.
/// Precondition: indices in range, spans sized; violations are clamped / ignored (no UB):
/// out-of-range indices are clamped into the grid, a short q_out receives what fits, a
/// short value span yields NaN in q_out.
void QValues(const Transition& transition, std::span<const double> value, int32_t ix, int32_t iy,
             int32_t heading, std::span<double> q_out);

/// Note: the solver computes only the y >= 0 half and mirrors V and the policy exactly;
/// QValues() at a mirrored state may differ from the mirrored Q by an ulp when the stencil
/// has 6 points (summation order), which no tie rule or table check should depend on.
///
/// Convenience overload: builds the Transition of (params, speed) first (~10 us).
void QValues(const model::ModelParams& params, int32_t target_speed_mm_s,
             std::span<const double> value, int32_t ix, int32_t iy, int32_t heading,
             std::span<double> q_out);

/// One nonzero entry of a transition row.
struct RowEntry {
  size_t state;        ///< Flat index (model::StateIndex) of the next state.
  double probability;  ///< T(s, a, s').
};

/// The full row T(s, a, .) with duplicate next states (from edge clamping) merged, sorted by
/// state index. For tests and exact solves; the solver never builds rows.
[[nodiscard]] std::vector<RowEntry> TransitionRow(const Transition& transition, int32_t ix,
                                                  int32_t iy, int32_t heading, int32_t action);

}  // namespace mdptrack::solve
