#pragma once
/// The rollouts' memo of the coarse lookup within one decision (rollout.cpp): the samples and
/// first actions of a decision fly over the same cells at the same headings, so a lookup
/// answered once is kept and the lookup is called again only when its entry was displaced.
/// Exact for a lookup that is a function of its arguments (CoarseLookupFn's contract).

#include <array>
#include <cstdint>

#include "mdptrack/refine/coarse_lookup.hpp"

namespace mdptrack::refine {

/// A direct-mapped table of kLookupMemoSlots 16-bit entries (1 KiB, on the deciding function's
/// stack). An argument set is numbered state = ((speed * grid_y + iy) * grid_x + ix) * headings +
/// heading, one number per set; its slot is state mod kLookupMemoSlots XOR a hash of its tag,
/// state / kLookupMemoSlots, so slot and tag give the state back and a hit is the lookup's own
/// answer. An entry is tag << 3 | (action + amax). So the memo serves models with at most
/// kLookupMemoMaxStates argument sets (tags below 2^13 - 1; the empty entry's tag, 2^13 - 1, is
/// none of them; Table I has 2.9 M, the default set 3.6 M) and at most 7 actions (amax <= 3); for
/// any other model every lookup goes to the lookup.
inline constexpr uint32_t kLookupMemoSlotBits = 9;
inline constexpr uint32_t kLookupMemoSlots = 1U << kLookupMemoSlotBits;
inline constexpr uint32_t kLookupMemoMaxStates = ((1U << 13) - 1U) << kLookupMemoSlotBits;
inline constexpr int32_t kLookupMemoMaxAmax = 3;

class LookupMemo {
 public:
  /// For lookups of a model with these dimensions (each >= 1) and amax.
  LookupMemo(int32_t grid_x, int32_t grid_y, int32_t headings, int32_t speeds, int32_t amax)
      : grid_x_(static_cast<uint32_t>(grid_x)),
        grid_y_(static_cast<uint32_t>(grid_y)),
        headings_(static_cast<uint32_t>(headings)),
        enabled_(amax >= 0 && amax <= kLookupMemoMaxAmax &&
                 uint64_t{static_cast<uint32_t>(speeds)} * static_cast<uint32_t>(grid_y) *
                         static_cast<uint32_t>(grid_x) * static_cast<uint32_t>(headings) <=
                     kLookupMemoMaxStates) {
    entries_.fill(0xFFFFU);
  }

  /// The slot of an argument set's number (see kLookupMemoSlotBits).
  [[nodiscard]] static constexpr uint32_t Slot(uint32_t state) {
    const uint32_t tag = state >> kLookupMemoSlotBits;
    return ((tag * 0x9E3779B1U) >> (32U - kLookupMemoSlotBits) ^ state) & (kLookupMemoSlots - 1U);
  }

  /// Whether the memo keeps answers (else Action always calls the lookup).
  [[nodiscard]] bool enabled() const { return enabled_; }

  /// The lookup action at (speed_index, ix, iy, heading), clamped into [-amax, amax] (setting
  /// kFlagLookupClamped in *flags when it had to clamp): kept, or looked up (and then kept).
  /// Arguments within the model's dimensions (the rollouts clamp and wrap them first).
  [[nodiscard]] int32_t Action(const CoarseLookup& lookup, int32_t speed_index, int32_t ix,
                               int32_t iy, int32_t heading, int32_t amax, uint8_t* flags) {
    if (!enabled_) {
      return ClampLookupResult(lookup.fn(lookup.context, speed_index, ix, iy, heading), amax,
                               flags);
    }
    const uint32_t state =
        (static_cast<uint32_t>(ix) +
         grid_x_ * (static_cast<uint32_t>(iy) + grid_y_ * static_cast<uint32_t>(speed_index))) *
            headings_ +
        static_cast<uint32_t>(heading);
    const uint32_t tag = state >> kLookupMemoSlotBits;
    const uint32_t slot = Slot(state);
    const uint32_t entry = entries_[slot];
    if (entry >> 3 == tag) return static_cast<int32_t>(entry & 7U) - amax;
    const int32_t action =
        ClampLookupResult(lookup.fn(lookup.context, speed_index, ix, iy, heading), amax, flags);
    entries_[slot] = static_cast<uint16_t>(tag << 3 | static_cast<uint32_t>(action + amax));
    return action;
  }

 private:
  uint32_t grid_x_;
  uint32_t grid_y_;
  uint32_t headings_;
  bool enabled_;
  std::array<uint16_t, kLookupMemoSlots> entries_;
};

}  // namespace mdptrack::refine
