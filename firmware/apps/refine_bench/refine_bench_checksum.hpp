// Checksums of refinement results, shared by refine_bench (MCU), the case generators
// (refine_bench_gen, rollout_bench_gen) and the host tests that check the committed cases:
// FNV-1a over the result's words, each word fed low byte first.
#pragma once
#include <cstdint>

#include "mdptrack/refine/corridor.hpp"
#include "mdptrack/refine/rollout.hpp"

namespace refine_bench {

/// FNV-1a (32-bit) over 32-bit words, low byte first.
class Fnv1a {
 public:
  void Mix(std::uint32_t v) {
    for (int b = 0; b < 4; ++b) {
      h_ ^= (v >> (8 * b)) & 0xffU;
      h_ *= 16777619U;
    }
  }
  /// A 64-bit word as its low then its high half.
  void Mix64(std::int64_t s) {
    const auto u = static_cast<std::uint64_t>(s);
    Mix(static_cast<std::uint32_t>(u & 0xffffffffU));
    Mix(static_cast<std::uint32_t>(u >> 32));
  }
  [[nodiscard]] std::uint32_t value() const { return h_; }

 private:
  std::uint32_t h_ = 2166136261U;
};

/// Corridor result: status, action and the Q words.
[[nodiscard]] inline std::uint32_t ResultChecksum(const mdptrack::refine::CorridorResult& r) {
  Fnv1a h;
  h.Mix(static_cast<std::uint32_t>(r.status));
  h.Mix(static_cast<std::uint32_t>(r.action));
  for (const std::int32_t q : r.q_q16) h.Mix(static_cast<std::uint32_t>(q));
  return h.value();
}

/// Rollout result: status, action, lookup action, flags, speed index, start heading and the
/// per-action return sums.
[[nodiscard]] inline std::uint32_t RolloutChecksum(const mdptrack::refine::RolloutResult& r) {
  Fnv1a h;
  h.Mix(static_cast<std::uint32_t>(r.status));
  h.Mix(static_cast<std::uint32_t>(r.action));
  h.Mix(static_cast<std::uint32_t>(r.lookup_action));
  h.Mix(r.flags);
  h.Mix(static_cast<std::uint32_t>(r.speed_index));
  h.Mix(static_cast<std::uint32_t>(r.start_heading));
  for (const std::int64_t s : r.return_sum) h.Mix64(s);
  return h.value();
}

}  // namespace refine_bench
