#include "reference/coarse_lookup.hpp"

#include <cmath>
#include <cstddef>

#include "mdptrack/refine/coarse_lookup.hpp"

namespace mdptrack::reference {

LookupCallback LookupFromPolicySet(const solve::PolicySet& set) {
  return [&set](int32_t speed_index, int32_t ix, int32_t iy, int32_t heading) -> int32_t {
    const auto& sol = set.speeds.at(static_cast<size_t>(speed_index));
    return sol.action.at(model::StateIndex(set.params, ix, iy, heading));
  };
}

int32_t NearestSpeedIndex(double speed_m_s, const model::ModelParams& params) {
  double best_gap = INFINITY;
  int32_t best = 0;
  for (int32_t i = 0; i < params.target_speed_count; ++i) {
    const double gap = std::fabs(speed_m_s - params.target_speed_mm_s[i] / 1000.0);
    if (gap < best_gap) {
      best_gap = gap;
      best = i;
    }
  }
  return best;
}

double ClampSpeed(double speed_m_s, int32_t max_speed_q16, uint8_t* flags) {
  const double max_m_s = max_speed_q16 / 65536.0;
  if (speed_m_s >= 0.0 && speed_m_s <= max_m_s) return speed_m_s;
  *flags |= refine::kFlagSpeedClamped;
  return speed_m_s > max_m_s ? max_m_s : 0.0;  // NaN clamps to 0.
}

}  // namespace mdptrack::reference
