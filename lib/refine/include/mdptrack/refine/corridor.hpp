#pragma once
/// The corridor refinement (paper Sec. III-B, Fig. 5) in fixed point: a fine-grid MDP on a
/// time-layered corridor around the path the coarse lookup policy predicts, solved by one
/// exact backward sweep, returning the first action. See lib/refine/README.md for the
/// algorithm, the arena layout and the error bound.
///
/// Use:
///   static mdptrack::refine::StaticCorridorRefiner<> refiner;            // arena in .bss
///   refiner.Init(params, mdptrack::refine::DefaultCorridorConfig(params));
///   CorridorResult r = refiner.Decide(input, {&MyLookup, &my_table});
///
/// Q formats: positions and values in metres Q16.16 (_q16), speeds in m/s Q16.16,
/// probabilities and stencil weights in Q2.30 (_q30), positions inside the corridor in fine
/// cells Q30 (int64). No heap, no float; every loop is bounded by the compile-time shape.

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "mdptrack/model/model_params.hpp"
#include "mdptrack/refine/coarse_lookup.hpp"

namespace mdptrack::refine {

/// Why the corridor did not (fully) run. On anything but kOk the result's action is the lookup
/// action (the defined fallback), or 0 if even the lookup was impossible.
enum class CorridorStatus : uint8_t {
  kOk = 0,
  kNotInitialised,   ///< Decide() before a successful Init().
  kBadModel,         ///< ModelParams invalid or outside what the fixed-point ranges allow.
  kBadConfig,        ///< CorridorConfig out of range.
  kNoLookup,         ///< CoarseLookup without a function: action 0.
  kOutsideGrid,      ///< Start outside the coarse grid: lookup action at the clamped vertex.
  kBudgetExhausted,  ///< max_layer_backups smaller than the corridor needs: lookup action.
  /// The (clamped) target speed is above CorridorConfig::refine_max_speed_q16: lookup action,
  /// by design (the corridor is too short for the relative motion there; see README.md).
  kSpeedGated,
};

/// Run-time settings; DefaultCorridorConfig() gives the documented defaults.
struct CorridorConfig {
  int32_t fine_cell_mm = 3000;  ///< Fine cell width (Table I: 3 m); 500..cell_mm.
  /// Extra value of goal states (last layer, inside the corridor), metres Q16: the paper's
  /// "large reward". Every state's exit value (leaving the corridor, or reaching the goal
  /// layer) is r / (1 - gamma); goal states get this on top, so it is also the penalty for
  /// leaving the corridor early.
  int32_t goal_reward_q16 = 0;
  /// Work cap, in corridor layers backed up (each costs a fixed, known amount). If the
  /// corridor needs more, Decide() returns the lookup action with kBudgetExhausted.
  int32_t max_layer_backups = 0;
  /// Speeds above this (m/s Q16) are clamped; DefaultCorridorConfig: max(u, fastest table speed).
  int32_t max_speed_q16 = 0;
  /// Speed gate, m/s Q16: above this (clamped) target speed Decide() returns the lookup
  /// action with kSpeedGated, without refining. 0 = no gate (refine at every speed).
  /// DefaultCorridorConfig: u / 2 (6 m/s for Table I), the closed-loop optimum (README.md).
  int32_t refine_max_speed_q16 = 0;
};

/// One decision's input: the continuous target-frame state. The table speed of the lookups is
/// frame::NearestSpeedIndex of the (clamped) speed, lib/frame's one rule.
struct CorridorInput {
  int32_t x_q16 = 0;          ///< UAV x in the target frame (target at origin, moving +x), m.
  int32_t y_q16 = 0;          ///< UAV y, m.
  int32_t heading_index = 0;  ///< Heading index; any value, wrapped mod heading_count.
  int32_t speed_q16 = 0;      ///< Estimated continuous target speed, m/s (clamped).
};

/// One decision's output.
struct CorridorResult {
  int32_t action = 0;         ///< Chosen heading change, in [-(A-1)/2, (A-1)/2].
  int32_t lookup_action = 0;  ///< The coarse lookup action at the start state.
  CorridorStatus status = CorridorStatus::kNotInitialised;
  uint8_t flags = kFlagNone;
  int32_t speed_index = 0;  ///< Nearest table speed used for the lookup.
  int32_t layers_done = 0;  ///< Corridor layers backed up.
  /// Fine-grid Q(s0, a) in metres Q16 for a = -(A-1)/2.. at index a + (A-1)/2; valid when
  /// status == kOk.
  std::array<int32_t, kMaxActionsRefine> q_q16{};
};

/// The corridor of the last decision (for tests and diagnostics).
struct CorridorView {
  int32_t horizon_steps = 0;
  std::span<const int32_t> center_x;  ///< Fine vertex of layer t's window centre (t = 0..H).
  std::span<const int32_t> center_y;
  std::span<const int32_t> heading;  ///< Predicted heading index of layer t (unwrapped).
  std::span<const int32_t> action;   ///< Lookup action of layer t (t = 0..H-1).
};

/// The compile-time corridor shape.
struct CorridorShape {
  int32_t horizon_steps;       ///< H >= 1: layers 1..H, layer H is the goal layer.
  int32_t half_width_cells;    ///< Window of (2w+1)^2 fine vertices per layer.
  int32_t half_band_headings;  ///< Band of 2b+1 headings per layer.
  int32_t max_action_steps;    ///< Largest |a| supported, (A-1)/2.
};

/// Per-heading stencil of the current decision's speed: displacement and 4 weights.
struct HeadingStencil {
  int64_t dx_q30 = 0;  ///< Expected displacement along x, fine cells Q30.
  int64_t dy_q30 = 0;
  int32_t floor_x = 0;  ///< floor of the displacement, cells.
  int32_t floor_y = 0;
  std::array<int32_t, 4> w_q30{};  ///< Weights of (0,0), (1,0), (0,1), (1,1); sum 2^30.
};

/// The arena as spans; StaticCorridorRefiner owns the storage.
struct CorridorArenaView {
  std::span<int32_t> value;     ///< V of one layer: band * cells.
  std::span<int32_t> blur;      ///< Heading-blurred next-layer V: (band + 2) * padded cells.
  std::span<int32_t> spread;    ///< Position-spread per intended heading: (band + 2A) * cells.
  std::span<int32_t> reward;    ///< r of one layer's window: cells.
  std::span<int32_t> tail;      ///< Exit value r / (1 - gamma) of the next layer: cells.
  std::span<int32_t> center_x;  ///< H + 1.
  std::span<int32_t> center_y;  ///< H + 1.
  std::span<int32_t> heading;   ///< H + 1.
  std::span<int32_t> action;    ///< H + 1.
  std::span<HeadingStencil> stencil;  ///< kMaxHeadings.
  std::span<uint8_t> stencil_valid;   ///< kMaxHeadings.
};

/// Stencil weights of eq. (1) for a point at fraction (fx, fy) of a cell (Q30, in [0, 2^30))
/// with epsilon eps_q30 (cells Q30, >= 1): weights of corners (0,0), (1,0), (0,1), (1,1) in
/// Q30, summing to exactly 2^30 (the rounding remainder goes to the largest weight; ties to
/// the lowest corner index). Absolute error of each weight against eq. (1) <= 2^-27.
[[nodiscard]] std::array<int32_t, 4> StencilWeightsQ30(int64_t fx_q30, int64_t fy_q30,
                                                       int64_t eps_q30);

/// The corridor engine over a caller-provided arena. Not thread-safe; one per Tracker.
class CorridorRefiner {
 public:
  CorridorRefiner(const CorridorShape& shape, const CorridorArenaView& arena)
      : shape_(shape), arena_(arena) {}

