// The checksum of one rollout result, shared by refine_bench (MCU), rollout_bench_gen and the
// host test that checks the committed rollout cases: FNV-1a over status, action, lookup
// action, flags, speed index, start heading and the per-action return sums (low word first).
#pragma once
#include <cstdint>

#include "mdptrack/refine/rollout.hpp"

namespace refine_bench {

[[nodiscard]] inline std::uint32_t RolloutChecksum(const mdptrack::refine::RolloutResult& r) {
  std::uint32_t h = 2166136261U;
  const auto mix = [&h](std::uint32_t v) {
    for (int b = 0; b < 4; ++b) {
      h ^= (v >> (8 * b)) & 0xffU;
      h *= 16777619U;
    }
  };
  mix(static_cast<std::uint32_t>(r.status));
  mix(static_cast<std::uint32_t>(r.action));
  mix(static_cast<std::uint32_t>(r.lookup_action));
  mix(r.flags);
  mix(static_cast<std::uint32_t>(r.speed_index));
  mix(static_cast<std::uint32_t>(r.start_heading));
  for (const std::int64_t s : r.return_sum) {
    const auto u = static_cast<std::uint64_t>(s);
    mix(static_cast<std::uint32_t>(u & 0xffffffffU));
    mix(static_cast<std::uint32_t>(u >> 32));
  }
  return h;
}

}  // namespace refine_bench
