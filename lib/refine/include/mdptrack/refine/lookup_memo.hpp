#pragma once
/// The rollouts' memo of the coarse lookup within one decision (rollout.cpp): the samples and
/// first actions of a decision fly over the same cells at the same headings, so a lookup
/// answered once is kept and the lookup is called again only when its entry was displaced.
/// Exact for a lookup that is a function of its arguments (CoarseLookupFn's contract).

#include <array>
#include <cstdint>

#include "mdptrack/model/model_params.hpp"
#include "mdptrack/refine/coarse_lookup.hpp"

namespace mdptrack::refine {

/// A direct-mapped table of kLookupMemoSlots entries (1 KiB, on the deciding function's stack).
/// An entry is tag << 4 | (action + amax): the tag holds every argument but ix mod
/// kLookupMemoSlots, (ix >> kLookupMemoSlotBits) | iy << 2 | heading << 12 | speed << 20, below
/// 2^25 for every argument in range (ix, iy < 1024: model::kMaxGridVertices; heading < 256:
/// model::kMaxHeadings; speed < 32: model::kMaxTargetSpeeds); the slot is ix mod
/// kLookupMemoSlots XOR a hash of the tag, so slot and tag give every argument back and a hit
/// is the lookup's own answer. The empty entry's tag, 2^28 - 1, is no argument set's. Actions
/// are clamped into [-amax, amax] (amax <= 4: model::kMaxActions) before they are kept.
inline constexpr uint32_t kLookupMemoSlotBits = 8;
inline constexpr uint32_t kLookupMemoSlots = 1U << kLookupMemoSlotBits;
static_assert((model::kMaxGridVertices - 1) >> kLookupMemoSlotBits < 4 &&
                  model::kMaxGridVertices <= 1024 && model::kMaxHeadings <= 256 &&
                  model::kMaxTargetSpeeds <= 32 && model::kMaxActions <= 15,
              "the memo's tag fields");

class LookupMemo {
 public:
  LookupMemo() { entries_.fill(~0U); }

  /// The lookup action at (speed_index, ix, iy, heading), clamped into [-amax, amax] (setting
  /// kFlagLookupClamped in *flags when it had to clamp): kept, or looked up (and then kept).
  /// Arguments in the ranges above (the rollouts clamp and wrap them first).
  [[nodiscard]] int32_t Action(const CoarseLookup& lookup, uint32_t speed_index, int32_t ix,
                               int32_t iy, int32_t heading, int32_t amax, uint8_t* flags) {
    const uint32_t tag = speed_index << 20 | static_cast<uint32_t>(heading) << 12 |
                         static_cast<uint32_t>(iy) << 2 |
                         static_cast<uint32_t>(ix) >> kLookupMemoSlotBits;
    const uint32_t slot =
        ((tag * 0x9E3779B1U) >> (32U - kLookupMemoSlotBits) ^ static_cast<uint32_t>(ix)) &
        (kLookupMemoSlots - 1U);
    const uint32_t entry = entries_[slot];
    if (entry >> 4 == tag) return static_cast<int32_t>(entry & 15U) - amax;
    const int32_t action = ClampLookupResult(
        lookup.fn(lookup.context, static_cast<int32_t>(speed_index), ix, iy, heading), amax, flags);
    entries_[slot] = tag << 4 | static_cast<uint32_t>(action + amax);
    return action;
  }

 private:
  std::array<uint32_t, kLookupMemoSlots> entries_;
};

}  // namespace mdptrack::refine