  /// Validates and stores the model and config. kBadModel if model::Validate fails, the
  /// headings do not divide 256, (A-1)/2 exceeds the shape, or values could overflow Q16
  /// (C_max + reach) / (1 - gamma) >= 30000 m; kBadConfig for a bad config.
  [[nodiscard]] CorridorStatus Init(const model::ModelParams& params, const CorridorConfig& config);

  /// One decision. Always returns a defined action (see CorridorStatus). Bounded time: at most
  /// H lookups, H - 1 layer backups of (2b+1)(2w+1)^2 states, 1 + 2A + H*(2b+2A+1) stencils.
  [[nodiscard]] CorridorResult Decide(const CorridorInput& input, const CoarseLookup& lookup);

  /// The corridor of the last Decide() (centres, headings, lookup actions).
  [[nodiscard]] CorridorView corridor() const;

  [[nodiscard]] const CorridorShape& shape() const { return shape_; }
  /// The config in use after a successful Init() (max_speed_q16 0 replaced by its default).
  [[nodiscard]] const CorridorConfig& config() const { return config_; }

 private:
  const HeadingStencil& Stencil(int32_t heading);
  void RewardLayer(int32_t t);
  void TailFromReward();
  void BlurLayer();
  void BackupLayer(int32_t t);

  CorridorShape shape_;
  CorridorArenaView arena_;
  bool initialised_ = false;
  model::ModelParams params_{};
  CorridorConfig config_{};
  int64_t u_step_um_ = 0;                ///< UAV travel per step, micrometres.
  int64_t fine_um_ = 0;                  ///< Fine cell, micrometres.
  int64_t eps_q30_ = 0;                  ///< Epsilon in fine cells Q30.
  int64_t keep_q30_ = 0;                 ///< p.
  int64_t side_q30_ = 0;                 ///< (1 - p) / 2; keep + 2 side = 2^30 exactly.
  int64_t discount_q30_ = 0;             ///< gamma.
  int64_t c_max_q16_ = 0;                ///< C_max, metres Q16.
  int64_t inv_one_minus_gamma_q30_ = 0;  ///< 1 / (1 - gamma) in Q30.
  int64_t fine_m_q16_ = 0;  ///< Fine cell, metres Q16 (exact for whole millimetres * 2^16 / 1000).
  int64_t v_step_um_q16_ = 0;  ///< This decision's target travel per step, um Q16.
};

/// Arena bytes for a shape (what StaticCorridorRefiner reserves).
[[nodiscard]] constexpr size_t CorridorArenaBytes(const CorridorShape& s) {
  const auto width = static_cast<size_t>(2 * s.half_width_cells + 1);
  const auto band = static_cast<size_t>(2 * s.half_band_headings + 1);
  const size_t cells = width * width;
  const size_t padded = (width + 2) * (width + 2);
  const auto actions = static_cast<size_t>(2 * s.max_action_steps);
  const auto layers = static_cast<size_t>(s.horizon_steps + 1);
  return sizeof(int32_t) *
             (cells * (band + (band + actions) + 2) + padded * (band + 2) + 4 * layers) +
         (sizeof(HeadingStencil) + 1) * static_cast<size_t>(model::kMaxHeadings);
}

/// Default corridor: H = 8 steps, 11 x 11 fine vertices (+-15 m), 9 headings (+-22.5 deg).
inline constexpr CorridorShape kDefaultCorridorShape{8, 5, 4, 2};

/// A CorridorRefiner with its arena as members: put it in static storage.
template <int32_t kHorizonSteps = kDefaultCorridorShape.horizon_steps,
          int32_t kHalfWidthCells = kDefaultCorridorShape.half_width_cells,
          int32_t kHalfBandHeadings = kDefaultCorridorShape.half_band_headings,
          int32_t kMaxActionSteps = kDefaultCorridorShape.max_action_steps>
class StaticCorridorRefiner {
 public:
  static_assert(kHorizonSteps >= 1 && kHorizonSteps <= 64, "horizon 1..64 steps");
  static_assert(kHalfWidthCells >= 1 && kHalfWidthCells <= 32, "half width 1..32 cells");
  static_assert(kHalfBandHeadings >= 1 && kHalfBandHeadings <= 32, "half band 1..32");
  static_assert(kMaxActionSteps >= 0 && 2 * kMaxActionSteps + 1 <= model::kMaxActions);
  static constexpr CorridorShape kShape{kHorizonSteps, kHalfWidthCells, kHalfBandHeadings,
                                        kMaxActionSteps};
  static constexpr size_t kCells =
      static_cast<size_t>(2 * kHalfWidthCells + 1) * static_cast<size_t>(2 * kHalfWidthCells + 1);
  static constexpr size_t kBand = static_cast<size_t>(2 * kHalfBandHeadings + 1);
  static constexpr size_t kLayers = static_cast<size_t>(kHorizonSteps + 1);
  static constexpr size_t kArenaBytes = CorridorArenaBytes(kShape);

