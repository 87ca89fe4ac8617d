// The checksum of one refinement result, shared by refine_bench (MCU), refine_bench_gen and
// the host test that checks the committed cases: FNV-1a over status, action and Q words.
#pragma once
#include <cstdint>

#include "mdptrack/refine/refiner.hpp"

namespace refine_bench {

[[nodiscard]] inline std::uint32_t ResultChecksum(const mdptrack::refine::RefineResult& r) {
  std::uint32_t h = 2166136261U;
  const auto mix = [&h](std::uint32_t v) {
    for (int b = 0; b < 4; ++b) {
      h ^= (v >> (8 * b)) & 0xffU;
      h *= 16777619U;
    }
  };
  mix(static_cast<std::uint32_t>(r.status));
  mix(static_cast<std::uint32_t>(r.action));
  for (const std::int32_t q : r.q_q16) mix(static_cast<std::uint32_t>(q));
  return h;
}

}  // namespace refine_bench
