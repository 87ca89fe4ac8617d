#pragma once
/// The double-precision reference of lib/refine's rollout refinement
/// (mdptrack/refine/rollout.hpp): the same rollouts of the lookup policy, the same noise
/// draws (the integer LCG and thresholds are part of the algorithm), in double: exact
/// positions, cos/sin of the exact heading, exact distances and gamma^t.

#include <cstdint>
#include <vector>

#include "mdptrack/model/model_params.hpp"
#include "mdptrack/refine/rollout.hpp"
#include "reference/coarse_lookup.hpp"

namespace mdptrack::reference {

/// The continuous start state.
struct RolloutReferenceInput {
  double x_m = 0.0;         ///< UAV x in the target frame, metres.
  double y_m = 0.0;         ///< UAV y, metres.
  double theta_rad = 0.0;   ///< UAV heading relative to the target course, any value.
  double speed_m_s = 0.0;   ///< Estimated continuous target speed, m/s (clamped).
  double accel_m_s2 = 0.0;  ///< Estimated acceleration, m/s^2 (clamped to +-10).
  /// The estimate's covariance per axis (P00 m^2, P01 m^2/s, P11 m^2/s^2): the start states
  /// are drawn from it as lib/refine draws them (refine::RolloutStartSeed); zero: the point.
  double pos_var_m2 = 0.0;
  double pos_vel_cov_m2_s = 0.0;
  double vel_var_m2_s2 = 0.0;
};

/// The same input the fixed-point rollout sees, converted exactly.
[[nodiscard]] RolloutReferenceInput FromFixed(const refine::RolloutInput& input);

struct RolloutReferenceResult {
  int32_t action = 0;
  int32_t lookup_action = 0;
  refine::RolloutStatus status = refine::RolloutStatus::kNotInitialised;
  int32_t speed_index = 0;
  int32_t start_heading = 0;
  std::vector<double> return_m;  ///< Summed return per first action, metres (kOk only).
  /// Smallest distance, over every lookup of every rollout, of a rollout position to a
  /// nearest-vertex rounding boundary (half a cell between vertices), metres: where it is
  /// below the fixed-point position error the two can take different lookups and diverge.
  double min_boundary_margin_m = 1e300;
};

/// One decision; kBadModel / kBadConfig when refine::RolloutRefiner::Init() would refuse.
[[nodiscard]] RolloutReferenceResult RolloutReference(const model::ModelParams& params,
                                                      const refine::RolloutConfig& config,
                                                      const RolloutReferenceInput& input,
                                                      const LookupCallback& lookup);

}  // namespace mdptrack::reference