  StaticCorridorRefiner()
      : refiner_(kShape,
                 CorridorArenaView{value_, blur_, spread_, reward_, tail_, center_x_, center_y_,
                                   heading_, action_, stencil_, stencil_valid_}) {}
  StaticCorridorRefiner(const StaticCorridorRefiner&) = delete;
  StaticCorridorRefiner& operator=(const StaticCorridorRefiner&) = delete;

  [[nodiscard]] CorridorStatus Init(const model::ModelParams& params,
                                    const CorridorConfig& config) {
    return refiner_.Init(params, config);
  }
  [[nodiscard]] CorridorResult Decide(const CorridorInput& input, const CoarseLookup& lookup) {
    return refiner_.Decide(input, lookup);
  }
  [[nodiscard]] CorridorView corridor() const { return refiner_.corridor(); }

 private:
  std::array<int32_t, kBand * kCells> value_{};
  static constexpr size_t kPaddedCells =
      static_cast<size_t>(2 * kHalfWidthCells + 3) * static_cast<size_t>(2 * kHalfWidthCells + 3);
  std::array<int32_t, (kBand + 2) * kPaddedCells> blur_{};
  std::array<int32_t, (kBand + 2 * static_cast<size_t>(kMaxActionSteps)) * kCells> spread_{};
  std::array<int32_t, kCells> reward_{};
  std::array<int32_t, kCells> tail_{};
  std::array<int32_t, kLayers> center_x_{};
  std::array<int32_t, kLayers> center_y_{};
  std::array<int32_t, kLayers> heading_{};
  std::array<int32_t, kLayers> action_{};
  std::array<HeadingStencil, model::kMaxHeadings> stencil_{};
  std::array<uint8_t, model::kMaxHeadings> stencil_valid_{};
  CorridorRefiner refiner_;
};

/// The documented defaults for a model: 3 m cells, goal reward 10 * C_max (3000 m for
/// Table I; see README.md for why it must be large), no work cap beyond the corridor, speed
/// clamp max(u, fastest table speed), speed gate u / 2.
[[nodiscard]] CorridorConfig DefaultCorridorConfig(const model::ModelParams& params);

}  // namespace mdptrack::refine
