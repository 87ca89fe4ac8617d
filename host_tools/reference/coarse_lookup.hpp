#pragma once
/// What the double references of both refinement engines share (the twin of
/// lib/refine/coarse_lookup.hpp): the coarse lookup callback and the nearest table speed,
/// lib/frame's one rule in double.

#include <cstdint>
#include <functional>

#include "mdptrack/model/model_params.hpp"
#include "solve/policy_file.hpp"

namespace mdptrack::reference {

/// Coarse lookup: action for (table speed index, coarse ix, iy, heading index); arguments are
/// in range when called.
using LookupCallback =
    std::function<int32_t(int32_t speed_index, int32_t ix, int32_t iy, int32_t heading)>;

/// A lookup over a solved policy set (nearest vertex, the given speed index). `set` must
/// outlive the callback.
[[nodiscard]] LookupCallback LookupFromPolicySet(const solve::PolicySet& set);

/// The index of the table speed nearest speed_m_s; a tie goes to the slower speed (the double
/// twin of frame::NearestSpeedIndex). 0 for an empty table.
[[nodiscard]] int32_t NearestSpeedIndex(double speed_m_s, const model::ModelParams& params);

/// speed_m_s clamped into [0, max_speed_q16 / 2^16] (NaN gives 0), as both engines clamp
/// their speed input; sets refine::kFlagSpeedClamped in *flags when it had to clamp.
[[nodiscard]] double ClampSpeed(double speed_m_s, int32_t max_speed_q16, uint8_t* flags);

}  // namespace mdptrack::reference
