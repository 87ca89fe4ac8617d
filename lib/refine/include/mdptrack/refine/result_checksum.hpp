/// Checksums of refinement results, to compare two builds of lib/refine bit for bit (the MCU
/// against the host in the f405 benchmark, the committed bench cases against this commit's
/// lib/): FNV-1a (32-bit) over the result's words, each word fed low byte first, a 64-bit
/// word as its low then its high half. Fixed work per result: no loop depends on the input.
#pragma once
#include <cstdint>

#include "mdptrack/refine/corridor.hpp"
#include "mdptrack/refine/rollout.hpp"

namespace mdptrack::refine {

/// FNV-1a (32-bit) over 32-bit words, low byte first.
class Fnv1a {
 public:
  /// Feeds the four bytes of `word`, low byte first.
  void Mix(uint32_t word) {
    for (int b = 0; b < 4; ++b) {
      h_ ^= (word >> (8 * b)) & 0xffU;
      h_ *= 16777619U;
    }
  }
  /// Feeds a 64-bit word as its low then its high half.
  void Mix64(int64_t word) {
    const auto u = static_cast<uint64_t>(word);
    Mix(static_cast<uint32_t>(u & 0xffffffffU));
    Mix(static_cast<uint32_t>(u >> 32));
  }
  [[nodiscard]] uint32_t value() const { return h_; }

 private:
  uint32_t h_ = 2166136261U;
};

/// Corridor result: status, action and the Q words.
[[nodiscard]] inline uint32_t ResultChecksum(const CorridorResult& r) {
  Fnv1a h;
  h.Mix(static_cast<uint32_t>(r.status));
  h.Mix(static_cast<uint32_t>(r.action));
  for (const int32_t q : r.q_q16) h.Mix(static_cast<uint32_t>(q));
  return h.value();
}

/// Rollout result: status, action, lookup action, flags, speed index, start heading and the
/// per-action return sums.
[[nodiscard]] inline uint32_t RolloutChecksum(const RolloutResult& r) {
  Fnv1a h;
  h.Mix(static_cast<uint32_t>(r.status));
  h.Mix(static_cast<uint32_t>(r.action));
  h.Mix(static_cast<uint32_t>(r.lookup_action));
  h.Mix(r.flags);
  h.Mix(static_cast<uint32_t>(r.speed_index));
  h.Mix(static_cast<uint32_t>(r.start_heading));
  for (const int64_t s : r.return_sum) h.Mix64(s);
  return h.value();
}

}  // namespace mdptrack::refine
