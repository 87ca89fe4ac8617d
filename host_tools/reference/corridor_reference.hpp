#pragma once
/// The double-precision reference of lib/refine's corridor (paper Sec. III-B, Fig. 5).
///
/// Exactly the algorithm of mdptrack/refine/corridor.hpp, in double, with a run-time corridor
/// shape and std::vector storage: roll the coarse lookup policy H steps forward, build the
/// time-layered fine-grid corridor around the predicted path, solve it by one backward sweep
/// at the estimated continuous target speed, and return the first action. The fixed-point
/// library is tested against this (tests/host/refine); the Tracker's host pipeline and the
/// simulator can call it directly.

#include <array>
#include <cstdint>
#include <functional>
#include <vector>

#include "mdptrack/model/model_params.hpp"
#include "mdptrack/refine/corridor.hpp"
#include "reference/coarse_lookup.hpp"

namespace mdptrack::reference {

/// The continuous start state.
struct CorridorReferenceInput {
  double x_m = 0.0;           ///< UAV x in the target frame, metres.
  double y_m = 0.0;           ///< UAV y, metres.
  int32_t heading_index = 0;  ///< Any value; wrapped mod heading_count.
  double speed_m_s = 0.0;     ///< Estimated continuous target speed, m/s (clamped).
};

/// The same input the fixed-point refiner sees, converted exactly.
[[nodiscard]] CorridorReferenceInput FromFixed(const refine::CorridorInput& input);

/// An optional terminal value, metres: V(x_m, y_m, heading_index, speed_m_s) at a
/// target-frame position (any, also outside the corridor), a heading index (the layer's heading in
/// [0, m) plus an offset of at most b + 1: wrap it yourself) and the decision's clamped continuous
/// speed. A study hook: when given, it replaces the exit value r / (1 - gamma) everywhere (goal
/// layer, window ring, off-band headings); the goal reward is still added on the goal layer's band.
/// lib/refine has no such hook (a coarse value function does not fit in flash; see
/// lib/refine/README.md).
using TerminalValueFn =
    std::function<double(double x_m, double y_m, int32_t heading_index, double speed_m_s)>;

/// Everything one decision computed.
struct CorridorReferenceResult {
  int32_t action = 0;         ///< Chosen action (lookup action on any fallback).
  int32_t lookup_action = 0;  ///< Coarse lookup action at the start state.
  refine::CorridorStatus status = refine::CorridorStatus::kNotInitialised;
  uint8_t flags = refine::kFlagNone;
  int32_t speed_index = 0;
  int32_t layers_done = 0;
  std::vector<double> q_m;  ///< Fine-grid Q(s0, a), metres, index a + (A-1)/2 (kOk only).
  std::vector<int32_t> center_x, center_y, heading, path_action;  ///< The corridor, t = 0..H.
};

/// One decision. Same statuses and fallbacks as refine::CorridorRefiner::Decide(); kBadModel /
/// kBadConfig when refine::CorridorRefiner::Init() would refuse (params, config, shape). `terminal`
/// (may be null) is the study hook above; without it the result is exactly the algorithm of
/// lib/refine.
[[nodiscard]] CorridorReferenceResult CorridorReference(const model::ModelParams& params,
                                                        const refine::CorridorConfig& config,
                                                        const refine::CorridorShape& shape,
                                                        const CorridorReferenceInput& input,
                                                        const LookupCallback& lookup,
                                                        const TerminalValueFn* terminal = nullptr);

/// Convenience: only the first action (the lookup action on any fallback).
[[nodiscard]] int32_t CorridorFirstAction(const model::ModelParams& params,
                                          const refine::CorridorConfig& config,
                                          const refine::CorridorShape& shape,
                                          const CorridorReferenceInput& input,
                                          const LookupCallback& lookup);

/// Stencil weights of eq. (1) for fraction (fx, fy) of a cell with epsilon eps (cells):
/// corners (0,0), (1,0), (0,1), (1,1).
[[nodiscard]] std::array<double, 4> StencilWeights(double fx, double fy, double eps);

}  // namespace mdptrack::reference
