#pragma once
/// What both refinement engines (the corridor, corridor.hpp, and the rollouts, rollout.hpp)
/// share: the coarse lookup they start from and fall back to, the flags on their results, and
/// the rule that picks the first action. Each engine has its own config, input, result and
/// status; only these are common to both.

#include <array>
#include <cstddef>
#include <cstdint>

#include "mdptrack/fixed/rounding.hpp"
#include "mdptrack/model/model_params.hpp"

namespace mdptrack::refine {

/// The coarse lookup a refinement starts from. Must return the table action in
/// [-(A-1)/2, (A-1)/2] for table speed index speed_index in [0, target_speed_count), coarse
/// vertex (ix, iy) in the grid and heading in [0, heading_count) (the engines clamp and wrap
/// the arguments before calling). Out-of-range returns are clamped and flagged. Must be a
/// function of its arguments for the duration of a decision: the rollouts memoise it
/// (lookup_memo.hpp) and call it again only for argument sets they have not kept.
using CoarseLookupFn = int32_t (*)(const void* context, int32_t speed_index, int32_t ix, int32_t iy,
                                   int32_t heading);

/// A lookup callback and its context (e.g. a lib/table view).
struct CoarseLookup {
  CoarseLookupFn fn = nullptr;
  const void* context = nullptr;
};

/// Flags on an engine's result; several may be set.
enum RefineFlag : uint8_t {
  kFlagNone = 0,
  kFlagSpeedClamped = 1U << 0,   ///< An input speed or acceleration was out of range: clamped.
  kFlagLookupClamped = 1U << 1,  ///< The lookup returned an out-of-range action: clamped.
};

/// Size of the per-action arrays of both engines' results (index a + (A-1)/2).
inline constexpr int32_t kMaxActionsRefine = model::kMaxActions;

/// Heading index k taken modulo m (m >= 1), in [0, m).
[[nodiscard]] constexpr int32_t WrapHeadingIndex(int32_t k, int32_t m) { return ((k % m) + m) % m; }

/// A lookup's returned action clamped into [-amax, amax]; sets kFlagLookupClamped in *flags
/// when it had to clamp.
[[nodiscard]] constexpr int32_t ClampLookupResult(int32_t a, int32_t amax, uint8_t* flags) {
  if (a < -amax || a > amax) *flags |= kFlagLookupClamped;
  return fixed::Clamp(a, -amax, amax);
}

/// The lookup action at (speed_index, ix, iy, heading wrapped mod m), clamped into
/// [-amax, amax]; sets kFlagLookupClamped in *flags when it had to clamp. lookup.fn != nullptr.
[[nodiscard]] inline int32_t ClampedLookupAction(const CoarseLookup& lookup, int32_t speed_index,
                                                 int32_t ix, int32_t iy, int32_t heading, int32_t m,
                                                 int32_t amax, uint8_t* flags) {
  return ClampLookupResult(
      lookup.fn(lookup.context, speed_index, ix, iy, WrapHeadingIndex(heading, m)), amax, flags);
}

/// value clamped into [lo, hi]; sets kFlagSpeedClamped in *flags when it had to clamp (the
/// speed and acceleration inputs of both engines).
[[nodiscard]] constexpr int32_t ClampFlagged(int32_t value, int32_t lo, int32_t hi,
                                             uint8_t* flags) {
  if (value >= lo && value <= hi) return value;
  *flags |= kFlagSpeedClamped;
  return fixed::Clamp(value, lo, hi);
}

/// The common start of both engines' Decide(): sets result->status to kNotInitialised before
/// a successful Init() or to kNoLookup without a lookup function (the action stays 0) and
/// returns false; true when the decision can go on. Result has a `status` of an engine's
/// status enum (CorridorStatus, RolloutStatus).
template <typename Result>
[[nodiscard]] constexpr bool ReadyToDecide(bool initialised, const CoarseLookup& lookup,
                                           Result* result) {
  using Status = decltype(result->status);
  if (!initialised) {
    result->status = Status::kNotInitialised;
    return false;
  }
  if (lookup.fn == nullptr) {
    result->status = Status::kNoLookup;
    return false;
  }
  return true;
}

/// The first action with the largest value, values[a + amax] for a in [-amax, amax]; ties keep
/// lookup_action, then prefer 0, +1, -1, +2, -2, ... The rule of both engines and of their
/// double references (any indexable container of comparable values).
template <typename Values>
[[nodiscard]] constexpr int32_t ArgmaxActionTiesToLookup(const Values& values, int32_t amax,
                                                         int32_t lookup_action) {
  const auto at = [&](int32_t a) { return values[static_cast<size_t>(a + amax)]; };
  int32_t best = lookup_action;
  for (int32_t mag = 0; mag <= amax; ++mag) {
    for (int32_t sign = 1; sign >= -1; sign -= 2) {
      const int32_t a = sign * mag;
      if (at(a) > at(best)) best = a;
      if (mag == 0) break;
    }
  }
  return best;
}

static_assert(ArgmaxActionTiesToLookup(std::array<int32_t, 5>{1, 3, 3, 3, 1}, 2, 1) == 1);
static_assert(ArgmaxActionTiesToLookup(std::array<int32_t, 5>{1, 3, 3, 3, 1}, 2, 2) == 0);
static_assert(ArgmaxActionTiesToLookup(std::array<int32_t, 5>{1, 3, 2, 3, 1}, 2, 0) == 1);
static_assert(WrapHeadingIndex(-1, 64) == 63 && WrapHeadingIndex(64, 64) == 0);

}  // namespace mdptrack::refine
